"""glTF 2.0 export of baked PRT: the mesh, its transfer vectors as vertex attributes, the light.

What an exported file holds (``.glb``, or ``.gltf`` with a ``.bin`` beside it):

- one mesh, one triangle primitive: POSITION, NORMAL (unit length; computed area-weighted from
  the faces where the file had none), indices (UNSIGNED_SHORT or UNSIGNED_INT);
- the transfer T (V, n^2) as custom attributes ``_PRT_T0``, ``_PRT_T1``, ...: coefficient
  i = l(l+1)+m is component i % 4 of ``_PRT_T{i // 4}``; every attribute is VEC4 FLOAT except the
  last, which has the remaining 1-4 components (SCALAR, VEC2, VEC3 or VEC4): 3 bands = VEC4, VEC4,
  SCALAR. An RGB transfer (V, n^2, 3) (a coloured albedo, cgaprt.prt.colour) is packed the
  same way per channel, suffixed ``_R``, ``_G``, ``_B``: coefficient i of channel c is component
  i % 4 of ``_PRT_T{i // 4}_{c}``, and extras ``channels`` is 3 (else 1) and ``attributes`` lists
  the R attributes, then the G, then the B ones. WebGL's 16 attribute slots hold up to 6 bands (9
  attributes) of a one-channel transfer beside POSITION and NORMAL, up to 4 bands of an RGB one;
- ``meshes[0].extras.cgaprt``: the conventions (bands, cs_phase, basis and index order, frame,
  what is folded into T: the albedo and the Lambert 1/pi, so radiance = T . L) and the bake's
  record (mode, samples, bounces, the baked mesh's hash, the up axis it was baked with);
- with a light: ``scenes[0].extras.cgaprt_light``, the radiance coefficients (n^2 x 3, no
  Condon-Shortley phase) in the glTF frame; for n <= 3 they are exactly three.js's
  ``LightProbe.sh.toArray()`` numbers (cgaprt/io/engine_formats.py).

Frames: glTF is y-up. Bakes happen in cgaprt's z-up frame; positions and normals are written as
(x, y, z) -> (x, z, -y) and the transfer and light by the exact SH rotation of that frame change
(engine_formats.Y_UP_ROTOR), so T' . L' = T . L at every vertex. A mesh baked with ``--up y`` was
rotated (x, y, z) -> (x, -z, y) into z-up before the bake; the export undoes it exactly, so its
positions are the original file's.

With a probe volume or a texel bake of the same scene (``probes``, ``texels``), the vendor
extensions CGAPRT_probe_volume (on the scene) and CGAPRT_texel_transfer (on every primitive, whose
vertices are then split where their corners' lightmap UVs differ) are added: gltf_extensions.py.

EXT_lights_image_based is not written: it requires prefiltered specular cube maps, and the one
reader of it (Babylon.js) could not be run here to check its irradiance convention.
"""

from __future__ import annotations

import json
import math
import os
import struct
from pathlib import Path
from typing import Any

import numpy as np

from .._meta import __version__
from ..core.conventions import Y_UP_MATRIX, Z_UP_FROM_Y_UP, bands_from_count
from . import atomic, gltf_extensions
from .coefficients import Coefficients
from .engine_formats import to_y_up
from .gltf_read import load_document
from .mesh import Mesh, MeshPart, mesh_hash, to_z_up
from .mesh_checks import prepare
from .transfer import Transfer

__all__ = ["export_gltf", "read_gltf", "PRT_ATTRIBUTE_PREFIX"]

PRT_ATTRIBUTE_PREFIX = "_PRT_T"
RGB_SUFFIXES = ("R", "G", "B")  # of an RGB transfer's attributes, in channel order
EXTRAS_FORMAT = "cgaprt-prt-gltf"
EXTRAS_VERSION = 1

