"""Independent reference for the rotation tests: SH re-projection of a rotated function by
Gauss-Legendre x uniform-phi quadrature, with scipy's real SH (sh_reference.py; no cgaprt code)."""

from __future__ import annotations

import numpy as np
from sh_reference import real_sh_scipy as real_sh


def quadrature(bands: int) -> tuple[np.ndarray, np.ndarray]:
    """Directions (M, 3) and weights (M,) integrating products of two band-< `bands` SH exactly
    (polynomial degree <= 2(bands-1) in cos theta, azimuthal frequency <= 2(bands-1))."""
    rows = bands + 1
    cos_t, w_t = np.polynomial.legendre.leggauss(rows)
    nphi = 2 * bands + 1
    phi = 2 * np.pi * np.arange(nphi) / nphi
    ct, ph = np.meshgrid(cos_t, phi, indexing="ij")
    st = np.sqrt(1 - ct**2)
    dirs = np.stack([st * np.cos(ph), st * np.sin(ph), ct], axis=-1).reshape(-1, 3)
    weights = np.repeat(w_t * (2 * np.pi / nphi), nphi)
    return dirs, weights


def reproject_rotated(coeffs: np.ndarray, matrix: np.ndarray, cs_phase: bool = False) -> np.ndarray:
    """Coefficients of g(s) = f(M^T s), f = sum_i c_i Y_i, by quadrature. coeffs (n^2,) or (n^2,
    C)."""
    c = np.asarray(coeffs, dtype=np.float64)
    bands = int(round(np.sqrt(c.shape[0])))
    dirs, w = quadrature(bands)
    y_at_s = real_sh(dirs, bands, cs_phase)
    y_at_rinv_s = real_sh(dirs @ np.asarray(matrix), bands, cs_phase)  # rows: (M^T s)^T = s^T M
    g = y_at_rinv_s @ c
    return (y_at_s * w[:, None]).T @ g
