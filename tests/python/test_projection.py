"""Function projection: the paper's light against Green 2003 / the paper's Table 2, and band-limited
functions against scipy's SH."""

from __future__ import annotations

import cgaprt
import numpy as np
import pytest
from cgaprt.apps.lights import paper_light
from cgaprt.core.conventions import cs_phase_signs
from sh_reference import random_directions, real_sh_scipy

# Green 2003, "Spherical Harmonic Lighting: the gritty details": exact coefficients of the light
# (with
# the Condon-Shortley phase).
GREEN_EXACT = np.array(
    [0.398802, -0.210524, 0.286532, 0.281817, -0.314993, 0.0, 0.131378, 0.0, 0.093179]
)
# The paper's Table 2 input (its own stratified Monte-Carlo estimate of the same light).
PAPER_TABLE2 = np.array(
    [0.39809, -0.21072, 0.28598, 0.28165, -0.31430, -0.00145, 0.13110, 0.00041, 0.09321]
)


def test_paper_light_quadrature_gives_greens_exact_values():
    c = cgaprt.project_function(paper_light, 3, method="quadrature", samples=10**6, cs_phase=True)
    assert c.shape == (9,) and c.dtype == np.float64
    np.testing.assert_allclose(c, GREEN_EXACT, atol=1e-5, rtol=0)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_paper_light_montecarlo_is_within_table2_noise(seed):
    c = cgaprt.project_function(
        paper_light, 3, method="montecarlo", samples=10_000, seed=seed, cs_phase=True
    )
    np.testing.assert_allclose(c, PAPER_TABLE2, atol=4e-3, rtol=0)


def test_paper_light_without_cs_phase_flips_odd_m():
    plain = cgaprt.project_function(paper_light, 3, samples=200_000)
    cs = cgaprt.project_function(paper_light, 3, samples=200_000, cs_phase=True)
    np.testing.assert_allclose(plain, cs * cs_phase_signs(3), atol=1e-15)
    np.testing.assert_allclose(cgaprt.convert_convention(plain, False, True), cs, atol=1e-15)


def test_montecarlo_is_seeded():
    a = cgaprt.project_function(paper_light, 3, "montecarlo", 5000, seed=7)
    b = cgaprt.project_function(paper_light, 3, "montecarlo", 5000, seed=7)
    c = cgaprt.project_function(paper_light, 3, "montecarlo", 5000, seed=8)
    np.testing.assert_array_equal(a, b)
    assert np.abs(a - c).max() > 1e-6


def test_montecarlo_converges():
    """Stratified MC error shrinks with the sample count (averaged over seeds)."""

    def err(n):
        return np.mean(
            [
                np.abs(
                    cgaprt.project_function(paper_light, 3, "montecarlo", n, seed=s, cs_phase=True)
                    - GREEN_EXACT
                ).max()
                for s in range(6)
            ]
        )

    assert err(40_000) < 0.6 * err(2_500)


@pytest.mark.parametrize("bands", [1, 3, 5, 8])
def test_band_limited_function_is_recovered_exactly(bands):
    """f = sum c_i Y_i with scipy's SH: quadrature projection returns c (orthonormality)."""
    rng = np.random.default_rng(bands)
    coeffs = rng.standard_normal((bands * bands, 3))
    for cs in (False, True):

        def f(d, cs=cs):
            return real_sh_scipy(d, bands, cs) @ coeffs

        got = cgaprt.project_function(f, bands, "quadrature", samples=20_000, cs_phase=cs)
        assert got.shape == (bands * bands, 3)
        np.testing.assert_allclose(got, coeffs, atol=1e-11)


def test_scalar_and_multichannel_outputs_and_dtypes():
    def f3(d):
        return np.stack([d[:, 2], 2 * d[:, 2], d[:, 0]], -1)

    c3 = cgaprt.project_function(f3, 2, samples=2000)
    c1 = cgaprt.project_function(lambda d: d[:, 2], 2, samples=2000)
    assert c3.shape == (4, 3) and c1.shape == (4,)
    np.testing.assert_allclose(c3[:, 0], c1, atol=1e-15)
    y10 = np.sqrt(3 / (4 * np.pi))
    np.testing.assert_allclose(c1, [0, 0, 1 / y10, 0], atol=1e-12)  # z = Y_10 / sqrt(3/4pi)
    c32 = cgaprt.project_function(lambda d: f3(d).astype(np.float32), 2, samples=2000)
    np.testing.assert_allclose(c32, c3, atol=1e-6)
    cint = cgaprt.project_function(lambda d: np.ones(len(d), dtype=np.int32), 1, samples=100)
    np.testing.assert_allclose(cint, [np.sqrt(4 * np.pi)], rtol=1e-14)


def test_f_is_called_once_with_all_directions():
    calls = []

    def f(d):
        calls.append(d.shape)
        assert d.dtype == np.float64
        np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0, atol=1e-14)
        return d[:, 0]

    cgaprt.project_function(f, 3, "montecarlo", samples=12_345)
    assert calls == [(12_345, 3)]


def test_sample_sets():
    for method in ("quadrature", "montecarlo"):
        for n in (1, 7, 1000, 99_999):
            d, w = cgaprt.sphere_samples(n, method, seed=3)
            assert d.shape == (n, 3) and w.shape == (n,)
            assert abs(w.sum() - 4 * np.pi) < 1e-11
            np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0, atol=1e-14)


def test_thread_count_does_not_change_the_result():
    d = random_directions(5, seed=1)

    def f(x):
        return np.exp(x @ d.T)

    one = cgaprt.project_function(f, 6, samples=50_000, threads=1)
    two = cgaprt.project_function(f, 6, samples=50_000, threads=2)
    five = cgaprt.project_function(f, 6, samples=50_000, threads=5)
    np.testing.assert_array_equal(one, two)
    np.testing.assert_array_equal(one, five)


def test_bad_arguments():
    with pytest.raises(ValueError, match=r"shape \(7, 2, 2\)"):
        cgaprt.project_function(lambda d: np.zeros((len(d), 2, 2)), 3, samples=7)
    with pytest.raises(ValueError, match="expected"):
        cgaprt.project_function(lambda d: np.zeros(len(d) - 1), 3, samples=7)
    with pytest.raises(ValueError, match="expected"):
        cgaprt.project_function(lambda d: 1.0, 3, samples=7)
    with pytest.raises(ValueError, match="real numbers"):
        cgaprt.project_function(lambda d: np.zeros(len(d), complex), 3, samples=7)
    with pytest.raises(ValueError, match="not finite"):
        cgaprt.project_function(lambda d: np.where(d[:, 2] > 0.5, np.nan, 1.0), 3, samples=100)
    with pytest.raises(ValueError, match="method"):
        cgaprt.project_function(paper_light, 3, method="simpson")
    with pytest.raises(ValueError, match="samples"):
        cgaprt.project_function(paper_light, 3, samples=0)
    with pytest.raises(ValueError, match="bands"):
        cgaprt.project_function(paper_light, 0)
    with pytest.raises(ValueError, match="bands"):
        cgaprt.project_function(paper_light, cgaprt.MAX_BANDS + 1)
    with pytest.raises(TypeError, match="callable"):
        cgaprt.project_function(np.zeros(3), 3)
