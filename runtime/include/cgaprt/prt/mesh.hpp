// File: runtime/include/cgaprt/prt/mesh.hpp
// Purpose: triangle-mesh input for the PRT bake: validation (clear errors), degenerate-triangle removal,
// area-weighted vertex normals (over welded seams), the direction rays leave each vertex along, and
// which faces are two-sided. Positions are float32 xyz, faces index triples (counter-clockwise seen from
// the side the normals point to when normals are computed here).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cgaprt {

// A mesh ready for ray tracing. Vertex order and count are the caller's (transfer vectors are per input
// vertex); only faces are filtered.
struct PreparedMesh {
  std::vector<float> positions;          // 3 * vertex_count, xyz
  std::vector<float> normals;            // 3 * vertex_count, unit length, or (0, 0, 0) where undefined
  std::vector<float> offset_normals;     // 3 * vertex_count: the unit direction rays leave the vertex along
  std::vector<std::uint32_t> triangles;  // 3 * triangle_count(), non-degenerate faces only
  std::vector<std::uint32_t> face_ids;   // input face index of each kept triangle
  std::vector<std::uint8_t> two_sided;   // per kept triangle: 1 = a ray hitting its back sees its front's transfer
  std::size_t vertex_count = 0;
  std::size_t input_face_count = 0;
  std::size_t degenerate_faces = 0;         // faces dropped: repeated index or zero area (see prepare_mesh)
  std::size_t vertices_without_normal = 0;  // zero normal: no non-degenerate face uses the vertex, or a
                                            // given normal of length 0 not repaired; such vertices get zero transfer
  std::size_t welded_vertices = 0;          // vertices sharing a weld group with another (seam copies)
  std::size_t normals_recomputed = 0;       // given normals replaced by the faces' normal (zero or flipped)
  std::size_t folded_vertices = 0;          // vertices whose faces' normal points behind one of their faces
  bool normals_computed = false;            // true when the normals are this module's area-weighted ones
  double bbox_diagonal = 0.0;               // length of the axis-aligned bounding box's diagonal
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

// What prepare_mesh may use beyond the triangles (every field optional).
struct MeshHints {
  // [vertex_count]: weld[v] = the representative of v's group (vertices at one position, e.g. the copies
  // a UV seam makes; weld[weld[v]] == weld[v]). Null: every vertex is its own group.
  const std::uint32_t* weld = nullptr;
  // [face_count]: non-zero for a face of an open surface (two-sided, see prt.hpp); null: all one-sided.
  const std::uint8_t* two_sided = nullptr;
  // Replace a given normal that is zero, or that faces against its faces (dot with their area-weighted
  // normal <= 0), by that area-weighted normal (counted in normals_recomputed).
  bool repair_normals = true;
};

// Validates and prepares a mesh. Throws std::invalid_argument, naming the argument, for: no vertices,
// no faces, a non-finite vertex coordinate, a face index outside [0, vertex_count), a non-finite normal,
// a weld index outside [0, vertex_count) or not a group's representative, or more than 2^32 - 1
// vertices. A face is degenerate (dropped and counted) when two of its indices are equal or its area is
// 0 in float64 (|cross(b - a, c - a)| == 0, i.e. collinear or coincident corners); tiny slivers stay.
// The faces' normal of a vertex is the normalised sum of the cross products of the kept faces of the
// copies in its weld group whose own such sums are within 60 degrees of its own (area-weighted face
// normals: the copies a UV seam makes on a smooth surface get one normal, the sides of a hard edge split
// on purpose keep theirs). `normals` may be null: vertex normals are then the faces' normals. Given
// normals are normalised (and repaired, see MeshHints).
// offset_normals: the normalised sum over the whole weld group (a hard edge's rays leave between its
// sides), unless it points behind a face of the group (dot with that face's
// unit normal <= 0: a fold, where p + offset * normal is inside the surface); it is then moved towards
// such faces' normals until it is in front of every face of the group (at most 16 steps, else it stays
// the faces' normal: a face folded right back over the others; either way counted in folded_vertices).
PreparedMesh prepare_mesh(const float* vertices, std::size_t vertex_count, const std::int64_t* faces,
                          std::size_t face_count, const float* normals, const MeshHints& hints = {});

// Area-weighted vertex normals of the given (non-degenerate) triangles: out[3 * vertex_count].
// Vertices no triangle uses get (0, 0, 0). Returns the number of such zero normals.
std::size_t area_weighted_normals(const float* vertices, std::size_t vertex_count, const std::uint32_t* triangles,
                                  std::size_t triangle_count, float* out);

}  // namespace cgaprt
