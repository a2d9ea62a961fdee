"""WGSL backend: IR -> template context for WebGPU Shading Language modules (the WGSL of
WebGPU, naga, Tint). WGSL has no preprocessor, so a file is a module to paste once (no guard);
the files define disjoint names and concatenate freely. Every symbol is prefixed cgaprt_, and so
is a spec name that is a reserved word here (shader_names.py); float literals carry the f suffix
(f32, never the abstract float that constant folding would evaluate in double); the ternary
a ? b : c is select(b, a, cond). Arrays are returned by value (WGSL has no out parameters); a
plain kernel's several scalar outputs are written through ptr<function, f32> parameters, GLSL's
out parameters."""

from __future__ import annotations

import sympy as sp

from ..ir import IRKernel
from . import glsl
from .printer import Printer
from .shader_names import wgsl_name as name

PREFIX = "cgaprt_"
EXT = "wgsl"


def literal(value) -> str:
    """GLSL's literal (the shortest decimal reading back as the rounded float32) typed f32."""
    return glsl.literal(value) + "f"


class WGSLPrinter(Printer):
    def expr(self, e, parent_prec: int = 0) -> str:
        if e.is_Symbol:
            return name(e.name)
        if isinstance(e, sp.Piecewise) and len(e.args) == 2 and e.args[1][1] == True:  # noqa: E712
            (a, cond), (b, _) = e.args
            return f"select({self.expr(b)}, {self.expr(a)}, {self.cond(cond)})"
        return super().expr(e, parent_prec)


PRINTER = WGSLPrinter(literal, {"sqrt": "sqrt", "abs": "abs", "max": "max", "min": "min"})

INPUT_TYPES = {
    "scalar": "f32",
    "vector": "vec3<f32>",
    "unit vector": "vec3<f32>",
    "rotor": "vec4<f32>",
}


def kernel_context(k: IRKernel) -> dict:
    return glsl.shader_kernel_context(
        k,
        PRINTER,
        name,
        lambda n, kind: f"{n}: {INPUT_TYPES[kind]}",
        lambda n: f"{n}: ptr<function, f32>",
    )
