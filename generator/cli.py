"""cgaprt-gen: compile CGA kernel specs to C++, GLSL, WGSL and HLSL.

    cgaprt-gen SPEC... --out DIR [--bands N] [--lang cpp,glsl,wgsl,hlsl] [-v]
    cgaprt-gen --check        (from the repository root: is generated/ fresh?)
    cgaprt-gen --regenerate   (from the repository root: rewrite generated/ from specs/)

Exit codes: 0 success, 1 --check found differences, 2 bad usage or a spec error (one
`file:line:col: message` line on stderr, no file written).
"""

from __future__ import annotations

import argparse
import filecmp
import os
import sys
import tempfile
import time
from pathlib import Path

from . import __version__
from .backends import BACKENDS
from .pipeline import DEFAULT_MAX_BANDS, Options, compile_spec, compile_support
from .spec_parser import SpecError

GENERATED = Path("generated")
_UMASK = os.umask(0)
os.umask(_UMASK)


def _parser(prog: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog=prog, description="Compile CGA kernel specs to straight-line C++, GLSL, WGSL and HLSL."
    )
    p.add_argument("specs", nargs="*", type=Path, help="kernel spec files (.cga)")
    p.add_argument("--out", type=Path, help="output directory (receives cpp/, glsl/, wgsl/, hlsl/)")
    p.add_argument(
        "--bands",
        type=int,
        default=DEFAULT_MAX_BANDS,
        help=f"generate SH kernels for 1..N bands (default {DEFAULT_MAX_BANDS})",
    )
    p.add_argument(
        "--lang",
        default="cpp,glsl,wgsl,hlsl",
        help="comma-separated backends: cpp, glsl, wgsl, hlsl (default all)",
    )
    p.add_argument(
        "--check",
        action="store_true",
        help="regenerate generated/ into a temporary folder and compare",
    )
    p.add_argument(
        "--regenerate", action="store_true", help="rewrite generated/ from specs/ (repository root)"
    )
    p.add_argument(
        "-v", "--verbose", action="store_true", help="print per-kernel timings and operation counts"
    )
    p.add_argument("--version", action="version", version=f"{prog} {__version__}")
    return p


def _compile_all(specs, options: Options, verbose: bool) -> dict[str, str]:
    files: dict[str, str] = {}
    writer: dict[str, str] = {}  # output path -> the spec that produced it
    umbrellas: list[str] = []
    for spec in specs:
        display = os.path.relpath(spec) if not spec.is_absolute() else str(spec)
        t0 = time.perf_counter()
        result = compile_spec(spec, display, options)
        for path in sorted(result.files):  # the first clash named in a fixed order
            if writer.get(path, display) != display:
                raise SpecError(
                    f"{display}:1:1: writes {path}, which {writer[path]} also writes (same kernel "
                    "name)"
                )
            writer[path] = display
        files.update(result.files)
        umbrellas += result.umbrellas
        if verbose:
            stages = ", ".join(f"{k} {v:.2f}s" for k, v in result.timings.items())
            print(f"{display}: {time.perf_counter() - t0:.2f}s ({stages})", file=sys.stderr)
            for name, flops in result.flops.items():
                print(f"  {name}: {flops} operations", file=sys.stderr)
    files.update(compile_support(umbrellas, options))
    return files


def _write_atomically(out: Path, files: dict[str, str]) -> None:
    """All files are rendered before any is written; each lands by rename, never half-written."""
    for rel, text in sorted(files.items()):
        target = out / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp creates 0600; outputs get the usual mode
        os.replace(tmp, target)


def _generated_files(root: Path) -> set[str]:
    return {
        p.relative_to(root).as_posix()
        for p in root.rglob("*")
        if p.is_file() and p.suffix in (".hpp", ".glsl", ".wgsl", ".hlsl")
    }


def _check(options: Options, verbose: bool) -> int:
    if not GENERATED.is_dir() or not Path("specs").is_dir():
        print(
            "cgaprt-gen: error: --check must run from the repository root (no generated/ or specs/ "
            "here)",
            file=sys.stderr,
        )
        return 2
    specs = sorted(Path("specs").glob("*.cga"))
    files = _compile_all(specs, options, verbose)
    with tempfile.TemporaryDirectory(prefix="cgaprt-gen-check-") as tmp:
        _write_atomically(Path(tmp), files)
        fresh, committed = _generated_files(Path(tmp)), _generated_files(GENERATED)
        stale = sorted(
            f
            for f in fresh & committed
            if not filecmp.cmp(Path(tmp) / f, GENERATED / f, shallow=False)
        )
        missing, extra = sorted(fresh - committed), sorted(committed - fresh)
    for label, names in (
        ("differs", stale),
        ("missing", missing),
        ("not produced by any spec", extra),
    ):
        for name in names:
            print(f"cgaprt-gen --check: generated/{name} {label}", file=sys.stderr)
    if stale or missing or extra:
        print(
            "cgaprt-gen --check: generated/ is stale; run `cgaprt-gen --regenerate` and commit",
            file=sys.stderr,
        )
        return 1
    print(f"cgaprt-gen --check: generated/ is fresh ({len(fresh)} files)")
    return 0


def main(argv=None, prog: str = "cgaprt-gen") -> int:
    """The cgaprt-gen command (prog: the name its usage lines and errors give)."""
    args = _parser(prog).parse_args(argv)
    langs = tuple(x.strip() for x in args.lang.split(",") if x.strip())
    bad = [x for x in langs if x not in BACKENDS]
    if bad or not langs:
        print(
            f"{prog}: error: --lang: unknown backend(s) {', '.join(bad) or '(none)'}; expected "
            f"{', '.join(BACKENDS)}",
            file=sys.stderr,
        )
        return 2
    if args.bands < 1 or args.bands > 32:
        print(f"{prog}: error: --bands {args.bands}: expected 1..32", file=sys.stderr)
        return 2
    options = Options(
        max_bands=args.bands, langs=langs, out=str(args.out) if args.out else "generated"
    )
    try:
        if args.check:
            return _check(Options(), args.verbose)
        if args.regenerate:
            if not Path("specs").is_dir():
                print(
                    f"{prog}: error: --regenerate must run from the repository root (no specs/ "
                    "here)",
                    file=sys.stderr,
                )
                return 2
            _write_atomically(
                GENERATED,
                _compile_all(sorted(Path("specs").glob("*.cga")), Options(), args.verbose),
            )
            return 0
        if not args.specs or args.out is None:
            print(
                f"{prog}: error: give SPEC... and --out DIR (or --check / --regenerate)",
                file=sys.stderr,
            )
            return 2
        for spec in args.specs:
            if not spec.is_file():
                print(f"{prog}: error: {spec}: no such spec file", file=sys.stderr)
                return 2
        _write_atomically(args.out, _compile_all(args.specs, options, args.verbose))
        return 0
    except SpecError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except OSError as exc:  # an unreadable spec, an --out that cannot be created
        print(f"cgaprt-gen: error: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr)
        return 2
