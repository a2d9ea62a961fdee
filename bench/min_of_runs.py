#!/usr/bin/env python3
"""The row-wise minimum of several runs (separate processes) of bench_consumer or bench_rotate.

    python bench/min_of_runs.py RUN.json [RUN.json ...] -o bench/results/consumer.json

One process already keeps minima over alternating rounds or passes, but a process's code placement
and the host's slow phases still move single rows between processes (one bench_consumer run here had
the 2-band batched rotation at 1.31x its isolated time, the next three at 1.00-1.01x). Each timed
field becomes its minimum over the runs, the fields derived from it (ratios, per channel, cycles)
are recomputed from those minima, and the clock is the highest seen.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path


def _consumer(row: dict, ghz: float) -> None:
    row["ratio"] = round(row["in_frame_ns"] / row["isolated_ns"], 3)
    row["header_only_ratio"] = round(row["header_only_ns"] / row["isolated_ns"], 3)
    for side in ("in_frame", "header_only", "isolated"):
        row[f"{side}_cycles"] = round(row[f"{side}_ns"] * ghz, 1)


def _rotate(row: dict, ghz: float) -> None:
    ns = row["ns_per_rotation"]
    row["ns_per_rotation_per_channel"] = None if ns is None else round(ns / row["channels"], 3)
    row["cycles_per_rotation"] = None if ns is None else round(ns * ghz, 1)


# benchmark: (the fields naming a row, the timed fields, what derives the others from them)
SCHEMAS = {
    "consumer": (("kernel", "bands"), ("in_frame_ns", "header_only_ns", "isolated_ns"), _consumer),
    "sh_rotate": (("method", "type", "bands", "channels"), ("ns_per_rotation",), _rotate),
}


def _min(values):
    finite = [v for v in values if v is not None]
    return min(finite) if finite else None


def combine(runs: list[dict]) -> dict:
    first = runs[0]
    if first.get("benchmark") not in SCHEMAS:
        raise ValueError(f"benchmark {first.get('benchmark')!r} is not one of {', '.join(SCHEMAS)}")
    keys, timed, derive = SCHEMAS[first["benchmark"]]
    n = len(first["results"])
    for r in runs[1:]:
        if r.get("benchmark") != first["benchmark"] or len(r["results"]) != n:
            raise ValueError("the runs are not of the same benchmark and rows")
    out = dict(first)
    out["ghz"] = max(r["ghz"] for r in runs)
    out["runs"] = len(runs)
    out["unit"] = first["unit"] + f"; the row-wise minimum over {len(runs)} processes"
    rows = []
    for i, row in enumerate(first["results"]):
        same = [r["results"][i] for r in runs]
        if any(tuple(s[k] for k in keys) != tuple(row[k] for k in keys) for s in same):
            raise ValueError(f"row {i} differs between the runs")
        new = {k: row[k] for k in keys}
        for f in timed:
            new[f] = _min(s[f] for s in same)
        derive(new, out["ghz"])
        rows.append(new)
    out["results"] = rows
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("runs", nargs="+", type=Path, help="JSON files of one benchmark")
    ap.add_argument("-o", "--output", type=Path, required=True)
    args = ap.parse_args(argv)
    try:
        out = combine([json.loads(p.read_text()) for p in args.runs])
    except (OSError, ValueError, KeyError) as e:
        print(f"bench/min_of_runs.py: {e}", file=sys.stderr)
        return 2
    fd, tmp = tempfile.mkstemp(dir=args.output.parent, prefix=".min-", suffix=".json")
    with os.fdopen(fd, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    os.replace(tmp, args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
