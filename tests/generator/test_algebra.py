"""The numeric reference (tests/support/ga_reference.py) against the `clifford` package, and the
symbolic
engine (generator.multivector) against the reference."""

import functools

import ga_reference as ref
import numpy as np
import pytest
import sympy as sp
from cgaprt.generator import algebra, cga
from cgaprt.generator.multivector import Multivector


@functools.cache
def clifford_layout():
    """clifford's G(4,1) (the [test] extra; imported only by the tests against it, so the symbolic
    engine's tests below run without it): e1..e3, e4 = e+ (square +1), e5 = e- (square -1)."""
    import clifford

    return clifford.Cl(4, 1)[0]


def to_bitmap():
    """clifford's blade i -> our bitmap (same canonical increasing order, so no sign change)."""
    return np.array([sum(1 << (k - 1) for k in blade) for blade in clifford_layout().bladeTupList])


def to_clifford(v):
    out = np.zeros(32)
    out[np.arange(32)] = v[to_bitmap()]
    return clifford_layout().MultiVector(out)


def from_clifford(mv):
    v = np.zeros(32)
    v[to_bitmap()] = mv.value
    return v


def test_metric_and_null_basis():
    e0, einf = ref.NumericAlgebra.basis("e0"), ref.NumericAlgebra.basis("einf")
    assert (e0 | einf).scalar_part() == pytest.approx(
        -1.0
    )  # e0 . einf = -1 (README: the paper, checked)
    assert np.allclose((e0 * e0).v, 0) and np.allclose((einf * einf).v, 0)
    assert [algebra.GEOMETRIC_PRODUCT[1 << k][1 << k][0] for k in range(5)] == [1, 1, 1, 1, -1]


@pytest.mark.parametrize("op", ["gp", "outer", "inner", "lc"])
def test_products_match_clifford(op):
    rng = np.random.default_rng(1)
    a, b = rng.standard_normal((1000, 32)), rng.standard_normal((1000, 32))
    A, B = ref.MV(a), ref.MV(b)
    ours = {"gp": A * B, "outer": A ^ B, "inner": A | B, "lc": A.lc(B)}[op].v
    for i in range(1000):
        ca, cb = to_clifford(a[i]), to_clifford(b[i])
        theirs = {"gp": ca * cb, "outer": ca ^ cb, "inner": ca | cb, "lc": ca.lc(cb)}[op]
        np.testing.assert_allclose(ours[i], from_clifford(theirs), atol=1e-12, rtol=0)


def test_reverse_and_dual_match_clifford():
    rng = np.random.default_rng(2)
    a = rng.standard_normal((1000, 32))
    A = ref.MV(a)
    rev, dual = (~A).v, A.dual().v
    for i in range(1000):
        ca = to_clifford(a[i])
        np.testing.assert_allclose(rev[i], from_clifford(~ca), atol=1e-12, rtol=0)
        np.testing.assert_allclose(
            dual[i], from_clifford(ca * clifford_layout().pseudoScalar.inv()), atol=1e-12, rtol=0
        )


def _symbolic_random(rng, k):
    """A random multivector of k blades with symbolic coefficients, and a numeric substitution."""
    blades = rng.choice(32, size=k, replace=False)
    syms = sp.symbols(f"c0:{k}", real=True)
    values = rng.standard_normal(k)
    return (
        Multivector({int(b): s for b, s in zip(blades, syms)}),
        dict(zip(syms, values)),
        blades,
        values,
    )


def _numeric(mv: Multivector, subs) -> np.ndarray:
    v = np.zeros(32)
    for b, c in mv.terms.items():
        v[b] = float(c.subs(subs))
    return v


