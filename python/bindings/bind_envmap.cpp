// File: python/bindings/bind_envmap.cpp
// Purpose: private bindings for image input, environment-map and function projection and irradiance
// (the public, documented API is python/cgaprt/{envmap,projection,irradiance}.py).
// Arrays come in through the buffer protocol without copies: each function has a float64 and a float32
// overload taking C-contiguous arrays; pybind11 tries exact matches first, so a float32 or float64
// C-contiguous array is used in place, and anything else is converted once (to float64, registered first).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cgaprt/io/envmap.hpp"
#include "cgaprt/io/image.hpp"
#include "cgaprt/prt/irradiance.hpp"
#include "cgaprt/prt/projection.hpp"

namespace py = pybind11;

namespace cgaprt::python {
namespace {

template <class T>
using carray = py::array_t<T, py::array::c_style>;

// Hands a std::vector to numpy without copying (the capsule owns it).
template <class T>
py::array_t<T> to_numpy(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* owner = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owner->data(), free_when_done);
}

void require(bool ok, const std::string& message) {
  if (!ok) throw py::value_error(message);
}

ProjectionMethod parse_method(const std::string& m) {
  if (m == "quadrature") return ProjectionMethod::quadrature;
  if (m == "montecarlo") return ProjectionMethod::montecarlo;
  throw py::value_error("method must be 'quadrature' or 'montecarlo', got '" + m + "'");
}

template <class T>
py::array_t<double> project_samples_py(const carray<double>& dirs, const carray<double>& weights,
                                       const carray<T>& values, int bands, bool cs_phase, int threads) {
  require(dirs.ndim() == 2 && dirs.shape(1) == 3, "dirs must have shape (N, 3)");
  const py::ssize_t n = dirs.shape(0);
  require(weights.ndim() == 1 && weights.shape(0) == n, "weights must have shape (N,) matching dirs");
  require(values.ndim() == 2 && values.shape(0) == n, "values must have shape (N, channels) matching dirs");
  const int channels = int(values.shape(1));
  std::vector<double> out;
  {
    py::gil_scoped_release release;
    out = project_samples<T>(bands, cs_phase, std::size_t(n), dirs.data(), weights.data(), values.data(), channels,
                             threads);
  }
  return to_numpy(std::move(out), {py::ssize_t(bands) * bands, channels});
}

template <class T>
py::array_t<double> project_envmap_py(const carray<T>& image, const std::string& layout, int bands, bool cs_phase,
                                      int subsamples, int threads) {
  const EnvLayout lay = parse_layout(layout);
  std::size_t width = 0, height = 0;
  if (lay == EnvLayout::cube_faces) {
    require(image.ndim() == 4 && image.shape(0) == 6 && image.shape(1) == image.shape(2) && image.shape(3) == 3,
            "a cube_faces image must have shape (6, S, S, 3)");
    width = std::size_t(image.shape(2));
    height = 6 * width;
  } else {
    require(image.ndim() == 3 && image.shape(2) == 3, "an environment-map image must have shape (H, W, 3)");
    width = std::size_t(image.shape(1));
    height = std::size_t(image.shape(0));
  }
  std::vector<double> out;
  {
    py::gil_scoped_release release;
    out = project_envmap<T>(image.data(), width, height, lay, bands, cs_phase, EnvProjectOptions{subsamples, threads});
  }
  return to_numpy(std::move(out), {py::ssize_t(bands) * bands, 3});
}

template <class T>
py::array_t<T> irradiance_coeffs_py(const carray<T>& coeffs, const std::string& window, double width) {
  require(coeffs.ndim() == 2, "coeffs must have shape (n^2, channels)");
  const py::ssize_t n2 = coeffs.shape(0);
  int bands = 1;
  while (py::ssize_t(bands) * bands < n2) ++bands;
  require(py::ssize_t(bands) * bands == n2, "coeffs: " + std::to_string(n2) + " rows is not a square n^2");
  py::array_t<T> out({n2, coeffs.shape(1)});
  irradiance_coeffs<T>(bands, int(coeffs.shape(1)), coeffs.data(), out.mutable_data(), parse_window(window), width);
  return out;
}

template <class T>
py::array_t<T> irradiance_at_py(const carray<T>& normals, const carray<T>& coeffs, int bands, bool cs_phase,
                                const std::string& window, double width, int threads) {
  require(normals.ndim() == 2 && normals.shape(1) == 3, "normals must have shape (N, 3)");
  require(coeffs.ndim() == 2 && coeffs.shape(0) == py::ssize_t(bands) * bands,
          "coeffs must have shape (n^2, channels)");
  const py::ssize_t n = normals.shape(0), nc = coeffs.shape(1);
  py::array_t<T> out({n, nc});
  T* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    irradiance_at<T>(bands, cs_phase, std::size_t(n), normals.data(), coeffs.data(), int(nc), o, parse_window(window),
                     width, threads);
  }
  return out;
}

}  // namespace

