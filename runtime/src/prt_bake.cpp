// File: runtime/src/prt_bake.cpp
// Purpose: the PRT bake (prt.hpp): unshadowed, shadowed and interreflected diffuse transfer per vertex;
// BakeContext runs the passes over vertex ranges and bake_transfer is that context run over all vertices.
//
// Estimator (stratified Monte Carlo, weights w_j = 4 pi / N, samples s_j shared by all vertices):
//   direct:  T0_v[i] = (rho_v / pi) sum_j w_j V_v(s_j) max(N_v . s_j, 0) Y_i(s_j)
//   bounce b: Tb_v[i] = (rho_v / pi) sum_j w_j [s_j blocked, hit seen] max(N_v . s_j, 0) T(b-1)(hit_j)[i]
//   result:  T_v = T0_v + T1_v + ... + Tk_v       (Sloan, Kautz and Snyder 2002, Section 5)
// T(b-1)(hit) is the previous bounce's transfer interpolated with Embree's barycentrics. Which side of the
// hit triangle the ray sees is decided by its geometric (winding) normal, not the interpolated vertex
// normals: those tilt away from the faces at concave vertices and made rays that hit a neighbouring
// face's front count as back-face hits (the energy the white furnace test found missing). A front hit
// is always seen; a back hit is seen only on a two-sided triangle (an open surface: its back shows the
// front's transfer); on a closed surface a back hit means the ray travels inside it: it sees nothing
// (it still blocks). Rays leave from p + offset * offset_normal (mesh.hpp), not along the shading normal.
// Self-hits: a ray's hit on a two-sided face of its own vertex closer than the offset (within 2 * offset
// of the vertex) does not count; the ray goes on past it. Such hits happen where the vertex's faces bend
// back past the offset point (a fin, a face doubled into a sheet, a fold of an open scan): there they
// were most of the rays and gathered the vertex's own transfer at zero distance (the scanned dragon's
// dark vertices). On a closed surface the face in front of the ray is the surface (passing it sent the
// bunny's folded vertices' rays inside the body), so one-sided faces always count. Only vertices with a
// two-sided face at more than ~26 degrees to their offset direction are checked (kSelfHitCheck: every
// self-hit ray measured on the dragons is at such a vertex); their direct pass then uses intersection
// rays instead of occlusion rays.
// Bounce passes cast the same rays every time (same origins, sample directions and self-hit re-casts), so
// the first bounce keeps each vertex's seen hits (triangle, barycentrics, weight) and later bounces gather
// from them without tracing: the same sums in the same order, bit for bit. A nearly closed cavity of a
// scan (the dragon's: 0.1% of directions leave it) needs hundreds of bounces, which this makes cheap.
// The ray counts stay those of the estimate (one set per bounce) so that they do not depend on which
// context or worker traced a vertex first. Up to kMaxCachedHits hits are kept; beyond, vertices re-trace.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <string>

#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/rotation/parallel.hpp"
#include "cgaprt/prt/sphere_samples.hpp"
#include "prt_embree.hpp"

