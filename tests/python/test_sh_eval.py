"""cgaprt.sh_eval (generated from specs/sh_eval.cga) against scipy and the CGA construction."""

import cgaprt
import ga_reference as ref
import numpy as np
import pytest
from cgaprt.generator.pipeline import SPEC_DIR
from sh_reference import random_directions, real_sh_scipy


@pytest.mark.parametrize("cs_phase", [False, True])
@pytest.mark.parametrize("bands", range(1, 9))
def test_matches_scipy_float64_and_float32(bands, cs_phase):
    d = random_directions(100_000, seed=bands)
    want = real_sh_scipy(d, bands, cs_phase)
    got64 = cgaprt.sh_eval(d, bands, cs_phase=cs_phase)
    assert got64.dtype == np.float64 and got64.shape == (100_000, bands * bands)
    np.testing.assert_allclose(got64, want, atol=1e-12, rtol=0)
    got32 = cgaprt.sh_eval(d.astype(np.float32), bands, cs_phase=cs_phase)
    assert got32.dtype == np.float32
    np.testing.assert_allclose(got32, want, atol=2e-5, rtol=0)


def sphere_quadrature(bands):
    """Gauss-Legendre in cos(theta) times equal steps in phi: exact for the products of two SH of
    up to `bands` bands (polynomials of degree <= 2 (bands - 1) on the sphere)."""
    nodes, weights = np.polynomial.legendre.leggauss(bands + 1)
    phi = (np.arange(2 * bands + 2) + 0.5) * (2 * np.pi / (2 * bands + 2))
    ct, p = np.meshgrid(nodes, phi, indexing="ij")
    st = np.sqrt(1 - ct**2)
    dirs = np.stack([st * np.cos(p), st * np.sin(p), ct], axis=-1).reshape(-1, 3)
    w = np.repeat(weights, phi.size) * (2 * np.pi / phi.size)
    return dirs, w


@pytest.mark.parametrize("cs_phase", [False, True])
def test_orthonormal_by_quadrature(cs_phase):
    """Every pair of the 64 functions of 8 bands: the integral of Y_i Y_j over the sphere is
    delta_ij."""
    dirs, w = sphere_quadrature(8)
    y = cgaprt.sh_eval(dirs, 8, cs_phase=cs_phase)
    gram = y.T @ (w[:, None] * y)
    np.testing.assert_allclose(gram, np.eye(64), atol=1e-12, rtol=0)


def test_default_convention_is_without_cs_phase():
    d = random_directions(10)
    y = cgaprt.sh_eval(d, 2)
    np.testing.assert_allclose(y[:, 1], np.sqrt(3 / (4 * np.pi)) * d[:, 1], atol=1e-15)  # +0.4886 y
    np.testing.assert_allclose(
        y[:, 3], np.sqrt(3 / (4 * np.pi)) * d[:, 0], atol=1e-15
    )  # +0.4886 x, no CS sign


def test_band1_equals_the_cga_construction_on_the_reference_algebra():
    """The spec, run on the dense numeric reference (no simplification), gives the kernel's band
    1."""
    d = random_directions(2000, seed=9)
    out = ref.evaluate_spec(SPEC_DIR / "sh_eval.cga", {"s": ref.NumericAlgebra.vector(d)})
    cga_band1 = np.stack([out[n].scalar_part() for n in ("y1m1", "y10", "y11")], axis=-1)
    np.testing.assert_allclose(cgaprt.sh_eval(d, 2)[:, 1:4], cga_band1, atol=1e-12)


def test_generated_band1_kernel_through_pybind11_equals_reference():
    d = random_directions(500, seed=11)
    out = ref.evaluate_spec(SPEC_DIR / "sh_eval.cga", {"s": ref.NumericAlgebra.vector(d)})
    want = np.stack([out[n].scalar_part() for n in ("y1m1", "y10", "y11")], axis=-1)
    np.testing.assert_allclose(cgaprt._core.sh_band1_f64(d), want, atol=1e-12)


def test_leading_axes_are_kept_and_directions_normalised():
    """Documented in sh_eval: any non-zero length is the direction it points in (no solid
    harmonics)."""
    d = random_directions(12).reshape(3, 4, 3)
    for scale in (1e-3, 5, 1e3):
        np.testing.assert_allclose(cgaprt.sh_eval(scale * d, 3), cgaprt.sh_eval(d, 3), atol=1e-14)
    assert cgaprt.sh_eval(d, 3).shape == (3, 4, 9)


@pytest.mark.parametrize(
    "bad,match",
    [
        (np.zeros((2, 3)), r"dirs\[0\] is zero"),
        (np.full((1, 3), np.nan), "not finite"),
        (np.ones((2, 2)), r"shape \(\.\.\., 3\)"),
    ],
)
def test_bad_directions(bad, match):
    with pytest.raises(ValueError, match=match):
        cgaprt.sh_eval(bad, 3)


@pytest.mark.parametrize("bands", [0, 9, 2.5, True])
def test_bad_band_counts(bands):
    with pytest.raises(ValueError, match="bands"):
        cgaprt.sh_eval(np.ones((1, 3)), bands)


def test_convert_convention_round_trip_and_rgb():
    rng = np.random.default_rng(0)
    c = rng.standard_normal((9, 3))
    with_cs = cgaprt.convert_convention(c, False, True)
    np.testing.assert_allclose(with_cs[[1, 3, 5, 7]], -c[[1, 3, 5, 7]])
    np.testing.assert_allclose(with_cs[[0, 2, 4, 6, 8]], c[[0, 2, 4, 6, 8]])
    np.testing.assert_allclose(cgaprt.convert_convention(with_cs, True, False), c)
    # Converting coefficients equals evaluating SH in the other convention.
    d = random_directions(5)
    f = rng.standard_normal(16)
    np.testing.assert_allclose(
        cgaprt.sh_eval(d, 4, cs_phase=True) @ cgaprt.convert_convention(f, False, True),
        cgaprt.sh_eval(d, 4) @ f,
        atol=1e-12,
    )
    with pytest.raises(ValueError, match="not a square"):
        cgaprt.convert_convention(np.ones(5), False, True)
