"""One direction of sh_eval in lane vectors: SIMD within ONE direction (C++ only, float).

The scalar sh_eval_N (sh_eval.py) is a recurrence: about 2.5 scalar operations and one scalar
store per coefficient. Here the n^2 outputs are computed W = 8 at a time, lane i of vector k
holding coefficient j = kW + i = l(l+1) + m:
    Y_j = F_l^|m|(z) * T_m(x, y),   T_m = C_m (m > 0), S_|m| (m < 0), 1 (m = 0)
- F: sh_eval.py's recurrence expanded into z^p P(z^2), p = (l - |m|) mod 2; P by Horner in z^2 with
  one constant vector per power (lane i: its coefficient), then z on the lanes with p = 1 (one
  multiply and one blend);
- T: one table of C_m + i S_m = (x + iy)^m for m = 0..W-1 in two vectors (re, im), from (x, y) by
  complex multiplication in the lanes whose m has bit b set (b = 1, 2); then per output vector
  one two-source lane shuffle of (re, im);
- one vector store per W outputs (the last partial vector lane by lane).
The Condon-Shortley variant negates the odd-m lanes' coefficient vectors (no extra operation).
m <= W - 1, so bands <= W. Which band counts use it was measured (sh_eval.py, LANE_BANDS).
"""
from __future__ import annotations

import sympy as sp

from ..backends.cpp import literal
from .legendre import legendre_factor

W = 8


def _factor_polynomials(bands: int) -> dict:
    """(l, m) -> {power of z: coefficient} of F_l^m, m >= 0, expanded from the recurrence."""
    z = sp.Symbol("z", real=True)
    polys = {}
    for m in range(bands):
        F = {}
        for l in range(m, bands):
            F[l] = sp.expand(legendre_factor(l, m, z, F))
            p = sp.Poly(F[l], z)
            polys[(l, m)] = {e[0]: float(c) for e, c in zip(p.monoms(), p.coeffs())}
    return polys


def _vector(values) -> str:
    return "V{" + ", ".join(values) + "}"


def lane_program(bands: int) -> dict:
    """C++ statements evaluating the bands^2 SH at the unit (x, y, z) into out[0..bands^2), for a
    scope where T = float, V = W-lane float vector and CsPhase are defined; `ops` counts them."""
    if not 2 <= bands <= W:
        raise ValueError(f"the lane form of sh_eval needs 2 <= bands <= {W}, got {bands}")
    nc = bands * bands
    polys = _factor_polynomials(bands)
    lm = [(l, m) for l in range(bands) for m in range(-l, l + 1)]
    ops = {"vector": 0, "shuffle": 0, "store": 0, "scalar": 0}
    one, zero = literal(1.0), literal(0.0)
    lines = [
        "// (x + iy)^m, lane m: re = C_m, im = S_m",
        f"V re = {_vector([one if m % 2 == 0 else 'x' for m in range(W)])};",
        f"V im = {_vector([zero if m % 2 == 0 else 'y' for m in range(W)])};",
    ]
    top = bands - 1
    if top >= 2:
        lines.append(f"const T p2r = x * x - y * y, p2i = {literal(2.0)} * x * y;")
        ops["scalar"] += 4
    if top >= 4:
        lines.append(f"const T p4r = p2r * p2r - p2i * p2i, p4i = {literal(2.0)} * p2r * p2i;")
        ops["scalar"] += 4
    for bit, (pr, pi) in ((1, ("p2r", "p2i")), (2, ("p4r", "p4i"))):
        if top < (1 << bit):
            continue
        on = [(m >> bit) & 1 for m in range(W)]
        lines.append("{")
        lines.append(f"  const V pr = {_vector([pr if b else one for b in on])}, pi = {_vector([pi if b else zero for b in on])};")
        lines.append("  const V r = re * pr - im * pi;")
        lines.append("  im = re * pi + im * pr;")
        lines.append("  re = r;")
        lines.append("}")
        ops["vector"] += 6
    lines.append("const T z2 = z * z;")
    ops["scalar"] += 1
    for k in range((nc + W - 1) // W):
        lanes = lm[k * W:(k + 1) * W]
        count = len(lanes)
        lanes += [lanes[-1]] * (W - count)  # unused lanes repeat the last coefficient
        odd_power = [(l - abs(m)) % 2 for l, m in lanes]
        coeffs = [{(e - p) // 2: c for e, c in polys[(l, abs(m))].items()} for (l, m), p in zip(lanes, odd_power)]
        odd_m = [abs(m) % 2 for _, m in lanes]
        degree = max(max(c) for c in coeffs)

        def power(j):  # the coefficient vector of z^(2j) (CsPhase: odd m negated)
            plain = [literal(c.get(j, 0.0)) for c in coeffs]
            cs = [literal(-c.get(j, 0.0) if o else c.get(j, 0.0)) for c, o in zip(coeffs, odd_m)]
            return f"(CsPhase ? {_vector(cs)} : {_vector(plain)})" if any(odd_m) else _vector(plain)

        lines.append(f"// coefficients {k * W}..{k * W + count - 1}: (l, m) = " + " ".join(f"({l},{m})" for l, m in lanes[:count]))
        lines.append(f"V h{k} = {power(degree)};")
        for j in range(degree - 1, -1, -1):
            lines.append(f"h{k} = h{k} * z2 + {power(j)};")
            ops["vector"] += 1
        if all(odd_power):
            lines.append(f"h{k} = h{k} * z;")
            ops["vector"] += 1
        elif any(odd_power):
            pick = [W + i if p else i for i, p in enumerate(odd_power)]
            lines.append(f"h{k} = __builtin_shufflevector(h{k}, h{k} * z, {', '.join(map(str, pick))});")
            ops["vector"] += 1
            ops["shuffle"] += 1
        table = [m if m >= 0 else W - m for _, m in lanes]  # C_m at lane m of re, S_|m| at W + |m|
        if table != [0] * W:
            lines.append(f"const V o{k} = h{k} * __builtin_shufflevector(re, im, {', '.join(map(str, table))});")
            ops["vector"] += 1
            ops["shuffle"] += 1
        else:
            lines.append(f"const V o{k} = h{k};")
        if count == W:
            lines.append(f"lanes_store(out + {k * W}, o{k});")
            ops["store"] += 1
        else:
            lines += [f"out[{k * W + i}] = o{k}[{i}];" for i in range(count)]
            ops["store"] += count
    return {"lines": lines, "ops": ops, "lanes": W}
