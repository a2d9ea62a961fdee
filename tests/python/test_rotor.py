"""cgaprt.Rotor against scipy's Rotation and the clifford package's CGA rotor sandwich, group laws,
round trips, slerp, and error handling."""

import numpy as np
import pytest
from cgaprt import Rotor
from cgaprt.core.rotor import as_rotor_array
from scipy.spatial.transform import Rotation

RNG = np.random.default_rng(20240601)


def random_rotors(n):
    return [Rotor(*q) for q in RNG.normal(size=(n, 4))]


def to_scipy(r: Rotor) -> Rotation:
    w, x, y, z = r.as_array()
    return Rotation.from_quat([x, y, z, w])  # scipy: scalar last


def same_rotation(a: Rotor, b: Rotor, tol=1e-13):
    return abs(abs(a.as_array() @ b.as_array()) - 1.0) < tol


def test_component_order_and_matrix_match_scipy():
    for r in random_rotors(50):
        np.testing.assert_allclose(r.matrix(), to_scipy(r).as_matrix(), atol=1e-14)
    r = Rotor.from_axis_angle([0, 0, 1], 0.5)
    np.testing.assert_allclose(r.as_array(), [np.cos(0.25), 0, 0, np.sin(0.25)], atol=1e-16)
    np.testing.assert_allclose(
        r.apply([1, 0, 0]), [np.cos(0.5), np.sin(0.5), 0], atol=1e-15
    )  # counter-clockwise


def test_matrix_equals_clifford_cga_sandwich():
    from clifford import g3c  # conformal G(4,1): e1..e3 Euclidean, e4^2 = +1, e5^2 = -1

    e1, e2, e3 = g3c.blades["e1"], g3c.blades["e2"], g3c.blades["e3"]
    e23, e31, e12 = e2 * e3, e3 * e1, e1 * e2
    up = g3c.stuff["up"]
    down = g3c.stuff["down"]
    for r in random_rotors(20):
        w, x, y, z = r.as_array()
        R = w - x * e23 - y * e31 - z * e12
        m = r.matrix()
        for j, e in enumerate((e1, e2, e3)):
            v = R * e * ~R
            np.testing.assert_allclose([v[e1], v[e2], v[e3]], m[:, j], atol=1e-14)
        # Also on a conformal point: R up(p) ~R = up(M p).
        p = RNG.normal(size=3)
        P = up(p[0] * e1 + p[1] * e2 + p[2] * e3)
        q = down(R * P * ~R)
        np.testing.assert_allclose([q[e1], q[e2], q[e3]], m @ p, atol=1e-12)


def test_constructors_agree_with_scipy():
    for _ in range(30):
        axis = RNG.normal(size=3)
        angle = RNG.uniform(-7, 7)
        ref = Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle)
        assert same_rotation(Rotor.from_axis_angle(axis, angle), Rotor(*np.roll(ref.as_quat(), 1)))
        e = RNG.uniform(-np.pi, np.pi, size=3)
        ref = Rotation.from_euler("xyz", e)  # lower case: extrinsic (fixed axes)
        np.testing.assert_allclose(Rotor.from_euler_xyz(*e).matrix(), ref.as_matrix(), atol=1e-14)
        np.testing.assert_allclose(
            Rotor.from_euler_xyz(*np.degrees(e), degrees=True).matrix(), ref.as_matrix(), atol=1e-14
        )
        q = RNG.normal(size=4)
        np.testing.assert_allclose(
            Rotor.from_quaternion(*q).matrix(),
            Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix(),
            atol=1e-14,
        )


def test_from_matrix_round_trip_including_half_turns():
    for r in random_rotors(100):
        assert same_rotation(Rotor.from_matrix(r.matrix()), r)
    for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -2, 3]):
        r = Rotor.from_axis_angle(axis, np.pi)
        assert same_rotation(Rotor.from_matrix(r.matrix()), r)
    m = Rotation.random(random_state=1).as_matrix()
    assert same_rotation(
        Rotor.from_matrix(m), Rotor(*np.roll(Rotation.from_matrix(m).as_quat(), 1))
    )


