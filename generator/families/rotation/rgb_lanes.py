"""The single set's RGB in 8-lane vectors (C++, float): two m of one parity in one register.

Band l is rotated as D_l = Z(alpha - 90) Y90^T Z(beta) Y90 Z(gamma + 90), as in rotation/lanes.py.
Each 128-bit half holds one coefficient's R, G, B (and an unused lane); a vector holds two m of the
same parity (PAIRS), one vector for c_m (P) and one for c_-m (N) per pair, zeros where m > l or,
in N, m = 0. Y90 never mixes P with N (it commutes with the mirror y -> -y) and couples m of one
parity to m of one parity, so the two halves of an output take the same source coefficients: a Y90
stage is, per output vector and source half, one copy of that half into both halves and one
multiply-add with [Y(m1, k) x4 | Y(m2, k) x4]; the z-rotation is element-wise,
P' = P cos - N sin, N' = N cos + P sin. The cos/sin(m t) come as scalars from the rotor part (the
scalar path's exports), the quarter-turn shifts of the outer angles folded in as sign and swap
patterns. Loads and stores are the RGB accessors' (detail/common.hpp, RgbIn/RgbOut): every read
comes before any write, and the stores run in increasing coefficient order. The counts per set are
printed in the generated header; measurements: docs/generator.md, "One set per call".
"""

from __future__ import annotations

from ...backends.cpp import splat
from ...exact import shortest_float32, to_float32

W, HALF = 8, 4


def _shifted(angle: str, m: int) -> tuple:
    """(cos, sin) of m (alpha - 90), m beta or m (gamma + 90) from the exports' cos/sin(m t):
    e^{im(t -+ 90)} = e^{imt} (-+i)^m, a sign and swap pattern per m mod 4."""
    c, s = ("e_c" + angle, "e_s" + angle) if m == 1 else (f"e_{angle}c{m}", f"e_{angle}s{m}")
    if angle == "b":
        return c, s
    turns = m % 4 if angle == "a" else (-m) % 4  # powers of -i: (c, s) -> (s, -c) per quarter
    return [(c, s), (s, f"-{c}"), (f"-{c}", f"-{s}"), (f"-{s}", c)][turns]


def _pair(a, b) -> str:
    """[a x4 | b x4] (exact values) as compact float constants, each the correctly rounded float
    (the
    headers' size budget: tests/generator/test_generator_cli.py)."""

    def lit(v):
        f = to_float32(v)
        t = shortest_float32(f)
        return "0" if not f else t + ("f" if "." in t or "e" in t else ".f")

    x, y = lit(a), lit(b)
    return "V{" + ",".join([x] * HALF + [y] * HALF) + "}"


PAIRS = [(0, 2), (4, 6), (1, 3), (5, 7)]  # the m held by the two halves of a vector: equal parity


