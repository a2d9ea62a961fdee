"""Benchmark of the PRT bake: bake time and rays/s, side by side with bare ray casting of the same
rays.

For each mesh the shadowed bake (1024 samples by default) runs on 1 and on all threads; then exactly
the rays it cast (origin p + ray_offset * E, E the prepared mesh's offset_normals, the stratified
directions with N . w > 0; the mesh as given, without the bake's seam weld) are cast again
through (a) the PyPI ``embreex`` binding (Embree 4, ``run(query="OCCLUDED")``, single-threaded) and
(b) cgaprt's bare RayScene (Embree 3, 1 thread), timing only the ray calls. Unshadowed and
interreflected (1 bounce) bake times are reported too.

Usage: python bench/bench_bake.py [--samples 1024] [--meshes bunny dragon] [--json out.json]
                                  [--markdown out.md] [--repeat 1]
Prints JSON on stdout and a markdown table on stderr (or into --markdown).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import cgaprt
import numpy as np
from cgaprt import _core
from cgaprt.apps.reproduce import default_data_dir
from machine import machine

DATA = Path(default_data_dir()) / "mesh"
MESHES = {"bunny": "glmark2-bunny.obj", "dragon": "dragon_vrip_res2.ply.gz"}


def bake_run(mesh, mode, samples, threads, repeat, **kw):
    best = None
    for _ in range(repeat):
        tr = cgaprt.bake(
            mesh,
            mode=mode,
            samples=samples,
            threads=threads,
            progress=False,
            return_info=True,
            **kw,
        )
        if best is None or tr.info["seconds"] < best.info["seconds"]:
            best = tr
    i = best.info
    trace = i["seconds"] - i["scene_build_seconds"]
    rays = i["occlusion_rays"] + i["intersection_rays"]
    return {
        "mode": mode,
        "threads": i["threads"],
        "samples": samples,
        "seconds": i["seconds"],
        "scene_build_seconds": i["scene_build_seconds"],
        "rays": rays,
        "rays_per_second": rays / trace if rays else None,
        "ray_offset": i["ray_offset"],
    }, best


def same_rays(mesh, samples, seed, offset, chunk_rays=1 << 20):
    """Yields (origins, directions) float32 chunks: the shadowed bake's rays, vertex by vertex."""
    pm = _core.prepare_mesh(mesh.vertices, mesh.faces, mesh.normals)
    normals, offsets = np.asarray(pm.normals), np.asarray(pm.offset_normals)
    dirs = cgaprt.sphere_samples(samples, "montecarlo", seed)[0].astype(np.float32)
    off = np.float32(offset)
    per_vertex = max(1, chunk_rays // max(1, samples // 2))
    for b in range(0, mesh.vertex_count, per_vertex):
        n = normals[b : b + per_vertex]
        p = mesh.vertices[b : b + per_vertex]
        keep = (n @ dirs.T) > 0  # (v, S); zero normals keep nothing, as in the bake
        counts = keep.sum(axis=1)
        org = np.repeat(p + off * offsets[b : b + per_vertex], counts, axis=0)
        d = np.broadcast_to(dirs, (len(n),) + dirs.shape)[keep]
        yield np.ascontiguousarray(org, dtype=np.float32), np.ascontiguousarray(d, dtype=np.float32)


def bare_rays(mesh, samples, seed, offset):
    from embreex import rtcore_scene
    from embreex.mesh_construction import TriangleMesh

    pm = _core.prepare_mesh(mesh.vertices, mesh.faces, mesh.normals)
    tris = np.asarray(pm.triangles)
    ex = rtcore_scene.EmbreeScene()
    TriangleMesh(ex, np.ascontiguousarray(mesh.vertices[tris], dtype=np.float32))
    ours = _core.RayScene(pm)
    t_ex = t_ours = 0.0
    rays = blocked_ex = blocked_ours = 0
    for org, d in same_rays(mesh, samples, seed, offset):
        t0 = time.perf_counter()
        hit = ex.run(org, d, query="OCCLUDED")
        t1 = time.perf_counter()
        occ = ours.occluded(org, d, threads=1, query="stream")
        t2 = time.perf_counter()
        t_ex += t1 - t0
        t_ours += t2 - t1
        rays += len(org)
        blocked_ex += int(np.count_nonzero(hit != -1))
        blocked_ours += int(np.count_nonzero(occ))
    return {
        "rays": rays,
        "embreex": {
            "seconds": t_ex,
            "rays_per_second": rays / t_ex,
            "threads": 1,
            "blocked": blocked_ex,
        },
        "cgaprt_rayscene": {
            "seconds": t_ours,
            "rays_per_second": rays / t_ours,
            "threads": 1,
            "blocked": blocked_ours,
        },
    }


def markdown(results):
    lines = [
        "| mesh | vertices | mode | threads | bake s | rays | M rays/s | vs embreex (1 thread) |",
        "|---|---:|---|---:|---:|---:|---:|---:|",
    ]
    for r in results:
        ex = r["bare"]["embreex"]["rays_per_second"]
        for b in r["bakes"]:
            rate = b["rays_per_second"]
            ratio = f"{rate / ex:.2f}x" if rate and b["mode"] == "shadowed" else ""
            lines.append(
                f"| {r['mesh']} | {r['vertices']} | {b['mode']} | {b['threads']} | "
                f"{b['seconds']:.2f} | "
                f"{b['rays']:,} | {'' if not rate else f'{rate / 1e6:.2f}'} | {ratio} |"
            )
        lines.append(
            f"| {r['mesh']} | {r['vertices']} | bare embreex (Embree 4) | 1 | "
            f"{r['bare']['embreex']['seconds']:.2f} | {r['bare']['rays']:,} | {ex / 1e6:.2f} | "
            "1.00x |"
        )
        ours = r["bare"]["cgaprt_rayscene"]
        lines.append(
            f"| {r['mesh']} | {r['vertices']} | bare cgaprt RayScene (Embree 3, stream) | 1 | "
            f"{ours['seconds']:.2f} | {r['bare']['rays']:,} | {ours['rays_per_second'] / 1e6:.2f} "
            "| "
            f"{ours['rays_per_second'] / ex:.2f}x |"
        )
    for r in results:
        q = r.get("ray_query_rays_per_second_1thread")
        if q:
            lines.append("")
            lines.append(
                f"Shadowed bake of {r['mesh']}, 1 thread, M rays/s by Embree submission: "
                + ", ".join(f"{k} {v / 1e6:.2f}" for k, v in q.items())
            )
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--samples", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--meshes", nargs="+", default=list(MESHES), choices=list(MESHES))
    ap.add_argument("--repeat", type=int, default=1, help="bake repetitions (best time kept)")
    ap.add_argument(
        "--queries",
        action="store_true",
        help="also time the shadowed bake (1 thread) with every Embree submission style",
    )
    ap.add_argument("--json", type=Path)
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args(argv)

    results = []
    for name in args.meshes:
        path = DATA / MESHES[name]
        if not path.is_file():
            print(f"skipping {name}: {path} not found", file=sys.stderr)
            continue
        t0 = time.perf_counter()
        mesh = cgaprt.load_mesh(path)
        load_s = time.perf_counter() - t0
        bakes = []
        for threads in (1, 0):
            info, tr = bake_run(
                mesh, "shadowed", args.samples, threads, args.repeat, seed=args.seed
            )
            bakes.append(info)
        offset = bakes[0]["ray_offset"]
        bakes.append(bake_run(mesh, "unshadowed", args.samples, 0, args.repeat, seed=args.seed)[0])
        bakes.append(
            bake_run(
                mesh, "interreflected", args.samples, 0, 1, seed=args.seed, bounces=1, albedo=0.8
            )[0]
        )
        bare = bare_rays(mesh, args.samples, args.seed, offset)
        queries = {}
        if args.queries:
            for q in ("single", "packet4", "packet8", "packet16", "stream"):
                queries[q] = bake_run(
                    mesh, "shadowed", args.samples, 1, args.repeat, seed=args.seed, ray_query=q
                )[0]["rays_per_second"]
        shadowed_1 = bakes[0]
        results.append(
            {
                "mesh": name,
                "file": f"<data>/{path.parent.name}/{path.name}",
                "vertices": mesh.vertex_count,
                "faces": int(mesh.faces.shape[0]),
                "load_seconds": load_s,
                "bakes": bakes,
                "bare": bare,
                "ray_query_rays_per_second_1thread": queries,
                # the bake selects N . w > 0 in C++ float math, numpy may round a borderline sample
                # differently
                "ray_count_difference": bare["rays"] - shadowed_1["rays"],
                "shadowed_1thread_vs_embreex": shadowed_1["rays_per_second"]
                / bare["embreex"]["rays_per_second"],
                "shadowed_allthreads_vs_embreex": bakes[1]["rays_per_second"]
                / bare["embreex"]["rays_per_second"],
            }
        )
        print(f"{name}: done", file=sys.stderr)

    out = {
        "benchmark": "bench_bake",
        "cgaprt_version": cgaprt.__version__,
        "samples": args.samples,
        "machine": machine(),
        "results": results,
    }
    text = json.dumps(out, indent=2)
    print(text)
    if args.json:
        args.json.write_text(text + "\n")
    md = markdown(results)
    if args.markdown:
        args.markdown.write_text(md)
    print(md, file=sys.stderr)


if __name__ == "__main__":
    main()
