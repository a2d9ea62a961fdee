"""The compiler facade: one small function per stage (as Gaalop's).

parse_spec -> expand_spec -> simplify_outputs -> (family) -> cse_kernel -> IR
           -> backend.kernel_context -> render (jinja2, StrictUndefined) -> stamped files
"""

from __future__ import annotations

import hashlib
import io
import re
import sys
import time
import tokenize
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import jinja2.meta

from . import PACKAGE, __version__, identifiers
from .families import family_for
from .spec_eval import Expanded, expand_spec
from .spec_parser import Pos, parse_spec

TEMPLATE_DIR = PACKAGE / "templates"
SPEC_DIR = PACKAGE / "specs"
GENERATOR_DIR = Path(__file__).resolve().parent
DEFAULT_MAX_BANDS = 8  # committed kernels: n = 1..8 bands
DEFAULT_OUT = "generated"


@dataclass
class Options:
    max_bands: int = DEFAULT_MAX_BANDS
    langs: tuple = ("cpp", "glsl", "wgsl", "hlsl")
    out: str = DEFAULT_OUT  # as given on the command line; recorded in the stamps


@dataclass
class CompiledSpec:
    spec: str  # path as given (relative to the repo root for committed specs)
    files: dict = field(default_factory=dict)  # relative path -> text
    umbrellas: list = field(default_factory=list)  # top-level headers, for cgaprt/cgaprt.hpp
    timings: dict = field(default_factory=dict)  # stage -> seconds
    flops: dict = field(default_factory=dict)  # kernel -> operation count


MAX_SPEC_BYTES = 1 << 20
RECURSION_LIMIT = 20_000  # nesting is bounded (spec_parser.MAX_NESTING); sympy recurses per level


def read_spec(spec_path: Path, display: str) -> str:
    """The spec's text (a SpecError naming the file for anything but UTF-8 text of at most 1
    MiB)."""
    data = spec_path.read_bytes()
    if len(data) > MAX_SPEC_BYTES:
        raise Pos(display, 1, 1).error(f"spec is {len(data):,} bytes (at most {MAX_SPEC_BYTES:,})")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise Pos(display, line, col).error(
            f"expected UTF-8 text, found the byte 0x{data[exc.start]:02x}"
        ) from None


def load_and_expand(spec_path: Path, display: str) -> tuple[str, Expanded]:
    with _deep_recursion():
        text = read_spec(spec_path, display)
        try:
            return text, expand_spec(parse_spec(text, display))
        except RecursionError:  # a safety net: the parser's nesting limit should come first
            raise Pos(display, 1, 1).error("spec nests too deeply to compile") from None


def kernel_name(spec_path: Path, display: str) -> str:
    """A plain spec's file name is its kernel's name, so it must be a legal C++ and GLSL
    identifier."""
    stem = spec_path.stem
    why = identifiers.problem(stem)
    if why:
        raise Pos(display, 1, 1).error(
            f"the file name gives the kernel's name, and '{stem}' {why}: rename the "
            "file (e.g. my_kernel.cga)"
        )
    return stem


@contextmanager
def _deep_recursion():
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, RECURSION_LIMIT))
    try:
        yield
    finally:
        sys.setrecursionlimit(old)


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


def python_fingerprint(source: str) -> str:
    """What of a generator module can change the output: its tokens without comments, line layout
    or indentation width, nor statements that are a bare string (docstrings). Editing those
    restamps nothing. Tokens, not the syntax tree: ast.dump differs between Python versions."""
    kept, line = [], []
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type in (tokenize.COMMENT, tokenize.NL):
            continue
        if tok.type in (tokenize.INDENT, tokenize.DEDENT):  # block structure, not its width
            kept.append(">" if tok.type == tokenize.INDENT else "<")
        elif tok.type in (tokenize.NEWLINE, tokenize.ENDMARKER):
            if not (len(line) == 1 and line[0].type == tokenize.STRING):
                kept += [t.string for t in line] + ["\n"]
            line = []
        else:
            line.append(tok)
    return " ".join(kept)


# A {# #} comment prints nothing; with trim_blocks it also takes the newline after it, and with
# lstrip_blocks the indentation before it when it starts a line (_environment).
_JINJA_COMMENT = re.compile(r"^[ \t]*\{#.*?#\}\n?|\{#.*?#\}\n?", re.S | re.M)


def template_fingerprint(source: str) -> str:
    """A template without its {# ... #} comments, as jinja reads it (_JINJA_COMMENT)."""
    return _JINJA_COMMENT.sub("", source)


