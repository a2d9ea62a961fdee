"""The `cgaprt` command: generate kernels, project light, bake PRT transfer, rotate light, render,
visualise the CGA-SH construction, run the demo, reproduce the paper's tables.

Exit status: 0 success, 1 failure (a one-line message `cgaprt <sub>: error: ...` on stderr),
2 usage error (same one-line form). Every output file is written atomically (temporary file in
the same directory, then renamed), so a failing command leaves no output behind.
Set CGAPRT_DEBUG=1 to get Python tracebacks instead of one-line errors.

Conventions (see `cgaprt --help`): SH coefficients are real orthonormal, index l(l+1)+m, z-up;
coefficient files record whether they carry the Condon-Shortley phase; rotors are w,x,y,z with
R = w - x e23 - y e31 - z e12 (the quaternion), and rotations rotate the light: g(s) = f(R^-1 s).
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path
from typing import Sequence

import numpy as np

from . import validate
from .bake import DEFAULT_MODE, MODES
from .mesh_checks import report_lines

EPILOG = (
    "conventions: real orthonormal SH, index l(l+1)+m (band 1 = y, z, x), z-up; rotor w,x,y,z means "
    "R = w - x e23 - y e31 - z e12 (quaternion); rotations rotate the light, g(s) = f(R^-1 s). "
    "Meshes may be given as builtin:demo or builtin:sphere, lights as builtin:paper (the paper's equation 29)."
)




class _Parser(argparse.ArgumentParser):
    """argparse with one-line usage errors: `cgaprt <sub>: error: ...`, exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        sys.stderr.write(f"{self.prog}: error: {message} (see '{self.prog} --help')\n")
        raise SystemExit(2)


# --- argument types ------------------------------------------------------------------------------

def _numbers(text: str, count: int, what: str) -> list[float]:
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != count:
        raise argparse.ArgumentTypeError(f"{what} needs {count} comma-separated numbers, got {len(parts)} in {text!r}")
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{what}: {text!r} is not a list of numbers") from None
    if not all(math.isfinite(v) for v in vals):
        raise argparse.ArgumentTypeError(f"{what}: {text!r} contains NaN or infinity")
    return vals


def _rotor_arg(text: str):
    from .backend import normalise_rotor

    vals = _numbers(text, 4, "--rotor w,x,y,z")
    try:
        return normalise_rotor(vals)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _axis_angle_arg(text: str):
    from .backend import rotor_from_axis_angle

    x, y, z, deg = _numbers(text, 4, "--axis-angle x,y,z,DEG")
    try:
        return rotor_from_axis_angle((x, y, z), deg)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _euler_arg(text: str):
    from .backend import rotor_from_euler_xyz

    return rotor_from_euler_xyz(*_numbers(text, 3, "--euler-xyz A,B,C"))


