"""Benchmark of probe volumes (cgaprt.prt.probes): probe-bake rays/s on the demo scene (in this
process with 1 and all threads, and on a LocalCluster of 2 worker processes of 1 task slot and 1
thread each, started before the clock; the cluster grid checked bit-identical to the local one),
and the relight (M @ L for every probe, float32, RGB sharing M) in ms per frame for 16^3 and 32^3
probes at 3 bands: on ONE core (BLAS and OpenMP threads pinned to 1 before numpy loads) by the
generated C++ kernel (cgaprt.prt.probes.relight, threads=1, into a preallocated output), with the
rotation included (cgaprt.rotate of the light, then the kernel), by numpy's matmul into a
preallocated output and by einsum; and as the generated GLSL pass on this machine's OpenGL
(cgaprt.render.probe_relight_gl; Mesa llvmpipe, its own threads, LP_NUM_THREADS recorded): one
draw of the relit texture waited for with ctx.finish(), M uploaded before the clock. The load
average before and after the run is recorded (the machine may be shared).

Usage: python bench/bench_probes.py [--json bench/results/probes.json] [--repeat 200] [--no-bake]
(--no-bake: the relight rows only, the bake rows copied from the --json file's last run)
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import cgaprt  # noqa: E402
import numpy as np  # noqa: E402
from cgaprt.apps.assets import demo_scene  # noqa: E402
from cgaprt.prt.probes import bake_probes, relight  # noqa: E402
from cgaprt.render.probe_relight_gl import ProbeRelightPass  # noqa: E402
from cgaprt.render.renderer import gl_context  # noqa: E402
from machine import machine  # noqa: E402

REPEATS = 3  # bakes per configuration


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
    flat, flat_out = m.reshape(-1, nn), out.reshape(-1, 3)
    return {
        "probes": n**3,
        "bands": bands,
        "cpp_ms": best_ms(lambda: relight(m, light, out=out, threads=1), repeat),
        "rotate_and_cpp_ms": best_ms(
            lambda: relight(m, cgaprt.rotate(light, rotor), out=out, threads=1), repeat
        ),
        "matmul_ms": best_ms(lambda: np.matmul(flat, l32, out=flat_out), repeat),
        "einsum_ms": best_ms(lambda: np.einsum("xyzij,jc->xyzic", m, l32), max(5, repeat // 10)),
        "rotate_and_matmul_ms": best_ms(
            lambda: np.matmul(flat, cgaprt.rotate(light, rotor).astype(np.float32), out=flat_out),
            repeat,
        ),
        "gl_llvmpipe_ms": bench_gl(m, l32, max(5, repeat // 10)),
        "bytes_of_M": int(m.nbytes),
    }


def bench_gl(m: np.ndarray, light: np.ndarray, repeat: int) -> float:
    """ms per draw of the GLSL relight pass, finished (M uploaded once, before the clock)."""
    ctx = gl_context()
    gl = ProbeRelightPass(ctx, m)

    def frame():
        gl.run(light)
        ctx.finish()

    try:
        return best_ms(frame, repeat)
    finally:
        gl.release()


def bench_bake(resolution: int, samples: int, threads: int, client=None) -> tuple[dict, object]:
    """The fastest of REPEATS bakes (by probe seconds; the machine may be shared)."""
    mesh = demo_scene()
    runs = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        grid = bake_probes(
            mesh, resolution=(resolution,) * 3, samples=samples, surface_samples=256,
            bounces=1, albedo=0.8, threads=threads, scheduler=client,
        )  # fmt: skip
        seconds = time.perf_counter() - t0
        runs.append((grid.info["seconds"] - grid.info["surface_seconds"], seconds, grid))
    probe_seconds, seconds, grid = min(runs, key=lambda r: r[0])
    where = {"where": "this process"}
    if client is not None:
        c = grid.info["cluster"]
        where = {"where": "LocalCluster", "workers": c["workers"], "tasks": c["tasks"]}
        where["task_seconds"] = c["task_seconds"]
        where["chunk_size"] = c["chunk_size"]
    return {
        **where,
        "resolution": resolution,
        "samples": samples,
        "threads": threads,
        "probe_rays": grid.info["probe_rays"],
        "probe_seconds": probe_seconds,
        "probe_seconds_of_each_run": [r[0] for r in runs],
        "surface_seconds": grid.info["surface_seconds"],
        "total_seconds": seconds,
        "probe_rays_per_second": grid.info["probe_rays"] / probe_seconds,
        "states": grid.info["states"],
        "vertices": int(len(mesh.vertices)),
    }, grid


def bench_bakes(resolution: int, samples: int) -> list[dict]:
    """The local bakes (1 thread, all threads), then the same bake on 2 local worker processes,
    started as Dask starts them (MALLOC_TRIM_THRESHOLD_=65536) and without that variable."""
    import dask
    import distributed

    rows, grids = zip(*(bench_bake(resolution, samples, t) for t in (1, 0)))
    rows = list(rows)
    for trim in ("dask default", None):
        key = "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_"
        with (
            dask.config.set({key: dask.config.get(key) if trim else None}),
            distributed.LocalCluster(
                n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
            ) as lc,
            distributed.Client(lc) as client,
        ):
            row, grid = bench_bake(resolution, samples, 1, client)
        row["worker_MALLOC_TRIM_THRESHOLD_"] = dask.config.get(key) if trim else None
        row["bit_identical_to_local"] = all(
            np.array_equal(getattr(grid, k), getattr(grids[0], k))
            for k in ("transfer", "backface", "state", "offset", "depth")
        )
        rows.append(row)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default=None)
    ap.add_argument("--repeat", type=int, default=200)
    ap.add_argument("--resolution", type=int, default=12)
    ap.add_argument("--samples", type=int, default=256)
    ap.add_argument(
        "--no-bake", action="store_true", help="relight rows only (bake rows: --json's)"
    )
    args = ap.parse_args()
    if args.no_bake and not (args.json and os.path.exists(args.json)):
        ap.error("--no-bake: give --json FILE of an earlier run (its bake rows are kept)")
    load_before = os.getloadavg()
    result = {
        "machine": {
            **machine(),
            "gl_renderer": gl_context().info["GL_RENDERER"],
            "LP_NUM_THREADS": os.environ.get("LP_NUM_THREADS"),
        },
        "relight": [bench_relight(n, 3, args.repeat) for n in (16, 32)],
    }
    if args.no_bake:
        with open(args.json, encoding="utf-8") as fh:
            earlier = json.load(fh)
        result["bake"] = earlier["bake"]
        result["machine"]["bake_rows_load_average_1_5_15"] = earlier["machine"].get(
            "bake_rows_load_average_1_5_15", earlier["machine"]["load_average_1_5_15"]
        )
    else:
        result["bake"] = bench_bakes(args.resolution, args.samples)
    result["machine"]["load_average_1_5_15"] = {"before": load_before, "after": os.getloadavg()}
    text = json.dumps(result, indent=2)
    print(text)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            fh.write(text + "\n")


if __name__ == "__main__":
    main()