def _inputs_hash(env: jinja2.Environment, spec_text: str, template_names, options: Options) -> str:
    """Everything a generated file depends on: the spec, the templates it renders (with their
    includes), the options and the generator's own code (python_fingerprint,
    template_fingerprint)."""
    h = hashlib.sha256()
    h.update(f"cgaprt-gen {__version__}\nmax_bands={options.max_bands}\n".encode())
    h.update(spec_text.encode())
    for name in sorted(_with_includes(env, set(template_names) | {"stamp.j2"})):
        h.update(template_fingerprint((TEMPLATE_DIR / name).read_text()).encode())
    for path in sorted(GENERATOR_DIR.rglob("*.py")):
        h.update(path.relative_to(GENERATOR_DIR).as_posix().encode())
        h.update(python_fingerprint(path.read_text()).encode())
    return "sha256:" + h.hexdigest()[:16]


GLSL_CHUNK = 16000  # characters per C++ string literal (MSVC's limit is 16,380)


def split_lines(text: str, limit: int) -> list[str]:
    """`text` in consecutive pieces of at most `limit` characters, each ending at a line end."""
    pieces, current = [], ""
    for line in text.splitlines(keepends=True):
        if len(line) > limit:
            raise ValueError(
                f"a generated line of {len(line)} characters exceeds the {limit}-character piece "
                "limit"
            )
        if len(current) + len(line) > limit:
            pieces.append(current)
            current = ""
        current += line
    return pieces + [current] if current else pieces


def _regenerate_line(sources: str, options: Options) -> str:
    bands = "" if options.max_bands == DEFAULT_MAX_BANDS else f" --bands {options.max_bands}"
    return f"cgaprt-gen {sources} --out {options.out}{bands}"


def _render(env, artifacts, source: str, stamp_hash: str, regenerate: str) -> dict:
    files = {}
    for a in artifacts:
        ctx = dict(
            a.context,
            source=source,
            version=__version__,
            inputs_hash=stamp_hash,
            comment="//",
            regenerate=regenerate,
        )
        if "glsl_template" in ctx:  # the GLSL text itself, embedded as C++ raw strings
            text = env.get_template(ctx["glsl_template"]).render(dict(ctx, **ctx["glsl_context"]))
            ctx["glsl_chunks"], ctx["chunk_limit"] = split_lines(text, GLSL_CHUNK), GLSL_CHUNK
        files[a.path] = env.get_template(a.template).render(ctx)
    return files


def compile_spec(spec_path: Path, display: str, options: Options) -> CompiledSpec:
    with _deep_recursion():
        try:
            return _compile_spec(spec_path, display, options)
        except RecursionError:  # a safety net: the parser's nesting limit should come first
            raise Pos(display, 1, 1).error("spec nests too deeply to compile") from None


def _compile_spec(spec_path: Path, display: str, options: Options) -> CompiledSpec:
    result = CompiledSpec(display)
    t0 = time.perf_counter()
    stem = kernel_name(spec_path, display)
    text, expanded = load_and_expand(spec_path, display)
    result.timings["parse+expand"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    artifacts, kernels = family_for(stem)(expanded, stem, options)
    result.timings["simplify+cse+ir"] = time.perf_counter() - t0
    result.flops = {k.name: k.flops() for k in kernels}
    t0 = time.perf_counter()
    env = _environment()
    artifacts = [a for a in artifacts if _lang_of(a.path) in options.langs]
    stamp_hash = _inputs_hash(env, text, [a.template for a in artifacts], options)
    result.files = _render(env, artifacts, display, stamp_hash, _regenerate_line(display, options))
    result.umbrellas = [a.path for a in artifacts if a.umbrella and _lang_of(a.path) == "cpp"]
    result.timings["render"] = time.perf_counter() - t0
    return result


SUPPORT = {  # shared by every generated C++ header, written whenever C++ is
    "cpp/cgaprt/kernels/detail/common.hpp": "cpp_common.hpp.j2",
    "cpp/cgaprt/kernels/detail/staging.hpp": "cpp_staging.hpp.j2",
    "cpp/cgaprt/kernels/detail/direct_rows.hpp": "cpp_direct_rows.hpp.j2",
}


def compile_support(umbrellas: list, options: Options) -> dict:
    """The shared C++ support headers and cgaprt/cgaprt.hpp, which includes every family's
    top-level header (`umbrellas`, paths under cpp/)."""
    from .backends import cpp
    from .ir import Artifact

    if "cpp" not in options.langs:
        return {}
    includes = sorted(p.removeprefix("cpp/") for p in umbrellas)
    artifacts = [
        Artifact(path, template, {"batch_lanes": cpp.BATCH_LANES})
        for path, template in SUPPORT.items()
    ]
    artifacts.append(
        Artifact("cpp/cgaprt/cgaprt.hpp", "cpp_everything.hpp.j2", {"includes": includes})
    )
    env = _environment()
    stamp_hash = _inputs_hash(env, "\n".join(includes), [a.template for a in artifacts], options)
    return _render(
        env, artifacts, "the cgaprt-gen templates", stamp_hash, _regenerate_line("SPEC...", options)
    )


def _lang_of(path: str) -> str:
    """glsl/, wgsl/ and hlsl/ hold the shader snippets; everything under cpp/ is C++ (the GLSL
    raw-string headers too)."""
    return path.split("/")[0]
