"""The sh_eval family: real SH of any band count, derived from the CGA band-1 values.

specs/sh_eval.cga gives Y_1^{-1,0,1} through the paper's sphere-line construction; after
simplification each is sqrt(3/4pi) times a coordinate of s (checked here, or generation fails).
Every higher band is a polynomial in those coordinates (README: the paper, checked), generated here
from the
associated-Legendre recurrences rather than typed from the paper's Table 1 (which has typos):

    Y_l^m  = N_l^|m| Q_l^|m|(z) * C_m(x, y)  (m > 0),   * S_|m|(x, y)  (m < 0),   m = 0: no factor
    C_m + i S_m = (x + i y)^m            C_m = x C_{m-1} - y S_{m-1},  S_m = x S_{m-1} + y C_{m-1}
    Q_m^m = (2m-1)!!,  Q_{m+1}^m = (2m+1) z Q_m^m,
    Q_l^m = ((2l-1) z Q_{l-1}^m - (l+m-1) Q_{l-2}^m) / (l-m)       (|s| = 1 used to drop r^2)
    N_l^m = sqrt((2 - delta_m0) (2l+1)/(4pi) (l-m)!/(l+m)!)
with the normalisation folded into the recurrence (F_l^m = N_l^m Q_l^m) so each coefficient costs
about four operations (docs/generator.md, "Higher SH bands": the recurrence beats expanded
polynomials + CSE in
flops and float accuracy). Convention: orthonormal, index l(l+1)+m, z-up, no Condon-Shortley phase;
the CS variants negate odd m at the store.
"""

from __future__ import annotations

import sympy as sp

from ...backends import cpp, glsl
from ...ir import Artifact, IRInput, IRKernel
from ...spec_parser import Pos
from ..plain import kernel_files, plain_kernel
from ..shaders import shader_files
from .direct import DIRECT_BANDS, statement_order
from .lanes import lane_program
from .legendre import legendre_factor


def band1_coordinates(expanded):
    """The band-1 kernel and (x, y, z) as the coordinates its outputs reduce to (or a SpecError)."""
    kernel = plain_kernel(
        expanded,
        "sh_band1",
        [
            "Band-1 CGA-SH values (the paper's Section 3.1, specs/sh_eval.cga): y1m1, y10, y11 =",
            "Y_1^-1, Y_1^0, Y_1^1 at the unit direction s; no Condon-Shortley phase; z-up.",
        ],
    )
    if len(expanded.inputs) != 1 or expanded.inputs[0].kind != "unit vector":
        raise Pos(expanded.file, 1, 1).error(
            "expected exactly one input, a unit vector (the direction)"
        )
    sx, sy, sz = expanded.inputs[0].symbols
    k = sp.sqrt(sp.Rational(3, 4) / sp.pi)
    values = dict(kernel.outputs)
    subs = dict(kernel.temps)
    coords = []
    for name, expected in (("y11", sx), ("y1m1", sy), ("y10", sz)):
        if name not in values:
            raise Pos(expanded.file, 1, 1).error(f"expected an output '?{name}'")
        v = sp.simplify(values[name].subs(subs) / k)
        if sp.simplify(v - expected) != 0:
            raise Pos(expanded.file, 1, 1).error(
                f"output {name} must reduce to sqrt(3/4pi) * {expected}, got sqrt(3/4pi) * ({v})"
            )
        coords.append(v)
    return kernel, coords


# One direction in lane vectors (sh_eval/lanes.py), float, at the band counts where it was faster
# than the scalar recurrence (docs/generator.md, "One direction per call").
LANE_BANDS = (3, 4, 5, 6, 7, 8)


