"""The commands of the applications: visualize (the CGA-SH construction), demo, reproduce (the
paper's tables)."""

from __future__ import annotations

from pathlib import Path

from ..apps import demo, reproduce, visualize
from ..apps.plotting import pyplot
from ..core import validate
from ..prt.bake import DEFAULT_SAMPLES
from .args import EPILOG, add_rotation, bands_arg, positive_int, rotor_of, size_arg


def cmd_visualize(args) -> None:
    if Path(args.output).suffix.lower() in (".png", ".jpg", ".svg", ".pdf"):
        raise ValueError(
            f"-o {args.output!r}: visualize writes three PNGs into a directory; give a directory "
            "name (e.g. -o cga)"
        )
    pyplot()  # a missing matplotlib: one line naming the extra, and no output directory
    files = visualize.run(args.output, bands=args.bands, rotor=rotor_of(args), method=args.method)
    print(f"wrote {len(files)} files to {args.output}")


def cmd_demo(args) -> None:
    result = demo.run(
        args.output, size=args.size, samples=args.samples, progress=not args.no_progress
    )
    print(
        f"wrote {len(result['files'])} files to {args.output} in {result['timings']['total']:.1f} "
        f"s (report: {result['report']})"
    )


def cmd_reproduce(args) -> None:
    files = reproduce.run(
        args.output,
        data_dir=args.data,
        progress=not args.no_progress,
        quick=args.quick,
        builtin_lights=args.builtin_lights,
    )
    print(f"wrote {len(files)} files to {args.output}")


def add_visualize(sub) -> None:
    p = sub.add_parser(
        "visualize",
        help="draw the CGA-SH spheres, lobes and basis lines before/after a rotor (PNG)",
        epilog=EPILOG,
        description="Draw the paper's CGA construction of the SH basis: each basis function's "
        "spheres, lobe "
        "directions and lines, before and after the rotor, as PNG pictures in the output "
        "directory (needs matplotlib: pip install 'cgaprt[plots]').",
    )
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument("--bands", type=bands_arg, default=3)
    add_rotation(p, required=False)
    p.set_defaults(func=cmd_visualize)


def add_demo(sub) -> None:
    p = sub.add_parser(
        "demo",
        help="built-in scene, paper light, exact vs paper rotation: PNGs and a report",
        epilog=EPILOG,
        description="Bake shadowed 3-band transfer for a built-in scene, light it with the paper's "
        "analytic "
        "light (equation 29), rotate the light 190 degrees about y by the exact rotation and by "
        "the paper's method, and write the pictures, the three lights (light.json, "
        "light_rotated_exact.json, light_rotated_paper.json), transfer.npz, scene.glb and "
        "report.md.",
    )
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument("--size", type=size_arg, default=(640, 480), metavar="WxH")
    p.add_argument(
        "--samples",
        type=positive_int("--samples", validate.MAX_SAMPLES),
        default=DEFAULT_SAMPLES,
        help="bake directions per vertex",
    )
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_demo)


def add_reproduce(sub) -> None:
    p = sub.add_parser(
        "reproduce",
        help="regenerate the paper's Tables 2, 3 and 7-10 beside its printed numbers",
        epilog=EPILOG,
        description="Recompute the paper's Tables 2, 3 and 7-10 (coefficients, timings, rotation "
        "errors of the "
        "paper's method against the exact rotation) and write them beside the printed numbers as "
        "reproduce.json, tables and reproduce.png (needs matplotlib: pip install 'cgaprt[plots]').",
    )
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument(
        "--data",
        default=None,
        metavar="DIR",
        help="folder with env/ light probes (default: $CGAPRT_DATA, else the data folder beside "
        "the clone; built-in lights if absent)",
    )
    p.add_argument(
        "--builtin-lights",
        action="store_true",
        help="use the three built-in lights even where light probes exist",
    )
    p.add_argument(
        "--quick",
        action="store_true",
        help="coarser angle steps, fewer timing repetitions, no C++ benchmark run",
    )
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_reproduce)
