"""The plain family: one kernel per spec, its outputs exactly the spec's outputs."""

from __future__ import annotations

from .. import identifiers
from ..backends import cpp, glsl
from ..ir import Artifact, IRInput, IRKernel, cse_kernel, output_components
from ..simplify import simplify_outputs
from ..spec_parser import Pos
from .shaders import shader_files


def plain_kernel(expanded, name: str, doc: list[str]) -> IRKernel:
    """One kernel whose outputs are the spec's (simplified) outputs."""
    simplified = simplify_outputs(expanded.outputs, expanded.unit_vectors())
    outputs = [(n, c) for n, mv in simplified.items() for c in output_components(n, mv)]
    inputs = [IRInput(d.name, d.kind, d.symbols) for d in expanded.inputs]
    _check_names(expanded, inputs, outputs)
    for spec_name, (name_, e) in outputs:
        for printer in (cpp.PRINTER, glsl.PRINTER):
            try:
                printer(e)
            except ValueError as exc:
                raise _position(expanded, spec_name).error(
                    f"cannot emit output '{name_}': {exc}"
                ) from None
    return cse_kernel(name, doc, inputs, [c for _, c in outputs])


def _position(expanded, output: str) -> Pos:
    return expanded.positions.get(output, Pos(expanded.file, 1, 1))


def _check_names(expanded, inputs, outputs) -> None:
    """Every parameter and local of the kernel (input vectors, their components, output components)
    is a legal identifier, and no two are the same."""
    owner = {}  # identifier -> what it is, for the clash message
    for inp in inputs:
        for ident in {inp.name} | {c.name for c in inp.components}:
            if ident in owner:
                raise Pos(expanded.file, 1, 1).error(
                    f"input '{inp.name}' and {owner[ident]} both use the identifier '{ident}'"
                )
            owner[ident] = f"input '{inp.name}'"
    for spec_name, (ident, _) in outputs:
        pos = _position(expanded, spec_name)
        why = identifiers.problem(ident)
        if why:
            raise pos.error(f"output '{spec_name}' becomes the identifier '{ident}', which {why}")
        if ident in owner:
            raise pos.error(
                f"output '{spec_name}' becomes the identifier '{ident}', which {owner[ident]} also "
                "uses"
            )
        owner[ident] = f"output '{spec_name}'"


def build(expanded, stem: str, options):
    kernel = plain_kernel(expanded, stem, [f"Outputs of specs/{stem}.cga."])
    return kernel_files(stem, [kernel], f"Kernels of specs/{stem}.cga."), [kernel]


def kernel_files(stem: str, kernels, purpose: str) -> list[Artifact]:
    """The files of a list of IR kernels: C++ header, GLSL snippet, GLSL as a C++ string, and the
    WGSL and HLSL snippets (shaders.py)."""
    glsl_ctx = {
        "purpose": purpose,
        "guard": f"CGAPRT_{stem.upper()}_GLSL",
        "kernels": [glsl.kernel_context(k) for k in kernels],
    }
    shaders = shader_files(
        stem,
        "kernels",
        lambda b: {
            "purpose": purpose,
            "guard": f"CGAPRT_{stem.upper()}_{b.EXT.upper()}",
            "kernels": [b.kernel_context(k) for k in kernels],
        },
    )
    return shaders + [
        Artifact(
            f"cpp/cgaprt/kernels/{stem}.hpp",
            "cpp_kernels.hpp.j2",
            {"purpose": purpose, "kernels": [cpp.kernel_context(k) for k in kernels]},
            umbrella=True,
        ),
        Artifact(f"glsl/{stem}.glsl", "glsl_kernels.glsl.j2", glsl_ctx),
        Artifact(
            f"cpp/cgaprt/glsl/{stem}_glsl.hpp",
            "glsl_raw_string.hpp.j2",
            {
                "glsl_file": f"{stem}.glsl",
                "variable": stem,
                "glsl_template": "glsl_kernels.glsl.j2",
                "glsl_context": glsl_ctx,
            },
            umbrella=True,
        ),
    ]
