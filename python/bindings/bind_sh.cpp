// File: python/bindings/bind_sh.cpp
// Purpose: cgaprt._core.sh_eval over numpy arrays (float32 / float64, no copies), GIL released.
#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cgaprt/kernels/sh_band1.hpp"
#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/rotation/parallel.hpp"

namespace py = pybind11;

namespace cgaprt::python {
namespace {

// dirs: C-contiguous (N, 3); returns (N, bands^2). Directions are normalised here (the kernels
// need unit vectors); a zero or non-finite direction is an error naming its row. threads: 0 = all cores.
template <class T>
py::array_t<T> sh_eval_impl(py::array_t<T, py::array::c_style> dirs, int bands, bool cs_phase, int threads) {
  if (dirs.ndim() != 2 || dirs.shape(1) != 3) throw std::invalid_argument("dirs must have shape (N, 3)");
  kernels::detail::check_bands(bands);
  const auto n = static_cast<std::size_t>(dirs.shape(0));
  const std::size_t nc = static_cast<std::size_t>(bands) * bands;
  py::array_t<T> out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(nc)});
  const T* d = dirs.data();
  T* o = out.mutable_data();
  // Normalise a chunk into a small buffer, then one batched call; directions split over threads
  // (cheap per direction, so only large inputs are split). The first bad row is reported.
  auto run = [&](std::size_t first, std::size_t last) -> std::size_t {
    constexpr std::size_t chunk = 256;
    T xs[chunk], ys[chunk], zs[chunk];
    for (std::size_t begin = first; begin < last; begin += chunk) {
      const std::size_t count = std::min(chunk, last - begin);
      const T* v = d + 3 * begin;
      int bad_count = 0;  // branch-free, so the normalisation vectorises; the bad row is found after
      for (std::size_t j = 0; j < count; ++j) {
        const T r2 = v[3 * j] * v[3 * j] + v[3 * j + 1] * v[3 * j + 1] + v[3 * j + 2] * v[3 * j + 2];
        const bool ok = r2 > T(0) && r2 <= std::numeric_limits<T>::max();  // false for NaN too
        bad_count += !ok;
        const T inv = T(1) / std::sqrt(ok ? r2 : T(1));
        xs[j] = v[3 * j] * inv, ys[j] = v[3 * j + 1] * inv, zs[j] = v[3 * j + 2] * inv;
      }
      if (bad_count)
        for (std::size_t j = 0; j < count; ++j) {
          const T r2 = v[3 * j] * v[3 * j] + v[3 * j + 1] * v[3 * j + 1] + v[3 * j + 2] * v[3 * j + 2];
          if (!(r2 > T(0) && r2 <= std::numeric_limits<T>::max())) return begin + j;
        }
      kernels::sh_eval_batch(bands, cs_phase, count, xs, ys, zs, o + begin * nc);
    }
    return n;
  };
  std::size_t bad = n;
  {
    py::gil_scoped_release release;
    constexpr std::size_t min_per_thread = 1 << 15;
    const int workers = static_cast<int>(std::min<std::size_t>(std::max<std::size_t>(1, n / min_per_thread),
                                                               threads > 0 ? threads : default_thread_count()));
    if (workers <= 1) {
      bad = run(0, n);
    } else {
      std::vector<std::size_t> bad_of(workers, n);
      parallel_for(n, workers, [&](std::size_t b, std::size_t e, int t) { bad_of[t] = run(b, e); });
      bad = *std::min_element(bad_of.begin(), bad_of.end());
    }
  }
  if (bad != n)
    throw std::invalid_argument("dirs[" + std::to_string(bad) + "] is zero or not finite; directions must be non-zero");
  return out;
}

// The band-1 kernel exactly as generated from the spec (no normalisation), for parity tests.
py::array_t<double> sh_band1_impl(py::array_t<double, py::array::c_style> dirs) {
  if (dirs.ndim() != 2 || dirs.shape(1) != 3) throw std::invalid_argument("dirs must have shape (N, 3)");
  py::array_t<double> out({dirs.shape(0), py::ssize_t{3}});
  const double* d = dirs.data();
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < dirs.shape(0); ++i)
    kernels::sh_band1(d[3 * i], d[3 * i + 1], d[3 * i + 2], o[3 * i], o[3 * i + 1], o[3 * i + 2]);
  return out;
}

}  // namespace

void bind_sh(py::module_& m) {
  m.attr("max_bands") = kernels::max_bands;
  m.def("sh_eval_f64", &sh_eval_impl<double>, py::arg("dirs"), py::arg("bands"), py::arg("cs_phase"),
        py::arg("threads") = 0);
  m.def("sh_band1_f64", &sh_band1_impl, py::arg("dirs"));
  m.def("sh_eval_f32", &sh_eval_impl<float>, py::arg("dirs"), py::arg("bands"), py::arg("cs_phase"),
        py::arg("threads") = 0);
}

}  // namespace cgaprt::python
