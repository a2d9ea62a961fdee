#!/bin/sh
# The C++ runtime and its GoogleTest tests built with AddressSanitizer and UndefinedBehaviorSanitizer
# (at -O0); the first error stops the run (halt_on_error) and fails it.
# Usage: sh scripts/check-sanitizers.sh [BUILD_DIR]
set -eu
cd "$(dirname "$0")/.."
dir=${1:-build/sanitize}
cmake -S . -B "$dir" -G Ninja -DCGAPRT_SANITIZE=address,undefined -DCGAPRT_REGENERATE=OFF \
  -DCGAPRT_BUILD_BENCH=OFF -DCGAPRT_BUILD_TESTS=ON -DCMAKE_BUILD_TYPE=None >/dev/null
cmake --build "$dir" -j2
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
echo "sanitisers: address + undefined (halt_on_error), no error reported"
