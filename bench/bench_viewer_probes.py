"""How long relighting a 16^3 probe grid at 3 bands (M (R L) for 4096 probes, 3 channels) takes in
`cgaprt view`, in headless chromium on SwiftShader (CPU): the page's GPU pass (window.cgaprt.
timeRelight: passes timed to a pixel read back) against the same product in plain JavaScript on
Float32Arrays (the alternative: relight on the CPU per light change, then upload the texture).
Prints JSON (bench/results/viewer_probes.json holds a run).

Usage: python bench/bench_viewer_probes.py [--runs N]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
import trimesh

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests" / "support"))
from chromium import FLAGS  # noqa: E402
from machine import machine  # noqa: E402
from probe_scenes import voxel_mesh  # noqa: E402

# M (n^2 x n^2) times the light (n^2 x 3) for every probe, as a CPU relight would do it
JS_RELIGHT = """([probes, n2, runs]) => {
  const m = new Float32Array(probes * n2 * n2).map((_, i) => Math.sin(i));
  const light = new Float32Array(n2 * 3).map((_, i) => Math.cos(i));
  const out = new Float32Array(probes * n2 * 3);
  const t0 = performance.now();
  for (let r = 0; r < runs; ++r) {
    for (let p = 0; p < probes; ++p) for (let k = 0; k < n2; ++k) {
      let a = 0, b = 0, c = 0;
      const row = (p * n2 + k) * n2;
      for (let j = 0; j < n2; ++j) {
        const v = m[row + j];
        a += v * light[3 * j]; b += v * light[3 * j + 1]; c += v * light[3 * j + 2];
      }
      const o = (p * n2 + k) * 3;
      out[o] = a; out[o + 1] = b; out[o + 2] = c;
    }
  }
  return [(performance.now() - t0) / runs, out[7]];
}"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=20)
    args = ap.parse_args()
    from cgaprt.cli import main as cli
    from cgaprt.render.viewer import ViewerServer
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        occ = np.zeros((4, 2, 3), bool)
        occ[:, :, 0] = True
        occ[2:, :, 2] = True
        v, f, _ = voxel_mesh([0, 0.5, 1, 1.5, 2], [0, 0.5, 1], [-0.1, 0, 0.6, 0.7], occ)
        trimesh.Trimesh(v, f, process=True).export(d / "shelter.obj")
        mesh, fast = str(d / "shelter.obj"), ["--samples", "16", "--no-progress"]
        for job in (
            ["bake", mesh, "-o", d / "t.npz", *fast],
            ["bake-probes", mesh, "-o", d / "p.npz", "--resolution", "16,16,16",
             "--surface-samples", "16", "--depth-resolution", "4", *fast],
            ["export", mesh, "--transfer", d / "t.npz", "--env", "builtin:paper",
             "--probes", d / "p.npz", "-o", d / "scene.glb"],
        ):  # fmt: skip
            with open(os.devnull, "w") as null:
                old, sys.stdout = sys.stdout, null
                try:
                    assert cli([str(a) for a in job]) == 0, job
                finally:
                    sys.stdout = old
        server = ViewerServer(d / "scene.glb", port=0, size=(320, 240)).start()
        try:
            with sync_playwright() as p:
                browser = p.chromium.launch(
                    executable_path=shutil.which("chromium"), args=FLAGS, headless=True
                )
                page = browser.new_page()
                page.goto(server.url)
                page.evaluate("window.cgaprt.ready")
                page.evaluate("window.cgaprt.timeRelight(3)")  # warm up
                gpu_ms = page.evaluate(f"window.cgaprt.timeRelight({args.runs})")
                js_ms = page.evaluate(JS_RELIGHT, [16**3, 9, args.runs])[0]
                version = browser.version
                browser.close()
        finally:
            server.stop()
    print(
        json.dumps(
            {
                "benchmark": "viewer probe relight, 16^3 probes, 3 bands, RGB",
                "browser": f"chromium {version}, headless, SwiftShader WebGL2",
                "machine": machine(),
                "runs": args.runs,
                "gpu_pass_ms": round(gpu_ms, 3),
                "javascript_ms": round(js_ms, 3),
            },
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
