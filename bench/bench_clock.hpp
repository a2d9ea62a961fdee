// File: bench/bench_clock.hpp
// Purpose: what every C++ bench row records beside its ns: the clock (cycles per ns, from a loop of
// dependent integer adds, one cycle each, timed beside the kernels), the CPU model (/proc/cpuinfo)
// and the instruction-set level the binary was compiled for (baseline, avx2, avx512).
#pragma once
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

namespace bench {

// Cycles per ns: 8 dependent adds a step (1 cycle latency each, the loop's own counter in parallel),
// the best of `reps` timings of 2^20 steps. x86-64 and AArch64; elsewhere 0 (no cycles recorded).
inline double cycles_per_ns(int reps = 5) {
#if defined(__x86_64__) || defined(__aarch64__)
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    unsigned long x = 0;
    const long steps = 1L << 20;
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < steps; ++i) {
#if defined(__x86_64__)
      asm volatile(
          "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
          : "+r"(x));
#else
      asm volatile(
          "add %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1"
          : "+r"(x));
#endif
    }
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / (8.0 * double(steps)));
  }
  return 1.0 / best;
#else
  return 0.0;
#endif
}

// Tracks the clock over a run: sample() beside each measurement keeps the highest (the clock the
// best timings, minima, ran at).
struct Clock {
  double ghz = 0;
  void sample() { ghz = std::max(ghz, cycles_per_ns(3)); }
};

// The first value of a /proc/cpuinfo field ("" when absent), quotes and backslashes blanked.
inline std::string cpuinfo_field(const char* name) {
  std::FILE* f = std::fopen("/proc/cpuinfo", "r");
  std::string value;
  if (!f) return value;
  const std::size_t len = std::strlen(name);
  char line[512];
  while (std::fgets(line, sizeof line, f)) {
    const char* colon = std::strchr(line, ':');
    if (!colon || std::strncmp(line, name, len) != 0) continue;
    const char* rest = line + len;  // between the name and the colon: blanks only
    while (rest < colon && (*rest == ' ' || *rest == '\t')) ++rest;
    if (rest != colon) continue;
    value = colon + 1;
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t\r\n") + 1);
    for (char& c : value)
      if (c == '"' || c == '\\') c = ' ';
    break;
  }
  std::fclose(f);
  return value;
}

// The model name, e.g. "AMD EPYC". Cloud hosts often hide the generation there, so the family and
// model numbers come too ("25 1" is Zen 3, "25 17" Zen 4).
inline std::string cpu_model() {
  const std::string name = cpuinfo_field("model name");
  return name.empty() ? "unknown" : name;
}
inline std::string cpu_family_model() { return cpuinfo_field("cpu family") + " " + cpuinfo_field("model"); }

// The level this translation unit was compiled for (the kernels it inlines run at it).
inline const char* isa_level() {
#if defined(__AVX512F__)
  return "avx512";
#elif defined(__AVX2__)
  return "avx2";
#elif defined(__x86_64__)
  return "baseline";
#else
  return "other";
#endif
}

// The JSON fields every bench's header carries: "cpu", "cpu_family_model", "isa", "ghz".
inline void print_machine(const Clock& clock) {
  std::printf("  \"cpu\": \"%s\",\n  \"cpu_family_model\": \"%s\",\n  \"isa\": \"%s\",\n  \"ghz\": %.3f,\n",
              cpu_model().c_str(), cpu_family_model().c_str(), isa_level(), clock.ghz);
}

}  // namespace bench
