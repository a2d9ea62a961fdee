"""Triangle meshes for the PRT bake: loading (trimesh; glTF by cgaprt.io.gltf_read), validation and
identity hashes.

A mesh is three numpy arrays: vertices (V, 3) float32, faces (F, 3) int64 (counter-clockwise seen
from outside when cgaprt computes the normals), and optional vertex normals (V, 3) float32. The
transfer of a bake is per vertex, in this vertex order, so loading never reorders or merges
vertices (trimesh's ``process=False``), except for STL files, which store every triangle with its
own three corners and are merged (trimesh ``merge_vertices``) so that the surface is connected.

Scenes (glTF with several meshes and node transforms, multi-object OBJ) are flattened into one
mesh in world space, so that every part shadows the others in a bake; ``Mesh.parts`` records where
each geometry instance went (its name, its vertex and face ranges and its node's world matrix), so
a transfer can be split per mesh and ``export`` can write the nodes back.

Vertex normals from the file are kept when trimesh reports them (OBJ ``vn``, PLY ``nx ny nz``) or
the glTF file has them (``NORMAL``); otherwise ``normals`` is None and the bake computes
area-weighted normals.

Colours (``Mesh.colours``, (V, 3) float32 linear RGB in [0, 1], the albedo ``cgaprt bake --albedo
file`` bakes): glTF ``COLOR_0`` (linear by the specification; alpha dropped) times the primitive's
material ``baseColorFactor`` (gltf_read); OBJ and PLY 8-bit vertex colours as trimesh reads them,
sRGB-decoded. A part without colours in a file with some is white; a file with none gives None.

glTF and GLB files are read by cgaprt's own strict and bounded reader (gltf_read: every accessor,
buffer and node checked, external buffers only from regular files beside the file, sparse
accessors applied, a memory budget before allocating); trimesh reads OBJ, PLY, STL and OFF.
"""

from __future__ import annotations

import dataclasses
import gzip
import hashlib
import io
import os
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.conventions import UP_AXES, z_up_from_y_up
from . import gltf_read

__all__ = [
    "Mesh",
    "MeshPart",
    "load_mesh",
    "mesh_hash",
    "as_mesh_arrays",
    "checked_mesh",
    "to_z_up",
    "default_up",
]

_TRIMESH_TYPES = {"obj", "ply", "stl", "off"}
_GLTF_TYPES = {"glb", "gltf"}  # read by gltf_read
_MESH_TYPES = _TRIMESH_TYPES | _GLTF_TYPES
MAX_GZ_BYTES = 4 << 30  # a gzip bomb is refused once this much is decompressed


