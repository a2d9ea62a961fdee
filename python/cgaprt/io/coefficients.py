"""Reading and writing SH light coefficients as JSON, with their convention recorded in the file.

Schema (format "cgaprt-sh-coefficients", version 1); every key below is written, the ones
marked (required) are required on reading:

    {
      "format": "cgaprt-sh-coefficients",          (required) identifies the file
      "version": 1,                                 (required)
      "bands": 3,                                   (required) n; there are n^2 rows
      "cs_phase": false,                            (required) true = with the Condon-Shortley phase
                                                    (odd-m coefficients negated, as in DirectXMath
                                                    and
                                                    the paper's Table 2); false = without (three.js,
                                                    sphericart, cgaprt's default)
      "index_order": "l(l+1)+m",                    (required) flat index; band 1 is (y, z, x)
      "up_axis": "z",                               (required) theta measured from +z
      "normalization": "orthonormal",               integral of Y_i Y_j over the sphere = delta_ij
      "channels": ["r", "g", "b"],
      "coefficients": [[r, g, b], ...],             (required) n^2 rows of 3 finite numbers, i.e.
      (n^2, 3);
                                                    row i is the coefficient of Y_i (radiance units
                                                    of the source)
      "source": "...",                              free text: where the coefficients came from
      "rotation": {"rotor_wxyz": [w, x, y, z], "method": "exact"}   optional: applied rotations, in
      order
    }

The rotor is (w, x, y, z) meaning R = w - x e23 - y e31 - z e12 (the quaternion; see the
README's "Conventions"), and rotations rotate the function: g(s) = f(R^-1 s).
Only index_order "l(l+1)+m" and up_axis "z" are accepted on reading (they are the only ones
cgaprt writes); a file in another convention gets a clear error instead of silently wrong light.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core.conventions import bands_from_count, cs_phase_signs
from . import atomic

FORMAT = "cgaprt-sh-coefficients"
VERSION = 1
INDEX_ORDER = "l(l+1)+m"
UP_AXIS = "z"


@dataclass
class Coefficients:
    """SH light coefficients (n^2, 3) float64 plus the convention they are stored in."""

    coeffs: np.ndarray
    cs_phase: bool = False
    source: str = ""
    rotations: list[dict[str, Any]] = field(default_factory=list)

    @property
    def bands(self) -> int:
        return bands_from_count(self.coeffs.shape[0])

    def in_convention(self, cs_phase: bool) -> np.ndarray:
        """The coefficients converted to the requested Condon-Shortley convention (a copy)."""
        c = np.array(self.coeffs, dtype=np.float64)
        if bool(cs_phase) != bool(self.cs_phase):
            c *= cs_phase_signs(self.bands)[:, None]
        return c


def as_rgb(coeffs: Any, what: str = "coefficients") -> np.ndarray:
    """(n^2,) grey or (n^2, 3) RGB -> (n^2, 3) float64; checks shape, count and finiteness."""
    c = np.asarray(coeffs, dtype=np.float64)
    if c.ndim == 1:
        c = np.repeat(c[:, None], 3, axis=1)
    if c.ndim != 2 or c.shape[1] != 3:
        raise ValueError(f"{what}: expected shape (n^2,) or (n^2, 3), got {c.shape}")
    bands_from_count(c.shape[0], what)
    if not np.all(np.isfinite(c)):
        raise ValueError(f"{what}: contains NaN or infinite values")
    return c


def to_dict(c: Coefficients) -> dict[str, Any]:
    rgb = as_rgb(c.coeffs)
    return {
        "format": FORMAT,
        "version": VERSION,
        "bands": bands_from_count(rgb.shape[0]),
        "cs_phase": bool(c.cs_phase),
        "index_order": INDEX_ORDER,
        "up_axis": UP_AXIS,
        "normalization": "orthonormal",
        "channels": ["r", "g", "b"],
        "coefficients": [[float(v) for v in row] for row in rgb],
        "source": str(c.source),
        "rotation": list(c.rotations),
    }


def write_coefficients(path: str | os.PathLike, c: Coefficients) -> None:
    """Write `c` to `path` (atomically) in the schema above."""
    atomic.write_text(path, json.dumps(to_dict(c), indent=2) + "\n")


def from_dict(d: Any, what: str = "coefficient file") -> Coefficients:
    if not isinstance(d, dict):
        raise ValueError(f"{what}: expected a JSON object, got {type(d).__name__}")
    if d.get("format") != FORMAT:
        raise ValueError(f"{what}: 'format' must be {FORMAT!r}, got {d.get('format')!r}")
    if isinstance(d.get("version"), bool) or d.get("version") != VERSION:
        raise ValueError(
            f"{what}: unsupported version {d.get('version')!r} (this cgaprt reads {VERSION})"
        )
    for key in ("bands", "cs_phase", "index_order", "up_axis", "coefficients"):
        if key not in d:
            raise ValueError(f"{what}: missing key {key!r}")
    if d["index_order"] != INDEX_ORDER:
        raise ValueError(
            f"{what}: index_order {d['index_order']!r} is not supported (only {INDEX_ORDER!r})"
        )
    if d["up_axis"] != UP_AXIS:
        raise ValueError(
            f"{what}: up_axis {d['up_axis']!r} is not supported (only {UP_AXIS!r}; rotate the "
            "light first)"
        )
    if not isinstance(d["cs_phase"], bool):
        raise ValueError(f"{what}: 'cs_phase' must be true or false, got {d['cs_phase']!r}")
    bands = d["bands"]
    if not isinstance(bands, int) or isinstance(bands, bool) or bands < 1:
        raise ValueError(f"{what}: 'bands' must be a positive integer, got {bands!r}")
    rows = d["coefficients"]
    if not isinstance(rows, list) or not all(
        isinstance(r, list)
        and len(r) == 3
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in r)
        for r in rows
    ):
        raise ValueError(f"{what}: 'coefficients' must be a list of [r, g, b] number triples")
    for i, r in enumerate(rows):
        for j, v in enumerate(r):
            if not is_finite_number(v):
                shown = "an integer beyond float64" if isinstance(v, int) else repr(v)
                raise ValueError(f"{what}: coefficients[{i}][{j}]: {shown} is out of range")
    if len(rows) != bands * bands:
        raise ValueError(
            f"{what}: {len(rows)} coefficient rows but bands = {bands} needs {bands * bands}"
        )
    coeffs = np.array(rows, dtype=np.float64).reshape(bands * bands, 3)
    if not np.all(np.isfinite(coeffs)):
        raise ValueError(f"{what}: coefficients contain NaN or infinite values")
    rotations = d.get("rotation", [])
    if not isinstance(rotations, list):
        raise ValueError(f"{what}: 'rotation' must be a list")
    return Coefficients(
        coeffs=coeffs, cs_phase=d["cs_phase"], source=str(d.get("source", "")), rotations=rotations
    )


def _reject_constant(name: str) -> None:
    raise ValueError(f"non-finite number {name}")


def read_coefficients(path: str | os.PathLike) -> Coefficients:
    """Read and validate a coefficient file; ValueError / FileNotFoundError with the file name."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"coefficient file {p!r} does not exist")
    try:
        with open(p, "rb") as fh:
            data = json.loads(fh.read().decode("utf-8"), parse_constant=_reject_constant)
    except (UnicodeDecodeError, json.JSONDecodeError, ValueError, RecursionError) as exc:
        raise ValueError(f"coefficient file {p!r} is not valid JSON: {exc}") from None
    return from_dict(data, what=f"coefficient file {p!r}")


def is_finite_number(v: Any) -> bool:
    """A JSON number (not a boolean) that float64 holds finitely: an integer of 400 digits is not
    (and gives False rather than OverflowError)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    try:
        return math.isfinite(float(v))
    except OverflowError:
        return False
