"""Irradiance: cosine-lobe factors against numerical integrals, Funk-Hecke against brute-force
hemisphere quadrature with scipy's SH, Ramamoorthi-Hanrahan's quadratic form, windows."""

from __future__ import annotations

import cgaprt
import numpy as np
import pytest
from cgaprt.core.conventions import cs_phase_signs
from scipy.integrate import quad
from scipy.special import eval_legendre
from sh_reference import random_directions, real_sh_scipy


def test_cosine_lobe_known_values():
    a = cgaprt.cosine_lobe(9)
    np.testing.assert_allclose(
        a[:5], [np.pi, 2 * np.pi / 3, np.pi / 4, 0.0, -np.pi / 24], atol=1e-15
    )
    np.testing.assert_allclose(a[6], np.pi / 64, atol=1e-15)
    assert a[3] == 0 and a[5] == 0 and a[7] == 0


def test_cosine_lobe_against_numerical_integral():
    """A_l = 2 pi * integral_0^1 P_l(t) t dt (Funk-Hecke for max(0, cos))."""
    a = cgaprt.cosine_lobe(20)
    for l in range(20):
        ref = 2 * np.pi * quad(lambda t: eval_legendre(l, t) * t, 0, 1, epsabs=1e-14, limit=200)[0]
        assert abs(a[l] - ref) < 1e-12, l


def _hemisphere_irradiance(normal, coeffs, bands, cs_phase, n_theta=40, n_phi=80):
    """integral of L(s) max(0, n.s) ds over the hemisphere around n: Gauss-Legendre in cos(angle to
    n)
    on [0, 1] times uniform phi, exact for the polynomial integrand (L band-limited)."""
    n = normal / np.linalg.norm(normal)
    t = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    t /= np.linalg.norm(t)
    b = np.cross(n, t)
    x, w = np.polynomial.legendre.leggauss(n_theta)
    mu, wmu = 0.5 * (x + 1), 0.5 * w
    phi = 2 * np.pi * (np.arange(n_phi) + 0.5) / n_phi
    s = (
        np.sqrt(1 - mu**2)[:, None, None]
        * (np.cos(phi)[None, :, None] * t + np.sin(phi)[None, :, None] * b)
        + mu[:, None, None] * n
    )
    L = real_sh_scipy(s.reshape(-1, 3), bands, cs_phase) @ coeffs
    weights = (wmu * mu)[:, None] * np.full((1, n_phi), 2 * np.pi / n_phi)
    return np.tensordot(weights.reshape(-1), L.reshape(-1, *coeffs.shape[1:]), axes=1)


@pytest.mark.parametrize("bands", [1, 2, 3, 5, 8])
def test_irradiance_at_equals_brute_force_integral(bands):
    rng = np.random.default_rng(bands)
    coeffs = rng.standard_normal((bands * bands, 3))
    normals = random_directions(6, seed=bands)
    for cs in (False, True):
        got = cgaprt.irradiance_at(normals, coeffs, cs_phase=cs)
        assert got.shape == (6, 3)
        for k, n in enumerate(normals):
            np.testing.assert_allclose(
                got[k], _hemisphere_irradiance(n, coeffs, bands, cs), atol=1e-11
            )


def test_constant_radiance_gives_pi():
    c = np.zeros(9)
    c[0] = np.sqrt(4 * np.pi)  # L = 1 everywhere
    e = cgaprt.irradiance_at(random_directions(10), c)
    np.testing.assert_allclose(e, np.pi, atol=1e-14)
    np.testing.assert_allclose(
        cgaprt.irradiance_coeffs(c)[0], np.pi * np.sqrt(4 * np.pi), atol=1e-13
    )


def test_ramamoorthi_hanrahan_quadratic_form():
    """E(n) = c1 L22 (x^2 - y^2) + c3 L20 z^2 + c4 L00 - c5 L20
              + 2 c1 (L2-2 xy + L21 xz + L2-1 yz) + 2 c2 (L11 x + L1-1 y + L10 z)
    (their real SH are without the Condon-Shortley phase, as cgaprt's default)."""
    c1, c2, c3, c4, c5 = 0.429043, 0.511664, 0.743125, 0.886227, 0.247708
    L = np.random.default_rng(5).standard_normal(9)
    n = random_directions(50, seed=9)
    x, y, z = n.T
    rh = (
        c1 * L[8] * (x * x - y * y)
        + c3 * L[6] * z * z
        + c4 * L[0]
        - c5 * L[6]
        + 2 * c1 * (L[4] * x * y + L[7] * x * z + L[5] * y * z)
        + 2 * c2 * (L[3] * x + L[1] * y + L[2] * z)
    )
    np.testing.assert_allclose(cgaprt.irradiance_at(n, L), rh, atol=2e-5)


