"""The white furnace on real meshes: uniform unit light (L_0 = sqrt(4 pi)), interreflected transfer
(3 bands, 1,024 samples, 8 bounces); with albedo 1 every vertex should shade to 1, with albedo rho
the
bake's mean over some vertices should match the path tracer's (tests/support/path_tracer.py) at
those
vertices.

For each mesh: shading statistics over the vertices faces use (mean, minimum, 0.1st and 1st
percentiles, counts below 0.95 and 0.9, vertices with an all-zero transfer), for the repaired bake
(the default) and with repair=False, the direct (shadowed) term's minimum, the bake's mesh checks,
and for albedo rho the bake's and the path tracer's mean over `--pt-vertices` random vertices with
the path tracer's standard error. The same bake's running sums after each of `--bounces` (16 and
512 by default) give those bounce counts' statistics: deep creases need 16, the dragon's two nearly
closed pockets (about 0.1% of directions leave them) hundreds; later bounces gather from the first's
kept hits, so they cost little. Meshes above `--full-limit` vertices (the full-resolution dragon)
get these statistics only, with `--full-samples` samples.

Usage: python bench/bench_furnace.py [--meshes spot bunny dragon_res4 ...] [--albedo 0.5]
       [--bounces 16 512] [--full-samples 256]
       [--json out.json [--update]] [--markdown out.md]
Prints JSON on stdout (or into --json; --update keeps that file's other meshes). --markdown writes
the table docs/benchmarks.md shows (bench/tables.py block "furnace"). Meshes are read from the data
folder (see bench_bake.py); a missing one is skipped.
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
from cgaprt.io.mesh_checks import prepare, surface_checks
from machine import machine

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "support"))
from path_tracer import trace  # noqa: E402

DATA = Path(default_data_dir()) / "mesh"
MESHES = {
    "spot": "spot.obj",
    "bunny": "glmark2-bunny.obj",
    "dragon_res4": "dragon_vrip_res4.ply.gz",
    "dragon_res2": "dragon_vrip_res2.ply.gz",
    "dragon": "dragon_vrip.ply.gz",
}
FURNACE = np.zeros((9, 3))
FURNACE[0] = np.sqrt(4 * np.pi)  # L = 1 in every direction
BAKE = dict(mode="interreflected", bands=3, samples=1024, bounces=8, progress=False)


def stats(shaded: np.ndarray, coeffs: np.ndarray) -> dict:
    return {
        "zero_transfer": int(np.all(coeffs == 0, axis=1).sum()),
        "mean": float(shaded.mean()),
        "min": float(shaded.min()),
        "p0.1": float(np.percentile(shaded, 0.1)),
        "p1": float(np.percentile(shaded, 1)),
        "below_0.95": int((shaded < 0.95).sum()),
        "below_0.9": int((shaded < 0.9).sum()),
    }


def bounce_series(mesh, samples: int, counts: list[int]) -> dict:
    """{count: (seconds, transfer after `count` bounces)} from one albedo-1 bake: its passes run
    one by one (cgaprt.cluster's BakeContext) and summed in float32 in bake_transfer's order."""
    _, pm = prepare(mesh.vertices, mesh.faces, mesh.normals)
    ctx = _core.BakeContext(
        pm, bands=BAKE["bands"], cs_phase=False, mode="interreflected", samples=samples, seed=0,
        bounces=max(counts), albedo=1.0, ray_offset=-1.0, threads=0, ray_query="stream",
    )  # fmt: skip
    t0 = time.perf_counter()
    prev, _ = ctx.direct(0, ctx.vertex_count)
    total, out = prev.copy(), {}
    for b in range(1, max(counts) + 1):
        prev, _ = ctx.bounce(0, ctx.vertex_count, prev)
        total += prev
        if b in counts:
            out[b] = (time.perf_counter() - t0, total.copy())
    return out


def furnace(
    mesh, albedo: float, pt_vertices: int, pt_paths: int, bounces: list[int], full: bool, samples
) -> dict:
    used = np.zeros(mesh.vertex_count, bool)
    used[mesh.faces.ravel()] = True
    out = {"vertices": mesh.vertex_count, "face_used_vertices": int(used.sum())}
    bake = {**BAKE, "samples": samples}
    t0 = time.perf_counter()
    tr = cgaprt.bake(mesh, albedo=1.0, return_info=True, **bake)
    out["bake_seconds"] = time.perf_counter() - t0
    out["samples"] = samples
    out["mesh_checks"] = {
        k: tr.info[k] for k in ("normals", "degenerate_faces", "vertices_without_normal")
    }
    out["mesh_checks"].update(tr.info["mesh_checks"])
    out["rays"] = tr.info["occlusion_rays"] + tr.info["intersection_rays"]
    out["albedo_1"] = stats(cgaprt.shade(tr.coeffs, FURNACE)[used, 0], tr.coeffs[used])
    series = bounce_series(mesh, samples, sorted({BAKE["bounces"], *bounces}))
    # the series' 8-bounce sum is the bake's, bit for bit (same passes, same float32 order)
    out["series_equals_bake"] = bool(np.array_equal(series[BAKE["bounces"]][1], tr.coeffs))
    for b in bounces:
        seconds, t = series[b]
        out[f"albedo_1_{b}_bounces"] = {
            **stats(cgaprt.shade(t, FURNACE)[used, 0], t[used]),
            "seconds": seconds,
        }
    if not full:
        return out
    raw = cgaprt.bake(mesh, albedo=1.0, repair=False, **BAKE)
    out["albedo_1_no_repair"] = stats(cgaprt.shade(raw, FURNACE)[used, 0], raw[used])
    direct = cgaprt.bake(mesh, mode="shadowed", samples=1024, progress=False)
    out["direct_min"] = float(cgaprt.shade(direct, FURNACE)[used, 0].min())

    # albedo rho: the bake's mean against the path tracer's at random face-used vertices
    picked = np.random.default_rng(0).choice(
        np.flatnonzero(used), size=min(pt_vertices, int(used.sum())), replace=False
    )
    rho = cgaprt.bake(mesh, albedo=albedo, **BAKE)
    checks = surface_checks(mesh.vertices, mesh.faces)
    pm = _core.prepare_mesh(
        mesh.vertices, checks.faces, mesh.normals, weld=checks.weld, two_sided=checks.two_sided
    )
    normals = np.asarray(pm.normals, dtype=np.float64)
    offset = 1e-4 * pm.bbox_diagonal
    ref, stderr, back_hits = trace(
        mesh.vertices,
        checks.faces,
        normals,
        mesh.vertices[picked],
        normals[picked],
        lambda w: np.ones(len(w)),
        albedo,
        bounces=8,
        paths=pt_paths,
        offset=offset,
    )
    pt = ref.sum(axis=1)
    out[f"albedo_{albedo:g}"] = {
        "vertices": len(picked),
        "paths_per_vertex": pt_paths,
        "bake_mean": float(cgaprt.shade(rho[picked], FURNACE)[:, 0].mean()),
        "path_tracer_mean": float(pt.mean()),
        "path_tracer_stderr_of_mean": float(np.sqrt(np.sum(stderr[:, -1] ** 2)) / len(picked)),
        "path_tracer_back_hits": back_hits,
    }
    return out


def markdown(results: dict) -> str:
    """The table of docs/benchmarks.md (block "furnace"): one row per mesh and bake."""
    rows = [
        "| mesh | vertices (face-used) | bake | mean | min | 0.1st pct | 1st pct | below 0.95 | "
        "below 0.9 | zero transfer |",
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, r in results["meshes"].items():
        counts = sorted(int(k.split("_")[2]) for k in r if k.endswith("_bounces"))
        bakes = [("albedo_1", "8 bounces")]
        bakes += [(f"albedo_1_{b}_bounces", f"{b} bounces") for b in counts]
        bakes += [("albedo_1_no_repair", "8 bounces, repair=False")]
        samples = r.get("samples", BAKE["samples"])
        note = "" if samples == BAKE["samples"] else f", {samples} samples"
        for key, label in bakes:
            if key not in r:
                continue
            s = r[key]
            rows.append(
                f"| {name} | {r['vertices']:,} ({r['face_used_vertices']:,}) | {label}{note} | "
                f"{s['mean']:.4f} | {s['min']:.3f} | {s['p0.1']:.3f} | {s['p1']:.3f} | "
                f"{s['below_0.95']:,} | {s['below_0.9']:,} | {s.get('zero_transfer', '–')} |"
            )
    return "\n".join(rows) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--meshes", nargs="+", default=list(MESHES), choices=list(MESHES))
    ap.add_argument("--albedo", type=float, default=0.5)
    ap.add_argument("--pt-vertices", type=int, default=256)
    ap.add_argument("--pt-paths", type=int, default=4096)
    ap.add_argument("--bounces", type=int, nargs="+", default=[16, 512])
    ap.add_argument("--full-limit", type=int, default=200_000)
    ap.add_argument("--full-samples", type=int, default=BAKE["samples"])
    ap.add_argument("--json", type=Path)
    ap.add_argument("--update", action="store_true", help="keep --json's other meshes")
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args(argv)
    results = {
        "cgaprt_version": cgaprt.__version__,
        "machine": machine(),
        "bake": BAKE,
        "meshes": {},
    }
    if args.update and args.json and args.json.is_file():
        results["meshes"] = json.loads(args.json.read_text())["meshes"]
    order = list(MESHES)

    def write(final: bool) -> None:  # after every mesh, so that a long run keeps what it measured
        results["meshes"] = dict(
            sorted(results["meshes"].items(), key=lambda kv: order.index(kv[0]))
        )
        text = json.dumps(results, indent=2)
        if args.json:
            args.json.write_text(text + "\n")
        elif final:
            print(text)
        if args.markdown:
            args.markdown.write_text(markdown(results))

    for name in args.meshes:
        path = DATA / MESHES[name]
        if not path.is_file():
            print(f"bench_furnace: {path} not found, skipping {name}", file=sys.stderr)
            continue
        mesh = cgaprt.load_mesh(path, up="y")
        full = mesh.vertex_count <= args.full_limit
        results["meshes"][name] = furnace(
            mesh,
            args.albedo,
            args.pt_vertices,
            args.pt_paths,
            bounces=args.bounces,
            full=full,
            samples=BAKE["samples"] if full else args.full_samples,
        )
        write(final=False)
    write(final=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
