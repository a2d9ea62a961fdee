// File: python/bindings/bindings.hpp
// Purpose: one registration function per area of the runtime; module.cpp calls them all.
#pragma once
#include <pybind11/pybind11.h>

namespace cgaprt::python {
void bind_sh(pybind11::module_& m);             // SH evaluation (generated kernels)       - bind_sh.cpp
void bind_envmap(pybind11::module_& m);         // image input, projection, irradiance     - bind_envmap.cpp
void bind_rotate(pybind11::module_& m);         // rotors, exact / paper / Ivanic rotation - bind_rotate.cpp
void bind_prt(pybind11::module_& m);            // Embree PRT bake and shading             - bind_prt.cpp
void bind_probes(pybind11::module_& m);         // probe-volume relight (generated kernel) - bind_probes.cpp
void bind_probe_sampler(pybind11::module_& m);  // the generated probe sampler - bind_probe_sampler.cpp
}  // namespace cgaprt::python
