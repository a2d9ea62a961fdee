"""Fuzz targets: each feeds one input (bytes) to a cgaprt loader and accepts only its documented
clean refusals. Anything else - another exception type, a refusal that is not one line naming the
file, an allocation failure surfacing as a refusal - raises Failure, which the fuzzer reports.

Used by fuzz_one.py (atheris, coverage-guided) and by test_seed_corpus.py (the seeds, under pytest).
"""

from __future__ import annotations

import tempfile
from pathlib import Path


class Failure(AssertionError):
    """A loader misbehaved on this input."""


_DIR = Path(tempfile.mkdtemp(prefix="cgaprt-fuzz-"))


def _input_file(data: bytes, suffix: str) -> Path:
    path = _DIR / f"input{suffix}"
    path.write_bytes(data)
    return path


def _check_refusal(exc: BaseException, path: Path, allowed: tuple) -> None:
    if not isinstance(exc, allowed) or isinstance(exc, MemoryError):
        raise Failure(f"{type(exc).__name__} is not a clean refusal: {exc}") from exc
    message = str(exc)
    if "\n" in message.strip() or path.name not in message:
        raise Failure(f"refusal is not one line naming the file: {message!r}") from exc
    if "bad_alloc" in message:
        raise Failure(f"allocation failed before the input was validated: {message!r}") from exc


def _loader(suffix: str, load, allowed=(ValueError, OSError)):
    def one_input(data: bytes) -> None:
        path = _input_file(data, suffix)
        try:
            load(path)
        except Exception as exc:  # noqa: BLE001 - classified by _check_refusal
            _check_refusal(exc, path, allowed)

    return one_input


def _mesh(path):
    from cgaprt.io.mesh import load_mesh

    load_mesh(path)


def _transfer(path):
    from cgaprt.io.transfer import load_transfer

    load_transfer(path)


def _coefficients(path):
    from cgaprt.io.coefficients import read_coefficients

    read_coefficients(path)


def _envmap(path):
    from cgaprt.io.envmap import load_envmap

    load_envmap(path)


FUZZ_SPEC_WORK = (
    20_000  # the front end's work budget while fuzzing (0.2 s an input; the real one is 800,000)
)


def _spec(data: bytes) -> None:
    """The compiler's front end (read, parse, expand; not the simplifier)."""
    from cgaprt.generator import spec_eval
    from cgaprt.generator.pipeline import load_and_expand
    from cgaprt.generator.spec_parser import SpecError

    path = _input_file(data, ".cga")
    saved, spec_eval.MAX_WORK = spec_eval.MAX_WORK, FUZZ_SPEC_WORK
    try:
        load_and_expand(path, "fuzz.cga")
    except SpecError as exc:
        message = str(exc)
        if not message.startswith("fuzz.cga:") or "\n" in message:
            raise Failure(f"spec error is not one 'file:line:col: ...' line: {message!r}") from exc
    except Exception as exc:  # noqa: BLE001
        raise Failure(f"{type(exc).__name__} is not a clean spec error: {exc}") from exc
    finally:
        spec_eval.MAX_WORK = saved


def _glb(path):
    import cgaprt

    cgaprt.load_mesh(path)  # the public reader (io/mesh.py and its glTF path)


def _jobs(data: bytes) -> None:
    """A bake-many job file, read and checked (load_job, then every entry's fields, then the
    summary's JSON form); nothing is baked."""
    import json

    from cgaprt.cli import bake_many

    path = _input_file(data, ".toml")
    try:
        entries = bake_many.load_job(path)
    except Exception as exc:  # noqa: BLE001 - classified by _check_refusal
        _check_refusal(exc, path, (ValueError, OSError))
        return
    for e in entries:
        try:
            bake_many.check_entry(e)
        except ValueError as exc:
            message = str(exc)
            if "\n" in message.strip() or len(message) > 2000:
                raise Failure(f"entry error is not one bounded line: {message[:300]!r}") from exc
        except Exception as exc:  # noqa: BLE001
            raise Failure(f"{type(exc).__name__} is not a clean entry refusal: {exc}") from exc
    try:
        json.dumps(bake_many.json_safe(entries), allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise Failure(f"the summary of these entries is not JSON: {exc}") from exc


_VIEWER: list = []  # the app, built once from the glb seed (a cgaprt export)
VIEWER_PORT = 8123


def _viewer_app():
    if not _VIEWER:
        from cgaprt.render.viewer import ViewerApp

        _VIEWER.append(ViewerApp(SEEDS / "glb" / "scene.glb"))
    return _VIEWER[0]


def _viewer(data: bytes) -> None:
    """One raw HTTP request through the viewer's handler in memory: no exception, a well-formed
    status line, 200 only for a Host naming the served address, never a CORS header."""
    import re

    try:
        response = _viewer_app().respond_bytes(data, port=VIEWER_PORT)
    except Exception as exc:  # noqa: BLE001
        raise Failure(f"{type(exc).__name__} escaped the request handler: {exc}") from exc
    if not response:
        return  # an empty or cut-off request line: the connection is closed unanswered
    m = re.match(rb"HTTP/1\.[01] (\d{3}) ", response)
    if not m:
        raise Failure(f"malformed status line: {response[:80]!r}")
    head = response.split(b"\r\n\r\n", 1)[0].lower()
    if b"access-control-" in head:
        raise Failure("the viewer sent a CORS header")
    # (http.client ends a header line at a bare CR too, as the email parser does)
    if m.group(1) == b"200" and not re.search(
        rb"(?i)(?:^|[\r\n])host:[ \t]*(?:127\.0\.0\.1|localhost):%d[ \t]*(?:[\r\n]|$)"
        % VIEWER_PORT,
        data,
    ):
        raise Failure(f"200 for a request without an allowed Host: {data[:200]!r}")


TARGETS = {
    "spec": _spec,
    "obj": _loader(".obj", _mesh),
    "ply": _loader(".ply", _mesh),
    "ply_gz": _loader(".ply.gz", _mesh),
    "transfer": _loader(".npz", _transfer),
    "coefficients": _loader(".json", _coefficients),
    "hdr": _loader(".hdr", _envmap),
    "exr": _loader(".exr", _envmap),
    "pfm": _loader(".pfm", _envmap),
    "glb": _loader(".glb", _glb),
    "jobs": _jobs,
    "viewer": _viewer,
}

SEEDS = Path(__file__).resolve().parent / "seeds"
# Inputs the fuzzer once failed on (named TARGET-free: the suffix picks the target), kept as tests.
REGRESSIONS = Path(__file__).resolve().parent / "regressions"
TARGET_OF_SUFFIX = {".hdr": "hdr", ".exr": "exr", ".pfm": "pfm"}


def seed_files(target: str) -> list[Path]:
    return (
        sorted(p for p in (SEEDS / target).iterdir() if p.is_file())
        if (SEEDS / target).is_dir()
        else []
    )
