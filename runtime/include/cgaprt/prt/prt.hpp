// File: runtime/include/cgaprt/prt/prt.hpp
// Purpose: PRT precompute for diffuse surfaces (the paper's equations 23-25; Sloan, Kautz and Snyder 2002)
// with Embree 3 visibility, and batched shading from transfer vectors.
//
// Conventions (every function here):
// - SH: real orthonormal, flat index l(l+1)+m, z-up; cs_phase=false: no Condon-Shortley phase (the
//   default), cs_phase=true: with it (odd m negated). Transfer and light coefficients must use the
//   same convention; the generated kernel cgaprt::kernels::sh_eval_batch supplies the SH values.
// - Transfer normalisation: T_v[i] = (rho_v / pi) * integral V_v(w) max(N_v . w, 0) Y_i(w) dw
//   (+ interreflected terms), so the exit radiance is rgb_v = sum_i T_v[i] * L[i] with L the light's SH
//   coefficients (radiance). The albedo rho and the Lambert 1/pi are INSIDE T; a uniform unit radiance
//   (L_0 = sqrt(4 pi), others 0) gives rgb = rho for an unoccluded vertex.
// - Monte Carlo: one stratified sample set (stratified_sphere_samples(samples, seed), weights 4 pi / N)
//   shared by all vertices; a vertex casts rays only for the samples with N . w > 0. Results are
//   deterministic for a given seed; each vertex's result does not depend on the thread count.
// - Ray origin: p + ray_offset * E, E = PreparedMesh::offset_normals (the faces' area-weighted normal
//   over the vertex's weld group, unfolded to lie in front of all its faces), tnear = 0, tfar = +inf.
//   The offset (default 1e-4 times the mesh's bounding-box diagonal) keeps rays from starting on the
//   triangles that meet at the vertex; it is reported in BakeStats. The hemisphere and the cosine are
//   the shading normal N's (PreparedMesh::normals).
// - Interreflection: a bounce ray that hits the front of a triangle (its winding normal faces the ray)
//   gathers the previous pass's transfer interpolated there; a hit on the back gathers the same when
//   the triangle is two-sided (PreparedMesh::two_sided: a face of an open surface, whose back shows its
//   front's transfer) and nothing otherwise (inside a closed surface, which no light reaches).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cgaprt/prt/mesh.hpp"

