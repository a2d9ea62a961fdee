"""One direction of sh_eval in lane vectors: SIMD within ONE direction (C++ only, float).

The scalar sh_eval_N (sh_eval.py) is a recurrence with about one multiply per coefficient and one
scalar store each; on a core with two multiply pipes that, not the arithmetic depth, bounds one
direction. Here the n^2 outputs are computed W = 8 at a time, lane i of a window starting at s
holding coefficient j = s + i = l(l+1) + m:
    Y_j = F_l^|m|(z) * T_m(x, y),   T_m = C_m (m > 0), S_|m| (m < 0), 1 (m = 0)
- F: family.py's recurrence (legendre.py) expanded into a polynomial in z, one constant vector
  per power (lane i: its coefficient). Low-degree windows (HORNER_Z_*) run Horner in z over every
  power. The others run Horner in z^2 on z^p P(z^2), p = (l - |m|) mod 2, times a blend of 1 and z
  (gcc builds the blend from scalars): half the multiply-adds, and less cancellation at high degree;
- T: C_m + i S_m = (x + iy)^m by the scalar recurrence (doubling for even m), gathered per window
  into one vector: the compiler builds each window's factors straight from the scalars (a table
  made opaque to it and then shuffled measured slower);
- windows: one vector store per 8 outputs; where n^2 = 8k + 1 (n = 3, 5, 7) they start at 1 and
  out[0] is its constant, otherwise at 0 with a last window overlapping the one before (n = 6)
  instead of a partial store.
The Condon-Shortley variant negates the odd-m lanes' coefficient vectors (no extra operation).
m <= W - 1, so bands <= W. Which band counts use it was measured (sh_eval.py, LANE_BANDS).
"""

from __future__ import annotations

import functools

import sympy as sp

from ...backends.cpp import float_literal as literal
from ...backends.cpp import lane_vector, splat
from .legendre import legendre_factor

W = 8
# Horner in z (no z^p blend) for windows up to this degree, in kernels up to HORNER_Z_BANDS bands.
# Faster than Horner in z^2 with the blend up to 6 bands, slower at 7 and 8, which keep the blend;
# degree 5 and up stay in z^2, which is more accurate there (docs/generator.md, "One direction
# per call").
HORNER_Z_DEGREE = 4
HORNER_Z_BANDS = 6


@functools.lru_cache(maxsize=None)
def factor_polynomials(bands: int) -> dict:
    """(l, m) -> {power of z: exact coefficient} of F_l^m, m >= 0, expanded from the recurrence."""
    z = sp.Symbol("z", real=True)
    polys = {}
    for m in range(bands):
        F = {}
        for l in range(m, bands):
            F[l] = sp.expand(legendre_factor(l, m, z, F))
            p = sp.Poly(F[l], z)
            polys[(l, m)] = {
                e[0]: c for e, c in zip(p.monoms(), p.coeffs())
            }  # exact: printed rounded once
    return polys


def windows(nc: int) -> tuple:
    """(whether out[0] is stored on its own, the first coefficient of each W-lane window)."""
    if nc < W:
        raise ValueError(f"{nc} coefficients fill no {W}-lane window")
    alone = nc % W == 1
    starts = list(range(1 if alone else 0, nc - W + 1, W))
    if starts[-1] + W < nc:
        starts.append(nc - W)  # overlaps the window before: both write the same values there
    return alone, starts


