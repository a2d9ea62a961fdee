"""The paper's single set in lane vectors: its scale factors d_i computed W = 8 at a time (C++,
float).

The paper's map is c'_i = d_i c_i with d_i = Y_i(M p_i) / Y_i(p_i) (sh_rotate_paper.py). The scalar
rotor part evaluates one basis function at one rotated lobe per coefficient: about n^2 (9 + the SH
recurrence) operations in a row, the whole cost of one set. Here lane j of a window starting at s
holds coefficient i = s + j = l(l+1) + m:
- r = M p_i: three vectors, one multiply-add per nonzero column of the lobes' constant vectors;
- F_l^|m|(r_z) by sh_eval/lanes.py's polynomials and its choice of Horner form (window_factor),
  each lane's coefficients divided by Y_i(p_i);
- T_m(r_x, r_y) = C_|m| or S_|m| of (r_x + i r_y)^|m|, per lane: lane-wise complex products up to
  the window's largest |m|, each power blended into the lanes that take it;
- d = F T, stored; where n^2 = 8k + 1 the windows start at 1 and d_0 = 1 is a constant, at n = 6 the
  last window overlaps the one before (sh_eval.lanes.windows). The template's single set then
  multiplies every channel by d (detail::scale_each), so every channel count takes this form.
The Condon-Shortley phase does not change d (each basis function scaled by +-1 in numerator and
denominator), so there is one form.
"""

from __future__ import annotations

from ...backends.cpp import float_literal as literal
from ...backends.cpp import lane_vector, splat
from ..sh_eval.lanes import W, factor_polynomials, window_factor, windows


def lane_program(bands: int, lobes, values_at_p, matrix: list) -> dict:
    """C++ statements filling d[0..bands^2) with the paper's scale factors, for a scope where
    T = float, V = W-lane float vector and the scalars of `matrix` (3x3 names of M, the normalised
    band-1 rotation) are defined; `ops` counts them per set."""
    nc = bands * bands
    polys = factor_polynomials(bands)
    lm = [(l, m) for l in range(bands) for m in range(-l, l + 1)]
    ops = {"vector": 0, "blend": 0, "store": 0}
    lines = []
    alone, starts = windows(nc)
    if alone:
        lines.append(f"d[0] = {literal(1.0)};")
        ops["store"] += 1
    for k, start in enumerate(starts):
        lanes = lm[start : start + W]
        index = range(start, start + W)
        lines.append(
            f"// d[{start}..{start + W}): (l, m) = " + " ".join(f"({l},{m})" for l, m in lanes)
        )
        top = max(abs(m) for _, m in lanes)
        in_z, odd_power, coeffs = window_factor(bands, lanes, polys)
        # r = M p, the rotated lobes (component a of lane j); only the components the window uses
        cols = [c for c in range(3) if any(lobes[i][c] != 0 for i in index)]
        lines.append(
            "const V "
            + ", ".join(
                f"p{'xyz'[c]}{k} = " + lane_vector([literal(lobes[i][c]) for i in index])
                for c in cols
            )
            + ";"
        )
        for a, axis in enumerate("xyz"):
            if axis == "z" or top:
                terms = [f"p{'xyz'[c]}{k} * {matrix[a][c]}" for c in cols]
                lines.append(f"const V r{axis}{k} = {' + '.join(terms)};")
                ops["vector"] += len(terms)
        scale = [1 / values_at_p[i] for i in index]
        if start == 0:  # d_0 = 1 exactly (Y_00 over itself)
            coeffs[0], scale[0] = {0: 1.0}, 1.0
        degree = max(max(c) for c in coeffs)

        def power(j):
            return lane_vector([literal(c.get(j, 0.0) * f) for c, f in zip(coeffs, scale)])

        step = f"rz{k}"
        if not in_z:
            lines.append(f"const V rz2{k} = rz{k} * rz{k};")
            step = f"rz2{k}"
            ops["vector"] += 1
        lines.append(f"V h{k} = {power(degree)};")
        for j in range(degree - 1, -1, -1):
            lines.append(f"h{k} = h{k} * {step} + {power(j)};")
            ops["vector"] += 1
        if any(odd_power):  # z on the lanes that keep it outside P
            pick = [W + j if p else j for j, p in enumerate(odd_power)]
            lines.append(
                f"h{k} = h{k} * __builtin_shufflevector({splat(literal(1.0))}, rz{k}, "
                f"{', '.join(map(str, pick))});"
            )
            ops["vector"] += 1
            ops["blend"] += 1
        if top:
            # (r_x + i r_y)^q lane-wise, q = 1..top, blended into the lanes with |m| = q
            t = f"t{k}"
            lines.append(f"V {t} = {splat(literal(1.0))};")
            re, im = f"rx{k}", f"ry{k}"
            for q in range(1, top + 1):
                if q > 1:  # the next power; at the top only the parts some lane takes
                    wanted = [
                        (f"c{q}_{k}", f"{re} * rx{k} - {im} * ry{k}", q),
                        (f"s{q}_{k}", f"{re} * ry{k} + {im} * rx{k}", -q),
                    ]
                    for name, expr, m in wanted:
                        if q < top or any(mm == m for _, mm in lanes):
                            lines.append(f"const V {name} = {expr};")
                            ops["vector"] += 2
                    re, im = wanted[0][0], wanted[1][0]
                for part, sign in ((re, 1), (im, -1)):
                    pick = [W + j if m == sign * q else j for j, (_, m) in enumerate(lanes)]
                    if pick != list(range(W)):
                        lines.append(
                            f"{t} = __builtin_shufflevector({t}, {part}, "
                            f"{', '.join(map(str, pick))});"
                        )
                        ops["blend"] += 1
            lines.append(f"h{k} = h{k} * {t};")
            ops["vector"] += 1
        lines.append(f"lanes_store(d + {start}, h{k});")
        ops["store"] += 1
    return {"lines": lines, "ops": ops, "lanes": W}
