"""`cgaprt demo`: the whole pipeline on built-in data (no download).

The built-in scene (assets.demo_scene: ground, sphere, box, floating torus knot) is baked with
shadowed diffuse transfer at 3 bands, lit by the paper's analytic light (equation 29, corrected;
projected WITHOUT the Condon-Shortley phase, cgaprt's internal convention) and rendered:
  1. unrotated,
  2. light rotated 190 deg about +y with the exact rotation driven by the rotor,
  3. the same rotor with the paper's method (equations 26-28, a per-coefficient scaling),
  4. |exact - paper| at the same exposure.
Outputs (in DIR): unrotated.png, rotated_exact.png, rotated_paper.png, difference.png,
contact_sheet.png, light*.json (coefficients), transfer.npz, scene.glb (the scene, its transfer and
the light as glTF 2.0, cgaprt/io/gltf.py) and report.md (coefficients in the layout of the
paper's Table 2 WITH the CS phase, so they compare with the printed numbers; timings).
"""

from __future__ import annotations

import os
import platform
import time
from pathlib import Path

import numpy as np

from ..core.conventions import cs_phase_signs, lm_of_index
from ..core.projection import project_function
from ..core.rotate import rotate
from ..core.rotor import Rotor
from ..io import atomic
from ..io.coefficients import Coefficients, as_rgb, write_coefficients
from ..io.gltf import export_gltf
from ..io.mesh import Mesh
from ..io.transfer import save_transfer
from ..prt.bake import DEFAULT_SAMPLES, bake
from ..prt.progress import progress_bar
from ..render import renderer
from . import assets, lights, paper_data

BANDS = 3
ROTATION_AXIS = (0.0, 1.0, 0.0)
ROTATION_DEG = 190.0
DIFF_GAIN = 4.0  # the difference image is scaled by this before display
VIEW = dict(azimuth_deg=-110.0, elevation_deg=30.0)


LIT_FROM_BEHIND = "behind and low, and their shadows fall toward the viewer"
LIT_FROM_THE_VIEWER = "the viewer side, low"


def _timeit(fn, min_time=0.2, max_calls=20000):
    """Mean seconds per call of fn() over repeated calls (at least ~min_time in total)."""
    fn()
    calls, start = 0, time.perf_counter()
    while True:
        fn()
        calls += 1
        elapsed = time.perf_counter() - start
        if elapsed >= min_time or calls >= max_calls:
            return elapsed / calls


