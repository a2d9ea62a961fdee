"""Benchmark of the bake on a Dask cluster (cgaprt.prt.cluster) against the local bake, and a model
of big bakes.

For each mesh (bunny, dragon) and mode (shadowed; interreflected with 1 bounce, albedo 0.8) the same
bake
runs locally on 1 and 2 threads and on LocalClusters of 1 and 2 worker processes (one task slot and
one
C++ thread each, i.e. one core per worker, standing in for one machine each). Wall times are of
cgaprt.bake as a caller sees them (scatter, tasks, gathering, summing); the clusters are started
(and
warmed up with a tiny bake, so the workers have imported cgaprt) before timing. Every cluster
transfer
is checked bit-identical to the local one.

Also measured on the 2-worker cluster: the per-task overhead, from the unshadowed dragon cut into
256-vertex tasks against the automatic chunking, (wall difference x task slots) / (task difference).

From those figures a model predicts the wall time of a 10M-vertex interreflected bake (4,096
samples,
2 bounces, 3 bands) on 16 and 64 machines of 2 cores each with a 1 Gb/s link to the client (see
model() for every term and assumption).

Usage: python bench/bench_distributed.py [--samples 1024] [--meshes bunny dragon] [--json out.json]
                                         [--markdown out.md]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import cgaprt
import numpy as np
from cgaprt.apps.reproduce import default_data_dir
from cgaprt.prt.cluster import auto_chunk_size
from machine import machine

DATA = Path(default_data_dir()) / "mesh"
MESHES = {"bunny": "glmark2-bunny.obj", "dragon": "dragon_vrip_res2.ply.gz"}
MODES = {"shadowed": {}, "interreflected": {"bounces": 1, "albedo": 0.8}}


def timed_bake(mesh, **kw):
    t0 = time.perf_counter()
    tr = cgaprt.bake(mesh, progress=False, return_info=True, **kw)
    return time.perf_counter() - t0, tr


def row(config, wall, tr):
    i = tr.info
    c = i.get("cluster", {})
    rays = i["occlusion_rays"] + i["intersection_rays"]
    return {
        "config": config,
        "seconds": wall,
        "rays": rays,
        "occlusion_rays": i["occlusion_rays"],
        "intersection_rays": i["intersection_rays"],
        "rays_per_second": rays / wall,
        "task_seconds": c.get("task_seconds"),
        "tasks": c.get("tasks"),
        "chunk_size": c.get("chunk_size"),
        "bytes_scattered_per_worker": c.get("bytes_scattered_per_worker"),
        "bytes_gathered": tr.coeffs.nbytes * (1 + i["bounces"]) if c else None,
    }


def model(
    measured: dict,
    vertices=10_000_000,
    samples=4096,
    bounces=2,
    bands=3,
    cores=2,
    link_bytes_per_second=125e6,
) -> dict:
    """Predicted wall time (s) of a `vertices` interreflected bake on M machines like this one
    (`cores`
    cores, one task slot and one C++ thread per core), as the sum of:
      compute  = V * f * S * (1 / r_occ + bounces / r_int) / (M * E), with f the measured rays per
      vertex
                 per pass per sample (about 1/2: one hemisphere), r_occ and r_int the occlusion and
                 intersection rays/s of this machine (dragon, local bake on all its cores), E the
                 measured
                 efficiency of the cluster path against those threads (dragon interreflected, local
                 with
                 2 threads against a LocalCluster of 2 one-core workers);
      tasks    = passes * ceil(tasks per pass / slots) * o, o the measured per-task overhead;
      network  = the scene (56 bytes per vertex: positions, normals, two triangles of 3 + 1 indices)
      and
                 each bounce's previous pass (V * bands^2 * 4 bytes) broadcast by doubling (log2 M
                 copies
                 in sequence at the link rate), plus every pass's rows gathered over the client's
                 link.
    Assumptions: a 10M-vertex scene traces at the dragon's rate (a deeper BVH is slower), the
    network
    does not overlap with computing, the client's link is the bottleneck, 1 Gb/s."""
    f, r_occ, r_int, E, o = (
        measured[k]
        for k in (
            "rays_per_vertex_pass_sample",
            "occlusion_rays_per_machine_second",
            "intersection_rays_per_machine_second",
            "cluster_efficiency",
            "task_overhead_seconds",
        )
    )
    passes = 1 + bounces
    row_bytes = vertices * bands * bands * 4
    out = {
        "vertices": vertices,
        "samples": samples,
        "bounces": bounces,
        "bands": bands,
        "cores_per_machine": cores,
        "link_bytes_per_second": link_bytes_per_second,
        "inputs": measured,
        "machines": {},
    }
    for machines in (16, 64):
        slots = machines * cores
        compute = vertices * f * samples * (1 / r_occ + bounces / r_int) / (machines * E)
        chunk = auto_chunk_size(vertices, slots)
        tasks = passes * math.ceil(math.ceil(vertices / chunk) / slots) * o
        network = (
            math.ceil(math.log2(machines)) * (56 * vertices + bounces * row_bytes)
            + passes * row_bytes
        ) / link_bytes_per_second
        out["machines"][machines] = {
            "compute_seconds": compute,
            "task_overhead_seconds": tasks,
            "network_seconds": network,
            "total_seconds": compute + tasks + network,
            "chunk_size": chunk,
        }
    out["one_machine_local_seconds"] = vertices * f * samples * (1 / r_occ + bounces / r_int)
    return out