@dataclass(frozen=True)
class MeshPart:
    """One geometry instance of a scene file inside the flattened Mesh: vertices
    [vertex_start, vertex_start + vertex_count) and faces [face_start, face_start + face_count);
    ``matrix`` is its node's world transform (4x4, row-major, applied to the file's local
    vertices)."""

    name: str
    vertex_start: int
    vertex_count: int
    face_start: int
    face_count: int
    matrix: tuple  # 16 floats, row-major

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "vertex_start": self.vertex_start,
            "vertex_count": self.vertex_count,
            "face_start": self.face_start,
            "face_count": self.face_count,
            "matrix": list(self.matrix),
        }

    @classmethod
    def from_dict(cls, d: dict) -> "MeshPart":
        return cls(
            str(d["name"]),
            int(d["vertex_start"]),
            int(d["vertex_count"]),
            int(d["face_start"]),
            int(d["face_count"]),
            tuple(float(v) for v in d["matrix"]),
        )


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh: the one mesh type of cgaprt (load_mesh, the built-in meshes of
    cgaprt.apps.assets,
    the command line's mesh arguments). ``normals`` is None when the file had none (the bake
    computes
    them). load_mesh gives float32 vertices and normals and int64 faces; the built-in meshes are
    float64 with int32 faces (the bake and mesh_hash convert)."""

    vertices: np.ndarray  # (V, 3) float32 (load_mesh) or float64
    faces: np.ndarray  # (F, 3) int64 (load_mesh) or int32
    normals: np.ndarray | None = None  # (V, 3) or None
    source: str | None = None  # the file it came from
    parts: tuple = ()  # MeshPart per geometry instance of a scene file (empty for a single mesh)
    up: str = (
        "z"  # the file's up axis; "y": vertices and normals were turned z-up (load_mesh(up="y"))
    )
    # (V, 3) float32 linear RGB albedo in [0, 1] from the file (module docstring), or None
    colours: np.ndarray | None = None

    @property
    def vertex_count(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def hash(self) -> str:
        """mesh_hash(vertices, faces): identifies the mesh a transfer file belongs to."""
        return mesh_hash(self.vertices, self.faces)


def mesh_hash(vertices, faces) -> str:
    """``"sha256:<hex>"`` of the vertices as little-endian float32 (V, 3) C-order bytes followed by
    the
    faces as little-endian int64 (F, 3) bytes. Normals are not part of it (same surface, same
    hash)."""
    v = np.ascontiguousarray(vertices, dtype="<f4")
    f = np.ascontiguousarray(faces, dtype="<i8")
    h = hashlib.sha256()
    h.update(b"cgaprt-mesh-v1")
    h.update(np.asarray(v.shape, dtype="<i8").tobytes())
    h.update(v.tobytes())
    h.update(np.asarray(f.shape, dtype="<i8").tobytes())
    h.update(f.tobytes())
    return "sha256:" + h.hexdigest()


def checked_mesh(vertices, faces, normals=None, what: str = "mesh") -> Mesh:
    """A Mesh of float64 vertices, int64 faces and float64 normals (or None) after checking every
    value
    (the command line's check of a mesh it reads): vertices (V, 3), V > 0, finite; faces (F, 3)
    triangles,
    F > 0, integers (integral floats accepted) in range; normals finite of the vertices' shape.
    ValueError
    starting with `what` otherwise. (as_mesh_arrays below is the bake's shape and dtype check.)"""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or v.shape[0] == 0:
        raise ValueError(f"{what}: vertices must have shape (V, 3) with V > 0, got {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or f.shape[0] == 0:
        raise ValueError(f"{what}: faces must be triangles, shape (F, 3) with F > 0, got {f.shape}")
    if not np.issubdtype(f.dtype, np.integer):
        if not np.all(np.isfinite(f)) or np.any(f != np.round(f)):
            raise ValueError(f"{what}: face indices must be integers")
        f = f.astype(np.int64)
    if f.min() < 0 or f.max() >= len(v):
        raise ValueError(
            f"{what}: face indices out of range: found {int(f.min())}..{int(f.max())}, mesh has "
            f"{len(v)} vertices"
        )
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{what}: vertices contain NaN or infinite coordinates")
    n = None
    if normals is not None:
        n = np.asarray(normals, dtype=np.float64)
        if n.shape != v.shape or not np.all(np.isfinite(n)):
            raise ValueError(f"{what}: normals must be finite with shape {v.shape}, got {n.shape}")
    return Mesh(v, f.astype(np.int64), n)


def to_z_up(mesh: Mesh, up: str) -> Mesh:
    """The mesh in cgaprt's z-up frame (the frame of the light's SH) from a file whose up axis is
    `up`:
    "z" returns it unchanged; a y-up mesh (OBJ, PLY and glTF files usually are) is rotated +90
    degrees
    about x, (x, y, z) -> (x, -z, y) (conventions.z_up_from_y_up), vertices and normals."""
    if up == "z":
        return mesh
    if up not in UP_AXES:
        raise ValueError(f"up axis must be {' or '.join(map(repr, UP_AXES))}, got {up!r}")
    normals = None if mesh.normals is None else z_up_from_y_up(np.asarray(mesh.normals))
    return dataclasses.replace(
        mesh, vertices=z_up_from_y_up(np.asarray(mesh.vertices)), normals=normals, up=up
    )


def as_mesh_arrays(vertices, faces, normals=None):
    """Checks shapes and dtypes and returns (float32 vertices, int64 faces, float32 normals or
    None),
    C-contiguous (no copy when they already are). Value checks (NaN, index range) happen in C++."""
    if isinstance(vertices, Mesh):
        if faces is not None:
            raise ValueError("faces: pass either a Mesh or (vertices, faces), not both")
        vertices, faces, normals = (
            vertices.vertices,
            vertices.faces,
            (normals if normals is not None else vertices.normals),
        )
    if faces is None:
        raise ValueError("faces: missing (pass the (F, 3) triangle indices, or a cgaprt.Mesh)")
    v = np.asarray(vertices)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(f"vertices: expected shape (V, 3), got {v.shape}")
    if not np.issubdtype(v.dtype, np.floating) and not np.issubdtype(v.dtype, np.integer):
        raise ValueError(f"vertices: expected a float array, got dtype {v.dtype}")
    if v.shape[0] == 0:
        raise ValueError("vertices: the mesh has no vertices")
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces: expected shape (F, 3) triangle indices, got {f.shape}")
    if f.shape[0] == 0:
        raise ValueError("faces: the mesh has no faces")
    if not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"faces: expected an integer array, got dtype {f.dtype}")
    v = np.ascontiguousarray(v, dtype=np.float32)
    f = np.ascontiguousarray(f, dtype=np.int64)
    n = None
    if normals is not None:
        n = np.asarray(normals)
        if n.shape != v.shape:
            raise ValueError(f"normals: expected shape {v.shape} (one per vertex), got {n.shape}")
        n = np.ascontiguousarray(n, dtype=np.float32)
    return v, f, n


def _read(path: Path) -> tuple[io.BytesIO, str]:
    """File bytes and the file type; ``.gz`` is decompressed here (the readers need the inner
    type)."""
    name = path.name.lower()
    if name.endswith(".gz"):
        inner = Path(name[:-3]).suffix.lstrip(".")
        try:
            chunks, size = [], 0
            with gzip.open(path, "rb") as fh:  # in chunks: read(n) would allocate n bytes up front
                while size <= MAX_GZ_BYTES and (chunk := fh.read(1 << 20)):
                    chunks.append(chunk)
                    size += len(chunk)
            data = b"".join(chunks)
        except (OSError, EOFError, zlib.error) as exc:
            raise ValueError(f"{path}: not a readable gzip file ({exc})") from None
        if len(data) > MAX_GZ_BYTES:
            raise ValueError(
                f"{path}: decompresses to more than {MAX_GZ_BYTES >> 30} GiB (the most cgaprt "
                "reads)"
            )
    else:
        inner = path.suffix.lower().lstrip(".")
        data = path.read_bytes()
    if inner not in _MESH_TYPES:
        raise ValueError(
            f"{path}: unsupported mesh file type '{inner or '(none)'}' "
            f"(supported: {', '.join(sorted(_MESH_TYPES))}, optionally .gz)"
        )
    if inner in ("obj", "off"):
        try:
            data.decode("utf-8")
        except UnicodeDecodeError:
            # Text formats in another encoding: trimesh would guess it with charset_normalizer (not
            # installed) and fail on that; latin-1 maps every byte, and the parser judges the rest.
            data = data.decode("latin-1").encode("utf-8")
    return io.BytesIO(data), inner


def _parts(loaded, merge: bool = False):
    """(vertices, faces, normals or None, transform, node name or None) per triangle geometry of
    what trimesh loaded; `merge`: merge_vertices first (STL)."""
    import trimesh

    def arrays(geom, transform, name):
        if merge:
            geom.merge_vertices()
        # Normals from the file live in trimesh's cache; a computed fallback would not be the
        # file's.
        n = geom._cache["vertex_normals"] if "vertex_normals" in geom._cache else None
        return geom.vertices, geom.faces, n, transform, name, _vertex_colours(geom)

    if isinstance(loaded, trimesh.Trimesh):
        yield arrays(loaded, np.eye(4), None)
        return
    if isinstance(loaded, trimesh.Scene):
        for node in loaded.graph.nodes_geometry:
            transform, geom_name = loaded.graph[node]
            geom = loaded.geometry[geom_name]
            if isinstance(geom, trimesh.Trimesh):
                yield arrays(geom, np.asarray(transform, dtype=np.float64), str(node))
        return


def _vertex_colours(geom) -> np.ndarray | None:
    """trimesh's 8-bit vertex colours (OBJ, PLY) as linear RGB: they are display values, so the
    sRGB transfer function is undone (IEC 61966-2-1)."""
    if getattr(geom.visual, "kind", None) != "vertex":
        return None
    c = np.asarray(geom.visual.vertex_colors, dtype=np.float64)[:, :3] / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _trimesh_parts(path: Path, fh: io.BytesIO, file_type: str) -> list:
    import trimesh

    try:
        loaded = trimesh.load(fh, file_type=file_type, process=False)
    except Exception as exc:  # trimesh raises many types; name the file
        raise ValueError(
            f"{path}: trimesh could not read it as {file_type}: {exc or type(exc).__name__}"
        ) from exc
    return list(_parts(loaded, merge=file_type == "stl"))


def _gltf_parts(path: Path, fh: io.BytesIO) -> list:
    return [
        (g.positions, g.faces, g.normals, g.matrix, g.name, g.colours)
        for g in gltf_read.read_scene(fh.getvalue(), path)
    ]


def _check_ply_counts(path: Path, data: bytes, vertices: int, faces: int) -> None:
    """A PLY header declares its element counts; trimesh reads a cut-off ASCII file without
    complaint, so fewer vertices or faces than declared is refused here (truncated or corrupt)."""
    end = data.find(b"end_header")
    declared = {}
    for line in data[: max(end, 0)].decode("ascii", "replace").splitlines():
        words = line.split()
        if len(words) == 3 and words[0] == "element" and words[2].isdigit():
            declared[words[1]] = int(words[2])
    if declared.get("vertex", vertices) != vertices or faces < declared.get("face", 0):
        raise ValueError(
            f"{path}: the header declares {declared.get('vertex')} vertices and "
            f"{declared.get('face', 0)} faces, "
            f"the file holds {vertices} and {faces}: truncated or corrupt"
        )


def default_up(path) -> str:
    """The up axis assumed when none is given, by `load_mesh` and `cgaprt bake` alike: "y" for
    glTF (y-up by its specification), "z" (cgaprt's frame, kept as stored) for every other file."""
    name = os.fspath(path).lower()
    return "y" if name.endswith((".glb", ".gltf", ".glb.gz", ".gltf.gz")) else "z"


def _check_geometry(path: Path, v: np.ndarray, f: np.ndarray) -> None:
    """What trimesh returns for a malformed file (2-D vertices, NaN, faces past the vertex list)."""
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(
            f"{path}: vertices have shape {v.shape}, expected (V, 3) (a vertex lacks a coordinate?)"
        )
    if not np.isfinite(v).all():
        bad = int(np.flatnonzero(~np.isfinite(v).all(axis=1))[0])
        raise ValueError(f"{path}: vertex {bad} is not finite ({v[bad].tolist()})")
    if f.size and (f.ndim != 2 or f.shape[1] != 3):
        raise ValueError(f"{path}: faces have shape {f.shape}, expected (F, 3) triangles")
    if f.size and (f.min() < 0 or f.max() >= len(v)):
        raise ValueError(
            f"{path}: a face refers to vertex {int(f.max() if f.max() >= len(v) else f.min())}, "
            f"the file has vertices 0..{len(v) - 1}"
        )


def load_mesh(path, up: str | None = None) -> Mesh:
    """Loads OBJ, PLY, STL, OFF, glTF/GLB (optionally gzipped, e.g. ``dragon.ply.gz``) as a Mesh.

    up: the file's up axis, exactly as ``cgaprt bake --up``: "z" keeps the coordinates as stored;
    "y" turns vertices and normals into cgaprt's z-up frame (+90 degrees about x,
    conventions.z_up_from_y_up); None (default) is `default_up(path)`: "y" for glTF, else "z".
    So ``bake(load_mesh(p, up=...))`` bakes the mesh `cgaprt bake p --up ...` bakes (same mesh
    hash); the Mesh records ``up`` and the bake writes it to the transfer (``mesh_up``).
    Scenes (glTF, multi-object OBJ) are flattened: every triangle geometry instance is transformed
    to world space and appended in the scene graph's order (``parts`` keep the file's transforms).
    Raises FileNotFoundError for a missing file and ValueError when the file holds no triangles.
    """
    up = default_up(path) if up is None else up
    if up not in UP_AXES:
        raise ValueError(f"up: the file's up axis must be one of {UP_AXES}, got {up!r}")
    path = Path(os.fspath(path))
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such mesh file")
    fh, file_type = _read(path)
    if file_type in _GLTF_TYPES:
        parts_in = _gltf_parts(path, fh)
    else:
        parts_in = _trimesh_parts(path, fh, file_type)
    vs, fs, ns, cs, parts = [], [], [], [], []
    offset = face_offset = 0
    for geom_v, geom_f, geom_n, transform, name, geom_c in parts_in:
        v = np.asarray(geom_v, dtype=np.float64)
        f = np.asarray(geom_f)
        _check_geometry(path, v, f)
        with np.errstate(all="ignore"):
            v = v @ transform[:3, :3].T + transform[:3, 3]
        if not np.isfinite(v).all():
            raise ValueError(
                f"{path}: {name or 'the mesh'}: its vertices overflow once placed by the node "
                "transform (not finite)"
            )
        n = None
        if geom_n is not None:
            n = np.asarray(geom_n, dtype=np.float64)
            n = n @ np.linalg.inv(transform[:3, :3])  # normals transform by the inverse transpose
        vs.append(v)
        cs.append(geom_c)
        fs.append(np.asarray(f, dtype=np.int64) + offset)
        ns.append(n)
        if name is not None:
            parts.append(
                MeshPart(
                    name,
                    offset,
                    len(v),
                    face_offset,
                    len(f),
                    tuple(float(x) for x in transform.reshape(-1)),
                )
            )
        offset += len(v)
        face_offset += len(f)
    if file_type == "ply":  # before "no triangles": a cut-off file should say so
        _check_ply_counts(path, fh.getvalue(), offset, face_offset)
    if not vs or offset == 0 or sum(len(f) for f in fs) == 0:
        raise ValueError(f"{path}: no triangles in the file")
    normals = None
    if all(n is not None and len(n) == len(v) for n, v in zip(ns, vs)):
        normals = np.ascontiguousarray(np.concatenate(ns), dtype=np.float32)
    colours = None
    if any(c is not None for c in cs):  # a part without colours is white (glTF's default)
        colours = np.concatenate([np.ones((len(v), 3)) if c is None else c for c, v in zip(cs, vs)])
        colours = np.ascontiguousarray(colours, dtype=np.float32)
    vertices = np.ascontiguousarray(np.concatenate(vs), dtype=np.float32)
    if up == "y":
        vertices = np.ascontiguousarray(z_up_from_y_up(vertices))
        normals = None if normals is None else np.ascontiguousarray(z_up_from_y_up(normals))
    return Mesh(
        vertices=vertices,
        faces=np.ascontiguousarray(np.concatenate(fs), dtype=np.int64),
        normals=normals,
        source=str(path),
        parts=tuple(parts),
        up=up,
        colours=colours,
    )
