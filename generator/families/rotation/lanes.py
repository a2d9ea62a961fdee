"""The single-set exact rotation in lane vectors: SIMD within ONE coefficient set (C++, float).

The batched shapes vectorise across sets; one set alone would be scalar straight-line code. Here
bands l >= 1 are rotated in 8-lane vectors (one AVX register of float) as
    D_l = Z(alpha - 90) Y90^T Z(beta) Y90 Z(gamma + 90)
with Y90 the constant rotation by +90 degrees about y. These are sh_rotate.py's zyz factors
Z(a) X(-90) Z(b) X(90) Z(c) with the quarter turn about x moved to y by quarter turns about z, which
only shifts the outer angles. The reason: Y90 commutes with the mirror y -> -y, so it never mixes
the cosine-type coefficients P (c_m, m >= 0) with the sine-type N (c_-m), and within P or N it
couples m of one parity to m of one parity (the same for one of the two, the opposite for the
other). So no constant stage needs a shuffle across the 128-bit halves of a vector if
- bands l < 4 fold P (m = 0..3) into the low half and N (m = 0..3) into the high half of one
  vector; the z-rotation then needs one half exchange: v' = v [cos | cos] + swap(v) [-sin | sin];
- bands l >= 4 keep P and N in two vectors, both in the lane order m = 0, 2, 4, 6 | 1, 3, 5, 7; the
  z-rotation is element-wise, P' = P cos - N sin, N' = N cos + P sin, and the one of P, N whose
  Y90 block flips parity is half-exchanged once before each Y90 stage.
Y90 stages are in ELL form within the halves: one in-lane shuffle (none for a row's own lane) and
one multiply-add per nonzero of the row with the most, summed as a balanced tree. The cos/sin(m t)
vectors are built once per angle from (cos t, sin t) by complex squaring, a factor per bit of m.
Loads are windows of 8 consecutive coefficients, one shuffle per vector; stores merge the vectors
of one window of 8 outputs (every read comes before any write: in may equal out). Unused lanes
hold values of the band itself (or zeros), so no coefficient of another band reaches an output.
One channel; the counts per set are printed in the generated header. Measurements that chose it:
docs/generator.md, "One set per call".
"""

from __future__ import annotations

from ...backends.cpp import float_literal as literal
from ...backends.cpp import lane_vector, splat
from ...backends.schedule import by_level

W, HALF = 8, 4
SWAP = list(range(HALF, W)) + list(range(HALF))  # exchange the 128-bit halves
PARITY_M = [0, 2, 4, 6, 1, 3, 5, 7]  # the m of each lane of P and N (bands l >= FOLD_L)
FOLD_L = 4  # bands l < FOLD_L fold P and N into one vector, P in the low half, N in the high one


def _layout(l: int) -> list:
    """Per vector of band l, per lane, the (sign, m) held (c_m for +1, c_-m for -1; None:
    unused)."""

    def lane(sign, m):
        return (sign, m) if m <= l and (m or sign > 0) else None

    if l < FOLD_L:
        return [[lane(1, m) for m in range(HALF)] + [lane(-1, m) for m in range(HALF)]]
    return [[lane(1, m) for m in PARITY_M], [lane(-1, m) for m in PARITY_M]]


class _Emitter:
    def __init__(self):
        self.lines, self.count = [], 0
        self.ops = {"vector": 0, "shuffle": 0, "load": 0, "store": 0, "scalar": 0}

    def let(self, expr, stem="v"):
        self.count += 1
        name = f"{stem}{self.count}"
        self.lines.append(f"const V {name} = {expr};")
        return name

    def shuffle(self, a, idx, b=None):
        """a (or a and b, lanes W.. of b) shuffled by idx; no shuffle for the identity."""
        if b is None and idx == list(range(W)):
            return a
        self.ops["shuffle"] += 1
        return f"__builtin_shufflevector({a}, {b or a}, {', '.join(map(str, idx))})"


