"""`cgaprt reproduce`: the paper's Tables 2, 3 and 7-10 regenerated beside its printed numbers and
cgaprt's exact rotation (Markdown report + PNG plots).

- Table 2: the light of equation 29 projected at 3 bands (shown WITH the Condon-Shortley phase, as
  printed), rotated 190 deg about y by the paper's method and by the exact rotation.
- Table 3: time per rotation of one RGB coefficient set, bands 3-6, for the exact rotor kernel,
  the paper's method and Ivanic-Ruedenberg matrices, measured HERE through the Python API
  (cgaprt.rotate, one call per set, so Python call overhead is included; and one batched call
  over many sets, which is closer to the kernel cost). If a bench_rotate binary from the C++ build
  is found (build*/**/bench_rotate) its JSON output is included verbatim.
- Table 7: "MSE (%)" of the paper's method against a true rotation for the paper's six rotors.
- Tables 8-10: the same as a function of the angle about y, x and z, summarised as the maximum over
  0-90, 91-180, 181-270, 271-360 degrees, for bands 3-6 and three lights.
The paper defines neither its MSE nor its three environment maps. Here
    MSE (%) = 100 * |L_paper - L_exact|^2 / |L_exact|^2  (all coefficients, all RGB channels),
which by Parseval is the relative squared L2 error of the reconstructed light over the sphere.
Lights: light probes from DATA/env when present (projected with cgaprt.project_envmap), the paper's
analytic light and two other built-in analytic lights otherwise.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

from ..core.conventions import cs_phase_signs, lm_of_index
from ..core.projection import project_function
from ..core.rotate import rotate
from ..core.rotor import Rotor
from ..io import atomic
from ..io.coefficients import as_rgb
from ..io.envmap import project_envmap
from ..prt.progress import progress_bar
from . import lights, paper_data
from .plotting import pyplot

BANDS_RANGE = (3, 4, 5, 6)
PROBES = ("probes/grace_probe.hdr", "probes/stpetersangular.hdr", "probes/uffizi.hdr")


def _sun_and_sky(d: np.ndarray) -> np.ndarray:
    """Built-in light: a small bright sun at 40 deg elevation, azimuth 60 deg, over a blue-ish
    sky."""
    sun = np.array(
        [
            np.cos(np.radians(40)) * np.cos(np.radians(60)),
            np.cos(np.radians(40)) * np.sin(np.radians(60)),
            np.sin(np.radians(40)),
        ]
    )
    s = np.maximum(d @ sun, 0.0) ** 64 * 20.0
    sky = np.clip(d[..., 2], 0, 1) * 0.6 + 0.1
    return np.stack([s + sky * 0.8, s + sky * 0.9, s * 0.9 + sky * 1.2], -1)


def _window_light(d: np.ndarray) -> np.ndarray:
    """Built-in light: two soft rectangular-ish windows on opposite walls of different colours."""
    a = np.exp(-((d[..., 0] - 0.8) ** 2 + (d[..., 2] - 0.3) ** 2) * 12)
    b = np.exp(-((d[..., 1] + 0.7) ** 2 + (d[..., 2] - 0.5) ** 2) * 6) * 0.6
    return np.stack([a + 0.3 * b, a * 0.8 + b * 0.7, a * 0.6 + b], -1)


def _project(f, bands: int) -> np.ndarray:
    """(n^2, 3) coefficients of a built-in light (a function of directions)."""
    return as_rgb(
        project_function(f, bands, samples=lights.PAPER_LIGHT_SAMPLES), "projected coefficients"
    )


def _rotate(coeffs: np.ndarray, q, method: str) -> np.ndarray:
    """(n^2, 3) coefficients rotated by the rotor q (w, x, y, z; normalised as cgaprt.Rotor)."""
    return as_rgb(
        rotate(as_rgb(coeffs), Rotor.from_array(q), method=method),
        f"rotated coefficients ({method})",
    )


def _lights(data_dir: str | None, bands: int) -> dict[str, np.ndarray]:
    """name -> (n^2, 3) coefficients without the CS phase, at `bands` bands."""
    out: dict[str, np.ndarray] = {}
    if data_dir and os.path.isdir(os.path.join(data_dir, "env")):
        for rel in PROBES:
            path = os.path.join(data_dir, "env", rel)
            if os.path.isfile(path):
                out[Path(rel).stem] = as_rgb(
                    project_envmap(path, bands), f"coefficients of {path!r}"
                )
    if len(out) < 3:
        out["paper light (eq. 29)"] = _project(lights.paper_light, bands)
        out["built-in sun and sky"] = _project(_sun_and_sky, bands)
        out["built-in windows"] = _project(_window_light, bands)
    return dict(list(out.items())[:3])


def mse_percent(paper: np.ndarray, exact: np.ndarray) -> float:
    return float(100.0 * np.sum((paper - exact) ** 2) / np.sum(exact**2))


def _fmt(v) -> str:
    return " ".join(f"{round(float(x), 5) + 0.0:.5f}" for x in v)  # + 0.0: no "-0.00000"


def table2() -> tuple[list[str], dict]:
    light = _project(lights.paper_light, 3)
    q = Rotor.from_axis_angle((0, 1, 0), 190.0, degrees=True).as_array()
    signs = cs_phase_signs(3)
    c = light[:, 0] * signs
    paper = _rotate(light, q, "paper")[:, 0] * signs
    exact = _rotate(light, q, "exact")[:, 0] * signs
    lines = [
        "## Table 2: light coefficients of equation 29 (3 bands, WITH the Condon-Shortley phase, "
        "as printed)",
        "",
        "| | no rotation | 190 deg around y axis |",
        "|---|---|---|",
        f"| paper, printed (rotation: the paper's method) | {_fmt(paper_data.TABLE2_INPUT)} | "
        f"{_fmt(paper_data.TABLE2_ROTATED_Y190)} |",
        f"| cgaprt, paper's method | {_fmt(c)} | {_fmt(paper)} |",
        f"| cgaprt, exact rotation | {_fmt(c)} | {_fmt(exact)} |",
        "",
        "Largest deviation from the printed numbers: input "
        f"{np.max(np.abs(c - paper_data.TABLE2_INPUT)):.1e}, "
        f"paper's method {np.max(np.abs(paper - paper_data.TABLE2_ROTATED_Y190)):.1e} (the paper's "
        "projection was Monte Carlo). The exact rotation differs from the paper's method by up to "
        f"{np.max(np.abs(exact - paper)):.3f}; "
        f"MSE (%) of the paper's method for this rotation: {mse_percent(paper, exact):.2f}.",
        "",
    ]
    return lines, {"input": c, "paper": paper, "exact": exact}


def _time_per_call(fn, min_time: float) -> float:
    fn()
    n, t0 = 0, time.perf_counter()
    while True:
        fn()
        n += 1
        el = time.perf_counter() - t0
        if el >= min_time:
            return el / n


def _find_bench(root: Path) -> Path | None:
    for pattern in ("build/**/bench_rotate", "build*/**/bench_rotate"):
        for p in sorted(root.glob(pattern)):
            if p.is_file() and os.access(p, os.X_OK):
                return p
    return None


def table3(quick: bool, progress: bool) -> tuple[list[str], dict]:
    rng = np.random.default_rng(3)
    min_time = 0.05 if quick else 0.3
    batch = 1000 if quick else 20000
    rows, results = [], {}
    methods = ("exact", "paper", "ivanic")
    for bands in progress_bar(progress, iterable=BANDS_RANGE, desc="Table 3 timings"):
        c = rng.normal(size=(bands * bands, 3))
        q = Rotor.from_array(rng.normal(size=4)).as_array()
        single = {m: _time_per_call(lambda m=m: _rotate(c, q, m), min_time) * 1e3 for m in methods}
        batched = {}
        many = rng.normal(size=(batch, bands * bands, 3))
        qs = rng.normal(size=(batch, 4))
        qs /= np.linalg.norm(qs, axis=1, keepdims=True)
        for m in methods:
            try:
                batched[m] = (
                    _time_per_call(lambda m=m: rotate(many, qs, method=m), min_time) * 1e3 / batch
                )
            except Exception:  # batched rotors not supported by this build's rotate
                batched[m] = float("nan")
        results[bands] = {"single_ms": single, "batched_ms": batched}
        printed = [r for r in paper_data.TABLE3_MS if r[0] == bands]
        rows.append(
            f"| {bands} | {' / '.join(f'{r[1]:.3e}' for r in printed)} | "
            f"{' / '.join(f'{r[2]:.3e}' for r in printed)} | "
            + " | ".join(f"{single[m]:.3e}" for m in methods)
            + " | "
            + " | ".join("n/a" if np.isnan(batched[m]) else f"{batched[m]:.3e}" for m in methods)
            + " |"
        )
    lines = [
        "## Table 3: time per rotation of one light (milliseconds)",
        "",
        "Paper: its machine, its code (two datasets per band count). Measured here: this machine "
        f"({platform.machine()}, {os.cpu_count()} logical CPUs), RGB sets (n^2 x 3), cgaprt.rotate "
        "from Python. "
        "'per call' includes the Python call overhead (microseconds), so it says little about the "
        "kernels; "
        f"'batched' is one call over {batch} sets with one rotor each, divided by {batch}.",
        "",
        "| bands | paper: rotation matrices [8] | paper: CGA rotors | here per call: exact | "
        "paper's method | Ivanic | here batched: exact | paper's method | Ivanic |",
        "|---|---|---|---|---|---|---|---|---|",
        *rows,
        "",
    ]
    # --quick leaves out the C++ benchmark: a full bench_rotate run takes minutes.
    bench = (
        None
        if quick
        else _find_bench(Path(__file__).resolve().parents[3]) or _find_bench(Path.cwd())
    )
    if bench is not None:
        try:
            proc = subprocess.run([str(bench)], capture_output=True, text=True, timeout=120)
            if proc.returncode == 0:
                lines += [
                    f"C++ benchmark `{bench}` (measured here, output verbatim):",
                    "",
                    "```json",
                    proc.stdout.strip(),
                    "```",
                    "",
                ]
        except (OSError, subprocess.TimeoutExpired):
            pass
    return lines, results


def table7(light_sets: dict[str, np.ndarray]) -> tuple[list[str], dict]:
    names = list(light_sets)
    lines = [
        "## Table 7: MSE (%) of the paper's method against the exact rotation, the paper's rotors",
        "",
        "Rotors printed [a, b, c, d] = (w, x, y, z), normalised here (printed to 2 decimals). 3 "
        "bands.",
        "",
        "| rotor | paper's MSE (%) | " + " | ".join(f"here: {n}" for n in names) + " |",
        "|---|---|" + "---|" * len(names),
    ]
    out = {}
    for rotor, printed in paper_data.TABLE7:
        q = Rotor.from_array(rotor).as_array()
        vals = [
            mse_percent(_rotate(light_sets[n], q, "paper"), _rotate(light_sets[n], q, "exact"))
            for n in names
        ]
        out[str(rotor)] = vals
        # + 0.0: a printed -0 component reads as "0" (the rotor is the same)
        lines.append(
            f"| [{', '.join(f'{v + 0.0:g}' for v in rotor)}] | {printed:g} | "
            + " | ".join(f"{v:.2f}" for v in vals)
            + " |"
        )
    lines.append("")
    return lines, out


def axis_tables(data_dir, quick: bool, progress: bool) -> tuple[list[str], dict]:
    step = 10 if quick else 1
    angles = np.arange(0, 361, step, dtype=float)
    axes = {"y": (0.0, 1.0, 0.0), "x": (1.0, 0.0, 0.0), "z": (0.0, 0.0, 1.0)}
    curves: dict = {}
    names: list[str] = []
    light_by_bands = {
        b: _lights(data_dir, b)
        for b in progress_bar(progress, iterable=BANDS_RANGE, desc="projecting lights")
    }
    names = list(light_by_bands[3])
    total = len(axes) * len(BANDS_RANGE) * len(names)
    bar = progress_bar(progress, total=total, desc="Tables 8-10")
    for ax_name, axis in axes.items():
        for bands in BANDS_RANGE:
            for k, name in enumerate(names):
                light = light_by_bands[bands][name]
                vals = []
                for a in angles:
                    q = Rotor.from_axis_angle(axis, a, degrees=True).as_array()
                    vals.append(mse_percent(_rotate(light, q, "paper"), _rotate(light, q, "exact")))
                curves[(ax_name, bands, k)] = np.array(vals)
                bar.update()
    bar.close()
    lines = [
        "## Tables 8-10: MSE (%) of the paper's method against the exact rotation, by axis and "
        "angle",
        "",
        f"Angles 0-360 deg in steps of {step} deg. Each cell: maximum over the range, here "
        "(paper's printed maximum). "
        "The paper's three environment maps are not named; the lights here are: "
        + ", ".join(f"light {k + 1} = {n}" for k, n in enumerate(names))
        + ". The paper's rows are matched to ours by order only.",
        "",
    ]
    for ax_name in ("y", "x", "z"):
        num = paper_data.AXIS_TABLE_NUMBER[ax_name]
        lines += [
            f"### Table {num}: rotation about {ax_name}",
            "",
            "| light | bands | "
            + " | ".join(f"{lo}-{hi} deg" for lo, hi in paper_data.ANGLE_RANGES)
            + " |",
            "|---|---|" + "---|" * 4,
        ]
        for k in range(len(names)):
            for bands in BANDS_RANGE:
                v = curves[(ax_name, bands, k)]
                cells = []
                for r, (lo, hi) in enumerate(paper_data.ANGLE_RANGES):
                    sel = (angles >= lo) & (angles <= hi)
                    printed = (
                        paper_data.TABLE_AXIS_MAX[ax_name]
                        .get(k, {})
                        .get(bands, (float("nan"),) * 4)[r]
                    )
                    cells.append(f"{v[sel].max():.2f} ({printed:g})")
                lines.append(f"| {k + 1} | {bands} | " + " | ".join(cells) + " |")
        lines.append("")
    return lines, {"angles": angles, "curves": curves, "names": names, "lights3": light_by_bands[3]}


def _plot(path: Path, t2: dict, axis_data: dict) -> None:
    plt = pyplot()

    fig, axs = plt.subplots(1, 4, figsize=(18, 4.2))
    idx = np.arange(9)
    w = 0.27
    axs[0].bar(idx - w, paper_data.TABLE2_ROTATED_Y190, w, label="paper, printed")
    axs[0].bar(idx, t2["paper"], w, label="cgaprt, paper's method")
    axs[0].bar(idx + w, t2["exact"], w, label="cgaprt, exact")
    axs[0].set_xticks(idx, [f"{lm_of_index(i)}" for i in idx], fontsize=7, rotation=45)
    axs[0].set_title("Table 2: rotated 190 deg about y (CS phase)", fontsize=9)
    axs[0].legend(fontsize=7)
    angles = axis_data["angles"]
    for j, ax_name in enumerate(("y", "x", "z")):
        ax = axs[j + 1]
        for k, name in enumerate(axis_data["names"]):
            (line,) = ax.plot(angles, axis_data["curves"][(ax_name, 3, k)], label=f"here: {name}")
            printed = paper_data.TABLE_AXIS_MAX[ax_name][k][3]
            ax.hlines(
                printed,
                0,
                360,
                colors=line.get_color(),
                linestyles=":",
                label=f"paper's max, map {k + 1}",
            )
        ax.set_title(
            f"Table {paper_data.AXIS_TABLE_NUMBER[ax_name]}: about {ax_name}, 3 bands", fontsize=9
        )
        ax.set_xlabel("angle (deg)")
        ax.set_ylabel("MSE (%) paper's method vs exact")
        ax.set_xticks([0, 90, 180, 270, 360])
        ax.legend(fontsize=6)
    fig.tight_layout()
    atomic.write_with(path, lambda tmp: fig.savefig(tmp, format="png", dpi=100))
    plt.close(fig)


def default_data_dir() -> str:
    """Where real light probes are looked for: $CGAPRT_DATA, else the folder "shared" / "data"
    beside
    the working directory (a cgaprt checkout next to its data); built-in lights otherwise."""
    return os.environ.get("CGAPRT_DATA") or os.path.join(os.getcwd(), os.pardir, "shared", "data")


def run(
    out_dir: str | os.PathLike,
    data_dir: str | None = None,
    progress: bool = True,
    quick: bool = False,
    builtin_lights: bool = False,
) -> list[str]:
    """Write reproduce.md, reproduce.png and reproduce.json into out_dir; returns their paths.
    data_dir: real light probes in data_dir/env (an error if it has none); default:
    default_data_dir()
    when it has them, else the built-in lights. builtin_lights=True: the built-in lights only."""
    t0 = time.perf_counter()
    if data_dir is not None and not os.path.isdir(os.path.join(data_dir, "env")):
        raise ValueError(
            f"data: {data_dir} has no env/ folder of light probes (omit it for the built-in lights)"
        )
    data_dir = None if builtin_lights else default_data_dir() if data_dir is None else data_dir
    pyplot()  # before any work: a missing matplotlib is one line, not minutes then a failure
    with atomic.staged_directory(out_dir) as stage:
        l2, t2 = table2()
        l3, t3 = table3(quick, progress)
        la, axis_data = axis_tables(data_dir, quick, progress)
        l7, t7 = table7(axis_data["lights3"])
        text = [
            "# The paper's tables, regenerated by cgaprt",
            "",
            "Conventions: real orthonormal SH, index l(l+1)+m, z-up. Rotors (w, x, y, z), R = w - "
            "x e23 - y e31 - z e12; "
            "rotations rotate the light, g(s) = f(R^-1 s). 'Exact' is cgaprt's default rotation; "
            "'paper's method' is the "
            "paper's equations 26-28 (a per-coefficient scaling, not a rotation). "
            "MSE (%) = 100 |L_paper - L_exact|^2 / |L_exact|^2 over all coefficients and channels "
            "(the paper does not define its MSE).",
            "",
            *l2,
            *l3,
            *l7,
            *la,
            "![plots](reproduce.png)",
            "",
            f"Generated in {time.perf_counter() - t0:.1f} s.",
            "",
        ]
        _plot(stage / "reproduce.png", t2, axis_data)
        atomic.write_text(stage / "reproduce.md", "\n".join(text))
        summary = {
            "table2": {k: [float(x) for x in v] for k, v in t2.items()},
            "table3_ms": {str(b): v for b, v in t3.items()},
            "table7_mse_percent": t7,
            "lights": axis_data["names"],
            "axis_max_mse_percent": {
                f"{a}/{b}/{k}": [float(axis_data["curves"][(a, b, k)].max())]
                for (a, b, k) in axis_data["curves"]
            },
        }
        atomic.write_text(
            stage / "reproduce.json", json.dumps(summary, indent=1, default=float) + "\n"
        )
        names = sorted(p.name for p in stage.iterdir())
    return [str(Path(out_dir) / n) for n in names]
