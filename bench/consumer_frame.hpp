// File: bench/consumer_frame.hpp
// Purpose: bench_consumer's frame function, included by the two translation units that time it: as an
// engine linking cgaprt::rotation builds (bench_consumer.cpp: CGAPRT_EXTERN_KERNELS, the batched
// kernels linked) and header-only (consumer_header_only.cpp: every kernel compiled from the headers
// in that TU). Both are built with the compiler's defaults plus -O3 and the level's -march
// (bench/CMakeLists.txt): -fmath-errno and -ftrapping-math, none of the library's float flags.
// Include after the kernel headers.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>

#include "consumer_kernels.hpp"

namespace consumer_frame {
namespace {  // internal to each including TU: the two frames are compiled apart

using clock_type = std::chrono::steady_clock;

double ns(clock_type::time_point a, clock_type::time_point b) {
  return std::chrono::duration<double, std::nano>(b - a).count() / double(consumer::kSets);
}

// Other work of a frame: normalise the directions (errno-setting std::sqrt under these flags) and sum.
float other_work(consumer::Data& d) {
  float sum = 0;
  for (std::size_t i = 0; i < consumer::kSets; ++i) {
    const float r = std::sqrt(d.x[i] * d.x[i] + d.y[i] * d.y[i] + d.z[i] * d.z[i]);
    d.x[i] /= r, d.y[i] /= r, d.z[i] /= r;
    sum += d.out[i] + d.sh[i];
  }
  return sum;
}

// One frame at `bands`: every kernel once, inlined into this function, other work between them;
// best[k] keeps the minimum ns per set (direction) of kernel k.
float frame(int bands, consumer::Data& d, double* best) {
  namespace k = cgaprt::kernels;
  const std::size_t nc = std::size_t(bands) * std::size_t(bands), n = consumer::kSets;
  float sum = 0;
  auto t0 = clock_type::now();
  for (std::size_t s = 0; s < n; ++s) k::sh_rotate<float>(bands, false, &d.q[4 * s], &d.in[nc * s], &d.out[nc * s], 1);
  auto t1 = clock_type::now();
  sum += other_work(d);
  auto t2 = clock_type::now();
  k::sh_rotate_many<float>(bands, false, n, d.q.data(), d.in.data(), d.out.data(), 1);
  auto t3 = clock_type::now();
  sum += other_work(d);
  auto t4 = clock_type::now();
  for (std::size_t s = 0; s < n; ++s) k::sh_eval<float>(bands, false, d.x[s], d.y[s], d.z[s], &d.sh[nc * s]);
  auto t5 = clock_type::now();
  sum += other_work(d);
  auto t6 = clock_type::now();
  k::sh_eval_batch<float>(bands, false, n, d.x.data(), d.y.data(), d.z.data(), d.sh.data());
  auto t7 = clock_type::now();
  const double t[consumer::kKernels] = {ns(t0, t1), ns(t2, t3), ns(t4, t5), ns(t6, t7)};
  for (int i = 0; i < consumer::kKernels; ++i) best[i] = std::min(best[i], t[i]);
  return sum + d.out[nc] + d.sh[nc];
}

}  // namespace
}  // namespace consumer_frame