@pytest.mark.parametrize("op", ["gp", "outer", "inner", "lc", "reverse", "dual", "inverse"])
def test_symbolic_engine_matches_reference(op):
    rng = np.random.default_rng(3)
    for _ in range(25):
        A, sa, ba, va = _symbolic_random(rng, 4)
        B, sb, bb, vb = _symbolic_random(rng, 4)
        B = B.map(
            lambda c: c.subs({s: sp.Symbol("d" + s.name[1:], real=True) for s in c.free_symbols})
        )
        sb = {sp.Symbol("d" + s.name[1:], real=True): v for s, v in sb.items()}
        a, b = np.zeros(32), np.zeros(32)
        a[ba], b[bb] = va, vb
        RA, RB = ref.MV(a), ref.MV(b)
        subs = {**sa, **sb}
        if op == "inverse":  # versors only: a random rotor-like even element
            R = cga.rotor_from_components(ref.NumericAlgebra, *va)
            S = cga.rotor_from_components(_SymAlg, *sp.symbols("w x y z", real=True))
            got = _numeric(S.inverse(), dict(zip(sp.symbols("w x y z", real=True), va)))
            np.testing.assert_allclose(got, R.inverse().v, atol=1e-12)
            continue
        sym = {
            "gp": lambda: A * B,
            "outer": lambda: A ^ B,
            "inner": lambda: A | B,
            "lc": lambda: A.lc(B),
            "reverse": lambda: ~A,
            "dual": lambda: A.dual(),
        }[op]()
        num = {
            "gp": lambda: RA * RB,
            "outer": lambda: RA ^ RB,
            "inner": lambda: RA | RB,
            "lc": lambda: RA.lc(RB),
            "reverse": lambda: ~RA,
            "dual": lambda: RA.dual(),
        }[op]()
        np.testing.assert_allclose(_numeric(sym, subs), num.v, atol=1e-12)


class _SymAlg:
    basis = staticmethod(Multivector.basis)
    scalar_mv = staticmethod(Multivector.scalar)


def test_cga_entities_on_the_reference():
    rng = np.random.default_rng(4)
    x = rng.standard_normal((100, 3))
    X = ref.up(x)
    np.testing.assert_allclose((X | X).scalar_part(), 0, atol=1e-12)  # conformal points are null
    np.testing.assert_allclose(ref.down(X * 3.0), x, atol=1e-12)  # down() undoes up() at any scale
    # A point lies on a sphere iff X . S = 0.
    c, r = rng.standard_normal(3), 1.7
    S = cga.sphere(ref.NumericAlgebra, ref.NumericAlgebra.vector(c), r)
    d = rng.standard_normal((100, 3))
    on = c + r * d / np.linalg.norm(d, axis=1, keepdims=True)
    np.testing.assert_allclose((ref.up(on) | S).scalar_part(), 0, atol=1e-12)


def test_rotor_sandwich_rotates_like_a_quaternion():
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(5)
    q = rng.standard_normal((200, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    v = rng.standard_normal((200, 3))
    R = ref.NumericAlgebra.rotor(q)
    rotated = (R * ref.NumericAlgebra.vector(v) * ~R).v
    got = rotated[:, [1, 2, 4]]  # the e1, e2, e3 blades
    want = Rotation.from_quat(q[:, [1, 2, 3, 0]]).apply(v)  # scipy is (x, y, z, w)
    np.testing.assert_allclose(got, want, atol=1e-12)


def test_point_pair_extraction_on_sphere_pairs():
    """the README's 'The paper, checked' step 5: on S+ the extracted point is coord * s when coord >
    0, else the origin."""
    rng = np.random.default_rng(6)
    s = rng.standard_normal((500, 3))
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    alg = ref.NumericAlgebra
    L = ref.up(s) ^ alg.basis("e0") ^ alg.basis("einf")
    S = alg.basis("e2") * 0.5 + alg.basis("e0")
    P = cga.point_pair_point(alg, cga.point_pair(alg, S, L))
    p = ref.down(P)
    want = np.where(s[:, 1:2] > 0, s[:, 1:2] * s, 0.0)
    np.testing.assert_allclose(p, want, atol=1e-9)


def test_rotor_from_axis_angle_is_the_quaternion():
    """cga.rotor(n, t) = cos(t/2) - sin(t/2) n I3 equals (w, x, y, z) = (cos t/2, sin t/2 n)."""
    alg = ref.NumericAlgebra
    n = np.array([0.48, 0.6, 0.64])
    t = 1.1
    R = cga.rotor(alg, alg.vector(n), t)
    want = alg.rotor(np.concatenate([[np.cos(t / 2)], np.sin(t / 2) * n]))
    np.testing.assert_allclose(R.v, want.v, atol=1e-15)
