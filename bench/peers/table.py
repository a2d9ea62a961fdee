"""bench/peers/table.py: the Markdown tables of docs/benchmarks.md ("cgaprt beside DirectXMath and
google") from bench_peers' JSON. Usage: python bench/peers/table.py bench/results/peers.json"""

import json
import sys

# (library, case, type, label) in the order the table lists them.
ROWS = [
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
BANDS = (3, 4, 5, 6)


def main(path: str) -> None:
    d = json.load(open(path, encoding="utf-8"))
    res = {(r["library"], r["case"], r["type"], r["bands"], r["channels"]): r for r in d["results"]}
    lo, hi = d["loadavg_start"][0], d["loadavg_end"][0]
    print(
        f"{d['cpu']} ({d['isa']}, {d['ghz']:.2f} GHz from dependent adds), gcc {d['compiler']} "
        f"`{d['flags']}`, load average {lo:.1f} at the start and {hi:.1f} at the end; minimum of "
        f"{d['rounds']} alternating rounds over {d['sets']} sets. ns per set of n² × channels "
        "coefficients (per direction for evaluation), cycles in parentheses:\n"
    )
    print("| what | channels | " + " | ".join(f"n = {n}" for n in BANDS) + " |")
    print("|---|---|" + "---|" * len(BANDS))
    for lib, case, typ, label in ROWS:
        for ch in (1, 3):
            cells = [res.get((lib, case, typ, n, ch)) for n in BANDS]
            if all(c is None for c in cells):
                continue
            text = [f"{c['ns']:.1f} ({c['cycles']:.0f})" if c else "–" for c in cells]
            print(f"| {label} | {ch} | " + " | ".join(text) + " |")
    print("\nRatios, the peer's time over cgaprt's (above 1: cgaprt faster):\n")
    print("| peer / cgaprt | target | " + " | ".join(f"n = {n}" for n in BANDS) + " |")
    print("|---|---|" + "---|" * len(BANDS))
    rows: dict[tuple[str, str], dict[int, dict]] = {}
    for r in d["ratios"]:
        rows.setdefault((r["what"], r["target"]), {})[r["bands"]] = r
    for (what, target), by_n in rows.items():
        cells = []
        for n in BANDS:
            r = by_n.get(n)
            mark = "" if r is None or r["met"] is None else (" met" if r["met"] else " **missed**")
            cells.append(f"{r['ratio']:.2f}{mark}" if r else "–")
        goal = f"≥ {target:g}" if target else "–"
        print(f"| {what} | {goal} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python bench/peers/table.py PEERS_JSON")
    main(sys.argv[1])
