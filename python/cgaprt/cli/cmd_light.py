"""The light commands: project (an environment onto SH coefficients), rotate, convert (engine
formats)."""

from __future__ import annotations

import json

from ..io import atomic, engine_formats
from ..io.coefficients import (
    Coefficients,
    is_finite_number,
    read_coefficients,
    write_coefficients,
)
from ..io.engine_formats import FORMATS
from .args import EPILOG, add_rotation, bands_arg, check_output, rotor_of
from .inputs import project_light, rotate_light


def cmd_project(args) -> None:
    out = check_output(args.output, [".json"])
    coeffs, source = project_light(args.env, args.bands, args.layout, args.cs_phase)
    write_coefficients(out, Coefficients(coeffs, cs_phase=args.cs_phase, source=source))
    print(f"wrote {out} ({args.bands} bands, cs_phase={str(args.cs_phase).lower()})")


def cmd_rotate(args) -> None:
    out = check_output(args.output, [".json"])
    c = read_coefficients(args.coeffs)
    q = rotor_of(args)
    rotated = rotate_light(c.coeffs, q, method=args.method, cs_phase=c.cs_phase)
    rotations = list(c.rotations) + [{"rotor_wxyz": [float(v) for v in q], "method": args.method}]
    write_coefficients(
        out, Coefficients(rotated, cs_phase=c.cs_phase, source=c.source, rotations=rotations)
    )
    print(f"wrote {out} (rotor w,x,y,z = {', '.join(f'{v:.6g}' for v in q)}, method {args.method})")


def _reject_constant(name: str) -> None:
    raise ValueError(f"non-finite number {name}")


def _check_numbers(doc, what: str) -> None:
    """Every number of a parsed JSON document finite and within float64 (a 400-digit integer, 1e400
    are refused naming their place); the one scalar a format reads as a number, three.js's
    object.intensity, not a boolean."""
    stack = [("", doc)]
    while stack:
        where, v = stack.pop()
        if isinstance(v, dict):
            stack.extend((f"{where}.{k}" if where else str(k), x) for k, x in v.items())
        elif isinstance(v, list):
            stack.extend((f"{where}[{i}]", x) for i, x in enumerate(v))
        elif isinstance(v, bool) or not isinstance(v, (int, float)):
            continue
        elif not is_finite_number(v):
            shown = "an integer of more than 308 digits" if isinstance(v, int) else repr(v)
            raise ValueError(f"{what}: {where or 'the document'}: {shown} is out of range")
    obj = doc.get("object") if isinstance(doc, dict) else None
    if isinstance(obj, dict) and isinstance(obj.get("intensity"), bool):
        raise ValueError(
            f"{what}: object.intensity: expected a number, got {str(obj['intensity']).lower()}"
        )


def cmd_convert(args) -> None:
    out = check_output(args.output, [".json"])
    what = f"input {args.input!r}"
    try:
        with open(args.input, "rb") as fh:
            doc = json.loads(fh.read().decode("utf-8"), parse_constant=_reject_constant)
    except FileNotFoundError:
        raise FileNotFoundError(f"input {args.input!r} does not exist") from None
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:  # JSONDecodeError included
        raise ValueError(f"{what} is not valid JSON: {exc}") from None
    _check_numbers(doc, what)
    try:
        src = args.from_format or engine_formats.detect_format(doc)
    except ValueError as exc:
        raise ValueError(f"{what}: {exc}") from None
    light = engine_formats.from_format(doc, src, what=what)
    atomic.write_text(out, json.dumps(engine_formats.to_format(light, args.to), indent=2) + "\n")
    print(f"wrote {out} ({src} -> {args.to}, {light.bands} bands)")


def add_project(sub) -> None:
    p = sub.add_parser(
        "project",
        help="project an environment map onto SH coefficients (JSON)",
        epilog=EPILOG,
        description="Project an environment map (HDR, EXR, ...) or builtin:paper onto SH; writes "
        "the coefficient JSON "
        "(schema in cgaprt/io/coefficients.py: format, version, bands, cs_phase, index_order, "
        "up_axis, coefficients (n^2, 3), source).",
    )
    p.add_argument("env", metavar="ENV", help="environment image file, or builtin:paper")
    p.add_argument("-o", "--output", required=True, metavar="COEFFS.json")
    p.add_argument(
        "--bands",
        type=bands_arg,
        default=3,
        help="number of SH bands n (n^2 coefficients; default 3)",
    )
    p.add_argument(
        "--layout",
        default=None,
        help="image layout (e.g. latlong, angular); default: guessed from the image",
    )
    p.add_argument(
        "--cs-phase",
        action="store_true",
        help="write coefficients WITH the Condon-Shortley phase (default: without)",
    )
    p.set_defaults(func=cmd_project)


def add_rotate(sub) -> None:
    p = sub.add_parser(
        "rotate",
        help="rotate SH light coefficients by a rotor",
        epilog=EPILOG,
        description="Rotate the light of a coefficient JSON file; the output keeps its convention "
        "and records the rotation.",
    )
    p.add_argument("coeffs", metavar="COEFFS.json")
    p.add_argument("-o", "--output", required=True, metavar="OUT.json")
    add_rotation(p, required=True)
    p.set_defaults(func=cmd_rotate)


def add_convert(sub) -> None:
    p = sub.add_parser(
        "convert",
        help="convert SH light between cgaprt, three.js and WebXR conventions",
        epilog=EPILOG,
        description="Convert a light between formats (what each holds: cgaprt/io/engine_formats.py "
        "and the README). three.js and WebXR are y-up with 3 bands; the frame change is exact.",
    )
    p.add_argument("input", metavar="IN.json")
    p.add_argument("--to", required=True, choices=FORMATS)
    p.add_argument(
        "--from",
        dest="from_format",
        choices=FORMATS,
        default=None,
        help="input format (default: detected)",
    )
    p.add_argument("-o", "--output", required=True, metavar="OUT.json")
    p.set_defaults(func=cmd_convert)
