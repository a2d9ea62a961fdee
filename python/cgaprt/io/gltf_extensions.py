"""The two glTF vendor extensions ``cgaprt export`` adds beside the per-vertex transfer (gltf.py):

- ``CGAPRT_probe_volume`` on ``scenes[0]``: a probe volume of the same scene (``cgaprt
  bake-probes``): the grid, its conventions, and accessors for M, the validity (state and back-face
  fraction), the virtual offsets and the depth moments;
- ``CGAPRT_texel_transfer`` on every primitive: the texel transfer of the same mesh (``cgaprt
  bake-texels``): the lightmap UVs as the primitive's TEXCOORD_0 and the coefficient texture as one
  accessor of ceil(n^2 / 4) RGBA layers in the .npz's own encoding (float16, float32, or uint8 /
  uint16 with per-coefficient scale and bias); an RGB transfer has one such accessor per channel,
  ``texture_R``, ``texture_G``, ``texture_B`` (the suffixes of the per-vertex RGB attributes).

Both go in extensionsUsed, not extensionsRequired (a viewer without them still shows the mesh).
Their data lives in buffer 0 (the GLB's binary chunk, or the .bin), in bufferViews without a target:
glTF images are PNG or JPEG, which cannot hold n^2 float16 channels, and accessors keep the
file's values bit for bit. Schemas: docs/schema/; how a consumer reads them: docs/engines.md.

Frames: positions (origin, cells, bounds, offsets) are glTF world coordinates, the frame the mesh is
written in (the bake's z-up point (x, y, z) is (x, z, -y) there: a signed permutation, exact). SH
coefficients and the octahedral depth directions stay in the bake's z-up frame, so the accessors
hold the .npz's values exactly (rotating a float16 or quantised texture into y-up would round it
again); shade them with the light turned back, L_bake = engine_formats.from_y_up(L_gltf).
"""

from __future__ import annotations

import json
import math
import os
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.conventions import SH_BASIS, Y_UP_MATRIX, Z_UP_FROM_Y_UP
from .transfer import _read_npz

__all__ = [
    "PROBE_EXTENSION",
    "TEXEL_EXTENSION",
    "ProbeVolume",
    "TexelTextures",
    "load_probe_volume",
    "load_texel_textures",
    "check_same_bake",
    "extension_accessor",
    "split_by_uv",
    "probe_volume_extension",
    "texel_transfer_extension",
]

PROBE_EXTENSION = "CGAPRT_probe_volume"
TEXEL_EXTENSION = "CGAPRT_texel_transfer"
EXTENSION_VERSION = 1
# The .npz formats read here (cgaprt.prt.probes.FORMAT, cgaprt.prt.texels.FORMAT; io may not import
# prt, tests/python/test_gltf_extensions.py checks they agree).
PROBE_FORMAT = "cgaprt-probes"
TEXEL_FORMAT = "cgaprt-texel-transfer"
PROBE_STATES = {"valid": 0, "offset": 1, "dilated": 2, "empty": 3}
TEXEL_ENCODINGS = {"float16": np.float16, "float32": np.float32, "uint8": np.uint8}
TEXEL_ENCODINGS["uint16"] = np.uint16
TEX_COORD = 0  # the exporter writes no other UV set

_SH_FRAME = {
    "sh_basis": SH_BASIS,
    "cs_phase": False,
    "sh_frame": (
        "the bake's z-up frame, not glTF's: a glTF world direction d is sh_from_gltf @ d there; "
        "shade with the light's radiance SH rotated into it (cgaprt.io.engine_formats.from_y_up "
        "of a glTF-frame light)"
    ),
    "sh_from_gltf": [[float(v) for v in row] for row in Z_UP_FROM_Y_UP],
}


@dataclass(frozen=True, eq=False)
class ProbeVolume:
    """A probe .npz as stored (docs/probes.md): arrays indexed [ix, iy, iz, ...] in the bake's z-up
    frame."""

    origin: np.ndarray  # (3,) float64
    spacing: np.ndarray  # (3,) float64
    transfer: np.ndarray  # (nx, ny, nz, n^2, n^2) float32
    backface: np.ndarray  # (nx, ny, nz) float32
    state: np.ndarray  # (nx, ny, nz) uint8
    offset: np.ndarray  # (nx, ny, nz, 3) float32
    depth: np.ndarray  # (nx, ny, nz, D, D, 2) float16
    info: dict
    source: str  # the file's path

    @property
    def bands(self) -> int:
        return math.isqrt(self.transfer.shape[-1])

    @property
    def where(self) -> str:
        return f"probe file {self.source}"


