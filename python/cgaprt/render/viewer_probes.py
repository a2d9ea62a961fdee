"""The probe part of the viewer's config.json: the CGAPRT_probe_volume extension of the served .glb
(gltf_extensions.py writes it), checked, with what the page's sampler needs in the bake's z-up
frame, and the moving objects' sizes and path.

The page reads M, the states, offsets and depth moments from the .glb's own accessors (one file);
this module checks their types and counts first, so a bad extension is a one-line error at start
rather than a broken page. Frames: the sampler runs in the bake's z-up frame (the SH coefficients
and octahedral depth maps are stored there); a glTF point or normal d goes there as
sh_from_gltf @ d, and the light as the SH rotation by ``sh_rotor`` (the rotor of that matrix).
"""

from __future__ import annotations

import numpy as np

from ..core.conventions import Z_UP_FROM_Y_UP
from ..io.engine_formats import Y_UP_ROTOR
from ..io.gltf_extensions import PROBE_EXTENSION, extension_accessor
from ..io.gltf_read import load_document

__all__ = ["probe_config", "ALBEDO", "NORMAL_BIAS", "SIDE_FLOOR"]

ALBEDO = 0.8  # the moving objects' diffuse albedo: radiance = ALBEDO / pi * irradiance
NORMAL_BIAS = 0.25  # the sampler's reference values (render/probe_sampler.py)
SIDE_FLOOR = 0.2
# (componentType, type, elements per probe) of each accessor the page reads; n2 = n^2, d2 = D^2
_ACCESSORS = {
    "transfer": (5126, "SCALAR", lambda n2, d2: n2 * n2),
    "state": (5121, "SCALAR", lambda n2, d2: 1),
    "offset": (5126, "VEC3", lambda n2, d2: 1),
    "depth": (5123, "VEC2", lambda n2, d2: d2),
}


def _positive_int(ext: dict, key: str, where: str) -> int:
    v = ext.get(key)
    if not isinstance(v, int) or isinstance(v, bool) or v < 1:
        raise ValueError(f"{where}.{key}: expected a positive integer, got {v!r}")
    return v


def _numbers(value, shape, where: str) -> np.ndarray:
    try:
        a = np.array(value, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        a = None
    if a is None or a.shape != shape or not np.all(np.isfinite(a)):
        raise ValueError(f"{where}: expected {' x '.join(map(str, shape))} finite numbers")
    return a


def probe_config(path, bands: int) -> dict | None:
    """The config.json "probes" entry of the .glb at ``path`` (None without the extension);
    ``bands``: the scene's band count, which the probes must share. ValueError naming the file
    and the field."""
    doc = load_document(path).doc
    where = f"{path}: scenes[0].extensions.{PROBE_EXTENSION}"
    try:
        ext = doc["scenes"][doc.get("scene", 0)].get("extensions", {}).get(PROBE_EXTENSION)
    except (KeyError, IndexError, TypeError, AttributeError):
        return None
    if ext is None:
        return None
    if not isinstance(ext, dict):
        raise ValueError(f"{where}: expected an object")
    if ext.get("bands") != bands:
        raise ValueError(f"{where}.bands: {ext.get('bands')!r}, the scene's transfer has {bands}")
    res = ext.get("resolution")
    if not (
        isinstance(res, list)
        and len(res) == 3
        and all(isinstance(r, int) and not isinstance(r, bool) and r >= 1 for r in res)
    ):
        raise ValueError(f"{where}.resolution: expected 3 positive integers, got {res!r}")
    d = _positive_int(ext, "depth_resolution", where)
    f = _numbers(ext.get("sh_from_gltf"), (3, 3), f"{where}.sh_from_gltf")
    if not np.array_equal(f, Z_UP_FROM_Y_UP):
        raise ValueError(f"{where}.sh_from_gltf: not the z-up frame this viewer reads")
    origin = _numbers(ext.get("origin"), (3,), f"{where}.origin")
    cells = _numbers(ext.get("cells"), (3, 3), f"{where}.cells")
    bake_cells = cells @ f.T  # row k: cell vector k in the bake frame, expected along axis k
    spacing = np.diag(bake_cells).copy()
    if not np.allclose(bake_cells, np.diag(spacing)) or np.any(spacing <= 0):
        raise ValueError(f"{where}.cells: not the bake's axes times positive spacings")
    count = res[0] * res[1] * res[2]
    accessors = ext.get("accessors")
    if not isinstance(accessors, dict):
        raise ValueError(f"{where}.accessors: expected an object")
    found = {}
    for name, (component, kind, per_probe) in _ACCESSORS.items():
        want = count * per_probe(bands * bands, d * d)
        found[name] = extension_accessor(
            doc, accessors.get(name), component, kind, want, f"{where}.accessors.{name}"
        )
    bounds = ext.get("bounds") if isinstance(ext.get("bounds"), dict) else {}
    lo = _numbers(bounds.get("min"), (3,), f"{where}.bounds.min")
    hi = _numbers(bounds.get("max"), (3,), f"{where}.bounds.max")
    size = hi - lo
    radius = 0.12 * float(min(size[0], size[2]))  # y is up: the objects move in x and z
    centre = (lo + hi) / 2
    centre[1] = lo[1] + 0.35 * size[1]
    return {
        "resolution": res,
        "depth_resolution": d,
        "origin": [float(v) for v in f @ origin],  # bake frame
        "spacing": [float(v) for v in spacing],
        "sh_from_gltf": [[float(v) for v in row] for row in f],
        "sh_rotor": [float(v) for v in Y_UP_ROTOR * np.array([1.0, -1.0, -1.0, -1.0])],
        "normal_bias": NORMAL_BIAS,
        "side_floor": SIDE_FLOOR,
        "albedo": ALBEDO,
        "accessors": found,
        # the moving objects: a sphere and a box (half size), on an ellipse through the volume
        "sphere_radius": radius,
        "box_half": 0.8 * radius,
        "path_centre": [float(v) for v in centre],
        "path_axes": [float(0.35 * size[0]), float(0.35 * size[2])],
        "path_period": 12.0,  # seconds per loop
    }
