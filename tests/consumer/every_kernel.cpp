// Every generated header, every kernel family and shape called header-only (instantiated in this
// translation unit), so the warning flags of CMakeLists.txt see all of the generated code.
#include <cstring>
#include <vector>

#include "cgaprt/cgaprt.hpp"

namespace k = cgaprt::kernels;

template <class T>
static double every_shape(int bands, bool cs) {
  const std::size_t n = 11, nc = std::size_t(bands) * std::size_t(bands);
  std::vector<T> q(4 * n), in(n * nc * 5, T(0.25)), out(in.size()), y(n * nc);
  for (std::size_t s = 0; s < n; ++s) q[4 * s] = T(1);
  double sum = 0;
  for (int channels = 1; channels <= 5; ++channels) {
    k::sh_rotate<T>(bands, cs, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_many<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_one_rotor<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_paper<T>(bands, cs, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_paper_many<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_paper_one_rotor<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    sum += double(out[0]);
  }
  std::vector<T> qs(4 * n, T(0));
  for (std::size_t s = 0; s < n; ++s) qs[s] = T(1);
  for (int channels = 1; channels <= 5; ++channels) {
    std::vector<T> soa(n * nc * std::size_t(channels), T(0.5)), soa_out(soa.size());
    k::sh_rotate_soa<T>(bands, cs, n, n, qs.data(), soa.data(), soa_out.data(), channels);
    k::sh_rotate_paper_soa<T>(bands, cs, n, n, qs.data(), soa.data(), soa_out.data(), channels);
    sum += double(soa_out[0]);
  }
  const std::vector<T> x(n, T(0)), yy(n, T(0)), z(n, T(1));
  k::sh_eval<T>(bands, cs, T(0), T(0), T(1), y.data());
  k::sh_eval_batch<T>(bands, cs, n, x.data(), yy.data(), z.data(), y.data());
  return sum + double(y[0]);
}

// Sum of every kernel's output on trivial input (identity rotors, +z directions) and the GLSL lengths.
double every_kernel() {
  double sum = 0;
  for (int bands = 1; bands <= k::max_bands; ++bands)
    for (bool cs : {false, true}) sum += every_shape<float>(bands, cs) + every_shape<double>(bands, cs);
  float y11 = 0, y10 = 0, y1m1 = 0;
  k::sh_band1<float>(0.0f, 1.0f, 0.0f, y1m1, y10, y11);
  return sum + double(y1m1 + y10 + y11) +
         double(cgaprt::glsl::sh_eval().size() + cgaprt::glsl::sh_rotate().size() +
                cgaprt::glsl::sh_rotate_paper().size() + cgaprt::glsl::sh_band1().size() +
                std::strlen(cgaprt::glsl::sh_rotate_pieces[cgaprt::glsl::sh_rotate_piece_count - 1]));
}
