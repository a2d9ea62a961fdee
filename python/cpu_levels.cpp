// File: python/cpu_levels.cpp
// Purpose: cgaprt._cpu, which instruction-set levels this CPU runs, compiled for baseline x86-64 so it
// loads everywhere. Apart from cgaprt._core_<level>: two of those cannot share a process (pybind11
// registers each C++ type once), so cgaprt/_core.py asks here before importing one.
#include <pybind11/pybind11.h>

#include <string>

namespace {
// libgcc's checks include the OS's saved vector state (XCR0), not only CPUID.
bool runs(const std::string& level) {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (level == "avx2") return __builtin_cpu_supports("x86-64-v3");
  if (level == "avx512") return __builtin_cpu_supports("x86-64-v4");
#endif
  return level == "baseline" || level == "native";
}
}  // namespace

PYBIND11_MODULE(_cpu, m) {
  m.def("runs", &runs,
        "Whether this CPU runs code built for the level (baseline, avx2 = x86-64-v3, avx512 = x86-64-v4).");
}
