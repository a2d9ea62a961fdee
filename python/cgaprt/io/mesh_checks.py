"""The checks a bake runs on a mesh before tracing it, and their repairs (trimesh's functions).

Every check runs on the *welded* mesh: vertices at one position (the copies a UV or normal seam
makes) are one vertex there, so that a seam neither splits the surface nor counts as a boundary.

- seams: vertices sharing a position with another (to trimesh's merge tolerance, 1e-8). Repair:
  the bake welds them for its normals and ray origins (one normal per position unless the copies'
  faces meet at more than 60 degrees, a hard edge; cgaprt/prt/mesh.hpp MeshHints.weld); the transfer
  keeps one row per user vertex, and rays are traced against the user's triangles, whose edges meet
  at the seam's shared positions.
- winding: faces wound against their neighbours across a shared edge. Repair:
  ``trimesh.repair.fix_winding``, then ``fix_inversion`` (a closed mesh's faces point outwards); the
  bake uses the fixed faces, the transfer's mesh hash stays that of the user's faces.
- degenerate faces (a repeated index, zero area): the bake skips them (prepare_mesh counts them).
- duplicate faces: the corners of an earlier face in either winding (a face doubled back to back,
  whose two normals cancel at its vertices). Repair: dropped, the first kept.
- open surfaces: faces of a connected piece with an edge not shared by exactly two faces. Their
  back is two-sided in the bake (a ray hitting it sees the front's transfer); the back of a closed
  piece is its unlit inside.
- normals: a given normal that is zero or points against its faces (dot with their area-weighted
  normal <= 0) is recomputed from the faces; a vertex used by no face has no normal (zero transfer);
  a vertex whose normal points behind one of its faces (a fold) has its ray origin moved in front of
  them (cgaprt/prt/mesh.hpp offset_normals).

``repair=False`` reports the same checks but bakes the mesh as given: no weld, the user's winding,
given normals as they are (a zero normal gives zero transfer). Open surfaces are two-sided either
way:
that is what a back face returns, not a repair.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _core

__all__ = ["MeshChecks", "surface_checks", "prepare", "report_lines"]


@dataclass(frozen=True)
class MeshChecks:
    """What the checks found and what the bake is to use (faces, weld map, two-sided faces)."""

    faces: (
        np.ndarray
    )  # (F', 3) int64: the faces the bake traces (the user's, or repaired: winding, duplicates)
    weld: np.ndarray | None  # (V,) uint32 representative per vertex, None without repair
    two_sided: np.ndarray  # (F',) uint8: 1 for a face of an open surface
    seam_vertices: int
    winding_consistent: (
        bool  # every shared edge is traversed in opposite directions by its two faces
    )
    flipped_faces: (
        int  # faces trimesh's repair turns (to agree with their neighbours, then outwards)
    )
    duplicate_faces: int  # faces with the corners of an earlier face (repair: dropped)
    open_faces: int
    repaired: bool


def _orientation_flipped(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """(F,) bool: face i of `after` has the opposite cyclic order of face i of `before` (same
    corners)."""
    same = np.zeros(len(before), bool)
    for shift in range(3):
        same |= np.all(np.roll(before, shift, axis=1) == after, axis=1)
    return ~same


def surface_checks(
    vertices: np.ndarray, faces: np.ndarray, repair: bool = True
) -> MeshChecks | None:
    """Runs the surface checks of this module (seams, winding, duplicates, open surfaces) on float32
    (V, 3) vertices and int64 (F, 3) faces (shapes checked by as_mesh_arrays; the values by
    prepare_mesh, and on the command line by cgaprt.io.mesh.checked_mesh) and returns what the bake
    needs (see the module docstring); None for a mesh that
    prepare_mesh refuses (a face index out of range, a non-finite vertex), which names the
    problem."""
    import trimesh

    v = np.asarray(vertices, dtype=np.float64)
    if faces.min() < 0 or faces.max() >= len(v) or not np.isfinite(v).all():
        return None
    first, inverse = trimesh.grouping.unique_rows(
        v
    )  # positions equal to trimesh's merge tolerance (1e-8)
    weld = first[inverse].astype(np.uint32)  # each vertex's first copy at its position
    seam_vertices = int(len(v) - len(first))
    welded_faces = weld[faces].astype(np.int64)
    keep = np.flatnonzero(
        (welded_faces[:, 0] != welded_faces[:, 1])
        & (welded_faces[:, 1] != welded_faces[:, 2])
        & (welded_faces[:, 0] != welded_faces[:, 2])
    )
    # duplicates: the same three corners as an earlier face, in either winding (a face doubled back
    # to back)
    first_face, same = trimesh.grouping.unique_rows(np.sort(welded_faces[keep], axis=1))
    duplicate = np.ones(len(keep), bool)
    duplicate[first_face] = False
    checked = keep[~duplicate]
    welded = trimesh.Trimesh(v, welded_faces[checked], process=False, validate=False)
    winding_consistent = bool(welded.is_winding_consistent)

    trimesh.repair.fix_winding(
        welded
    )  # in place; the connectivity below does not depend on the winding
    trimesh.repair.fix_inversion(welded)
    flip = np.zeros(len(faces), bool)
    flip[checked] = _orientation_flipped(welded_faces[checked], welded.faces)

    # open pieces: an edge not shared by exactly two faces opens its whole connected piece
    edges = np.sort(welded.edges, axis=1)
    edge_id = trimesh.grouping.unique_rows(edges)[1]
    face_open = np.any((np.bincount(edge_id)[edge_id] != 2).reshape(-1, 3), axis=1)
    pieces = trimesh.graph.connected_components(
        welded.face_adjacency, nodes=np.arange(len(checked)), min_len=1
    )
    open_piece = np.zeros(len(checked), bool)
    for piece in pieces:
        if face_open[piece].any():
            open_piece[piece] = True
    two_sided = np.zeros(len(faces), np.uint8)
    two_sided[checked] = open_piece
    two_sided[keep] = two_sided[keep[first_face[same]]]  # a duplicate is as the face it repeats

    baked = np.array(faces, dtype=np.int64, copy=True)
    if repair:
        baked[flip] = baked[flip][:, ::-1]
        rest = np.setdiff1d(
            np.arange(len(faces)), keep[duplicate]
        )  # a duplicate is dropped, its first kept
        baked, two_sided = baked[rest], two_sided[rest]
    return MeshChecks(
        faces=np.ascontiguousarray(baked),
        weld=weld if repair else None,
        two_sided=np.ascontiguousarray(two_sided),
        seam_vertices=seam_vertices,
        winding_consistent=winding_consistent,
        flipped_faces=int(flip.sum()),
        duplicate_faces=int(duplicate.sum()),
        open_faces=int(two_sided.sum()),
        repaired=bool(repair),
    )


def prepare(
    vertices: np.ndarray, faces: np.ndarray, normals: np.ndarray | None, repair: bool = True
):
    """(MeshChecks, _core.PreparedMesh): the checks, then the mesh as the bake traces it (the one
    place
    both are made, for the bake and for glTF export's normals). Arrays as as_mesh_arrays returns
    them."""
    checks = surface_checks(vertices, faces, repair=repair)
    if checks is None:
        _core.prepare_mesh(vertices, faces, normals)  # raises, naming the bad index or coordinate
    return checks, _core.prepare_mesh(
        vertices,
        checks.faces,
        normals,
        weld=checks.weld,
        two_sided=checks.two_sided,
        repair_normals=repair,
    )


def report_lines(info: dict) -> list[str]:
    """One line per check, from a transfer's metadata as cgaprt.bake writes it (``mesh_checks`` and
    the
    top-level ``degenerate_faces``, ``normals``, ``vertices_without_normal``)."""
    if "mesh_checks" not in info:
        return []
    c = {
        **info["mesh_checks"],
        **{k: info[k] for k in ("degenerate_faces", "normals", "vertices_without_normal")},
    }
    fix = c["repaired"]

    def n(count, one, many):
        return f"{count} {one if count == 1 else many}"

    flipped = c["flipped_faces"]
    winding = "consistent" if c["winding_consistent"] else "inconsistent"
    if flipped:
        winding += f"; {n(flipped, 'face', 'faces')} " + (
            "flipped for the bake (to agree with their neighbours and face outwards)"
            if fix
            else "would be flipped (--no-repair: baked as given)"
        )
    normals = (
        "computed from the faces (area-weighted)" if c["normals"] == "computed" else "from the file"
    )
    if c["normals_recomputed"]:
        normals += (
            "; "
            f"{n(c['normals_recomputed'], 'zero or flipped normal', 'zero or flipped normals')} "
            "recomputed from the faces"
        )
    return [
        f"seams: {n(c['seam_vertices'], 'vertex shares', 'vertices share')} a position with "
        "another vertex"
        + ("; welded for normals and ray origins" if fix and c["seam_vertices"] else ""),
        f"winding: {winding}",
        f"degenerate faces: {c['degenerate_faces']} (skipped)",
        f"duplicate faces: {c['duplicate_faces']}"
        + (
            (" (dropped, the first of each kept)" if fix else " (baked as given: --no-repair)")
            if c["duplicate_faces"]
            else ""
        ),
        f"open surfaces: {n(c['open_faces'], 'face', 'faces')} (two-sided: a ray hitting the back "
        "sees the front's transfer)",
        f"normals: {normals}",
        f"vertices without a normal: {c['vertices_without_normal']} (zero transfer)",
        f"folded vertices: {c['folded_vertices']} (normal behind one of their faces: rays leave in "
        "front of them instead)",
    ]
