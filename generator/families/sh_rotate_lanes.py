"""The single-set exact rotation in lane vectors: SIMD within ONE coefficient set (C++ only).

The batched shapes vectorise across sets; one set alone was scalar straight-line code. Here each
band l >= 2 of the zyz factorisation (sh_rotate.py) lives in vectors of W lanes indexed by |m|
(sh_rotate.py uses it for float, W = 8, one AVX register), so that the z-rotations are element-wise:
  folded (l < W/2): one vector, lanes 0..W/2-1 hold m = 0, 1, .. and the upper half m = -0, -1, ..;
      Z(t): v' = v * [cos m t | cos m t] + halfswap(v) * [-sin m t | sin m t]
  paired: vectors P_i hold m = iW .. iW+W-1 and N_i hold -m for the same m;
      Z(t): P' = P cos - N sin, N' = N cos + P sin (no shuffle).
The cos/sin(m t) vectors (lane = m) are shared by every band and built in vector form from
(cos t, sin t) by complex squaring. The constant X(+-90) blocks are sparse (at most 4 nonzeros a
row for l <= 7): each is applied in ELL form, per (output vector, source vector) pair one lane
shuffle and one multiply-add per nonzero of the row with the most. Unused lanes hold values of the
band itself, so no coefficient of another band reaches an output. Loads are windows of W
consecutive coefficients, one shuffle each; stores are windows of W consecutive outputs merged from
the vectors that hold them, written after every load (in may equal out). One channel only (the
measurements that decided it: docs/generator.md, "One set per call"). The counts per set are
printed in the generated header.
"""
from __future__ import annotations

from ..backends.cpp import float_literal as literal, lane_vector, splat


def _trig_name(angle: str, kind: str) -> str:
    """The setup export of cos/sin t (sh_rotate.py: ca, sa, cb, sb, cg, sg)."""
    return f"{kind}{angle}"


