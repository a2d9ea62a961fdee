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


def kernel_context(k: IRKernel) -> dict:
    params, unpack = [], []
    for inp in k.inputs:
        params.append(f"{GLSL_INPUT_TYPES[inp.kind]} {inp.name}")
        if inp.kind != "scalar":
            # vec4 rotors are packed (w, x, y, z) in components [0..3]; vectors as .x .y .z.
            for i, c in enumerate(inp.components):
                unpack.append((c.name, f"{inp.name}[{i}]"))
    params += [f"out float {name}" for name, _ in k.outputs]
    return {
        "name": PREFIX + k.name,
        "doc": k.doc,
        "params": params,
        "unpack": unpack,
        "temps": [(t.name, PRINTER(e)) for t, e in k.temps],
        "outputs": [(name, PRINTER(e)) for name, e in k.outputs],
        "flops": k.flops(),
    }
