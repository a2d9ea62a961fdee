"""bench/min_of_runs.py: the row-wise minimum of bench_consumer or bench_rotate runs, with the
derived fields (ratios, per channel, cycles) taken from the minima, and a clear refusal of runs
that do not match."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys

import pytest
from conftest import REPO

SCRIPT = REPO / "bench" / "min_of_runs.py"


def _module():
    spec = importlib.util.spec_from_file_location("min_of_runs", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _run(ghz, rows):
    return {
        "benchmark": "consumer",
        "unit": "ns",
        "ghz": ghz,
        "results": [
            {"kernel": k, "bands": n, "in_frame_ns": a, "header_only_ns": b, "isolated_ns": c}
            for k, n, a, b, c in rows
        ],
    }


def test_rows_take_their_minima_and_ratios_follow():
    one = _run(3.0, [("exact_many", 2, 3.0, 3.0, 2.3), ("sh_eval_batch", 2, 0.5, 0.45, 0.44)])
    two = _run(3.2, [("exact_many", 2, 2.2, 2.24, 2.8), ("sh_eval_batch", 2, 0.4, 0.5, 0.4)])
    out = _module().combine([one, two])
    assert out["ghz"] == 3.2 and out["runs"] == 2
    many, ev = out["results"]
    assert (many["in_frame_ns"], many["header_only_ns"], many["isolated_ns"]) == (2.2, 2.24, 2.3)
    assert many["header_only_ratio"] == round(2.24 / 2.3, 3)
    assert many["ratio"] == round(2.2 / 2.3, 3)
    assert many["isolated_cycles"] == round(2.3 * 3.2, 1)
    assert (ev["header_only_ns"], ev["isolated_ns"]) == (0.45, 0.4)


def test_mismatched_runs_are_refused_without_output(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(json.dumps(_run(3.0, [("exact_many", 2, 1, 1, 1)])))
    b.write_text(json.dumps(_run(3.0, [("exact_many", 3, 1, 1, 1)])))
    out = tmp_path / "out.json"
    r = subprocess.run(
        [sys.executable, str(SCRIPT), str(a), str(b), "-o", str(out)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2
    assert "row 0 differs" in r.stderr
    assert not out.exists() and not list(tmp_path.glob(".min-*"))


def test_rotation_rows_keep_nulls_and_recompute_per_channel():
    def run(ghz, ns):
        row = {"method": "exact_single", "type": "float", "bands": 3, "channels": 3}
        return {
            "benchmark": "sh_rotate",
            "unit": "ns",
            "ghz": ghz,
            "results": [
                {**row, "ns_per_rotation": ns},
                {**row, "bands": 9, "ns_per_rotation": None},
            ],
        }

    out = _module().combine([run(3.0, 9.0), run(2.9, 7.5)])
    exact, missing = out["results"]
    assert exact["ns_per_rotation"] == 7.5 and exact["ns_per_rotation_per_channel"] == 2.5
    assert exact["cycles_per_rotation"] == round(7.5 * 3.0, 1)
    assert missing["ns_per_rotation"] is None and missing["cycles_per_rotation"] is None


def test_unknown_benchmarks_are_refused():
    with pytest.raises(ValueError, match="not one of"):
        _module().combine([{"benchmark": "peers", "results": []}])
