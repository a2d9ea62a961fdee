// File: bench/consumer_kernels.hpp
// Purpose: what bench_consumer times, shared by its two translation units: the kernels as an engine
// calls them (float, one channel, through the umbrella headers), the data they run on, and the
// isolated loops (consumer_isolated.cpp, compiled with the benchmarks' own flags).
#pragma once
#include <cstddef>
#include <vector>

namespace consumer {

constexpr std::size_t kSets = 1024;  // sets (and directions) per timed call; all in L1/L2
constexpr int kMinBands = 1, kMaxBands = 8;

struct Data {
  std::vector<float> q, in, out, x, y, z, sh;
  Data();
};

enum Kernel { rotate_single, rotate_many, eval_single, eval_batch, kKernels };
extern const char* const kKernelNames[kKernels];

// ns per set (per direction) of `kernel` at `bands`, each in a loop of its own: the minimum of `runs`.
double isolated(Kernel kernel, int bands, Data& d, int runs);

// One frame with every kernel compiled header-only in its TU (consumer_header_only.cpp); best[k] keeps
// the minimum ns per set (direction) of kernel k.
float frame_header_only(int bands, Data& d, double* best);

}  // namespace consumer
