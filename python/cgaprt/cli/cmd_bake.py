"""The bake commands: bake (one mesh or glTF scene), bake-many (a TOML job file)."""

from __future__ import annotations

import argparse
import math

from ..core import validate
from ..io.mesh_checks import report_lines
from ..prt.bake import DEFAULT_BANDS, DEFAULT_BOUNCES, DEFAULT_MODE, DEFAULT_SAMPLES, MODES
from . import bake_many
from .args import EPILOG, UP_CHOICES, add_scheduler, bands_arg, check_output, positive_int
from .inputs import ALBEDO_FROM_FILE, bake_mesh_file


def albedo_arg(text: str):
    """--albedo: a number, R,G,B (three numbers) or 'file'; each number finite and >= 0."""
    if text == ALBEDO_FROM_FILE:
        return text
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        values = []
    if len(values) not in (1, 3) or not all(math.isfinite(v) and v >= 0 for v in values):
        raise argparse.ArgumentTypeError(
            f"expected a number, R,G,B (each finite and >= 0) or {ALBEDO_FROM_FILE}, got {text!r}"
        )
    return values[0] if len(values) == 1 else tuple(values)


def cmd_bake(args) -> None:
    out = check_output(args.output, [".npz"])
    if args.chunk_size is not None and args.scheduler is None:
        raise ValueError("--chunk-size is for a bake on a cluster; give --scheduler too")
    t, mesh, parts = bake_mesh_file(
        args.mesh,
        out,
        args.bands,
        args.mode,
        args.samples,
        bounces=args.bounces,
        albedo=args.albedo,
        seed=args.seed,
        up=args.up,
        progress=not args.no_progress,
        scheduler=args.scheduler,
        chunk_size=args.chunk_size,
        repair=not args.no_repair,
    )
    scene = f", {len(parts)} meshes baked as one scene" if len(parts) > 1 else ""
    rgb = ", RGB (V, n^2, 3)" if t.coeffs.ndim == 3 else ""
    where = (
        f", on {t.info['cluster']['workers']} workers of {args.scheduler}"
        if "cluster" in t.info
        else ""
    )
    print(
        f"wrote {out} ({len(mesh.vertices)} vertices, {args.bands} bands, {args.mode}, up "
        f"{t.info['mesh_up']}{rgb}{scene}{where})"
    )
    for line in report_lines(t.info):
        print("  " + line)


def cmd_bake_many(args) -> None:
    summary = bake_many.run(
        args.job, args.output, scheduler=args.scheduler, progress=not args.no_progress
    )
    failed = [e for e in summary["entries"] if e["status"] != "ok"]
    print(
        f"wrote {len(summary['entries']) - len(failed)} of {len(summary['entries'])} transfers and "
        f"summary.json to {args.output} in {summary['seconds']:.1f} s"
    )
    if failed:
        raise RuntimeError(bake_many.failure_message(summary))


def add_bake(sub) -> None:
    p = sub.add_parser(
        "bake",
        help="bake per-vertex PRT transfer of a mesh (NPZ)",
        epilog=EPILOG,
        description="Precompute the diffuse transfer matrix (V, n^2), or (V, n^2, 3) for a "
        "coloured albedo, of a mesh (OBJ, PLY, PLY.gz, "
        "STL, OFF, or builtin:demo) or of a glTF scene (.glb/.gltf: every mesh and node transform "
        "baked as one scene, so meshes shadow each other; the transfer records which rows belong "
        "to which mesh).",
    )
    p.add_argument(
        "mesh",
        metavar="MESH",
        help="mesh or glTF scene file (OBJ, PLY, PLY.gz, STL, OFF, GLB, glTF), or builtin:demo / "
        "builtin:sphere",
    )
    p.add_argument("-o", "--output", required=True, metavar="TRANSFER.npz")
    p.add_argument(
        "--bands",
        type=bands_arg,
        default=DEFAULT_BANDS,
        help="number of SH bands n: the transfer has n^2 coefficients per vertex (default "
        f"{DEFAULT_BANDS})",
    )
    p.add_argument(
        "--mode",
        choices=MODES,
        default=DEFAULT_MODE,
        help="unshadowed: cosine only; shadowed: cosine times visibility (rays); interreflected: "
        "plus "
        f"diffuse bounces (default {DEFAULT_MODE}, as cgaprt.bake)",
    )
    p.add_argument(
        "--samples",
        type=positive_int("--samples", validate.MAX_SAMPLES),
        default=DEFAULT_SAMPLES,
        help=f"directions per vertex (default {DEFAULT_SAMPLES})",
    )
    p.add_argument(
        "--bounces",
        type=positive_int("--bounces", validate.MAX_BOUNCES),
        default=DEFAULT_BOUNCES,
        help="interreflection bounces (interreflected mode)",
    )
    p.add_argument(
        "--albedo",
        type=albedo_arg,
        default=1.0,
        metavar="ALBEDO",
        help="diffuse albedo: a number (default 1), R,G,B, or 'file' for the mesh file's vertex "
        "colours (glTF COLOR_0 times the material's baseColorFactor; OBJ/PLY vertex colours); "
        "a colour that is not grey bakes an RGB transfer (V, n^2, 3) (docs/bake.md, Colour)",
    )
    p.add_argument(
        "--seed",
        type=int,
        default=0,
        help="seed of the stratified direction set: the same seed gives the same transfer bit for "
        "bit (default 0)",
    )
    p.add_argument(
        "--up",
        choices=UP_CHOICES,
        default=None,
        help="the mesh file's up axis (default: y for glTF, which is y-up by definition, z "
        "otherwise); a y-up "
        "mesh is rotated into cgaprt's z-up light frame (+90 deg about x) before baking, and "
        "render and export do the same",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument(
        "--no-repair",
        action="store_true",
        help="bake the mesh as given: no seam welding, no winding fix, no recomputed normals (the "
        "checks are still reported; see cgaprt.io.mesh_checks)",
    )
    add_scheduler(p)
    p.add_argument(
        "--chunk-size",
        type=positive_int("--chunk-size", 2**40),
        default=None,
        metavar="VERTICES",
        help="vertices per cluster task (default: automatic, about 4 tasks per worker thread)",
    )
    p.set_defaults(func=cmd_bake)


def add_bake_many(sub) -> None:
    p = sub.add_parser(
        "bake-many",
        help="bake the transfer of many meshes listed in a TOML job file",
        epilog=EPILOG,
        description="Bake every [[asset]] of a TOML job file (fields: name, mesh, mode, bands, "
        "samples, "
        "bounces, albedo, up, seed, repair; a [defaults] table for all; paths relative to the job "
        "file) into DIR/NAME.npz, each written atomically, and DIR/summary.json with "
        "per-entry timings, rays and errors. A failing entry is reported by name, the "
        "others still finish; the exit status is 1 if any failed.",
    )
    p.add_argument("job", metavar="JOB.toml")
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    add_scheduler(p)
    p.set_defaults(func=cmd_bake_many)
