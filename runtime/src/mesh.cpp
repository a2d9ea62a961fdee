// File: runtime/src/mesh.cpp
// Purpose: mesh validation, degenerate-face removal, area-weighted normals over weld groups and the
// directions rays leave the vertices along (see mesh.hpp).
#include "cgaprt/prt/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cgaprt {
namespace {

void cross_d(const float* a, const float* b, const float* c, double out[3]) {
  const double e1[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const double e2[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  out[0] = e1[1] * e2[2] - e1[2] * e2[1];
  out[1] = e1[2] * e2[0] - e1[0] * e2[2];
  out[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

std::size_t normalize_rows(std::vector<double>& acc, float* out, std::size_t n) {
  std::size_t zero = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const double* a = &acc[3 * v];
    const double len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (len > 0.0 && std::isfinite(len)) {
      for (int k = 0; k < 3; ++k) out[3 * v + k] = float(a[k] / len);
    } else {
      for (int k = 0; k < 3; ++k) out[3 * v + k] = 0.0f;
      ++zero;
    }
  }
  return zero;
}

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

bool normalize3(double* a) {
  const double len = std::sqrt(dot3(a, a));
  if (!(len > 0.0) || !std::isfinite(len)) return false;
  for (int k = 0; k < 3; ++k) a[k] /= len;
  return true;
}

// The direction rays leave a vertex along: `d` (its faces' normal) moved towards the unit normals `u` of
// the faces it points behind (dot <= 0), until it is in front of all of them. Returns false when it was
// in front already. Where 16 steps do not get it in front (a face folded right back over the others,
// normals nearly opposite) `d` is left as it was: no direction is in front of both.
bool unfold(double d[3], const std::vector<double>& u, const std::uint32_t* faces, std::size_t count) {
  constexpr double kMargin = 0.25;  // the dot product a step aims at with the worst face
  const double given[3] = {d[0], d[1], d[2]};
  for (int step = 0; step <= 16; ++step) {
    std::size_t worst = count;
    double worst_dot = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      const double c = dot3(d, &u[3 * faces[i]]);
      if (c <= worst_dot) worst_dot = c, worst = i;
    }
    if (worst == count) return step > 0;
    if (step == 16) break;
    const double* w = &u[3 * faces[worst]];
    for (int k = 0; k < 3; ++k) d[k] += (kMargin - worst_dot) * w[k];
    normalize3(d);
  }
  for (int k = 0; k < 3; ++k) d[k] = given[k];
  return true;
}

}  // namespace

std::size_t area_weighted_normals(const float* vertices, std::size_t vertex_count, const std::uint32_t* triangles,
                                  std::size_t triangle_count, float* out) {
  // The cross product's length is twice the triangle area, so summing raw cross products weights each
  // face normal by its area (float64 so that large meshes do not lose small faces).
  std::vector<double> acc(3 * vertex_count, 0.0);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const std::uint32_t* f = triangles + 3 * t;
    double c[3];
    cross_d(vertices + 3 * f[0], vertices + 3 * f[1], vertices + 3 * f[2], c);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) acc[3 * f[k] + j] += c[j];
  }
  return normalize_rows(acc, out, vertex_count);
}