def markdown(results, overhead, predicted) -> str:
    lines = [
        "| mesh | vertices | mode | configuration | wall s | M rays/s | tasks | scattered "
        "MB/worker | vs local 1 thread | vs local 2 threads |",
        "|---|---:|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in results:
        base = {b["config"]: b["seconds"] for b in r["bakes"]}
        for b in r["bakes"]:
            mb = (
                f"{b['bytes_scattered_per_worker'] / 1e6:.1f}"
                if b["bytes_scattered_per_worker"]
                else ""
            )
            lines.append(
                f"| {r['mesh']} | {r['vertices']} | {r['mode']} | {b['config']} | "
                f"{b['seconds']:.2f} | "
                f"{b['rays_per_second'] / 1e6:.2f} | {b['tasks'] or ''} | {mb} | "
                f"{base['local, 1 thread'] / b['seconds']:.2f}x | "
                f"{base['local, 2 threads'] / b['seconds']:.2f}x |"
            )
    lines += [
        "",
        "Scaling efficiency, 1 to 2 workers (T1 / (2 T2)): "
        + ", ".join(f"{r['mesh']} {r['mode']} {r['efficiency_2_workers']:.2f}" for r in results)
        + ".",
        f"Per-task overhead: {overhead['task_overhead_seconds'] * 1e3:.1f} ms per task and slot "
        f"({overhead['tasks_small']} tasks of 256 vertices: {overhead['seconds_small']:.2f} s, "
        f"{overhead['tasks_auto']} automatic: {overhead['seconds_auto']:.2f} s; unshadowed dragon, "
        "2 workers).",
        "",
        "Model (not a measurement) of a 10M-vertex interreflected bake, 4,096 samples, 2 bounces, "
        "3 bands, on "
        "2-core machines like this one with 1 Gb/s to the client (inputs from the dragon rows "
        "above: "
        f"{predicted['inputs']['occlusion_rays_per_machine_second'] / 1e6:.1f} M occlusion and "
        f"{predicted['inputs']['intersection_rays_per_machine_second'] / 1e6:.1f} M intersection "
        "rays/s per machine, "
        f"cluster efficiency {predicted['inputs']['cluster_efficiency']:.2f}; one such machine "
        "alone: "
        f"{predicted['one_machine_local_seconds'] / 3600:.1f} h):",
        "",
        "| machines | compute s | task overhead s | network s | total s |",
        "|---:|---:|---:|---:|---:|",
    ]
    for m, p in predicted["machines"].items():
        lines.append(
            f"| {m} | {p['compute_seconds']:.0f} | {p['task_overhead_seconds']:.1f} | "
            f"{p['network_seconds']:.0f} | {p['total_seconds']:.0f} |"
        )
    return "\n".join(lines) + "\n"


def main(argv=None):
    import distributed

    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--samples", type=int, default=1024)
    ap.add_argument("--meshes", nargs="+", default=list(MESHES), choices=list(MESHES))
    ap.add_argument("--json", type=Path)
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args(argv)

    meshes = {}
    for name in args.meshes:
        path = DATA / MESHES[name]
        if not path.is_file():
            print(f"skipping {name}: {path} not found", file=sys.stderr)
            continue
        meshes[name] = cgaprt.load_mesh(path)
    if not meshes:
        sys.exit("no meshes found (set CGAPRT_DATA)")

    results = {
        (n, m): {"mesh": n, "vertices": mesh.vertex_count, "mode": m, "bakes": []}
        for n, mesh in meshes.items()
        for m in MODES
    }
    local = {}
    for (n, m), r in results.items():
        for threads in (1, 2):
            wall, tr = timed_bake(
                meshes[n], mode=m, samples=args.samples, threads=threads, **MODES[m]
            )
            r["bakes"].append(row(f"local, {threads} thread{'s' if threads > 1 else ''}", wall, tr))
            local[(n, m)] = tr.coeffs
        print(f"local {n} {m}: done", file=sys.stderr)

    overhead = None
    for workers in (1, 2):
        t0 = time.perf_counter()
        with (
            distributed.LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
            ) as lc,
            distributed.Client(lc) as client,
        ):
            startup = time.perf_counter() - t0
            cgaprt.bake(
                np.eye(3), [[0, 1, 2]], samples=16, progress=False, scheduler=client, threads=1
            )
            for (n, m), r in results.items():
                wall, tr = timed_bake(
                    meshes[n], mode=m, samples=args.samples, scheduler=client, threads=1, **MODES[m]
                )
                if not np.array_equal(tr.coeffs, local[(n, m)]):
                    sys.exit(f"{n} {m}: the cluster's transfer differs from the local bake")
                r["bakes"].append(
                    {
                        **row(
                            f"LocalCluster, {workers} worker{'s' if workers > 1 else ''}", wall, tr
                        ),
                        "cluster_startup_seconds": startup,
                    }
                )
                print(f"{workers} workers {n} {m}: done", file=sys.stderr)
            if workers == 2 and "dragon" in meshes:
                walls = {}
                for label, chunk in (("small", 256), ("auto", None)):
                    wall, tr = timed_bake(
                        meshes["dragon"],
                        mode="unshadowed",
                        samples=args.samples,
                        scheduler=client,
                        threads=1,
                        chunk_size=chunk,
                    )
                    walls[label] = (wall, tr.info["cluster"]["tasks"])
                overhead = {
                    "seconds_small": walls["small"][0],
                    "tasks_small": walls["small"][1],
                    "seconds_auto": walls["auto"][0],
                    "tasks_auto": walls["auto"][1],
                    "task_overhead_seconds": (walls["small"][0] - walls["auto"][0])
                    * 2
                    / (walls["small"][1] - walls["auto"][1]),
                }

    for r in results.values():
        t = {b["config"]: b for b in r["bakes"]}
        r["efficiency_2_workers"] = t["LocalCluster, 1 worker"]["seconds"] / (
            2 * t["LocalCluster, 2 workers"]["seconds"]
        )
    predicted = None
    if overhead is not None:

        def bake_of(mode, config):
            return {b["config"]: b for b in results[("dragon", mode)]["bakes"]}[config]

        sh, ir = (
            bake_of("shadowed", "local, 2 threads"),
            bake_of("interreflected", "local, 2 threads"),
        )
        r_occ = sh["occlusion_rays"] / sh["seconds"]
        r_int = ir["intersection_rays"] / (ir["seconds"] - ir["occlusion_rays"] / r_occ)
        efficiency = ir["seconds"] / bake_of("interreflected", "LocalCluster, 2 workers")["seconds"]
        measured = {
            "rays_per_vertex_pass_sample": sh["rays"]
            / (meshes["dragon"].vertex_count * args.samples),
            "occlusion_rays_per_machine_second": r_occ,
            "intersection_rays_per_machine_second": r_int,
            "cluster_efficiency": min(1.0, efficiency),
            "task_overhead_seconds": max(0.0, overhead["task_overhead_seconds"]),
        }
        predicted = model(measured)

    out = {
        "benchmark": "bench_distributed",
        "cgaprt_version": cgaprt.__version__,
        "distributed_version": distributed.__version__,
        "samples": args.samples,
        "machine": machine(),
        "results": list(results.values()),
        "task_overhead": overhead,
        "model": predicted,
    }
    text = json.dumps(out, indent=2)
    print(text)
    if args.json:
        args.json.write_text(text + "\n")
    if predicted is not None:
        md = markdown(list(results.values()), overhead, predicted)
        if args.markdown:
            args.markdown.write_text(md)
        print(md, file=sys.stderr)


if __name__ == "__main__":
    main()