namespace cgaprt {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kBlock = 64;     // vertices handed to a thread at a time (dynamic load balance)
constexpr double kSelfHitCheck = 0.9;  // check self-hits at vertices with a face whose unit normal . E < this
constexpr int kSelfHitRecasts = 4;     // own faces a ray may pass before its hit counts
constexpr std::size_t kMaxCachedHits = std::size_t(1) << 27;  // 2 GiB of CachedHit at most

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The shared sample set: float directions (Embree rays are float) and SH values Y[j][i].
struct SampleTable {
  std::size_t count = 0;
  int coeffs = 0;
  std::vector<float> x, y, z, w, sh;
};

SampleTable make_sample_table(int bands, bool cs_phase, std::size_t samples, std::uint64_t seed) {
  const SphereSamples s = stratified_sphere_samples(samples, seed);
  SampleTable t;
  t.count = s.size();
  t.coeffs = bands * bands;
  std::vector<double> sh(t.count * std::size_t(t.coeffs));
  kernels::sh_eval_batch<double>(bands, cs_phase, t.count, s.x.data(), s.y.data(), s.z.data(), sh.data());
  t.x.assign(s.x.begin(), s.x.end());
  t.y.assign(s.y.begin(), s.y.end());
  t.z.assign(s.z.begin(), s.z.end());
  t.w.assign(s.weight.begin(), s.weight.end());
  t.sh.assign(sh.begin(), sh.end());
  return t;
}

// A bounce ray's seen hit: triangle, barycentrics of corners 1 and 2, and its weight rho / pi * w * cos.
struct CachedHit {
  std::uint32_t prim;
  float w1, w2, c;
};

// Per-thread scratch, sized once.
struct Scratch {
  std::vector<std::uint32_t> idx;  // hemisphere sample indices of the current vertex
  std::vector<float> cosine;       // N . s_j for those samples
  std::vector<std::uint8_t> occ;
  std::vector<std::int64_t> prim;
  std::vector<float> t, u, v;
  std::vector<float> acc;
  std::vector<CachedHit> hits;  // the current vertex's seen hits in a bounce pass
  detail::RayScratch rays;
  std::size_t occlusion_rays = 0, intersection_rays = 0;
  explicit Scratch(std::size_t samples, int coeffs)
      : idx(samples), cosine(samples), occ(samples), prim(samples), t(samples), u(samples), v(samples), acc(coeffs) {
    hits.reserve(samples);
  }
};

std::size_t select_hemisphere(const SampleTable& st, const float n[3], Scratch& s) {
  std::size_t count = 0;
  for (std::size_t j = 0; j < st.count; ++j) {
    const float d = n[0] * st.x[j] + n[1] * st.y[j] + n[2] * st.z[j];
    if (d > 0.0f) {
      s.idx[count] = std::uint32_t(j);
      s.cosine[count] = d;
      ++count;
    }
  }
  return count;
}

std::vector<float> triangle_normals(const PreparedMesh& mesh) {
  std::vector<float> out(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const float* a = mesh.positions.data() + 3 * mesh.triangles[3 * t];
    const float* b = mesh.positions.data() + 3 * mesh.triangles[3 * t + 1];
    const float* c = mesh.positions.data() + 3 * mesh.triangles[3 * t + 2];
    const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    out[3 * t] = e1[1] * e2[2] - e1[2] * e2[1];
    out[3 * t + 1] = e1[2] * e2[0] - e1[0] * e2[2];
    out[3 * t + 2] = e1[0] * e2[1] - e1[1] * e2[0];
  }
  return out;
}

void validate(const PreparedMesh& mesh, const BakeOptions& o) {
  if (o.bands < 1 || o.bands > kernels::max_bands)
    throw std::invalid_argument("bands: " + std::to_string(o.bands) + " is outside [1, " +
                                std::to_string(kernels::max_bands) + "] (the committed SH kernels)");
  if (o.samples == 0) throw std::invalid_argument("samples: must be positive, got 0");
  if (o.bounces < 0) throw std::invalid_argument("bounces: must be >= 0, got " + std::to_string(o.bounces));
  if (!std::isfinite(o.albedo) || o.albedo < 0.0f)
    throw std::invalid_argument("albedo: must be finite and >= 0, got " + std::to_string(o.albedo));
  if (o.albedo_per_vertex)
    for (std::size_t v = 0; v < mesh.vertex_count; ++v)
      if (!std::isfinite(o.albedo_per_vertex[v]) || o.albedo_per_vertex[v] < 0.0f)
        throw std::invalid_argument("albedo: vertex " + std::to_string(v) + " has albedo " +
                                    std::to_string(o.albedo_per_vertex[v]) + " (must be finite and >= 0)");
  if (!std::isfinite(o.ray_offset)) throw std::invalid_argument("ray_offset: must be finite");
  if (mesh.normals.size() != 3 * mesh.vertex_count || mesh.positions.size() != 3 * mesh.vertex_count ||
      mesh.offset_normals.size() != 3 * mesh.vertex_count || mesh.two_sided.size() != mesh.triangle_count())
    throw std::invalid_argument("mesh: positions/normals do not match vertex_count (use prepare_mesh)");
}

// Progress, cancellation and the first callback error, shared by the worker threads of one pass.
class Progress {
 public:
  Progress(const BakeProgress& cb, std::size_t interval, std::size_t total)
      : cb_(cb), interval_(std::max<std::size_t>(1, interval)), total_(total) {}
  bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }
  void add(std::size_t n) {
    const std::size_t after = done_.fetch_add(n) + n;
    if (!cb_ || after / interval_ == (after - n) / interval_ || after >= total_) return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (lock.owns_lock()) call(after);
  }
  void finish() {
    if (cb_ && !cancelled()) {
      std::lock_guard<std::mutex> lock(mutex_);
      call(total_);
    }
  }
  void rethrow_if_cancelled() {
    if (error_) std::rethrow_exception(error_);
    if (cancelled()) throw BakeCancelled();
  }

