"""The sh_rotate family: EXACT rotation of SH coefficients from a rotor (the default of cgaprt).

Band 1 is the rotor sandwich of specs/sh_rotate.cga: column j of the rotation matrix M is
R e_j ~R (quadratic in w, x, y, z), divided by |R|^2 so non-unit rotors work. For the function
rotation g(s) = f(M^T s) the band-1 coefficients transform as a vector, c1' = P M P^T c1, with P
the permutation to SH order (y, z, x).

Bands l >= 2 use the zyz factorisation computed from the rotor WITHOUT trigonometry
(docs/generator.md, strategy (c): the fewest operations for every band count, the fastest from
n = 4, float-accurate):
    A = w + i z,  B = y - i x,   e^{i alpha} = A B / |A B|,   e^{i gamma} = A conj(B) / |A B|,
    cos beta = (|A|^2 - |B|^2) / |R|^2,   sin beta = 2 |A| |B| / |R|^2,
    D_l = Z(alpha) X(-90) Z(beta) X(+90) Z(gamma)
where Z(t) rotates about z (cos/sin of m t by complex powers, no trig calls) and X(+-90) are
constant matrices, exact (Wigner's d at pi/2 in the real basis; quarter_turn_blocks). Near gimbal
lock (|A|^2 |B|^2 <= 1e-30 |R|^4; docs/generator.md, pitfall 3) a branch-free select uses
e^{i alpha} = (A^2 + B^2)/|R|^2 (A^2/|A|^2 or B^2/|B|^2, whichever of A, B is not ~0) and e^{i
gamma} = 1,
which is exact there because only alpha + gamma (beta = 0) or alpha - gamma (beta = pi) matter.
The single set, one channel, float, runs at 3 bands as 3x3 matrix products on columns (columns.py),
at 4 and 5 bands by re-evaluation at fixed points (points.py) and from 6 bands in lane vectors
(lanes.py), there with the same
factors written Z(alpha - 90) Y90^T Z(beta) Y90 Z(gamma + 90), Y90 the quarter turn about y.
Measured alternatives: docs/generator.md ("Exact rotation: three strategies measured").
CS phase: D_cs = C D C with C = diag((-1)^m) = D(Z), Z the half turn about z, so D_cs(R) = D(Z R Z):
the same kernel on the rotor (w, -x, -y, z) (checked bitwise against negating odd-m loads and
stores).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import sympy as sp

from ...backends import cpp, glsl
from ...exact import real
from ...ir import Artifact, count_ops
from ...simplify import simplify_outputs
from ...spec_eval import INPUT_COMPONENTS, Expanded, InputDecl
from ...spec_parser import Pos
from ..shaders import rotation_context, shader_files
from .band2 import band2_form, band2_outputs
from .columns import column_program
from .lanes import lane_program
from .points import point_program
from .rgb_lanes import rgb_lane_program

GIMBAL_EPS = sp.Float("1e-30")
# The float single set's RGB in lane vectors (rotation/rgb_lanes.py) only at 8 bands, where it beat
# the per-channel part on Rgb clearly (docs/generator-experiments.md, "RGB").
RGB_LANE_BANDS = (8,)
# The single set, one channel, float, in lane vectors (lanes.py) where it measured fastest;
# other band counts take the general scalar form.
LANE_BANDS = (6, 7, 8)

# The float single set, one channel, by re-evaluation at fixed points (points.py) at 4 and 5 bands,
# where it beat the zyz single set (docs/generator-experiments.md, "The points form, 4 and 5
# bands").
POINT_BANDS = (4, 5)


@dataclass
class RotationIR:
    """Straight-line rotation: `setup` depends on the rotor only; `body` runs once per channel
    on the coefficient symbols c0.. and produces `outputs` (one per coefficient)."""

    name: str
    bands: int
    doc: list
    rotor: list
    coeffs: list
    setup: list = field(default_factory=list)
    body: list = field(default_factory=list)
    outputs: list = field(default_factory=list)
    # The Condon-Shortley variant C D C as the rotor (w, -x, -y, z) (a rotation: C = D(half turn
    # about
    # z)); False where the map is diagonal and C D C = D (the paper's method).
    cs_flips_xy: bool = True
    # The single set in lane vectors (lanes.py), for the zyz kernels; None: scalar.
    lanes: dict | None = None
    # The single set, one channel, by re-evaluation at fixed points (points.py); None: not used.
    points: dict | None = None
    # The 3-band single set, one channel, as 3x3 matrix products in lane vectors (columns.py).
    columns: dict | None = None
    # The single set's RGB in lane vectors (rotation/rgb_lanes.py); None: the per-channel part on
    # Rgb.
    rgb_lanes: dict | None = None
    # _soa in fixed blocks of sets rather than one loop over n (docs/generator.md, pitfall 9).
    soa_blocks: bool = True
    # The rotor part as a rotor set up once runs it (single set, one rotor for many sets), where it
    # differs from `setup`: same exports, a shorter dependent chain for more operations. None:
    # `setup`.
    setup_once: list | None = None
    # The paper's single set: its exports (the scale factors) in lane vectors
    # (rotation/paper_lanes.py).
    scale_lanes: dict | None = None

    def exports(self) -> list:
        """Setup symbols the body uses (what a batched kernel keeps per rotor)."""
        used = set()
        for _, e in self.body:
            used |= e.free_symbols
        for e in self.outputs:
            used |= e.free_symbols
        return [s for s, _ in self.setup if s in used]

    def body_flops(self) -> int:
        return sum(count_ops(e) for _, e in self.body) + sum(count_ops(e) for e in self.outputs)

    def setup_flops(self) -> int:
        return sum(count_ops(e) for _, e in self.setup)

    def setup_once_flops(self) -> int | None:
        return None if self.setup_once is None else sum(count_ops(e) for _, e in self.setup_once)

    def flops(self) -> int:
        return self.setup_flops() + self.body_flops()

    def odd(self) -> list:
        return [i for i in range(self.bands * self.bands) if (i - _l(i) * (_l(i) + 1)) % 2]


def _l(i: int) -> int:
    return math.isqrt(i)


def _wigner_d_half_turn(l: int) -> sp.Matrix:
    """Wigner's small d^l_{m'm}(pi/2), exact (rows m' = -l..l, columns m): at beta = pi/2 each
    term's
    cos(beta/2)^a sin(beta/2)^b (a + b = 2l) is 2^-l, so an entry is a rational sum times
    sqrt((l+m')!(l-m')!(l+m)!(l-m)!) / 2^l."""
    f = sp.factorial
    d = sp.zeros(2 * l + 1)
    for mp in range(-l, l + 1):
        for m in range(-l, l + 1):
            total = sum(
                (
                    sp.Integer(-1) ** (k - m + mp)
                    / (f(l + m - k) * f(k) * f(l - mp - k) * f(k - m + mp))
                    for k in range(max(0, m - mp), min(l + m, l - mp) + 1)
                ),
                sp.Integer(0),
            )
            d[mp + l, m + l] = sp.sqrt(f(l + mp) * f(l - mp) * f(l + m) * f(l - m)) * total / 2**l
    return d


def _complex_to_real(l: int) -> sp.Matrix:
    """U with Y_real = U Y_complex for cgaprt's real SH (no Condon-Shortley phase): for m > 0
    Y_m = ((-1)^m Y^m + Y^-m)/sqrt 2, Y_-m = i (Y^-m - (-1)^m Y^m)/sqrt 2, Y_0 = Y^0."""
    U, r = sp.zeros(2 * l + 1), 1 / sp.sqrt(2)
    U[l, l] = 1
    for m in range(1, l + 1):
        U[l + m, l + m], U[l + m, l - m] = r * (-1) ** m, r
        U[l - m, l + m], U[l - m, l - m] = -sp.I * r * (-1) ** m, sp.I * r
    return U


def _z_quarter(l: int, sign: int) -> sp.Matrix:
    """The function rotation about z by sign * 90 degrees on band l (as _z_rotate), exact."""
    Z = sp.zeros(2 * l + 1)
    Z[l, l] = 1
    for m in range(1, l + 1):
        c, s = sp.cos(m * sign * sp.pi / 2), sp.sin(m * sign * sp.pi / 2)
        Z[l + m, l + m], Z[l + m, l - m], Z[l - m, l - m], Z[l - m, l + m] = c, -s, c, s
    return Z


_BLOCKS: dict = {}


def quarter_turn_blocks(bands: int, axis: str) -> list:
    """Per band l, the exact (2l+1)^2 block (a sympy Matrix of square roots of rationals) of the
    function rotation by +90 degrees about y (U d(pi/2) U^H in the real basis) or about x
    (Z(-90) Y90 Z(+90)). tests/generator/test_exact_constants.py checks them against quadrature of
    scipy's SH."""
    key = (bands, axis)
    if key not in _BLOCKS:
        blocks = []
        for l in range(bands):
            U = _complex_to_real(l)
            Y = (U * _wigner_d_half_turn(l) * U.H).applyfunc(sp.expand)
            block = (
                Y
                if axis == "y"
                else (_z_quarter(l, -1) * Y * _z_quarter(l, +1)).applyfunc(sp.expand)
            )
            if not all(e.is_real for e in block):
                raise AssertionError(f"quarter-turn block {axis}, l = {l} is not real")
            blocks.append(block)
        _BLOCKS[key] = blocks
    return _BLOCKS[key]


class _Builder:
    def __init__(self):
        self.setup, self.body, self.count = [], [], 0

    def s(self, name, expr):
        sym = sp.Symbol(name, real=True)
        self.setup.append((sym, expr))
        return sym

    def b(self, expr):
        if expr.is_Symbol or expr.is_number or (-expr).is_Symbol:  # no temporaries for +-v
            return expr
        sym = sp.Symbol(f"v{self.count}", real=True)
        self.count += 1
        self.body.append((sym, expr))
        return sym


def _angle_powers(B: _Builder, name: str, c1, s1, top: int):
    """cos(m t), sin(m t) for m = 1..top from (cos t, sin t) by complex multiplication, e^{imt} =
    e^{iat} e^{ibt} with a = m // 2, b = m - a: a chain of depth log2(top) instead of top - 1 for
    the
    same operations (the single set waits on this chain: docs/generator.md, "One set per call")."""
    cs = {1: (c1, s1)}
    for m in range(2, top + 1):
        (ca, sa), (cb, sb) = cs[m // 2], cs[m - m // 2]
        cs[m] = (B.s(f"{name}c{m}", ca * cb - sa * sb), B.s(f"{name}s{m}", sa * cb + ca * sb))
    return cs


def _z_rotate(B: _Builder, v: list, l: int, cs) -> list:
    """Function rotation about z on one band (index m + l): c'_m = c_m cos - c_-m sin (m > 0)."""
    out = list(v)
    for m in range(1, l + 1):
        c, s = cs[m]
        p, n = v[l + m], v[l - m]
        out[l + m] = B.b(p * c - n * s)
        out[l - m] = B.b(n * c + p * s)
    return out


def _matvec(B: _Builder, M: sp.Matrix, v: list) -> list:
    def term(c, x):
        return x if c == 1 else -x if c == -1 else real(c) * x

    return [
        B.b(sp.Add(*[term(M[i, j], v[j]) for j in range(len(v)) if M[i, j] != 0]))
        for i in range(len(v))
    ]


def with_fixed_names(expanded, names: dict):
    """`expanded` with each input's symbols renamed {spec name: generated name} (e.g. R_w, R_x,
    ...), so
    the generated code never depends on (or clashes with) the names a spec chose."""
    subs = {}
    inputs = []
    for d in expanded.inputs:
        if d.name in names:
            fixed = [sp.Symbol(f"{names[d.name]}_{c}", real=True) for c in INPUT_COMPONENTS[d.kind]]
            subs.update(zip(d.symbols, fixed))
            d = InputDecl(names[d.name], d.kind, fixed)
        inputs.append(d)
    outputs = {n: mv.map(lambda c: c.xreplace(subs)) for n, mv in expanded.outputs.items()}
    return Expanded(expanded.file, inputs, outputs, expanded.positions)


def check_outputs(expanded, names, what: str) -> None:
    """The family reads these outputs, each a Euclidean vector (a SpecError naming them
    otherwise)."""
    for name in names:
        mv = expanded.outputs.get(name)
        if mv is None or any(b not in (1, 2, 4) for b in mv.terms):
            found = ", ".join(f"?{n}" for n in expanded.outputs)
            pos = expanded.positions.get(name, Pos(expanded.file, 1, 1))
            raise pos.error(
                f"the {what} family expects the outputs {', '.join('?' + n for n in names)}, each "
                "a "
                f"Euclidean vector; "
                + (f"?{name} is not one" if mv is not None else f"found {found}")
            )


def band1_matrix(expanded) -> list:
    """M[r][c] as expressions of the rotor symbols (unnormalised): component r of R e_c ~R."""
    cols = simplify_outputs(expanded.outputs, [], light=True)
    M = [[sp.Integer(0)] * 3 for _ in range(3)]
    for c, name in enumerate(("col_x", "col_y", "col_z")):
        for r, blade in enumerate((1, 2, 4)):
            M[r][c] = cols[name].terms.get(blade, sp.Integer(0))
    return M


def cse_setup(setup: list) -> list:
    """Common subexpressions of the per-rotor setup (the rotor products w*w, w*x, ... that the
    sandwich entries and the zyz terms share), keeping every named setup symbol."""
    plain = [
        i for i, (_, e) in enumerate(setup) if not e.has(sp.Piecewise, sp.Max)
    ]  # selects stay as written
    temps, reduced = sp.cse(
        [setup[i][1] for i in plain], symbols=sp.numbered_symbols("k", real=True), order="none"
    )
    out = list(setup)
    for i, e in zip(plain, reduced):
        out[i] = (setup[i][0], e)
    return _topological(list(temps) + out)


def live_setup(setup: list, body: list, outputs: list) -> list:
    """The setup entries the body and outputs need, directly or through other entries (no unused
    temporaries in the generated code: engines build with -Wall -Wextra -Werror)."""
    need = set()
    for e in [e for _, e in body] + list(outputs):
        need |= e.free_symbols
    keep = []
    for sym, e in reversed(setup):
        if sym in need:
            keep.append((sym, e))
            need |= e.free_symbols
    return keep[::-1]


def _topological(items: list) -> list:
    """Order (symbol, expr) pairs so every symbol is defined before use (stable otherwise)."""
    defined = {s for s, _ in items}
    done, ordered, pending = set(), [], list(items)
    while pending:
        rest = []
        for sym, e in pending:
            if (e.free_symbols & defined) <= done:
                ordered.append((sym, e))
                done.add(sym)
            else:
                rest.append((sym, e))
        if len(rest) == len(pending):
            raise ValueError("cyclic setup dependencies")
        pending = rest
    return ordered


def rotation_ir(bands: int, expanded) -> RotationIR:
    """The cheaper (setup + one channel's body, in printed operations) of the two strategies for
    band 2: "zyz" like every higher band, or "quadratic" (band 2 as the quadratic form s^T S s,
    S' = M S M^T from the band-1 matrix). Only 3 bands pick "quadratic": without bands l >= 3 the
    zyz angles (a sqrt, selects, powers) need not be computed at all."""
    candidates = [_rotation_ir_with(bands, expanded, "zyz")]
    if bands == 3:
        candidates.append(_rotation_ir_with(bands, expanded, "quadratic"))
    return min(candidates, key=lambda ir: ir.flops())


def _band2_quadratic(B: _Builder, v: list, D1: list) -> list:
    """Band 2 rotated as g(s) = f(M^T s) = s^T (M S M^T) s (band2_form). D1 is the band-1 matrix in
    SH order (y, z, x); M is it in Cartesian order."""
    cart = (2, 0, 1)  # x, y, z -> SH band-1 index
    M = [[D1[cart[r]][cart[c]] for c in range(3)] for r in range(3)]
    S = band2_form(v, B.b)
    T = [
        [B.b(sp.Add(*[S[i][k] * M[j][k] for k in range(3)])) for j in range(3)] for i in range(3)
    ]  # S M^T

    def rotated(i, j):  # (M S M^T)_ij
        return B.b(sp.Add(*[M[i][k] * T[k][j] for k in range(3)]))

    xx, yy, xy, yz, xz = rotated(0, 0), rotated(1, 1), rotated(0, 1), rotated(1, 2), rotated(0, 2)
    return band2_outputs(xx, yy, xy, yz, xz, B.b)


def _rotation_ir_with(bands: int, expanded, band2: str) -> RotationIR:
    w, x, y, z = expanded.inputs[0].symbols
    coeffs = [sp.Symbol(f"c{i}", real=True) for i in range(bands * bands)]
    B = _Builder()
    lanes = rgb_lanes = None
    outputs = [coeffs[0]]
    if bands >= 2:
        n2 = B.s("n2", w * w + x * x + y * y + z * z)
        zyz = bands >= 4 or (bands == 3 and band2 == "zyz")
        if zyz:
            # 1/|R|^2 and 1/(|A||B|) from one sqrt and one division (they dominate the rotor part's
            # latency): with s = sqrt(ab2) and d = 1/(|R|^2 s), 1/|R|^2 = s d and 1/s = |R|^2 d.
            a2, b2 = B.s("a2", w * w + z * z), B.s("b2", x * x + y * y)
            prod = B.s("ab2", a2 * b2)
            eps = GIMBAL_EPS * n2 * n2
            root = B.s("sqrt_ab", sp.sqrt(sp.Max(prod, eps)))
            d = B.s("inv_n2_ab", 1 / (n2 * root))
            inv = B.s("inv_n2", root * d)
            rs = B.s("inv_ab", n2 * d)
        else:
            inv = B.s("inv_n2", 1 / n2)
        M = band1_matrix(expanded)
        perm = (1, 2, 0)  # SH band-1 order (y, z, x)
        D1 = [[B.s(f"d1_{i}{j}", M[perm[i]][perm[j]] * inv) for j in range(3)] for i in range(3)]
        c1 = coeffs[1:4]
        outputs += [B.b(sp.Add(*[D1[i][j] * c1[j] for j in range(3)])) for i in range(3)]
    if bands >= 3 and not zyz:
        outputs += _band2_quadratic(B, coeffs[4:9], D1)
    elif bands >= 3:
        locked = B.s("locked", sp.Piecewise((1, prod <= eps), (0, True)))
        cb, sb = (
            B.s("cb", (a2 - b2) * inv),
            B.s("sb", 2 * prod * rs * inv),
        )  # sin beta = 2|A||B|/|R|^2
        # fallback e^{i alpha} (e^{i gamma} = 1): (A^2 + B^2)/|R|^2. When locked, min(|A|^2, |B|^2)
        # <=
        # 1e-15 |R|^2, so this is A^2/|A|^2 (beta = 0) or B^2/|B|^2 (beta = pi) to that relative
        # error, the order of what setting gamma = 0 there costs anyway; no select on which one
        # dominates
        # (a data-dependent branch in the single set: half the random rotors mispredicted it).
        fa_re = B.s("fa_re", (w * w - z * z + y * y - x * x) * inv)
        fa_im = B.s("fa_im", (2 * w * z - 2 * x * y) * inv)
        ca = B.s(
            "ca", sp.Piecewise((fa_re, locked > sp.Rational(1, 2)), ((w * y + z * x) * rs, True))
        )
        sa = B.s(
            "sa", sp.Piecewise((fa_im, locked > sp.Rational(1, 2)), ((z * y - w * x) * rs, True))
        )
        cg = B.s("cg", sp.Piecewise((1, locked > sp.Rational(1, 2)), ((w * y - z * x) * rs, True)))
        sg = B.s("sg", sp.Piecewise((0, locked > sp.Rational(1, 2)), ((z * y + w * x) * rs, True)))
        alpha = _angle_powers(B, "a", ca, sa, bands - 1)
        beta = _angle_powers(B, "b", cb, sb, bands - 1)
        gamma = _angle_powers(B, "g", cg, sg, bands - 1)
        X = quarter_turn_blocks(bands, "x")
        if bands in LANE_BANDS:
            # float, one AVX register of 8 lanes (4 and 5 take the points form, faster there)
            lanes = lane_program(bands, quarter_turn_blocks(bands, "y"))
        if bands in RGB_LANE_BANDS:
            rgb_lanes = rgb_lane_program(bands, quarter_turn_blocks(bands, "y"))
        for l in range(2, bands):
            v = coeffs[l * l : (l + 1) * (l + 1)]
            v = _z_rotate(B, v, l, gamma)
            v = _matvec(B, X[l], v)
            v = _z_rotate(B, v, l, beta)
            v = _matvec(B, X[l].T, v)
            v = _z_rotate(B, v, l, alpha)
            outputs += v
    setup = live_setup(cse_setup(B.setup), B.body, outputs)
    setup_once = None
    if bands >= 2 and zyz:
        # 1/|R|^2, 1/max(ab2, eps) and the square root side by side: the latency of one square root
        # and a multiply instead of a square root, a division and two multiplies in a row. Two more
        # operations, so the batched shapes (throughput-bound) keep `setup`.
        pm = sp.Max(prod, eps)
        inv_pm = sp.Symbol("inv_pm", real=True)
        once = [e for e in B.setup if e[0].name != "inv_n2_ab"]
        once = [
            (sym, 1 / n2 if sym.name == "inv_n2" else root * inv_pm if sym.name == "inv_ab" else e)
            for sym, e in once
        ]
        setup_once = live_setup(cse_setup(_topological([(inv_pm, 1 / pm)] + once)), B.body, outputs)
    doc = [
        f"Exact rotation of {bands} band(s) ({bands * bands} coefficients) by the rotor q = (w, x, "
        "y, z):",
        "rotates the function, g(s) = f(R^-1 s). q need not be unit (normalised by |q|^2).",
    ]
    if bands >= 3:
        doc.append(
            "Band 1: the rotor sandwich; bands l >= 2: "
            + (
                "band 2 as the quadratic form M S M^T."
                if not zyz
                else "zyz factorisation from the rotor."
            )
        )
    # Blocks from 4 bands; up to 3 the body is small enough that the loop's remainder copies cost
    # little compile time, and blocks ran 9 % slower in double RGB (docs/generator.md, pitfall 9).
    return RotationIR(
        f"sh_rotate_{bands}",
        bands,
        doc,
        [w, x, y, z],
        coeffs,
        setup,
        B.body,
        outputs,
        lanes=lanes,
        rgb_lanes=rgb_lanes,
        soa_blocks=bands >= 4,
        setup_once=setup_once,
        points=_points(bands, expanded) if bands in POINT_BANDS else None,
        columns=_columns(expanded) if bands == 3 and band2 == "quadratic" else None,
    )


def _points(bands: int, expanded) -> dict:
    """The point form (points.py) with the spec's band-1 matrix, unnormalised."""
    w, x, y, z = expanded.inputs[0].symbols
    M = band1_matrix(expanded)
    return point_program(
        bands,
        [cpp.PRINTER(c) for c in (w, x, y, z)],
        {cpp.PRINTER(x), cpp.PRINTER(y)},
        [[cpp.PRINTER(M[r][c]) for c in range(3)] for r in range(3)],
        cpp.PRINTER(w * w + x * x + y * y + z * z),
    )


def _columns(expanded) -> dict:
    """The column form (columns.py) with the spec's band-1 matrix, unnormalised."""
    w, x, y, z = expanded.inputs[0].symbols
    return column_program([w, x, y, z], {x, y}, band1_matrix(expanded))


MAX_STAGED_CHANNELS = 4  # batched shapes stage RGB(A) sets whole; more channels go set by set


def contexts(irs) -> tuple[list, list]:
    """Template contexts of a list of RotationIR for the C++ and GLSL backends."""

    def ctx(ir, printer):
        used = set().union(*[e.free_symbols for _, e in ir.setup])
        return {
            "name": ir.name,
            "bands": ir.bands,
            "nc": ir.bands * ir.bands,
            "doc": ir.doc,
            "rotor_params": [f"T {s.name}" if s in used else "T" for s in ir.rotor],
            "rotor_unpack": [(s.name, f"q[{i}]") for i, s in enumerate(ir.rotor) if s in used],
            "setup": [(s.name, printer(e)) for s, e in ir.setup],
            "exports": [s.name for s in ir.exports()],
            "body": [(s.name, printer(e)) for s, e in ir.body],
            "outputs": [printer(e) for e in ir.outputs],
            "odd": ir.odd(),
            "setup_flops": ir.setup_flops(),
            "body_flops": ir.body_flops(),
            "cs_flips_xy": ir.cs_flips_xy and bool(ir.exports()),  # band 1 alone is the identity
            "lanes": ir.lanes,
            "soa_blocks": ir.soa_blocks,
            "setup_once": None
            if ir.setup_once is None
            else [(s.name, printer(e)) for s, e in ir.setup_once],
            "setup_once_flops": ir.setup_once_flops(),
            "scale_lanes": ir.scale_lanes,
            "points": ir.points,
            "columns": ir.columns,
            "rgb_lanes": ir.rgb_lanes,
        }

    return [ctx(ir, cpp.PRINTER) for ir in irs], [ctx(ir, glsl.PRINTER) for ir in irs]


def rotation_files(stem: str, irs, purpose: str, max_bands: int, api: str) -> list:
    """Per band count one C++ header with every shape (stem + N), the dispatching umbrella header,
    the GLSL snippet, the GLSL as a C++ string, and the WGSL and HLSL snippets (shaders.py)."""
    cpp_k, glsl_k = contexts(irs)
    glsl_ctx = {
        "purpose": purpose,
        "guard": f"CGAPRT_{stem.upper()}_GLSL",
        "kernels": glsl_k,
        "api": api,
    }
    bands = [
        Artifact(
            f"cpp/cgaprt/kernels/{stem}{k['bands']}.hpp",
            "cpp_sh_rotate_band.hpp.j2",
            {
                "purpose": purpose,
                "k": k,
                "batch_lanes": cpp.BATCH_LANES,
                "max_staged_channels": MAX_STAGED_CHANNELS,
            },
        )
        for k in cpp_k
    ]
    shaders = shader_files(
        stem,
        "sh_rotate",
        lambda b: {
            "purpose": purpose,
            "guard": f"CGAPRT_{stem.upper()}_{b.EXT.upper()}",
            "kernels": [rotation_context(ir, b.PRINTER) for ir in irs],
            "api": api,
        },
    )
    bands += shaders  # the WGSL and HLSL files
    return bands + [
        Artifact(
            f"cpp/cgaprt/kernels/{stem}.hpp",
            "cpp_sh_rotate.hpp.j2",
            {"purpose": purpose, "kernels": cpp_k, "max_bands": max_bands, "api": api},
            umbrella=True,
        ),
        Artifact(f"glsl/{stem}.glsl", "glsl_sh_rotate.glsl.j2", glsl_ctx),
        Artifact(
            f"cpp/cgaprt/glsl/{stem}_glsl.hpp",
            "glsl_raw_string.hpp.j2",
            {
                "glsl_file": f"{stem}.glsl",
                "variable": stem,
                "glsl_template": "glsl_sh_rotate.glsl.j2",
                "glsl_context": glsl_ctx,
            },
            umbrella=True,
        ),
    ]


def build(expanded, stem: str, options):
    if [d.kind for d in expanded.inputs] != ["rotor"]:
        raise Pos(expanded.file, 1, 1).error("expected exactly one input, a rotor")
    check_outputs(expanded, ("col_x", "col_y", "col_z"), "sh_rotate")
    expanded = with_fixed_names(expanded, {expanded.inputs[0].name: "R"})
    irs = [rotation_ir(n, expanded) for n in range(1, options.max_bands + 1)]
    purpose = (
        "Exact SH rotation from a rotor"
        " (specs/sh_rotate.cga, generator/families/rotation/exact.py)."
    )
    return rotation_files(stem, irs, purpose, options.max_bands, "sh_rotate"), irs
