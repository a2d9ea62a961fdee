"""Transfer vectors and their file format.

A :class:`Transfer` is the result of a bake: ``coeffs`` (V, n^2) float32, or (V, n^2, 3) for a
coloured albedo (cgaprt.prt.colour), in the SH convention of ``info["cs_phase"]`` plus the metadata
dict ``info``. Shading is ``rgb_v = sum_i T_v[i] L[i]`` (see
cgaprt.prt.shading); the albedo and the Lambert 1/pi are inside T.

File format (``.npz``, format_version 1; a plain numpy archive, ``np.load(path)`` reads it):

- ``transfer``: (V, n^2) float32, row v = vertex v of the mesh, column i = SH index l(l+1)+m; or
  (V, n^2, 3) when metadata ``channels`` is 3: ``[v, i, c]`` is channel c (R, G, B), the order
  also written as metadata ``layout``. ``channels`` absent means 1.
- ``metadata``: 0-d unicode array holding a JSON object with at least
  ``format`` ("cgaprt-transfer"), ``format_version`` (1), ``bands``, ``cs_phase`` (false: no
  Condon-Shortley phase), ``mesh_hash`` and ``vertex_count`` (what loading and shading need);
  from a bake also ``cgaprt_version``, ``sh_basis`` (text), ``normalization`` (text),
  ``mode`` ("unshadowed" | "shadowed" | "interreflected"), ``samples``, ``sampling``
  ("stratified"), ``seed``, ``bounces`` (0 unless interreflected), ``albedo`` (a number, or
  "per-vertex" with the array below), ``face_count``, ``degenerate_faces``, ``normals``
  ("given" | "computed"), ``ray_offset``, and bake statistics (``occlusion_rays``,
  ``intersection_rays``, ``seconds``, ``threads``, ``ray_query``); ``mesh_up`` ("z" | "y"): the
  baked mesh's file was y-up and was turned into the z-up light frame first (``cgaprt bake --up
  y`` or ``load_mesh(path, up="y")``; absent means "z"). ``mesh_hash`` is cgaprt.mesh_hash of the
  mesh as baked (z-up).
- ``albedo``: (V,) float32, or (V, 3) for an RGB transfer, only when the bake used a per-vertex
  albedo.

Files are written atomically: a temporary file in the same directory, fsynced, then renamed over
the target, so a crash or a cancelled bake never leaves a partial file.
"""

from __future__ import annotations

import json
import os
import tokenize
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.conventions import bands_from_count, z_up_from_y_up
from . import atomic
from .mesh import Mesh, as_mesh_arrays, mesh_hash

__all__ = ["Transfer", "save_transfer", "load_transfer", "FORMAT_VERSION"]

FORMAT = "cgaprt-transfer"
FORMAT_VERSION = 1
# What loading and shading need: the SH layout and sign convention, and which mesh the rows belong
# to. The bake's provenance (mode, samples, seed, bounces, albedo, ...) is written by bake, not
# required.
RGB_LAYOUT = "(V, n^2, 3): vertex, SH index l(l+1)+m, channel R G B"
_REQUIRED = ("format", "format_version", "bands", "cs_phase", "mesh_hash", "vertex_count")


@dataclass(frozen=True, eq=False)
class Transfer:
    """Per-vertex transfer vectors with their metadata (see the module docstring for ``info``)."""

    coeffs: np.ndarray  # (V, n^2) float32, or (V, n^2, 3) RGB
    info: dict = field(default_factory=dict)
    albedo: np.ndarray | None = None  # (V,) or RGB (V, 3) when baked with a per-vertex albedo

    @property
    def bands(self) -> int:
        return bands_from_count(self.coeffs.shape[1], "transfer")

    @property
    def channels(self) -> int:
        """1, or 3 for an RGB transfer (coeffs (V, n^2, 3))."""
        return 3 if self.coeffs.ndim == 3 else 1

    @property
    def cs_phase(self) -> bool:
        return bool(self.info.get("cs_phase", False))

    @property
    def mode(self) -> str:
        return str(self.info.get("mode", "unknown"))

    @property
    def vertex_count(self) -> int:
        return int(self.coeffs.shape[0])

    def __array__(self, dtype=None, copy=None):
        a = self.coeffs if dtype is None else self.coeffs.astype(dtype)
        return a.copy() if copy else a

    def __repr__(self) -> str:
        return (
            f"Transfer(vertices={self.vertex_count}, bands={self.bands}, mode={self.mode!r}, "
            f"cs_phase={self.cs_phase}, samples={self.info.get('samples')})"
        )