def _size_arg(text: str) -> tuple[int, int]:
    try:
        w, h = (int(p) for p in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size must look like 640x480, got {text!r}") from None
    if not (1 <= w <= 8192 and 1 <= h <= 8192):
        raise argparse.ArgumentTypeError(f"--size must be between 1x1 and 8192x8192, got {text!r}")
    return w, h


def _bands_arg(text: str) -> int:
    try:
        b = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--bands must be an integer, got {text!r}") from None
    from . import MAX_BANDS

    if not 1 <= b <= MAX_BANDS:
        raise argparse.ArgumentTypeError(
            f"--bands must be between 1 and {MAX_BANDS}, got {b} (this build's kernels; "
            f"reinstall with CGAPRT_BANDS={max(b, 1)} pip install . for more)")
    return b


def _positive_int(name: str, hi: int):
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if not 1 <= v <= hi:
            raise argparse.ArgumentTypeError(f"{name} must be between 1 and {hi}, got {v}")
        return v

    return parse


def _exposure_arg(text: str):
    if text == "auto":
        return "auto"
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--exposure must be 'auto' or a positive number, got {text!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"--exposure must be a positive finite number, got {text!r}")
    return v


def _view_arg(text: str) -> tuple[float, float]:
    az, el = _numbers(text, 2, "--view AZ,EL")
    return az, el


# --- shared pieces -------------------------------------------------------------------------------

def _add_rotation(p: argparse.ArgumentParser, required: bool) -> None:
    g = p.add_mutually_exclusive_group(required=required)
    g.add_argument("--rotor", type=_rotor_arg, metavar="W,X,Y,Z", help="rotor (quaternion) components; normalised")
    g.add_argument("--axis-angle", type=_axis_angle_arg, metavar="X,Y,Z,DEG", help="rotation by DEG degrees about the axis (x, y, z)")
    g.add_argument("--euler-xyz", type=_euler_arg, metavar="A,B,C", help="extrinsic Euler angles in degrees: about x by A, then y by B, then z by C")
    p.add_argument("--method", choices=["exact", "paper", "ivanic"], default="exact",
                   help="exact: the CGA rotor's exact SH rotation (default); paper: the paper's per-coefficient "
                        "scaling (equations 26-28, not a true rotation; for comparison); ivanic: Ivanic-Ruedenberg matrices")


def _add_scheduler(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scheduler", default=None, metavar="ADDR",
                   help="bake on a Dask cluster, bit-identical to a local bake: tcp://HOST:PORT of a running 'dask "
                        "scheduler', or local[:N] for N local worker processes (default: bake in this process)")


def _rotor_of(args) -> np.ndarray | None:
    for name in ("rotor", "axis_angle", "euler_xyz"):
        q = getattr(args, name, None)
        if q is not None:
            return np.asarray(q, dtype=np.float64)
    return None


def _check_output(path: str, suffixes: Sequence[str]) -> Path:
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        raise ValueError(f"output {path!r} should end in {' or '.join(suffixes)}")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise FileNotFoundError(f"output directory {str(parent)!r} does not exist")
    if p.is_dir():
        raise IsADirectoryError(f"output {path!r} is a directory")
    return p


# --- subcommands ---------------------------------------------------------------------------------

def cmd_project(args) -> None:
    from . import backend
    from .io_json import Coefficients, write_coefficients

    out = _check_output(args.output, [".json"])
    coeffs, source = backend.project_light(args.env, args.bands, args.layout, args.cs_phase)
    write_coefficients(out, Coefficients(coeffs, cs_phase=args.cs_phase, source=source))
    print(f"wrote {out} ({args.bands} bands, cs_phase={str(args.cs_phase).lower()})")


def cmd_bake(args) -> None:
    from . import backend

    out = _check_output(args.output, [".npz"])
    if args.chunk_size is not None and args.scheduler is None:
        raise ValueError("--chunk-size is for a bake on a cluster; give --scheduler too")
    t, mesh, parts = backend.bake_mesh_file(args.mesh, out, args.bands, args.mode, args.samples, bounces=args.bounces,
                                            albedo=args.albedo, seed=args.seed, up=args.up,
                                            progress=not args.no_progress, scheduler=args.scheduler,
                                            chunk_size=args.chunk_size, repair=not args.no_repair)
    scene = f", {len(parts)} meshes baked as one scene" if len(parts) > 1 else ""
    where = f", on {t.info['cluster']['workers']} workers of {args.scheduler}" if "cluster" in t.info else ""
    print(f"wrote {out} ({len(mesh.vertices)} vertices, {args.bands} bands, {args.mode}, up {t.info['mesh_up']}"
          f"{scene}{where})")
    for line in report_lines(t.info):
        print("  " + line)


def cmd_bake_many(args) -> None:
    from . import bake_many

    summary = bake_many.run(args.job, args.output, scheduler=args.scheduler, progress=not args.no_progress)
    failed = [e for e in summary["entries"] if e["status"] != "ok"]
    print(f"wrote {len(summary['entries']) - len(failed)} of {len(summary['entries'])} transfers and "
          f"summary.json to {args.output} in {summary['seconds']:.1f} s")
    if failed:
        raise RuntimeError(f"{len(failed)} of {len(summary['entries'])} entries failed: " +
                           "; ".join(f"{e['name']}: {e['error']}" for e in failed))


def cmd_rotate(args) -> None:
    from . import backend
    from .io_json import Coefficients, read_coefficients, write_coefficients

    out = _check_output(args.output, [".json"])
    c = read_coefficients(args.coeffs)
    q = _rotor_of(args)
    rotated = backend.rotate(c.coeffs, q, method=args.method, cs_phase=c.cs_phase)
    rotations = list(c.rotations) + [{"rotor_wxyz": [float(v) for v in q], "method": args.method}]
    write_coefficients(out, Coefficients(rotated, cs_phase=c.cs_phase, source=c.source, rotations=rotations))
    print(f"wrote {out} (rotor w,x,y,z = {', '.join(f'{v:.6g}' for v in q)}, method {args.method})")


def cmd_render(args) -> None:
    from . import backend, render
    from .conventions import bands_from_count
    from .io_json import read_coefficients

    out = _check_output(args.output, [".png"])
    _, _, info = backend.load_transfer(args.transfer)
    baked_up = info.get("mesh_up", "z")
    if args.up is not None and args.up != baked_up:
        raise ValueError(f"transfer file {args.transfer!r} was baked with --up {baked_up}; render it with the same "
                         f"(or without --up), not --up {args.up}")
    mesh = backend.to_z_up(backend.load_mesh_spec(args.mesh), baked_up)
    t, cs_phase, _ = backend.load_transfer(args.transfer, mesh)
    bands = bands_from_count(t.shape[1])
    # The light is brought into the transfer's convention: shading is sum_i T_i L_i, which only
    # means anything when both carry (or both lack) the Condon-Shortley phase.
    if args.coeffs:
        c = read_coefficients(args.coeffs)
        if c.bands < bands:
            raise ValueError(f"coefficient file {args.coeffs!r} has {c.bands} bands but the transfer needs {bands}")
        light = c.in_convention(cs_phase=cs_phase)[: bands * bands]
    else:
        light, _ = backend.project_light(args.env, bands, args.layout, cs_phase=cs_phase)
    q = _rotor_of(args)
    if q is not None:
        light = backend.rotate(light, q, method=args.method, cs_phase=cs_phase)
    az, el = args.view
    img = render.render_prt(mesh.vertices, mesh.faces, t, light, size=args.size, azimuth_deg=az, elevation_deg=el, up="z")
    render.save_png(out, render.to_display(img, exposure=args.exposure, tonemap=args.tonemap))
    print(f"wrote {out} ({args.size[0]}x{args.size[1]})")


def cmd_export(args) -> None:
    from . import backend, gltf
    from .io_json import Coefficients, read_coefficients
    from .mesh import Mesh

    out = _check_output(args.output, [".glb", ".gltf"])
    m = backend.load_mesh_spec(args.mesh)
    mesh = Mesh(vertices=np.asarray(m.vertices, np.float32), faces=np.asarray(m.faces, np.int64),
                normals=None if m.normals is None else np.asarray(m.normals, np.float32), source=args.mesh)
    import cgaprt

    transfer = cgaprt.load_transfer(args.transfer)
    light = None
    if args.coeffs:
        light = read_coefficients(args.coeffs)
    elif args.env:
        coeffs, source = backend.project_light(args.env, transfer.bands, args.layout, cs_phase=False)
        light = Coefficients(coeffs, cs_phase=False, source=source)
    gltf.export_gltf(out, mesh, transfer, light)
    extra = f" + {out.with_suffix('.bin').name}" if out.suffix.lower() == ".gltf" else ""
    print(f"wrote {out}{extra} ({transfer.vertex_count} vertices, {transfer.bands} bands, y-up"
          f"{', with light' if light is not None else ''})")


def cmd_convert(args) -> None:
    import json

    from . import atomic, engine_formats

    out = _check_output(args.output, [".json"])
    try:
        with open(args.input, "rb") as fh:
            doc = json.loads(fh.read().decode("utf-8"))
    except FileNotFoundError:
        raise FileNotFoundError(f"input {args.input!r} does not exist") from None
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise ValueError(f"input {args.input!r} is not valid JSON: {exc}") from None
    src = args.from_format or engine_formats.detect_format(doc)
    light = engine_formats.from_format(doc, src, what=f"input {args.input!r}")
    atomic.write_text(out, json.dumps(engine_formats.to_format(light, args.to), indent=2) + "\n")
    print(f"wrote {out} ({src} -> {args.to}, {light.bands} bands)")


def cmd_view(args) -> None:
    from .view import ViewerServer

    server = ViewerServer(args.scene, env=args.env, port=args.port, size=args.size, exposure=None)
    print(f"cgaprt viewer at {server.url} (Ctrl-C to stop)", flush=True)
    try:
        server.serve_forever(open_browser=not args.no_browser)
    except KeyboardInterrupt:
        print("stopped")


def cmd_visualize(args) -> None:
    from . import visualize

    if Path(args.output).suffix.lower() in (".png", ".jpg", ".svg", ".pdf"):
        raise ValueError(f"-o {args.output!r}: visualize writes three PNGs into a directory; give a directory name (e.g. -o cga)")
    from .plotting import pyplot

    pyplot()  # a missing matplotlib: one line naming the extra, and no output directory
    files = visualize.run(args.output, bands=args.bands, rotor=_rotor_of(args), method=args.method)
    print(f"wrote {len(files)} files to {args.output}")


def cmd_demo(args) -> None:
    from . import demo

    result = demo.run(args.output, size=args.size, samples=args.samples, progress=not args.no_progress)
    print(f"wrote {len(result['files'])} files to {args.output} in {result['timings']['total']:.1f} s (report: {result['report']})")


def cmd_reproduce(args) -> None:
    from . import reproduce

    files = reproduce.run(args.output, data_dir=args.data, progress=not args.no_progress, quick=args.quick,
                          builtin_lights=args.builtin_lights)
    print(f"wrote {len(files)} files to {args.output}")


def build_parser() -> argparse.ArgumentParser:
    top = _Parser(prog="cgaprt", description="Precomputed radiance transfer with spherical harmonics and CGA rotors.", epilog=EPILOG)
    from . import ISA_LEVEL, MAX_BANDS, __version__

    top.add_argument("--version", action="version",
                     version=f"cgaprt {__version__} (bands 1..{MAX_BANDS}, instruction set {ISA_LEVEL})")
    sub = top.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    sub.add_parser("generate", help="run the kernel generator (same as cgaprt-gen; see cgaprt generate --help)", add_help=False)

    p = sub.add_parser("project", help="project an environment map onto SH coefficients (JSON)", epilog=EPILOG,
                       description="Project an environment map (HDR, EXR, ...) or builtin:paper onto SH; writes the coefficient JSON "
                                   "(schema in cgaprt/io_json.py: format, version, bands, cs_phase, index_order, up_axis, coefficients (n^2, 3), source).")
    p.add_argument("env", metavar="ENV", help="environment image file, or builtin:paper")
    p.add_argument("-o", "--output", required=True, metavar="COEFFS.json")
    p.add_argument("--bands", type=_bands_arg, default=3, help="number of SH bands n (n^2 coefficients; default 3)")
    p.add_argument("--layout", default=None, help="image layout (e.g. latlong, angular); default: guessed from the image")
    p.add_argument("--cs-phase", action="store_true", help="write coefficients WITH the Condon-Shortley phase (default: without)")
    p.set_defaults(func=cmd_project)

    p = sub.add_parser("bake", help="bake per-vertex PRT transfer of a mesh (NPZ)", epilog=EPILOG,
                       description="Precompute the diffuse transfer matrix (V, n^2) of a mesh (OBJ, PLY, PLY.gz, STL, OFF, or builtin:demo) or of a glTF scene (.glb/.gltf: every mesh and node transform baked as one scene, so meshes shadow each other; the transfer records which rows belong to which mesh).")
    p.add_argument("mesh", metavar="MESH", help="mesh or glTF scene file (OBJ, PLY, PLY.gz, STL, OFF, GLB, glTF), or builtin:demo / builtin:sphere")
    p.add_argument("-o", "--output", required=True, metavar="TRANSFER.npz")
    p.add_argument("--bands", type=_bands_arg, default=3, help="number of SH bands n: the transfer has n^2 coefficients per vertex (default 3)")
    p.add_argument("--mode", choices=MODES, default=DEFAULT_MODE,
                   help=f"unshadowed: cosine only; shadowed: cosine times visibility (rays); interreflected: plus diffuse bounces (default {DEFAULT_MODE}, as cgaprt.bake)")
    p.add_argument("--samples", type=_positive_int("--samples", validate.MAX_SAMPLES), default=1024, help="directions per vertex (default 1024)")
    p.add_argument("--bounces", type=_positive_int("--bounces", validate.MAX_BOUNCES), default=1, help="interreflection bounces (interreflected mode)")
    p.add_argument("--albedo", type=float, default=1.0, help="diffuse albedo (default 1)")
    p.add_argument("--seed", type=int, default=0,
                   help="seed of the stratified direction set: the same seed gives the same transfer bit for bit (default 0)")
    p.add_argument("--up", choices=["z", "y"], default=None,
                   help="the mesh file's up axis (default: y for glTF, which is y-up by definition, z otherwise); a y-up "
                        "mesh is rotated into cgaprt's z-up light frame (+90 deg about x) before baking, and render "
                        "and export do the same")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-repair", action="store_true",
                   help="bake the mesh as given: no seam welding, no winding fix, no recomputed normals (the checks "
                        "are still reported; see cgaprt.mesh_checks)")
    _add_scheduler(p)
    p.add_argument("--chunk-size", type=_positive_int("--chunk-size", 2**40), default=None, metavar="VERTICES",
                   help="vertices per cluster task (default: automatic, about 4 tasks per worker thread)")
    p.set_defaults(func=cmd_bake)

    p = sub.add_parser("bake-many", help="bake the transfer of many meshes listed in a TOML job file", epilog=EPILOG,
                       description="Bake every [[asset]] of a TOML job file (fields: name, mesh, mode, bands, samples, "
                                   "bounces, albedo, up, seed, repair; a [defaults] table for all; paths relative to the job "
                                   "file) into DIR/NAME.npz, each written atomically, and DIR/summary.json with "
                                   "per-entry timings, rays and errors. A failing entry is reported by name, the "
                                   "others still finish; the exit status is 1 if any failed.")
    p.add_argument("job", metavar="JOB.toml")
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    _add_scheduler(p)
    p.set_defaults(func=cmd_bake_many)

    p = sub.add_parser("rotate", help="rotate SH light coefficients by a rotor", epilog=EPILOG,
                       description="Rotate the light of a coefficient JSON file; the output keeps its convention and records the rotation.")
    p.add_argument("coeffs", metavar="COEFFS.json")
    p.add_argument("-o", "--output", required=True, metavar="OUT.json")
    _add_rotation(p, required=True)
    p.set_defaults(func=cmd_rotate)

    p = sub.add_parser("render", help="render a baked mesh under a light (PNG)", epilog=EPILOG,
                       description="Render PRT exit radiance (per vertex: transfer . light) offscreen with OpenGL 4.5 (EGL). "
                                   "Display = sRGB(tonemap(exposure * radiance)).")
    p.add_argument("mesh", metavar="MESH")
    p.add_argument("--transfer", required=True, metavar="TRANSFER.npz")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--env", metavar="ENV", help="environment image (projected at the transfer's band count), or builtin:paper")
    g.add_argument("--coeffs", metavar="COEFFS.json", help="coefficient file (extra bands are dropped; CS phase converted)")
    p.add_argument("--layout", default=None, help="layout of --env (default: guessed)")
    _add_rotation(p, required=False)
    p.add_argument("--size", type=_size_arg, default=(640, 480), metavar="WxH")
    p.add_argument("--exposure", type=_exposure_arg, default="auto", help="'auto' (99th-percentile luminance -> 0.8) or a scale factor")
    p.add_argument("--tonemap", choices=["clamp", "reinhard"], default="clamp")
    p.add_argument("--view", type=_view_arg, default=(-60.0, 25.0), metavar="AZ,EL", help="camera azimuth and elevation in degrees")
    p.add_argument("--up", choices=["z", "y"], default=None,
                   help="the mesh file's up axis; default and only allowed value: the one the transfer was baked with")
    p.add_argument("-o", "--output", required=True, metavar="OUT.png")
    p.set_defaults(func=cmd_render)

    p = sub.add_parser("export", help="write a baked mesh, its transfer and a light as glTF 2.0 (.glb or .gltf + .bin)", epilog=EPILOG,
                       description="glTF 2.0 for engines and viewers: positions, normals, indices, the transfer as custom "
                                   "vertex attributes _PRT_T0, _PRT_T1, ... (4 coefficients each), conventions in extras; "
                                   "converted to glTF's y-up frame exactly (layout: cgaprt/gltf.py and the README).")
    p.add_argument("mesh", metavar="MESH", help="the mesh file the transfer was baked from (or builtin:demo)")
    p.add_argument("--transfer", required=True, metavar="TRANSFER.npz")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--coeffs", metavar="COEFFS.json", help="light coefficient file to include")
    g.add_argument("--env", metavar="ENV", help="environment image (projected at the transfer's band count), or builtin:paper")
    p.add_argument("--layout", default=None, help="layout of --env (default: guessed)")
    p.add_argument("-o", "--output", required=True, metavar="SCENE.glb")
    p.set_defaults(func=cmd_export)

    from .engine_formats import FORMATS

    p = sub.add_parser("convert", help="convert SH light between cgaprt, three.js and WebXR conventions", epilog=EPILOG,
                       description="Convert a light between formats (what each holds: cgaprt/engine_formats.py and the README). "
                                   "three.js and WebXR are y-up with 3 bands; the frame change is exact.")
    p.add_argument("input", metavar="IN.json")
    p.add_argument("--to", required=True, choices=FORMATS)
    p.add_argument("--from", dest="from_format", choices=FORMATS, default=None, help="input format (default: detected)")
    p.add_argument("-o", "--output", required=True, metavar="OUT.json")
    p.set_defaults(func=cmd_convert)

    p = sub.add_parser("view", help="show a cgaprt .glb lit in real time in the browser (WebGL2, local server)", epilog=EPILOG,
                       description="Serve a viewer page on 127.0.0.1 for a .glb written by cgaprt export (or cgaprt demo's scene.glb): "
                                   "drag to rotate the light, turntable, exact vs paper rotation, exposure and tone map as cgaprt render.")
    p.add_argument("scene", metavar="SCENE.glb")
    p.add_argument("--env", metavar="ENV", default=None, help="environment image or builtin:paper (default: the light stored in the .glb)")
    p.add_argument("--port", type=int, default=8123, help="port on 127.0.0.1 (default 8123; 0 = any free port)")
    p.add_argument("--size", type=_size_arg, default=(960, 640), metavar="WxH", help="canvas size (default 960x640)")
    p.add_argument("--no-browser", action="store_true", help="only print the URL")
    p.set_defaults(func=cmd_view)

    p = sub.add_parser("visualize", help="draw the CGA-SH spheres, lobes and basis lines before/after a rotor (PNG)", epilog=EPILOG,
                       description="Draw the paper's CGA construction of the SH basis: each basis function's spheres, lobe "
                                   "directions and lines, before and after the rotor, as PNG pictures in the output "
                                   "directory (needs matplotlib: pip install 'cgaprt[plots]').")
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument("--bands", type=_bands_arg, default=3)
    _add_rotation(p, required=False)
    p.set_defaults(func=cmd_visualize)

    p = sub.add_parser("demo", help="built-in scene, paper light, exact vs paper rotation: PNGs and a report", epilog=EPILOG,
                       description="Bake shadowed 3-band transfer for a built-in scene, light it with the paper's analytic "
                                   "light (equation 29), rotate the light 190 degrees about y by the exact rotation and by the "
                                   "paper's method, and write the pictures, the three lights (light.json, "
                                   "light_rotated_exact.json, light_rotated_paper.json), transfer.npz, scene.glb and report.md.")
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument("--size", type=_size_arg, default=(640, 480), metavar="WxH")
    p.add_argument("--samples", type=_positive_int("--samples", validate.MAX_SAMPLES), default=1024, help="bake directions per vertex")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_demo)

    p = sub.add_parser("reproduce", help="regenerate the paper's Tables 2, 3 and 7-10 beside its printed numbers", epilog=EPILOG,
                       description="Recompute the paper's Tables 2, 3 and 7-10 (coefficients, timings, rotation errors of the "
                                   "paper's method against the exact rotation) and write them beside the printed numbers as "
                                   "reproduce.json, tables and reproduce.png (needs matplotlib: pip install 'cgaprt[plots]').")
    p.add_argument("-o", "--output", required=True, metavar="DIR")
    p.add_argument("--data", default=None, metavar="DIR", help="folder with env/ light probes (default: $CGAPRT_DATA, else the data folder beside the clone; built-in lights if absent)")
    p.add_argument("--builtin-lights", action="store_true", help="use the three built-in lights even where light probes exist")
    p.add_argument("--quick", action="store_true", help="coarser angle steps and fewer timing repetitions")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_reproduce)
    return top


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.filename and exc.strerror:
        msg = f"{exc.strerror}: {exc.filename!r}"
    else:
        msg = str(exc) or type(exc).__name__
        if isinstance(exc, KeyError):
            msg = f"missing entry {msg}"
        elif isinstance(exc, MemoryError):
            msg = "out of memory (is the input absurdly large?)"
    return " ".join(msg.split())