def window_factor(bands: int, lanes: list, polys: dict) -> tuple:
    """How F_l^|m|(z) of a window's lanes [(l, m)] is evaluated: (in z, not z^2; per lane the power
    p of z left outside P; per lane {power: coefficient} of what Horner runs over)."""
    if (
        bands <= HORNER_Z_BANDS
        and max(max(polys[(l, abs(m))]) for l, m in lanes) <= HORNER_Z_DEGREE
    ):
        return (
            True,
            [0] * len(lanes),
            [polys[(l, abs(m))] for l, m in lanes],
        )  # the z^p factor is inside
    odd_power = [(l - abs(m)) % 2 for l, m in lanes]
    return (
        False,
        odd_power,
        [
            {(e - p) // 2: c for e, c in polys[(l, abs(m))].items()}
            for (l, m), p in zip(lanes, odd_power)
        ],
    )


def lane_program(bands: int) -> dict:
    """C++ statements evaluating the bands^2 SH at the unit (x, y, z) into out[0..bands^2), for a
    scope where T = float, V = W-lane float vector and CsPhase are defined; `ops` counts them."""
    if not 3 <= bands <= W:
        raise ValueError(f"the lane form of sh_eval needs 3 <= bands <= {W}, got {bands}")
    nc = bands * bands
    polys = factor_polynomials(bands)
    lm = [(l, m) for l in range(bands) for m in range(-l, l + 1)]
    ops = {"vector": 0, "gather": 0, "blend": 0, "store": 0, "scalar": 0}
    one = literal(1.0)
    lines = ["// (x + iy)^m = C_m + i S_m"]
    C, S = {0: one, 1: "x"}, {1: "y"}
    for m in range(2, bands):
        if m % 2 == 0:  # doubling: a shorter chain than the recurrence
            h = m // 2
            lines.append(
                f"const T c{m} = {C[h]} * {C[h]} - {S[h]} * {S[h]}, s{m} = {literal(2.0)} * {C[h]} "
                f"* {S[h]};"
            )
        else:
            lines.append(
                f"const T c{m} = {C[m - 1]} * x - {S[m - 1]} * y, s{m} = {C[m - 1]} * y + "
                f"{S[m - 1]} * x;"
            )
        C[m], S[m] = f"c{m}", f"s{m}"
        ops["scalar"] += 5
    alone, starts = windows(nc)
    body, uses = [], set()
    for k, start in enumerate(starts):
        lanes = lm[start : start + W]
        odd_m = [abs(m) % 2 for _, m in lanes]
        in_z, odd_power, coeffs = window_factor(bands, lanes, polys)
        degree = max(max(c) for c in coeffs)

        def power(j):  # the coefficient vector of the j-th power (CsPhase: odd m negated)
            plain = [literal(c.get(j, 0.0)) for c in coeffs]
            cs = [literal(-c.get(j, 0.0) if o else c.get(j, 0.0)) for c, o in zip(coeffs, odd_m)]
            return (
                f"(CsPhase ? {lane_vector(cs)} : {lane_vector(plain)})"
                if any(odd_m)
                else lane_vector(plain)
            )

        step = "zv" if in_z else "z2"
        uses.add(step)
        body.append(
            f"// out[{start}..{start + W}): (l, m) = " + " ".join(f"({l},{m})" for l, m in lanes)
        )
        body.append(f"V h{k} = {power(degree)};")
        for j in range(degree - 1, -1, -1):
            body.append(f"h{k} = h{k} * {step} + {power(j)};")
            ops["vector"] += 1
        factors = lane_vector([C[m] if m >= 0 else S[-m] for _, m in lanes])
        ops["gather"] += 1  # a vector of 8 scalars: gcc builds it with about 7 shuffles
        if all(odd_power):
            factors += " * zv"
            uses.add("zv")
            ops["vector"] += 1
        elif any(odd_power):
            pick = [W + i if p else i for i, p in enumerate(odd_power)]
            factors += f" * __builtin_shufflevector(ones, zv, {', '.join(map(str, pick))})"
            uses |= {"zv", "ones"}
            ops["vector"] += 1
            ops["blend"] += 1
        body.append(f"lanes_store(out + {start}, h{k} * ({factors}));")
        ops["vector"] += 1
        ops["store"] += 1
    if "z2" in uses:
        lines.append("const T z2 = z * z;")
        ops["scalar"] += 1
    lines.append(
        "const V "
        + ", ".join(
            f"{v} = {splat('z' if v == 'zv' else literal(1.0))}"
            for v in ("zv", "ones")
            if v in uses
        )
        + ";"
    )
    if alone:
        lines.append(f"out[0] = {literal(polys[(0, 0)][0])};")
        ops["store"] += 1
    lines += body
    return {"lines": lines, "ops": ops, "lanes": W}
