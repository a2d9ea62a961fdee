#!/usr/bin/env python3
"""Markdown tables for the README from bench/results/*.json (written by bench/run_all.sh).

    python bench/tables.py [bench/results]
"""
from __future__ import annotations

import json
import sys
from pathlib import Path


def _load(d: Path, name: str):
    p = d / name
    return json.loads(p.read_text()) if p.exists() else None


def rotation(r: dict) -> str:
    ns = {}
    for row in r["results"]:
        ns[(row["method"], row["type"], row["channels"], row["bands"])] = row["ns_per_rotation_per_channel"]
    cols = [("exact_single", "exact, single"), ("exact_batch_a", "exact (a) batched"),
            ("exact_batch_a_soa", "exact (a) SoA"), ("exact_batch_b", "exact (b) one rotor, 1024 sets"),
            ("exact_matrix_b", "exact (b) packed matrix"),
            ("paper_single", "paper, single"), ("paper_batch_a", "paper batched"), ("paper_batch_a_soa", "paper SoA"),
            ("ivanic_single", "Ivanic")]
    out = []
    for channels in (1, 3):
        out += [f"float, {channels} channel{'s' if channels > 1 else ''} (ns per rotation per channel):", "",
                "| n | " + " | ".join(c for _, c in cols) + " | paper batched / exact (a) | Ivanic / exact (a) |",
                "|---" * (len(cols) + 3) + "|"]
        for n in range(3, 9):
            v = {m: ns.get((m, "float", channels, n)) for m, _ in cols}
            a = v["exact_batch_a"]
            cells = [f"{v[m]:.1f}" if v[m] is not None else "–" for m, _ in cols]
            out.append(f"| {n} | " + " | ".join(cells) + f" | {v['paper_batch_a'] / a:.2f} | {v['ivanic_single'] / a:.0f}× |")
        out.append("")
    build = {n: ns.get(("exact_matrix_build", "float", 1, n)) for n in range(3, 9)}
    out.append("Building the packed matrix of path (b) once (float): " +
               ", ".join(f"n={n}: {build[n]:.0f} ns" for n in range(3, 9) if build[n]) + ".")
    return "\n".join(out)


def sh_eval(r: dict) -> str:
    out = ["| n | C++ float | C++ double | cgaprt Python f32 | sphericart Python f32 | ratio f32 | "
           "cgaprt Python f64 | sphericart Python f64 | ratio f64 |", "|---" * 9 + "|"]
    cpp = {}
    for row in r.get("cpp", []):
        cpp[("float", row["bands"])], cpp[("double", row["bands"])] = row["float_ns"], row["double_ns"]
    for row in r["python"]:
        n = row["bands"]
        f32, s32 = row["cgaprt_python_f32_ns"], row["sphericart_python_f32_ns"]
        f64, s64 = row["cgaprt_python_f64_ns"], row["sphericart_python_f64_ns"]
        cf, cd = cpp.get(("float", n)), cpp.get(("double", n))
        out.append(f"| {n} | {cf if cf is None else f'{cf:.1f}'} | {cd if cd is None else f'{cd:.1f}'} | {f32:.1f} | "
                   f"{s32:.1f} | {s32 / f32:.2f} | {f64:.1f} | {s64:.1f} | {s64 / f64:.2f} |")
    return "\n".join(out)


def projection(r: dict) -> str:
    out = ["| file | load (DWAB EXR) ms | 3 bands, 1 thread | 2 threads | 5 bands, 1 thread | 2 threads | "
           "8 bands, 1 thread | 2 threads |", "|---" * 8 + "|"]
    for f in r["results"]:
        p = f["project_ms"]
        out.append(f"| {f['file']} {f['shape'][1]}×{f['shape'][0]} | {f['load_ms']:.1f} | " + " | ".join(
            f"{p[f'bands{n}_threads{t}']:.1f}" for n in (3, 5, 8) for t in (1, 2)) + " |")
    return "\n".join(out) + "\n\n(ms per projection, median; per-texel solid-angle weights, RGB.)"


def rotation_python(r: dict) -> str:
    out = [f"float32, 1 channel, N = 2^{r['sets'].bit_length() - 1} sets, one thread (ns per set, minimum of "
           f"{r['rounds']} rounds, C++ and Python side by side; `out=`: the result array allocated once):", "",
           "| n | C++ kernel (a), one rotor per set | C++ kernel (b), one rotor | Python, one rotor per set | "
           "Python, one rotor | Python with `out=`, one rotor per set | Python with `out=`, one rotor | "
           "per set, `out=`: Python / C++ (a) | per set / one rotor, Python `out=` |",
           "|---|---|---|---|---|---|---|---|---|"]
    for row in r["rows"]:
        out.append(f"| {row['bands']} | {row['cpp_batch_a']:.1f} | {row['cpp_batch_b']:.1f} | {row['python_per_set']:.1f} | "
                   f"{row['python_one_rotor']:.1f} | {row['python_per_set_out']:.1f} | {row['python_one_rotor_out']:.1f} | "
                   f"{row['per_set_out_vs_cpp_batch_a']:.2f} | {row['per_set_out_vs_python_one_rotor_out']:.2f} |")
    return "\n".join(out)


def main() -> None:
    d = Path(sys.argv[1] if len(sys.argv) > 1 else "bench/results")
    for title, name, fn in [("Rotation", "rotate.json", rotation), ("Rotation through Python", "rotate_python.json", rotation_python),
                            ("SH evaluation", "sh_eval.json", sh_eval),
                            ("Projection of a 1024×512 environment map", "projection.json", projection)]:
        r = _load(d, name)
        if r is not None:
            print(f"### {title}\n\n{fn(r)}\n")
    bake = d / "bake.md"
    if bake.exists():
        print("### PRT bake\n\n" + bake.read_text())
    cluster = d / "distributed.md"
    if cluster.exists():
        print("### PRT bake on a Dask cluster\n\n" + cluster.read_text())


if __name__ == "__main__":
    main()
