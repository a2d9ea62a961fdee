"""Batched PRT shading against numpy, conventions and band handling."""

from __future__ import annotations

import cgaprt
import numpy as np
import pytest
from cgaprt.core.conventions import cs_phase_signs


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_shade_equals_matrix_product(dtype):
    rng = np.random.default_rng(0)
    T = rng.normal(size=(50_000, 16)).astype(dtype)  # large enough for the threaded path
    L = rng.normal(size=(16, 3))
    rgb = cgaprt.shade(T, L)
    assert rgb.dtype == dtype and rgb.shape == (50_000, 3)
    tol = 1e-5 if dtype == np.float32 else 1e-12
    np.testing.assert_allclose(rgb, T.astype(np.float64) @ L, rtol=tol, atol=tol)
    # non-contiguous input is accepted
    np.testing.assert_allclose(cgaprt.shade(np.asfortranarray(T), L), rgb, rtol=tol, atol=tol)


def test_light_bands_are_truncated_or_zero_padded():
    rng = np.random.default_rng(1)
    T = rng.normal(size=(10, 9)).astype(np.float32)
    L16 = rng.normal(size=(16, 3))
    np.testing.assert_allclose(cgaprt.shade(T, L16), T @ L16[:9], rtol=1e-5, atol=1e-6)
    L4 = L16[:4]
    np.testing.assert_allclose(cgaprt.shade(T, L4), T[:, :4] @ L4, rtol=1e-5, atol=1e-6)
    grey = L16[:9, 0]
    np.testing.assert_allclose(
        cgaprt.shade(T, grey), np.repeat((T @ grey)[:, None], 3, 1), rtol=1e-5, atol=1e-6
    )


def test_albedo_factor_and_convention_conversion():
    rng = np.random.default_rng(2)
    T = rng.normal(size=(7, 9))
    L = rng.normal(size=(9, 3))
    base = T @ L
    np.testing.assert_allclose(cgaprt.shade(T, L, albedo=0.5), 0.5 * base)
    np.testing.assert_allclose(cgaprt.shade(T, L, albedo=[1.0, 0.5, 0.0]), base * [1.0, 0.5, 0.0])
    a = np.linspace(0, 1, 7)
    np.testing.assert_allclose(cgaprt.shade(T, L, albedo=a), base * a[:, None])
    # a plain array is in the default convention (no CS phase); a CS-phase light is converted
    np.testing.assert_allclose(cgaprt.shade(T, L * cs_phase_signs(3)[:, None], cs_phase=True), base)


def test_shade_errors():
    T = np.zeros((4, 9))
    with pytest.raises(ValueError, match="light_coeffs: expected shape"):
        cgaprt.shade(T, np.zeros((9, 4)))
    with pytest.raises(ValueError, match="light_coeffs: 8 coefficients is not a square"):
        cgaprt.shade(T, np.zeros((8, 3)))
    with pytest.raises(ValueError, match="transfer: 8 coefficients is not a square"):
        cgaprt.shade(np.zeros((4, 8)), np.zeros((9, 3)))
    with pytest.raises(ValueError, match="albedo: shape"):
        cgaprt.shade(T, np.zeros((9, 3)), albedo=np.ones(5))
