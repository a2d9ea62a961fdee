"""The exact single set by re-evaluation at fixed points: SIMD within ONE set, no Euler angles (C++,
float).

The zyz single set waits on one dependent chain: a square root, then cos/sin(m alpha), then five
stages per band (docs/generator.md, "One set per call"). This form has no square root and one
stage that mixes coefficients. With g(s) = f(M^T s) the rotated function (M the rotor's rotation
matrix) and eta_j fixed unit points, band l satisfies
    g_l(eta_j) = f_l(M^T eta_j)   and   c'_l = E_l^-1 g_l(eta),   E_l[j][m] = Y_lm(eta_j),
so per set:
- the rotor part is computed in vectors whose lanes are all equal: the rotor's components and each
  c_lm are broadcast from memory, which takes no arithmetic port (a scalar computed in a register
  costs a shuffle to broadcast; faster than the scalar rotor part: docs/generator.md);
- q_j = M^T eta_j for 8 points a vector (x, y, z: three vectors of multiply-adds), with M left
  unnormalised (|q_j| = |R|^2): no division before the points;
- f_l(q) = sum_m c_lm Y_lm(q) lane-wise, Y_lm = F_l^|m|(q_z) T_m(q_x, q_y) as in one direction of
  sh_eval (sh_eval.lanes.factor_polynomials), made homogeneous (each z^k of F times |q|^(l-|m|-k),
  scalars), then scaled by |R|^-2l, so non-unit rotors need no normalised points; m and -m share
  their factor F, which multiplies c_lm T_m + c_l,-m T_-m once (the multiplying ports bound this
  form);
- c'_l = E_l^-1 g_l: lane j of g_l broadcast, times the columns of E_l^-1 placed in the output
  windows (sh_eval.lanes.windows), summed in balanced trees.
Band l uses the first 2l + 1 points. They are candidate set POINT_SET[bands] of a fixed stream of
pseudo-random sets: integer vectors from Python's random.Random(SEED) (integer arithmetic only, so
the same on every machine), normalised exactly. E_l^-1 is computed by mpmath at DIGITS digits.
The candidate was the best of TRIES by the worst condition number of the E_l; that search runs in
float64 (best_candidate, numpy) and is not part of generation:
tests/generator/test_exact_constants.py re-runs it. One channel only; which band counts use it
was measured (sh_rotate.py, POINT_BANDS).
"""

from __future__ import annotations

import functools
import random

import mpmath
import sympy as sp

from ...backends.cpp import float_literal as literal
from ...backends.cpp import lane_vector, splat
from ...exact import DIGITS
from ..sh_eval.lanes import W, factor_polynomials, windows

SEED, TRIES = 3, 400
# The candidate (index into candidate_points' stream) with the smallest worst condition number of
# the
# E_l among the first TRIES (best_candidate), per band count that takes the point form.
POINT_SET = {4: 207, 5: 238}
_RANGE = 1 << 20