PreparedMesh prepare_mesh(const float* vertices, std::size_t vertex_count, const std::int64_t* faces,
                          std::size_t face_count, const float* normals, const MeshHints& hints) {
  if (vertex_count == 0) throw std::invalid_argument("vertices: the mesh has no vertices");
  if (face_count == 0) throw std::invalid_argument("faces: the mesh has no faces");
  if (vertex_count >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("vertices: " + std::to_string(vertex_count) + " vertices exceed the 2^32 - 1 limit");
  PreparedMesh m;
  m.vertex_count = vertex_count;
  m.input_face_count = face_count;
  m.positions.assign(vertices, vertices + 3 * vertex_count);
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (std::size_t v = 0; v < vertex_count; ++v)
    for (int k = 0; k < 3; ++k) {
      const float x = vertices[3 * v + k];
      if (!std::isfinite(x))
        throw std::invalid_argument("vertices: vertex " + std::to_string(v) + " has a non-finite coordinate (" +
                                    std::to_string(x) + ")");
      lo[k] = std::min(lo[k], double(x));
      hi[k] = std::max(hi[k], double(x));
    }
  m.bbox_diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                              (hi[2] - lo[2]) * (hi[2] - lo[2]));

  // Weld groups: group[v] is v's representative; members counts each group's vertices.
  std::vector<std::uint32_t> group(vertex_count), members(vertex_count, 0);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const std::uint32_t g = hints.weld ? hints.weld[v] : std::uint32_t(v);
    if (g >= vertex_count || (hints.weld && hints.weld[g] != g))
      throw std::invalid_argument("weld: vertex " + std::to_string(v) + " maps to " + std::to_string(g) +
                                  ", not a representative in [0, " + std::to_string(vertex_count) + ")");
    group[v] = g;
    ++members[g];
  }
  for (std::size_t v = 0; v < vertex_count; ++v) m.welded_vertices += members[group[v]] > 1 ? 1 : 0;

  m.triangles.reserve(3 * face_count);
  m.face_ids.reserve(face_count);
  // per vertex: sum of its faces' cross products (length 2 * area: area-weighted); per triangle: unit normal
  std::vector<double> acc(3 * vertex_count, 0.0), unit;
  for (std::size_t f = 0; f < face_count; ++f) {
    const std::int64_t* idx = faces + 3 * f;
    for (int k = 0; k < 3; ++k)
      if (idx[k] < 0 || std::uint64_t(idx[k]) >= vertex_count)
        throw std::invalid_argument("faces: face " + std::to_string(f) + " has index " + std::to_string(idx[k]) +
                                    ", outside [0, " + std::to_string(vertex_count) + ")");
    if (idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2]) {
      ++m.degenerate_faces;
      continue;
    }
    double c[3];
    cross_d(vertices + 3 * idx[0], vertices + 3 * idx[1], vertices + 3 * idx[2], c);
    if (c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0) {
      ++m.degenerate_faces;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      m.triangles.push_back(std::uint32_t(idx[k]));
      for (int j = 0; j < 3; ++j) acc[3 * idx[k] + j] += c[j];
    }
    normalize3(c);
    unit.insert(unit.end(), c, c + 3);
    m.face_ids.push_back(std::uint32_t(f));
    m.two_sided.push_back(hints.two_sided && hints.two_sided[f] ? 1 : 0);
  }
  if (m.triangles.empty())
    throw std::invalid_argument("faces: all " + std::to_string(face_count) +
                                " faces are degenerate (repeated indices or zero area)");

  // The members of each weld group (CSR), and each vertex's own unit normal.
  std::vector<std::size_t> first(vertex_count + 1, 0);
  for (std::size_t v = 0; v < vertex_count; ++v) ++first[group[v] + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) first[v + 1] += first[v];
  std::vector<std::uint32_t> member(vertex_count);
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for (std::size_t v = 0; v < vertex_count; ++v) member[fill[group[v]]++] = std::uint32_t(v);
  }
  std::vector<double> own(acc);
  for (std::size_t v = 0; v < vertex_count; ++v) normalize3(&own[3 * v]);

  // The faces' normal of a vertex: the sum over the copies of its group whose own normals are within
  // kSmoothSeam of its own (a UV seam on a smooth surface); copies at a sharper angle (a hard edge split
  // on purpose, as a flat-shaded cube's corners) keep apart. float64, so that large meshes lose no faces.
  constexpr double kSmoothSeam = 0.5;  // cos 60 degrees
  std::vector<double> face_normal(3 * vertex_count, 0.0);
  std::vector<std::uint8_t> has_face_normal(vertex_count, 0);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    double* n = &face_normal[3 * v];
    for (std::size_t i = first[group[v]]; i < first[group[v] + 1]; ++i) {
      const std::uint32_t u = member[i];
      if (dot3(&own[3 * u], &own[3 * v]) >= kSmoothSeam)
        for (int k = 0; k < 3; ++k) n[k] += acc[3 * u + k];
    }
    has_face_normal[v] = normalize3(n) ? 1 : 0;
    if (!has_face_normal[v]) n[0] = n[1] = n[2] = 0.0;
  }

  m.normals.resize(3 * vertex_count);
  if (normals) {
    for (std::size_t v = 0; v < vertex_count; ++v) {
      double n[3];
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(normals[3 * v + k]))
          throw std::invalid_argument("normals: normal " + std::to_string(v) + " has a non-finite component");
        n[k] = normals[3 * v + k];
      }
      const bool ok = normalize3(n);
      if (hints.repair_normals && has_face_normal[v] && (!ok || dot3(n, &face_normal[3 * v]) <= 0.0)) {
        for (int k = 0; k < 3; ++k) n[k] = face_normal[3 * v + k];
        ++m.normals_recomputed;
      } else if (!ok) {
        n[0] = n[1] = n[2] = 0.0;
      }
      for (int k = 0; k < 3; ++k) m.normals[3 * v + k] = float(n[k]);
    }
  } else {
    for (std::size_t i = 0; i < 3 * vertex_count; ++i) m.normals[i] = float(face_normal[i]);
    m.normals_computed = true;
  }
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (m.normals[3 * v] == 0.0f && m.normals[3 * v + 1] == 0.0f && m.normals[3 * v + 2] == 0.0f)
      ++m.vertices_without_normal;

  // The kept triangles of each group (CSR), then the offset directions, unfolded where needed.
  std::vector<std::size_t> start(vertex_count + 1, 0);
  for (std::uint32_t i : m.triangles) ++start[group[i] + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> incident(m.triangles.size());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) incident[fill[group[m.triangles[t]]]++] = std::uint32_t(t / 3);
  }
  m.offset_normals.assign(3 * vertex_count, 0.0f);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const std::uint32_t g = group[v];
    double d[3] = {0.0, 0.0, 0.0};  // the whole group's faces' normal: rays leave a hard edge between its sides
    for (std::size_t i = first[g]; i < first[g + 1]; ++i)
      for (int k = 0; k < 3; ++k) d[k] += acc[3 * member[i] + k];
    if (!normalize3(d)) continue;
    if (unfold(d, unit, incident.data() + start[g], start[g + 1] - start[g])) ++m.folded_vertices;
    for (int k = 0; k < 3; ++k) m.offset_normals[3 * v + k] = float(d[k]);
  }
  return m;
}

}  // namespace cgaprt
