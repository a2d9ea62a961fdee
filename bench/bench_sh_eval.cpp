// File: bench/bench_sh_eval.cpp
// Purpose: ns per direction of the generated SH kernels, n = 2..8 bands, float and double: batched
// (SoA) over 2^20 random unit directions, and one direction per call (sh_eval, as an engine calls it
// per pixel or per probe) over 1024 directions in L1, in two passes; best of several repetitions; JSON on stdout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "cgaprt/kernels/sh_eval.hpp"

template <class T>
static double ns_per_direction(int bands, std::size_t n, int reps) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  std::vector<T> x(n), y(n), z(n), out(n * bands * bands);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = g(rng), b = g(rng), c = g(rng), r = std::sqrt(a * a + b * b + c * c);
    x[i] = T(a / r), y[i] = T(b / r), z[i] = T(c / r);
  }
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    cgaprt::kernels::sh_eval_batch<T>(bands, false, n, x.data(), y.data(), z.data(), out.data());
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / double(n));
  }
  volatile T sink = out[n / 2];
  (void)sink;
  return best;
}

// One direction per call, through the dispatching sh_eval (bands and convention at run time).
template <class T>
static double ns_per_call(int bands, int reps) {
  const std::size_t n = 1024, nc = std::size_t(bands) * std::size_t(bands);
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g;
  std::vector<T> x(n), y(n), z(n), out(n * nc);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = g(rng), b = g(rng), c = g(rng), r = std::sqrt(a * a + b * b + c * c);
    x[i] = T(a / r), y[i] = T(b / r), z[i] = T(c / r);
  }
  double best = 1e300;
  for (int r = 0; r < 40 * reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) cgaprt::kernels::sh_eval<T>(bands, false, x[i], y[i], z[i], &out[i * nc]);
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / double(n));
  }
  volatile T sink = out[n / 2];
  (void)sink;
  return best;
}

int main(int argc, char** argv) {
  const std::size_t n = std::size_t(1) << 20;
  int reps = 7;
  if (argc > 2 ||
      (argc == 2 && ((reps = std::atoi(argv[1])) < 1 || std::strspn(argv[1], "0123456789") != std::strlen(argv[1])))) {
    std::fprintf(stderr, "usage: bench_sh_eval [REPETITIONS]  (a positive integer, default 7; got '%s')\n", argv[1]);
    return 2;
  }
  // Per band count: batched float, double; one direction float, double. The one-direction rows take
  // milliseconds, so a slow phase of the shared host spoils a whole row: they are measured again
  // after the sweep (seconds later) and keep the minimum.
  double ns[9][4];
  for (int bands = 2; bands <= 8; ++bands) {
    ns[bands][0] = ns_per_direction<float>(bands, n, reps);
    ns[bands][1] = ns_per_direction<double>(bands, n, reps);
    ns[bands][2] = ns_per_call<float>(bands, reps);
    ns[bands][3] = ns_per_call<double>(bands, reps);
  }
  for (int bands = 2; bands <= 8; ++bands) {
    ns[bands][2] = std::min(ns[bands][2], ns_per_call<float>(bands, reps));
    ns[bands][3] = std::min(ns[bands][3], ns_per_call<double>(bands, reps));
  }
  std::printf("{\"benchmark\": \"sh_eval_cpp\", \"directions\": %zu, \"repetitions\": %d, \"results\": [", n, reps);
  for (int bands = 2; bands <= 8; ++bands)
    std::printf(
        "%s{\"bands\": %d, \"float_ns\": %.3f, \"double_ns\": %.3f, \"single_float_ns\": %.3f, "
        "\"single_double_ns\": %.3f}",
        bands > 2 ? ", " : "", bands, ns[bands][0], ns[bands][1], ns[bands][2], ns[bands][3]);
  std::printf("]}\n");
}