@dataclass(frozen=True, eq=False)
class TexelTextures:
    """A texel .npz as stored (docs/texels.md): ``stored`` (H, W, n^2), or (H, W, n^2, 3) RGB, in
    its encoding, ``scale`` and ``bias`` (n^2,) or (n^2, 3) float32 for uint8 / uint16 (value =
    q * scale + bias), else None."""

    stored: np.ndarray
    scale: np.ndarray | None
    bias: np.ndarray | None
    uvs: np.ndarray  # (F, 3, 2) float32, per corner
    info: dict
    source: str  # the file's path

    @property
    def bands(self) -> int:
        return math.isqrt(self.stored.shape[2])

    @property
    def channels(self) -> int:
        return 1 if self.stored.ndim == 3 else 3

    @property
    def where(self) -> str:
        return f"texel file {self.source}"

    def values(self) -> np.ndarray:
        """The coefficients as float32 (dequantised: q * scale + bias)."""
        if self.scale is None:
            return self.stored.astype(np.float32)
        return (self.stored * self.scale.astype(np.float64) + self.bias).astype(np.float32)

    @property
    def encoding(self) -> str:
        return self.stored.dtype.name


def _open(path, what: str) -> tuple[dict, dict, str]:
    """(arrays, metadata, "<what> <path>" for messages) of an .npz read safely
    (transfer._read_npz)."""
    p = Path(os.fspath(path))
    where = f"{what} {p}"
    if not p.is_file():
        raise FileNotFoundError(f"{where}: no such file")
    if not zipfile.is_zipfile(p):
        raise ValueError(f"{where}: not a readable .npz (not a zip archive)")
    arrays = _read_npz(p)
    if "metadata" not in arrays:
        raise ValueError(f"{where}: no metadata array (arrays {sorted(arrays)})")
    try:
        meta = json.loads(str(arrays["metadata"]))
    except (json.JSONDecodeError, RecursionError) as exc:
        raise ValueError(f"{where}: metadata is not valid JSON ({exc})") from None
    if not isinstance(meta, dict):
        raise ValueError(f"{where}: metadata is not a JSON object")
    return arrays, meta, where


def _array(arrays: dict, name: str, dtypes, shape, where: str) -> np.ndarray:
    """arrays[name], of one of ``dtypes`` and ``shape`` (None: any length on that axis)."""
    if name not in arrays:
        raise ValueError(f"{where}: no {name!r} array (arrays {sorted(arrays)})")
    a = arrays[name]
    if a.dtype.name not in dtypes:
        raise ValueError(f"{where}: {name} is {a.dtype.name}, expected {' or '.join(dtypes)}")
    ok = a.ndim == len(shape) and all(s is None or s == n for s, n in zip(shape, a.shape))
    if not ok:
        want = "(" + ", ".join("*" if s is None else str(s) for s in shape) + ")"
        raise ValueError(f"{where}: {name} has shape {a.shape}, expected {want}")
    if a.dtype.kind == "f" and not np.isfinite(a).all():
        raise ValueError(f"{where}: {name} contains NaN or infinite values")
    return a


def _vector(meta: dict, key: str, where: str, positive: bool = False) -> np.ndarray:
    v = meta.get(key)
    ok = isinstance(v, list) and len(v) == 3
    ok = ok and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)
    if not ok or not all(math.isfinite(x) and (x > 0 or not positive) for x in v):
        raise ValueError(f"{where}: metadata {key} is {v!r}, expected 3 finite numbers")
    return np.asarray(v, np.float64)


def _bands(nn: int, meta: dict, where: str) -> int:
    bands = math.isqrt(nn)
    if nn < 1 or bands * bands != nn or meta.get("bands") != bands:
        raise ValueError(
            f"{where}: {nn} coefficients and metadata bands {meta.get('bands')!r} disagree"
        )
    if meta.get("cs_phase", False) is not False:
        raise ValueError(f"{where}: cs_phase {meta.get('cs_phase')!r}, expected false")
    return bands


