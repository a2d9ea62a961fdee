// File: bench/bench_consumer.cpp
// Purpose: the kernels as an engine's code gets them. This translation unit is built with the
// engine's flags (-O3 and -march=native, but none of the library's -fno-math-errno or
// -fno-trapping-math; bench/CMakeLists.txt), includes the umbrella headers and calls, in one frame
// function, the single-set rotation, the batched rotation, single-direction and batched SH
// evaluation, with other work between them (normalising vectors with std::sqrt, a reduction). Each
// kernel's time in that frame is set beside the same kernel alone in a loop of its own, built with
// the benchmarks' flags (consumer_isolated.cpp), in the same process: the ratio is the cost of being
// called from a consumer. A third column, header_only, times the same frame compiled in a TU that
// includes the headers without CGAPRT_EXTERN_KERNELS (consumer_header_only.cpp, same flags as this
// one). Prints JSON on stdout. Usage: bench_consumer [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#define CGAPRT_EXTERN_KERNELS  // as an engine that links cgaprt::rotation (the batched kernels compiled there)
#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "bench_clock.hpp"
#include "consumer_frame.hpp"
#include "consumer_kernels.hpp"

int main(int argc, char** argv) {
  const bool quick = argc == 2 && std::strcmp(argv[1], "--quick") == 0;
  if (argc > 2 || (argc == 2 && !quick)) {
    std::fprintf(stderr, "usage: bench_consumer [--quick]  (got '%s')\n", argv[1]);
    return 2;
  }
  const int rounds = quick ? 3 : 40,
            runs = quick ? 20 : 100;  // 40: the host is shared; 9 left single rows 1.2-1.3x apart
  consumer::Data d;
  bench::Clock clock;
  clock.sample();
  float sink = 0;
  std::printf("{\n  \"benchmark\": \"consumer\",\n  \"sets\": %zu,\n", consumer::kSets);
  std::printf(
      "  \"unit\": \"ns per set (rotation) or per direction (sh_eval), float, 1 channel, single thread, minimum; "
      "cycles = ns x ghz (the clock from dependent adds timed beside)\",\n");
  std::printf(
      "  \"notes\": \"in_frame: called from one frame function of a TU built with -O3 (-march) without -fno-math-errno / -fno-trapping-math, "
      "kernels linked from cgaprt::rotation where instantiated there; header_only: the same frame in a TU built the same way that compiles "
      "every kernel from the headers (no CGAPRT_EXTERN_KERNELS); isolated: the same call alone in a loop, built with the benchmarks' flags; "
      "%d rounds alternating the three, %d frames or loops each\",\n",
      rounds, runs);
#if defined(__clang__)
  std::printf("  \"compiler\": \"clang++ %s\",\n", __clang_version__);
#else
  std::printf("  \"compiler\": \"g++ %s\",\n", __VERSION__);
#endif
  std::string rows;
  for (int bands = consumer::kMinBands; bands <= consumer::kMaxBands; ++bands) {
    double in_frame[consumer::kKernels], header_only[consumer::kKernels], alone[consumer::kKernels];
    std::fill(in_frame, in_frame + consumer::kKernels, 1e300);
    std::fill(header_only, header_only + consumer::kKernels, 1e300);
    std::fill(alone, alone + consumer::kKernels, 1e300);
    for (int r = 0; r < rounds; ++r) {  // alternate, so all see the same machine load
      for (int f = 0; f < runs; ++f) sink += consumer_frame::frame(bands, d, in_frame);
      for (int f = 0; f < runs; ++f) sink += consumer::frame_header_only(bands, d, header_only);
      for (int i = 0; i < consumer::kKernels; ++i)
        alone[i] = std::min(alone[i], consumer::isolated(consumer::Kernel(i), bands, d, runs));
      if (r % 8 == 0) clock.sample();
    }
    for (int i = 0; i < consumer::kKernels; ++i) {
      char row[512];
      std::snprintf(row, sizeof row,
                    "    {\"kernel\": \"%s\", \"bands\": %d, \"in_frame_ns\": %.3f, \"header_only_ns\": %.3f, "
                    "\"isolated_ns\": %.3f, \"ratio\": %.3f, \"header_only_ratio\": %.3f, \"in_frame_cycles\": %.1f, "
                    "\"header_only_cycles\": %.1f, \"isolated_cycles\": %.1f}%s\n",
                    consumer::kKernelNames[i], bands, in_frame[i], header_only[i], alone[i], in_frame[i] / alone[i],
                    header_only[i] / alone[i], in_frame[i] * clock.ghz, header_only[i] * clock.ghz,
                    alone[i] * clock.ghz, bands == consumer::kMaxBands && i + 1 == consumer::kKernels ? "" : ",");
      rows += row;
    }
  }
  bench::print_machine(clock);
  std::printf("  \"results\": [\n%s  ],\n  \"checksum\": %.6g\n}\n", rows.c_str(), double(sink));
  return 0;
}
