"""HLSL backend: IR -> template context for guarded, concatenable HLSL snippets (Shader Model 5
and 6: DXC, FXC, glslang's HLSL front end; Unity and Unreal include them as .hlsl/.ush). Every
symbol is prefixed cgaprt_, and so is a spec name that is a reserved word here (shader_names.py);
float literals carry the f suffix (an unsuffixed literal is a double-precision "literal float"
that constant folding would evaluate in double). Signatures are the GLSL snippets' with
float3/float4 for vec3/vec4: out parameters, arrays by value."""

from __future__ import annotations

from ..ir import IRKernel
from . import glsl
from .printer import Printer
from .shader_names import hlsl_name as name

PREFIX = "cgaprt_"
EXT = "hlsl"


def literal(value) -> str:
    """GLSL's literal (the shortest decimal reading back as the rounded float32) typed float."""
    return glsl.literal(value) + "f"


class HLSLPrinter(Printer):
    def expr(self, e, parent_prec: int = 0) -> str:
        if e.is_Symbol:
            return name(e.name)
        return super().expr(e, parent_prec)


PRINTER = HLSLPrinter(literal, {"sqrt": "sqrt", "abs": "abs", "max": "max", "min": "min"})

INPUT_TYPES = {"scalar": "float", "vector": "float3", "unit vector": "float3", "rotor": "float4"}


def kernel_context(k: IRKernel) -> dict:
    return glsl.shader_kernel_context(
        k, PRINTER, name, lambda n, kind: f"{INPUT_TYPES[kind]} {n}", lambda n: f"out float {n}"
    )
