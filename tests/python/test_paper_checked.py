"""Statements of docs/paper.md that no other test file checks: equation 15 as printed, Table 1's
band-2 errata, and the paper's method being exact only at half turns about coordinate axes."""

import cgaprt
import ga_reference as ref
import numpy as np
import pytest
from sh_reference import random_directions


def _grades(mv):
    present = [k for k in range(6) if np.max(np.abs(mv.grade(k).v)) > 1e-12]
    return present


def test_equation_15_as_printed_is_a_plane_and_s_wedge_dual_l_is_a_point_pair():
    alg = ref.NumericAlgebra
    s = random_directions(20, seed=3)
    L = ref.up(s) ^ alg.basis("e0") ^ alg.basis("einf")  # OPNS line through the origin and s
    S = alg.basis("e2") * 0.5 + alg.basis("e0")  # IPNS sphere of radius 1/2 through the origin
    assert _grades(L ^ S) == [
        4
    ]  # the printed L ^ S: grade 4, the grade of an OPNS plane, not a pair
    pair = S ^ L.dual()  # IPNS sphere ^ IPNS line: the IPNS point pair (grade 3) ...
    assert _grades(pair) == [3] and _grades(pair.dual()) == [
        2
    ]  # ... whose dual is the bivector P1 ^ P2


def test_table_1_band_2_errata():
    d = random_directions(1000, seed=4)
    x, y, z = d.T
    sh = cgaprt.sh_eval(d, 3)
    np.testing.assert_allclose(
        sh[:, 4], np.sqrt(15 / (4 * np.pi)) * x * y, atol=1e-12
    )  # Y_2^-2, as corrected
    assert (
        np.max(np.abs(sh[:, 4] - np.sqrt(15 / (16 * np.pi)) * x * y)) > 0.1
    )  # as printed: half of it
    np.testing.assert_allclose(
        sh[:, 6], np.sqrt(5 / (16 * np.pi)) * (3 * z * z - 1), atol=1e-12
    )  # Y_2^0, corrected
    assert (
        np.max(np.abs(sh[:, 6] - np.sqrt(5 / (16 * np.pi)) * (3 * x * x - 1))) > 0.1
    )  # as printed (3x^2 - 1)


@pytest.mark.parametrize("axis", [(1, 0, 0), (0, 1, 0), (0, 0, 1)])
def test_paper_method_is_exact_only_at_half_turns_about_an_axis(axis):
    c = np.random.default_rng(5).normal(size=9)
    for degrees, exact_expected in (
        (0, True),
        (180, True),
        (360, True),
        (45, False),
        (90, False),
        (135, False),
    ):
        r = cgaprt.Rotor.from_axis_angle(axis, degrees, degrees=True)
        err = np.max(np.abs(cgaprt.rotate(c, r, method="paper") - cgaprt.rotate(c, r)))
        assert (err < 1e-9) == exact_expected, (axis, degrees, err)