def lane_program(bands: int, y90: list) -> dict:
    """C++ statements of the lane-vector single set for float: `rotor` fills the cos/sin vectors
    t[0..trig) from the setup's cos/sin of alpha, beta, gamma (ca, sa, cb, sb, cg, sg); `channel`
    rotates one channel, src -> dst (both contiguous, nc values; every read comes before any write,
    so they may be the same) given t; `ops` counts the operations per set."""
    if not FOLD_L <= bands - 1 < W:  # some band in the parity vectors, whose lanes hold m = 0..7
        raise ValueError(f"the lane program is for {FOLD_L + 1}..{W} bands")
    nc = bands * bands
    top = bands - 1  # the largest m
    E = _Emitter()
    trig = {}
    # Z(alpha - 90) and Z(gamma + 90): e^{i(a - 90)} = (sin a, -cos a), e^{i(c + 90)} = (-sin c, cos
    # c).
    # gamma first, as every band's first stage needs it (faster: docs/generator-experiments.md).
    angles = {"g": ("-sg", "cg"), "b": ("cb", "sb"), "a": ("sa", "-ca")}

    def select(c_true, c_false, mask):
        """Lane j: c_true where mask[j], else c_false (scalars or T literals), as a vector."""
        if all(mask):
            return splat(c_true)
        E.ops["shuffle"] += 1
        lo = splat(c_false) if c_false != "T(0)" else "V{}"
        picks = ", ".join(str(j + W * bool(k)) for j, k in enumerate(mask))
        return f"__builtin_shufflevector({lo}, {splat(c_true)}, {picks})"

    def keep(key, expr):
        trig[key] = f"t[{len(trig)}]"
        E.lines.append(f"{trig[key]} = {expr};")

    for angle, (c1, s1) in angles.items():
        E.lines.append(f"const T {angle}c1 = {c1}, {angle}s1 = {s1};")
        powers = {1: (f"{angle}c1", f"{angle}s1")}
        bit = 2
        while bit <= top:  # e^{i 2^b t} by complex squaring
            c, s = powers[bit // 2]
            powers[bit] = (f"{angle}c{bit}", f"{angle}s{bit}")
            E.lines.append(
                f"const T {angle}c{bit} = {c} * {c} - {s} * {s}, {angle}s{bit} = T(2) * {c} * {s};"
            )
            E.ops["scalar"] += 4
            bit *= 2
        # cos/sin(m t) in the lane order PARITY_M: the lanes with m odd, then a factor per further
        # bit of m
        cv, sv = f"{angle}c_v", f"{angle}s_v"
        odd = [bool(m & 1) for m in PARITY_M]
        E.lines.append(
            f"V {cv} = {select(powers[1][0], 'T(1)', odd)}, {sv} = "
            f"{select(powers[1][1], 'T(0)', odd)};"
        )
        bit = 2
        while bit <= top:
            mask = [bool(m & bit) for m in PARITY_M]
            if any(mask):
                c, s = powers[bit]
                x, y = f"{angle}x{bit}", f"{angle}y{bit}"
                E.lines.append(
                    f"const V {x} = {select(c, 'T(1)', mask)}, {y} = {select(s, 'T(0)', mask)};"
                )
                E.lines.append(f"const V {angle}n{bit} = {cv} * {x} - {sv} * {y};")
                E.lines.append(f"{sv} = {sv} * {x} + {cv} * {y};")
                E.lines.append(f"{cv} = {angle}n{bit};")
                E.ops["vector"] += 4
            bit *= 2
        keep(angle + "c", cv)
        keep(angle + "s", sv)
        # the folded bands' [cos | cos] and [-sin | sin] (lanes m = 0..3 twice) from the parity
        # order
        fold = [PARITY_M.index(m) for m in range(HALF)]
        keep(angle + "cf", E.shuffle(cv, fold * 2))
        keep(angle + "sf", E.shuffle(f"-{sv}", fold + [W + j for j in fold], sv))
        E.ops["vector"] += 1
    rotor_lines, E.lines = E.lines, []
    # c_0 is unchanged: read first (in may equal out), written after the windows that cover it.
    E.lines.append("const T s0 = src[0];")
    located = {0: None}  # coefficient index -> (vector, lane) of the rotated value
    windows = {}  # window start -> its vector, shared by the vectors it holds
    for l in range(1, bands):
        base = l * l + l  # coefficient index of m = 0
        layout = _layout(l)
        regs = []
        for lanes in layout:  # load: a window of 8 coefficients inside the set, one shuffle
            ks = [base + e[0] * e[1] if e else base for e in lanes]
            s = min(max(max(ks) - W + 1, 0), nc - W)
            if s not in windows:
                E.count += 1
                windows[s] = f"w{E.count}"
                E.lines.append(f"V {windows[s]};")
                E.lines.append(f"lanes_load({windows[s]}, src + {s});")
                E.ops["load"] += 1
            regs.append(E.let(E.shuffle(windows[s], [k - s for k in ks]), f"b{l}_"))

        def z_rotate(regs, angle):
            if len(regs) == 1:
                v = regs[0]
                E.ops["vector"] += 2
                return [
                    E.let(
                        f"{v} * {trig[angle + 'cf']} + {E.shuffle(v, SWAP)} * {trig[angle + 'sf']}",
                        f"b{l}_",
                    )
                ]
            p, n = regs
            c, s = trig[angle + "c"], trig[angle + "s"]
            E.ops["vector"] += 4
            return [
                E.let(f"{p} * {c} - {n} * {s}", f"b{l}_"),
                E.let(f"{n} * {c} + {p} * {s}", f"b{l}_"),
            ]

        def y_rotate(regs, Y):
            """out = Y v per vector, in ELL form within each 128-bit half: per source vector (as it
            is, or with its halves exchanged) one in-lane shuffle and one multiply-add per nonzero
            of the row with the most; the source lane a row takes first is its own (no shuffle)."""
            swapped = {}
            out = []
            for lanes_out in layout:
                terms = []
                for r, lanes_in in enumerate(layout):
                    for swap in (False, True):
                        rows = []  # per output lane: [(source lane, coefficient)]
                        for j, e in enumerate(lanes_out):
                            half = HALF * (
                                (j >= HALF) != swap
                            )  # where the source lanes sit in regs[r]
                            entries = []
                            for k in range(HALF):
                                f = lanes_in[half + k]
                                y = Y[l + e[0] * e[1], l + f[0] * f[1]] if e and f else 0.0
                                if y != 0:
                                    entries.append((k + HALF * (j >= HALF), y))
                            entries.sort(key=lambda x, j=j: x[0] != j)
                            rows.append(entries)
                        if not any(rows):
                            continue
                        if swap and r not in swapped:
                            swapped[r] = E.let(E.shuffle(regs[r], SWAP), f"b{l}_")
                        v = swapped[r] if swap else regs[r]
                        for t in range(max(len(x) for x in rows)):
                            idx = [x[t][0] if t < len(x) else j for j, x in enumerate(rows)]
                            coef = [literal(x[t][1]) if t < len(x) else "T(0)" for x in rows]
                            terms.append(f"{lane_vector(coef)} * {E.shuffle(v, idx)}")
                            E.ops["vector"] += 1
                while (
                    len(terms) > 1
                ):  # a balanced sum: the stage's latency grows with log2 of the terms
                    terms = [f"({a} + {b})" for a, b in zip(terms[::2], terms[1::2])] + terms[
                        len(terms) // 2 * 2 :
                    ]
                out.append(E.let(terms[0], f"b{l}_"))
            return out

        regs = z_rotate(regs, "g")
        regs = y_rotate(regs, y90[l])
        regs = z_rotate(regs, "b")
        regs = y_rotate(regs, y90[l].T)
        regs = z_rotate(regs, "a")
        for r, lanes in enumerate(layout):
            for j, e in enumerate(lanes):
                if e:
                    located[base + e[0] * e[1]] = (regs[r], j)
    # Level by level, not band by band: the out-of-order window then holds independent bands' stages
    # (backends/schedule.py; faster at 6..8 bands: docs/generator-experiments.md).
    E.lines = by_level(E.lines)
    # Store: windows of W coefficients (the last one ends at nc), each lane picked from the vector
    # that holds it; a window spanning several vectors merges them pairwise. Lane 0 of the first
    # window (c_0, held by no vector) is rewritten after them.
    for s in sorted({min(s, nc - W) for s in range(0, nc, W)}):
        picks = [located[k] or located[1] for k in range(s, s + W)]
        value, have = None, {}  # have: window lane -> lane of value holding it
        for reg in dict.fromkeys(r for r, _ in picks):
            if value is None:
                value, have = reg, {k: j for k, (r, j) in enumerate(picks) if r == reg}
                continue
            idx = [
                have[k] if k in have else (W + j if r == reg else 0)
                for k, (r, j) in enumerate(picks)
            ]
            value = E.let(E.shuffle(value, idx, reg), "o")
            have = {k: k for k, (r, _) in enumerate(picks) if k in have or r == reg}
        value = E.shuffle(value, [have[k] for k in range(W)])
        E.lines.append(f"lanes_store(dst + {s}, {value});")
        E.ops["store"] += 1
    E.lines.append("dst[0] = s0;")
    return {"rotor": rotor_lines, "trig": len(trig), "channel": E.lines, "ops": E.ops, "lanes": W}
