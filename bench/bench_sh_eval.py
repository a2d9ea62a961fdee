#!/usr/bin/env python3
"""SH evaluation benchmark: cgaprt (C++ kernels, and through Python) beside sphericart, one run.

    python bench/bench_sh_eval.py [--cpp-bench build/bench/bench/bench_sh_eval] [--json out.json]

Python: ns per direction over 2^20 random unit directions, n = 2..8 bands, best of 7 repetitions,
the binding included (normalisation + AoS input). C++: the bench_sh_eval binary's rows (1024
directions, in L1; the batch in SoA and AoS form and the one-direction loop, no Python). Both
libraries' outputs are checked to agree first (sphericart is orthonormal real SH without the
Condon-Shortley phase, cgaprt's default).
"""

import argparse
import json
import subprocess
import sys
import time

import cgaprt
import numpy as np
from machine import machine


def best_ns(fn, reps, n):
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best * 1e9 / n


def main():
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--cpp-bench",
        help="path of the bench_sh_eval binary (built by CMake with CGAPRT_BUILD_BENCH)",
    )
    ap.add_argument("--json", help="write the results here as well as to stdout")
    ap.add_argument("--reps", type=int, default=7)
    args = ap.parse_args()

    import sphericart

    n = 1 << 20
    rng = np.random.default_rng(0)
    d = rng.standard_normal((n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    rows = []
    for bands in range(2, 9):
        ours = sphericart.SphericalHarmonics(bands - 1)
        row = {"bands": bands}
        for dtype in (np.float32, np.float64):
            x = d.astype(dtype)
            np.testing.assert_allclose(
                cgaprt.sh_eval(x[:1000], bands),
                ours.compute(x[:1000]),
                atol=1e-4 if dtype == np.float32 else 1e-10,
            )
            key = "f32" if dtype == np.float32 else "f64"
            row[f"cgaprt_python_{key}_ns"] = best_ns(lambda: cgaprt.sh_eval(x, bands), args.reps, n)
            row[f"sphericart_python_{key}_ns"] = best_ns(lambda: ours.compute(x), args.reps, n)
        rows.append(row)
        print(json.dumps(row), file=sys.stderr)
    result = {
        "benchmark": "sh_eval",
        "machine": machine(),
        "directions": n,
        "repetitions": args.reps,
        "python": rows,
    }
    if args.cpp_bench:
        result["cpp"] = json.loads(
            subprocess.run(
                [args.cpp_bench, str(args.reps)], check=True, capture_output=True, text=True
            ).stdout
        )["results"]
    text = json.dumps(result, indent=1)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
