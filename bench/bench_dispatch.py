#!/usr/bin/env python3
"""The dispatched build beside the -march=native build: rotation, SH evaluation and bake, side by
side.

    python bench/bench_dispatch.py [--native-tree build/bench-native] [--dispatch-tree
    build/bench-avx2]
                                   [--native-site build/bench-native-site] [--rounds 5] [-o
                                   out.json]

Measures, per row, native minimum, dispatched minimum and the ratio dispatched / native (above 1:
the dispatched build is slower):
- rotation: every row of ``bench_rotate --quick`` (ns per rotation);
- evaluation: every row of ``bench_sh_eval`` (ns per direction; batched and one call per direction);
- bake: cgaprt.bake of cgaprt.apps.assets.demo_scene(), bands 3, shadowed and interreflected (1
bounce),
  on 2 threads and on 1 (info["seconds"], the C++ bake including the Embree scene build), best of
  --bake-repeat per process.
The C++ rows come from two CMake trees configured with -DCGAPRT_NATIVE=ON (-march=native, FP
contraction) and -DCGAPRT_ISA_LEVELS=avx2 (the level the dispatcher picks on an AVX2 CPU without
AVX-512); the bake runs in subprocesses, one importing the native build from --native-site
(PYTHONPATH, cgaprt.ISA_LEVEL "native"), one the installed dispatched package. The machine is
shared, so each round runs every measurement for both builds back to back, alternating which goes
first, and each row keeps the minimum over the rounds. JSON on stdout (or -o); a summary on stderr.
"""

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

from machine import host

ROOT = Path(__file__).resolve().parent.parent
BUILDS = ("native", "dispatched")

BAKE_CHILD = r"""
import json, sys
import cgaprt
from cgaprt.apps import assets
cfg = json.loads(sys.argv[1])
m = assets.demo_scene()
out = {"isa_level": cgaprt.ISA_LEVEL, "rows": {}}
for mode, samples, threads in cfg["bakes"]:
    best = float("inf")
    for _ in range(cfg["repeat"]):
        t = cgaprt.bake(m.vertices, m.faces, m.normals, bands=3, mode=mode, samples=samples,
                        bounces=1, threads=threads, progress=False, return_info=True)
        best = min(best, t.info["seconds"])
    out["rows"][f"bake {mode} samples={samples} threads={threads}"] = best
print(json.dumps(out))
"""


def run_json(cmd, env=None):
    return json.loads(
        subprocess.run(cmd, check=True, capture_output=True, text=True, env=env).stdout
    )


def rotate_rows(tree):
    d = run_json([str(Path(tree) / "bench" / "bench_rotate"), "--quick"])
    rows = {}
    for r in d["results"]:
        key = f"rotate {r['method']} {r['type']} bands={r['bands']} ch={r['channels']}"
        rows[key] = min(
            rows.get(key, float("inf")), r["ns_per_rotation"]
        )  # rows may repeat across passes
    return rows


def sh_eval_rows(tree):
    d = run_json([str(Path(tree) / "bench" / "bench_sh_eval")])
    return {
        f"sh_eval {k[:-3]} bands={r['bands']}": v
        for r in d["results"]
        for k, v in r.items()
        if k.endswith("_ns")
    }


def bake_rows(build, site, cfg):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    env.pop("CGAPRT_ISA", None)
    if build == "native":
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(site), env.get("PYTHONPATH")]))
    d = run_json([sys.executable, "-c", BAKE_CHILD, json.dumps(cfg)], env=env)
    if (d["isa_level"] == "native") != (build == "native"):
        sys.exit(f"bench_dispatch: the {build} bake imported cgaprt level {d['isa_level']!r}")
    return d["rows"], d["isa_level"]


def main(argv=None):
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--native-tree", type=Path, default=ROOT / "build/bench-native")
    ap.add_argument("--dispatch-tree", type=Path, default=ROOT / "build/bench-avx2")
    ap.add_argument("--native-site", type=Path, default=ROOT / "build/bench-native-site")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--samples-shadowed", type=int, default=4096)
    ap.add_argument("--samples-interreflected", type=int, default=1024)
    ap.add_argument(
        "--bake-repeat", type=int, default=2, help="bakes per row per process (best kept)"
    )
    ap.add_argument(
        "--kinds",
        nargs="+",
        default=["rotate", "sh_eval", "bake"],
        choices=["rotate", "sh_eval", "bake"],
    )
    ap.add_argument("--threshold", type=float, default=1.10)
    ap.add_argument("-o", "--output", type=Path)
    args = ap.parse_args(argv)

    ss, si = args.samples_shadowed, args.samples_interreflected
    cfg = {
        "repeat": args.bake_repeat,
        "bakes": [
            ("shadowed", ss, 2),
            ("interreflected", si, 2),
            ("shadowed", ss // 2, 1),
            ("interreflected", si // 2, 1),
        ],
    }
    trees = {"native": args.native_tree, "dispatched": args.dispatch_tree}
    best = {b: {} for b in BUILDS}
    levels = {}
    t_start = time.time()
    for rnd in range(args.rounds):
        order = BUILDS if rnd % 2 == 0 else BUILDS[::-1]
        for kind in args.kinds:
            for b in order:
                if kind == "rotate":
                    rows = rotate_rows(trees[b])
                elif kind == "sh_eval":
                    rows = sh_eval_rows(trees[b])
                else:
                    rows, levels[b] = bake_rows(b, args.native_site, cfg)
                for k, v in rows.items():
                    best[b][k] = min(best[b].get(k, float("inf")), v)
        print(
            f"round {rnd + 1}/{args.rounds} done ({time.time() - t_start:.0f} s)", file=sys.stderr
        )

    rows = []
    for k in best["native"]:
        n, d = best["native"][k], best["dispatched"].get(k)
        if d is not None:
            rows.append({"row": k, "native": n, "dispatched": d, "ratio": d / n if n > 0 else None})
    over = [r["row"] for r in rows if r["ratio"] is not None and r["ratio"] > args.threshold]
    out = {
        "benchmark": "bench_dispatch",
        "unit": (
            "rotate: ns per rotation; sh_eval: ns per direction; bake: "
            "seconds (C++ bake, info['seconds'])"
        ),
        "method": f"minimum over {args.rounds} alternating rounds; ratio = dispatched / native",
        "native": {
            "tree": str(args.native_tree),
            "site": str(args.native_site),
            "isa_level": levels.get("native"),
        },
        "dispatched": {"tree": str(args.dispatch_tree), "isa_level": levels.get("dispatched")},
        "machine": host(),  # at the end; each tree's level is above
        "seconds": time.time() - t_start,
        "threshold": args.threshold,
        "rows_over_threshold": over,
        "max_ratio": max(r["ratio"] for r in rows if r["ratio"] is not None),
        "results": rows,
    }
    text = json.dumps(out, indent=1)
    if args.output:
        args.output.write_text(text + "\n")
    else:
        print(text)
    for group in args.kinds:
        g = [r for r in rows if r["row"].startswith(group)]
        worst = max(g, key=lambda r: r["ratio"])
        print(
            f"{group}: {len(g)} rows, max ratio {worst['ratio']:.3f} ({worst['row']}), "
            f"{sum(r['ratio'] > args.threshold for r in g)} over {args.threshold}",
            file=sys.stderr,
        )


if __name__ == "__main__":
    main()
