"""The compiler facade: one small function per stage (STYLE.md: Gaalop).

    parse_spec -> expand_spec -> simplify_outputs -> (family) -> cse_kernel -> IR
               -> backend.kernel_context -> render (jinja2, StrictUndefined) -> stamped files
"""
from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import jinja2.meta

from . import __version__
from .ir import IRKernel, cse_kernel, output_components
from .simplify import simplify_outputs
from .spec_eval import Expanded, expand_spec
from .spec_parser import parse_spec

PACKAGE_ROOT = Path(__file__).resolve().parent.parent  # the repository, or site-packages/cgaprt
TEMPLATE_DIR = PACKAGE_ROOT / "templates"
SPEC_DIR = PACKAGE_ROOT / "specs"
DEFAULT_MAX_BANDS = 8  # committed kernels: n = 1..8 bands


@dataclass
class Options:
    max_bands: int = DEFAULT_MAX_BANDS
    langs: tuple = ("cpp", "glsl")


@dataclass
class Artifact:
    """One file a family wants written: path relative to --out, template name, context."""

    path: str
    template: str
    context: dict


@dataclass
class CompiledSpec:
    spec: str  # path as given (relative to the repo root for committed specs)
    files: dict = field(default_factory=dict)  # relative path -> text
    timings: dict = field(default_factory=dict)  # stage -> seconds
    flops: dict = field(default_factory=dict)  # kernel -> operation count


def load_and_expand(spec_path: Path, display: str) -> tuple[str, Expanded]:
    text = spec_path.read_text(encoding="utf-8")
    return text, expand_spec(parse_spec(text, display))


def plain_kernel(expanded: Expanded, name: str, doc: list[str]) -> IRKernel:
    """The default family: one kernel whose outputs are the spec's (simplified) outputs."""
    from .ir import IRInput

    simplified = simplify_outputs(expanded.outputs, expanded.unit_vectors())
    outputs = [c for n, mv in simplified.items() for c in output_components(n, mv)]
    inputs = [IRInput(d.name, d.kind, d.symbols) for d in expanded.inputs]
    return cse_kernel(name, doc, inputs, outputs)


def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def _with_includes(env: jinja2.Environment, names) -> set:
    """The templates `names` and every template they include, transitively."""
    seen, pending = set(), list(names)
    while pending:
        name = pending.pop()
        if name not in seen:
            seen.add(name)
            source = env.loader.get_source(env, name)[0]
            pending += [n for n in jinja2.meta.find_referenced_templates(env.parse(source)) if n]
    return seen


def _inputs_hash(env: jinja2.Environment, spec_text: str, template_names: list[str], options: Options) -> str:
    h = hashlib.sha256()
    h.update(f"cgaprt-gen {__version__}\nmax_bands={options.max_bands}\n".encode())
    h.update(spec_text.encode())
    for name in sorted(_with_includes(env, set(template_names) | {"stamp.j2"})):
        h.update((TEMPLATE_DIR / name).read_bytes())
    return "sha256:" + h.hexdigest()[:16]


def compile_spec(spec_path: Path, display: str, options: Options) -> CompiledSpec:
    from .families import family_for

    result = CompiledSpec(display)
    t0 = time.perf_counter()
    text, expanded = load_and_expand(spec_path, display)
    result.timings["parse+expand"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    artifacts, kernels = family_for(spec_path.stem)(expanded, spec_path.stem, options)
    result.timings["simplify+cse+ir"] = time.perf_counter() - t0
    result.flops = {k.name: k.flops() for k in kernels}
    t0 = time.perf_counter()
    env = _environment()
    artifacts = [a for a in artifacts if a.path.split("/")[0] in _lang_dirs(options.langs)]
    stamp_hash = _inputs_hash(env, text, [a.template for a in artifacts], options)
    options_text = "" if options.max_bands == DEFAULT_MAX_BANDS else f" --bands {options.max_bands}"
    for a in artifacts:
        comment = "//"
        ctx = dict(a.context, spec=display, version=__version__, inputs_hash=stamp_hash, comment=comment,
                   options=options_text)
        if "glsl_template" in ctx:  # the GLSL text itself, embedded as a C++ raw string
            ctx["glsl_text"] = env.get_template(ctx["glsl_template"]).render(dict(ctx, **ctx["glsl_context"]))
        result.files[a.path] = env.get_template(a.template).render(ctx)
    result.timings["render"] = time.perf_counter() - t0
    return result


def _lang_dirs(langs) -> set:
    dirs = set()
    if "cpp" in langs:
        dirs.add("cpp")
    if "glsl" in langs:
        dirs |= {"glsl", "cpp"}  # the raw-string headers of GLSL live under cpp/
    return dirs

