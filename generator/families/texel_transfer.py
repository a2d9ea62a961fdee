"""The texel_transfer family: the GLSL lookup of per-texel PRT (cgaprt.prt.texels), one channel and
RGB, for a band count the includer defines (1..N).

specs/texel_transfer.cga gives the arithmetic of one RGBA layer of the transfer texture. It is
checked here to be the four-term dot product sum_k t_k l_k and printed by the GLSL backend as the
body of cgaprt_texel_layer (its t_k floats, its l_k the light's RGB, so one call serves the three
channels). The lookups loop over the ceil(n^2 / 4) layers (RGB: the R layers, then the G, then the
B, as cgaprt.io.gltf_extensions.texel_layers packs them). A loop, not unrolled per band count: the
generated headers have a size budget (tests/generator/test_generator_cli.py).
"""

from __future__ import annotations

import sympy as sp

from ..backends import glsl
from ..ir import Artifact
from ..spec_parser import Pos
from .plain import plain_kernel

NAMES = [f"t{k}" for k in range(4)] + [f"l{k}" for k in range(4)]


def layer_expression(expanded) -> str:
    """The spec's one output, t0 l0 + t1 l1 + t2 l2 + t3 l3 of its eight scalar inputs (checked),
    as GLSL in those names."""
    where = Pos(expanded.file, 1, 1)
    if [d.name for d in expanded.inputs] != NAMES or any(
        d.kind != "scalar" for d in expanded.inputs
    ):
        raise where.error(f"expected the scalar inputs {', '.join(NAMES)}, in that order")
    kernel = plain_kernel(expanded, "texel_transfer_layer", [])
    values, subs = dict(kernel.outputs), dict(kernel.temps)
    if list(values) != ["layer"]:
        raise where.error(f"expected one output '?layer', got {sorted(values)}")
    sym = {d.name: d.symbols[0] for d in expanded.inputs}
    got = sp.expand(values["layer"].subs(subs))
    want = sum(sym[f"t{k}"] * sym[f"l{k}"] for k in range(4))
    if sp.expand(got - want) != 0:
        raise where.error(f"output layer must be t0 l0 + t1 l1 + t2 l2 + t3 l3, got {got}")
    named = {sym[n]: sp.Symbol(n) for n in NAMES}
    return glsl.PRINTER(sum(named[sym[f"t{k}"]] * named[sym[f"l{k}"]] for k in range(4)))


def build(expanded, stem: str, options):
    ctx = {
        "purpose": "Per-texel PRT lookup (specs/texel_transfer.cga, "
        "generator/families/texel_transfer.py; the Python reference: "
        "cgaprt.prt.texels.shade_texels).",
        "guard": "CGAPRT_TEXEL_TRANSFER_GLSL",
        "max_bands": options.max_bands,
        "layer": layer_expression(expanded),
    }
    return [Artifact("glsl/texel_transfer.glsl", "glsl_texel_transfer.glsl.j2", ctx)], []
