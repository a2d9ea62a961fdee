"""Benchmark of probe volumes (cgaprt.prt.probes): probe-bake rays/s on the demo scene, and the
relight (M @ L for every probe, float32, RGB sharing M) in ms per frame for 16^3 and 32^3 probes at
3 bands on ONE core (BLAS and OpenMP threads pinned to 1 before numpy loads), three ways: numpy's
matmul into a preallocated output (what cgaprt.prt.probes.relight does), einsum, and the rotation
included (cgaprt.rotate of the light, then the matmul).

Usage: python bench/bench_probes.py [--json bench/results/probes.json] [--repeat 200]
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

import cgaprt  # noqa: E402
import numpy as np  # noqa: E402
from cgaprt.apps.assets import demo_scene  # noqa: E402
from cgaprt.prt.probes import bake_probes, relight  # noqa: E402


def best_ms(fn, repeat: int) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * float(np.median(times))


def bench_relight(n: int, bands: int, repeat: int) -> dict:
    nn = bands * bands
    rng = np.random.default_rng(0)
    m = rng.standard_normal((n, n, n, nn, nn)).astype(np.float32)
    light = rng.standard_normal((nn, 3))
    out = np.empty((n, n, n, nn, 3), np.float32)
    rotor = cgaprt.Rotor.from_axis_angle((0.3, 1.0, 0.2), 40, degrees=True)
    l32 = light.astype(np.float32)
    return {
        "probes": n**3,
        "bands": bands,
        "matmul_ms": best_ms(lambda: relight(m, light, out=out), repeat),
        "einsum_ms": best_ms(lambda: np.einsum("xyzij,jc->xyzic", m, l32), max(5, repeat // 10)),
        "rotate_and_matmul_ms": best_ms(
            lambda: relight(m, cgaprt.rotate(light, rotor), out=out), repeat
        ),
        "bytes_of_M": int(m.nbytes),
    }


def bench_bake(resolution: int, samples: int, threads: int) -> dict:
    mesh = demo_scene()
    t0 = time.perf_counter()
    grid = bake_probes(
        mesh, resolution=(resolution,) * 3, samples=samples, surface_samples=256, bounces=1,
        albedo=0.8, threads=threads,
    )  # fmt: skip
    seconds = time.perf_counter() - t0
    probe_seconds = grid.info["seconds"] - grid.info["surface_seconds"]
    return {
        "resolution": resolution,
        "samples": samples,
        "threads": threads,
        "probe_rays": grid.info["probe_rays"],
        "probe_seconds": probe_seconds,
        "surface_seconds": grid.info["surface_seconds"],
        "total_seconds": seconds,
        "probe_rays_per_second": grid.info["probe_rays"] / probe_seconds,
        "states": grid.info["states"],
        "vertices": int(len(mesh.vertices)),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default=None)
    ap.add_argument("--repeat", type=int, default=200)
    ap.add_argument("--resolution", type=int, default=12)
    ap.add_argument("--samples", type=int, default=256)
    args = ap.parse_args()
    result = {
        "machine": {"platform": platform.platform(), "cpus": os.cpu_count()},
        "relight": [bench_relight(n, 3, args.repeat) for n in (16, 32)],
        "bake": [bench_bake(args.resolution, args.samples, t) for t in (1, 0)],
    }
    text = json.dumps(result, indent=2)
    print(text)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            fh.write(text + "\n")


if __name__ == "__main__":
    main()
