// File: python/bindings/module.cpp
// Purpose: the private extension module cgaprt._core_<level>, one build per instruction-set level
// (python/CMakeLists.txt); cgaprt/_core.py imports one, cgaprt/__init__.py re-exports the public API.
#include "bindings.hpp"

PYBIND11_MODULE(CGAPRT_MODULE_NAME, m) {
  m.doc() = "cgaprt private extension (use the cgaprt package, not this module)";
  // Classes defined below take their __module__ from this: every level's classes pickle as
  // cgaprt._core.X, which unpickles through the receiving process's own level (a Dask worker on
  // another CPU), never by importing a second extension (cgaprt/_core.py).
  m.attr("__name__") = "cgaprt._core";
  m.attr("ISA_LEVEL") = CGAPRT_ISA_LEVEL;
  cgaprt::python::bind_sh(m);
  cgaprt::python::bind_envmap(m);
  cgaprt::python::bind_rotate(m);
  cgaprt::python::bind_prt(m);
  cgaprt::python::bind_probes(m);
  cgaprt::python::bind_probe_sampler(m);
}
