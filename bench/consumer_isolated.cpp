// File: bench/consumer_isolated.cpp
// Purpose: bench_consumer's reference: each kernel alone in a loop of its own, compiled with the
// benchmarks' flags (bench/CMakeLists.txt: -O3 -fno-math-errno, -march=native), kernels linked from
// cgaprt::rotation as in bench_rotate. Not a benchmark binary by itself (no bench_ prefix).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/rotation/rotor.hpp"
#include "consumer_kernels.hpp"

namespace consumer {

const char* const kKernelNames[kKernels] = {"exact_single", "exact_many", "sh_eval_single", "sh_eval_batch"};

Data::Data() : q(4 * kSets), in(64 * kSets), out(64 * kSets), x(kSets), y(kSets), z(kSets), sh(64 * kSets) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (std::size_t s = 0; s < kSets; ++s) {
    cgaprt::Rotor<float>::from_quaternion(float(g(rng)), float(g(rng)), float(g(rng)), float(g(rng)))
        .to_array(&q[4 * s]);
    const double a = g(rng), b = g(rng), c = g(rng), r = std::sqrt(a * a + b * b + c * c);
    x[s] = float(a / r), y[s] = float(b / r), z[s] = float(c / r);
  }
  for (auto& v : in) v = float(g(rng));
}

double isolated(Kernel kernel, int bands, Data& d, int runs) {
  namespace k = cgaprt::kernels;
  const std::size_t nc = std::size_t(bands) * std::size_t(bands);
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    switch (kernel) {
      case rotate_single:
        for (std::size_t s = 0; s < kSets; ++s)
          k::sh_rotate<float>(bands, false, &d.q[4 * s], &d.in[nc * s], &d.out[nc * s], 1);
        break;
      case rotate_many: k::sh_rotate_many<float>(bands, false, kSets, d.q.data(), d.in.data(), d.out.data(), 1); break;
      case eval_single:
        for (std::size_t s = 0; s < kSets; ++s) k::sh_eval<float>(bands, false, d.x[s], d.y[s], d.z[s], &d.sh[nc * s]);
        break;
      default: k::sh_eval_batch<float>(bands, false, kSets, d.x.data(), d.y.data(), d.z.data(), d.sh.data());
    }
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / double(kSets));
  }
  return best;
}

}  // namespace consumer