def save_transfer(path, transfer, info: dict | None = None, mesh=None) -> Path:
    """Writes a Transfer (as bake(..., return_info=True) returns it), or a (V, n^2) array with what
    loading and shading it again need, to ``path`` atomically and returns the path. For an array:
    ``cs_phase`` (its SH sign convention) in ``info``, and the mesh it belongs to as ``mesh=`` (a
    cgaprt.Mesh or a (vertices, faces) pair; or ``info["mesh_hash"]``). A missing one is a
    ValueError naming it. The name is used as given (no ``.npz`` appended)."""
    path = Path(os.fspath(path))
    if isinstance(transfer, Transfer):
        coeffs, meta, albedo = transfer.coeffs, dict(transfer.info), transfer.albedo
        if info:
            meta.update(info)
    else:
        coeffs, meta, albedo = np.asarray(transfer), dict(info or {}), None
    if mesh is not None:
        vertices, faces = (mesh.vertices, mesh.faces) if isinstance(mesh, Mesh) else mesh
        vertices, faces, _ = as_mesh_arrays(vertices, faces)
        meta["mesh_hash"] = mesh_hash(vertices, faces)
        meta.setdefault("vertex_count", int(vertices.shape[0]))
        meta.setdefault("face_count", int(faces.shape[0]))
        if isinstance(mesh, Mesh):
            meta.setdefault("mesh_up", mesh.up)
    coeffs = np.ascontiguousarray(coeffs, dtype=np.float32)
    if not (coeffs.ndim == 2 or (coeffs.ndim == 3 and coeffs.shape[2] == 3)):
        raise ValueError(f"transfer: expected shape (V, n^2) or (V, n^2, 3), got {coeffs.shape}")
    channels = 3 if coeffs.ndim == 3 else 1
    if meta.setdefault("channels", channels) != channels:
        raise ValueError(
            f"info: says channels={meta['channels']} but the transfer is {coeffs.shape}"
        )
    if channels == 3:
        meta.setdefault("layout", RGB_LAYOUT)
    bands = bands_from_count(coeffs.shape[1], "transfer")
    meta.setdefault("format", FORMAT)
    meta.setdefault("format_version", FORMAT_VERSION)
    meta.setdefault("bands", bands)
    meta.setdefault("vertex_count", int(coeffs.shape[0]))
    missing = [k for k in _REQUIRED if k not in meta]
    if missing:
        why = {
            "cs_phase": (
                "info['cs_phase']: the SH sign convention of the array "
                "(False: no Condon-Shortley phase)"
            ),
            "mesh_hash": "mesh=: the mesh whose vertices the rows are (its hash is stored)",
        }
        raise ValueError(
            "transfer: missing metadata "
            + "; ".join(why.get(k, k) for k in missing)
            + " (or save the cgaprt.Transfer that bake(..., return_info=True) returns)"
        )
    if meta["bands"] != bands or meta["vertex_count"] != coeffs.shape[0]:
        raise ValueError(
            f"info: says bands={meta['bands']}, vertex_count={meta['vertex_count']} but the "
            f"transfer is {coeffs.shape}"
        )
    arrays = {"transfer": coeffs, "metadata": np.array(json.dumps(meta, sort_keys=True))}
    if albedo is not None:
        arrays["albedo"] = np.ascontiguousarray(albedo, dtype=np.float32)

    def write(tmp: Path) -> None:
        with open(tmp, "wb") as fh:  # a file object: savez would append .npz to a bare path
            np.savez(fh, **arrays)

    atomic.write_with(path, write)
    return path


_NPY_HEADER = {
    (1, 0): np.lib.format.read_array_header_1_0,
    (2, 0): np.lib.format.read_array_header_2_0,
}


def _read_npz(path: Path) -> dict:
    """The arrays of an .npz, each read only after its header proved plausible: a numeric or string
    dtype (no pickles) and a shape whose bytes the member really holds, so a forged header cannot
    make numpy allocate what the file does not contain."""
    arrays = {}
    try:
        with zipfile.ZipFile(path) as zf:
            for info in zf.infolist():
                if not info.filename.endswith(".npy"):
                    continue
                name = info.filename[:-4]
                with zf.open(info) as fh:
                    version = np.lib.format.read_magic(fh)
                    if version not in _NPY_HEADER:
                        raise ValueError(
                            f"{path}: array '{name}' is .npy version {version}, expected 1.0 or 2.0"
                        )
                    shape, fortran, dtype = _NPY_HEADER[version](fh)
                    if dtype.hasobject or dtype.kind not in "biufU":
                        raise ValueError(
                            f"{path}: array '{name}' has dtype {dtype}, expected numbers or text"
                        )
                    need = int(np.prod(shape, dtype=object)) * dtype.itemsize
                    data = (
                        fh.read(need + 1) if need <= info.file_size else b""
                    )  # read() grows with the data
                if len(data) != need:
                    raise ValueError(
                        f"{path}: array '{name}' declares shape {shape} ({need:,} bytes), the file "
                        "holds a different amount: truncated or corrupt"
                    )
                arrays[name] = np.frombuffer(data, dtype=dtype).reshape(
                    shape, order="F" if fortran else "C"
                )
    except (
        zipfile.BadZipFile,
        zipfile.LargeZipFile,
        OSError,
        EOFError,
        NotImplementedError,
        RuntimeError,
        zlib.error,
        SyntaxError,
        tokenize.TokenError,
        RecursionError,
    ) as exc:  # the last three: numpy's header parser
        raise ValueError(f"{path}: not a readable .npz transfer file ({exc})") from None
    except ValueError as exc:  # numpy's header parser, or ours (which already names the file)
        if str(exc).startswith(str(path)):
            raise
        raise ValueError(f"{path}: not a readable .npz transfer file ({exc})") from None
    return arrays


