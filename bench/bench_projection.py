"""Benchmark: SH projection of a 1024 x 512 lat-long environment map (EXR).

Uses <data>/env/blender/*.exr (<data> = $CGAPRT_DATA, else the data folder beside the clone:
cgaprt.apps.reproduce.default_data_dir)
when present, else writes a synthetic 1024 x 512 DWAB EXR (OpenEXR package) or uses a
synthetic array. Prints one JSON object: load and projection times in milliseconds (median of
`--repeat` runs) per file, band count and thread count.

    python bench/bench_projection.py [--repeat 7] [--bands 3 5 8] [--files N]
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import statistics
import sys
import tempfile
import time

import cgaprt
import numpy as np
from cgaprt.apps.reproduce import default_data_dir
from machine import machine


def blender_maps() -> list[str]:
    return sorted(glob.glob(os.path.join(default_data_dir(), "env", "blender", "*.exr")))


def synthetic_map(tmp: str) -> str | np.ndarray:
    d, _ = cgaprt.envmap_texel_directions("latlong", 1024, 512)
    sun = np.array([0.3, 0.4, 0.866])
    img = (1.0 + 0.5 * d[..., 2:3] + 50.0 * np.exp(300.0 * (d @ sun - 1.0))[..., None]) * np.array(
        [1.0, 0.9, 0.8]
    )
    try:
        import OpenEXR
    except ImportError:
        return img.astype(np.float32)
    path = os.path.join(tmp, "synthetic.exr")
    header = {"compression": OpenEXR.DWAB_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, {"RGB": img.astype(np.float32)}) as f:
        f.write(path)
    return path


def median_ms(fn, repeat: int, clock=time.perf_counter) -> float:
    times = []
    for _ in range(repeat):
        t = clock()
        fn()
        times.append((clock() - t) * 1e3)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--bands", type=int, nargs="+", default=[3, 5, 8])
    ap.add_argument("--files", type=int, default=2, help="how many of the Blender maps to time")
    args = ap.parse_args()
    threads = [1, os.cpu_count() or 1]
    threads = sorted(set(threads))
    with tempfile.TemporaryDirectory() as tmp:
        sources = blender_maps()[: args.files] or [synthetic_map(tmp)]
        results = []
        for src in sources:
            name = os.path.basename(src) if isinstance(src, str) else "synthetic-array"
            entry = {"file": name}
            if isinstance(src, str):
                entry["load_ms"] = round(median_ms(lambda: cgaprt.load_envmap(src), args.repeat), 2)
                env = cgaprt.load_envmap(src)
            else:
                env = cgaprt.EnvMap(src, "latlong")
            entry["shape"] = list(env.data.shape)
            entry["dtype"] = str(env.data.dtype)
            proj = {}
            for b in args.bands:
                for t in threads:
                    ms = median_ms(lambda: cgaprt.project_envmap(env, b, threads=t), args.repeat)
                    proj[f"bands{b}_threads{t}"] = round(ms, 2)
                # process CPU time of the single-threaded run: robust when other jobs share the
                # cores
                proj[f"bands{b}_threads1_cpu"] = round(
                    median_ms(
                        lambda: cgaprt.project_envmap(env, b, threads=1),
                        args.repeat,
                        time.process_time,
                    ),
                    2,
                )
                proj[f"bands{b}_subsamples"] = cgaprt._core._auto_subsamples(
                    "latlong", env.data.shape[1], env.data.shape[0], b
                )
            entry["project_ms"] = proj
            results.append(entry)
    print(
        json.dumps(
            {
                "benchmark": "project_envmap_latlong_1024x512",
                "machine": {**machine(), "python": sys.version.split()[0]},
                "note": (
                    "median wall time (…_cpu: process CPU time) in ms; the "
                    "result does not depend on the thread count"
                ),
                "results": results,
            },
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