 private:
  void call(std::size_t done) {  // mutex held
    if (cancelled()) return;
    try {
      if (!cb_(done, total_)) cancel_ = true;
    } catch (...) {
      if (!error_) error_ = std::current_exception();
      cancel_ = true;
    }
  }
  const BakeProgress& cb_;
  std::size_t interval_, total_;
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> cancel_{false};
  std::mutex mutex_;
  std::exception_ptr error_;
};

}  // namespace

struct BakeContext::Impl {
  const PreparedMesh& mesh;
  BakeOptions opt;
  int nc = 0, threads = 0, passes = 1;
  bool traced = false;
  float offset = 0.0f;
  double scene_build_seconds = 0.0;
  SampleTable st;
  std::unique_ptr<RayScene> scene;
  std::vector<float> face_normals;            // per kept triangle, cross(b - a, c - a): which side a ray hits
  std::vector<std::uint8_t> check_self_hits;  // per vertex: its faces bend away from its offset direction
  // The bounce hit cache (file comment), one slot per vertex, written once by the thread that claims it:
  // state 0 untried, 1 claimed and not kept (over kMaxCachedHits), 2 kept in hit_cache[v].
  mutable std::vector<std::vector<CachedHit>> hit_cache;
  mutable std::vector<std::size_t> cached_rays;  // the rays vertex v's bounce cast
  mutable std::unique_ptr<std::atomic<std::uint8_t>[]> cache_state;
  mutable std::atomic<std::size_t> cached_hits{0};

  Impl(const PreparedMesh& m, const BakeOptions& o) : mesh(m), opt(o) {
    validate(mesh, opt);
    opt.progress = nullptr;
    nc = opt.bands * opt.bands;
    threads = opt.threads > 0 ? opt.threads : default_thread_count();
    traced = opt.mode != TransferMode::unshadowed;
    passes = 1 + (opt.mode == TransferMode::interreflected ? opt.bounces : 0);
    offset = float(opt.ray_offset >= 0.0 ? opt.ray_offset : 1e-4 * mesh.bbox_diagonal);
    st = make_sample_table(opt.bands, opt.cs_phase, opt.samples, opt.seed);
    if (traced) {
      const auto t0 = std::chrono::steady_clock::now();
      scene = std::make_unique<RayScene>(mesh);
      scene_build_seconds = seconds_since(t0);
    }
    if (traced) face_normals = triangle_normals(mesh);  // which side a ray hits; self-hit checks
    if (traced) check_self_hits = self_hit_vertices();
    if (passes > 2) {  // a second bounce reuses the first's hits
      hit_cache.resize(mesh.vertex_count);
      cached_rays.assign(mesh.vertex_count, 0);
      cache_state.reset(new std::atomic<std::uint8_t>[mesh.vertex_count]);
      for (std::size_t v = 0; v < mesh.vertex_count; ++v) cache_state[v].store(0, std::memory_order_relaxed);
    }
  }

