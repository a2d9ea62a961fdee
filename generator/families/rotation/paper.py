"""The sh_rotate_paper family: the paper's method (Section 3.3, equations 26-28), faithfully.

It is NOT a rotation (README: the paper, checked): L'_i = d_i L_i with d_i = Y_i(R p_i) / Y_i(p_i),
where p_i is
the direction of basis function i's largest positive lobe. Per coefficient: the line through the
origin and p_i is rotated by the rotor (specs/sh_rotate_paper.cga gives its direction, quadratic
in the rotor), intersected with the basis function's CGA-SH entity — for band 1 the distance is the
coordinate (specs/sh_eval.cga), for l >= 2 the SH polynomial of those band-1 values — and the
coefficient is scaled by the ratio. The ratio does not depend on the sign convention.

Lobe directions p_i (the README's 'The paper, checked' lists them for l <= 2; the same rule is used
for every l):
azimuth 0 for m > 0 and pi/(2|m|) for m < 0 (where cos(m phi) or sin(|m| phi) is 1), +z for m = 0,
and the polar angle of the largest positive value of Y_l^m along that meridian, the one nearest
+z when two are equal. This reproduces the paper's choices for l <= 2 exactly.
"""

from __future__ import annotations

import math

import sympy as sp

from ...backends import cpp
from ...exact import DIGITS, real
from ...simplify import simplify_outputs
from ...spec_parser import Pos
from ..sh_eval.family import needed_temps, sh_kernel
from ..sh_eval.lanes import factor_polynomials
from .exact import RotationIR, _Builder, check_outputs, live_setup, rotation_files, with_fixed_names
from .paper_lanes import lane_program

# The single set's scale factors in lane vectors (rotation/paper_lanes.py), float, from 4 bands,
# where they beat the scalar rotor part; at 3 bands they did not (docs/generator-experiments.md,
# "The paper's single set in lane vectors").
LANE_BANDS = range(4, 9)


def _lobe(l: int, m: int) -> tuple:
    """(p_i as three DIGITS-digit Floats, Y_i(p_i)) for i = l(l+1) + m, m != 0. Along the chosen
    meridian Y_l^m = F_l^|m|(z) sin^|m| theta, so the polar angle maximises g(z) = F(z) (1 -
    z^2)^(|m|/2):
    an end point (g = 0) or a real root of F'(z)(1 - z^2) - |m| z F(z), an integer polynomial up to
    F's constant factor, isolated exactly by sympy and evaluated to DIGITS digits."""
    a = abs(m)
    F = factor_polynomials(l + 1)[(l, a)]
    z = sp.Symbol("z", real=True)
    f = sp.Add(*[c * z**e for e, c in F.items()])
    h = sp.Poly(
        sp.expand((sp.diff(f, z) * (1 - z * z) - a * z * f) / F[max(F)]), z
    )  # monic: rational
    work = DIGITS + 10
    candidates = []
    for root in h.real_roots():
        z0 = sp.Float(root.evalf(work), work)
        if -1 < z0 < 1:
            candidates.append((sp.N(f.subs(z, z0) * sp.sqrt(1 - z0 * z0) ** a, work), z0))
    best = max(v for v, _ in candidates)
    # ties (the two lobes of an even F): the one nearest +z
    value, z0 = max(
        (c for c in candidates if abs(c[0] - best) <= sp.Float(10) ** -(DIGITS - 5) * abs(best)),
        key=lambda c: c[1],
    )
    phi = 0 if m > 0 else sp.pi / (2 * a)
    sin_t = sp.sqrt(1 - z0 * z0)
    return tuple(real(c) for c in (sin_t * sp.cos(phi), sin_t * sp.sin(phi), z0)), real(value)


def lobe_directions(bands: int) -> tuple:
    """(bands^2 unit lobe directions p_i, as DIGITS-digit Floats (see the module docstring); the
    values
    Y_i(p_i)); computed once per band."""
    directions, values = [], []
    for l in range(bands):
        for m in range(-l, l + 1):
            if m == 0:  # Y00 (any direction) and every m = 0: +z, where F_l^0(1) = sqrt((2l+1)/4pi)
                p, v = (
                    (sp.Integer(0), sp.Integer(0), sp.Integer(1)),
                    sp.sqrt(sp.Rational(2 * l + 1, 4) / sp.pi),
                )
            else:
                if (l, m) not in _LOBES:
                    _LOBES[(l, m)] = _lobe(l, m)
                p, v = _LOBES[(l, m)]
            directions.append(p)
            values.append(v)
    return directions, values


