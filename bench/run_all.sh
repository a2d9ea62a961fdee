#!/bin/sh
# Every benchmark, one after another, JSON (and the error study's CSV + PNG) into bench/results/.
# Usage (from a clone, after scripts/install-debian.sh): sh bench/run_all.sh [BUILD_DIR]
# Real meshes and maps are read from $CGAPRT_DATA (default: the data folder beside the clone) when present.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/bench}
out=bench/results
py=.venv/bin/python
mkdir -p "$out"
# -march=native, as docs/benchmarks.md's tables: its level (what bench_clock.hpp reports) is the one
# the Python module dispatches to on this CPU, which bench_rotate_python.py checks.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGAPRT_REGENERATE=OFF -DCGAPRT_BUILD_TESTS=OFF \
  -DCGAPRT_NATIVE=ON >/dev/null
cmake --build "$build" -j2 --target bench_rotate bench_sh_eval bench_consumer >/dev/null
echo "== rotation (C++)";            "$build/bench/bench_rotate" > "$out/rotate.json.tmp" && mv "$out/rotate.json.tmp" "$out/rotate.json"
echo "== the kernels called from a consumer's frame, beside alone"
"$build/bench/bench_consumer" > "$out/consumer.json.tmp" && mv "$out/consumer.json.tmp" "$out/consumer.json"
echo "== rotation through Python beside the C++ kernels"
$py bench/bench_rotate_python.py --cpp-bench "$build/bench/bench_rotate" --json "$out/rotate_python.json" >/dev/null
echo "== SH evaluation (C++, Python, sphericart)"
$py bench/bench_sh_eval.py --cpp-bench "$build/bench/bench_sh_eval" --json "$out/sh_eval.json" >/dev/null
echo "== projection of 1024x512 EXR"; $py bench/bench_projection.py > "$out/projection.json.tmp" && mv "$out/projection.json.tmp" "$out/projection.json"
echo "== PRT bake vs embreex";        $py bench/bench_bake.py --json "$out/bake.json" --markdown "$out/bake.md" >/dev/null
echo "== white furnace (spot, bunny)";  $py bench/bench_furnace.py --json "$out/furnace.json" >/dev/null
echo "== PRT bake on LocalClusters";    $py bench/bench_distributed.py --json "$out/distributed.json" --markdown "$out/distributed.md" >/dev/null
echo "== the paper's rotation against exact, real maps"
$py bench/paper_error_study.py --out "$out/paper_error" >/dev/null || echo "(skipped: no environment maps)"
echo "results in $out/"