def sh_kernel(bands: int, x, y, z, inputs, prefix: str = "") -> IRKernel:
    temps, outputs = [], [None] * (bands * bands)

    def temp(name, expr):
        s = sp.Symbol(prefix + name)
        temps.append((s, expr))
        return s

    C, S = {0: sp.Integer(1)}, {0: sp.Integer(0)}
    if bands > 1:
        C[1], S[1] = x, y
    for m in range(2, bands):
        C[m] = temp(f"c{m}", C[m - 1] * x - S[m - 1] * y)
        S[m] = temp(f"s{m}", S[m - 1] * x + C[m - 1] * y)
    for m in range(bands):
        F = {}  # F[l] = N_l^m Q_l^m(z), a symbol or an exact number
        for l in range(m, bands):
            val = legendre_factor(l, m, z, F)
            F[l] = val if val.is_number else temp(f"p{l}_{m}", val)
        for l in range(m, bands):
            if m == 0:
                outputs[l * (l + 1)] = F[l]
            else:
                outputs[l * (l + 1) + m] = F[l] * C[m]
                outputs[l * (l + 1) - m] = F[l] * S[m]
    doc = [
        f"Real orthonormal SH of {bands} band(s) at the unit direction (x, y, z): out[l(l+1)+m], "
        f"{bands * bands} values.",
        "z-up; no Condon-Shortley phase (cs=true: odd m negated).",
    ]
    return IRKernel(
        f"sh_eval_{bands}", doc, inputs, temps, [(f"y{i}", e) for i, e in enumerate(outputs)]
    )


def build(expanded, stem: str, options):
    band1, (x, y, z) = band1_coordinates(expanded)
    files = kernel_files(
        "sh_band1", [band1], "The paper's band-1 CGA-SH values (specs/sh_eval.cga)."
    )
    # The higher bands take the direction as plain x, y, z: band 1 reduced to exactly these.
    sx, sy, sz = sp.symbols("x y z", real=True)
    inputs = [IRInput("dir", "unit vector", [sx, sy, sz])]
    kernels = [sh_kernel(n, sx, sy, sz, inputs) for n in range(1, options.max_bands + 1)]
    odd = [
        [i for i in range(n * n) if (i - (int(i**0.5)) * (int(i**0.5) + 1)) % 2]
        for n in range(1, options.max_bands + 1)
    ]
    purpose = "Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval/family.py)."
    cpp_kernels = [
        dict(
            cpp.kernel_context(k),
            bands=n,
            odd=odd[n - 1],
            lanes=lane_program(n) if n in LANE_BANDS else None,
            order=statement_order(k),
            direct=n in DIRECT_BANDS,
        )
        for n, k in enumerate(kernels, start=1)
    ]
    glsl_kernels = [
        dict(glsl.kernel_context(k), bands=n, odd=odd[n - 1])
        for n, k in enumerate(kernels, start=1)
    ]
    glsl_ctx = {
        "purpose": "Real spherical harmonics (specs/sh_eval.cga).",
        "guard": "CGAPRT_SH_EVAL_GLSL",
        "kernels": glsl_kernels,
    }
    files += [
        Artifact(
            f"cpp/cgaprt/kernels/sh_eval{k['bands']}.hpp",
            "cpp_sh_eval_band.hpp.j2",
            {"purpose": purpose, "k": k, "batch_lanes": cpp.BATCH_LANES},
        )
        for k in cpp_kernels
    ]
    files += [
        Artifact(
            "cpp/cgaprt/kernels/sh_eval.hpp",
            "cpp_sh_eval.hpp.j2",
            {"purpose": purpose, "max_bands": options.max_bands, "kernels": cpp_kernels},
            umbrella=True,
        ),
        Artifact("glsl/sh_eval.glsl", "glsl_sh_eval.glsl.j2", glsl_ctx),
        Artifact(
            "cpp/cgaprt/glsl/sh_eval_glsl.hpp",
            "glsl_raw_string.hpp.j2",
            {
                "glsl_file": "sh_eval.glsl",
                "variable": "sh_eval",
                "glsl_template": "glsl_sh_eval.glsl.j2",
                "glsl_context": glsl_ctx,
            },
            umbrella=True,
        ),
    ]
    files += shader_files(
        "sh_eval",
        "sh_eval",
        lambda b: {
            "purpose": glsl_ctx["purpose"],
            "guard": f"CGAPRT_SH_EVAL_{b.EXT.upper()}",
            "kernels": [
                dict(b.kernel_context(k), bands=n, odd=odd[n - 1])
                for n, k in enumerate(kernels, start=1)
            ],
        },
    )
    return files, [band1] + kernels


def needed_temps(kernel: IRKernel, index: int) -> list:
    """The temporaries output `index` depends on, in order (dead-code elimination)."""
    need = set(kernel.outputs[index][1].free_symbols)
    keep = []
    for sym, e in reversed(kernel.temps):
        if sym in need:
            keep.append((sym, e))
            need |= e.free_symbols
    return keep[::-1]
