#!/bin/sh
# File: scripts/check-format.sh
# Purpose: check (default) or apply (--fix) the formatting of the hand-written sources:
#   C++    clang-format (style: .clang-format) over the hand-written C++ files: runtime/, python/bindings/,
#          python/cpu_levels.cpp, bench/, tests/cpp/, tests/consumer/, tests/fuzz/. Files whose first lines
#          say they are generated ("generated ... do not edit") are skipped; generated/ is never listed.
#   Python ruff check + ruff format --check, only if .venv/bin/ruff exists and pyproject.toml has a
#          [tool.ruff] section.
# Usage: sh scripts/check-format.sh [--fix]
# Environment: CLANG_FORMAT names the clang-format binary (default: clang-format).
set -eu

usage() {
  echo "usage: sh scripts/check-format.sh [--fix]" >&2
  exit 2
}
fix=0
case $# in
  0) ;;
  1) [ "$1" = "--fix" ] || usage; fix=1 ;;
  *) usage ;;
esac

cd "$(dirname "$0")/.."
root=$(git rev-parse --show-toplevel 2>/dev/null) || {
  echo "check-format: not inside a git checkout (the file list comes from git ls-files)" >&2
  exit 2
}
cd "$root"

clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "check-format: $clang_format not found; install it: apt-get install -y clang-format (see apt-packages.txt)" >&2
  exit 2
fi

# The hand-written C++ files, one per line (git pathspec '*' also matches '/').
cpp_files() {
  git ls-files -- \
    'runtime/*.cpp' 'runtime/*.hpp' 'runtime/*.h' 'runtime/*.cpp.in' 'runtime/*.hpp.in' \
    'python/bindings/*.cpp' 'python/bindings/*.hpp' 'python/bindings/*.h' \
    'python/cpu_levels.cpp' \
    'bench/*.cpp' 'bench/*.hpp' 'bench/*.h' \
    'tests/cpp/*.cpp' 'tests/cpp/*.hpp' 'tests/cpp/*.h' \
    'tests/consumer/*.cpp' 'tests/consumer/*.hpp' 'tests/consumer/*.h' \
    'tests/fuzz/*.cpp' 'tests/fuzz/*.hpp' 'tests/fuzz/*.h' |
    while IFS= read -r f; do
      [ -f "$f" ] || continue  # tracked but deleted in the work tree
      # Generated files (e.g. tests/cpp/rotation_fixtures.hpp) say so in their first lines.
      if head -n 3 "$f" | grep -qi 'generated' && head -n 3 "$f" | grep -qi 'do not edit'; then
        continue
      fi
      printf '%s\n' "$f"
    done
}

files=$(cpp_files)
if [ -z "$files" ]; then
  echo "check-format: no C++ files found (run from a git checkout of cgaprt)" >&2
  exit 2
fi

# Newline-separated list -> positional parameters (no file name contains a newline).
old_ifs=$IFS
IFS='
'
set -f
set -- $files
set +f
IFS=$old_ifs
count=$#

# Python: only once ruff is installed and configured (pyproject.toml [tool.ruff]).
ruff=.venv/bin/ruff
use_ruff=0
if [ -x "$ruff" ] && [ -f pyproject.toml ] && grep -q '^\[tool\.ruff[].]' pyproject.toml; then
  use_ruff=1
fi

if [ "$fix" -eq 1 ]; then
  "$clang_format" -i --style=file "$@"
  echo "check-format: formatted $count C++ files with $("$clang_format" --version | sed 's/.*version //')"
  if [ "$use_ruff" -eq 1 ]; then
    "$ruff" check --fix
    "$ruff" format
  fi
  exit 0
fi

status=0
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! "$clang_format" --dry-run -Werror --style=file "$@" >"$log" 2>&1; then
  head -n 40 "$log" >&2
  lines=$(wc -l <"$log")
  [ "$lines" -le 40 ] || echo "... ($lines lines of clang-format output in all)" >&2
  bad=$(sed -n 's/^\([^:]*\):[0-9][0-9]*:[0-9][0-9]*: error:.*/\1/p' "$log" | sort -u)
  nbad=$(printf '%s\n' "$bad" | grep -c . || true)
  if [ "$nbad" -ge 1 ] && [ "$nbad" -le 8 ]; then
    bad=$(printf '%s\n' "$bad" | tr '\n' ' ' | sed 's/ $//')
    echo "check-format: C++ formatting is off in $bad; fix with: clang-format -i $bad  (or: sh scripts/check-format.sh --fix)" >&2
  else
    echo "check-format: C++ formatting is off in $nbad of $count files (clang-format $("$clang_format" --version | sed 's/.*version //')); fix with: sh scripts/check-format.sh --fix" >&2
  fi
  status=1
fi

if [ "$use_ruff" -eq 1 ]; then
  if ! "$ruff" check; then
    echo "check-format: ruff check found problems; fix with: $ruff check --fix  (or: sh scripts/check-format.sh --fix)" >&2
    status=1
  fi
  if ! "$ruff" format --check; then
    echo "check-format: Python formatting is off; fix with: $ruff format  (or: sh scripts/check-format.sh --fix)" >&2
    status=1
  fi
  ruff_note="; ruff check + ruff format --check"
else
  ruff_note="; ruff skipped (no $ruff or no [tool.ruff] in pyproject.toml)"
fi

if [ "$status" -ne 0 ]; then
  exit "$status"
fi
echo "check-format: OK ($count C++ files formatted as .clang-format says$ruff_note)"