_FLOAT, _UBYTE, _USHORT, _UINT = 5126, 5121, 5123, 5125
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}
_WIDTH = {v: k for k, v in _TYPES.items()}
_COMPONENT = {_FLOAT: np.dtype("<f4"), _USHORT: np.dtype("<u2"), _UINT: np.dtype("<u4")}
_COMPONENT[_UBYTE] = np.dtype("u1")
_GLB_MAGIC, _JSON_CHUNK, _BIN_CHUNK = 0x46546C67, 0x4E4F534A, 0x004E4942


def _unit(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit rows, and the mask of zero rows (given +z, +y once in the glTF frame: glTF needs unit
    normals)."""
    length = np.linalg.norm(n, axis=1)
    bad = ~(length > 1e-30)
    out = np.where(bad[:, None], np.array([0.0, 0.0, 1.0]), n / np.where(bad, 1.0, length)[:, None])
    return out, bad


class _Builder:
    """Accumulates bufferViews and accessors over one binary buffer (4-byte aligned pieces)."""

    def __init__(self) -> None:
        self.blob = bytearray()
        self.views: list[dict] = []
        self.accessors: list[dict] = []

    def add(
        self,
        data: np.ndarray,
        component: int,
        target: int | None,
        minmax: bool = False,
        what: str = "",
    ) -> int:
        a = np.ascontiguousarray(data, dtype=_COMPONENT[component])
        if component == _FLOAT and not np.isfinite(a).all():
            row = int(np.flatnonzero(~np.isfinite(a.reshape(a.shape[0], -1)).all(axis=1))[0])
            raise ValueError(f"{what}: row {row} is not finite ({a[row].tolist()}); not written")
        width = 1 if a.ndim == 1 else a.shape[1]
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        view = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": a.nbytes}
        if target is not None:  # extension data is neither vertex nor index data: no target
            view["target"] = target
        self.views.append(view)
        self.blob.extend(a.tobytes())
        acc = {
            "bufferView": len(self.views) - 1,
            "componentType": component,
            "count": int(a.shape[0]),
            "type": _TYPES[width],
        }
        if minmax:
            cols = a.reshape(a.shape[0], width)
            acc["min"] = [v.item() for v in cols.min(axis=0)]
            acc["max"] = [v.item() for v in cols.max(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def add_data(self, data: np.ndarray, width: int) -> int:
        """An accessor of extension data, ``width`` components per element, its component type
        from the dtype; float16 goes in as its 16-bit words (UNSIGNED_SHORT: glTF has no half
        float)."""
        a = np.asarray(data)
        if a.dtype == np.float16:
            a = a.view(np.uint16)
        component = {"float32": _FLOAT, "uint8": _UBYTE, "uint16": _USHORT}[a.dtype.name]
        return self.add(a.reshape(-1, width) if width > 1 else a, component, None)


def _transfer_groups(t: np.ndarray) -> list[np.ndarray]:
    """(V, n^2) -> the column groups of the _PRT_T attributes (4 wide, the last 1-4); (V, n^2, 3)
    -> those of channel R, then G, then B."""
    if t.ndim == 3:
        return [g for c in range(3) for g in _transfer_groups(t[:, :, c])]
    return [t[:, i : i + 4] if t.shape[1] - i > 1 else t[:, i] for i in range(0, t.shape[1], 4)]


def _attribute_names(coefficients: int, channels: int) -> list[str]:
    """The _PRT_T attribute names in _transfer_groups' order."""
    names = [f"{PRT_ATTRIBUTE_PREFIX}{k}" for k in range((coefficients + 3) // 4)]
    if channels == 1:
        return names
    return [f"{name}_{c}" for c in RGB_SUFFIXES for name in names]


def _packing(channels: int) -> str:
    one = f"coefficient i = l(l+1)+m is component i % 4 of {PRT_ATTRIBUTE_PREFIX}{{i // 4}}"
    if channels == 1:
        return one
    return one + "_{c}, c = R, G, B the channel (radiance channel c = dot(T_c, L[:, c]))"


def _light_doc(light: Coefficients) -> dict:
    rgb = to_y_up(light.in_convention(cs_phase=False))
    return {
        "format": "cgaprt-sh-light",
        "version": 1,
        "bands": light.bands,
        "cs_phase": False,
        "quantity": "radiance",
        "frame": "glTF (y-up)",
        "index_order": "l(l+1)+m",
        "normalization": "orthonormal",
        "coefficients": [[float(v) for v in row] for row in rgb],
        "source": light.source,
    }


def export_gltf(
    path,
    mesh: Mesh,
    transfer: Transfer,
    light: Coefficients | None = None,
    name: str | None = None,
    probes: gltf_extensions.ProbeVolume | None = None,
    texels: gltf_extensions.TexelTextures | None = None,
) -> Path:
    """Write ``mesh`` with its baked ``transfer`` (and optionally the light, a probe volume and a
    texel bake of the same mesh: gltf_extensions.load_probe_volume / load_texel_textures) as glTF
    2.0 (module docstring). ``mesh`` is in the frame of its file; the transfer's ``mesh_up`` (z
    unless baked with --up y) says how it was turned into the bake's z-up frame, and its mesh hash
    must match (as must the probes' and texels' hash and band count).
    ``path`` ends in ``.glb`` (one binary file) or ``.gltf`` (JSON plus ``<stem>.bin``); written
    atomically. Returns the path."""
    path = Path(os.fspath(path))
    suffix = path.suffix.lower()
    if suffix not in (".glb", ".gltf"):
        raise ValueError(f"{path}: output must end in .glb or .gltf")
    if not isinstance(mesh, Mesh):
        raise ValueError("mesh: expected a cgaprt.Mesh (cgaprt.load_mesh)")
    if not isinstance(transfer, Transfer):
        raise ValueError(
            "transfer: expected a cgaprt.Transfer (cgaprt.load_transfer or bake(return_info=True))"
        )
    up = transfer.info.get("mesh_up", "z")
    z_up = to_z_up(Mesh(np.asarray(mesh.vertices, np.float64), mesh.faces, mesh.normals), up)
    if z_up.vertices.shape[0] != transfer.vertex_count:
        raise ValueError(
            f"transfer: baked for {transfer.vertex_count} vertices, the mesh has "
            f"{z_up.vertices.shape[0]}"
        )
    h = mesh_hash(z_up.vertices, z_up.faces)
    if h != transfer.info.get("mesh_hash"):
        raise ValueError(
            "transfer: mesh hash mismatch (transfer "
            f"{str(transfer.info.get('mesh_hash'))[:19]}..., "
            f"mesh {h[:19]}... with up={up}): it was baked for another mesh"
        )
    if not np.all(np.isfinite(transfer.coeffs)):
        raise ValueError("transfer: contains NaN or infinite values")
    if transfer.albedo is not None and not np.all(np.isfinite(transfer.albedo)):
        raise ValueError("transfer: the per-vertex albedo contains NaN or infinite values")
    if light is not None and not isinstance(light, Coefficients):
        raise ValueError("light: expected cgaprt.Coefficients (cgaprt.read_coefficients)")
    if light is not None and not np.all(np.isfinite(np.asarray(light.coeffs, dtype=np.float64))):
        raise ValueError(f"light {light.source or ''}: coefficients contain NaN or infinite values")
    bands = bands_from_count(transfer.coeffs.shape[1], "transfer")
    for extra in (probes, texels):
        if extra is not None:
            gltf_extensions.check_same_bake(extra, bands, h, z_up.faces.shape[0])
    # The normals the bake used: the runtime's own (the file's, else area-weighted from the faces),
    # after
    # the bake's repairs when it made them (older transfer files record none: as given).
    _, prepared = prepare(
        np.ascontiguousarray(z_up.vertices, np.float32),
        np.ascontiguousarray(z_up.faces, np.int64),
        None if z_up.normals is None else np.ascontiguousarray(z_up.normals, np.float32),
        repair=bool(transfer.info.get("mesh_checks", {}).get("repaired", False)),
    )
    normals, missing = _unit(
        np.asarray(prepared.normals, dtype=np.float64)
    )  # vertices without one get +z
    normal_source = "computed (area-weighted)" if prepared.normals_computed else "file"

    info = transfer.info
    extras = {
        "format": EXTRAS_FORMAT,
        "version": EXTRAS_VERSION,
        "bands": bands,
        "coefficients": bands * bands,
        "channels": transfer.channels,
        "attributes": _attribute_names(bands * bands, transfer.channels),
        "packing": _packing(transfer.channels),
        "cs_phase": bool(transfer.cs_phase),
        "sh_basis": (
            "real orthonormal spherical harmonics (integral of Y_i Y_j = delta_ij), index l(l+1)+m"
        ),
        "frame": (
            "glTF world (y-up), also for meshes under a transformed node; transfer rotated exactly"
            " from the bake's z-up frame by (x, y, z) -> (x, z, -y)"
        ),
        "baked_up": up,
        "shading": (
            "outgoing radiance (per RGB channel) = dot(T, L), L the "
            "light's radiance SH coefficients in this frame"
        ),
        "albedo_in_transfer": True,
        "inv_pi_in_transfer": True,
        "albedo": info.get("albedo"),
        "mode": info.get("mode"),
        "samples": info.get("samples"),
        "bounces": info.get("bounces"),
        "seed": info.get("seed"),
        "mesh_hash": info.get("mesh_hash"),
        "source_mesh": os.path.basename(mesh.source) if mesh.source else None,
        "normals": normal_source,
    }
    where = f"transfer metadata (baked for {mesh.source or 'the mesh'})"
    _check_json(extras, "", where)
    # World frame of the file: y-up glTF world = Y_UP_MATRIX @ (bake's z-up frame).
    world = np.asarray(z_up.vertices, np.float64) @ Y_UP_MATRIX.T
    world_n = normals @ Y_UP_MATRIX.T
    t_y = to_y_up(np.asarray(transfer.coeffs, dtype=np.float64))
    # The file frame -> glTF world: Y_UP_MATRIX after the bake's up rotation (identity for --up y).
    f4 = np.eye(4)
    f4[:3, :3] = Y_UP_MATRIX @ _up_rotation(up)  # a rotation: its inverse is its transpose
    parts = _checked_parts(info.get("parts", []), world.shape[0], z_up.faces.shape[0], where) or [
        MeshPart(
            name or (Path(mesh.source).stem if mesh.source else "mesh"),
            0,
            world.shape[0],
            0,
            z_up.faces.shape[0],
            tuple(np.eye(4).reshape(-1)),
        )
    ]
    faces_all = np.asarray(z_up.faces, dtype=np.int64)
    b = _Builder()
    texel_ext = None if texels is None else gltf_extensions.texel_transfer_extension(b, texels)
    nodes, meshes = [], []
    for part in parts:
        vs = slice(part.vertex_start, part.vertex_start + part.vertex_count)
        fs = slice(part.face_start, part.face_start + part.face_count)
        # Blender's way: the frame change goes into the vertices, and each node's matrix is
        # conjugated by it (F M F^-1), so world = F (file world) and local = F (file local).
        node_m = f4 @ np.array(part.matrix, dtype=np.float64).reshape(4, 4) @ f4.T
        inv = np.linalg.inv(node_m)
        local = world[vs] @ inv[:3, :3].T + inv[:3, 3]
        local_n, _ = _unit(world_n[vs] @ node_m[:3, :3])  # normals map by the inverse transpose
        part_faces = faces_all[fs] - part.vertex_start
        if part_faces.size and (part_faces.min() < 0 or part_faces.max() >= part.vertex_count):
            raise ValueError(
                f"transfer parts: faces of {part.name!r} use vertices outside its range"
            )
        keep, vertex_count = slice(None), part.vertex_count
        if texels is not None:  # one lightmap UV per vertex: split the vertices at UV seams
            keep, uv, part_faces = gltf_extensions.split_by_uv(part_faces, texels.uvs[fs])
            vertex_count = len(keep)
        attributes = {
            "POSITION": b.add(
                local[keep], _FLOAT, _ARRAY_BUFFER, minmax=True, what=f"{part.name!r} POSITION"
            ),
            "NORMAL": b.add(local_n[keep], _FLOAT, _ARRAY_BUFFER, what=f"{part.name!r} NORMAL"),
        }
        for k, group in enumerate(_transfer_groups(t_y[vs][keep])):
            key = extras["attributes"][k]
            attributes[key] = b.add(group, _FLOAT, _ARRAY_BUFFER, what=f"{part.name!r} {key}")
        primitive: dict[str, Any] = {"attributes": attributes, "mode": 4}
        if texel_ext is not None:
            attributes[f"TEXCOORD_{texel_ext['tex_coord']}"] = b.add(
                uv, _FLOAT, _ARRAY_BUFFER, what=f"{part.name!r} lightmap UVs"
            )
            primitive["extensions"] = {gltf_extensions.TEXEL_EXTENSION: texel_ext}
        index_type = _USHORT if vertex_count <= 65535 else _UINT
        primitive["indices"] = b.add(part_faces.reshape(-1), index_type, _ELEMENT_ARRAY_BUFFER)
        mesh_extras = dict(
            extras, vertices_without_normal=int(missing[vs].sum()), first_vertex=part.vertex_start
        )
        meshes.append(
            {
                "name": part.name,
                "primitives": [primitive],
                "extras": {"cgaprt": mesh_extras},
            }
        )
        node: dict[str, Any] = {"mesh": len(meshes) - 1, "name": part.name}
        if not np.allclose(node_m, np.eye(4), rtol=0, atol=1e-12):
            node["matrix"] = [
                float(v) for v in node_m.T.reshape(-1)
            ]  # glTF matrices are column-major
        nodes.append(node)
    scene: dict[str, Any] = {"nodes": list(range(len(nodes)))}
    if light is not None:
        scene["extras"] = {"cgaprt_light": _light_doc(light)}
    if probes is not None:
        probe_ext = gltf_extensions.probe_volume_extension(b, probes)
        scene["extensions"] = {gltf_extensions.PROBE_EXTENSION: probe_ext}
    used = [gltf_extensions.PROBE_EXTENSION] if probes is not None else []
    used += [gltf_extensions.TEXEL_EXTENSION] if texels is not None else []
    doc: dict[str, Any] = {
        "asset": {"version": "2.0", "generator": f"cgaprt {__version__}"},
        "scene": 0,
        "scenes": [scene],
        "nodes": nodes,
        "meshes": meshes,
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": len(b.blob)}],
    }
    if used:  # not extensionsRequired: a viewer without them still shows the mesh
        doc["extensionsUsed"] = used
    _check_json(doc["scenes"], "scenes", f"light {light.source if light else ''}")
    _check_json(doc, "", "glTF document")
    if suffix == ".glb":
        atomic.write_with(path, lambda tmp: tmp.write_bytes(_glb(doc, bytes(b.blob))))
    else:
        bin_path = path.with_suffix(".bin")
        doc["buffers"][0]["uri"] = bin_path.name
        atomic.write_with(bin_path, lambda tmp: tmp.write_bytes(bytes(b.blob)))
        atomic.write_text(path, json.dumps(doc, indent=1, allow_nan=False) + "\n")
    return path


def _check_json(value, at: str, what: str) -> None:
    """Refuses a value that JSON cannot hold: NaN, infinities, numpy scalars are fine when finite
    (they are converted), any other type not. ValueError naming `what` and the path."""
    stack = [(value, at, None, None)]
    while stack:
        v, p, holder, key = stack.pop()
        if isinstance(v, dict):
            stack.extend((x, f"{p}.{k}" if p else str(k), v, k) for k, x in v.items())
        elif isinstance(v, (list, tuple)):
            stack.extend((x, f"{p}[{i}]", v, i) for i, x in enumerate(v))
        elif isinstance(v, np.generic):
            item = v.item()
            if holder is not None and not isinstance(holder, tuple):
                holder[key] = item
            stack.append((item, p, None, None))
        elif isinstance(v, float) and not math.isfinite(v):
            raise ValueError(f"{what}: {p} is {v}, which a glTF file cannot hold; not written")
        elif v is not None and not isinstance(v, (str, int, float, bool)):
            raise ValueError(f"{what}: {p} is a {type(v).__name__}, not a JSON value")


def _checked_parts(raw, vertices: int, faces: int, where: str) -> list[MeshPart]:
    """The transfer's ``parts`` (MeshPart dicts) checked: ranges inside the mesh, a finite affine
    invertible matrix."""
    if not isinstance(raw, list):
        raise ValueError(f"{where}: parts is not a list")
    out = []
    for k, d in enumerate(raw):
        at = f"{where}: parts[{k}]"
        if not isinstance(d, dict):
            raise ValueError(f"{at}: not an object")
        for key in ("name", "vertex_start", "vertex_count", "face_start", "face_count", "matrix"):
            if key not in d:
                raise ValueError(f"{at}.{key}: missing")
        for key, total in (("vertex", vertices), ("face", faces)):
            start, count = d[f"{key}_start"], d[f"{key}_count"]
            if not all(isinstance(x, int) and not isinstance(x, bool) for x in (start, count)):
                raise ValueError(f"{at}: {key}_start and {key}_count must be integers")
            if start < 0 or count < 1 or start + count > total:
                raise ValueError(
                    f"{at}: {key}s [{start}, {start + count}) are not inside the mesh's {total}"
                )
        m = d["matrix"]
        ok = isinstance(m, list) and len(m) == 16
        ok = ok and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in m)
        if not ok:
            raise ValueError(f"{at}.matrix: expected 16 numbers")
        bad = [i for i, x in enumerate(m) if not math.isfinite(x)]
        if bad:
            raise ValueError(f"{at}.matrix[{bad[0]}]: {m[bad[0]]} is not finite")
        a = np.asarray(m, dtype=np.float64).reshape(4, 4)
        if not np.array_equal(a[3], [0.0, 0.0, 0.0, 1.0]):
            raise ValueError(f"{at}.matrix: last row {a[3].tolist()} is not [0, 0, 0, 1]")
        sv = np.linalg.svd(a[:3, :3], compute_uv=False)
        if not sv[-1] > 1e-12 * max(sv[0], 1e-300):
            raise ValueError(f"{at}.matrix: singular (not invertible)")
        out.append(MeshPart.from_dict(d))
    return out


def _up_rotation(up: str) -> np.ndarray:
    """The rotation the bake applied to the file's vertices (cgaprt.io.mesh.to_z_up)."""
    return np.eye(3) if up == "z" else Z_UP_FROM_Y_UP


def _glb(doc: dict, blob: bytes) -> bytes:
    js = json.dumps(doc, separators=(",", ":"), allow_nan=False).encode("utf-8")
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(js) + 8 + len(blob)
    return (
        struct.pack("<III", _GLB_MAGIC, 2, total)
        + struct.pack("<II", len(js), _JSON_CHUNK)
        + js
        + struct.pack("<II", len(blob), _BIN_CHUNK)
        + blob
    )


def _load(path: Path) -> tuple[dict, bytes]:
    """The document and buffer 0, read by gltf_read (bounded, buffers from regular files beside
    the file only)."""
    d = load_document(path)
    if not d.doc.get("buffers"):
        raise ValueError(f"{path}: buffers: none")
    return d.doc, d.buffer(0)


def _accessor(doc: dict, blob: bytes, index: int) -> np.ndarray:
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    dtype = _COMPONENT[acc["componentType"]]
    width = _WIDTH[acc["type"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    count = acc["count"] * width
    if start + count * dtype.itemsize > len(blob) or "byteStride" in view:
        raise ValueError(
            f"accessor {index}: outside the buffer or interleaved (not a cgaprt export)"
        )
    a = np.frombuffer(blob, dtype=dtype, count=count, offset=start)
    return a.reshape(acc["count"], width) if width > 1 else a


def _read_transfer(doc: dict, blob: bytes, attrs: dict, info: dict) -> np.ndarray:
    """A primitive's transfer from its _PRT_T attributes as extras.cgaprt names them (float64)."""
    channels = info.get("channels", 1)
    if channels not in (1, 3):
        raise ValueError(f"extras.cgaprt.channels is {channels!r}, expected 1 or 3")
    names = info["attributes"]
    if len(names) % channels:
        raise ValueError(f"{len(names)} transfer attributes do not split into {channels} channels")
    groups = [_accessor(doc, blob, attrs[n]) for n in names]
    per = len(groups) // channels
    stacked = [
        np.column_stack([g.reshape(g.shape[0], -1) for g in groups[c * per : (c + 1) * per]])
        for c in range(channels)
    ]
    if stacked[0].shape[1] != info.get("coefficients"):
        raise ValueError(
            f"{stacked[0].shape[1]} transfer columns, the extras say {info.get('coefficients')}"
        )
    t = stacked[0] if channels == 1 else np.stack(stacked, axis=2)
    return t.astype(np.float64)


def read_gltf(path) -> dict:
    """Read back a file written by export_gltf. Returns ``meshes``, one dict per node (``name``,
    ``matrix`` (4x4 world, row-major), local ``positions`` and ``normals``, ``faces``, ``transfer``
    ((V, n^2), or (V, n^2, 3) when extras ``channels`` is 3; glTF world frame), ``info`` (its
    extras)), and the scene concatenated in the node
    order:
    world ``positions`` (V, 3), ``faces`` (F, 3), ``transfer``, ``info`` (the first mesh's) and
    ``light`` (the scene's cgaprt_light or None). ValueError naming the file when it is not such a
    file."""
    path = Path(os.fspath(path))
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such glTF file")
    try:
        doc, blob = _load(path)
        meshes = []
        for node in doc["scenes"][doc.get("scene", 0)]["nodes"]:
            nd = doc["nodes"][node]
            m = doc["meshes"][nd["mesh"]]
            prim, info = m["primitives"][0], m["extras"]["cgaprt"]
            attrs = prim["attributes"]
            transfer = _read_transfer(doc, blob, attrs, info)
            matrix = (
                np.array(nd.get("matrix", np.eye(4).reshape(-1)), dtype=np.float64).reshape(4, 4).T
            )
            meshes.append(
                {
                    "name": m.get("name"),
                    "matrix": matrix,
                    "info": info,
                    "transfer": transfer,
                    "positions": _accessor(doc, blob, attrs["POSITION"]).astype(np.float64),
                    "normals": _accessor(doc, blob, attrs["NORMAL"]).astype(np.float64),
                    "faces": _accessor(doc, blob, prim["indices"]).astype(np.int64).reshape(-1, 3),
                }
            )
        light = doc["scenes"][doc.get("scene", 0)].get("extras", {}).get("cgaprt_light")
    except (KeyError, IndexError, TypeError, ValueError, UnicodeDecodeError, struct.error) as exc:
        raise ValueError(
            f"{path}: not a glTF file written by cgaprt export ({type(exc).__name__}: {exc})"
        ) from None
    if not meshes:
        raise ValueError(f"{path}: no meshes in the scene")
    offsets = np.cumsum([0] + [len(m["positions"]) for m in meshes])
    return {
        "meshes": meshes,
        "positions": np.concatenate(
            [m["positions"] @ m["matrix"][:3, :3].T + m["matrix"][:3, 3] for m in meshes]
        ),
        "faces": np.concatenate([m["faces"] + o for m, o in zip(meshes, offsets)]),
        "transfer": np.concatenate([m["transfer"] for m in meshes]),
        "info": meshes[0]["info"],
        "light": light,
    }
