"""The WGSL and HLSL files of each family, written beside its GLSL snippet (same stem, same
functions and conventions): wgsl/<stem>.wgsl and hlsl/<stem>.hlsl from the templates
wgsl_<template>.wgsl.j2 and hlsl_<template>.hlsl.j2 (docs/shaders.md)."""

from __future__ import annotations

from ..backends import hlsl, wgsl
from ..ir import Artifact

LANGS = (wgsl, hlsl)  # each backend module: EXT (also its --lang name and folder), PRINTER


def shader_files(stem: str, template: str, context_for) -> list[Artifact]:
    """One artifact per shader language; context_for(backend) gives its template context."""
    return [
        Artifact(f"{b.EXT}/{stem}.{b.EXT}", f"{b.EXT}_{template}.{b.EXT}.j2", context_for(b))
        for b in LANGS
    ]


def rotation_context(ir, printer) -> dict:
    """A RotationIR (rotation/exact.py) as the shader templates use it: the GLSL template's keys."""
    used = set().union(*[e.free_symbols for _, e in ir.setup])
    return {
        "bands": ir.bands,
        "nc": ir.bands * ir.bands,
        "rotor_unpack": [(s.name, f"q[{i}]") for i, s in enumerate(ir.rotor) if s in used],
        "setup": [(s.name, printer(e)) for s, e in ir.setup],
        "body": [(s.name, printer(e)) for s, e in ir.body],
        "outputs": [printer(e) for e in ir.outputs],
        "cs_flips_xy": ir.cs_flips_xy and bool(ir.exports()),  # band 1 alone is the identity
    }