namespace cgaprt {

enum class TransferMode {
  unshadowed,      // V = 1: the clamped cosine lobe only
  shadowed,        // V from Embree occlusion rays
  interreflected,  // shadowed + `bounces` diffuse bounces gathered at the rays' hit points
};
TransferMode transfer_mode_from_string(const std::string& name);  // throws std::invalid_argument
const char* to_string(TransferMode mode);

// How rays are handed to Embree (all give the same answers; speed differs, see bench/bench_bake.py).
// stream (rtcOccluded1M / rtcIntersect1M with the incoherent flag, one vertex's hemisphere per call) is
// the default: it was the fastest, and the coherent flag made streams slower (docs/benchmarks.md).
enum class RayQuery { single, packet4, packet8, packet16, stream };
RayQuery ray_query_from_string(const std::string& name);  // "single", "packet4", ..., "stream"
const char* to_string(RayQuery query);

// Thrown by bake_transfer when the progress callback returns false; `out` is then incomplete.
class BakeCancelled : public std::runtime_error {
 public:
  BakeCancelled() : std::runtime_error("PRT bake cancelled") {}
};

// progress(done, total): done units of total (vertex_count per pass; passes = 1, or 1 + bounces for
// interreflected). Called from worker threads, never two at a time, about every progress_interval
// units, and once at the end with done == total. Return false to cancel the bake.
using BakeProgress = std::function<bool(std::size_t done, std::size_t total)>;

struct BakeOptions {
  int bands = 3;          // transfer has bands^2 coefficients per vertex
  bool cs_phase = false;  // SH convention of the transfer (see above)
  TransferMode mode = TransferMode::unshadowed;
  std::size_t samples = 1024;                // stratified sphere samples (the whole sphere)
  std::uint64_t seed = 0;                    // seed of the sample set
  int bounces = 1;                           // interreflected only: indirect bounces (>= 0)
  float albedo = 1.0f;                       // rho for every vertex, unless albedo_per_vertex is set
  const float* albedo_per_vertex = nullptr;  // [vertex_count], finite and >= 0
  double ray_offset = -1.0;                  // < 0: 1e-4 * bounding-box diagonal
  int threads = 0;                           // 0: default_thread_count()
  RayQuery query = RayQuery::stream;
  BakeProgress progress;  // may be empty
  std::size_t progress_interval = 4096;
};

struct BakeStats {
  std::size_t occlusion_rays = 0;     // rays cast with rtcOccluded* (direct visibility)
  std::size_t intersection_rays = 0;  // rays cast with rtcIntersect* (one set per bounce)
  double seconds = 0.0;               // wall time of bake_transfer, scene build included
  double scene_build_seconds = 0.0;
  double ray_offset = 0.0;  // the offset actually used
  int threads = 0;
  int passes = 0;
};

// Bakes transfer vectors into out[vertex_count][bands^2] (row-major float32). Throws
// std::invalid_argument for bad options (bands outside [1, kernels::max_bands], samples == 0, negative
// bounces, negative or non-finite albedo) and BakeCancelled when cancelled. Vertices with a zero normal
// get zero transfer. It is BakeContext(mesh, options).direct over all vertices, then `passes() - 1`
// bounce passes each fed the previous pass's transfer, summed in float32 in pass order:
// out = T0 + T1 + ... (T0 first, each pass added to the running sum).
BakeStats bake_transfer(const PreparedMesh& mesh, const BakeOptions& options, float* out);

// The bake's passes over vertex ranges, for callers that split the work across processes or machines
// (cgaprt.cluster): every vertex's row depends only on its own rays and, for a bounce, on the previous
// pass's transfer of all vertices, so any split of [0, vertex_count) gives the rows bake_transfer gives.
// Built once (validation as bake_transfer, the sample set, the Embree scene unless unshadowed), then
// direct / bounce may be called from several threads at once. `mesh` and options.albedo_per_vertex
// must outlive the context; options.progress is not used (each call takes its own).
class BakeContext {
 public:
  BakeContext(const PreparedMesh& mesh, const BakeOptions& options);
  ~BakeContext();
  BakeContext(const BakeContext&) = delete;
  BakeContext& operator=(const BakeContext&) = delete;

  std::size_t vertex_count() const;
  int coeffs() const;        // bands^2
  int passes() const;        // 1, or 1 + bounces for interreflected
  int threads() const;       // threads each call uses
  float ray_offset() const;  // the offset actually used
  double scene_build_seconds() const;

  // Pass 0 (direct transfer) of vertices [begin, end) into out[end - begin][coeffs]; returns the
  // occlusion rays cast. progress(done, total) counts the range's vertices (as BakeOptions::progress).
  std::size_t direct(std::size_t begin, std::size_t end, float* out, const BakeProgress& progress = {}) const;
  // A bounce pass (interreflected only) of vertices [begin, end): previous = the previous pass's
  // transfer of ALL vertices [vertex_count][coeffs] (T0 for the first bounce, not the running sum);
  // returns the intersection rays cast.
  std::size_t bounce(std::size_t begin, std::size_t end, const float* previous, float* out,
                     const BakeProgress& progress = {}) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// A bare Embree 3 scene of a mesh's kept triangles, for visibility queries by tests and benchmarks.
class RayScene {
 public:
  explicit RayScene(const PreparedMesh& mesh);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // out[i] = 1 when the segment org_i + t dir_i, t in [tnear, tfar], hits a triangle, else 0.
  // org, dir: [n][3]. Rays are split over `threads` threads.
  void occluded(const float* org, const float* dir, std::size_t n, float tnear, float tfar, std::uint8_t* out,
                int threads = 0, RayQuery query = RayQuery::stream) const;
  // Closest hit: prim[i] = index of the kept triangle (PreparedMesh::triangles) or -1, t, and Embree's
  // barycentrics (hit = (1 - u - v) v0 + u v1 + v v2).
  void intersect(const float* org, const float* dir, std::size_t n, float tnear, float tfar, std::int64_t* prim,
                 float* t, float* u, float* v, int threads = 0, RayQuery query = RayQuery::stream) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// rgb[v][c] = sum_i transfer[v][i] * light[i][c] for c = 0, 1, 2 (light row-major [coeffs][3], in the
// transfer's SH convention). Parallel over vertices. T is float or double.
template <class T>
void shade_transfer(const T* transfer, std::size_t vertex_count, int coeffs, const double* light, T* rgb,
                    int threads = 0);

}  // namespace cgaprt