def _generate(argv: list[str]) -> int:
    try:
        from .generator import cli as gen_cli  # type: ignore[attr-defined]
    except ImportError as exc:
        sys.stderr.write(f"cgaprt generate: error: the kernel generator is not installed ({exc})\n")
        return 1
    try:
        rc = gen_cli.main(argv, prog="cgaprt generate")
    except SystemExit as exc:  # argparse inside the generator (--help, usage errors)
        rc = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except Exception as exc:
        if os.environ.get("CGAPRT_DEBUG"):
            raise
        sys.stderr.write(f"cgaprt generate: error: {_one_line(exc)}\n")
        return 1
    return int(rc or 0)


_NUMBER_LIST_OPTIONS = ("--rotor", "--axis-angle", "--euler-xyz", "--view")


def _glue_negative_values(argv: list[str]) -> list[str]:
    """`--rotor -0.54,0,0.83,0` -> `--rotor=-0.54,0,0.83,0`: argparse would take a value that
    starts with '-' for an option (the paper's rotors often start with a minus sign)."""
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if a in _NUMBER_LIST_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") and argv[i + 1][1:2] in "0123456789.":
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    argv = argv[:1] + _glue_negative_values(argv[1:]) if argv and argv[0] != "generate" else argv
    if argv and argv[0] == "generate":
        return _generate(argv[1:])
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    prog = f"cgaprt {args.command}"
    try:
        args.func(args)
    except KeyboardInterrupt:
        sys.stderr.write(f"{prog}: interrupted\n")
        return 130
    except Exception as exc:  # one clear line instead of a traceback (CGAPRT_DEBUG=1 to see it)
        if os.environ.get("CGAPRT_DEBUG"):
            raise
        sys.stderr.write(f"{prog}: error: {_one_line(exc)}\n")
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
