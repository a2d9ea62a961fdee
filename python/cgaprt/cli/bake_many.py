"""`cgaprt bake-many JOB.toml -o DIR`: bake the transfer of many meshes, locally or on one Dask
cluster.

Job file (TOML)::

    [defaults]            # optional: values every asset inherits
    mode = "interreflected"
    samples = 1024

    [[asset]]
    name = "bunny"        # output DIR/bunny.npz; default: the mesh file name without its extensions
    mesh = "bunny.ply"    # relative paths are relative to the job file; builtin:demo works too
    bounces = 2

Fields (defaults as ``cgaprt bake``): mesh (required), name, mode ("shadowed"), bands (3), samples
(1024), bounces (1), albedo (1.0), up ("z", or "y" for glTF), seed (0), repair (true; false bakes
the mesh as given, as ``cgaprt bake --no-repair``). Every transfer is written atomically as soon as
its entry is done; DIR/summary.json (written last, atomically, always JSON: TOML dates as ISO text)
lists for each entry its status, timings, rays and the error message of a failed entry (at most
300 characters). A failing entry (a field of the wrong type or range: ``samples: expected int, got
1979-05-27 (a TOML date)``) does not stop the others. Errors of the job file itself (syntax, unknown
fields, a missing or empty mesh, duplicate names) stop the job before anything is baked, naming the
file and the table (``[[asset]] 3``, counting from 1).
"""

from __future__ import annotations

import datetime as dt
import json
import math
import os
import re
import time
from collections import Counter
from contextlib import nullcontext
from pathlib import Path

from .._meta import MAX_BANDS
from ..core.conventions import UP_AXES
from ..io import atomic
from ..prt.bake import DEFAULT_BANDS, DEFAULT_BOUNCES, DEFAULT_MODE, DEFAULT_SAMPLES, MODES
from ..prt.cluster import connect
from .errors import one_line
from .inputs import bake_mesh_file

try:
    import tomllib
except ImportError:  # Python 3.10
    import tomli as tomllib

__all__ = ["run", "load_job", "check_entry", "json_safe", "failure_message", "FIELDS"]
_SHOWN = 5  # names or failures a message lists before "and N more"
_PLAIN_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*")
_ERROR_CHARS = 300  # an entry's error message, at most (summary.json and the final line)

FIELDS = {
    "name": str,
    "mesh": str,
    "mode": str,
    "bands": int,
    "samples": int,
    "bounces": int,
    "albedo": float,
    "up": str,
    "seed": int,
    "repair": bool,
}
DEFAULTS = {"mode": DEFAULT_MODE, "bands": DEFAULT_BANDS, "samples": DEFAULT_SAMPLES}
DEFAULTS |= {"bounces": DEFAULT_BOUNCES, "albedo": 1.0, "up": None, "seed": 0, "repair": True}
_RECORDED = ("mode", "bands", "samples", "bounces", "albedo", "up", "seed", "repair")


def _name_of(mesh: str) -> str:
    base = mesh.split(":", 1)[1] if mesh.startswith("builtin:") else Path(mesh).name
    return base.split(".", 1)[0] or base


