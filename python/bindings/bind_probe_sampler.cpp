// File: python/bindings/bind_probe_sampler.cpp
// Purpose: cgaprt._core._probe_irradiance (the generated C++ probe sampler, one point per call, over
// numpy arrays in its grid view's layout) and _probe_irradiance_sh (its irradiance basis), float32
// and float64; GIL released. Python side: cgaprt.render.probe_sampler.probe_irradiance_cpp.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "cgaprt/kernels/probe_irradiance.hpp"

namespace py = pybind11;

namespace cgaprt::python {
namespace {

template <class T>
using Array = py::array_t<T, py::array::c_style>;

void check_size(const char* name, py::ssize_t got, py::ssize_t want, const std::string& layout) {
  if (got != want)
    throw std::invalid_argument(std::string(name) + ": expected " + std::to_string(want) + " values (" + layout +
                                "), got " + std::to_string(got));
}

// points, normals: (Q, 3); returns (Q, 3) RGB. The grid arrays are flat, in ProbeGridView's layout.
template <class T>
Array<T> probe_irradiance_impl(Array<T> radiance, Array<T> info, Array<T> depth, std::array<T, 3> origin,
                               std::array<T, 3> spacing, std::array<int, 3> resolution, int depth_resolution, int bands,
                               T normal_bias, T side_floor, Array<T> points, Array<T> normals, bool weighted) {
  for (int a = 0; a < 3; ++a) {
    if (resolution[a] < 1) throw std::invalid_argument("resolution: every axis must be >= 1");
    if (!(spacing[a] > T(0)) || !std::isfinite(spacing[a]))
      throw std::invalid_argument("spacing: every axis must be finite and > 0");
  }
  if (depth_resolution < 1) throw std::invalid_argument("depth_resolution must be >= 1");
  if (bands < 1 || bands > kernels::probe_max_bands)
    throw std::invalid_argument("bands=" + std::to_string(bands) + " is outside 1.." +
                                std::to_string(kernels::probe_max_bands));
  const py::ssize_t probes = py::ssize_t(resolution[0]) * resolution[1] * resolution[2];
  check_size("radiance", radiance.size(), probes * bands * bands * 3, "probes x bands^2 x 3");
  check_size("info", info.size(), probes * 4, "probes x 4");
  check_size("depth", depth.size(), probes * depth_resolution * depth_resolution * 2, "probes x D^2 x 2");
  if (points.ndim() != 2 || points.shape(1) != 3) throw std::invalid_argument("points must have shape (Q, 3)");
  if (normals.ndim() != 2 || normals.shape(0) != points.shape(0) || normals.shape(1) != 3)
    throw std::invalid_argument("normals must have the shape of points, (Q, 3)");
  const kernels::ProbeGridView<T> grid{radiance.data(),
                                       info.data(),
                                       depth.data(),
                                       {origin[0], origin[1], origin[2]},
                                       {spacing[0], spacing[1], spacing[2]},
                                       {resolution[0], resolution[1], resolution[2]},
                                       depth_resolution,
                                       bands,
                                       normal_bias,
                                       side_floor};
  const py::ssize_t q = points.shape(0);
  Array<T> out({q, py::ssize_t{3}});
  const T* x = points.data();
  const T* n = normals.data();
  T* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < q; ++i) kernels::probe_irradiance(grid, x + 3 * i, n + 3 * i, weighted, o + 3 * i);
  }
  return out;
}

// normals: (Q, 3) unit vectors; returns (Q, bands^2).
template <class T>
Array<T> probe_irradiance_sh_impl(Array<T> normals, int bands) {
  if (normals.ndim() != 2 || normals.shape(1) != 3) throw std::invalid_argument("normals must have shape (Q, 3)");
  if (bands < 1 || bands > kernels::probe_max_bands)
    throw std::invalid_argument("bands=" + std::to_string(bands) + " is outside 1.." +
                                std::to_string(kernels::probe_max_bands));
  const py::ssize_t q = normals.shape(0), nc = py::ssize_t(bands) * bands;
  Array<T> out({q, nc});
  const T* n = normals.data();
  T* o = out.mutable_data();
  for (py::ssize_t i = 0; i < q; ++i)
    kernels::probe_irradiance_sh(bands, n[3 * i], n[3 * i + 1], n[3 * i + 2], o + nc * i);
  return out;
}

template <class T>
void define(py::module_& m) {
  m.def("_probe_irradiance", &probe_irradiance_impl<T>, py::arg("radiance"), py::arg("info"), py::arg("depth"),
        py::arg("origin"), py::arg("spacing"), py::arg("resolution"), py::arg("depth_resolution"), py::arg("bands"),
        py::arg("normal_bias"), py::arg("side_floor"), py::arg("points"), py::arg("normals"), py::arg("weighted"));
  m.def("_probe_irradiance_sh", &probe_irradiance_sh_impl<T>, py::arg("normals"), py::arg("bands"));
}

}  // namespace

void bind_probe_sampler(py::module_& m) {
  define<double>(m);
  define<float>(m);
}

}  // namespace cgaprt::python