def contact_sheet(images: list[np.ndarray], labels: list[str], columns: int = 2) -> np.ndarray:
    """Tile (H, W, 3) uint8 images with a caption strip above each."""
    from PIL import Image, ImageDraw, ImageFont  # pillow: imported when a sheet is drawn

    h, w = images[0].shape[:2]
    cap = max(18, h // 16)
    rows = (len(images) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * w, rows * (h + cap)), (255, 255, 255))
    try:
        font = ImageFont.load_default(size=int(cap * 0.7))
    except TypeError:  # Pillow < 10.1
        font = ImageFont.load_default()
    draw = ImageDraw.Draw(sheet)
    for k, (img, label) in enumerate(zip(images, labels)):
        x, y = (k % columns) * w, (k // columns) * (h + cap)
        sheet.paste(Image.fromarray(img), (x, y + cap))
        draw.text((x + 6, y + cap * 0.12), label, fill=(0, 0, 0), font=font)
    return np.asarray(sheet)


def _fmt(v) -> str:
    return " ".join(f"{round(float(x), 5) + 0.0:.5f}" for x in v)  # + 0.0: no "-0.00000"


def rotated_lobe() -> dict:
    """Where the exact rotation takes the paper light's horizon lobe (azimuth 2.5 rad, on the
    equator; lights.paper_light), and its azimuth difference from the demo camera, in degrees."""
    d = Rotor.from_axis_angle(ROTATION_AXIS, np.radians(ROTATION_DEG)).apply(
        [np.cos(2.5), np.sin(2.5), 0.0]
    )
    az = float(np.degrees(np.arctan2(d[1], d[0])))
    delta = abs((az - VIEW["azimuth_deg"] + 180.0) % 360.0 - 180.0)
    return {
        "azimuth": az,
        "elevation": float(np.degrees(np.arcsin(np.clip(d[2], -1, 1)))),
        "from_camera": delta,
    }


def _report(c_cs, exact_cs, paper_cs, timings, stats, scene, samples, size) -> str:
    lobe = rotated_lobe()
    lines = [
        "# cgaprt demo",
        "",
        "Scene: built-in procedural ground plane, sphere, box and torus knot "
        f"({len(scene.vertices)} vertices, "
        f"{len(scene.faces)} triangles), shadowed diffuse PRT at {BANDS} bands, {samples} "
        "directions per vertex. "
        "Light: the paper's equation 29 (corrected, the README's 'The paper, checked'): a disc "
        "around +z and a lobe near the horizon at "
        "azimuth 2.5 rad. Rotation: 190 deg about +y, rotor "
        f"(w, x, y, z) = ({', '.join(f'{v:.6f}' for v in stats['rotor'])}).",
        "",
        "## Coefficients in the layout of the paper's Table 2",
        "",
        "With the Condon-Shortley phase (the convention of the paper's Table 2; cgaprt computes "
        "without it and "
        "negates the odd-m coefficients for this table). Order l(l+1)+m: Y00, Y1-1, Y10, Y11, "
        "Y2-2, Y2-1, Y20, Y21, Y22.",
        "",
        "| | no rotation | 190 deg around y axis |",
        "|---|---|---|",
        "| Light coefficients, paper (printed; rotated = paper's method) | "
        f"{_fmt(paper_data.TABLE2_INPUT)} | {_fmt(paper_data.TABLE2_ROTATED_Y190)} |",
        f"| cgaprt, paper's method (`--method paper`) | {_fmt(c_cs)} | {_fmt(paper_cs)} |",
        f"| cgaprt, exact rotation (`--method exact`, default) | {_fmt(c_cs)} | {_fmt(exact_cs)} |",
        "| Rendering | ![unrotated](unrotated.png) | exact: ![exact](rotated_exact.png) paper: "
        "![paper](rotated_paper.png) |",
        "",
        "Per coefficient:",
        "",
        "| i | (l, m) | paper input | cgaprt input | paper rotated (printed) | cgaprt paper method "
        "| cgaprt exact |",
        "|---|---|---|---|---|---|---|",
    ]
    for i in range(BANDS * BANDS):
        l, m = lm_of_index(i)
        lines.append(
            f"| {i} | ({l}, {m}) | {paper_data.TABLE2_INPUT[i]:.5f} | {c_cs[i]:.5f} | "
            f"{paper_data.TABLE2_ROTATED_Y190[i]:.5f} | {paper_cs[i]:.5f} | {exact_cs[i]:.5f} |"
        )
    lines += [
        "",
        f"Largest difference to the printed numbers: input {stats['input_dev']:.1e}, paper's "
        f"method {stats['paper_dev']:.1e} "
        "(the printed input was projected by Monte Carlo; cgaprt's projection is "
        "quadrature-accurate).",
        "The exact rotation differs from the paper's method by up to "
        f"{stats['exact_vs_paper']:.3f} per coefficient "
        f"(relative {stats['exact_vs_paper_rel']:.0%} of the rotated coefficient vector's norm): "
        "the paper's method only "
        "scales each coefficient, so it never mixes coefficients within a band and is a true "
        "rotation only at multiples of 180 deg about the coordinate axes.",
        "",
        "## What the pictures show",
        "",
        "![contact sheet](contact_sheet.png)",
        "",
        "- **unrotated**: light from above (the disc around +z) and a lobe from the horizon at "
        "azimuth 143 deg; the sphere, "
        "box and knot cast soft shadows onto the ground and the knot shadows itself.",
        "- **rotated exact**: 190 deg about y turns the +z disc almost straight down (below the "
        "ground, which therefore "
        f"darkens) and brings the horizon lobe round to azimuth {lobe['azimuth']:.0f} deg, "
        f"{abs(lobe['elevation']):.0f} deg "
        f"{'under' if lobe['elevation'] < 0 else 'over'} the horizon, {lobe['from_camera']:.0f} "
        "deg round from the camera "
        f"(azimuth {VIEW['azimuth_deg']:.0f} deg): the objects are now lit from "
        f"{LIT_FROM_BEHIND if lobe['from_camera'] > 90 else LIT_FROM_THE_VIEWER}.",
        "- **rotated, paper's method**: the same rotor through equations 26-28. Band 1 keeps its "
        "direction only where a "
        "coefficient happens to be an eigenvector; the light direction and its band-2 shape come "
        "out wrong.",
        f"- **difference**: |exact - paper| x {DIFF_GAIN:g} at the same exposure (unscaled: max "
        f"{stats['max_diff']:.3f}, "
        f"mean {stats['mean_diff']:.4f} in linear radiance over the covered pixels; the unrotated "
        f"image's 99th-percentile luminance is {stats['p99']:.3f}).",
        "",
        "Display transform: display = sRGB(clamp(exposure x radiance)), one exposure for all four "
        "images "
        f"({stats['exposure']:.4f}, from the unrotated image: 0.8 / 99th-percentile luminance).",
        "",
        "## Timings (this machine)",
        "",
        "| step | time |",
        "|---|---|",
    ]
    for key, label in [
        ("scene", "build scene"),
        ("project", "project light (3 bands)"),
        ("bake", f"bake shadowed transfer ({samples} dirs/vertex)"),
        ("rotate_exact_us", "rotate exact, per call (Python API)"),
        ("rotate_paper_us", "rotate paper's method, per call (Python API)"),
        ("render", "render 3 images + difference (OpenGL)"),
        ("total", "total wall time"),
    ]:
        v = timings[key]
        lines.append(
            f"| {label} | {v:.1f} us |" if key.endswith("_us") else f"| {label} | {v:.2f} s |"
        )
    lines += [
        "",
        f"Machine: {platform.machine()}, {os.cpu_count()} logical CPUs, renderer: "
        f"{stats['gl_renderer']}; image size {size[0]}x{size[1]}.",
        "",
    ]
    return "\n".join(lines)


def run(
    out_dir: str | os.PathLike,
    size=(640, 480),
    samples: int = DEFAULT_SAMPLES,
    progress: bool = True,
    keep_arrays: bool = False,
) -> dict:
    """Run the demo into out_dir; returns {'files', 'report', 'timings', ...} (with the linear
    images,
    light coefficients, scene and transfer when keep_arrays=True, for tests)."""
    t_start = time.perf_counter()
    timings: dict[str, float] = {}
    steps = progress_bar(progress, total=6, desc="cgaprt demo", unit="step")

    def step(name):
        steps.set_postfix_str(name)

    with atomic.staged_directory(out_dir) as stage:
        step("scene")
        t = time.perf_counter()
        scene = assets.demo_scene()
        timings["scene"] = time.perf_counter() - t
        steps.update()

        step("project")
        t = time.perf_counter()
        light = as_rgb(
            project_function(
                lights.paper_light, BANDS, cs_phase=False, samples=lights.PAPER_LIGHT_SAMPLES
            ),
            "projected coefficients",
        )
        timings["project"] = time.perf_counter() - t
        steps.update()

        step("bake")
        t = time.perf_counter()
        baked = bake(
            scene.vertices,
            scene.faces,
            normals=scene.normals,
            bands=BANDS,
            mode="shadowed",
            samples=samples,
            progress=bool(progress),
            return_info=True,
        )
        transfer = np.asarray(baked.coeffs)
        timings["bake"] = time.perf_counter() - t
        steps.update()

        step("rotate")
        q = Rotor.from_axis_angle(ROTATION_AXIS, ROTATION_DEG, degrees=True).as_array()
        rotor = Rotor.from_array(q)
        exact = rotate(light, rotor, method="exact")
        paper = rotate(light, rotor, method="paper")
        timings["rotate_exact_us"] = _timeit(lambda: rotate(light, rotor, method="exact")) * 1e6
        timings["rotate_paper_us"] = _timeit(lambda: rotate(light, rotor, method="paper")) * 1e6
        steps.update()

        step("render")
        t = time.perf_counter()
        kw = dict(size=size, **VIEW)
        img0 = renderer.render_prt(scene.vertices, scene.faces, transfer, light, **kw)
        img_exact = renderer.render_prt(scene.vertices, scene.faces, transfer, exact, **kw)
        img_paper = renderer.render_prt(scene.vertices, scene.faces, transfer, paper, **kw)
        diff = np.abs(img_exact - img_paper) * DIFF_GAIN
        diff[..., 3] = np.maximum(img_exact[..., 3], img_paper[..., 3])
        exposure = renderer.auto_exposure(img0)
        shown = [
            renderer.to_display(im, exposure=exposure) for im in (img0, img_exact, img_paper, diff)
        ]
        timings["render"] = time.perf_counter() - t
        names = ["unrotated.png", "rotated_exact.png", "rotated_paper.png", "difference.png"]
        for name, im in zip(names, shown):
            renderer.save_png(stage / name, im)
        labels = [
            "unrotated",
            "rotated 190 deg about y: exact",
            "rotated 190 deg about y: paper's method",
            f"|exact - paper| x {DIFF_GAIN:g} (same exposure)",
        ]
        renderer.save_png(stage / "contact_sheet.png", contact_sheet(shown, labels))
        steps.update()

        step("report")
        signs = cs_phase_signs(BANDS)
        c_cs, exact_cs, paper_cs = (light[:, 0] * signs, exact[:, 0] * signs, paper[:, 0] * signs)
        src = "builtin:paper (the paper's equation 29, corrected)"
        write_coefficients(stage / "light.json", Coefficients(light, False, src))
        save_transfer(stage / "transfer.npz", baked)
        mesh = Mesh(
            vertices=np.asarray(scene.vertices, np.float32),
            faces=np.asarray(scene.faces, np.int64),
            normals=None if scene.normals is None else np.asarray(scene.normals, np.float32),
            source="builtin:demo",
        )
        export_gltf(stage / "scene.glb", mesh, baked, Coefficients(light, False, src), name="demo")
        rot = [{"rotor_wxyz": [float(v) for v in q]}]
        write_coefficients(
            stage / "light_rotated_exact.json",
            Coefficients(exact, False, src, [dict(rot[0], method="exact")]),
        )
        write_coefficients(
            stage / "light_rotated_paper.json",
            Coefficients(paper, False, src, [dict(rot[0], method="paper")]),
        )
        mask = diff[..., 3] > 0.5
        lum0 = renderer.luminance(np.maximum(img0[..., :3], 0))[img0[..., 3] > 0.5]
        stats = {
            "rotor": q,
            "input_dev": float(np.max(np.abs(c_cs - paper_data.TABLE2_INPUT))),
            "paper_dev": float(np.max(np.abs(paper_cs - paper_data.TABLE2_ROTATED_Y190))),
            "exact_vs_paper": float(np.max(np.abs(exact_cs - paper_cs))),
            "exact_vs_paper_rel": float(
                np.linalg.norm(exact_cs - paper_cs) / np.linalg.norm(exact_cs)
            ),
            "max_diff": float(diff[..., :3][mask].max()) / DIFF_GAIN if mask.any() else 0.0,
            "mean_diff": float(diff[..., :3][mask].mean()) / DIFF_GAIN if mask.any() else 0.0,
            "p99": float(np.percentile(lum0, 99)) if lum0.size else 0.0,
            "exposure": exposure,
            "gl_renderer": renderer.gl_context().info.get("GL_RENDERER", "?"),
        }
        timings["total"] = time.perf_counter() - t_start
        atomic.write_text(
            stage / "report.md",
            _report(c_cs, exact_cs, paper_cs, timings, stats, scene, samples, size),
        )
        steps.update()
        steps.close()
        files = sorted(p.name for p in Path(stage).iterdir())
    out = Path(out_dir)
    result = {
        "files": [str(out / f) for f in files],
        "report": str(out / "report.md"),
        "timings": timings,
        "stats": stats,
    }
    if keep_arrays:
        result.update(
            scene=scene,
            transfer=transfer,
            light=light,
            exact=exact,
            paper=paper,
            rotor=q,
            images={"unrotated": img0, "exact": img_exact, "paper": img_paper, "difference": diff},
            exposure=exposure,
            view=dict(size=size, **VIEW),
        )
    return result