def rgb_lane_program(bands: int, y90: list) -> dict:
    """C++ statements of the RGB single set for float, given the scalar exports e_ca, e_sa, e_acM,
    e_asM (M >= 2), the same for b and g, and `in`, `out` (interleaved [NC][3], in may equal out);
    `ops` counts the operations per set."""
    if not 2 <= bands <= 8:
        raise ValueError("the RGB lane program is for 2..8 bands")
    nc = bands * bands
    top = bands - 1
    pairs = [p for p in PAIRS if p[0] <= top]
    ops = {"vector": 0, "shuffle": 0, "load": 0, "store": 0}
    lines = [
        "const RgbIn<%d> src{in};" % nc,
        "const RgbOut<%d> dst{out};" % nc,
        "const float s0r = in[0], s0g = in[1], s0b = in[2];",
    ]
    count = [0]

    def let(expr):
        count[0] += 1
        lines.append(f"const V r{count[0]} = {expr};")
        return f"r{count[0]}"

    # [cos m t | cos m' t] and [sin m t | sin m' t] per vector pair and angle, shared by the bands
    factors = {}
    for angle in "gba":
        for p in pairs:
            cs = [
                _shifted(angle, m) if 0 < m <= top else ("T(1)", "T(0)") for m in p
            ]  # m = 0: identity
            c = let(
                f"__builtin_shufflevector({splat(cs[0][0])}, {splat(cs[1][0])}, "
                "0,1,2,3,12,13,14,15)"
            )
            s = let(
                f"__builtin_shufflevector({splat(cs[0][1])}, {splat(cs[1][1])}, "
                "0,1,2,3,12,13,14,15)"
            )
            ops["vector"] += 4
            ops["shuffle"] += 2
            factors[(angle, p)] = (c, s)

    def load(k):
        ops["load"] += 1
        return f"src[{k}].v"

    lines.append("typedef LaneVector<float, 4>::type V4;")
    lines.append("const V4 z{};")
    zero = "z"
    loaded = {}
    for l in range(1, bands):  # every load first: in may equal out
        base = l * l + l
        P, N = [], []
        for p in pairs:
            if p[0] > l:
                continue
            lo, hi = [(base + m if m <= l else None) for m in p]
            P.append(
                let(
                    f"__builtin_shufflevector({load(lo)}, {load(hi) if hi is not None else zero}, "
                    "0,1,2,3,4,5,6,7)"
                )
            )
            nlo, nhi = [(base - m if 0 < m <= l else None) for m in p]
            if (
                nlo is None and nhi is None
            ):  # no c_-m in this pair (band 1, m = 0 and 2): zero throughout
                N.append(None)
                ops["shuffle"] += 1
                continue
            N.append(
                let(
                    f"__builtin_shufflevector({load(nlo) if nlo is not None else zero}, "
                    f"{load(nhi) if nhi is not None else zero}, 0,1,2,3,4,5,6,7)"
                )
            )
            ops["shuffle"] += 2
        loaded[l] = (P, N)

    def z_rotate(P, N, angle, l):
        outP, outN = [], []
        for p, n, pr in zip(P, N, [q for q in pairs if q[0] <= l]):
            c, s = factors[(angle, pr)]
            if n is None:
                ops["vector"] += 1
                outP.append(let(f"{p} * {c}"))
                outN.append(None)
                continue
            ops["vector"] += 4
            outP.append(let(f"{p} * {c} - {n} * {s}"))
            outN.append(let(f"{n} * {c} + {p} * {s}"))
        return outP, outN

    def y_block(regs, Y, l, sign):
        """out = B v on one of P (sign +1, c_m at index l + m) or N (sign -1, c_-m, m >= 1): per
        output vector and source half, one multiply-add with the source half in both halves."""
        prs = [q for q in pairs if q[0] <= l]
        ok = (lambda m: m <= l) if sign > 0 else (lambda m: 0 < m <= l)
        dups = {}
        out = []
        for jo, po in enumerate(prs):
            terms = []
            for ji, pi in enumerate(prs):
                for h, mi in enumerate(pi):
                    coef = [
                        Y[l + sign * mo, l + sign * mi] if ok(mo) and ok(mi) else 0 for mo in po
                    ]
                    if not any(coef):
                        continue
                    if (ji, h) not in dups:
                        ops["shuffle"] += 1
                        idx = [HALF * h + j for j in range(HALF)] * 2
                        picks = ",".join(map(str, idx))
                        dups[(ji, h)] = let(
                            f"__builtin_shufflevector({regs[ji]},{regs[ji]},{picks})"
                        )
                    ops["vector"] += 1
                    terms.append(f"{_pair(*coef)} * {dups[(ji, h)]}")
            while len(terms) > 1:  # balanced: the stage's latency grows with log2 of the terms
                terms = [f"({a} + {b})" for a, b in zip(terms[::2], terms[1::2])] + terms[
                    len(terms) // 2 * 2 :
                ]
            out.append(let(terms[0]) if terms else None)
        return out

    def y_rotate(P, N, Y, l):
        for m in range(l + 1):
            for k in range(1, l + 1):
                if Y[l + m, l - k] != 0 or Y[l - k, l + m] != 0:
                    raise ValueError(
                        "Y90 mixes c_m and c_-k"
                    )  # cannot happen: it commutes with y -> -y
        return y_block(P, Y, l, 1), y_block(N, Y, l, -1)

    results = {}
    for l in range(1, bands):
        P, N = loaded[l]
        P, N = z_rotate(P, N, "g", l)
        P, N = y_rotate(P, N, y90[l], l)
        P, N = z_rotate(P, N, "b", l)
        P, N = y_rotate(P, N, y90[l].T, l)
        P, N = z_rotate(P, N, "a", l)
        base = l * l + l
        for p, n, pr in zip(P, N, [q for q in pairs if q[0] <= l]):
            for h, m in enumerate(pr):
                if m <= l:
                    results[base + m] = (p, h)
                if 0 < m <= l:
                    results[base - m] = (n, h)
    for k in range(1, nc):  # increasing k: each store overwrites the lane its predecessor spilled
        v, h = results[k]
        idx = ",".join(str(HALF * h + j) for j in range(HALF))
        lines.append(f"dst[{k}] = Rgb(V4(__builtin_shufflevector({v},{v},{idx})));")
        ops["store"] += 1
        ops["shuffle"] += h
    lines.append("out[0] = s0r; out[1] = s0g; out[2] = s0b;")
    ops["store"] += 1
    return {"channel": lines, "ops": ops, "lanes": W}
