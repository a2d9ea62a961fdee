"""The texel part of the viewer's config.json: the CGAPRT_texel_transfer extension of the served
.glb's primitives (gltf_extensions.py writes it), checked, so a bad extension is a one-line error
at start rather than a broken page.

The page reads the texture (ceil(n^2 / 4) RGBA layers, one accessor; an RGB transfer has three,
texture_R, texture_G, texture_B, uploaded one after the other) and every primitive's
lightmap UVs (TEXCOORD_<tex_coord>) from the .glb itself and shades those objects per pixel with
texel_transfer.glsl (web/texels.js). The coefficients are in the bake's z-up frame: the page turns
the light there with ``sh_rotor`` (the rotor of sh_from_gltf), as for the probes.
"""

from __future__ import annotations

import numpy as np

from ..core.conventions import Z_UP_FROM_Y_UP
from ..io.engine_formats import Y_UP_ROTOR
from ..io.gltf_extensions import TEXEL_EXTENSION, extension_accessor
from ..io.gltf_read import load_document

__all__ = ["texel_config"]

# componentType of the texture accessor for each encoding (float16: the binary16 words)
_COMPONENT = {"float16": 5123, "float32": 5126, "uint8": 5121, "uint16": 5123}
_SAME = (
    "encoding",
    "width",
    "height",
    "layers",
    "channels",
    "coefficients",
    "tex_coord",
    "scale",
    "bias",
)


def _check(doc: dict, ext, where: str, bands: int) -> dict:
    if not isinstance(ext, dict):
        raise ValueError(f"{where}: expected an object")
    if ext.get("bands") != bands or ext.get("coefficients") != bands * bands:
        raise ValueError(
            f"{where}.bands: {ext.get('bands')!r} ({ext.get('coefficients')!r} coefficients), "
            f"the scene's transfer has {bands}"
        )
    try:
        frame = np.array(ext.get("sh_from_gltf"), dtype=np.float64)
    except (TypeError, ValueError):
        frame = None
    if frame is None or frame.shape != (3, 3) or not np.array_equal(frame, Z_UP_FROM_Y_UP):
        raise ValueError(f"{where}.sh_from_gltf: not the z-up frame this viewer reads")
    if ext.get("cs_phase") is not False:
        raise ValueError(f"{where}.cs_phase: expected false")
    for key in ("width", "height", "layers", "tex_coord"):
        v = ext.get(key)
        if not isinstance(v, int) or isinstance(v, bool) or v < (0 if key == "tex_coord" else 1):
            raise ValueError(f"{where}.{key}: expected a positive integer, got {v!r}")
    if ext["layers"] != (bands * bands + 3) // 4:
        raise ValueError(f"{where}.layers: {ext['layers']}, {bands} bands need ceil(n^2 / 4)")
    encoding = ext.get("encoding")
    if encoding not in _COMPONENT:
        raise ValueError(f"{where}.encoding: {encoding!r} is not one of {sorted(_COMPONENT)}")
    channels = ext.get("channels", 1)
    if channels not in (1, 3) or isinstance(channels, bool):
        raise ValueError(f"{where}.channels: {channels!r}, expected 1 or 3")
    out = {k: ext.get(k) for k in _SAME}
    out["channels"] = channels
    if encoding.startswith("uint"):
        count = channels * bands * bands
        for key in ("scale", "bias"):
            try:
                a = np.array(ext.get(key), dtype=np.float64)
            except (TypeError, ValueError, OverflowError):
                a = None
            if a is None or a.shape != (count,) or not np.all(np.isfinite(a)):
                raise ValueError(f"{where}.{key}: expected {count} finite numbers")
            out[key] = [float(v) for v in a]
    else:
        out["scale"] = out["bias"] = None
    names = ["texture"] if channels == 1 else ["texture_R", "texture_G", "texture_B"]
    accessors = ext.get("accessors") if isinstance(ext.get("accessors"), dict) else {}
    want = ext["layers"] * ext["height"] * ext["width"]
    out["textures"] = []
    for name in names:
        out["textures"].append(
            extension_accessor(
                doc,
                accessors.get(name),
                _COMPONENT[encoding],
                "VEC4",
                want,
                f"{where}.accessors.{name}",
            )
        )
    return out


def texel_config(path, bands: int) -> dict | None:
    """The config.json "texels" entry of the .glb at ``path`` (None when no primitive carries the
    extension): the texture's accessors (``textures``: one, or R, G, B), size, layers per
    channel, ``channels``, encoding (scale and bias of a quantised one), the UV set,
    ``sh_rotor`` and ``objects`` (per scene node: whether it is drawn per texel). Every
    primitive that carries it must share one texture. ValueError naming the file and the
    field."""
    doc = load_document(path).doc
    try:
        nodes = doc["scenes"][doc.get("scene", 0)]["nodes"]
        prims = [(n, doc["meshes"][doc["nodes"][n]["mesh"]]["primitives"][0]) for n in nodes]
    except (KeyError, IndexError, TypeError):
        return None  # read_gltf has refused such a file already
    found, objects = None, []
    for n, prim in prims:
        ext = (prim.get("extensions") or {}).get(TEXEL_EXTENSION)
        objects.append(ext is not None)
        if ext is None:
            continue
        mesh = doc["nodes"][n]["mesh"]
        where = f"{path}: meshes[{mesh}].primitives[0].extensions.{TEXEL_EXTENSION}"
        entry = _check(doc, ext, where, bands)
        uv = prim.get("attributes", {}).get(f"TEXCOORD_{entry['tex_coord']}")
        if not isinstance(uv, int) or isinstance(uv, bool):
            raise ValueError(f"{where}: the primitive has no TEXCOORD_{entry['tex_coord']}")
        if found is not None and any(found[k] != entry[k] for k in (*_SAME, "textures")):
            raise ValueError(f"{where}: another texture than the first primitive's")
        found = entry
    if found is None:
        return None
    rotor = Y_UP_ROTOR * np.array([1.0, -1.0, -1.0, -1.0])  # glTF -> bake frame
    return dict(found, objects=objects, sh_rotor=[float(v) for v in rotor])