  // Vertices whose rays may hit one of their own faces within the offset: some face of the vertex has
  // a unit normal at dot < kSelfHitCheck with the vertex's offset direction (a flat fan never does).
  std::vector<std::uint8_t> self_hit_vertices() const {
    std::vector<std::uint8_t> out(mesh.vertex_count, 0);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      if (!mesh.two_sided[t]) continue;  // a closed surface's own face in front of a ray does block it
      const float* g = face_normals.data() + 3 * t;
      const double len = std::sqrt(double(g[0]) * g[0] + double(g[1]) * g[1] + double(g[2]) * g[2]);
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = mesh.triangles[3 * t + std::size_t(c)];
        const float* e = mesh.offset_normals.data() + 3 * std::size_t(v);
        const double d = double(e[0]) * g[0] + double(e[1]) * g[1] + double(e[2]) * g[2];
        if (!(d >= kSelfHitCheck * len)) out[v] = 1;
      }
    }
    return out;
  }

  bool own_face(std::size_t v, std::int64_t prim) const {
    const std::uint32_t* f = mesh.triangles.data() + 3 * std::size_t(prim);
    return f[0] == v || f[1] == v || f[2] == v;
  }

  // The self-hit rule (file comment): a hit on a face of vertex v closer than the offset is passed and
  // the ray traced on from just beyond it (at most kSelfHitRecasts times; single rays, few of them).
  void pass_self_hits(std::size_t v, std::size_t count, Scratch& s) const {
    const float* p = mesh.positions.data() + 3 * v;
    const float* e = mesh.offset_normals.data() + 3 * v;
    const float o[3] = {p[0] + offset * e[0], p[1] + offset * e[1], p[2] + offset * e[2]};
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (std::size_t k = 0; k < count; ++k) {
      for (int r = 0; r < kSelfHitRecasts && s.prim[k] >= 0 && s.t[k] < offset && own_face(v, s.prim[k]) &&
                      mesh.two_sided[std::size_t(s.prim[k])];
           ++r) {
        const std::uint32_t j = s.idx[k];
        const float d[3] = {st.x[j], st.y[j], st.z[j]};
        RTCRayHit rh;
        detail::fill_ray1(rh.ray, o, d, s.t[k] + 0.01f * offset, std::numeric_limits<float>::infinity());
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene->impl().scene, &ctx, &rh);
        ++s.intersection_rays;
        const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        s.prim[k] = hit ? std::int64_t(rh.hit.primID) : -1;
        s.t[k] = hit ? rh.ray.tfar : std::numeric_limits<float>::infinity();
      }
    }
  }

  float albedo(std::size_t v) const { return opt.albedo_per_vertex ? opt.albedo_per_vertex[v] : opt.albedo; }

  // Runs fn(v, row, scratch) for every vertex of [begin, end) on `threads` threads, blocks of kBlock
  // taken dynamically; row = out + (v - begin) * nc. Each vertex's result depends only on its own rays,
  // so any schedule and any range split give identical rows. Returns the rays cast.
  template <class Fn>
  std::size_t run_pass(std::size_t begin, std::size_t end, float* out, const BakeProgress& cb, Fn&& fn) const {
    if (begin > end || end > mesh.vertex_count)
      throw std::invalid_argument("vertex range [" + std::to_string(begin) + ", " + std::to_string(end) +
                                  ") is not inside [0, " + std::to_string(mesh.vertex_count) + ")");
    Progress progress(cb, opt.progress_interval, end - begin);
    std::atomic<std::size_t> next{begin}, rays{0};
    parallel_for(std::size_t(threads), threads, [&](std::size_t, std::size_t, int) {
      Scratch s(st.count, nc);
      for (;;) {
        if (progress.cancelled()) break;
        const std::size_t b = next.fetch_add(kBlock);
        if (b >= end) break;
        const std::size_t e = std::min(end, b + kBlock);
        for (std::size_t v = b; v < e; ++v) fn(v, out + (v - begin) * std::size_t(nc), s);
        progress.add(e - b);
      }
      rays += s.occlusion_rays + s.intersection_rays;
    });
    progress.finish();
    progress.rethrow_if_cancelled();
    return rays.load();
  }

  // Ray k of vertex v: the selected sample direction s.idx[k], from p + offset * offset_normal
  // (in front of every face around the vertex, mesh.hpp), for both the direct pass and the bounces.
  auto hemisphere_rays(std::size_t v, const Scratch& s) const {
    const float* p = mesh.positions.data() + 3 * v;
    const float* e = mesh.offset_normals.data() + 3 * v;
    const float ox = p[0] + offset * e[0], oy = p[1] + offset * e[1], oz = p[2] + offset * e[2];
    return [this, &s, ox, oy, oz](std::size_t k, float org[3], float dir[3]) {
      const std::uint32_t j = s.idx[k];
      org[0] = ox;
      org[1] = oy;
      org[2] = oz;
      dir[0] = st.x[j];
      dir[1] = st.y[j];
      dir[2] = st.z[j];
    };
  }

  // Pass 0: direct transfer with (shadowed) or without (unshadowed) visibility.
  void direct_vertex(std::size_t v, float* T, Scratch& s) const {
    std::fill(T, T + nc, 0.0f);
    const float* n = mesh.normals.data() + 3 * v;
    const float rho = albedo(v);
    if (rho == 0.0f || (n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f)) return;
    const std::size_t count = select_hemisphere(st, n, s);
    if (traced && check_self_hits[v]) {
      detail::intersect_batch(scene->impl().scene, count, 0.0f, std::numeric_limits<float>::infinity(), opt.query,
                              hemisphere_rays(v, s), s.prim.data(), s.t.data(), s.u.data(), s.v.data(),
                              s.rays.stream_hits);
      s.occlusion_rays += count;
      pass_self_hits(v, count, s);
      for (std::size_t k = 0; k < count; ++k) s.occ[k] = s.prim[k] >= 0 ? 1 : 0;
    } else if (traced) {
      detail::occluded_batch(scene->impl().scene, count, 0.0f, std::numeric_limits<float>::infinity(), opt.query,
                             hemisphere_rays(v, s), s.occ.data(), s.rays);
      s.occlusion_rays += count;
    } else {
      std::fill(s.occ.begin(), s.occ.begin() + std::ptrdiff_t(count), std::uint8_t(0));
    }
    const float scale = float(double(rho) / kPi);
    for (std::size_t k = 0; k < count; ++k) {
      if (s.occ[k]) continue;
      const std::uint32_t j = s.idx[k];
      const float c = scale * st.w[j] * s.cosine[k];
      const float* y = st.sh.data() + std::size_t(j) * std::size_t(nc);
      for (int i = 0; i < nc; ++i) T[i] += c * y[i];
    }
  }

  // Barycentrics (w1, w2) of the hit of vertex v's ray along sample j on triangle f, recomputed here
  // (Moller-Trumbore in double, clamped into the triangle) rather than taken from Embree: Embree's u, v
  // come from approximate-reciprocal instructions whose last bits differ between CPUs (AMD, Intel,
  // emulators), while these depend only on which triangle was hit (docs/portability.md).
  void hit_barycentrics(std::size_t v, std::uint32_t j, const std::uint32_t* f, float& w1, float& w2) const {
    const float* p = mesh.positions.data() + 3 * v;
    const float* e = mesh.offset_normals.data() + 3 * v;
    const double o[3] = {double(p[0] + offset * e[0]), double(p[1] + offset * e[1]), double(p[2] + offset * e[2])};
    const double d[3] = {st.x[j], st.y[j], st.z[j]};
    const float* q0 = mesh.positions.data() + 3 * std::size_t(f[0]);
    const float* q1 = mesh.positions.data() + 3 * std::size_t(f[1]);
    const float* q2 = mesh.positions.data() + 3 * std::size_t(f[2]);
    double e1[3], e2[3], tv[3];
    for (int c = 0; c < 3; ++c) {
      e1[c] = double(q1[c]) - q0[c];
      e2[c] = double(q2[c]) - q0[c];
      tv[c] = o[c] - q0[c];
    }
    const double pv[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
    const double qv[3] = {tv[1] * e1[2] - tv[2] * e1[1], tv[2] * e1[0] - tv[0] * e1[2], tv[0] * e1[1] - tv[1] * e1[0]};
    const double det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
    double b1 = 0.0, b2 = 0.0;
    if (det != 0.0) {
      b1 = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) / det;
      b2 = (d[0] * qv[0] + d[1] * qv[1] + d[2] * qv[2]) / det;
    }
    b1 = std::min(std::max(b1, 0.0), 1.0);
    b2 = std::min(std::max(b2, 0.0), 1.0 - b1);
    w1 = float(b1);
    w2 = float(b2);
  }

  // A bounce: gather the previous pass's transfer at the hit points of the blocked rays (traced, or kept
  // from this vertex's first bounce).
  void bounce_vertex(std::size_t v, const float* prev, float* T, Scratch& s) const {
    std::fill(T, T + nc, 0.0f);
    const float* n = mesh.normals.data() + 3 * v;
    const float rho = albedo(v);
    if (rho == 0.0f || (n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f)) return;
    if (cache_state && cache_state[v].load(std::memory_order_acquire) == 2) {
      s.intersection_rays += cached_rays[v];
      gather(hit_cache[v], prev, T);
      return;
    }
    const std::size_t rays_before = s.intersection_rays;
    trace_bounce(v, rho, s);
    gather(s.hits, prev, T);
    std::uint8_t untried = 0;
    if (cache_state && cache_state[v].compare_exchange_strong(untried, 1, std::memory_order_acq_rel)) {
      if (cached_hits.fetch_add(s.hits.size()) + s.hits.size() > kMaxCachedHits) return;  // stays 1
      hit_cache[v].assign(s.hits.begin(), s.hits.end());
      cached_rays[v] = s.intersection_rays - rays_before;
      cache_state[v].store(2, std::memory_order_release);
    }
  }

  // Vertex v's bounce rays: their seen hits, in ray order, into s.hits.
  void trace_bounce(std::size_t v, float rho, Scratch& s) const {
    const std::size_t count = select_hemisphere(st, mesh.normals.data() + 3 * v, s);
    detail::intersect_batch(scene->impl().scene, count, 0.0f, std::numeric_limits<float>::infinity(), opt.query,
                            hemisphere_rays(v, s), s.prim.data(), s.t.data(), s.u.data(), s.v.data(),
                            s.rays.stream_hits);
    s.intersection_rays += count;
    if (check_self_hits[v]) pass_self_hits(v, count, s);
    const float scale = float(double(rho) / kPi);
    s.hits.clear();
    for (std::size_t k = 0; k < count; ++k) {
      if (s.prim[k] < 0) continue;
      const std::uint32_t j = s.idx[k];
      const std::size_t h = std::size_t(s.prim[k]);
      const float* g = face_normals.data() + 3 * h;
      const bool back = g[0] * st.x[j] + g[1] * st.y[j] + g[2] * st.z[j] > 0.0f;
      if (back && !mesh.two_sided[h]) continue;
      CachedHit hit{std::uint32_t(h), 0.0f, 0.0f, scale * st.w[j] * s.cosine[k]};
      hit_barycentrics(v, j, mesh.triangles.data() + 3 * h, hit.w1, hit.w2);
      s.hits.push_back(hit);
    }
  }

  // T += sum over hits of c * (the previous pass's transfer interpolated at the hit).
  void gather(const std::vector<CachedHit>& hits, const float* prev, float* T) const {
    for (const CachedHit& hit : hits) {
      const std::uint32_t* f = mesh.triangles.data() + 3 * std::size_t(hit.prim);
      const float w0 = 1.0f - hit.w1 - hit.w2;
      const float* t0 = prev + std::size_t(f[0]) * std::size_t(nc);
      const float* t1 = prev + std::size_t(f[1]) * std::size_t(nc);
      const float* t2 = prev + std::size_t(f[2]) * std::size_t(nc);
      for (int i = 0; i < nc; ++i) T[i] += hit.c * (w0 * t0[i] + hit.w1 * t1[i] + hit.w2 * t2[i]);
    }
  }
};

