"""Built-in analytic lights (functions of unit directions, z-up: theta from +z, phi = atan2(y,
x))."""

from __future__ import annotations

import numpy as np

# The paper's light has sharp edges: many quadrature directions keep its projection accurate to
# ~1e-5
# (the command line's builtin:paper, the demo and `cgaprt reproduce`).
PAPER_LIGHT_SAMPLES = 200_000


def paper_light(dirs: np.ndarray) -> np.ndarray:
    """The paper's test light (its equation 29, as corrected in README.md ("The paper, checked")):

        light(theta, phi) = max(0, 5 cos(theta) - 4) + max(0, -4 sin(theta - pi) cos(phi - 2.5) - 3)

    A disc around +z plus a lobe near the equator at phi = 2.5 rad. This is the light of Green 2003
    ("Spherical Harmonic Lighting: the gritty details"), whose exact coefficients with the
    Condon-Shortley phase are 0.398802, -0.210524, 0.286532, 0.281817, -0.314993, 0, 0.131378, 0,
    0.093179.

    dirs: (..., 3) unit directions. Returns (...,) float64.
    """
    d = np.asarray(dirs, dtype=np.float64)
    if d.shape[-1:] != (3,):
        raise ValueError(f"dirs must have shape (..., 3), got {d.shape}")
    theta = np.arccos(np.clip(d[..., 2], -1.0, 1.0))
    phi = np.arctan2(d[..., 1], d[..., 0])
    return np.maximum(0.0, 5.0 * np.cos(theta) - 4.0) + np.maximum(
        0.0, -4.0 * np.sin(theta - np.pi) * np.cos(phi - 2.5) - 3.0
    )
