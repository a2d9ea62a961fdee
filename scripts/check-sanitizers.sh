#!/bin/sh
# The C++ runtime, its GoogleTest tests and the Python extension built with AddressSanitizer and
# UndefinedBehaviorSanitizer (at -O0, one build of the runtime for both); the first error stops the
# run (halt_on_error) and fails it. Then, through the sanitised extension, the Python file-loader
# tests (images, meshes, transfer files, the fuzz seeds and regressions): the readers' C++ as Python
# calls it. Leak checking is off for Python (CPython keeps its objects to the end); the spec seeds
# are pure Python and the generator is not in the package copy, so they are left out there.
# One instruction-set level (baseline): the checks are the point, not the dispatch.
# Usage (after scripts/install-debian.sh): sh scripts/check-sanitizers.sh [BUILD_DIR [all|build|test]]
# (build: only compile, test: only run a finished build; CI compiles while the test suite runs).
set -eu
cd "$(dirname "$0")/.."
dir=${1:-build/sanitize}
phase=${2:-all}
case "$phase" in all|build|test) ;; *) echo "check-sanitizers.sh: phase must be all, build or test (got '$phase')" >&2; exit 2;; esac
if [ "$phase" != test ]; then
  cmake -S . -B "$dir" -G Ninja -DCGAPRT_SANITIZE=address,undefined -DCGAPRT_REGENERATE=OFF \
    -DCGAPRT_BUILD_BENCH=OFF -DCGAPRT_BUILD_TESTS=ON -DCGAPRT_BUILD_PYTHON=ON -DCMAKE_BUILD_TYPE=None -DCGAPRT_ISA_LEVELS=baseline \
    -DPython3_EXECUTABLE="$PWD/.venv/bin/python" -Dpybind11_DIR="$(.venv/bin/python -m pybind11 --cmakedir)" >/dev/null
  cmake --build "$dir" -j2
fi
[ "$phase" != build ] || exit 0
log="$dir/ctest.log"
rc=0
ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir "$dir" --output-on-failure -j2 >"$log" 2>&1 || rc=$?
tail -n 3 "$log"
if [ "$rc" -ne 0 ]; then
  grep -m 20 -E "ERROR: AddressSanitizer|runtime error:|Failed|FAILED" "$log" || true
  echo "sanitised C++ tests failed (full log: $log)"
  exit 1
fi
echo "sanitisers: address + undefined (halt_on_error), GoogleTest clean"
rm -rf "$dir/site" && mkdir -p "$dir/site" && cp -r python/cgaprt "$dir/site/"
cp "$dir"/python/_core*.so "$dir"/python/_cpu*.so "$dir/site/cgaprt/"
cp -r generated/glsl "$dir/site/cgaprt/glsl"  # the viewer's shaders (its fuzz target serves them)
cp -r generated/wgsl "$dir/site/cgaprt/wgsl"  # the WebGPU path's shaders (the viewer reads them at start)
preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
PYTHONPATH="$PWD/$dir/site" LD_PRELOAD="$preload" \
ASAN_OPTIONS=halt_on_error=1:detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  .venv/bin/python -m pytest -q -p no:cacheprovider tests/python/test_envmap.py tests/python/test_mesh.py tests/python/test_transfer.py \
  tests/fuzz/test_seed_corpus.py --deselect "tests/fuzz/test_seed_corpus.py::test_every_seed_passes_its_target[spec]"
echo "sanitisers: address + undefined, the Python loader tests clean through the sanitised extension"