def _layout(l: int, W: int) -> list:
    """Per vector of band l, per lane, the m held (None: an unused lane)."""
    half = W // 2
    if l < half:
        return [[j if j <= l else None for j in range(half)] + [-j if 1 <= j <= l else None for j in range(half)]]
    regs = []
    for i in range((l + W) // W):
        ms = range(i * W, (i + 1) * W)
        regs += [[m if m <= l else None for m in ms], [-m if 1 <= m <= l else None for m in ms]]
    return regs


class _Emitter:
    def __init__(self, W: int):
        self.W, self.lines, self.count = W, [], 0
        self.ops = {"vector": 0, "shuffle": 0, "load": 0, "store": 0, "scalar": 0}

    def let(self, expr, stem="v"):
        self.count += 1
        name = f"{stem}{self.count}"
        self.lines.append(f"const V {name} = {expr};")
        return name

    def shuffle(self, a, idx, b=None):
        """a (or a and b, lanes W.. of b) shuffled by idx; no shuffle for the identity."""
        if b is None and idx == list(range(self.W)):
            return a
        self.ops["shuffle"] += 1
        return f"__builtin_shufflevector({a}, {b or a}, {', '.join(map(str, idx))})"


def lane_program(bands: int, x90: list, W: int) -> dict:
    """C++ statements of the lane-vector single set for one scalar type: `rotor` fills the cos/sin
    vectors t[0..trig) from the setup's cos/sin of alpha, beta, gamma (ca, sa, cb, sb, cg, sg);
    `channel` rotates one channel, src -> dst (both contiguous, nc values; every read comes before
    any write, so they may be the same) given t and the band-1 matrix d1[9]; `ops` counts the
    operations per set."""
    if bands < 4:
        raise ValueError("the lane program is for the zyz kernels (4 bands and more)")
    half = W // 2
    nc = bands * bands
    top = bands - 1  # the largest m
    E = _Emitter(W)
    trig = {}

    def let_trig(key, expr):
        trig[key] = f"t[{len(trig)}]"
        E.lines.append(f"{trig[key]} = {expr};")

    def select(c_true, c_false, mask):
        """Lane j: c_true where mask[j], else c_false (scalars or T literals), as a vector."""
        if all(mask):
            return splat(c_true)
        if not any(mask):
            return splat(c_false) if c_false != "T(0)" else "V{}"
        E.ops["shuffle"] += 1
        lo = splat(c_false) if c_false != "T(0)" else "V{}"
        return f"__builtin_shufflevector({lo}, {splat(c_true)}, {', '.join(str(j + W * bool(k)) for j, k in enumerate(mask))})"

    chunks = (top + W) // W
    for angle in "abg":
        c1, s1 = _trig_name(angle, "c"), _trig_name(angle, "s")
        powers = {1: (c1, s1)}
        bit = 2
        while bit <= top:  # e^{i 2^b t} by complex squaring
            c, s = powers[bit // 2]
            powers[bit] = (f"{angle}c{bit}", f"{angle}s{bit}")
            E.lines.append(f"const T {angle}c{bit} = {c} * {c} - {s} * {s}, {angle}s{bit} = T(2) * {c} * {s};")
            E.ops["scalar"] += 4
            bit *= 2
        for i in range(chunks):  # lanes m = iW..iW+W-1: lanes with m odd first, then a factor per bit
            ms = list(range(i * W, (i + 1) * W))
            cv, sv = f"{angle}c_{i}", f"{angle}s_{i}"
            E.lines.append(f"V {cv} = {select(c1, 'T(1)', [m & 1 for m in ms])}, {sv} = {select(s1, 'T(0)', [m & 1 for m in ms])};")
            bit = 2
            while bit <= top:
                mask = [bool(m & bit) for m in ms]
                if any(mask):
                    c, s = powers[bit]
                    x, y = f"{angle}x{bit}_{i}", f"{angle}y{bit}_{i}"
                    E.lines.append(f"const V {x} = {select(c, 'T(1)', mask)}, {y} = {select(s, 'T(0)', mask)};")
                    E.lines.append(f"const V {angle}n{bit}_{i} = {cv} * {x} - {sv} * {y};")
                    E.lines.append(f"{sv} = {sv} * {x} + {cv} * {y};")
                    E.lines.append(f"{cv} = {angle}n{bit}_{i};")
                    E.ops["vector"] += 4
                bit *= 2
            let_trig(f"{angle}c{i}", cv)
            let_trig(f"{angle}s{i}", sv)
        # folded form for l < W/2: [cos | cos], [-sin | sin]
        if bands - 1 >= 2 and 2 < half:
            let_trig(angle + "cf", E.shuffle(trig[angle + "c0"], list(range(half)) * 2))
            let_trig(angle + "sf", E.shuffle(f"-{trig[angle + 's0']}", list(range(half)) + list(range(W, W + half)),
                                             trig[angle + "s0"]))
            E.ops["vector"] += 1
    rotor_lines, E.lines = E.lines, []
    # Bands 0 and 1 (the 3x3 sandwich) scalar; every read before any write (in may equal out).
    E.lines.append("const T s0 = src[0], s1 = src[1], s2 = src[2], s3 = src[3];")
    tail = ["dst[0] = s0;"] + [f"dst[{1 + i}] = " + " + ".join(f"d1[{3 * i + j}] * s{1 + j}" for j in range(3)) + ";"
                               for i in range(3)]
    E.ops["scalar"] += 15
    located = {}  # coefficient index -> (vector, lane) of the rotated value
    for l in range(2, bands):
        layout = _layout(l, W)
        folded = len(layout) == 1
        base = l * l + l  # coefficient index of m = 0
        regs = []
        for lanes in layout:  # load: one window of W coefficients, one shuffle
            first = next(m for m in lanes if m is not None)
            ks = [base + (m if m is not None else first) for m in lanes]
            s = min(min(ks), nc - W)
            E.count += 1
            w = f"w{E.count}"
            E.lines.append(f"V {w};")
            E.lines.append(f"lanes_load({w}, src + {s});")
            E.ops["load"] += 1
            regs.append(E.let(E.shuffle(w, [k - s for k in ks]), f"b{l}_"))
        where = {m: (r, j) for r, lanes in enumerate(layout) for j, m in enumerate(lanes) if m is not None}

        def z_rotate(regs, angle):
            if folded:
                swap = list(range(half, W)) + list(range(half))
                E.ops["vector"] += 2
                return [E.let(f"{regs[0]} * {trig[angle + 'cf']} + {E.shuffle(regs[0], swap)} * {trig[angle + 'sf']}", f"b{l}_")]
            out = []
            for i in range(0, len(regs), 2):
                p, n = regs[i], regs[i + 1]
                c, s = trig[f"{angle}c{i // 2}"], trig[f"{angle}s{i // 2}"]
                out += [E.let(f"{p} * {c} - {n} * {s}", f"b{l}_"), E.let(f"{n} * {c} + {p} * {s}", f"b{l}_")]
                E.ops["vector"] += 4
            return out

        def matvec(regs, M):
            out = []
            for lanes in layout:
                terms = []
                for rs in range(len(layout)):
                    rows = []  # per output lane: [(source lane, coefficient)], own lane first
                    for j, m in enumerate(lanes):
                        entries = []
                        if m is not None:
                            for mc, (r, jc) in where.items():
                                if r == rs and M[m + l, mc + l] != 0:
                                    entries.append((jc, float(M[m + l, mc + l])))
                        entries.sort(key=lambda e, j=j: e[0] != j)
                        rows.append(entries)
                    for t in range(max(len(e) for e in rows)):
                        idx = [e[t][0] if t < len(e) else j for j, e in enumerate(rows)]
                        coef = [literal(e[t][1]) if t < len(e) else "T(0)" for e in rows]
                        terms.append(f"{lane_vector(coef)} * {E.shuffle(regs[rs], idx)}")
                        E.ops["vector"] += 1
                out.append(E.let(" + ".join(terms), f"b{l}_"))
            return out

        regs = z_rotate(regs, "g")
        regs = matvec(regs, x90[l])
        regs = z_rotate(regs, "b")
        regs = matvec(regs, x90[l].T)
        regs = z_rotate(regs, "a")
        for m, (r, j) in where.items():
            located[base + m] = (regs[r], j)
    # Store: windows of W coefficients from 4 on (the last one ends at nc), each lane picked from
    # the vector that holds it; a window spanning several vectors merges them pairwise.
    for s in sorted({min(s, nc - W) for s in range(4, nc, W)}):
        picks = [located[k] for k in range(s, s + W)]
        value, have = None, {}  # have: window lane -> lane of value holding it
        for reg in dict.fromkeys(r for r, _ in picks):
            if value is None:
                value, have = reg, {k: j for k, (r, j) in enumerate(picks) if r == reg}
                continue
            idx = [have[k] if k in have else (W + j if r == reg else 0) for k, (r, j) in enumerate(picks)]
            value = E.let(E.shuffle(value, idx, reg), "o")
            have = {k: k for k, (r, _) in enumerate(picks) if k in have or r == reg}
        value = E.shuffle(value, [have[k] for k in range(W)])
        E.lines.append(f"lanes_store(dst + {s}, {value});")
        E.ops["store"] += 1
    E.lines += tail
    return {"rotor": rotor_lines, "trig": len(trig), "channel": E.lines, "ops": E.ops, "lanes": W}
