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
the
mesh as given, as ``cgaprt bake --no-repair``). Every transfer is written
atomically as soon as its entry is done; DIR/summary.json (written last, atomically) lists for each
entry its status, timings, rays and the error message of a failed entry. A failing entry does not
stop the others. Errors of the job file itself (syntax, unknown fields, duplicate names) stop the
job before anything is baked.
"""

from __future__ import annotations

import json
import os
import re
import time
from contextlib import nullcontext
from pathlib import Path

from .._meta import MAX_BANDS
from ..core.conventions import UP_AXES
from ..io import atomic
from ..prt.bake import DEFAULT_MODE, MODES
from ..prt.cluster import connect
from .errors import one_line
from .inputs import bake_mesh_file

try:
    import tomllib
except ImportError:  # Python 3.10
    import tomli as tomllib

__all__ = ["run", "FIELDS"]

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
DEFAULTS = {
    "mode": DEFAULT_MODE,
    "bands": 3,
    "samples": 1024,
    "bounces": 1,
    "albedo": 1.0,
    "up": None,
    "seed": 0,
    "repair": True,
}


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
            raise ValueError(
                f"job file {str(p)!r}: {where} has unknown field(s) {sorted(bad)} "
                f"(allowed: {', '.join(sorted(allowed))})"
            )
        if where != "[defaults]" and not isinstance(table.get("mesh"), str):
            raise ValueError(f'job file {str(p)!r}: {where} needs mesh = "FILE"')
    entries = []
    for a in assets:
        e = {**DEFAULTS, **defaults, **a}
        e.setdefault("name", _name_of(a["mesh"]))
        if not e["mesh"].startswith("builtin:") and not os.path.isabs(e["mesh"]):
            e["mesh"] = str(p.parent / e["mesh"])
        entries.append(e)
    names = [str(e["name"]) for e in entries]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(
            f"job file {str(p)!r}: entry names must be unique (they name the output files), "
            f'repeated: {dup}; give each a name = "..."'
        )
    return entries


def _check_entry(e: dict) -> None:
    for key, kind in FIELDS.items():
        value = e[key]
        accepted = (int, float) if kind is float else kind  # TOML writes 1 for 1.0
        wrong = (
            not isinstance(value, bool)
            if kind is bool
            else isinstance(value, bool) or not isinstance(value, accepted)
        )
        if not (key == "up" and value is None) and wrong:
            raise ValueError(f"{key}: expected {kind.__name__}, got {value!r}")
    if not re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*", e["name"]):
        raise ValueError(f"name: {e['name']!r} is not a plain file name (letters, digits, _ . -)")
    if e["mode"] not in MODES:
        raise ValueError(f"mode: {e['mode']!r} is not one of {MODES}")
    if not 1 <= e["bands"] <= MAX_BANDS:
        raise ValueError(f"bands: must be between 1 and {MAX_BANDS}, got {e['bands']}")
    for key, low in (("samples", 1), ("bounces", 1), ("seed", 0)):
        if e[key] < low:
            raise ValueError(f"{key}: must be >= {low}, got {e[key]}")
    if e["up"] is not None and e["up"] not in UP_AXES:
        raise ValueError(f"up: must be {' or '.join(map(repr, UP_AXES))}, got {e['up']!r}")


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
                **{
                    k: e[k]
                    for k in (
                        "mode",
                        "bands",
                        "samples",
                        "bounces",
                        "albedo",
                        "up",
                        "seed",
                        "repair",
                    )
                },
            }
            t0 = time.perf_counter()
            try:
                _check_entry(e)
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
                rec.update(status="error", output=None, error=one_line(exc))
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
    atomic.write_text(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    return summary
