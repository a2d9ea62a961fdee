"""Argument types and the options several commands share (rotations, the scheduler, outputs)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Sequence

import numpy as np

from .._meta import MAX_BANDS
from ..core.conventions import UP_AXES
from ..core.rotor import Rotor
from ..prt.cluster import check_scheduler

EPILOG = (
    "conventions: real orthonormal SH, index l(l+1)+m (band 1 = y, z, x), z-up; rotor w,x,y,z "
    "means "
    "R = w - x e23 - y e31 - z e12 (quaternion); rotations rotate the light, g(s) = f(R^-1 s). "
    "Meshes may be given as builtin:demo or builtin:sphere, lights as builtin:paper (the paper's "
    "equation 29)."
)
UP_CHOICES = list(UP_AXES)  # --up of bake and render


def numbers(text: str, count: int, what: str) -> list[float]:
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != count:
        raise argparse.ArgumentTypeError(
            f"{what} needs {count} comma-separated numbers, got {len(parts)} in {text!r}"
        )
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{what}: {text!r} is not a list of numbers") from None
    if not all(math.isfinite(v) for v in vals):
        raise argparse.ArgumentTypeError(f"{what}: {text!r} contains NaN or infinity")
    return vals


def rotor_arg(text: str):
    vals = numbers(text, 4, "--rotor w,x,y,z")
    try:
        return Rotor.from_array(vals).as_array()  # the one normalisation: any non-zero finite rotor
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def axis_angle_arg(text: str):
    x, y, z, deg = numbers(text, 4, "--axis-angle x,y,z,DEG")
    if x == y == z == 0:
        raise argparse.ArgumentTypeError(f"the axis of {text!r} is zero")
    try:  # the axis is scaled by its largest component first: 1e308,1e308,1e308 is fine
        return Rotor.from_axis_angle((x, y, z), deg, degrees=True).as_array()
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def euler_arg(text: str):
    """Extrinsic x-y-z Euler angles in degrees (fixed x by A, then y by B, then z by C; the reading
    that reproduces the paper's printed Euler angles, docs/paper.md)."""
    return Rotor.from_euler_xyz(*numbers(text, 3, "--euler-xyz A,B,C"), degrees=True).as_array()


def size_arg(text: str) -> tuple[int, int]:
    try:
        w, h = (int(p) for p in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size must look like 640x480, got {text!r}") from None
    if not (1 <= w <= 8192 and 1 <= h <= 8192):
        raise argparse.ArgumentTypeError(f"--size must be between 1x1 and 8192x8192, got {text!r}")
    return w, h


def bands_arg(text: str) -> int:
    try:
        b = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--bands must be an integer, got {text!r}") from None
    if not 1 <= b <= MAX_BANDS:
        raise argparse.ArgumentTypeError(
            f"--bands must be between 1 and {MAX_BANDS}, got {b} (this build's kernels; "
            f"reinstall with CGAPRT_BANDS={max(b, 1)} pip install . for more)"
        )
    return b


def positive_int(name: str, hi: int):
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if not 1 <= v <= hi:
            raise argparse.ArgumentTypeError(f"{name} must be between 1 and {hi}, got {v}")
        return v

    return parse


def exposure_arg(text: str):
    if text == "auto":
        return "auto"
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--exposure must be 'auto' or a positive number, got {text!r}"
        ) from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(
            f"--exposure must be a positive finite number, got {text!r}"
        )
    return v


def view_arg(text: str) -> tuple[float, float]:
    az, el = numbers(text, 2, "--view AZ,EL")
    return az, el


# --- shared pieces -------------------------------------------------------------------------------


def add_rotation(p: argparse.ArgumentParser, required: bool) -> None:
    g = p.add_mutually_exclusive_group(required=required)
    g.add_argument(
        "--rotor",
        type=rotor_arg,
        metavar="W,X,Y,Z",
        help="rotor (quaternion) components; normalised",
    )
    g.add_argument(
        "--axis-angle",
        type=axis_angle_arg,
        metavar="X,Y,Z,DEG",
        help="rotation by DEG degrees about the axis (x, y, z)",
    )
    g.add_argument(
        "--euler-xyz",
        type=euler_arg,
        metavar="A,B,C",
        help="extrinsic Euler angles in degrees: about x by A, then y by B, then z by C",
    )
    p.add_argument(
        "--method",
        choices=["exact", "paper", "ivanic"],
        default="exact",
        help="exact: the CGA rotor's exact SH rotation (default); paper: the paper's "
        "per-coefficient "
        "scaling (equations 26-28, not a true rotation; for comparison); ivanic: Ivanic-Ruedenberg "
        "matrices",
    )


def scheduler_arg(text: str) -> str:
    """--scheduler, checked before Dask sees it (cgaprt.prt.cluster.check_scheduler)."""
    try:
        return check_scheduler(text, "--scheduler")
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix("--scheduler: ")) from None


def add_scheduler(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--scheduler",
        type=scheduler_arg,
        default=None,
        metavar="ADDR",
        help="bake on a Dask cluster, bit-identical to a local bake: tcp://HOST:PORT of a running "
        "'dask "
        "scheduler', or local[:N] for N local worker processes (default: bake in this process)",
    )


def rotor_of(args) -> np.ndarray | None:
    for name in ("rotor", "axis_angle", "euler_xyz"):
        q = getattr(args, name, None)
        if q is not None:
            return np.asarray(q, dtype=np.float64)
    return None


def check_output(path: str, suffixes: Sequence[str]) -> Path:
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        raise ValueError(f"output {path!r} should end in {' or '.join(suffixes)}")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise FileNotFoundError(f"output directory {str(parent)!r} does not exist")
    if p.is_dir():
        raise IsADirectoryError(f"output {path!r} is a directory")
    return p
