#!/usr/bin/env python3
"""The tables of docs/benchmarks.md and the README's speed summary, from bench/results/ (written by
bench/run_all.sh, bench/peers/run.sh and the bench_*.py scripts).

    python bench/tables.py            # rewrite the tables in docs/benchmarks.md and README.md
    python bench/tables.py --check    # exit 1 if either is not what the results give

Each table sits between `<!-- tables.py: NAME -->` and `<!-- /tables.py -->`; the prose around
them is written by hand.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "benchmarks.md"
README = ROOT / "README.md"


def _load(d: Path, name: str):
    p = d / name
    return json.loads(p.read_text()) if p.exists() else None


def rotation(r: dict) -> str:
    ns = {}
    for row in r["results"]:
        ns[(row["method"], row["type"], row["channels"], row["bands"])] = row[
            "ns_per_rotation_per_channel"
        ]
    cols = [
        ("exact_single", "exact, single"),
        ("exact_batch_a", "exact (a) batched"),
        ("exact_batch_a_soa", "exact (a) SoA"),
        ("exact_batch_b", "exact (b) one rotor, 1024 sets"),
        ("exact_matrix_b", "exact (b) packed matrix"),
        ("paper_single", "paper, single"),
        ("paper_batch_a", "paper batched"),
        ("paper_batch_a_soa", "paper SoA"),
        ("ivanic_single", "Ivanic"),
    ]
    out = _host(r)
    for channels in (1, 3):
        out += [
            f"float, {channels} channel{'s' if channels > 1 else ''} (ns per rotation per "
            "channel):",
            "",
            "| n | "
            + " | ".join(c for _, c in cols)
            + " | paper batched / exact (a) | Ivanic / exact (a) |",
            "|---" * (len(cols) + 3) + "|",
        ]
        for n in range(3, 9):
            v = {m: ns.get((m, "float", channels, n)) for m, _ in cols}
            a = v["exact_batch_a"]
            cells = [f"{v[m]:.1f}" if v[m] is not None else "–" for m, _ in cols]
            out.append(
                f"| {n} | "
                + " | ".join(cells)
                + f" | {v['paper_batch_a'] / a:.2f} | {v['ivanic_single'] / a:.0f}× |"
            )
        out.append("")
    build = {n: ns.get(("exact_matrix_build", "float", 1, n)) for n in range(3, 9)}
    out.append(
        "Building the packed matrix of path (b) once (float): "
        + ", ".join(f"n={n}: {build[n]:.0f} ns" for n in range(3, 9) if build[n])
        + "."
    )
    return "\n".join(out)


def _host(r: dict) -> list[str]:
    """A line naming the host a result came from, when its JSON records it (C++ benches at the top
    level, Python benches under "machine"); nothing for results from before they did."""
    m = r.get("machine") if isinstance(r.get("machine"), dict) else r
    if "cpu" not in m:
        return []
    clock = f", {r['ghz']:.2f} GHz from dependent adds" if r.get("ghz") else ""
    ids = f" (family and model {m['cpu_family_model']})" if m.get("cpu_family_model") else ""
    return [f"{m['cpu']}{ids}, {m['isa']} level{clock}.", ""]


def _cell(v, digits=1) -> str:
    return "–" if v is None else f"{v:.{digits}f}"


def rotation_per_call(r: dict) -> str:
    ns = {
        (row["method"], row["type"], row["channels"], row["bands"]): row["ns_per_rotation"]
        for row in r["results"]
    }
    out = _host(r) + [
        "ns per call, one set of n² × channels coefficients (not per channel):",
        "",
        "| n | exact float, 1 ch | exact float, 3 ch | 3 ch / 1 ch | exact double, 1 ch | exact "
        "double, 3 ch | "
        "paper float, 1 ch | paper float, 3 ch | paper double, 1 ch | paper double, 3 ch |",
        "|---" * 10 + "|",
    ]
    for n in range(3, 9):
        e = {(t, c): ns.get(("exact_single", t, c, n)) for t in ("float", "double") for c in (1, 3)}
        p = {(t, c): ns.get(("paper_single", t, c, n)) for t in ("float", "double") for c in (1, 3)}
        ratio = e[("float", 3)] / e[("float", 1)] if e[("float", 1)] and e[("float", 3)] else None
        out.append(
            f"| {n} | {_cell(e[('float', 1)])} | {_cell(e[('float', 3)])} | {_cell(ratio, 2)} | "
            f"{_cell(e[('double', 1)])} | {_cell(e[('double', 3)])} | {_cell(p[('float', 1)])} | "
            f"{_cell(p[('float', 3)])} | {_cell(p[('double', 1)])} | {_cell(p[('double', 3)])} |"
        )
    return "\n".join(out)


def sh_eval(r: dict) -> str:
    out = _host(r) + [
        "| n | C++ float | C++ double | C++ float, one direction per call | C++ double, one "
        "direction per call | "
        "cgaprt Python f32 | sphericart Python f32 | "
        "ratio f32 | cgaprt Python f64 | sphericart Python f64 | ratio f64 |",
        "|---" * 11 + "|",
    ]
    cpp = {row["bands"]: row for row in r.get("cpp", [])}
    for row in r["python"]:
        n = row["bands"]
        f32, s32 = row["cgaprt_python_f32_ns"], row["sphericart_python_f32_ns"]
        f64, s64 = row["cgaprt_python_f64_ns"], row["sphericart_python_f64_ns"]
        c = cpp.get(n, {})
        out.append(
            f"| {n} | {_cell(c.get('float_ns'))} | {_cell(c.get('double_ns'))} | "
            f"{_cell(c.get('single_float_ns'))} | "
            f"{_cell(c.get('single_double_ns'))} | "
            f"{f32:.1f} | {s32:.1f} | {s32 / f32:.2f} | {f64:.1f} | {s64:.1f} | {s64 / f64:.2f} |"
        )
    return "\n".join(out)


def consumer(r: dict) -> str:
    names = {
        "exact_single": "exact rotation, one set",
        "exact_many": "exact rotation (a), batched",
        "sh_eval_single": "sh_eval, one direction",
        "sh_eval_batch": "sh_eval, batched",
    }
    rows = {(row["kernel"], row["bands"]): row for row in r["results"]}
    bands = sorted({b for _, b in rows})
    out = [
        f"{r.get('compiler', '')} on {r.get('cpu', '?')} ({r.get('isa', '?')}, "
        f"{r.get('ghz', 0):.2f} GHz from dependent adds); float, 1 channel, ns per set or "
        "direction: in a consumer's frame (kernels linked) / header-only in that frame / alone "
        "(ratios to alone):",
        "",
        "| kernel | " + " | ".join(f"n = {b}" for b in bands) + " |",
        "|---" * (len(bands) + 1) + "|",
    ]
    for k, label in names.items():
        cells = []
        for b in bands:
            row = rows.get((k, b))
            if row is None:
                cells.append("–")
            elif "header_only_ns" in row:
                cells.append(
                    f"{row['in_frame_ns']:.1f} / {row['header_only_ns']:.1f} / "
                    f"{row['isolated_ns']:.1f} ({row['ratio']:.2f}, {row['header_only_ratio']:.2f})"
                )
            else:
                cells.append(
                    f"{row['in_frame_ns']:.1f} / {row['isolated_ns']:.1f} ({row['ratio']:.2f})"
                )
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def sh_eval_levels(r: dict) -> str:
    """sh_eval_batch (SoA, AoS) per direction over the one-direction call, same run, per level."""
    out = [
        "ns per direction (cycles), 1024 directions, batched / one direction per call "
        "(goal: <= 0.8):",
        "",
        "| level | type | " + " | ".join(f"n = {b}" for b in range(1, 9)) + " |",
        "|---" * 10 + "|",
    ]
    for level, res in r.items():
        rows = {row["bands"]: row for row in res["results"]}
        for t in ("float", "double"):
            cells = []
            for b in range(1, 9):
                row = rows[b]
                cells.append(
                    f"{row[f'single_{t}_ns']:.1f} ({row[f'single_{t}_cycles']:.0f}): SoA "
                    f"{row[f'{t}_batch_ratio']:.2f}, AoS {row[f'{t}_aos_ratio']:.2f}"
                )
            out.append(f"| {level} ({res['cpu']}) | {t} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def projection(r: dict) -> str:
    out = [
        "| file | load (DWAB EXR) ms | 3 bands, 1 thread | 2 threads | 5 bands, 1 thread | 2 "
        "threads | 8 bands, 1 thread | 2 threads |",
        "|---" * 8 + "|",
    ]
    for f in r["results"]:
        p = f["project_ms"]
        out.append(
            f"| {f['file']} {f['shape'][1]}×{f['shape'][0]} | {f['load_ms']:.1f} | "
            + " | ".join(f"{p[f'bands{n}_threads{t}']:.1f}" for n in (3, 5, 8) for t in (1, 2))
            + " |"
        )
    return "\n".join(out) + "\n\n(ms per projection, median; per-texel solid-angle weights, RGB.)"


def rotation_python(r: dict) -> str:
    out = _host(r) + [
        f"float32, 1 channel, N = 2^{r['sets'].bit_length() - 1} sets, one thread (ns per set, "
        "minimum of "
        f"{r['rounds']} rounds, C++ and Python side by side; `out=`: the result array allocated "
        "once):",
        "",
        "| n | C++ kernel (a), one rotor per set | C++ kernel (b), one rotor | Python, one rotor "
        "per set | "
        "Python, one rotor | Python with `out=`, one rotor per set | Python with `out=`, one rotor "
        "| per set, `out=`: Python / C++ (a) | per set / one rotor, Python `out=` |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for row in r["rows"]:
        out.append(
            f"| {row['bands']} | {row['cpp_batch_a']:.1f} | {row['cpp_batch_b']:.1f} | "
            f"{row['python_per_set']:.1f} | "
            f"{row['python_one_rotor']:.1f} | {row['python_per_set_out']:.1f} | "
            f"{row['python_one_rotor_out']:.1f} | {row['per_set_out_vs_cpp_batch_a']:.2f} | "
            f"{row['per_set_out_vs_python_one_rotor_out']:.2f} |"
        )
    return "\n".join(out)


def probes(r: dict) -> str:
    out = [
        "| probes | bands | relight: rotate L + generated C++ kernel (one core), ms"
        " | rotate L + numpy float32 GEMM (one core), ms | generated GLSL pass (llvmpipe), ms"
        " | M, MB |",
        "|---|---|---|---|---|---|",
    ]
    for row in r["relight"]:
        out.append(
            f"| {row['probes']} ({round(row['probes'] ** (1 / 3))}³) | {row['bands']} | "
            f"{row['rotate_and_cpp_ms']:.2f} | {row['rotate_and_matmul_ms']:.2f} | "
            f"{row['gl_llvmpipe_ms']:.1f} | {row['bytes_of_M'] / 1e6:.1f} |"
        )
    out += [
        "",
        "| where | grid | samples | threads | probe rays/s | probe s | surface bake s |",
        "|---" * 7 + "|",
    ]
    for row in r["bake"]:
        threads = row["threads"] or "all"
        where = row.get("where", "this process")
        if "workers" in row:  # a Dask cluster; the worker's MALLOC_TRIM_THRESHOLD_ as Dask sets it
            trim = row.get("worker_MALLOC_TRIM_THRESHOLD_")
            where += f", {row['workers']} workers" + ("" if trim else ", no malloc trim threshold")
        out.append(
            f"| {where} | {row['resolution']}³ | {row['samples']} | {threads} | "
            f"{row['probe_rays_per_second'] / 1e6:.2f} M | {row['probe_seconds']:.2f} | "
            f"{row['surface_seconds']:.2f} |"
        )
    return "\n".join(out)


def texels(r: dict) -> str:
    out = [
        f"{r['scene']}, {r['bands']} bands, {r['samples']} samples, shadowed:",
        "",
        "| what | points | points/s | rays/s | bytes per point |",
        "|---|---|---|---|---|",
    ]
    for row in r["rows"]:
        out.append(
            f"| {row['what']} | {row['points']} | {row['points_per_second']:.0f} | "
            f"{row['rays_per_second'] / 1e6:.2f} M | {row['bytes_per_point']} |"
        )
    return "\n".join(out)


# (library, case, type, label) in the order the peers table lists them.
PEER_ROWS = [
    ("cgaprt", "exact_single", "float", "cgaprt exact, one set per call (rotor in)"),
    ("cgaprt", "exact_single_no_cs", "float", "cgaprt exact, one set, cs_phase = false"),
    ("cgaprt", "exact_batch_a", "float", "cgaprt exact (a) batched, 1024 sets, per set"),
    ("cgaprt", "matrix_apply", "float", "cgaprt packed matrix (prebuilt) applied to one set"),
    ("directxmath", "build_apply", "float", "DirectXMath XMMatrixRotationQuaternion + XMSHRotate"),
    ("directxmath", "apply", "float", "DirectXMath XMSHRotate (prebuilt 3×3 matrix)"),
    ("google", "create_apply", "float", "google Rotation::Create + Apply"),
    ("google", "apply", "float", "google Apply (prebuilt Rotation)"),
    ("cgaprt", "sh_eval", "float", "cgaprt sh_eval, one direction, float"),
    ("directxmath", "eval", "float", "DirectXMath XMSHEvalDirection, float"),
    ("cgaprt", "sh_eval", "double", "cgaprt sh_eval, one direction, double"),
    ("google", "eval", "double", "google EvalSH for every (l, m), double"),
]
PEER_BANDS = (3, 4, 5, 6)


def peers(d: dict) -> str:
    """bench_peers' times, then the peers' time over cgaprt's with the issue's targets."""
    res = {(r["library"], r["case"], r["type"], r["bands"], r["channels"]): r for r in d["results"]}
    head = " | ".join(f"n = {n}" for n in PEER_BANDS)
    out = [
        f"{d['cpu']} ({d['isa']}, {d['ghz']:.2f} GHz from dependent adds), gcc {d['compiler']} "
        f"`{d['flags']}`, load average {d['loadavg_start'][0]:.1f} at the start and "
        f"{d['loadavg_end'][0]:.1f} at the end; minimum of {d['rounds']} alternating rounds over "
        f"{d['sets']} sets. ns per set of n² × channels coefficients (per direction for "
        "evaluation), cycles in parentheses:",
        "",
        f"| what | channels | {head} |",
        "|---|---|" + "---|" * len(PEER_BANDS),
    ]
    for lib, case, typ, label in PEER_ROWS:
        for ch in (1, 3):
            cells = [res.get((lib, case, typ, n, ch)) for n in PEER_BANDS]
            if any(cells):
                text = [f"{c['ns']:.1f} ({c['cycles']:.0f})" if c else "–" for c in cells]
                out.append(f"| {label} | {ch} | " + " | ".join(text) + " |")
    out += [
        "",
        "Ratios, the peer's time over cgaprt's (above 1: cgaprt faster):",
        "",
        f"| peer / cgaprt | target | {head} |",
        "|---|---|" + "---|" * len(PEER_BANDS),
    ]
    rows: dict[tuple[str, float], dict[int, dict]] = {}
    for r in d["ratios"]:
        rows.setdefault((r["what"], r["target"]), {})[r["bands"]] = r
    for (what, target), by_n in rows.items():
        cells = []
        for n in PEER_BANDS:
            r = by_n.get(n)
            mark = "" if r is None or r["met"] is None else (" met" if r["met"] else " **missed**")
            cells.append(f"{r['ratio']:.2f}{mark}" if r else "–")
        goal = f"≥ {target:g}" if target else "–"
        out.append(f"| {what} | {goal} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def readme_speed(r: dict) -> str:
    """The README's summary, ratios of one run each: cgaprt against DirectXMath on each host
    (peers*.json), and the batched evaluation against the one-direction loop per level
    (sh_eval_cpp_*.json)."""
    hosts = [r.pop(k) for k in sorted(k for k in r if k.startswith("peers_"))]
    names = [f"{peers['cpu']} ({peers['isa']})" for peers in hosts]
    lines = [
        "| DirectXMath's time / cgaprt's, float, n = 3 / 4 / 5 / 6 | " + " | ".join(names) + " |",
        "|---" * (1 + len(hosts)) + "|",
    ]
    rows: dict[str, list[dict[int, float]]] = {}
    for i, peers in enumerate(hosts):
        for x in peers["ratios"]:
            if x["peer"] == "directxmath" and x["target"]:
                what = x["what"].split(":")[0]
                rows.setdefault(what, [{} for _ in hosts])[i][x["bands"]] = x["ratio"]
    for what, by_host in rows.items():
        cells = [" / ".join(f"{by_n[n]:.2f}" for n in range(3, 7)) for by_n in by_host]
        lines.append(f"| {what} | " + " | ".join(cells) + " |")
    worst = []
    for level, res in r.items():
        w = [
            max(max(row[f"{t}_batch_ratio"], row[f"{t}_aos_ratio"]) for row in res["results"])
            for t in ("float", "double")
        ]
        worst.append(f"{level} {w[0]:.2f} / {w[1]:.2f}")
    lines += [
        "",
        "`sh_eval_batch`'s time over a loop of one-direction calls, the worst of n = 1..8, SoA and "
        "AoS (float / double; below 1: the batch faster): " + ", ".join(worst) + ".",
    ]
    return "\n".join(lines)


# name: (results file, the function that renders it; None: the file is Markdown already)
BLOCKS = {
    "rotation": ("rotate.json", rotation),
    "rotation_per_call": ("rotate.json", rotation_per_call),
    "consumer": ("consumer.json", consumer),
    "consumer_clang": ("consumer_clang.json", consumer),
    "sh_eval_levels": (
        ("sh_eval_cpp_baseline.json", "sh_eval_cpp_avx2.json", "sh_eval_cpp_avx512.json"),
        sh_eval_levels,
    ),
    "rotation_python": ("rotate_python.json", rotation_python),
    "sh_eval": ("sh_eval.json", sh_eval),
    "projection": ("projection.json", projection),
    "bake": ("bake.md", None),
    "cluster": ("distributed.md", None),
    "furnace": ("furnace.md", None),
    "probes": ("probes.json", probes),
    "texels": ("texels.json", texels),
    "peers": ("peers.json", peers),
    "peers_avx2": ("peers_avx2.json", peers),
}
# The README's blocks, rendered the same way (a dict of files: {isa or "peers_<isa>": results}).
README_BLOCKS = {
    "readme_speed": (
        (
            "peers.json",
            "peers_avx2.json",
            "sh_eval_cpp_baseline.json",
            "sh_eval_cpp_avx2.json",
            "sh_eval_cpp_avx512.json",
        ),
        readme_speed,
    ),
}
_BLOCK = re.compile(r"(<!-- tables\.py: (\w+) -->\n)(.*?)(\n<!-- /tables\.py -->)", re.S)


def render(results: Path, file, fn) -> str:
    if fn is None:
        return (results / file).read_text().strip()
    if isinstance(file, tuple):  # one table from several files: {level (or "peers_<isa>"): results}
        data = {}
        for f in file:
            r = json.loads((results / f).read_text())
            data[f"peers_{r['isa']}" if r.get("benchmark") == "peers" else r.get("isa", f)] = r
        return fn(data).strip()
    return fn(json.loads((results / file).read_text())).strip()


def updated(doc: str, results: Path, blocks: dict = BLOCKS, path: Path = DOC) -> str:
    """`doc` with every table block re-rendered from `results`."""
    found = set()

    def block(m):
        if m.group(2) not in blocks:
            sys.exit(f"{path}: unknown table block {m.group(2)!r} (known: {', '.join(blocks)})")
        found.add(m.group(2))
        return m.group(1) + render(results, *blocks[m.group(2)]) + m.group(4)

    out = _BLOCK.sub(block, doc)
    if found != set(blocks):
        sys.exit(f"{path}: no block for {', '.join(sorted(set(blocks) - found))}")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--results", type=Path, default=ROOT / "bench" / "results")
    ap.add_argument("--check", action="store_true", help="compare, do not write")
    args = ap.parse_args(argv)
    stale = 0
    for path, blocks in ((DOC, BLOCKS), (README, README_BLOCKS)):
        doc = path.read_text()
        new = updated(doc, args.results, blocks, path)
        if args.check:
            if new != doc:
                print(f"{path} is stale: run `python bench/tables.py` and commit", file=sys.stderr)
                stale = 1
            continue
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tables-", suffix=".md")
        with os.fdopen(fd, "w") as f:
            f.write(new)
        os.replace(tmp, path)
    return stale


if __name__ == "__main__":
    sys.exit(main())