def load_transfer(path, mesh=None) -> Transfer:
    """Reads a transfer file. With ``mesh`` (a cgaprt.Mesh or a (vertices, faces) pair) the file's
    vertex count and mesh hash must match it, otherwise ValueError says which and how. For a bake
    made with ``--up y`` (``mesh_up`` "y") the mesh may be given as its file holds it (y-up) or
    already turned into the z-up frame."""
    path = Path(os.fspath(path))
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such transfer file")
    if not zipfile.is_zipfile(path):  # np.load would try to unpickle it and say so, confusingly
        raise ValueError(f"{path}: not a readable .npz transfer file (not a zip archive)")
    arrays = _read_npz(path)
    if "transfer" not in arrays or "metadata" not in arrays:
        raise ValueError(
            f"{path}: not a cgaprt transfer file (arrays {sorted(arrays)}, expected "
            "'transfer' and 'metadata')"
        )
    coeffs, albedo = arrays["transfer"], arrays.get("albedo")
    try:
        meta = json.loads(str(arrays["metadata"]))
    except (json.JSONDecodeError, RecursionError) as exc:
        raise ValueError(f"{path}: metadata is not valid JSON ({exc})") from None
    if not isinstance(meta, dict):
        raise ValueError(f"{path}: metadata is a JSON {type(meta).__name__}, expected an object")
    if meta.get("format") != FORMAT:
        raise ValueError(f"{path}: format is {meta.get('format')!r}, expected {FORMAT!r}")
    if int(meta.get("format_version", -1)) > FORMAT_VERSION:
        raise ValueError(
            f"{path}: format_version {meta.get('format_version')} is newer than this cgaprt "
            f"supports ({FORMAT_VERSION}); upgrade cgaprt"
        )
    missing = [k for k in _REQUIRED if k not in meta]
    if missing:
        raise ValueError(f"{path}: metadata lacks {missing}")
    if not isinstance(meta["cs_phase"], bool):  # "yes" / "false" would read as true
        raise ValueError(
            f"{path}: metadata cs_phase must be true or false, got {meta['cs_phase']!r}"
        )
    for key in ("bands", "vertex_count"):
        if (
            isinstance(meta[key], bool)
            or not isinstance(meta[key], int)
            or meta[key] < (1 if key == "bands" else 0)
        ):
            raise ValueError(
                f"{path}: metadata {key} must be a non-negative integer, got {meta[key]!r}"
            )
    channels = meta.get("channels", 1)
    if channels not in (1, 3) or isinstance(channels, bool):
        raise ValueError(f"{path}: metadata channels must be 1 or 3, got {channels!r}")
    shape = (meta["vertex_count"], meta["bands"] ** 2) + ((3,) if channels == 3 else ())
    if coeffs.shape != shape:
        raise ValueError(
            f"{path}: transfer array {coeffs.shape} does not match its metadata "
            f"(vertex_count={meta['vertex_count']}, bands={meta['bands']}, channels={channels})"
        )
    if channels == 3 and meta.get("layout", RGB_LAYOUT) != RGB_LAYOUT:
        raise ValueError(f"{path}: metadata layout {meta.get('layout')!r} is not {RGB_LAYOUT!r}")
    if albedo is not None and albedo.shape != shape[:1] + shape[2:]:
        raise ValueError(
            f"{path}: albedo array {albedo.shape} does not match the transfer {coeffs.shape}"
        )
    if mesh is not None:
        if isinstance(mesh, Mesh):
            vertices, faces = mesh.vertices, mesh.faces
        else:
            vertices, faces = mesh
        vertices, faces, _ = as_mesh_arrays(vertices, faces)
        if vertices.shape[0] != meta["vertex_count"]:
            raise ValueError(
                f"{path}: transfer was baked for {meta['vertex_count']} vertices, the mesh has "
                f"{vertices.shape[0]}: it belongs to another mesh"
            )
        h = mesh_hash(vertices, faces)
        if h != meta["mesh_hash"] and meta.get("mesh_up", "z") == "y":
            # `cgaprt bake --up y` hashed the mesh after turning it z-up: accept the file's own
            # frame too
            h = mesh_hash(z_up_from_y_up(vertices), faces)
        if h != meta["mesh_hash"]:
            raise ValueError(
                f"{path}: mesh hash mismatch (file {meta['mesh_hash'][:19]}..., mesh {h[:19]}...): "
                "same vertex count but different geometry or faces; re-bake for this mesh"
            )
    return Transfer(coeffs=np.ascontiguousarray(coeffs, dtype=np.float32), info=meta, albedo=albedo)
