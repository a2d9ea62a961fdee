"""The one place for cgaprt's SH conventions (every other module imports these).

- Real, orthonormal SH over the unit sphere: integral of Y_i Y_j = delta_ij.
- Flat index i = l(l+1) + m, l = 0..bands-1, m = -l..l; band 1 is ordered (y, z, x).
- z-up: theta is measured from +z, phi from +x towards +y.
- Condon-Shortley phase: OFF by default (cs_phase=False), the convention of the paper's CGA
  construction (its Table 1), three.js and sphericart: Y_1^-1 = +sqrt(3/4pi) y. With
  cs_phase=True (DirectXMath, google/spherical-harmonics, the paper's Table 2, Green 2003) every
  coefficient with odd m is negated. Converting between the two is that negation.
- Coefficient arrays keep the SH index on the last axis for scalar data, (..., n^2), and on the
  second-to-last for RGB, (..., n^2, 3).
- Angles: radians in the Python API (Rotor.from_axis_angle, Rotor.from_euler_xyz, Rotor.angle),
  degrees where a function says degrees=True; degrees on the command line (--axis-angle,
  --euler-xyz, --view) and in reports. The same rotation either way:
  Rotor.from_axis_angle(axis, 90, degrees=True) is `--axis-angle x,y,z,90`.
- Up axis: cgaprt works z-up; a y-up file (glTF always, many OBJ/PLY) is turned z-up by +90 degrees
  about x (below), by load_mesh(path, up="y") and `cgaprt bake --up y` alike (default: "y" for
  glTF, "z" otherwise: cgaprt.io.mesh.default_up); UP_AXES below lists the axes a file may have.

Longer explanations, with the tests that check each convention: docs/conventions.md.
"""

from __future__ import annotations

import math

import numpy as np

# The up axes a mesh file may have (`load_mesh(up=...)`, `cgaprt bake --up`, bake-many's `up`).
UP_AXES = ("z", "y")
# The basis, as the files cgaprt writes (transfer, probes, texels) record it in their metadata.
SH_BASIS = "real orthonormal SH, index l(l+1)+m, z-up (theta from +z)"

# A y-up mesh (most OBJ, PLY and every glTF file) is turned into cgaprt's z-up frame by +90 degrees
# about x: (x, y, z) -> (x, -z, y). `cgaprt bake --up y` does this before baking.
Z_UP_FROM_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
# Its inverse, the frame change from cgaprt's z-up frame to the y-up frame of glTF, three.js and
# WebXR: (x, y, z) -> (x, z, -y) (-90 degrees about x; cgaprt/io/engine_formats.py,
# cgaprt/io/gltf.py).
Y_UP_MATRIX = Z_UP_FROM_Y_UP.T.copy()


def z_up_from_y_up(points: np.ndarray) -> np.ndarray:
    """(N, 3) points or normals of a y-up mesh in the z-up frame (exact: a permutation and a
    sign)."""
    a = np.asarray(points)
    return np.stack([a[:, 0], -a[:, 2], a[:, 1]], axis=1)


def sh_index(l: int, m: int) -> int:
    """Flat index of (l, m): l(l+1) + m."""
    if l < 0 or abs(m) > l:
        raise ValueError(f"invalid SH index l={l}, m={m} (need l >= 0 and |m| <= l)")
    return l * (l + 1) + m


def num_coeffs(bands: int) -> int:
    """Number of coefficients of `bands` bands (l = 0..bands-1): bands^2."""
    return bands * bands


def bands_from_count(count: int, what: str = "coefficient array") -> int:
    """Inverse of num_coeffs; a clear error when `count` is not a perfect square."""
    bands = math.isqrt(int(count))
    if bands < 1 or bands * bands != count:
        raise ValueError(
            f"{what}: {count} coefficients is not a square n^2 (expected 1, 4, 9, 16, ...)"
        )
    return bands


def lm_of_index(i: int) -> tuple[int, int]:
    """(l, m) of flat index i, as Python ints (also for numpy integers: they print as plain
    numbers)."""
    i = int(i)
    l = math.isqrt(i)
    return l, i - l * (l + 1)


def cs_phase_signs(bands: int) -> np.ndarray:
    """(n^2,) float64 array: -1 for odd m, +1 otherwise. Multiplying coefficients without the
    Condon-Shortley phase by it gives them with the phase, and back."""
    return np.array([(-1.0) ** (lm_of_index(i)[1] % 2) for i in range(num_coeffs(bands))])