def _integer_sets(bands: int, count: int) -> list:
    """The first `count` candidate sets as integer vectors, K = 8 per vector points each, uniform in
    direction (uniform in a ball, by rejection)."""
    k = 8 * ((2 * bands - 1 + W - 1) // W)
    rng = random.Random(SEED)
    sets = []
    while len(sets) < count:
        pts = []
        while len(pts) < k:
            v = [rng.randint(-_RANGE, _RANGE) for _ in range(3)]
            if 0 < sum(c * c for c in v) <= _RANGE * _RANGE:
                pts.append(v)
        sets.append(pts)
    return sets


def candidate_points(bands: int, index: int) -> list:
    """Candidate set `index` for `bands` as exact unit points (sympy)."""
    return [
        [sp.Integer(c) / sp.sqrt(sum(d * d for d in v)) for c in v]
        for v in _integer_sets(bands, index + 1)[index]
    ]


def sh_values(bands: int, p) -> list:
    """The bands^2 SH values at the point p (sympy numbers) as mpf at the working precision, from
    the exact polynomials of sh_eval.lanes.factor_polynomials (Y = F_l^|m|(z) T_m(x, y))."""
    x, y, z = (
        mpmath.mpf(float(c)) if isinstance(c, float) else mpmath.mpf(sp.N(c, mpmath.mp.dps))
        for c in p
    )
    polys = _mp_polynomials(bands, mpmath.mp.dps)
    C, S = [mpmath.mpf(1)], [mpmath.mpf(0)]
    for _ in range(1, bands):
        C, S = C + [C[-1] * x - S[-1] * y], S + [S[-1] * x + C[-1] * y]
    out = [None] * (bands * bands)
    for l in range(bands):
        for m in range(-l, l + 1):
            F = sum((c * z**e for e, c in polys[(l, abs(m))].items()), mpmath.mpf(0))
            out[l * (l + 1) + m] = F * (C[m] if m > 0 else S[-m] if m < 0 else 1)
    return out


def _vector(values) -> str:
    """Numbers as a lane vector of float constants."""
    return lane_vector([literal(v) for v in values])


def _tree(terms: list) -> str:
    """A balanced sum (gcc keeps the order written: a chain of n terms is n additions deep)."""
    if len(terms) == 1:
        return terms[0]
    h = (len(terms) + 1) // 2
    return f"({_tree(terms[:h])} + {_tree(terms[h:])})"


@functools.lru_cache(maxsize=None)
def _mp_polynomials(bands: int, dps: int) -> dict:
    return {
        key: {e: mpmath.mpf(sp.N(c, dps)) for e, c in poly.items()}
        for key, poly in factor_polynomials(bands).items()
    }


def best_candidate(bands: int) -> int:
    """The search behind POINT_SET (float64; maintenance and tests only, not generation)."""
    import numpy as np

    worst = []
    for pts in _integer_sets(bands, TRIES):
        P = np.array(pts, dtype=float)
        P /= np.linalg.norm(P, axis=1)[:, None]
        with mpmath.workdps(17):
            E = np.array([[float(v) for v in sh_values(bands, p)] for p in P])
        worst.append(
            max(np.linalg.cond(E[: 2 * l + 1, l * l : (l + 1) ** 2]) for l in range(1, bands))
        )
    return int(np.argmin(worst))


def point_program(bands: int, rotor: list, flipped: set, matrix: list, norm2: str) -> dict:
    """C++ statements rotating one float set in[0..n^2) into out[0..n^2), for a scope where T =
    float,
    V = W-lane float vector and q (the rotor's components, in the order of `rotor`'s names) and cs
    are defined; cs negates the components named in `flipped`. `matrix`: the 3x3 C++ expressions of
    the unnormalised rotation matrix (component r of R e_c ~R, the spec's sandwich), `norm2`: of
    |R|^2, both in those names. All reads precede the stores."""
    nc = bands * bands
    P = candidate_points(bands, POINT_SET[bands])
    with mpmath.workdps(DIGITS + 10):
        E = mpmath.matrix([sh_values(bands, p) for p in P])
    polys = factor_polynomials(bands)
    ops = {"vector": 0, "broadcast": 0, "store": 0}
    lines = [
        "const V "
        + ", ".join(
            f"{name} = "
            + (
                f"cs ? -{splat(f'q[{i}]')} : {splat(f'q[{i}]')}"
                if name in flipped
                else splat(f"q[{i}]")
            )
            for i, name in enumerate(rotor)
        )
        + ";",
        f"const V n2 = {norm2}, inv = T(1) / n2;",
    ]
    # M unnormalised (|q_j| = |R|^2): no division before the points
    lines += [
        "const V " + ", ".join(f"m{r}{c} = {matrix[r][c]}" for c in range(3)) + ";"
        for r in range(3)
    ]
    inv_powers = {1: "inv"}
    for l in range(2, bands):
        inv_powers[l] = f"inv{l}"
        lines.append(f"const V inv{l} = inv{l - 1 if l > 2 else ''} * inv;")
    used_r = set()
    nv = len(P) // W
    for v in range(nv):
        S = P[W * v : W * (v + 1)]
        lines.append(
            f"const V ex{v} = {_vector(q[0] for q in S)}, ey{v} = {_vector(q[1] for q in S)}, "
            f"ez{v} = {_vector(q[2] for q in S)};"
        )
        # q = M^T eta
        lines.append(
            f"const V qx{v} = ex{v} * m00 + ey{v} * m10 + ez{v} * m20, qy{v} = ex{v} * m01 + ey{v} "
            f"* m11 + ez{v} * m21, qz{v} = ex{v} * m02 + ey{v} * m12 + ez{v} * m22;"
        )
        ops["vector"] += 9
        top = bands - 1
        C, S_ = {1: f"qx{v}"}, {1: f"qy{v}"}
        for m in range(2, top + 1):  # e^{imt} = e^{iat} e^{ibt}, a = m // 2: a chain of log2(m)
            a, b = m // 2, m - m // 2
            lines.append(
                f"const V c{m}_{v} = {C[a]} * {C[b]} - {S_[a]} * {S_[b]}, "
                f"s{m}_{v} = {S_[a]} * {C[b]} + {C[a]} * {S_[b]};"
            )
            C[m], S_[m] = f"c{m}_{v}", f"s{m}_{v}"
            ops["vector"] += 4
        need_zz = False
        zz_at = len(lines)
        for l in range(1, bands):
            if 2 * l + 1 <= W * v:
                continue  # band l uses points 0..2l
            terms = []
            for m in range(l + 1):  # m and -m share F_l^m: F (c_lm T_m + c_l,-m T_-m)
                poly = polys[(l, m)]  # F = q_z^p P(q_z^2), p = (l - m) mod 2
                p = (l - m) % 2
                top_j = (max(poly) - p) // 2

                def coefficient(j):  # of q_z^(2j + p), times |q|^(l - m - 2j - p): homogeneous
                    e = l - m - 2 * j - p
                    if e:
                        used_r.add(e)
                    return literal(poly[2 * j + p]) + (f" * r{e}" if e else "")

                h = coefficient(top_j)
                for j in range(top_j - 1, -1, -1):
                    h = f"{h if j == top_j - 1 else f'({h})'} * qzz{v} + {coefficient(j)}"
                    ops["vector"] += 1
                    need_zz = True
                k = l * (l + 1)
                if m:
                    pair = f"({C[m]} * {splat(f'in[{k + m}]')} + {S_[m]} * {splat(f'in[{k - m}]')})"
                else:
                    pair = splat(f"in[{k}]")
                factors = ([f"qz{v}"] if p else []) + [pair]
                terms.append(" * ".join([f"({h})" if top_j else h] + factors))
                ops["vector"] += len(factors) + (1 if top_j else 0) + (2 if m else 0) - 1
                ops["broadcast"] += 2 if m else 1
            lines.append(f"const V g{l}_{v} = {inv_powers[l]} * {_tree(terms)};")
            ops["vector"] += 1
        if need_zz:
            lines.insert(zz_at, f"const V qzz{v} = qz{v} * qz{v};")
            ops["vector"] += 1
    # |q|^e for the even e the homogeneous F use (|q|^2 = |R|^4), ahead of the points
    powers = [
        f"r{e} = {'n2 * n2' if e == 2 else f'r{e - 2} * r2'}"
        for e in range(2, max(used_r, default=0) + 1, 2)
    ]
    if powers:
        lines.insert(2, "const V " + ", ".join(powers) + ";")
    halves = set()
    alone, starts = windows(nc)
    if alone:  # the windows start at 1; c_0 is read with the others, before any store
        lines.insert(0, "const T c0 = in[0];")
    sums = {s: (["V{in[0]}"] if s == 0 else []) for s in starts}
    for l in range(1, bands):
        k = 2 * l + 1
        with mpmath.workdps(DIGITS + 10):  # c'_l = Q g_l(eta_0..2l)
            Q = mpmath.inverse(E[:k, l * l : (l + 1) ** 2])
        for j in range(k):
            v, lane = divmod(j, W)
            half = f"g{l}_{v}{'lo' if lane < 4 else 'hi'}"
            if (
                half not in halves
            ):  # one 128-bit half in both: each lane's broadcast is then one in-lane shuffle
                first = 0 if lane < 4 else 4
                lines.append(
                    f"const V {half} = __builtin_shufflevector(g{l}_{v}, g{l}_{v}, "
                    f"{', '.join(str(first + i % 4) for i in range(W))});"
                )
                halves.add(half)
                ops["broadcast"] += 1
            idx = ", ".join([str(lane % 4)] * 4 + [str(lane % 4 + 4)] * 4)
            lines.append(f"const V b{l}_{j} = __builtin_shufflevector({half}, {half}, {idx});")
            ops["broadcast"] += 1
            for s in starts:
                col = [0] * W
                for mi in range(k):
                    if s <= l * l + mi < s + W:
                        col[l * l + mi - s] = Q[mi, j]
                if any(col):
                    sums[s].append(f"{_vector(col)} * b{l}_{j}")
                    ops["vector"] += 1
    for n, s in enumerate(starts):
        lines.append(f"const V o{n} = {_tree(sums[s])};")
    if alone:
        lines.append("out[0] = c0;")
        ops["store"] += 1
    for n, s in enumerate(starts):
        lines.append(f"lanes_store(out + {s}, o{n});")
        ops["store"] += 1
    return {"lines": lines, "ops": ops, "lanes": W, "points": len(P)}
