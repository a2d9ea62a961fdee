// File: python/bindings/bind_prt.cpp
// Purpose: Python bindings of the PRT runtime (mesh preparation, Embree bake, visibility queries, shading).
// The public Python API is python/cgaprt/{mesh,bake,transfer,shading}.py; these are its private pieces.
//
// The bake (and each BakeContext pass) runs on a C++ worker thread with the GIL released; the calling
// thread wakes every 50 ms and, only when at least `progress_interval` vertices were finished since its
// last call (or at the end), takes the GIL to check for Ctrl-C and call the Python progress callback.
// Python is never entered from the worker threads.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "cgaprt/prt/mesh.hpp"
#include "cgaprt/prt/prt.hpp"
#include "cgaprt/prt/sphere_samples.hpp"

namespace py = pybind11;

namespace cgaprt::python {
namespace {

template <class T>
using carray = py::array_t<T, py::array::c_style | py::array::forcecast>;

void check_rows3(const py::array& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + ": expected shape (N, 3), got ndim=" + std::to_string(a.ndim()) +
                          (a.ndim() >= 2 ? " with " + std::to_string(a.shape(1)) + " columns" : ""));
}

py::array_t<float> view_rows(py::object owner, const float* data, std::size_t rows, std::size_t cols) {
  return py::array_t<float>({py::ssize_t(rows), py::ssize_t(cols)},
                            {py::ssize_t(cols * sizeof(float)), py::ssize_t(sizeof(float))}, data, owner);
}

PreparedMesh prepare(carray<float> vertices, carray<std::int64_t> faces, std::optional<carray<float>> normals,
                     std::optional<carray<std::uint32_t>> weld, std::optional<carray<std::uint8_t>> two_sided,
                     bool repair_normals) {
  check_rows3(vertices, "vertices");
  check_rows3(faces, "faces");
  const std::size_t nv = std::size_t(vertices.shape(0)), nf = std::size_t(faces.shape(0));
  if (normals) {
    check_rows3(*normals, "normals");
    if (std::size_t(normals->shape(0)) != nv)
      throw py::value_error("normals: " + std::to_string(normals->shape(0)) + " rows for " + std::to_string(nv) +
                            " vertices");
  }
  if (weld && (weld->ndim() != 1 || std::size_t(weld->shape(0)) != nv))
    throw py::value_error("weld: expected shape (" + std::to_string(nv) + ",), one representative per vertex");
  if (two_sided && (two_sided->ndim() != 1 || std::size_t(two_sided->shape(0)) != nf))
    throw py::value_error("two_sided: expected shape (" + std::to_string(nf) + ",), one flag per face");
  MeshHints hints;
  hints.weld = weld ? weld->data() : nullptr;
  hints.two_sided = two_sided ? two_sided->data() : nullptr;
  hints.repair_normals = repair_normals;
  py::gil_scoped_release release;
  return prepare_mesh(vertices.data(), nv, faces.data(), nf, normals ? normals->data() : nullptr, hints);
}

py::dict stats_dict(const BakeStats& s) {
  py::dict d;
  d["occlusion_rays"] = s.occlusion_rays;
  d["intersection_rays"] = s.intersection_rays;
  d["seconds"] = s.seconds;
  d["scene_build_seconds"] = s.scene_build_seconds;
  d["ray_offset"] = s.ray_offset;
  d["threads"] = s.threads;
  d["passes"] = s.passes;
  return d;
}

// Bake options from the Python arguments; a per-vertex albedo array is kept alive in `albedo_keep`.
BakeOptions bake_options(const PreparedMesh& mesh, int bands, bool cs_phase, const std::string& mode,
                         std::size_t samples, std::uint64_t seed, int bounces, py::object albedo, double ray_offset,
                         int threads, const std::string& ray_query, carray<float>& albedo_keep) {
  if (bands < 1) throw py::value_error("bands: must be >= 1, got " + std::to_string(bands));
  BakeOptions opt;
  opt.bands = bands;
  opt.cs_phase = cs_phase;
  opt.mode = transfer_mode_from_string(mode);
  opt.samples = samples;
  opt.seed = seed;
  opt.bounces = bounces;
  opt.ray_offset = ray_offset;
  opt.threads = threads;
  opt.query = ray_query_from_string(ray_query);
  if (py::isinstance<py::float_>(albedo) || py::isinstance<py::int_>(albedo)) {
    opt.albedo = albedo.cast<float>();
  } else {
    albedo_keep = albedo.cast<carray<float>>();
    if (albedo_keep.ndim() != 1 || std::size_t(albedo_keep.shape(0)) != mesh.vertex_count)
      throw py::value_error("albedo: a per-vertex albedo needs shape (" + std::to_string(mesh.vertex_count) +
                            ",), got ndim=" + std::to_string(albedo_keep.ndim()));
    opt.albedo_per_vertex = albedo_keep.data();
  }
  return opt;
}

// Runs job(progress) on a C++ thread with the GIL released. The calling thread wakes every 50 ms and,
// only when at least `progress_interval` units were finished since its last call (or at the end), takes
// the GIL to check for Ctrl-C and call the Python callback (None: no callback); a False return or an
// exception cancels the job, and the Python exception (KeyboardInterrupt included) is re-raised.
template <class Job>
auto run_cancellable(Job&& job, py::object progress, std::size_t progress_interval) {
  std::atomic<std::size_t> done{0}, total{1};
  std::atomic<bool> cancel{false};
  const BakeProgress cb = [&](std::size_t d, std::size_t t) {
    done = d;
    total = t;
    return !cancel.load();
  };
  const std::size_t py_interval = std::max<std::size_t>(1, progress_interval);
  std::unique_ptr<py::error_already_set> py_error;
  decltype(job(cb)) result{};
  {
    py::gil_scoped_release release;
    auto running = std::async(std::launch::async, [&] { return job(cb); });
    std::size_t reported = 0;
    const bool has_callback = !progress.is_none();  // pointer comparison: safe without the GIL
    auto last_signal_check = std::chrono::steady_clock::now();
    for (;;) {
      const bool finished = running.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready;
      const std::size_t d = done.load();
      const auto now = std::chrono::steady_clock::now();
      const bool call = !py_error && has_callback && (finished ? d > reported : d >= reported + py_interval);
      const bool check = !py_error && !finished && now - last_signal_check > std::chrono::milliseconds(200);
      if (call || check) {
        py::gil_scoped_acquire gil;
        try {
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C cancels the job
          if (call) {
            reported = d;
            py::object keep_going = progress(d, total.load());
            if (!keep_going.is_none() && !keep_going.cast<bool>()) cancel = true;
          }
        } catch (py::error_already_set& e) {
          py_error = std::make_unique<py::error_already_set>(std::move(e));
          cancel = true;
        }
        last_signal_check = now;
      }
      if (finished) break;
    }
    try {
      result = running.get();
    } catch (const BakeCancelled&) {
      if (!py_error) throw;
    }
  }
  if (py_error) throw std::move(*py_error);
  return result;
}

py::tuple bake(const PreparedMesh& mesh, int bands, bool cs_phase, const std::string& mode, std::size_t samples,
               std::uint64_t seed, int bounces, py::object albedo, double ray_offset, int threads,
               const std::string& ray_query, py::object progress, std::size_t progress_interval) {
  carray<float> albedo_keep;
  BakeOptions opt = bake_options(mesh, bands, cs_phase, mode, samples, seed, bounces, albedo, ray_offset, threads,
                                 ray_query, albedo_keep);
  py::array_t<float> out({py::ssize_t(mesh.vertex_count), py::ssize_t(bands * bands)});
  float* out_ptr = out.mutable_data();
  opt.progress_interval = 256;  // cheap: only an atomic store; the Python-side throttle is in run_cancellable
  const BakeStats stats = run_cancellable(
      [&](const BakeProgress& cb) {
        opt.progress = cb;
        return bake_transfer(mesh, opt, out_ptr);
      },
      progress, progress_interval);
  return py::make_tuple(out, stats_dict(stats));
}

// BakeContext for Python (cgaprt.cluster): owns the references the C++ context borrows.
class PyBakeContext {
 public:
  PyBakeContext(py::object mesh, int bands, bool cs_phase, const std::string& mode, std::size_t samples,
                std::uint64_t seed, int bounces, py::object albedo, double ray_offset, int threads,
                const std::string& ray_query)
      : mesh_(std::move(mesh)) {
    const PreparedMesh& pm = mesh_.cast<const PreparedMesh&>();
    opt_ = bake_options(pm, bands, cs_phase, mode, samples, seed, bounces, albedo, ray_offset, threads, ray_query,
                        albedo_);
    opt_.progress_interval = 256;
    py::gil_scoped_release release;  // validation, sample set and Embree scene build
    ctx_ = std::make_unique<BakeContext>(pm, opt_);
  }
  const BakeContext& ctx() const { return *ctx_; }

