// File: python/bindings/bind_probes.cpp
// Purpose: cgaprt._core.probe_relight, the generated probe-volume relight (radiance = M L for every
// probe, float, the RGB channels sharing M) over numpy arrays, no copies, GIL released. Python side:
// cgaprt.prt.probes.relight.
#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "cgaprt/kernels/probe_relight.hpp"
#include "cgaprt/kernels/sh_eval.hpp"  // max_bands
#include "cgaprt/rotation/parallel.hpp"

namespace py = pybind11;

namespace cgaprt::python {
namespace {

using Floats = py::array_t<float, py::array::c_style>;

// transfer: (..., K, K) float32, C-contiguous; light: (K, 3) float32; out: (..., K, 3) float32, written.
void probe_relight_impl(Floats transfer, Floats light, Floats out, int threads) {
  const py::ssize_t nd = transfer.ndim();
  if (nd < 2 || transfer.shape(nd - 1) != transfer.shape(nd - 2))
    throw std::invalid_argument("transfer: expected shape (..., K, K), K = bands^2");
  const std::size_t k = std::size_t(transfer.shape(nd - 1));
  const int bands = int(std::lround(std::sqrt(double(k))));
  if (std::size_t(bands) * std::size_t(bands) != k || bands < 1 || bands > kernels::max_bands)
    throw std::invalid_argument("transfer: K = " + std::to_string(k) + " is not bands^2 for bands in 1.." +
                                std::to_string(kernels::max_bands));
  if (light.ndim() != 2 || std::size_t(light.shape(0)) != k || light.shape(1) != 3)
    throw std::invalid_argument("light: expected shape (" + std::to_string(k) + ", 3)");
  const std::size_t count = std::size_t(transfer.size()) / (k * k);
  if (out.ndim() != nd || out.shape(nd - 1) != 3 || std::size_t(out.shape(nd - 2)) != k ||
      std::size_t(out.size()) != count * k * 3)
    throw std::invalid_argument("out: expected shape (..., " + std::to_string(k) + ", 3) for " + std::to_string(count) +
                                " probes");
  const float* m = transfer.data();
  const float* l = light.data();
  float* r = out.mutable_data();
  py::gil_scoped_release release;
  constexpr std::size_t min_per_thread = 1 << 12;  // probes; a thread costs more than a small volume
  const int workers =
      int(std::min<std::size_t>(std::max<std::size_t>(1, count / min_per_thread),
                                threads > 0 ? std::size_t(threads) : std::size_t(default_thread_count())));
  parallel_for(count, workers, [&](std::size_t b, std::size_t e, int) {
    kernels::probe_relight(bands, e - b, m + b * k * k, l, r + b * k * 3);
  });
}

}  // namespace

void bind_probes(py::module_& m) {
  m.def("probe_relight", &probe_relight_impl, py::arg("transfer").noconvert(), py::arg("light").noconvert(),
        py::arg("out").noconvert(), py::arg("threads") = 0,
        "radiance = M L for every probe into out (float32, C-contiguous; cgaprt.prt.probes.relight)");
}

}  // namespace cgaprt::python