@pytest.mark.parametrize(
    "a,b",
    [
        ([1, 0, 0], [0, 1, 0]),
        ([1, 2, 3], [-3, 0.5, 2]),
        ([1, 0, 0], [-1, 0, 0]),  # antiparallel
        ([0, 0, 2], [0, 0, -5]),
        ([1, 2, 3], [-1, -2, -3]),
        ([1, 2, 3], [-1, -2, -3 + 1e-9]),  # nearly antiparallel
        ([1, 2, 3], [2, 4, 6]),  # parallel
    ],
)
def test_from_two_vectors_maps_a_to_b(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    r = Rotor.from_two_vectors(a, b)
    np.testing.assert_allclose(r.apply(a / np.linalg.norm(a)), b / np.linalg.norm(b), atol=1e-14)
    if np.linalg.norm(np.cross(a, b)) > 1e-3 * np.linalg.norm(a) * np.linalg.norm(b):
        # shortest arc: the angle is the angle between a and b
        cos = a @ b / np.linalg.norm(a) / np.linalg.norm(b)
        assert abs(r.angle() - np.arccos(cos)) < 1e-12


def test_composition_order_inverse_and_group_laws():
    a, b, c = random_rotors(3)
    v = RNG.normal(size=3)
    np.testing.assert_allclose((a * b).apply(v), a.apply(b.apply(v)), atol=1e-14)  # b first
    np.testing.assert_allclose((a * b).matrix(), a.matrix() @ b.matrix(), atol=1e-14)
    assert same_rotation((a * b) * c, a * (b * c))
    assert same_rotation(a * a.inverse(), Rotor.identity())
    assert same_rotation((a * b).inverse(), b.inverse() * a.inverse())
    np.testing.assert_allclose(a.inverse().matrix(), a.matrix().T, atol=1e-14)
    # scipy composes the same way: (p * q).apply(v) = p.apply(q.apply(v))
    np.testing.assert_allclose(
        (to_scipy(a) * to_scipy(b)).as_matrix(), (a * b).matrix(), atol=1e-14
    )


def test_slerp_endpoints_geodesic_and_short_arc():
    a, b = random_rotors(2)
    assert same_rotation(a.slerp(b, 0.0), a)
    assert same_rotation(a.slerp(b, 1.0), b)
    total = (a.inverse() * b).angle()
    for t in (0.25, 0.5, 0.8):
        mid = a.slerp(b, t)
        assert abs((a.inverse() * mid).angle() - t * total) < 1e-12
        assert abs((mid.inverse() * b).angle() - (1 - t) * total) < 1e-12
    # -b is the same rotation, so slerp must take the same (short) path.
    assert same_rotation(a.slerp(Rotor(*(-b.as_array())), 0.3), a.slerp(b, 0.3))
    # Matches scipy's Slerp.
    from scipy.spatial.transform import Slerp

    ref = Slerp([0, 1], Rotation.concatenate([to_scipy(a), to_scipy(b)]))([0.3])[0]
    np.testing.assert_allclose(a.slerp(b, 0.3).matrix(), ref.as_matrix(), atol=1e-13)


def test_normalises_non_unit_and_rejects_bad_input():
    r = Rotor(2, 0, 0, 2)
    np.testing.assert_allclose(r.as_array(), [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-16)
    np.testing.assert_allclose(
        Rotor(1e300, 1e300, 0, 0).as_array(), [np.sqrt(0.5), np.sqrt(0.5), 0, 0]
    )
    np.testing.assert_allclose(Rotor(1e-300, 0, 0, 0).as_array(), [1, 0, 0, 0])
    with pytest.raises(ValueError, match="zero rotor"):
        Rotor(0, 0, 0, 0)
    with pytest.raises(ValueError, match="finite"):
        Rotor(np.nan, 0, 0, 1)
    with pytest.raises(ValueError, match="finite"):
        Rotor(1, np.inf, 0, 0)
    with pytest.raises(ValueError, match="axis"):
        Rotor.from_axis_angle([0, 0, 0], 1.0)
    with pytest.raises(ValueError, match="axis"):
        Rotor.from_axis_angle([0, 1], 1.0)
    with pytest.raises(ValueError, match="radians"):
        Rotor.from_axis_angle([0, 0, 1], np.nan)
    with pytest.raises(ValueError, match="shape"):
        Rotor.from_matrix(np.eye(4))
    with pytest.raises(ValueError, match="determinant"):
        Rotor.from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="orthonormal"):
        Rotor.from_matrix(np.eye(3) * 2)
    with pytest.raises(ValueError, match="a"):
        Rotor.from_two_vectors([0, 0, 0], [1, 0, 0])
    with pytest.raises(ValueError, match="rotor"):
        as_rotor_array(np.zeros(5))
    with pytest.raises(ValueError, match="zero rotor at index \\[1\\]"):
        as_rotor_array(np.array([[1.0, 0, 0, 0], [0, 0, 0, 0]]))
    with pytest.raises(ValueError, match="non-finite rotor at index \\[0\\]"):
        as_rotor_array(np.array([[np.nan, 0, 0, 0], [1, 0, 0, 0]]))
    with pytest.raises(ValueError, match="rotor"):
        as_rotor_array(np.ones((2, 2, 4)))
    with pytest.raises(ValueError, match="dtype"):
        as_rotor_array(np.array(["a", "b", "c", "d"]))
