"""`cgaprt bake-texels`: per-texel transfer (relightable SH lightmaps, cgaprt.prt.texels) of a mesh,
in the mesh's own lightmap UVs or an xatlas atlas, written to one .npz."""

from __future__ import annotations

import argparse
import math

from ..core import validate
from ..io.base_colour import read_base_colour
from ..io.mesh import default_up, to_z_up
from ..io.uv_atlas import MAX_ATLAS_SIZE, MAX_PADDING, choose_atlas
from ..prt.bake import DEFAULT_BANDS
from ..prt.texels import MODES, bake_texels, save_texels
from .args import EPILOG, UP_CHOICES, add_scheduler, bands_arg, check_output, positive_int
from .cmd_bake import albedo_arg
from .inputs import ALBEDO_FROM_FILE, load_mesh_spec


def _atlas_size(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--atlas-size must be an integer, got {text!r}") from None
    if not 8 <= v <= MAX_ATLAS_SIZE:
        raise argparse.ArgumentTypeError(
            f"--atlas-size must be between 8 and {MAX_ATLAS_SIZE} texels, got {v}"
        )
    return v


def _density(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--texel-density must be a number of texels per unit, got {text!r}"
        ) from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(
            f"--texel-density must be a positive finite number, got {text!r}"
        )
    return v


def cmd_bake_texels(args) -> None:
    out = check_output(args.output, [".npz"])
    if args.chunk_size is not None and args.scheduler is None:
        raise ValueError("--chunk-size is for a bake on a cluster; give --scheduler too")
    up = args.up or (default_up(args.mesh) if not args.mesh.startswith("builtin:") else "z")
    mesh = to_z_up(load_mesh_spec(args.mesh), up)
    albedo, base_colour = args.albedo, None
    if albedo == ALBEDO_FROM_FILE:
        # the material: vertex colours x baseColorFactor (Mesh.colours) x baseColorTexture
        if not args.mesh.startswith("builtin:"):
            base_colour = read_base_colour(args.mesh, mesh.vertices, mesh.faces)
        if mesh.colours is None and base_colour is None:
            raise ValueError(
                f"--albedo {ALBEDO_FROM_FILE}: mesh {args.mesh!r} has no colours (glTF COLOR_0, "
                "a material baseColorFactor or baseColorTexture, OBJ/PLY vertex colours)"
            )
        albedo = 1.0 if mesh.colours is None else mesh.colours
    atlas = choose_atlas(
        mesh.vertices,
        mesh.faces,
        mesh.normals,
        path=None if args.mesh.startswith("builtin:") else args.mesh,
        uv=args.uv,
        atlas_size=args.atlas_size,
        texel_density=args.texel_density,
        padding=args.padding,
    )
    t = bake_texels(
        mesh,
        atlas=atlas,
        bands=args.bands,
        mode=args.mode,
        samples=args.samples,
        bounces=args.bounces,
        albedo=albedo,
        base_colour=base_colour,
        seed=args.seed,
        scheduler=args.scheduler,
        chunk_size=args.chunk_size,
    )
    t.info["mesh_up"] = up
    storage = save_texels(
        out, t, dtype="float32" if args.float32 else "float16", bits=args.quantize
    )
    i = t.info
    where = f", on {i['cluster']['workers']} workers of {args.scheduler}" if "cluster" in i else ""
    rgb = ", RGB (H, W, n^2, 3)" if t.channels == 3 else ""
    print(
        f"wrote {out} ({atlas.width}x{atlas.height} texels from {atlas.source}, "
        f"{i['texels_baked']} baked, {args.bands} bands, {args.mode}, up {up}{rgb}{where})"
    )
    print(
        f"  {i['texels_moved']} texels moved out of geometry, {i['texels_inside']} inside "
        f"(filled from neighbours), {i['texels_gutter']} gutter texels filled; "
        f"{i['rays']} rays in {i['seconds']:.1f} s"
    )
    print(
        f"  storage {storage['encoding']}: max error {storage['max_abs']:.3g} "
        f"({100 * storage['max_relative_to_peak']:.3g}% of the largest coefficient), "
        f"RMS {storage['rms']:.3g}"
    )


def add_bake_texels(sub) -> None:
    p = sub.add_parser(
        "bake-texels",
        help="bake per-texel PRT transfer (SH lightmaps) of a mesh (NPZ)",
        epilog=EPILOG,
        description="Precompute the diffuse transfer of every texel of a lightmap atlas: the "
        "mesh's own lightmap UVs (glTF TEXCOORD_1, or TEXCOORD_0 / OBJ vt when no triangles "
        "overlap) or an xatlas atlas; the texture (H, W, n^2), its coverage and the atlas UVs go "
        "to one .npz (docs/texels.md).",
    )
    p.add_argument("mesh", metavar="MESH", help="mesh file (OBJ, PLY, GLB, glTF, ...) or builtin:")
    p.add_argument("-o", "--output", required=True, metavar="TEXELS.npz")
    size = p.add_mutually_exclusive_group()
    size.add_argument(
        "--atlas-size",
        type=_atlas_size,
        default=None,
        metavar="N",
        help="the atlas's longer side in texels (default 512)",
    )
    size.add_argument(
        "--texel-density",
        type=_density,
        default=None,
        metavar="TEXELS_PER_UNIT",
        help="texels per unit of length (the atlas size follows)",
    )
    p.add_argument(
        "--padding",
        type=positive_int("--padding", MAX_PADDING),
        default=2,
        help="empty texels between charts of an xatlas atlas, filled by dilation (default 2)",
    )
    p.add_argument(
        "--uv",
        choices=("auto", "mesh", "xatlas"),
        default="auto",
        help="auto: the mesh's lightmap UVs if it has usable ones, else xatlas (default)",
    )
    p.add_argument(
        "--bands", type=bands_arg, default=DEFAULT_BANDS, help=f"SH bands (default {DEFAULT_BANDS})"
    )
    p.add_argument("--mode", choices=MODES, default="shadowed", help="default shadowed")
    p.add_argument(
        "--samples",
        type=positive_int("--samples", validate.MAX_SAMPLES),
        default=256,
        help="directions per texel (default 256)",
    )
    p.add_argument(
        "--bounces",
        type=positive_int("--bounces", validate.MAX_BOUNCES),
        default=1,
        help="interreflection bounces (interreflected mode)",
    )
    p.add_argument(
        "--albedo",
        type=albedo_arg,
        default=1.0,
        help="diffuse albedo: a number (default 1), R,G,B, or 'file' for the mesh file's material "
        "(vertex colours x glTF baseColorFactor x baseColorTexture per texel); a colour that is "
        "not grey gives the RGB transfer",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the direction set (default 0)")
    p.add_argument("--up", choices=UP_CHOICES, default=None, help="the file's up axis")
    p.add_argument("--float32", action="store_true", help="store float32 (default float16)")
    p.add_argument(
        "--quantize",
        type=int,
        choices=(8, 16),
        default=None,
        metavar="BITS",
        help="store 8- or 16-bit integers with per-coefficient scale and bias (error reported)",
    )
    add_scheduler(p)
    p.add_argument(
        "--chunk-size",
        type=positive_int("--chunk-size", 2**40),
        default=None,
        metavar="TEXELS",
        help="texels per cluster task (default: automatic, about 4 tasks per worker thread)",
    )
    p.set_defaults(func=cmd_bake_texels)
