"""Texel bake throughput beside the vertex bake (same scene, samples) -> bench/results/texels.json.

The scene is the tests' low-poly box and sphere on a ground plane (620 triangles); the texel bake
(cgaprt.prt.texels, numpy on top of cgaprt's Embree scene) at two atlas sizes here and, at 256^2,
on a Dask LocalCluster of 2 worker processes (started before the clock; the result is checked
bit for bit against the local bake), the vertex bake (cgaprt.bake, C++) once. Memory per texel:
the stored texture (n^2 float16 coefficients and one coverage byte per atlas texel) and the peak of
the bake's working arrays (tracemalloc, a separate untimed run) per covered texel.
Run: .venv/bin/python bench/bench_texels.py
"""

from __future__ import annotations

import json
import os
import sys
import time
import tracemalloc
from pathlib import Path

import cgaprt
import numpy as np
from cgaprt.apps import assets
from cgaprt.prt import texels
from machine import machine

SAMPLES, BANDS = 256, 3
WORKERS = 2
STORED_BYTES = BANDS * BANDS * 2 + 1  # per atlas texel: float16 coefficients and coverage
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
        t, row = texel_row(v, f, n, size, "shadowed", "here")
        rows.append(row)
    import distributed

    with (
        distributed.LocalCluster(
            n_workers=WORKERS, threads_per_worker=1, processes=True, dashboard_address=None
        ) as lc,
        distributed.Client(lc) as client,
    ):
        for mode in ("shadowed", "interreflected"):
            local, row = (t, None) if mode == "shadowed" else texel_row(v, f, n, 256, mode, "here")
            if row:
                rows.append(row)
            remote, row = texel_row(v, f, n, 256, mode, client)
            row["bit_identical_to_local"] = bool(
                np.array_equal(remote.coeffs, local.coeffs)
                and np.array_equal(remote.coverage, local.coverage)
            )
            rows.append(row)
    memory = [memory_row(v, f, n, 256, mode) for mode in ("shadowed", "interreflected")]
    result = {
        "benchmark": "texels",
        "scene": f"low-poly ground, sphere and box ({len(f)} triangles, {len(v)} vertices)",
        "samples": SAMPLES,
        "bands": BANDS,
        "machine": machine(),
        "python": sys.version.split()[0],
        "cgaprt": cgaprt.__version__,
        "load_average_1_5_15": [round(x, 2) for x in os.getloadavg()],
        "note": "rays: occlusion rays of the vertex bake, intersection rays of the texel bake "
        "(the texel bake needs the hit's face to find texels inside geometry); on a shared, "
        f"loaded {os.cpu_count()}-core machine (load average at the end above); the cluster rows "
        f"are a LocalCluster of {WORKERS} worker processes on the same cores",
        "rows": rows,
        "memory_per_texel": memory,
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")
    for r in rows:
        print(
            f"{r['what']:55s} {r['points']:8d} pts {r['seconds']:7.2f} s "
            f"{r['points_per_second']:10.0f} pts/s {r['rays_per_second'] / 1e6:6.2f} Mrays/s "
            f"{r['bytes_per_point']} B/pt"
        )
    for m in memory:
        print(
            f"memory, {m['mode']}: stored {m['stored_bytes_per_atlas_texel']} B per atlas texel, "
            f"working peak {m['working_peak_bytes_per_texel']:.0f} B per covered texel"
        )
    return 0


def texel_row(v, f, n, size, mode, where):
    """(the bake, its bench row): bake_texels here (where "here") or on a distributed.Client."""
    kw = dict(atlas_size=size, samples=SAMPLES, bands=BANDS, mode=mode, bounces=1)
    if where != "here":
        kw["scheduler"] = where
    t0 = time.perf_counter()
    t = texels.bake_texels(v, f, n, **kw)
    sec = time.perf_counter() - t0
    baked = t.info["texels_baked"] + t.info["texels_inside"]
    on = "here" if where == "here" else f"LocalCluster, {WORKERS} workers"
    row = {
        "what": f"texels, {t.atlas.width}x{t.atlas.height} atlas, {mode}, {on}",
        "points": baked,
        "seconds": sec,
        "points_per_second": baked / sec,
        "rays": t.info["rays"],
        "rays_per_second": t.info["rays"] / sec,
        "bytes_per_point": STORED_BYTES,
        "texture_bytes": t.atlas.width * t.atlas.height * STORED_BYTES,
    }
    if "cluster" in t.info:
        row["cluster"] = t.info["cluster"]
    return t, row


def memory_row(v, f, n, size, mode) -> dict:
    """Bytes per texel: the stored texture, and the peak of the arrays a local bake allocates
    (tracemalloc sees numpy's buffers) over its covered texels."""
    tracemalloc.start()
    t = texels.bake_texels(v, f, n, atlas_size=size, samples=SAMPLES, bands=BANDS, mode=mode)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    covered = t.info["texels_baked"] + t.info["texels_inside"]
    atlas_texels = t.atlas.width * t.atlas.height
    return {
        "mode": mode,
        "atlas": f"{t.atlas.width}x{t.atlas.height}",
        "covered_texels": covered,
        "stored_bytes_per_atlas_texel": STORED_BYTES,
        "stored_bytes_per_covered_texel": atlas_texels * STORED_BYTES / covered,
        "working_peak_bytes": peak,
        "working_peak_bytes_per_texel": peak / covered,
    }


if __name__ == "__main__":
    raise SystemExit(main())
