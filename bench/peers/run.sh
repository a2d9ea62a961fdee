#!/bin/sh
# bench/peers/run.sh: build bench_peers (bench/peers/CMakeLists.txt) and write its JSON.
# Usage (from anywhere; paths are taken relative to the current folder):
#   sh bench/peers/run.sh [--directxmath DIR] [--google-sh DIR] [-o FILE] [--build DIR]
#                         [--isa native|avx2|baseline] [--rounds N]
# DIR: a source folder of github.com/microsoft/DirectXMath or github.com/google/spherical-harmonics
# (docs/benchmarks.md, "cgaprt beside DirectXMath and google"); a peer not given is skipped with one
# line. -o: the JSON (default: stdout); written to FILE.tmp, then renamed. --isa: the level cgaprt and
# the peers are compiled for (default native: -march=native, as the tables of docs/benchmarks.md).
set -eu
repo=$(cd "$(dirname "$0")/../.." && pwd)
dx="" gsh="" out="" build="$repo/build/peers" isa=native rounds=100
die() { echo "bench/peers/run.sh: $*" >&2; exit 2; }
abs() { (cd "$1" 2>/dev/null && pwd) || die "$2 $1: not a folder"; }
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "$1: needs a value"
  case $1 in
    --directxmath) dx=$(abs "$2" "$1") ;;
    --google-sh) gsh=$(abs "$2" "$1") ;;
    -o) out=$2 ;;
    --build) build=$2 ;;
    --isa) isa=$2 ;;
    --rounds) rounds=$2 ;;
    *) die "unknown argument '$1' (--directxmath DIR, --google-sh DIR, -o FILE, --build DIR, --isa LEVEL, --rounds N)" ;;
  esac
  shift 2
done
case $isa in
  native) level="-DCGAPRT_NATIVE=ON" ;;
  avx2 | baseline) level="-DCGAPRT_NATIVE=OFF -DCGAPRT_ISA_LEVELS=$isa" ;;
  *) die "--isa $isa: not native, avx2 or baseline" ;;
esac
case $rounds in '' | *[!0-9]* | 0) die "--rounds $rounds: not a positive integer" ;; esac
[ -z "$dx" ] || [ -f "$dx/SHMath/DirectXSH.cpp" ] || die "--directxmath $dx: no SHMath/DirectXSH.cpp there"
[ -z "$gsh" ] || [ -f "$gsh/sh/spherical_harmonics.cc" ] || die "--google-sh $gsh: no sh/spherical_harmonics.cc there"
launcher=""
if command -v ccache >/dev/null 2>&1; then launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"; fi
# shellcheck disable=SC2086 # $level and $launcher are lists of options
cmake -S "$repo/bench/peers" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release $level $launcher \
  -DPEERS_DIRECTXMATH="$dx" -DPEERS_GOOGLE_SH="$gsh" >"$build.configure.log" 2>&1 ||
  { echo "bench/peers/run.sh: cmake configure failed (see $build.configure.log)" >&2; exit 1; }
cmake --build "$build" -j2 --target bench_peers >"$build.build.log" 2>&1 ||
  { echo "bench/peers/run.sh: build failed (see $build.build.log)" >&2; exit 1; }
if [ -z "$out" ]; then
  exec "$build/bench_peers" --rounds "$rounds"
fi
"$build/bench_peers" --rounds "$rounds" >"$out.tmp" || { rm -f "$out.tmp"; exit 1; }
mv "$out.tmp" "$out"
echo "bench/peers/run.sh: wrote $out" >&2