BakeContext::BakeContext(const PreparedMesh& mesh, const BakeOptions& options)
    : impl_(std::make_unique<Impl>(mesh, options)) {}
BakeContext::~BakeContext() = default;

std::size_t BakeContext::vertex_count() const { return impl_->mesh.vertex_count; }
int BakeContext::coeffs() const { return impl_->nc; }
int BakeContext::passes() const { return impl_->passes; }
int BakeContext::threads() const { return impl_->threads; }
float BakeContext::ray_offset() const { return impl_->offset; }
double BakeContext::scene_build_seconds() const { return impl_->scene_build_seconds; }

std::size_t BakeContext::direct(std::size_t begin, std::size_t end, float* out, const BakeProgress& progress) const {
  const Impl& c = *impl_;
  return c.run_pass(begin, end, out, progress, [&](std::size_t v, float* T, Scratch& s) { c.direct_vertex(v, T, s); });
}

std::size_t BakeContext::bounce(std::size_t begin, std::size_t end, const float* previous, float* out,
                                const BakeProgress& progress) const {
  const Impl& c = *impl_;
  if (c.opt.mode != TransferMode::interreflected)
    throw std::invalid_argument(std::string("bounce: the bake's mode is ") + to_string(c.opt.mode) +
                                ", bounces need 'interreflected'");
  return c.run_pass(begin, end, out, progress,
                    [&](std::size_t v, float* T, Scratch& s) { c.bounce_vertex(v, previous, T, s); });
}