def load_probe_volume(path) -> ProbeVolume:
    """A probe file (cgaprt bake-probes, save_probes) with its arrays and metadata checked; a
    ValueError naming the file and the field otherwise."""
    arrays, meta, where = _open(path, "probe file")
    if meta.get("format") != PROBE_FORMAT:
        raise ValueError(f"{where}: format {meta.get('format')!r}, expected {PROBE_FORMAT!r}")
    m = _array(arrays, "transfer", ["float32"], (None,) * 5, where)
    res, nn = m.shape[:3], m.shape[3]
    if m.shape[4] != nn or 0 in res:
        raise ValueError(f"{where}: transfer has shape {m.shape}, expected (nx, ny, nz, n^2, n^2)")
    _bands(nn, meta, where)
    depth = _array(arrays, "depth", ["float16"], res + (None, None, 2), where)
    if depth.shape[3] != depth.shape[4] or depth.shape[3] == 0:
        raise ValueError(f"{where}: depth has shape {depth.shape}, expected D x D texels")
    state = _array(arrays, "state", ["uint8"], res, where)
    if state.max() > max(PROBE_STATES.values()):
        raise ValueError(f"{where}: state holds {int(state.max())}, expected 0..3")
    for key in ("max_distance", "max_backface"):
        if not isinstance(meta.get(key), (int, float)) or not math.isfinite(meta[key]):
            raise ValueError(f"{where}: metadata {key} is {meta.get(key)!r}, expected a number")
    return ProbeVolume(
        origin=_vector(meta, "origin", where),
        spacing=_vector(meta, "spacing", where, positive=True),
        transfer=m,
        backface=_array(arrays, "backface", ["float32"], res, where),
        state=state,
        offset=_array(arrays, "offset", ["float32"], res + (3,), where),
        depth=depth,
        info=meta,
        source=os.fspath(path),
    )


def load_texel_textures(path) -> TexelTextures:
    """A texel file (cgaprt bake-texels, save_texels) as stored, checked; a ValueError naming the
    file and the field otherwise."""
    arrays, meta, where = _open(path, "texel file")
    if meta.get("format") != TEXEL_FORMAT:
        raise ValueError(f"{where}: format {meta.get('format')!r}, expected {TEXEL_FORMAT!r}")
    atlas = meta.get("atlas")
    if not isinstance(atlas, dict):
        raise ValueError(f"{where}: metadata atlas is missing")
    h, w = atlas.get("height"), atlas.get("width")
    if not all(isinstance(x, int) and not isinstance(x, bool) and x > 0 for x in (h, w)):
        raise ValueError(f"{where}: metadata atlas size {w!r} x {h!r}, expected two integers")
    rgb = "transfer" in arrays and arrays["transfer"].ndim == 4
    if rgb != (meta.get("channels", 1) == 3):
        raise ValueError(
            f"{where}: metadata channels {meta.get('channels')!r} and the array disagree"
        )
    stored = _array(
        arrays, "transfer", list(TEXEL_ENCODINGS), (h, w, None) + ((3,) if rgb else ()), where
    )
    nn = stored.shape[2]
    _bands(nn, meta, where)
    scale = bias = None
    if stored.dtype.kind == "u":
        scale = _array(arrays, "scale", ["float32"], stored.shape[2:], where)
        bias = _array(arrays, "bias", ["float32"], stored.shape[2:], where)
    encoding = (meta.get("storage") or {}).get("encoding")
    if encoding != stored.dtype.name:
        raise ValueError(
            f"{where}: storage encoding {encoding!r}, the array is {stored.dtype.name}"
        )
    uvs = _array(arrays, "uvs", ["float32"], (None, 3, 2), where)
    return TexelTextures(stored, scale, bias, uvs, meta, os.fspath(path))


def check_same_bake(data: ProbeVolume | TexelTextures, bands: int, mesh_hash: str, faces: int):
    """Refuses a probe or texel file of another band count or another mesh than the transfer."""
    if data.bands != bands:
        raise ValueError(f"{data.where}: {data.bands} bands, the transfer has {bands}")
    if data.info.get("mesh_hash") != mesh_hash:
        raise ValueError(
            f"{data.where}: baked for another mesh (mesh hash "
            f"{str(data.info.get('mesh_hash'))[:19]}..., the transfer's {mesh_hash[:19]}...)"
        )
    if isinstance(data, TexelTextures) and len(data.uvs) != faces:
        raise ValueError(f"{data.where}: uvs for {len(data.uvs)} faces, the mesh has {faces}")


