"""The exact single set of 3 bands as 3x3 matrix products in 4-lane vectors: SIMD within ONE set
(C++, float).

At 3 bands band 2 is rotated as a quadratic form, S' = M S M^T with M the band-1 matrix
(band2.py), so the whole set is a few 3x3 matrix products. Here a 4-lane vector holds
one column of a 3x3 matrix (lanes x, y, z; lane 3 unused):
- M's columns from the rotor's products, left unnormalised: 1/|R|^2 scales the results instead (one
  vector multiply per band rather than nine scalar ones in the rotor part);
- band 1: M c, c in Cartesian order, three multiply-adds;
- band 2: P = M S, each column three multiply-adds of M's columns by S's entries, which are
  coefficients broadcast from memory (no arithmetic port); then columns x and y of S' = P M^T, M's
  entries broadcast from lanes. Those two columns hold every entry of S' the outputs need;
- the outputs in two 4-lane stores and one scalar; every read comes before them (in may equal out).
The scalar form of the same products took about 1.5x this time (docs/generator-experiments.md, "3
bands"); at 2 bands the scalar form, inlined into a caller's loop over sets, is vectorised across
the sets and stays faster, so only 3 bands take this form.
"""

from __future__ import annotations

import itertools

import sympy as sp

from ...backends.cpp import PRINTER, splat
from .band2 import band2_form, band2_outputs

LANES = 4
CART = (3, 1, 2)  # band-1 coefficient holding x, y, z (SH order y, z, x)


def column_program(rotor: list, flipped: set, matrix: list) -> dict:
    """C++ statements rotating one float set in[0..9) into out[0..9), for a scope where T = float,
    V = 4-lane float vector and q, cs are defined. `rotor`: the sympy symbols (w, x, y, z) read
    from q[0..4), cs negating those in `flipped`; `matrix`: M[r][c] in those symbols, unnormalised
    (component r of R e_c ~R). Band 2's form and outputs are band2.py's."""
    lines = [
        "const T "
        + ", ".join(
            f"{s} = " + (f"cs ? -q[{i}] : q[{i}]" if s in flipped else f"q[{i}]")
            for i, s in enumerate(rotor)
        )
        + ";"
    ]
    n2 = sum(s * s for s in rotor)
    temps, (n2_e, *entries) = sp.cse(
        [n2] + [matrix[r][c] for c in range(3) for r in range(3)],
        symbols=sp.numbered_symbols("k", real=True),
        order="none",
    )
    lines += [f"const T {t} = {PRINTER(e)};" for t, e in temps]
    lines.append(f"const T n2 = {PRINTER(n2_e)}, inv = T(1) / n2;")
    ops = {"scalar": len(temps) + 2, "vector": 0, "broadcast": 0, "store": 3}
    cols = [
        "V{" + ", ".join(PRINTER(entries[3 * c + r]) for r in range(3)) + ", T(0)}"
        for c in range(3)
    ]
    ops["scalar"] += sum(sp.count_ops(e) for e in entries)
    lines.append("const V " + ", ".join(f"m{c} = {v}" for c, v in enumerate(cols)) + ";")
    lines.append("const V vinv = inv - V{}, vinv2 = vinv * vinv;")
    # band 1: r = M c / |R|^2, Cartesian
    lines.append(
        "const V r = ("
        + " + ".join(f"m{c} * {splat(f'in[{CART[c]}]')}" for c in range(3))
        + ") * vinv;"
    )
    ops["vector"] += 6
    ops["broadcast"] += 3
    # band 2: P = M S, then columns x and y of S' = P M^T, times 1/|R|^4 (u0, u1)
    lines.append("const V " + ", ".join(f"c{k} = {splat(f'in[{k}]')}" for k in range(4, 9)) + ";")
    ops["broadcast"] += 5

    def let(kind, stem):
        count = itertools.count()

        def named(e):
            name = f"{stem}{next(count)}"
            lines.append(f"const {kind} {name} = {PRINTER(e)};")
            ops["vector" if kind == "V" else "scalar"] += sp.count_ops(e)
            return sp.Symbol(name, real=True)

        return named

    S = band2_form([sp.Symbol(f"c{k}", real=True) for k in range(4, 9)], let("V", "s"))
    for j in range(3):
        lines.append(f"const V p{j} = " + " + ".join(f"m{k} * {S[k][j]}" for k in range(3)) + ";")
        ops["vector"] += 5
    for j in range(2):
        lines.append(
            f"const V u{j} = ("
            + " + ".join(
                f"p{k} * __builtin_shufflevector(m{k}, m{k}, {j}, {j}, {j}, {j})" for k in range(3)
            )
            + ") * vinv2;"
        )
        ops["vector"] += 6
        ops["broadcast"] += 3
    # S'_ij = lane i of u_j (S' is symmetric)
    lines.append("const T xx = u0[0], yy = u1[1];")
    xx, yy, xy, yz, xz = sp.symbols("xx yy xy yz xz", real=True)
    band2 = band2_outputs(xx, yy, xy, yz, xz, let("T", "o"))
    stored = [str(e) for e in band2]
    if stored[0:2] + stored[3:4] != ["xy", "yz", "xz"] or stored[2] != "o0" or stored[4] != "o1":
        raise AssertionError(f"column_program: band 2's outputs are {stored}, not as stored below")
    lines += [
        f"const V lo = __builtin_shufflevector({splat('in[0]')}, r, 0, 5, 6, 4);",
        "V hi = __builtin_shufflevector(u0, u1, 1, 6, 0, 2);  // xy, yz, -, xz",
        "hi[2] = o0;",
        "lanes_store(out, lo);",
        "lanes_store(out + 4, hi);",
        "out[8] = o1;",
    ]
    return {"lines": lines, "ops": ops, "lanes": LANES}