def load_job(path: str | os.PathLike) -> list[dict]:
    """The job's entries, each with every field (defaults filled in, name decided); raises
    ValueError
    naming the file for problems of the job as a whole. Field values are checked per entry, in
    run."""
    p = Path(path)
    try:
        doc = tomllib.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise FileNotFoundError(f"job file {str(p)!r} does not exist") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"job file {str(p)!r} is not valid TOML: {exc}") from None
    unknown = set(doc) - {"defaults", "asset"}
    if unknown:
        raise ValueError(
            f"job file {str(p)!r}: unknown top-level key(s) {sorted(unknown)} (allowed: "
            "[defaults], [[asset]])"
        )
    defaults, assets = doc.get("defaults", {}), doc.get("asset", [])
    if not isinstance(defaults, dict) or not isinstance(assets, list) or not assets:
        raise ValueError(
            f"job file {str(p)!r}: needs one or more [[asset]] tables (and optionally one "
            "[defaults] table)"
        )
    tables = [("[defaults]", defaults, set(DEFAULTS))] + [
        (f"[[asset]] {i + 1}", a, set(FIELDS)) for i, a in enumerate(assets)
    ]
    for where, table, allowed in tables:
        if not isinstance(table, dict):
            raise ValueError(f"job file {str(p)!r}: {where} is not a table")
        bad = set(table) - allowed
        if bad:
            shown = sorted(bad)[:_SHOWN]
            more = f" and {len(bad) - _SHOWN} more" if len(bad) > _SHOWN else ""
            raise ValueError(
                f"job file {str(p)!r}: {where} has unknown field(s) {shown}{more} "
                f"(allowed: {', '.join(sorted(allowed))})"
            )
        if where == "[defaults]":
            continue
        mesh = table.get("mesh")
        if not isinstance(mesh, str):
            got = "" if mesh is None else f", got {_show(mesh)}"
            raise ValueError(f'job file {str(p)!r}: {where} needs mesh = "FILE"{got}')
        if not mesh.strip():
            raise ValueError(
                f'job file {str(p)!r}: {where} mesh: empty (give mesh = "FILE" or builtin:NAME)'
            )
    entries = []
    for i, a in enumerate(assets):
        e = {**DEFAULTS, **defaults, **a}
        if "name" not in e:
            e["name"] = _name_of(a["mesh"])
            if not _PLAIN_NAME.fullmatch(e["name"]):
                raise ValueError(
                    f"job file {str(p)!r}: [[asset]] {i + 1} mesh: {_show(a['mesh'])} gives no "
                    'plain output file name; add name = "..." (letters, digits, _ . -)'
                )
        if not e["mesh"].startswith("builtin:") and not os.path.isabs(e["mesh"]):
            e["mesh"] = str(p.parent / e["mesh"])
        entries.append(e)
    counts = Counter(str(e["name"]) for e in entries)  # linear: 30,000 entries in milliseconds
    dup = sorted(n for n, k in counts.items() if k > 1)
    if dup:
        more = f" and {len(dup) - _SHOWN} more" if len(dup) > _SHOWN else ""
        raise ValueError(
            f"job file {str(p)!r}: entry names must be unique (they name the output files), "
            f'repeated: {dup[:_SHOWN]}{more}; give each a name = "..."'
        )
    return entries


def _show(value) -> str:
    """A field value as the user wrote it (a TOML date or time as its ISO text), at most 80
    characters."""
    if isinstance(value, (dt.date, dt.time)):
        return _short(f"{value.isoformat()} (a TOML {type(value).__name__})")
    return _short(repr(value))


def _short(text: str, limit: int = 80) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def json_safe(value):
    """``value`` as JSON can hold it: TOML dates and times as ISO text, NaN and infinities as
    text ("nan", "inf"), anything else unknown as its repr."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, (dt.date, dt.time)):
        return value.isoformat()
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    if value is None or isinstance(value, (str, int, float)):
        return value
    return repr(value)


def failure_message(summary: dict, shown: int = _SHOWN) -> str:
    """One bounded line for the failed entries of a summary: how many, then the first ``shown``
    (each error cut to _ERROR_CHARS characters)."""
    entries = summary["entries"]
    failed = [e for e in entries if e["status"] != "ok"]
    text = f"{len(failed)} of {len(entries)} entries failed: " + "; ".join(
        f"{_short(str(e['name']))}: {e['error']}" for e in failed[:shown]
    )
    if len(failed) > shown:
        text += f"; and {len(failed) - shown} more (see summary.json)"
    return text


def check_entry(e: dict) -> None:
    """One entry's field values checked (types, ranges); ValueError "FIELD: ..." otherwise."""
    for key, kind in FIELDS.items():
        value = e[key]
        accepted = (int, float) if kind is float else kind  # TOML writes 1 for 1.0
        wrong = (
            not isinstance(value, bool)
            if kind is bool
            else isinstance(value, bool) or not isinstance(value, accepted)
        )
        if not (key == "up" and value is None) and wrong:
            raise ValueError(f"{key}: expected {kind.__name__}, got {_show(value)}")
    if not _PLAIN_NAME.fullmatch(e["name"]):
        raise ValueError(
            f"name: {_show(e['name'])} is not a plain file name (letters, digits, _ . -)"
        )
    if e["mode"] not in MODES:
        raise ValueError(f"mode: {_show(e['mode'])} is not one of {MODES}")
    if not 1 <= e["bands"] <= MAX_BANDS:
        raise ValueError(f"bands: must be between 1 and {MAX_BANDS}, got {e['bands']}")
    for key, low in (("samples", 1), ("bounces", 1), ("seed", 0)):
        if e[key] < low:
            raise ValueError(f"{key}: must be >= {low}, got {e[key]}")
    if not math.isfinite(e["albedo"]):
        raise ValueError(f"albedo: must be a finite number, got {e['albedo']!r}")
    if e["up"] is not None and e["up"] not in UP_AXES:
        raise ValueError(f"up: must be {' or '.join(map(repr, UP_AXES))}, got {_show(e['up'])}")


