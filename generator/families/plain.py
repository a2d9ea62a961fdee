"""The plain family: one kernel per spec, its outputs exactly the spec's outputs."""
from __future__ import annotations

from ..backends import cpp, glsl
from ..ir import Artifact, IRInput, IRKernel, cse_kernel, output_components
from ..simplify import simplify_outputs


def plain_kernel(expanded, name: str, doc: list[str]) -> IRKernel:
    """One kernel whose outputs are the spec's (simplified) outputs."""
    simplified = simplify_outputs(expanded.outputs, expanded.unit_vectors())
    outputs = [c for n, mv in simplified.items() for c in output_components(n, mv)]
    inputs = [IRInput(d.name, d.kind, d.symbols) for d in expanded.inputs]
    return cse_kernel(name, doc, inputs, outputs)


def build(expanded, stem: str, options):
    kernel = plain_kernel(expanded, stem, [f"Outputs of specs/{stem}.cga."])
    return kernel_files(stem, [kernel], f"Kernels of specs/{stem}.cga."), [kernel]


def kernel_files(stem: str, kernels, purpose: str) -> list[Artifact]:
    """The three files of a list of IR kernels: C++ header, GLSL snippet, GLSL as a C++ string."""
    glsl_ctx = {"purpose": purpose, "guard": f"CGAPRT_{stem.upper()}_GLSL",
                "kernels": [glsl.kernel_context(k) for k in kernels]}
    return [
        Artifact(f"cpp/cgaprt/kernels/{stem}.hpp", "cpp_kernels.hpp.j2",
                 {"purpose": purpose, "kernels": [cpp.kernel_context(k) for k in kernels]}, umbrella=True),
        Artifact(f"glsl/{stem}.glsl", "glsl_kernels.glsl.j2", glsl_ctx),
        Artifact(f"cpp/cgaprt/glsl/{stem}_glsl.hpp", "glsl_raw_string.hpp.j2",
                 {"glsl_file": f"{stem}.glsl", "variable": stem, "glsl_template": "glsl_kernels.glsl.j2",
                  "glsl_context": glsl_ctx}, umbrella=True),
    ]