void bind_envmap(py::module_& m) {
  m.def(
      "_read_image",
      [](const std::string& path, bool sanitize, int threads) {
        Image img;
        {
          py::gil_scoped_release release;
          ImageReadOptions o;
          o.sanitize_nonfinite = sanitize;
          o.threads = threads;
          img = read_image(path, o);
        }
        const auto h = py::ssize_t(img.height), w = py::ssize_t(img.width);
        const std::size_t sanitized = img.sanitized;
        return py::make_tuple(to_numpy(std::move(img.rgb), {h, w, 3}), sanitized);
      },
      py::arg("path"), py::arg("sanitize") = false, py::arg("threads") = 0,
      "Reads .hdr / .exr / .pfm into ((H, W, 3) float32 top row first, number of sanitised texels).");

  m.def(
      "_sphere_samples",
      [](const std::string& method, std::size_t samples, std::uint64_t seed) {
        const SphereSamples s = projection_samples(parse_method(method), samples, seed);
        const std::size_t n = s.size();
        std::vector<double> dirs(3 * n);
        for (std::size_t i = 0; i < n; ++i) dirs[3 * i] = s.x[i], dirs[3 * i + 1] = s.y[i], dirs[3 * i + 2] = s.z[i];
        std::vector<double> w = s.weight;
        return py::make_tuple(to_numpy(std::move(dirs), {py::ssize_t(n), 3}), to_numpy(std::move(w), {py::ssize_t(n)}));
      },
      py::arg("method"), py::arg("samples"), py::arg("seed") = 0);

  m.def("_project_samples", &project_samples_py<double>, py::arg("dirs"), py::arg("weights"), py::arg("values"),
        py::arg("bands"), py::arg("cs_phase"), py::arg("threads") = 0);
  m.def("_project_samples", &project_samples_py<float>, py::arg("dirs"), py::arg("weights"), py::arg("values"),
        py::arg("bands"), py::arg("cs_phase"), py::arg("threads") = 0);

  m.def("_project_envmap", &project_envmap_py<double>, py::arg("image"), py::arg("layout"), py::arg("bands"),
        py::arg("cs_phase"), py::arg("subsamples") = 0, py::arg("threads") = 0);
  m.def("_project_envmap", &project_envmap_py<float>, py::arg("image"), py::arg("layout"), py::arg("bands"),
        py::arg("cs_phase"), py::arg("subsamples") = 0, py::arg("threads") = 0);

  m.def(
      "_envmap_texel_geometry",
      [](const std::string& layout, std::size_t width, std::size_t height, int subsamples) {
        std::vector<double> dirs, solid;
        envmap_texel_geometry(parse_layout(layout), width, height, subsamples, dirs, solid);
        return py::make_tuple(to_numpy(std::move(dirs), {py::ssize_t(height), py::ssize_t(width), 3}),
                              to_numpy(std::move(solid), {py::ssize_t(height), py::ssize_t(width)}));
      },
      py::arg("layout"), py::arg("width"), py::arg("height"), py::arg("subsamples") = 0);

  m.def(
      "_infer_layout",
      [](std::size_t width, std::size_t height, const std::string& what) {
        return layout_name(infer_layout(width, height, what));
      },
      py::arg("width"), py::arg("height"), py::arg("what"));
  m.def(
      "_layout_name", [](const std::string& layout) { return layout_name(parse_layout(layout)); }, py::arg("layout"));
  m.def(
      "_check_layout",
      [](const std::string& layout, std::size_t width, std::size_t height, const std::string& what) {
        const EnvLayout lay = parse_layout(layout);
        check_layout_shape(lay, width, height, what);
        return layout_name(lay);
      },
      py::arg("layout"), py::arg("width"), py::arg("height"), py::arg("what"));

  m.def(
      "_auto_subsamples",
      [](const std::string& layout, std::size_t width, std::size_t height, int bands) {
        return auto_subsamples(parse_layout(layout), width, height, bands);
      },
      py::arg("layout"), py::arg("width"), py::arg("height"), py::arg("bands"));
  m.def("_cosine_lobe", &cosine_lobe, py::arg("l"));
  m.def(
      "_sh_window",
      [](const std::string& window, int bands, double width) {
        return to_numpy(sh_window(parse_window(window), bands, width > 0.0 ? width : double(bands)),
                        {py::ssize_t(bands)});
      },
      py::arg("window"), py::arg("bands"), py::arg("width") = 0.0);
  m.def("_irradiance_coeffs", &irradiance_coeffs_py<double>, py::arg("coeffs"), py::arg("window"), py::arg("width"));
  m.def("_irradiance_coeffs", &irradiance_coeffs_py<float>, py::arg("coeffs"), py::arg("window"), py::arg("width"));
  m.def("_irradiance_at", &irradiance_at_py<double>, py::arg("normals"), py::arg("coeffs"), py::arg("bands"),
        py::arg("cs_phase"), py::arg("window"), py::arg("width"), py::arg("threads") = 0);
  m.def("_irradiance_at", &irradiance_at_py<float>, py::arg("normals"), py::arg("coeffs"), py::arg("bands"),
        py::arg("cs_phase"), py::arg("window"), py::arg("width"), py::arg("threads") = 0);
}

}  // namespace cgaprt::python