def extension_accessor(doc: dict, index, component: int, kind: str, count: int, where: str) -> int:
    """``index`` (an extension's accessor reference) if it names an accessor of ``count`` ``kind``
    elements of componentType ``component`` in the glTF JSON ``doc``; else a ValueError naming
    ``where`` (the reference's JSON path)."""
    try:
        acc = doc["accessors"][index]
        ok = (acc["componentType"], acc["type"], acc["count"]) == (component, kind, count)
    except (KeyError, IndexError, TypeError):
        ok = False
    if not ok or isinstance(index, bool):
        raise ValueError(
            f"{where}: expected an accessor of {count} {kind} elements (componentType {component})"
        )
    return index


def split_by_uv(faces: np.ndarray, uvs: np.ndarray):
    """One UV per vertex, as a glTF attribute needs: every distinct (vertex, UV) pair among the
    corners becomes a vertex (seams split, unused vertices dropped). faces (F, 3), uvs (F, 3, 2)
    -> (source vertex (K,), uv (K, 2) float32, faces (F, 3) into the K vertices)."""
    bits = np.ascontiguousarray(uvs, np.float32).reshape(-1, 2).view(np.uint32).astype(np.int64)
    keys = np.column_stack([np.asarray(faces, np.int64).reshape(-1), bits])
    uniq, inverse = np.unique(keys, axis=0, return_inverse=True)
    uv = np.ascontiguousarray(uniq[:, 1:].astype(np.uint32)).view(np.float32)
    return uniq[:, 0], uv, inverse.reshape(-1, 3)


def _record(info: dict, keys) -> dict:
    return {k: info.get(k) for k in keys}


def probe_volume_extension(builder, vol: ProbeVolume) -> dict:
    """Adds the probe accessors to ``builder`` (gltf._Builder) and returns the extension object."""
    res = vol.transfer.shape[:3]
    nn, d = vol.transfer.shape[3], vol.depth.shape[3]
    count = int(np.prod(res))
    origin = Y_UP_MATRIX @ vol.origin
    far = Y_UP_MATRIX @ (vol.origin + np.asarray(res, np.float64) * vol.spacing)
    accessors = {
        "transfer": builder.add_data(vol.transfer.reshape(-1), 1),
        "state": builder.add_data(vol.state.reshape(-1), 1),
        "backface": builder.add_data(vol.backface.reshape(-1), 1),
        "offset": builder.add_data(
            (vol.offset.reshape(count, 3).astype(np.float64) @ Y_UP_MATRIX.T).astype(np.float32), 3
        ),
        "depth": builder.add_data(vol.depth.reshape(count * d * d, 2), 2),
    }
    info = vol.info
    return {
        "format": "cgaprt-probe-volume-gltf",
        "version": EXTENSION_VERSION,
        "bands": math.isqrt(nn),
        "coefficients": nn,
        **_SH_FRAME,
        "frame": "glTF world (y-up) for origin, cells, bounds and offset: bake point (x, y, z) is "
        "(x, z, -y)",
        "resolution": [int(r) for r in res],
        "origin": [float(v) for v in origin],
        "cells": [[float(v) for v in Y_UP_MATRIX[:, k] * vol.spacing[k]] for k in range(3)],
        "bounds": {
            "min": [float(v) for v in np.minimum(origin, far)],
            "max": [float(v) for v in np.maximum(origin, far)],
        },
        "probe_index": "probe (i, j, k) along cells[0], cells[1], cells[2] is element "
        "(i * resolution[1] + j) * resolution[2] + k of every accessor",
        "position": "origin + (i + 0.5) * cells[0] + (j + 0.5) * cells[1] + (k + 0.5) * cells[2]"
        " + offset[probe]",
        "accessors": accessors,
        "transfer_layout": "FLOAT, M[probe][r][c] at (probe * n^2 + r) * n^2 + c; the radiance SH "
        "arriving at the probe is M @ L, L the distant light's radiance SH (sh_frame)",
        "states": dict(PROBE_STATES),
        "state_use": "a weighted sampler uses valid and offset probes; a dilated probe holds its "
        "neighbours' mean M for plain trilinear filtering; an empty one has M = 0",
        "backface_layout": "FLOAT, the share of the probe's rays that hit back faces",
        "max_backface": float(info["max_backface"]),
        "depth_resolution": int(d),
        "depth_layout": "UNSIGNED_SHORT words of IEEE 754 binary16 (float16) pairs (mean distance, "
        "its variance); texel (u, v) of a probe at (probe * D + v) * D + u, D = depth_resolution",
        "octahedral": "direction d = sh_from_gltf @ d_gltf, p = d / (|d.x| + |d.y| + |d.z|); where "
        "p.z < 0, (p.x, p.y) = ((1 - |p.y|) s(p.x), (1 - |p.x|) s(p.y)) with s(t) = 1 for t >= 0, "
        "else -1; u = floor((p.x + 1) / 2 * D), v = floor((p.y + 1) / 2 * D), clamped to 0..D-1",
        "max_distance": float(info["max_distance"]),
        **_record(info, ("depth_rays", "samples", "bounces", "albedo", "seed", "mesh_hash")),
        "baked_up": info.get("mesh_up", "z"),
        "source": os.path.basename(vol.source),
    }


