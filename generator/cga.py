"""CGA entities, written once over any multivector type with the operator interface
(+, -, * geometric, ^ outer, | inner, ~ reverse, .dual(), .inverse(), .scalar_part()).

`alg` supplies the constructors and the scalar functions of its number type: the symbolic engine
(generator/spec_eval.py: SymbolicAlgebra) and the numeric reference (cgaprt/reference.py) both do.
Facts and sign conventions are from README.md ("The paper, checked").
"""

from __future__ import annotations


def up(alg, x):
    """Conformal point: up(x) = x + 1/2 |x|^2 einf + e0."""
    return x + (x | x) * alg.einf * alg.half + alg.e0


def down(alg, X):
    """Euclidean point of a (not necessarily normalised) conformal point: the e1..e3 part of X /
    (-einf . X)."""
    w = -(alg.einf | X).scalar_part()
    return alg.euclidean_part(X) * alg.reciprocal(w)


def sphere(alg, centre, radius):
    """IPNS sphere: up(c) - 1/2 r^2 einf."""
    return up(alg, centre) - alg.einf * (radius * radius) * alg.half


def line(alg, a, b):
    """OPNS line through two Euclidean points: up(a) ^ up(b) ^ einf."""
    return up(alg, a) ^ up(alg, b) ^ alg.einf


def point_pair(alg, S, L):
    """Meet of an IPNS sphere and an OPNS line as an IPNS point pair: S ^ L* (README: the paper,
    checked, step 3;
    the paper's equation 15 as printed, L ^ S, is a plane)."""
    return S ^ L.dual()


def point_pair_point(alg, Pp):
    """One point of an IPNS point pair, the paper's equation 16 on the dual bivector B = Pp*:
    P = (-sqrt(B.B) + B)(einf.B)^-1, the square-root argument clamped at 0 (float rounding near
    tangency makes it slightly negative; the README's 'The paper, checked'). Returned unnormalised
    (use down())."""
    B = Pp.dual()
    root = alg.sqrt_clamped((B | B).scalar_part())
    return (B - root) * (alg.einf | B).inverse()


def rotor(alg, axis, angle):
    """R = cos(t/2) - sin(t/2) n I3 for a unit axis n (I3 = e1 e2 e3), applied as R X ~R."""
    I3 = alg.basis("e1") * alg.basis("e2") * alg.basis("e3")
    return alg.cos(angle * alg.half) - axis * I3 * alg.sin(angle * alg.half)


def rotor_from_components(alg, w, x, y, z):
    """The rotor of quaternion (w, x, y, z): R = w - x e23 - y e31 - z e12 (the README's 'The paper,
    checked': the paper's
    [a, b, c, d]); for a unit axis n and angle t, (w, x, y, z) = (cos t/2, sin t/2 n)."""
    e1, e2, e3 = alg.basis("e1"), alg.basis("e2"), alg.basis("e3")
    return alg.scalar_mv(w) - (e2 * e3) * x - (e3 * e1) * y - (e1 * e2) * z


def sandwich(R, X):
    return R * X * ~R