BakeStats bake_transfer(const PreparedMesh& mesh, const BakeOptions& opt, float* out) {
  const auto t_start = std::chrono::steady_clock::now();
  const BakeContext ctx(mesh, opt);
  BakeStats stats;
  stats.threads = ctx.threads();
  stats.passes = ctx.passes();
  stats.ray_offset = ctx.ray_offset();
  stats.scene_build_seconds = ctx.scene_build_seconds();
  const std::size_t nv = mesh.vertex_count, n = nv * std::size_t(ctx.coeffs());
  // Progress over all passes: pass p's vertex d is unit p * nv + d of passes * nv.
  auto pass_progress = [&](int pass) -> BakeProgress {
    if (!opt.progress) return {};
    return [&opt, nv, pass, total = nv * std::size_t(stats.passes)](std::size_t d, std::size_t) {
      return opt.progress(std::size_t(pass) * nv + d, total);
    };
  };
  stats.occlusion_rays = ctx.direct(0, nv, out, pass_progress(0));
  if (stats.passes > 1) {
    std::vector<float> prev(out, out + n), cur(n);
    for (int b = 1; b < stats.passes; ++b) {
      stats.intersection_rays += ctx.bounce(0, nv, prev.data(), cur.data(), pass_progress(b));
      for (std::size_t i = 0; i < n; ++i) out[i] += cur[i];
      prev.swap(cur);
    }
  }
  stats.seconds = seconds_since(t_start);
  return stats;
}

}  // namespace cgaprt