_LOBES: dict = {}


def paper_ir(bands: int, expanded) -> RotationIR:
    R = next(d for d in expanded.inputs if d.kind == "rotor").symbols
    p = next(d for d in expanded.inputs if d.kind == "unit vector").symbols
    direction = simplify_outputs(expanded.outputs, [], light=True)["dir"]
    r_of_p = [direction.terms.get(b, sp.Integer(0)) for b in (1, 2, 4)]
    w, x, y, z = R
    coeffs = [sp.Symbol(f"c{i}", real=True) for i in range(bands * bands)]
    B = _Builder()
    outputs = [coeffs[0]]
    if bands >= 2:
        inv = B.s("inv_n2", 1 / (w * w + x * x + y * y + z * z))
        # The rotated line's direction is linear in p: dir = M p. Build M once (the same rotor
        # sandwich as the exact kernel's band 1), then each rotated lobe is M p_i.
        M = [
            [B.s(f"m{r}{c}", sp.expand(sp.diff(r_of_p[r], p[c])) * inv) for c in range(3)]
            for r in range(3)
        ]
        P, values_at_p = lobe_directions(bands)
        for i in range(1, bands * bands):
            l = math.isqrt(i)
            pi = dict(zip(p, P[i]))
            # The rotated lobe direction, then Y_i there by the SH recurrence (only what Y_i needs).
            r = [
                B.s(f"r{i}_{'xyz'[a]}", sp.Add(*[M[a][c] * pi[p[c]] for c in range(3)]))
                for a in range(3)
            ]
            k = sh_kernel(l + 1, *r, [], prefix=f"y{i}_")
            B.setup += needed_temps(k, i)
            ratio = B.s(f"d{i}", k.outputs[i][1] * real(1 / values_at_p[i]))
            outputs.append(B.b(ratio * coeffs[i]))
    lanes = None
    if bands in LANE_BANDS:
        defined = dict(B.setup)
        prelude = [(inv, defined[inv])] + [
            (M[r][c], defined[M[r][c]]) for r in range(3) for c in range(3)
        ]
        lanes = lane_program(
            bands, P, values_at_p, [[M[r][c].name for c in range(3)] for r in range(3)]
        )
        lanes["prelude"] = [(sym.name, cpp.PRINTER(e)) for sym, e in prelude]
    doc = [
        f"The paper's method for {bands} band(s): c'_i = d_i c_i, d_i = Y_i(R p_i) / Y_i(p_i).",
        "NOT a rotation (README: the paper, checked); shipped to reproduce the paper's Table 2 and "
        "to measure against exact.",
    ]
    setup = live_setup(B.setup, B.body, outputs)
    return RotationIR(
        f"sh_rotate_paper_{bands}",
        bands,
        doc,
        list(R),
        coeffs,
        setup,
        B.body,
        outputs,
        cs_flips_xy=False,
        soa_blocks=False,
        scale_lanes=lanes,
    )


def build(expanded, stem: str, options):
    kinds = sorted(d.kind for d in expanded.inputs)
    if kinds != ["rotor", "unit vector"]:
        raise Pos(expanded.file, 1, 1).error("expected two inputs, a rotor and a unit vector")
    check_outputs(expanded, ("dir",), "sh_rotate_paper")
    expanded = with_fixed_names(
        expanded, {d.name: "R" if d.kind == "rotor" else "p" for d in expanded.inputs}
    )
    p = next(d for d in expanded.inputs if d.kind == "unit vector").symbols
    for e in expanded.outputs["dir"].terms.values():
        slopes = [sp.diff(e, c) for c in p]
        if sp.expand(e - sum(s * c for s, c in zip(slopes, p))) != 0 or any(
            s.free_symbols & set(p) for s in slopes
        ):
            raise expanded.positions["dir"].error(
                "the sh_rotate_paper family expects ?dir linear in the unit vector "
                "(the rotated line's direction M p)"
            )
    irs = [paper_ir(n, expanded) for n in range(1, options.max_bands + 1)]
    purpose = (
        "The paper's per-coefficient scaling 'rotation' (specs/sh_rotate_paper.cga)"
        " — not a rotation."
    )
    return rotation_files(stem, irs, purpose, options.max_bands, "sh_rotate_paper"), irs