def test_irradiance_coeffs_scale_bands_and_are_convention_free():
    rng = np.random.default_rng(2)
    L = rng.standard_normal((16, 3))
    E = cgaprt.irradiance_coeffs(L)
    a = cgaprt.cosine_lobe(4)
    per_row = np.repeat(a, [1, 3, 5, 7])
    np.testing.assert_allclose(E, L * per_row[:, None], atol=1e-15)
    signs = cs_phase_signs(4)[:, None]
    np.testing.assert_allclose(cgaprt.irradiance_coeffs(L * signs), E * signs, atol=1e-15)
    # evaluating irradiance coefficients with sh_eval is what irradiance_at does
    n = random_directions(20, seed=3)
    np.testing.assert_allclose(cgaprt.sh_eval(n, 4) @ E, cgaprt.irradiance_at(n, L), atol=1e-12)
    np.testing.assert_allclose(
        cgaprt.irradiance_at(n, L * signs, cs_phase=True), cgaprt.irradiance_at(n, L), atol=1e-12
    )


def test_windows():
    np.testing.assert_allclose(cgaprt.sh_window(3, "hanning"), [1.0, 0.75, 0.25], atol=1e-15)
    np.testing.assert_allclose(
        cgaprt.sh_window(3, "lanczos"),
        [1.0, np.sin(np.pi / 3) / (np.pi / 3), np.sin(2 * np.pi / 3) / (2 * np.pi / 3)],
        atol=1e-15,
    )
    np.testing.assert_allclose(
        cgaprt.sh_window(5, "hanning", width=2), [1.0, 0.5, 0, 0, 0], atol=1e-15
    )
    np.testing.assert_allclose(cgaprt.sh_window(4, None), 1.0)
    L = np.random.default_rng(1).standard_normal((9, 3))
    for win in ("hanning", "lanczos"):
        w = np.repeat(cgaprt.sh_window(3, win, 3.5), [1, 3, 5])[:, None]
        np.testing.assert_allclose(
            cgaprt.irradiance_coeffs(L, win, window_width=3.5),
            cgaprt.irradiance_coeffs(L) * w,
            atol=1e-15,
        )
        n = random_directions(8)
        np.testing.assert_allclose(
            cgaprt.irradiance_at(n, L, win, window_width=3.5),
            cgaprt.irradiance_at(n, L * w),
            atol=1e-13,
        )


def test_windowing_reduces_ringing_of_a_small_bright_source():
    """A narrow lobe projected to 8 bands rings into negative irradiance away from it; both windows
    shrink the undershoot relative to the peak."""
    a = np.array([0.0, 0.0, 1.0])
    c = cgaprt.project_function(lambda d: np.exp(200 * (d @ a - 1)), 8, samples=200_000)
    t = np.linspace(0, np.pi, 2001)
    n = np.stack([np.sin(t), 0 * t, np.cos(t)], -1)

    def undershoot(window):
        e = cgaprt.irradiance_at(n, c, window)
        return -e.min() / e.max()

    raw = undershoot(None)
    assert raw > 5e-3
    assert undershoot("hanning") < 0.7 * raw
    assert undershoot("lanczos") < 0.7 * raw


def test_dtypes_and_shapes():
    L = np.random.default_rng(0).standard_normal(9)
    n = random_directions(12).reshape(3, 4, 3)
    e64 = cgaprt.irradiance_at(n, L)
    e32 = cgaprt.irradiance_at(n.astype(np.float32), L.astype(np.float32))
    assert e64.shape == (3, 4) and e64.dtype == np.float64 and e32.dtype == np.float32
    np.testing.assert_allclose(e32, e64, rtol=1e-5, atol=1e-5)
    rgb = cgaprt.irradiance_at(n, np.stack([L, 2 * L, 3 * L], -1))
    assert rgb.shape == (3, 4, 3)
    np.testing.assert_allclose(rgb[..., 1], 2 * e64, atol=1e-13)
    assert cgaprt.irradiance_coeffs(L.astype(np.float32)).dtype == np.float32
    # unnormalised normals are normalised
    np.testing.assert_allclose(cgaprt.irradiance_at(5 * n, L), e64, atol=1e-13)


def test_errors():
    with pytest.raises(ValueError, match="not a square"):
        cgaprt.irradiance_coeffs(np.zeros(8))
    with pytest.raises(ValueError, match="window"):
        cgaprt.irradiance_coeffs(np.zeros(9), "gauss")
    with pytest.raises(ValueError, match="window_width"):
        cgaprt.irradiance_coeffs(np.zeros(9), "hanning", window_width=-1)
    with pytest.raises(ValueError, match="normal 1"):
        cgaprt.irradiance_at(np.array([[0, 0, 1.0], [0, 0, 0]]), np.zeros(9))
    with pytest.raises(ValueError, match=r"\(\.\.\., 3\)"):
        cgaprt.irradiance_at(np.zeros((4, 2)), np.zeros(9))
    with pytest.raises(ValueError, match="bands"):
        cgaprt.cosine_lobe(0)
