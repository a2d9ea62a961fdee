"""Frames per second of `cgaprt view` in headless chromium (software WebGL2: SwiftShader on the CPU,
so the figures are a floor for any GPU), with the turntable on, for the demo scene and for two
35k-vertex bunnies (<data>/mesh/glmark2-bunny.obj, <data> = $CGAPRT_DATA or the data folder beside
the clone; skipped without it). Prints JSON; with
--screenshot PNG also saves a picture of the demo scene in the viewer.

Usage: python bench/bench_viewer.py [--seconds S] [--screenshot PNG]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from machine import machine

REPO = Path(__file__).resolve().parent.parent
DATA = Path(os.environ.get("CGAPRT_DATA") or REPO.parent / "shared" / "data")
FLAGS = [
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def _cgaprt(*args):
    r = subprocess.run(
        [sys.executable, "-m", "cgaprt.cli", *map(str, args)], capture_output=True, text=True
    )
    if r.returncode:
        raise SystemExit(f"cgaprt {args[0]} failed: {r.stderr.strip()}")


def _two_bunnies(d: Path) -> Path | None:
    import numpy as np
    import trimesh

    src = DATA / "mesh" / "glmark2-bunny.obj"
    if not src.is_file():
        return None
    bunny = trimesh.load(src, process=False, force="mesh")
    scene = trimesh.Scene()
    width = float(np.ptp(bunny.vertices[:, 0]))
    for k, name in enumerate(("bunny_left", "bunny_right")):
        m = np.eye(4)
        m[0, 3] = (k - 0.5) * 1.2 * width
        scene.add_geometry(bunny, node_name=name, geom_name=name, transform=m)
    scene.export(d / "bunnies_in.glb", include_normals=True)
    _cgaprt(
        "bake", d / "bunnies_in.glb", "-o", d / "bunnies.npz", "--samples", "256", "--no-progress"
    )
    _cgaprt(
        "export",
        d / "bunnies_in.glb",
        "--transfer",
        d / "bunnies.npz",
        "--env",
        "builtin:paper",
        "-o",
        d / "bunnies.glb",
    )
    return d / "bunnies.glb"


def measure(glb: Path, seconds: float, size, screenshot: Path | None = None) -> dict:
    from cgaprt.render.viewer import ViewerServer
    from playwright.sync_api import sync_playwright

    server = ViewerServer(glb, port=0, size=size).start()
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path="/usr/bin/chromium", args=FLAGS, headless=True
            )
            page = browser.new_page(viewport={"width": size[0] + 40, "height": size[1] + 160})
            page.goto(server.url)
            page.evaluate("window.cgaprt.ready")
            page.evaluate("window.cgaprt.setSpin(true)")
            f0 = page.evaluate("window.cgaprt.stats.frames")
            t0 = time.perf_counter()
            time.sleep(seconds)
            f1 = page.evaluate("window.cgaprt.stats.frames")
            rot_ms = page.evaluate("window.cgaprt.stats.rotationMs")
            if screenshot is not None:
                page.evaluate("window.cgaprt.setSpin(false)")
                page.evaluate("window.cgaprt.setRotor(0.906, 0.0, 0.423, 0.0)")
                page.evaluate(
                    "async () => { await window.cgaprt.nextFrame(); await "
                    "window.cgaprt.nextFrame(); }"
                )
                page.screenshot(path=str(screenshot), full_page=True)
            browser.close()
    finally:
        server.stop()
    fps = (f1 - f0) / (time.perf_counter() - t0)
    return {
        "fps": round(fps, 2),
        "rotation_gpu_ms": rot_ms,
    }  # None: the browser has no GPU timer queries


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--screenshot", type=Path, default=None)
    args = ap.parse_args()
    size = (960, 640)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        _cgaprt("demo", "-o", d / "demo", "--size", "64x48", "--samples", "256", "--no-progress")
        from cgaprt.io.gltf import read_gltf

        for name, glb in (
            ("demo scene", d / "demo" / "scene.glb"),
            ("two bunnies", _two_bunnies(d)),
        ):
            if glb is None:
                continue
            shot = args.screenshot if name == "demo scene" else None
            r = measure(glb, args.seconds, size, shot)
            r.update(scene=name, vertices=int(len(read_gltf(glb)["positions"])), size=list(size))
            rows.append(r)
    print(
        json.dumps(
            {
                "benchmark": "viewer_fps",
                "renderer": "chromium headless, SwiftShader WebGL2 (CPU)",
                "machine": machine(),
                "results": rows,
            },
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
