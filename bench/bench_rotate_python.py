#!/usr/bin/env python3
"""Python `cgaprt.rotate` beside the C++ batched kernels it calls, one run, side by side.

    python bench/bench_rotate_python.py --cpp-bench build/bench-avx2/bench/bench_rotate [--rounds 7]
    [--json out.json]

The C++ binary must be built for the level the imported cgaprt runs (cgaprt.ISA_LEVEL; checked):
e.g. `cmake -S . -B build/bench-avx2 -G Ninja -DCGAPRT_ISA_LEVELS=avx2 -DCGAPRT_BUILD_TESTS=OFF`.

float32, one channel, N = 2^18 coefficient sets, n = 3..6 bands, one thread on both sides:
- python_per_set: cgaprt.rotate(c, q) with q (N, 4), one rotor per set (the rotor and coefficient
  checks run in C++ as the kernel reads them);
- python_one_rotor: cgaprt.rotate(c, q[0]), one rotor for all sets;
- *_out: the same calls with out= (a result array allocated once: no page faults of a fresh
  result, which the C++ benchmark, reusing its buffers, never pays);
- cpp_batch_a / cpp_batch_b: `bench_rotate --sets N`, the same batched kernels called from C++
  on the same N (path (a) one rotor per set, path (b) one rotor), no Python, no checks.
ns per set; each number is the minimum over `rounds` rounds of (C++ run, then Python best of 7), so
both sides see the same machine load (the machine is shared). Python's numbers include the output
allocation and the call.
"""

import argparse
import json
import os
import subprocess
import sys
import time

# numpy's OpenBLAS threads spin on the second core after a BLAS call and slow the timed thread;
# the C++ side has none. One BLAS thread, set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import cgaprt  # noqa: E402
import numpy as np  # noqa: E402
from machine import machine  # noqa: E402

SETS = 1 << 18
BANDS = range(3, 7)


def best_ns(fn, reps=7):
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best * 1e9 / SETS


def python_round(data):
    out = {}
    for n, (c, q) in data.items():
        res = np.empty_like(c)
        out[n] = {
            "python_per_set": best_ns(lambda: cgaprt.rotate(c, q, threads=1)),
            "python_one_rotor": best_ns(lambda: cgaprt.rotate(c, q[0], threads=1)),
            "python_per_set_out": best_ns(lambda: cgaprt.rotate(c, q, threads=1, out=res)),
            "python_one_rotor_out": best_ns(lambda: cgaprt.rotate(c, q[0], threads=1, out=res)),
        }
    return out


def cpp_round(binary):
    result = json.loads(
        subprocess.run(
            [binary, "--sets", str(SETS)], check=True, capture_output=True, text=True
        ).stdout
    )
    # Both sides must run one instruction-set level, or the ratio compares two builds: the
    # Python module runs the level its dispatch picked, bench_rotate the one its tree was built for.
    if result.get("isa") != cgaprt.ISA_LEVEL:
        sys.exit(
            f"bench_rotate_python: {binary} runs the {result.get('isa')!r} level, the imported "
            f"cgaprt the {cgaprt.ISA_LEVEL!r} level; configure a bench tree with "
            f"-DCGAPRT_ISA_LEVELS={cgaprt.ISA_LEVEL} (or set CGAPRT_ISA to the tree's level)"
        )
    rows = result["results"]
    out = {}
    for r in rows:
        key = {"exact_batch_a": "cpp_batch_a", "exact_batch_b": "cpp_batch_b"}[r["method"]]
        out.setdefault(r["bands"], {})[key] = r["ns_per_rotation"]
    return out


def main():
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--cpp-bench", required=True, help="the bench_rotate binary (CMake, CGAPRT_BUILD_BENCH)"
    )
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--json", help="write the results here as well as to stdout")
    args = ap.parse_args()

    rng = np.random.default_rng(0)
    q = rng.standard_normal((SETS, 4)).astype(np.float32)
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    data = {}
    for n in BANDS:
        c = rng.standard_normal((SETS, n * n)).astype(np.float32)
        # per-set rotors through Python give the kernel's result (checked against float64 on 1000
        # sets)
        ref = cgaprt.rotate(c[:1000].astype(np.float64), q[:1000].astype(np.float64))
        np.testing.assert_allclose(cgaprt.rotate(c, q)[:1000], ref, atol=5e-5 * n)
        data[n] = (c, q)
    best = {n: {} for n in BANDS}
    for r in range(args.rounds):
        for part in (cpp_round(args.cpp_bench), python_round(data)):
            for n, row in part.items():
                for k, v in row.items():
                    best[n][k] = min(best[n].get(k, float("inf")), v)
        print(f"round {r + 1}/{args.rounds}: " + json.dumps(best), file=sys.stderr)
    rows = []
    for n in BANDS:
        b = best[n]
        rows.append(
            {
                "bands": n,
                **{k: round(v, 3) for k, v in sorted(b.items())},
                "per_set_vs_cpp_batch_a": round(b["python_per_set"] / b["cpp_batch_a"], 3),
                "per_set_vs_python_one_rotor": round(
                    b["python_per_set"] / b["python_one_rotor"], 3
                ),
                "per_set_out_vs_cpp_batch_a": round(b["python_per_set_out"] / b["cpp_batch_a"], 3),
                "per_set_out_vs_python_one_rotor_out": round(
                    b["python_per_set_out"] / b["python_one_rotor_out"], 3
                ),
            }
        )
    result = {
        "benchmark": "rotate_python",
        "machine": machine(),
        "sets": SETS,
        "dtype": "float32",
        "channels": 1,
        "threads": 1,
        "rounds": args.rounds,
        "unit": "ns per set (minimum over rounds)",
        "rows": rows,
    }
    text = json.dumps(result, indent=1)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
