// File: bench/bench_sh_eval.cpp
// Purpose: ns (and cycles) per direction of the generated SH kernels, n = 1..8 bands, float and
// double, over the same 1024 random unit directions (in L1/L2) three ways, alternated in one run:
// one direction per call (sh_eval, as an engine calls it per pixel or per probe), batched over
// structure-of-arrays directions (sh_eval_batch) and over interleaved ones (sh_eval_batch_aos); the
// minimum of the repetitions. The batch's goal: <= 0.8x the one-direction call. JSON on stdout,
// with the CPU, the instruction-set level compiled for and the clock (bench_clock.hpp).
// Usage: bench_sh_eval [REPETITIONS]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "bench_clock.hpp"
#include "cgaprt/kernels/sh_eval.hpp"

namespace {

constexpr std::size_t kDirections = 1024;

template <class T>
struct Directions {
  std::vector<T> x, y, z, xyz, out;
  Directions() : x(kDirections), y(kDirections), z(kDirections), xyz(3 * kDirections), out(64 * kDirections) {
    std::mt19937_64 rng(2);
    std::normal_distribution<double> g;
    for (std::size_t i = 0; i < kDirections; ++i) {
      const double a = g(rng), b = g(rng), c = g(rng), r = std::sqrt(a * a + b * b + c * c);
      x[i] = xyz[3 * i] = T(a / r), y[i] = xyz[3 * i + 1] = T(b / r), z[i] = xyz[3 * i + 2] = T(c / r);
    }
  }
};

enum Way { one_per_call, batch_soa, batch_aos, kWays };

// One pass over the directions, `way` at `bands`.
template <class T>
void pass(Directions<T>& d, int bands, Way way) {
  namespace k = cgaprt::kernels;
  const std::size_t nc = std::size_t(bands) * std::size_t(bands), n = kDirections;
  if (way == one_per_call) {
    for (std::size_t i = 0; i < n; ++i) k::sh_eval<T>(bands, false, d.x[i], d.y[i], d.z[i], &d.out[i * nc]);
  } else if (way == batch_soa) {
    k::sh_eval_batch<T>(bands, false, n, d.x.data(), d.y.data(), d.z.data(), d.out.data());
  } else {
    k::sh_eval_batch_aos<T>(bands, false, n, d.xyz.data(), d.out.data());
  }
}

// ns per direction, the minimum of `samples` timings, each of as many passes as last >= 2 us: the
// clock ticks in 10-20 ns steps here, and a 1-band batched pass takes 40-100 ns (timed one pass at a
// time, its rows moved by whole ticks, 15%).
template <class T>
double time_way(Directions<T>& d, int bands, Way way, int samples) {
  using clock = std::chrono::steady_clock;
  auto timed = [&](int passes) {
    const auto t0 = clock::now();
    for (int p = 0; p < passes; ++p) pass(d, bands, way);
    return std::chrono::duration<double, std::nano>(clock::now() - t0).count();
  };
  int passes = 1;
  while (passes < 4096 && timed(passes) < 2000) passes *= 2;
  double best = 1e300;
  for (int s = 0; s < samples; ++s) best = std::min(best, timed(passes) / (double(passes) * double(kDirections)));
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 7;
  if (argc > 2 ||
      (argc == 2 && ((reps = std::atoi(argv[1])) < 1 || std::strspn(argv[1], "0123456789") != std::strlen(argv[1])))) {
    std::fprintf(stderr, "usage: bench_sh_eval [REPETITIONS]  (a positive integer, default 7; got '%s')\n", argv[1]);
    return 2;
  }
  Directions<float> f;
  Directions<double> d;
  bench::Clock clock;
  clock.sample();
  double ns[9][2][kWays];
  for (int bands = 1; bands <= 8; ++bands) {
    for (auto& t : ns[bands])
      for (double& v : t) v = 1e300;
    for (int r = 0; r < 10 * reps; ++r)  // rounds alternating the ways, so all see the same load
      for (int w = 0; w < kWays; ++w) {
        ns[bands][0][w] = std::min(ns[bands][0][w], time_way(f, bands, Way(w), 20));
        ns[bands][1][w] = std::min(ns[bands][1][w], time_way(d, bands, Way(w), 20));
      }
    clock.sample();
  }
  const double ghz = clock.ghz;
  std::printf("{\"benchmark\": \"sh_eval_cpp\", \"directions\": %zu, \"repetitions\": %d,\n", kDirections, reps);
  bench::print_machine(clock);
  std::printf("  \"unit\": \"ns (and cycles = ns x ghz) per direction, minimum\", \"results\": [");
  const char* types[2] = {"float", "double"};
  for (int bands = 1; bands <= 8; ++bands) {
    std::printf("%s\n    {\"bands\": %d", bands > 1 ? "," : "", bands);
    for (int t = 0; t < 2; ++t) {
      const double* v = ns[bands][t];
      std::printf(
          ", \"%s_ns\": %.3f, \"single_%s_ns\": %.3f, \"aos_%s_ns\": %.3f, \"%s_cycles\": %.2f, \"single_%s_cycles\": %.2f, "
          "\"aos_%s_cycles\": %.2f, \"%s_batch_ratio\": %.3f, \"%s_aos_ratio\": %.3f",
          types[t], v[batch_soa], types[t], v[one_per_call], types[t], v[batch_aos], types[t], v[batch_soa] * ghz,
          types[t], v[one_per_call] * ghz, types[t], v[batch_aos] * ghz, types[t], v[batch_soa] / v[one_per_call],
          types[t], v[batch_aos] / v[one_per_call]);
    }
    std::printf("}");
  }
  std::printf("\n  ]}\n");
}