def texel_layers(stored: np.ndarray) -> np.ndarray:
    """(H, W, n^2) -> (ceil(n^2 / 4), H, W, 4): layer k holds coefficients 4k .. 4k + 3, 0 past
    n^2, rows in file order (row 0 = v 0): the texture array the generated texel_transfer.glsl
    samples, uploadable as it is (the export's accessor and cgaprt render's texture). An RGB
    (H, W, n^2, 3) gives the R layers, then the G, then the B (3 ceil(n^2 / 4))."""
    if stored.ndim == 4:
        return np.concatenate([texel_layers(stored[..., c]) for c in range(stored.shape[3])])
    h, w, nn = stored.shape
    layers = (nn + 3) // 4
    padded = np.zeros((h, w, 4 * layers), stored.dtype)
    padded[..., :nn] = stored
    return np.ascontiguousarray(padded.reshape(h, w, layers, 4).transpose(2, 0, 1, 3))


def texel_transfer_extension(builder, tex: TexelTextures) -> dict:
    """Adds the texture accessor to ``builder`` and returns the primitives' extension object."""
    h, w, nn = tex.stored.shape[:3]
    layers = texel_layers(tex.stored)
    per_channel = (nn + 3) // 4
    if tex.channels == 3:
        accessors = {
            f"texture_{c}": builder.add_data(layers[i * per_channel : (i + 1) * per_channel]
                                             .reshape(-1, 4), 4)
            for i, c in enumerate("RGB")
        }  # fmt: skip
    else:
        accessors = {"texture": builder.add_data(layers.reshape(-1, 4), 4)}
    ext = {
        "format": "cgaprt-texel-transfer-gltf",
        "version": EXTENSION_VERSION,
        "bands": math.isqrt(nn),
        "coefficients": nn,
        **_SH_FRAME,
        "tex_coord": TEX_COORD,
        "width": int(w),
        "height": int(h),
        "layers": per_channel,
        "channels": tex.channels,
        "accessors": accessors,
        "encoding": tex.encoding,
        "layout": "VEC4 per texel, layer-major: texel (column i, row j) of layer k at "
        "(k * height + j) * width + i, its components coefficients 4k .. 4k + 3 (0 past n^2)",
        "uv": "texel (i, j) covers u in [i / width, (i + 1) / width), v in [j / height, "
        "(j + 1) / height); row 0 is v = 0 (not glTF's image convention: no flip), filter "
        "bilinear with clamp to edge, no mipmaps",
        "shading": "outgoing radiance (per RGB channel) = sum_i T(uv)[i] L[i], L the light's "
        "radiance SH (sh_frame); with channels 3, channel c reads texture_c: sum_i T_c(uv)[i] "
        "L[i][c]",
        "albedo_in_transfer": True,
        "inv_pi_in_transfer": True,
    }
    if tex.encoding == "float16":
        ext["value"] = "the UNSIGNED_SHORT words are IEEE 754 binary16 (float16) values"
    elif tex.encoding == "float32":
        ext["value"] = "the FLOAT values"
    else:
        ext["value"] = "coefficient i = q * scale[i] + bias[i], q the stored unsigned integer"
        if tex.channels == 3:
            ext["value"] += " (channel c's coefficient i: scale[c * n^2 + i], bias[c * n^2 + i])"
        ext["scale"] = [float(v) for v in tex.scale.T.reshape(-1)]
        ext["bias"] = [float(v) for v in tex.bias.T.reshape(-1)]
    info = tex.info
    atlas = info["atlas"]
    ext.update(
        storage_error=info.get("storage"),
        atlas={k: atlas.get(k) for k in ("source", "padding", "width", "height")},
        **_record(info, ("mode", "samples", "bounces", "albedo", "seed", "mesh_hash")),
        baked_up=info.get("mesh_up", "z"),
        source=os.path.basename(tex.source),
    )
    return ext
