"""Texel bake throughput beside the vertex bake (same scene, samples) -> bench/results/texels.json.

The scene is the tests' low-poly box and sphere on a ground plane (620 triangles); the texel bake
(cgaprt.prt.texels, numpy on top of cgaprt's Embree scene) at two atlas sizes, the vertex bake
(cgaprt.bake, C++) once. Memory per texel: n^2 coefficients in float16 as stored, plus one coverage
byte. Run: .venv/bin/python bench/bench_texels.py
"""

from __future__ import annotations

import json
import os
import platform
import sys
import time
from pathlib import Path

import cgaprt
from cgaprt.apps import assets
from cgaprt.prt import texels

SAMPLES, BANDS = 256, 3
OUT = Path(__file__).parent / "results" / "texels.json"


def scene():
    v, f = assets._merge(
        [
            assets.plane(half=2.2, n=5),
            assets.uv_sphere((-0.95, 0.55, 0.55), 0.55, 24, 13),
            assets.box((0.85, 0.75, 0.4), (0.8, 0.8, 0.8), angle_z_deg=25.0, n=2),
        ]
    )
    return v, f, assets.vertex_normals(v, f)


def main() -> int:
    v, f, n = scene()
    rows = []
    t0 = time.perf_counter()
    tv = cgaprt.bake(v, f, n, bands=BANDS, samples=SAMPLES, progress=False, return_info=True)
    sec = time.perf_counter() - t0
    rows.append(
        {
            "what": "vertices (cgaprt.bake, C++)",
            "points": len(v),
            "seconds": sec,
            "points_per_second": len(v) / sec,
            "rays": tv.info["occlusion_rays"],
            "rays_per_second": tv.info["occlusion_rays"] / sec,
            "bytes_per_point": BANDS * BANDS * 4,
        }
    )
    demo = assets.demo_scene(1)  # the vertex bake at a point count like the texels'
    t0 = time.perf_counter()
    td = cgaprt.bake(demo, bands=BANDS, samples=SAMPLES, progress=False, return_info=True)
    sec = time.perf_counter() - t0
    rows.append(
        {
            "what": "vertices of the full demo scene (cgaprt.bake, C++)",
            "points": demo.vertex_count,
            "seconds": sec,
            "points_per_second": demo.vertex_count / sec,
            "rays": td.info["occlusion_rays"],
            "rays_per_second": td.info["occlusion_rays"] / sec,
            "bytes_per_point": BANDS * BANDS * 4,
        }
    )
    for size in (128, 256):
        t0 = time.perf_counter()
        t = texels.bake_texels(v, f, n, atlas_size=size, samples=SAMPLES, bands=BANDS)
        sec = time.perf_counter() - t0
        baked = t.info["texels_baked"] + t.info["texels_inside"]
        rows.append(
            {
                "what": f"texels, {t.atlas.width}x{t.atlas.height} atlas (numpy + RayScene)",
                "points": baked,
                "seconds": sec,
                "points_per_second": baked / sec,
                "rays": t.info["rays"],
                "rays_per_second": t.info["rays"] / sec,
                "bytes_per_point": BANDS * BANDS * 2 + 1,
                "texture_bytes": t.atlas.width * t.atlas.height * (BANDS * BANDS * 2 + 1),
            }
        )
    result = {
        "benchmark": "texels",
        "scene": f"low-poly ground, sphere and box ({len(f)} triangles, {len(v)} vertices)",
        "samples": SAMPLES,
        "bands": BANDS,
        "cpus": os.cpu_count(),
        "machine": platform.machine(),
        "python": sys.version.split()[0],
        "cgaprt": cgaprt.__version__,
        "note": "rays: occlusion rays of the vertex bake, intersection rays of the texel bake "
        "(the texel bake needs the hit's face to find texels inside geometry); on a shared, "
        "loaded 2-core machine",
        "rows": rows,
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")
    for r in rows:
        print(
            f"{r['what']:55s} {r['points']:8d} pts {r['seconds']:7.2f} s "
            f"{r['points_per_second']:10.0f} pts/s {r['rays_per_second'] / 1e6:6.2f} Mrays/s "
            f"{r['bytes_per_point']} B/pt"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
