"""SH light in the conventions engines read, and back: three.js, WebXR, cgaprt's own JSON.

The frame change (used here and by the glTF export, cgaprt/io/gltf.py): cgaprt's light frame is
z-up;
glTF, three.js and WebXR are y-up. A direction d in cgaprt's frame is the direction
Y_UP_MATRIX @ d = (x, z, -y) there, the same map as Blender's glTF exporter applies to positions.
It is a proper rotation (-90 degrees about x), so SH coefficients convert EXACTLY by the SH
rotation of that rotor (``to_y_up`` / ``from_y_up``): f_y(Md) = f_z(d) for every direction.

Formats (each checked in tests/python/test_engine_formats.py by running three.js's own code under
node):

- ``"threejs"``: what ``LightProbe.toJSON()`` writes and ``ObjectLoader`` reads: a JSON object whose
  ``object.sh`` is ``SphericalHarmonics3.toArray()``, 9 RGB triples [c0.r, c0.g, c0.b, c1.r, ...].
  RADIANCE coefficients (three applies the cosine lobe in ``getIrradianceAt`` and its shaders), in
  three's basis: the real orthonormal SH without Condon-Shortley phase, index l(l+1)+m, evaluated on
  three's y-up world coordinates (so its "z" axis is the glTF/three z, not the up axis). 3 bands.
- ``"webxr"``: ``{"sphericalHarmonicsCoefficients": [27 floats]}``, the layout of
  ``XRLightProbe``'s estimate as three's ``XREstimatedLight`` consumes it (copied straight into
  ``LightProbe.sh.fromArray``): the same numbers as "threejs". 3 bands.
- ``"cgaprt"``: cgaprt's coefficient JSON (cgaprt/io/coefficients.py): any band count, z-up, the
file's
  cs_phase.

DirectXMath (separate R, G, B arrays, with the Condon-Shortley phase), google/spherical-harmonics,
Filament and glTF's EXT_lights_image_based are not offered: their code could not be run here to
check the numbers (cgaprt.convert_convention covers the Condon-Shortley sign they need).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..core.conventions import Y_UP_MATRIX, num_coeffs
from ..core.rotate import rotate
from .coefficients import Coefficients, as_rgb, from_dict, to_dict

__all__ = [
    "FORMATS",
    "Y_UP_MATRIX",
    "Y_UP_ROTOR",
    "to_y_up",
    "from_y_up",
    "to_format",
    "from_format",
    "detect_format",
]

FORMATS = ("cgaprt", "threejs", "webxr")
THREE_BANDS = 3  # three's SphericalHarmonics3 and WebXR hold exactly l <= 2

# Y_UP_MATRIX (x, y, z) -> (x, z, -y) is defined in cgaprt/core/conventions.py (the inverse of
# Z_UP_FROM_Y_UP).
# The rotor of Y_UP_MATRIX, (w, x, y, z) = (cos 45, -sin 45, 0, 0): -90 degrees about x.
Y_UP_ROTOR = np.array([math.sqrt(0.5), -math.sqrt(0.5), 0.0, 0.0])


def _rotate(coeffs: np.ndarray, rotor: np.ndarray, cs_phase: bool) -> np.ndarray:
    return rotate(coeffs, rotor, method="exact", cs_phase=cs_phase)


def to_y_up(coeffs, cs_phase: bool = False) -> np.ndarray:
    """SH coefficients (any shape cgaprt.rotate takes) from cgaprt's z-up frame to the y-up frame:
    the result evaluated at Y_UP_MATRIX @ d equals the input evaluated at d."""
    return _rotate(np.asarray(coeffs), Y_UP_ROTOR, cs_phase)


def from_y_up(coeffs, cs_phase: bool = False) -> np.ndarray:
    """Inverse of to_y_up (y-up frame -> cgaprt's z-up frame)."""
    inverse = Y_UP_ROTOR * np.array([1.0, -1.0, -1.0, -1.0])
    return _rotate(np.asarray(coeffs), inverse, cs_phase)


def _three_bands(c: Coefficients, fmt: str) -> np.ndarray:
    """(9, 3) radiance without CS phase, z-up; fewer bands are zero-padded (exact), more refused."""
    if c.bands > THREE_BANDS:
        raise ValueError(
            f"format {fmt!r} holds 3 bands (9 coefficients) but the light has {c.bands} bands; "
            f"project it with --bands 3 (or drop the higher bands explicitly)"
        )
    rgb = np.zeros((num_coeffs(THREE_BANDS), 3))
    rgb[: num_coeffs(c.bands)] = c.in_convention(cs_phase=False)
    return rgb


def to_format(c: Coefficients, fmt: str) -> Any:
    """The JSON-ready document of light `c` in format `fmt` (module docstring)."""
    if fmt == "cgaprt":
        return to_dict(c)
    if fmt not in FORMATS:
        raise ValueError(f"unknown format {fmt!r} (known: {', '.join(FORMATS)})")
    flat = [float(v) for v in to_y_up(_three_bands(c, fmt)).reshape(-1)]
    if fmt == "webxr":
        return {"sphericalHarmonicsCoefficients": flat}
    # LightProbe.toJSON()'s layout (three's Object3D JSON format 4.x), identity transform.
    return {
        "metadata": {"version": 4.6, "type": "Object", "generator": "cgaprt"},
        "object": {
            "uuid": "00000000-0000-4000-8000-000000000000",
            "type": "LightProbe",
            "layers": 1,
            "matrix": [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0],
            "up": [0, 1, 0],
            "color": 0xFFFFFF,
            "intensity": 1.0,
            "sh": flat,
        },
    }


def _flat27(values: Any, what: str) -> np.ndarray:
    if (
        not isinstance(values, list)
        or len(values) != 27
        or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
    ):
        raise ValueError(f"{what}: expected a list of 27 numbers (9 RGB coefficients)")
    a = np.array(values, dtype=np.float64).reshape(9, 3)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: contains NaN or infinite values")
    return a


def from_format(doc: Any, fmt: str, what: str = "input") -> Coefficients:
    """Coefficients (z-up, no Condon-Shortley phase for three/WebXR) from a document of format
    `fmt`."""
    if fmt == "cgaprt":
        return from_dict(doc, what)
    if fmt == "webxr":
        if not isinstance(doc, dict) or "sphericalHarmonicsCoefficients" not in doc:
            raise ValueError(
                f"{what}: expected an object with 'sphericalHarmonicsCoefficients' (WebXR)"
            )
        flat = _flat27(
            doc["sphericalHarmonicsCoefficients"], f"{what}: sphericalHarmonicsCoefficients"
        )
    elif fmt == "threejs":
        obj = doc.get("object") if isinstance(doc, dict) else None
        if not isinstance(obj, dict) or obj.get("type") != "LightProbe" or "sh" not in obj:
            raise ValueError(
                f"{what}: expected three.js LightProbe JSON (object.type 'LightProbe' with 'sh')"
            )
        flat = _flat27(obj["sh"], f"{what}: object.sh")
        intensity = obj.get("intensity", 1.0)
        if not isinstance(intensity, (int, float)) or not math.isfinite(intensity):
            raise ValueError(f"{what}: object.intensity must be a finite number")
        flat = flat * float(intensity)  # three scales the probe's irradiance by it
    else:
        raise ValueError(f"unknown format {fmt!r} (known: {', '.join(FORMATS)})")
    return Coefficients(
        coeffs=as_rgb(from_y_up(flat), what), cs_phase=False, source=f"{fmt}: {what}"
    )


def detect_format(doc: Any) -> str:
    """Which of FORMATS a parsed JSON document is in (ValueError if none)."""
    if isinstance(doc, dict):
        if doc.get("format") == "cgaprt-sh-coefficients":
            return "cgaprt"
        if "sphericalHarmonicsCoefficients" in doc:
            return "webxr"
        if isinstance(doc.get("object"), dict) and doc["object"].get("type") == "LightProbe":
            return "threejs"
    raise ValueError(
        "not a recognised SH light document (cgaprt coefficient JSON, three.js LightProbe JSON "
        "or WebXR sphericalHarmonicsCoefficients)"
    )
