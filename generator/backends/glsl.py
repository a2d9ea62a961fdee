"""GLSL backend: IR -> template context for guarded, concatenable snippets valid as GLSL 330 core,
450 and 300 es. Every symbol is prefixed cgaprt_; float literals always carry a decimal point
(GLSL ES 3.00 rejects `x + 1` for floats)."""

from __future__ import annotations

import numpy as np

from ..exact import to_float32
from ..ir import IRKernel
from .printer import Printer

PREFIX = "cgaprt_"


def literal(value) -> str:
    """The shortest decimal that reads back as the correctly rounded 32-bit float (GLSL's float) of
    the
    exact value (numpy only formats that float: Dragon4, integer arithmetic)."""
    f = np.float32(to_float32(value))
    if f == 0 or 1e-4 <= abs(f) < 1e7:
        return np.format_float_positional(f, unique=True, trim="0")
    return np.format_float_scientific(f, unique=True, trim="0")


PRINTER = Printer(literal, {"sqrt": "sqrt", "abs": "abs", "max": "max", "min": "min"})

GLSL_INPUT_TYPES = {"scalar": "float", "vector": "vec3", "unit vector": "vec3", "rotor": "vec4"}


def shader_kernel_context(k: IRKernel, printer, name, param, out_param) -> dict:
    """The template context of one kernel in a shading language (GLSL, HLSL, WGSL): `name` spells
    an IR symbol, `param(name, kind)` an input parameter, `out_param(name)` an output."""
    params, unpack = [], []
    for inp in k.inputs:
        params.append(param(name(inp.name), inp.kind))
        if inp.kind != "scalar":
            # rotors are packed (w, x, y, z) in components [0..3]; vectors as .x .y .z.
            for i, c in enumerate(inp.components):
                unpack.append((name(c.name), f"{name(inp.name)}[{i}]"))
    params += [out_param(name(out)) for out, _ in k.outputs]
    return {
        "name": PREFIX + k.name,
        "doc": k.doc,
        "params": params,
        "unpack": unpack,
        "temps": [(name(t.name), printer(e)) for t, e in k.temps],
        "outputs": [(name(out), printer(e)) for out, e in k.outputs],
        "flops": k.flops(),
    }


def kernel_context(k: IRKernel) -> dict:
    return shader_kernel_context(
        k, PRINTER, str, lambda n, kind: f"{GLSL_INPUT_TYPES[kind]} {n}", lambda n: f"out float {n}"
    )
