#!/usr/bin/env python3
"""Error of the paper's SH "rotation" (Section 3.3) against the exact rotation, on real environment
maps.

For each map, the SH projection c (n^2 x 3, RGB, no Condon-Shortley phase) is rotated about the
x, y and z axes by 0, 5, ..., 360 degrees with method="paper" and method="exact", and the
error is measured as

    rel_l2 = mean over the 3 channels of ||c_paper - c_exact||_2 / ||c_exact||_2

over the whole coefficient vector (l = 0..n-1). Band 0 is untouched by every rotation and holds
most of an environment map's energy, so the same ratio restricted to l >= 1 (rel_l2_nondc) is
reported too; it is the error of the part a rotation actually acts on.
The exact result is also compared with the Ivanic-Ruedenberg baseline (max_abs_exact_vs_ivanic)
as a sanity check of the reference.

Writes <out>/paper_error.csv and <out>/paper_error.png (matplotlib), atomically.
Usage: python bench/paper_error_study.py [--env-dir DIR] [--maps a.exr b.hdr ...] [--bands 3] [--out
DIR]
Needs real environment maps in <data>/env ($CGAPRT_DATA, else the data folder beside the clone; or
--env-dir); exits with a message if absent.
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
import tempfile
from pathlib import Path

import cgaprt
import numpy as np
from cgaprt.apps.reproduce import default_data_dir

DEFAULT_MAPS = [
    "probes/uffizi.hdr",
    "probes/pisa.hdr",
    "blender/city.exr",
    "blender/courtyard.exr",
    "pmndrs/venice.exr",
]
AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def rel_l2(a: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """(K, m, 3) -> (K,): per-channel ||a - ref|| / ||ref|| over axis 1, averaged over channels."""
    num = np.linalg.norm(a - ref, axis=1)
    den = np.linalg.norm(ref, axis=1)
    return np.mean(num / np.where(den > 0, den, np.nan), axis=-1)


def atomic_path(target: Path, suffix: str):
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.stem}-", suffix=suffix)
    os.close(fd)
    return Path(tmp)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--env-dir", default=os.path.join(default_data_dir(), "env"))
    ap.add_argument(
        "--maps", nargs="+", default=DEFAULT_MAPS, help="paths relative to --env-dir (or absolute)"
    )
    ap.add_argument(
        "--bands", type=int, default=3, help="SH bands (the paper defines its method for 3)"
    )
    ap.add_argument("--step", type=float, default=5.0, help="angle step in degrees")
    ap.add_argument("--out", default="out/paper_error")
    args = ap.parse_args(argv)

    env_dir = Path(args.env_dir)
    paths = [Path(m) if Path(m).is_absolute() else env_dir / m for m in args.maps]
    missing = [str(p) for p in paths if not p.is_file()]
    if missing:
        print(
            f"paper_error_study: environment maps not found: {', '.join(missing)}", file=sys.stderr
        )
        return 2
    if not hasattr(cgaprt, "project_envmap"):
        print(
            "paper_error_study: this cgaprt has no project_envmap (environment-map projection)",
            file=sys.stderr,
        )
        return 2
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)

    angles = np.arange(0.0, 360.0 + 1e-9, args.step)
    n2 = args.bands * args.bands
    rows = []
    curves = {}  # (map, axis) -> rel_l2_nondc over angles
    for path in paths:
        name = path.stem
        c = np.asarray(
            cgaprt.project_envmap(str(path), args.bands, cs_phase=False), dtype=np.float64
        )
        if c.shape != (n2, 3):
            raise RuntimeError(
                f"project_envmap({path}) returned shape {c.shape}, expected {(n2, 3)}"
            )
        sets = np.broadcast_to(c, (angles.size, n2, 3))
        for axis_name, axis in AXES.items():
            rotors = np.stack(
                [cgaprt.Rotor.from_axis_angle(axis, np.radians(a)).as_array() for a in angles]
            )
            exact = cgaprt.rotate(sets, rotors, method="exact")
            paper = cgaprt.rotate(sets, rotors, method="paper")
            ivanic = cgaprt.rotate(sets, rotors, method="ivanic")
            e_all = rel_l2(paper, exact)
            e_nondc = rel_l2(paper[:, 1:], exact[:, 1:]) if n2 > 1 else np.zeros_like(e_all)
            check = np.max(np.abs(exact - ivanic), axis=(1, 2))
            curves[(name, axis_name)] = e_nondc
            for a, e1, e2, ch in zip(angles, e_all, e_nondc, check):
                rows.append((name, axis_name, f"{a:g}", f"{e1:.6e}", f"{e2:.6e}", f"{ch:.3e}"))
            worst = int(np.nanargmax(e_nondc))
            print(
                f"{name:>10} about {axis_name}: rel_l2 max {np.nanmax(e_all):.3f}, "
                f"l>=1 max {e_nondc[worst]:.3f} at {angles[worst]:g} deg, median "
                f"{np.nanmedian(e_nondc):.3f}; |exact - ivanic| <= {check.max():.1e}"
            )

    csv_path = out_dir / "paper_error.csv"
    tmp = atomic_path(csv_path, ".csv")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(
            ["map", "axis", "angle_deg", "rel_l2", "rel_l2_nondc", "max_abs_exact_vs_ivanic"]
        )
        w.writerows(rows)
    os.replace(tmp, csv_path)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 3, figsize=(15, 4.2), sharey=True)
    for ax, axis_name in zip(axs, AXES):
        for path in paths:
            ax.plot(angles, curves[(path.stem, axis_name)], label=path.stem)
        ax.set_title(f"rotation about {axis_name}")
        ax.set_xlabel("angle (degrees)")
        ax.set_xticks(np.arange(0, 361, 60))
        ax.grid(alpha=0.3)
    axs[0].set_ylabel("||c_paper - c_exact|| / ||c_exact||  (l >= 1, mean of RGB)")
    axs[-1].legend(fontsize=8)
    fig.suptitle(
        f"The paper's SH rotation vs the exact rotation ({args.bands} bands, real environment maps)"
    )
    fig.tight_layout()
    png_path = out_dir / "paper_error.png"
    tmp = atomic_path(png_path, ".png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, png_path)
    print(f"wrote {csv_path} and {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
