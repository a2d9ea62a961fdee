"""The probe_irradiance family: the probe-volume sampler, C++ and GLSL.

Two parts (docs/probes.md, "The generated sampler"):
- the irradiance basis E_lm(n) = A_l Y_lm(n), straight-line for 1..N bands: the sh_eval family's
  recurrence (sh_eval/family.py, sh_kernel) with each output times the clamped cosine's exact
  Funk-Hecke factor A_l = 2 pi int_0^1 P_l(t) t dt (sympy; zero for odd l > 1, so those outputs
  are the literal 0 and their temporaries are dropped; 4, 6 and 8 bands call 3, 5 and 7 and
  write the zeros). specs/probe_irradiance.cga states band 1, checked here against this exact A_1:
  A_1 sqrt(3/4pi) (y, z, x) of the normal;
- the corner weighting (trilinear x validity x normal side x Chebyshev visibility, DDGI's
  crushing, the fallbacks) written once per language in templates/cpp_probe_irradiance.hpp.j2 and
  templates/glsl_probe_irradiance.glsl.j2: the rule of cgaprt.render.probe_sampler. Its numbers
  (the crush threshold and scale, epsilons) are given here exactly and printed by the backends,
  like every other constant (exact.py).
"""

from __future__ import annotations

from functools import lru_cache
from math import isqrt

import sympy as sp

from ..backends import cpp, glsl
from ..ir import Artifact, IRInput, IRKernel
from ..spec_parser import Pos
from .plain import plain_kernel
from .sh_eval.family import needed_temps, sh_kernel

# The rule's numbers (cgaprt.render.probe_sampler's constants).
RULE = {
    "crush": sp.Rational(1, 5),  # weights below this are crushed: w^3 / crush^2 ...
    "crush_scale": sp.Integer(25),  # ... = 25 w^3 (1 / 0.04)
    "var_floor": sp.Float("1e-8", 50),  # variance floor of the Chebyshev bound
    "tiny": sp.Float("1e-12", 50),  # distances below this have no direction
    "zero": sp.Integer(0),
    "half": sp.Rational(1, 2),
    "one": sp.Integer(1),
}


@lru_cache(maxsize=None)
def cosine_lobe(l: int):
    """A_l = 2 pi int_0^1 P_l(t) t dt, exact (Funk-Hecke for max(0, n . s))."""
    t = sp.Symbol("t")
    return 2 * sp.pi * sp.integrate(sp.legendre(l, t) * t, (t, 0, 1))


def check_band1(expanded):
    """The spec's outputs are A_1 sqrt(3/4pi) times (y, z, x) of its one unit-vector input."""
    where = Pos(expanded.file, 1, 1)
    if len(expanded.inputs) != 1 or expanded.inputs[0].kind != "unit vector":
        raise where.error("expected exactly one input, a unit vector (the normal)")
    sx, sy, sz = expanded.inputs[0].symbols
    kernel = plain_kernel(expanded, "probe_irradiance_band1", [])
    values, subs = dict(kernel.outputs), dict(kernel.temps)
    scale = cosine_lobe(1) * sp.sqrt(sp.Rational(3, 4) / sp.pi)
    for name, coord in (("e1m1", sy), ("e10", sz), ("e11", sx)):
        if name not in values:
            raise where.error(f"expected an output '?{name}'")
        got = sp.simplify(values[name].subs(subs) / scale)
        if sp.simplify(got - coord) != 0:
            raise where.error(
                f"output {name} must reduce to A_1 sqrt(3/4pi) * {coord}, got that times ({got})"
            )


def irradiance_kernel(bands: int, inputs, x, y, z) -> IRKernel:
    """E_lm = A_l Y_lm at (x, y, z), out[l(l+1)+m]; the zero outputs' temporaries dropped."""
    sh = sh_kernel(bands, x, y, z, inputs)
    outputs = [(f"e{i}", cosine_lobe(isqrt(i)) * e) for i, (_, e) in enumerate(sh.outputs)]
    kernel = IRKernel(f"probe_irradiance_sh{bands}", [], inputs, sh.temps, outputs)
    kept = set()
    for i, (_, e) in enumerate(outputs):
        if e != 0:
            kept |= {s for s, _ in needed_temps(kernel, i)}
    kernel.temps = [(s, e) for s, e in sh.temps if s in kept]
    return kernel


def shared_band(bands: int) -> int | None:
    """The band count whose basis this one's is, zero-padded: the last band's A_l is 0 (odd l > 1),
    so N = 4, 6, 8 call N - 1 and write zeros (smaller headers, the same values)."""
    return bands - 1 if bands >= 4 and bands % 2 == 0 else None


def build(expanded, stem: str, options):
    check_band1(expanded)
    sx, sy, sz = sp.symbols("x y z", real=True)
    inputs = [IRInput("n", "unit vector", [sx, sy, sz])]
    kernels = [irradiance_kernel(b, inputs, sx, sy, sz) for b in range(1, options.max_bands + 1)]
    purpose = (
        "The probe-volume sampler (specs/probe_irradiance.cga, "
        "generator/families/probe_irradiance.py; the rule: cgaprt.render.probe_sampler)."
    )

    def context(backend, printer):
        return {
            "purpose": purpose,
            "max_bands": options.max_bands,
            "kernels": [
                dict(backend.kernel_context(k), bands=b, shared=shared_band(b))
                for b, k in enumerate(kernels, 1)
            ],
            "c": {name: printer(value) for name, value in RULE.items()},
        }

    glsl_ctx = dict(context(glsl, glsl.PRINTER), guard="CGAPRT_PROBE_IRRADIANCE_GLSL")
    cpp_ctx = context(cpp, cpp.PRINTER)
    files = [
        Artifact(
            "cpp/cgaprt/kernels/probe_irradiance.hpp",
            "cpp_probe_irradiance.hpp.j2",
            cpp_ctx,
            umbrella=True,
        ),
        Artifact("glsl/probe_irradiance.glsl", "glsl_probe_irradiance.glsl.j2", glsl_ctx),
        Artifact(
            "cpp/cgaprt/glsl/probe_irradiance_glsl.hpp",
            "glsl_raw_string.hpp.j2",
            {
                "glsl_file": "probe_irradiance.glsl",
                "variable": "probe_irradiance",
                "glsl_template": "glsl_probe_irradiance.glsl.j2",
                "glsl_context": glsl_ctx,
            },
            umbrella=True,
        ),
    ]
    return files, kernels