def run(
    job: str | os.PathLike, out_dir: str | os.PathLike, scheduler=None, progress: bool = True
) -> dict:
    """Bake every entry of `job` into `out_dir` (created if missing) and write summary.json there;
    returns the summary. scheduler: as cgaprt.bake (one connection for the whole job)."""
    entries = load_job(job)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise FileExistsError(f"output {str(out)!r} exists and is not a directory")
    if not (out.parent if str(out.parent) else Path(".")).is_dir():
        raise FileNotFoundError(f"parent directory of output {str(out)!r} does not exist")
    t_job = time.perf_counter()
    connection = nullcontext(None)
    if scheduler is not None:
        connection = connect(scheduler)
    records = []
    with connection as client:
        out.mkdir(exist_ok=True)
        for e in entries:
            rec = {
                "name": e["name"],
                "mesh": e["mesh"],
                "output": f"{e['name']}.npz",
                "status": "ok",
                **{k: e[k] for k in _RECORDED},
            }
            t0 = time.perf_counter()
            try:
                check_entry(e)
                t, mesh, _ = bake_mesh_file(
                    e["mesh"],
                    out / rec["output"],
                    e["bands"],
                    e["mode"],
                    e["samples"],
                    bounces=e["bounces"],
                    albedo=e["albedo"],
                    seed=e["seed"],
                    up=e["up"],
                    progress=progress,
                    scheduler=client,
                    repair=e["repair"],
                )
                rays = int(t.info["occlusion_rays"]) + int(t.info["intersection_rays"])
                rec.update(
                    up=t.info["mesh_up"],
                    vertices=len(mesh.vertices),
                    occlusion_rays=int(t.info["occlusion_rays"]),
                    intersection_rays=int(t.info["intersection_rays"]),
                    bake_seconds=float(t.info["seconds"]),
                    rays_per_second=rays / max(1e-9, float(t.info["seconds"])),
                    error=None,
                )
                print(
                    f"{e['name']}: wrote {out / rec['output']} ({len(mesh.vertices)} vertices, "
                    f"{e['mode']})",
                    flush=True,
                )
            except Exception as exc:  # reported by name; the other entries still run
                if os.environ.get("CGAPRT_DEBUG"):
                    raise
                error = one_line(exc)
                if len(error) > _ERROR_CHARS:
                    error = error[: _ERROR_CHARS - 3] + "..."
                rec.update(status="error", output=None, error=error)
                print(f"{e['name']}: error: {rec['error']}", flush=True)
            rec["seconds"] = time.perf_counter() - t0
            records.append(rec)
    summary = {
        "format": "cgaprt-bake-many",
        "format_version": 1,
        "job": str(Path(job).resolve()),
        "scheduler": scheduler if isinstance(scheduler, str) or scheduler is None else "client",
        "seconds": time.perf_counter() - t_job,
        "failed": sum(r["status"] != "ok" for r in records),
        "entries": records,
    }
    text = json.dumps(json_safe(summary), indent=2, allow_nan=False)
    atomic.write_text(out / "summary.json", text + "\n")
    return summary
