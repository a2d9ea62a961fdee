"""The Ivanic-Ruedenberg baseline: a representation of SO(3) that equals re-projecting the rotated
function (scipy's SH, tests/support/rotation_reference.py) for n = 1..8 in both sign conventions."""

import cgaprt
import numpy as np
import pytest
from cgaprt import Rotor, _core
from cgaprt.core.rotate import unpack_blocks
from rotation_reference import reproject_rotated

RNG = np.random.default_rng(7)


def random_rotor():
    return Rotor(*RNG.normal(size=4))


def ivanic(r: Rotor, bands: int, cs_phase: bool = False) -> np.ndarray:
    return cgaprt.sh_rotation_matrix(r, bands, method="ivanic", cs_phase=cs_phase)


@pytest.mark.parametrize("cs_phase", [False, True])
def test_representation_laws(cs_phase):
    bands = 10
    for _ in range(5):
        r1, r2 = random_rotor(), random_rotor()
        d1, d2 = ivanic(r1, bands, cs_phase), ivanic(r2, bands, cs_phase)
        np.testing.assert_allclose(d1 @ d1.T, np.eye(bands * bands), atol=1e-13)
        np.testing.assert_allclose(ivanic(r1 * r2, bands, cs_phase), d1 @ d2, atol=1e-13)
        np.testing.assert_allclose(ivanic(r1.inverse(), bands, cs_phase), d1.T, atol=1e-13)
    np.testing.assert_allclose(
        ivanic(Rotor.identity(), bands, cs_phase), np.eye(bands * bands), atol=1e-15
    )


def test_band_one_is_the_matrix_permuted_to_y_z_x():
    r = random_rotor()
    m = r.matrix()
    p = [1, 2, 0]  # SH band-1 order (y, z, x)
    np.testing.assert_allclose(ivanic(r, 2)[1:, 1:], m[np.ix_(p, p)], atol=1e-15)
    c = np.diag([-1.0, 1.0, -1.0])  # (-1)^m for m = -1, 0, 1
    np.testing.assert_allclose(
        ivanic(r, 2, cs_phase=True)[1:, 1:], c @ m[np.ix_(p, p)] @ c, atol=1e-15
    )
    # from the 3x3 matrix directly (the C++ entry point takes a matrix)
    blocks = unpack_blocks(_core.ivanic_blocks(2, m, False), 2)
    np.testing.assert_array_equal(blocks[1:, 1:], m[np.ix_(p, p)])


@pytest.mark.parametrize("bands", range(1, 9))
@pytest.mark.parametrize("cs_phase", [False, True])
def test_equals_reprojection_of_the_rotated_function(bands, cs_phase):
    for _ in range(3):
        r = random_rotor()
        c = RNG.normal(size=(bands * bands, 3))
        ref = reproject_rotated(c, r.matrix(), cs_phase)
        np.testing.assert_allclose(ivanic(r, bands, cs_phase) @ c, ref, atol=1e-12)
        np.testing.assert_allclose(
            cgaprt.rotate(c, r, method="ivanic", cs_phase=cs_phase), ref, atol=1e-12
        )


def test_rotates_the_function_not_the_frame():
    # A band-1 lobe pointing at +z (coefficient on Y_1^0) rotated by +90 deg about y points at +x.
    r = Rotor.from_axis_angle([0, 1, 0], np.pi / 2)
    c = np.zeros(4)
    c[2] = 1.0
    np.testing.assert_allclose(cgaprt.rotate(c, r, method="ivanic"), [0, 0, 0, 1], atol=1e-15)


def test_high_bands_beyond_the_kernels():
    r1, r2 = random_rotor(), random_rotor()
    d = ivanic(r1 * r2, 20)
    np.testing.assert_allclose(d, ivanic(r1, 20) @ ivanic(r2, 20), atol=1e-12)
    with pytest.raises(ValueError, match="bands"):
        ivanic(r1, 65)
