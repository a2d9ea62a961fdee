"""The probe_relight family: radiance = M L for every probe of a volume (docs/probes.md).

specs/probe_relight.cga gives the term m * l of one row's sum; the family checks it and writes
the sums of K = bands^2 terms, one per band count 1..N: a C++ header (batched over probes, float,
the RGB channels sharing M) and a GLSL snippet whose functions each compute one texel of the relit
probe texture from M in a float texture. Nothing is numeric: the kernels hold no constants. The
sums are loops with constant bounds that the compilers unroll, so the text stays small (the size
budgets of tests/generator/test_generator_cli.py) while the code each compiler emits for one band
count is straight-line over the K coefficients of a row.
"""

from __future__ import annotations

import sympy as sp

from ..ir import Artifact
from ..spec_parser import Pos


def check_term(expanded) -> None:
    """Two scalar inputs m, l and one output ?term = m * l (a SpecError otherwise)."""
    where = Pos(expanded.file, 1, 1)
    if [(d.name, d.kind) for d in expanded.inputs] != [("m", "scalar"), ("l", "scalar")]:
        raise where.error("expected the inputs 'm : scalar' and 'l : scalar', in this order")
    if list(expanded.outputs) != ["term"]:
        raise where.error("expected exactly one output, ?term")
    (m,), (l,) = (d.symbols for d in expanded.inputs)
    mv = expanded.outputs["term"]
    if set(mv.terms) - {0} or sp.expand(mv.terms.get(0, 0) - m * l) != 0:
        raise expanded.positions.get("term", where).error("?term must be exactly m * l")


def build(expanded, stem: str, options):
    check_term(expanded)
    purpose = "Probe-volume relight, radiance = M L (specs/probe_relight.cga, docs/probes.md)."
    bands = list(range(1, options.max_bands + 1))
    glsl_ctx = {"purpose": purpose, "bands": bands}
    return [
        Artifact(
            "cpp/cgaprt/kernels/probe_relight.hpp",
            "cpp_probe_relight.hpp.j2",
            {"purpose": purpose, "bands": bands},
            umbrella=True,
        ),
        Artifact("glsl/probe_relight.glsl", "glsl_probe_relight.glsl.j2", glsl_ctx),
    ], []
