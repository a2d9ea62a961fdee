"""bake-probes: a relightable probe volume of a scene (cgaprt.prt.probes; docs/probes.md)."""

from __future__ import annotations

import argparse
import math

from ..core import validate
from ..io.mesh import default_up, to_z_up
from ..prt.bake import DEFAULT_BANDS, DEFAULT_SAMPLES
from ..prt.probes import bake_probes, save_probes
from ..render.probe_web import save_three_probes
from .args import (
    EPILOG,
    UP_CHOICES,
    add_scheduler,
    bands_arg,
    check_output,
    numbers,
    positive_int,
)
from .inputs import load_mesh_spec, load_transfer

MAX_AXIS = 4096


def resolution_arg(text: str) -> tuple[int, int, int]:
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(
            f"--resolution needs 3 comma-separated integers NX,NY,NZ, got {text!r}"
        )
    try:
        res = tuple(int(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--resolution: {text!r} is not three integers NX,NY,NZ"
        ) from None
    if not all(1 <= r <= MAX_AXIS for r in res):
        raise argparse.ArgumentTypeError(
            f"--resolution: every count must be between 1 and {MAX_AXIS}, got {text!r}"
        )
    return res  # type: ignore[return-value]


def spacing_arg(text: str) -> float:
    try:
        s = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--spacing must be a number, got {text!r}") from None
    if not (math.isfinite(s) and s > 0):
        raise argparse.ArgumentTypeError(f"--spacing must be a finite number > 0, got {text!r}")
    return s


def bounds_arg(text: str):
    vals = numbers(text, 6, "--bounds X0,Y0,Z0,X1,Y1,Z1")
    lo, hi = vals[:3], vals[3:]
    if not all(b > a for a, b in zip(lo, hi)):
        raise argparse.ArgumentTypeError(
            f"--bounds: the high corner must exceed the low one on every axis, got {text!r}"
        )
    return lo, hi


def fraction_arg(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--max-backface must be a number, got {text!r}") from None
    if not 0 <= v <= 1:
        raise argparse.ArgumentTypeError(f"--max-backface must be in [0, 1], got {text!r}")
    return v


def bounces_arg(text: str) -> int:
    try:
        b = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--bounces must be an integer, got {text!r}") from None
    if not 0 <= b <= validate.MAX_BOUNCES:
        raise argparse.ArgumentTypeError(
            f"--bounces must be between 0 and {validate.MAX_BOUNCES}, got {b}"
        )
    return b


def cmd_bake_probes(args) -> None:
    out = check_output(args.output, [".npz"])
    if args.chunk_size is not None and args.scheduler is None:
        raise ValueError("--chunk-size is for a bake on a cluster; give --scheduler too")
    three = None if args.three is None else check_output(args.three, [".bin"])
    if three is not None and args.bands < 3:
        raise ValueError(
            f"--three needs --bands 3 or more (three.js probes are L2), got {args.bands}"
        )
    up = args.up or default_up(args.scene)
    mesh = to_z_up(load_mesh_spec(args.scene), up)
    surface = None
    if args.transfer is not None:
        t = load_transfer(args.transfer, mesh)  # checks the vertex count and the mesh hash
        if t.bands != args.bands:
            raise ValueError(
                f"--transfer {args.transfer!r} has {t.bands} bands, --bands is {args.bands}"
            )
        surface = t.coeffs
    grid = bake_probes(
        mesh.vertices,
        mesh.faces,
        mesh.normals,
        bounds=args.bounds,
        resolution=args.resolution,
        spacing=args.spacing,
        margin=args.margin,
        bands=args.bands,
        samples=args.samples,
        surface_samples=args.surface_samples,
        bounces=args.bounces,
        albedo=args.albedo,
        seed=args.seed,
        threads=args.threads,
        max_backface=args.max_backface,
        max_offset=args.max_offset,
        surface_transfer=surface,
        depth_resolution=args.depth_resolution,
        repair=not args.no_repair,
        progress=not args.no_progress,
        scheduler=args.scheduler,
        chunk_size=args.chunk_size,
    )
    grid.info["mesh_up"] = up
    save_probes(out, grid)
    if three is not None:
        save_three_probes(three, grid)
    s = grid.info["states"]
    nx, ny, nz = grid.resolution
    c = grid.info.get("cluster")
    where = "" if c is None else f", on {c['workers']} workers of {args.scheduler}"
    print(
        f"wrote {out} ({nx}x{ny}x{nz} probes, {args.bands} bands, spacing "
        f"{', '.join(f'{x:.4g}' for x in grid.spacing)}; {s['valid']} valid, {s['offset']} "
        f"offset, {s['dilated']} dilated, {s['empty']} empty; "
        f"{grid.info['probe_rays']} probe rays in {grid.info['seconds']:.1f} s{where})"
    )


def add_bake_probes(sub) -> None:
    p = sub.add_parser(
        "bake-probes",
        help="bake a relightable probe volume of a scene (NPZ)",
        epilog=EPILOG,
        description="Bake a grid of probes, each a matrix M (n^2 x n^2) from the distant light's "
        "SH to the SH of the radiance arriving at the probe (escaping rays carry the light, front "
        "hits the surface's interreflected transfer, back hits count toward invalidity), with "
        "validity, virtual offsets, dilation and octahedral depth moments for leak control "
        "(docs/probes.md). Coordinates are in cgaprt's z-up frame (after --up).",
    )
    p.add_argument("scene", metavar="SCENE", help="mesh or glTF scene file, or builtin:demo")
    p.add_argument("-o", "--output", required=True, metavar="PROBES.npz")
    grid = p.add_mutually_exclusive_group()
    grid.add_argument(
        "--resolution",
        type=resolution_arg,
        default=None,
        metavar="NX,NY,NZ",
        help="probes per axis over the bounds (default 8,8,8)",
    )
    grid.add_argument(
        "--spacing",
        type=spacing_arg,
        default=None,
        metavar="S",
        help="probe spacing: ceil(size / S) probes per axis, the bounds grown about their centre",
    )
    p.add_argument(
        "--bounds",
        type=bounds_arg,
        default=None,
        metavar="X0,Y0,Z0,X1,Y1,Z1",
        help="the grid's box (z-up frame; default the scene's box plus --margin)",
    )
    p.add_argument(
        "--margin",
        type=float,
        default=0.05,
        help="default bounds' margin as a fraction of the scene's diagonal (default 0.05)",
    )
    p.add_argument(
        "--bands",
        type=bands_arg,
        default=DEFAULT_BANDS,
        help=f"SH bands n (default {DEFAULT_BANDS})",
    )
    p.add_argument(
        "--samples",
        type=positive_int("--samples", validate.MAX_SAMPLES),
        default=512,
        help="SH rays per probe (default 512)",
    )
    p.add_argument(
        "--surface-samples",
        type=positive_int("--surface-samples", validate.MAX_SAMPLES),
        default=DEFAULT_SAMPLES,
        help="directions per vertex of the surface bake the rays gather (default "
        f"{DEFAULT_SAMPLES})",
    )
    p.add_argument(
        "--bounces", type=bounces_arg, default=1, help="surface interreflection bounces (default 1)"
    )
    p.add_argument("--albedo", type=float, default=1.0, help="diffuse albedo (default 1)")
    p.add_argument(
        "--up",
        choices=UP_CHOICES,
        default=None,
        help="the file's up axis (default y for glTF, z otherwise), as for bake",
    )
    p.add_argument(
        "--threads",
        type=positive_int("--threads", validate.MAX_THREADS),
        default=0,
        help="ray-tracing threads (default: all cores)",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the sample sets (default 0)")
    p.add_argument(
        "--max-backface",
        type=fraction_arg,
        default=0.1,
        help="a probe with more than this fraction of back-face hits is invalid (default 0.1)",
    )
    p.add_argument(
        "--max-offset",
        type=float,
        default=0.5,
        metavar="CELLS",
        help="the longest virtual offset of an invalid probe, in cells (default 0.5)",
    )
    p.add_argument(
        "--transfer",
        default=None,
        metavar="TRANSFER.npz",
        help="gather this surface transfer (cgaprt bake of the same scene and --up, interreflected "
        "with the bounces and albedo wanted) instead of baking one",
    )
    p.add_argument(
        "--depth-resolution",
        type=positive_int("--depth-resolution", 64),
        default=16,
        help="texels per side of each probe's octahedral depth map (default 16)",
    )
    p.add_argument(
        "--three",
        default=None,
        metavar="PROBES.bin",
        help="also write the grid for three.js (web/cgaprt_probes.mjs makes a LightProbeGridWebGL)",
    )
    add_scheduler(p)
    p.add_argument(
        "--chunk-size",
        type=positive_int("--chunk-size", 2**40),
        default=None,
        metavar="PROBES",
        help="probes per cluster task (default: automatic, about 4 tasks per worker thread)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-repair", action="store_true", help="bake the mesh as given (as bake)")
    p.set_defaults(func=cmd_bake_probes)
