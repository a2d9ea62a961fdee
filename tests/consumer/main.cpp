// Uses the installed kernels, rotation library and runtime; exits non-zero if any misbehaves.
#define CGAPRT_EXTERN_KERNELS  // link the rotation kernels from cgaprt::rotation, do not compile them here
#include <cmath>
#include <cstdio>

#include "cgaprt/glsl/sh_rotate_glsl.hpp"
#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/kernels/sh_rotate_paper.hpp"
#include "cgaprt/rotation/sh_rotation_matrix.hpp"
#include "cgaprt/prt/sphere_samples.hpp"

double every_kernel();  // every_kernel.cpp

int main() {
  float y[9];
  cgaprt::kernels::sh_eval<float>(3, false, 0.0f, 1.0f, 0.0f, y);
  // A quarter turn about z (q = (cos 45, 0, 0, sin 45)) takes the function y (Y_1^-1) to -x (-Y_1^1).
  const float h = std::sqrt(0.5f), q[4] = {h, 0.0f, 0.0f, h};
  float c[9] = {0, 1, 0, 0, 0, 0, 0, 0, 0}, exact[9], paper[9], sets[9];
  cgaprt::kernels::sh_rotate<float>(3, false, q, c, exact, 1);
  cgaprt::kernels::sh_rotate_paper<float>(3, false, q, c, paper, 1);
  cgaprt::sh_rotate_sets(cgaprt::RotationMethod::exact, 3, false, 1, q, 1, c, sets, 1);
  const auto samples = cgaprt::quadrature_sphere_samples(64);
  const bool ok = std::abs(y[1] - 0.4886025f) < 1e-6f && samples.size() == 64 && std::abs(exact[3] + 1.0f) < 1e-6f &&
                  std::abs(exact[1]) < 1e-6f && std::abs(sets[3] - exact[3]) < 1e-6f && std::isfinite(paper[1]) &&
                  std::isfinite(every_kernel()) && cgaprt::glsl::sh_rotate().compare(0, 2, "//") == 0;
  std::printf("cgaprt consumer: %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
