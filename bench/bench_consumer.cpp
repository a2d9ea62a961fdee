// File: bench/bench_consumer.cpp
// Purpose: the kernels as an engine's code gets them. This translation unit is built with the
// engine's flags (-O3 and -march=native, but none of the library's -fno-math-errno or
// -fno-trapping-math; bench/CMakeLists.txt), includes the umbrella headers and calls, in one frame
// function, the single-set rotation, the batched rotation, single-direction and batched SH
// evaluation, with other work between them (normalising vectors with std::sqrt, a reduction). Each
// kernel's time in that frame is set beside the same kernel alone in a loop of its own, built with
// the benchmarks' flags (consumer_isolated.cpp), in the same process: the ratio is the cost of being
// called from a consumer. Prints JSON on stdout. Usage: bench_consumer [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#define CGAPRT_EXTERN_KERNELS  // as an engine that links cgaprt::rotation (the batched kernels compiled there)
#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "consumer_kernels.hpp"

namespace {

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

int main(int argc, char** argv) {
  const bool quick = argc == 2 && std::strcmp(argv[1], "--quick") == 0;
  if (argc > 2 || (argc == 2 && !quick)) {
    std::fprintf(stderr, "usage: bench_consumer [--quick]  (got '%s')\n", argv[1]);
    return 2;
  }
  const int rounds = quick ? 3 : 40,
            runs = quick ? 20 : 100;  // 40: the host is shared; 9 left single rows 1.2-1.3x apart
  consumer::Data d;
  float sink = 0;
  std::printf("{\n  \"benchmark\": \"consumer\",\n  \"sets\": %zu,\n", consumer::kSets);
  std::printf(
      "  \"unit\": \"ns per set (rotation) or per direction (sh_eval), float, 1 channel, single thread, minimum\",\n");
  std::printf(
      "  \"notes\": \"in_frame: called from one frame function of a TU built with -O3 (-march=native) without -fno-math-errno / -fno-trapping-math, "
      "kernels linked from cgaprt::rotation where instantiated there; isolated: the same call alone in a loop, built with the benchmarks' flags; "
      "%d rounds alternating the two, %d frames or loops each\",\n",
      rounds, runs);
  std::printf("  \"results\": [\n");
  for (int bands = consumer::kMinBands; bands <= consumer::kMaxBands; ++bands) {
    double in_frame[consumer::kKernels], alone[consumer::kKernels];
    std::fill(in_frame, in_frame + consumer::kKernels, 1e300);
    std::fill(alone, alone + consumer::kKernels, 1e300);
    for (int r = 0; r < rounds; ++r) {  // alternate, so both see the same machine load
      for (int f = 0; f < runs; ++f) sink += frame(bands, d, in_frame);
      for (int i = 0; i < consumer::kKernels; ++i)
        alone[i] = std::min(alone[i], consumer::isolated(consumer::Kernel(i), bands, d, runs));
    }
    for (int i = 0; i < consumer::kKernels; ++i)
      std::printf(
          "    {\"kernel\": \"%s\", \"bands\": %d, \"in_frame_ns\": %.3f, \"isolated_ns\": %.3f, \"ratio\": %.3f}%s\n",
          consumer::kKernelNames[i], bands, in_frame[i], alone[i], in_frame[i] / alone[i],
          bands == consumer::kMaxBands && i + 1 == consumer::kKernels ? "" : ",");
  }
  std::printf("  ],\n  \"checksum\": %.6g\n}\n", double(sink));
  return 0;
}
