"""The white furnace on real meshes: uniform unit light (L_0 = sqrt(4 pi)), interreflected transfer
(3 bands, 1,024 samples, 8 bounces); with albedo 1 every vertex should shade to 1, with albedo rho
the
bake's mean over some vertices should match the path tracer's (tests/support/path_tracer.py) at
those
vertices.

For each mesh: shading statistics over the vertices faces use (mean, minimum, 0.1st and 1st
percentiles, counts below 0.95 and 0.9), for the repaired bake (the default) and with repair=False,
the direct (shadowed) term's minimum, the bake's mesh checks, and for albedo rho the bake's and the
path tracer's mean over `--pt-vertices` random vertices with the path tracer's standard error.

Usage: python bench/bench_furnace.py [--meshes spot bunny] [--albedo 0.5] [--json out.json]
Prints JSON on stdout (or into --json). Meshes are read from the data folder (see bench_bake.py).
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import cgaprt
import numpy as np
from cgaprt import _core
from cgaprt.apps.reproduce import default_data_dir
from cgaprt.io.mesh_checks import surface_checks

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "support"))
from path_tracer import trace  # noqa: E402

DATA = Path(default_data_dir()) / "mesh"
MESHES = {"spot": "spot.obj", "bunny": "glmark2-bunny.obj"}
FURNACE = np.zeros((9, 3))
FURNACE[0] = np.sqrt(4 * np.pi)  # L = 1 in every direction
BAKE = dict(mode="interreflected", bands=3, samples=1024, bounces=8, progress=False)


def stats(shaded: np.ndarray) -> dict:
    return {
        "mean": float(shaded.mean()),
        "min": float(shaded.min()),
        "p0.1": float(np.percentile(shaded, 0.1)),
        "p1": float(np.percentile(shaded, 1)),
        "below_0.95": int((shaded < 0.95).sum()),
        "below_0.9": int((shaded < 0.9).sum()),
    }


def furnace(mesh, albedo: float, pt_vertices: int, pt_paths: int) -> dict:
    used = np.zeros(mesh.vertex_count, bool)
    used[mesh.faces.ravel()] = True
    out = {"vertices": mesh.vertex_count, "face_used_vertices": int(used.sum())}
    t0 = time.perf_counter()
    tr = cgaprt.bake(mesh, albedo=1.0, return_info=True, **BAKE)
    out["bake_seconds"] = time.perf_counter() - t0
    out["mesh_checks"] = {
        k: tr.info[k] for k in ("normals", "degenerate_faces", "vertices_without_normal")
    }
    out["mesh_checks"].update(tr.info["mesh_checks"])
    out["albedo_1"] = stats(cgaprt.shade(tr.coeffs, FURNACE)[used, 0])
    raw = cgaprt.bake(mesh, albedo=1.0, repair=False, **BAKE)
    out["albedo_1_no_repair"] = stats(cgaprt.shade(raw, FURNACE)[used, 0])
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--meshes", nargs="+", default=list(MESHES), choices=list(MESHES))
    ap.add_argument("--albedo", type=float, default=0.5)
    ap.add_argument("--pt-vertices", type=int, default=256)
    ap.add_argument("--pt-paths", type=int, default=4096)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    results = {
        "cgaprt_version": cgaprt.__version__,
        "machine": platform.machine(),
        "bake": BAKE,
        "meshes": {},
    }
    for name in args.meshes:
        path = DATA / MESHES[name]
        if not path.is_file():
            print(f"bench_furnace: {path} not found, skipping {name}", file=sys.stderr)
            continue
        results["meshes"][name] = furnace(
            cgaprt.load_mesh(path, up="y"), args.albedo, args.pt_vertices, args.pt_paths
        )
    text = json.dumps(results, indent=2)
    if args.json:
        args.json.write_text(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