  py::tuple direct(std::size_t begin, std::size_t end, py::object progress, std::size_t progress_interval) const {
    py::array_t<float> out = rows(begin, end);
    float* o = out.mutable_data();
    const std::size_t rays = run_cancellable([&](const BakeProgress& cb) { return ctx_->direct(begin, end, o, cb); },
                                             progress, progress_interval);
    return py::make_tuple(out, rays);
  }

  py::tuple bounce(std::size_t begin, std::size_t end, carray<float> previous, py::object progress,
                   std::size_t progress_interval) const {
    if (previous.ndim() != 2 || std::size_t(previous.shape(0)) != ctx_->vertex_count() ||
        previous.shape(1) != ctx_->coeffs())
      throw py::value_error("previous: expected the previous pass's transfer of shape (" +
                            std::to_string(ctx_->vertex_count()) + ", " + std::to_string(ctx_->coeffs()) + ")");
    py::array_t<float> out = rows(begin, end);
    float* o = out.mutable_data();
    const float* prev = previous.data();
    const std::size_t rays = run_cancellable(
        [&](const BakeProgress& cb) { return ctx_->bounce(begin, end, prev, o, cb); }, progress, progress_interval);
    return py::make_tuple(out, rays);
  }

 private:
  py::array_t<float> rows(std::size_t begin, std::size_t end) const {
    if (begin > end || end > ctx_->vertex_count())
      throw py::value_error("vertex range [" + std::to_string(begin) + ", " + std::to_string(end) +
                            ") is not inside [0, " + std::to_string(ctx_->vertex_count()) + ")");
    return py::array_t<float>({py::ssize_t(end - begin), py::ssize_t(ctx_->coeffs())});
  }
  py::object mesh_;
  carray<float> albedo_;
  BakeOptions opt_;
  std::unique_ptr<BakeContext> ctx_;
};

// PreparedMesh pickling (cgaprt.cluster ships it to the workers): its arrays and counters as they are,
// so a worker bakes exactly the mesh the client prepared.
template <class T>
py::array_t<T> array_of(const std::vector<T>& v, std::size_t cols) {
  py::array_t<T> a({py::ssize_t(v.size() / cols), py::ssize_t(cols)});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

template <class T>
std::vector<T> vector_of(const py::handle& h, std::size_t rows, std::size_t cols, const char* name) {
  const auto a = h.cast<carray<T>>();
  if (std::size_t(a.size()) != rows * cols)
    throw py::value_error(std::string("PreparedMesh state: ") + name + " has " + std::to_string(a.size()) +
                          " values, expected " + std::to_string(rows * cols));
  return std::vector<T>(a.data(), a.data() + a.size());
}

py::tuple mesh_state(const PreparedMesh& m) {
  return py::make_tuple(array_of(m.positions, 3), array_of(m.normals, 3), array_of(m.triangles, 3),
                        array_of(m.face_ids, 1), m.vertex_count, m.input_face_count, m.degenerate_faces,
                        m.vertices_without_normal, m.normals_computed, m.bbox_diagonal, array_of(m.offset_normals, 3),
                        array_of(m.two_sided, 1), m.welded_vertices, m.normals_recomputed, m.folded_vertices);
}

PreparedMesh mesh_from_state(const py::tuple& t) {
  if (t.size() != 15) throw py::value_error("PreparedMesh state: expected 15 items, got " + std::to_string(t.size()));
  PreparedMesh m;
  m.vertex_count = t[4].cast<std::size_t>();
  const std::size_t triangles = py::len(t[3]);
  m.positions = vector_of<float>(t[0], m.vertex_count, 3, "positions");
  m.normals = vector_of<float>(t[1], m.vertex_count, 3, "normals");
  m.triangles = vector_of<std::uint32_t>(t[2], triangles, 3, "triangles");
  m.face_ids = vector_of<std::uint32_t>(t[3], triangles, 1, "face_ids");
  m.input_face_count = t[5].cast<std::size_t>();
  m.degenerate_faces = t[6].cast<std::size_t>();
  m.vertices_without_normal = t[7].cast<std::size_t>();
  m.normals_computed = t[8].cast<bool>();
  m.bbox_diagonal = t[9].cast<double>();
  m.offset_normals = vector_of<float>(t[10], m.vertex_count, 3, "offset_normals");
  m.two_sided = vector_of<std::uint8_t>(t[11], triangles, 1, "two_sided");
  m.welded_vertices = t[12].cast<std::size_t>();
  m.normals_recomputed = t[13].cast<std::size_t>();
  m.folded_vertices = t[14].cast<std::size_t>();
  for (std::uint32_t i : m.triangles)
    if (i >= m.vertex_count) throw py::value_error("PreparedMesh state: a triangle index is out of range");
  return m;
}

template <class T>
py::array_t<T> shade(carray<T> transfer, carray<double> light, int threads) {
  if (transfer.ndim() != 2)
    throw py::value_error("transfer: expected shape (V, n^2), got ndim=" + std::to_string(transfer.ndim()));
  if (light.ndim() != 2 || light.shape(1) != 3 || light.shape(0) != transfer.shape(1))
    throw py::value_error("light: expected shape (" + std::to_string(transfer.shape(1)) +
                          ", 3) to match the transfer's coefficients");
  py::array_t<T> rgb({transfer.shape(0), py::ssize_t(3)});
  T* out = rgb.mutable_data();
  {
    py::gil_scoped_release release;
    shade_transfer<T>(transfer.data(), std::size_t(transfer.shape(0)), int(transfer.shape(1)), light.data(), out,
                      threads);
  }
  return rgb;
}

}  // namespace

void bind_prt(py::module_& m) {
  py::register_exception<BakeCancelled>(m, "BakeCancelled", PyExc_RuntimeError);

  py::class_<PreparedMesh>(m, "PreparedMesh", "A validated triangle mesh (see cgaprt/prt/mesh.hpp)")
      .def_readonly("vertex_count", &PreparedMesh::vertex_count)
      .def_readonly("input_face_count", &PreparedMesh::input_face_count)
      .def_readonly("degenerate_faces", &PreparedMesh::degenerate_faces)
      .def_readonly("vertices_without_normal", &PreparedMesh::vertices_without_normal)
      .def_readonly("normals_computed", &PreparedMesh::normals_computed)
      .def_readonly("welded_vertices", &PreparedMesh::welded_vertices)
      .def_readonly("normals_recomputed", &PreparedMesh::normals_recomputed)
      .def_readonly("folded_vertices", &PreparedMesh::folded_vertices)
      .def_readonly("bbox_diagonal", &PreparedMesh::bbox_diagonal)
      .def_property_readonly("triangle_count", &PreparedMesh::triangle_count)
      .def_property_readonly("normals",
                             [](py::object self) {
                               const auto& pm = self.cast<const PreparedMesh&>();
                               return view_rows(self, pm.normals.data(), pm.vertex_count, 3);
                             })
      .def_property_readonly("offset_normals",
                             [](py::object self) {
                               const auto& pm = self.cast<const PreparedMesh&>();
                               return view_rows(self, pm.offset_normals.data(), pm.vertex_count, 3);
                             })
      .def_property_readonly("two_sided",
                             [](const PreparedMesh& pm) {
                               py::array_t<bool> a(py::ssize_t(pm.two_sided.size()));
                               std::copy(pm.two_sided.begin(), pm.two_sided.end(), a.mutable_data());
                               return a;
                             })
      .def_property_readonly("positions",
                             [](py::object self) {
                               const auto& pm = self.cast<const PreparedMesh&>();
                               return view_rows(self, pm.positions.data(), pm.vertex_count, 3);
                             })
      .def_property_readonly("triangles",
                             [](const PreparedMesh& pm) {
                               py::array_t<std::int64_t> a({py::ssize_t(pm.triangle_count()), py::ssize_t(3)});
                               std::copy(pm.triangles.begin(), pm.triangles.end(), a.mutable_data());
                               return a;
                             })
      .def_property_readonly("face_ids",
                             [](const PreparedMesh& pm) {
                               py::array_t<std::int64_t> a(py::ssize_t(pm.face_ids.size()));
                               std::copy(pm.face_ids.begin(), pm.face_ids.end(), a.mutable_data());
                               return a;
                             })
      .def(py::pickle(&mesh_state, &mesh_from_state));

  m.def("prepare_mesh", &prepare, py::arg("vertices"), py::arg("faces"), py::arg("normals") = py::none(),
        py::arg("weld") = py::none(), py::arg("two_sided") = py::none(), py::arg("repair_normals") = true,
        "Validate a mesh: float32 (V, 3) vertices, int64 (F, 3) faces, optional (V, 3) normals, (V,) uint32 weld "
        "representatives, (F,) uint8 two-sided flags (cgaprt/prt/mesh.hpp MeshHints).");

  m.def("prt_bake", &bake, py::arg("mesh"), py::arg("bands"), py::arg("cs_phase"), py::arg("mode"), py::arg("samples"),
        py::arg("seed"), py::arg("bounces"), py::arg("albedo"), py::arg("ray_offset"), py::arg("threads"),
        py::arg("ray_query"), py::arg("progress"), py::arg("progress_interval"),
        "Bake transfer vectors; returns ((V, n^2) float32, stats dict). Use cgaprt.bake.");

  py::class_<PyBakeContext>(m, "BakeContext",
                            "The bake's passes over vertex ranges (cgaprt/prt/prt.hpp BakeContext); use cgaprt.cluster")
      .def(py::init<py::object, int, bool, const std::string&, std::size_t, std::uint64_t, int, py::object, double, int,
                    const std::string&>(),
           py::arg("mesh"), py::arg("bands"), py::arg("cs_phase"), py::arg("mode"), py::arg("samples"), py::arg("seed"),
           py::arg("bounces"), py::arg("albedo"), py::arg("ray_offset"), py::arg("threads"), py::arg("ray_query"))
      .def_property_readonly("vertex_count", [](const PyBakeContext& c) { return c.ctx().vertex_count(); })
      .def_property_readonly("coeffs", [](const PyBakeContext& c) { return c.ctx().coeffs(); })
      .def_property_readonly("passes", [](const PyBakeContext& c) { return c.ctx().passes(); })
      .def_property_readonly("threads", [](const PyBakeContext& c) { return c.ctx().threads(); })
      .def_property_readonly("ray_offset", [](const PyBakeContext& c) { return c.ctx().ray_offset(); })
      .def_property_readonly("scene_build_seconds",
                             [](const PyBakeContext& c) { return c.ctx().scene_build_seconds(); })
      .def("direct", &PyBakeContext::direct, py::arg("begin"), py::arg("end"), py::arg("progress") = py::none(),
           py::arg("progress_interval") = 4096,
           "Pass 0 of vertices [begin, end): ((end - begin, n^2) float32 rows, occlusion rays cast).")
      .def("bounce", &PyBakeContext::bounce, py::arg("begin"), py::arg("end"), py::arg("previous"),
           py::arg("progress") = py::none(), py::arg("progress_interval") = 4096,
           "A bounce of vertices [begin, end) from the previous pass's (V, n^2) transfer: (rows, intersection rays).");

  py::class_<RayScene>(m, "RayScene", "Bare Embree 3 scene of a PreparedMesh (visibility queries)")
      .def(py::init<const PreparedMesh&>(), py::arg("mesh"), py::keep_alive<1, 2>())
      .def(
          "occluded",
          [](const RayScene& s, carray<float> org, carray<float> dir, float tnear, float tfar, int threads,
             const std::string& query) {
            check_rows3(org, "origins");
            check_rows3(dir, "directions");
            if (org.shape(0) != dir.shape(0)) throw py::value_error("origins and directions differ in length");
            const RayQuery q = ray_query_from_string(query);
            py::array_t<bool> out(org.shape(0));
            auto* o = reinterpret_cast<std::uint8_t*>(out.mutable_data());
            py::gil_scoped_release release;
            s.occluded(org.data(), dir.data(), std::size_t(org.shape(0)), tnear, tfar, o, threads, q);
            return out;
          },
          py::arg("origins"), py::arg("directions"), py::arg("tnear") = 0.0f,
          py::arg("tfar") = std::numeric_limits<float>::infinity(), py::arg("threads") = 0, py::arg("query") = "stream")
      .def(
          "intersect",
          [](const RayScene& s, carray<float> org, carray<float> dir, float tnear, float tfar, int threads,
             const std::string& query) {
            const RayQuery q = ray_query_from_string(query);
            check_rows3(org, "origins");
            check_rows3(dir, "directions");
            if (org.shape(0) != dir.shape(0)) throw py::value_error("origins and directions differ in length");
            const py::ssize_t n = org.shape(0);
            py::array_t<std::int64_t> prim(n);
            py::array_t<float> t(n), u(n), v(n);
            auto* pp = prim.mutable_data();
            auto *tp = t.mutable_data(), *up = u.mutable_data(), *vp = v.mutable_data();
            {
              py::gil_scoped_release release;
              s.intersect(org.data(), dir.data(), std::size_t(n), tnear, tfar, pp, tp, up, vp, threads, q);
            }
            return py::make_tuple(prim, t, u, v);
          },
          py::arg("origins"), py::arg("directions"), py::arg("tnear") = 0.0f,
          py::arg("tfar") = std::numeric_limits<float>::infinity(), py::arg("threads") = 0,
          py::arg("query") = "stream");

  m.def("prt_shade", &shade<float>, py::arg("transfer").noconvert(), py::arg("light"), py::arg("threads") = 0);
  m.def("prt_shade", &shade<double>, py::arg("transfer"), py::arg("light"), py::arg("threads") = 0,
        "rgb[v] = sum_i transfer[v, i] * light[i, :]; float32 transfer stays float32.");
}

}  // namespace cgaprt::python
