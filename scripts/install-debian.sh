#!/bin/sh
# Install cgaprt on Debian 12 from a clone: system packages (apt-packages.txt), then a virtual
# environment .venv with the package and its test dependencies, and the pinned JavaScript tools of
# web/ (npm ci). Safe to run again. Prints one line
# per step and its elapsed time; the pip step (downloads, then a C++ build of a few minutes on two
# cores) shows pip's own progress.
set -eu
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
t0=$(date +%s)
step() { ts=$(date +%s); echo "== [install] $*"; }
done_step() { echo "   done in $(( $(date +%s) - ts )) s"; }

step "apt: system packages of apt-packages.txt"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $(grep -v '^#' apt-packages.txt) >/dev/null
done_step

step "venv: .venv with an up-to-date pip"
[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
done_step

step "pip: build and install cgaprt with its test extras (C++ build on $(nproc) cores)"
# The build requirements (pyproject.toml) go into .venv and the build runs there, not in a throw-away
# environment: its pybind11 headers then sit at one path, so a rebuild, or the wheel built from the
# same tree (scripts/build-wheel.sh), finds its objects up to date instead of recompiling them.
.venv/bin/python -m pip install -q $(.venv/bin/python -c \
  'import tomllib; print(*tomllib.load(open("pyproject.toml", "rb"))["build-system"]["requires"])')
# CGAPRT_PIP_BUILD_DIR (optional, CI sets it): a persistent CMake build tree for pip, so a rerun is
# incremental and a compiler cache (CI's ccache) sees the same relative paths as a CMake build beside it.
CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
  .venv/bin/python -m pip install --no-build-isolation ${CGAPRT_PIP_BUILD_DIR:+-C build-dir=$CGAPRT_PIP_BUILD_DIR} ".[test]"
done_step

step "npm: the pinned JavaScript tools in web/ (three.js, glTF-Validator; package-lock.json)"
if ! command -v npm >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq nodejs npm >/dev/null
fi
(cd web && npm ci --no-audit --no-fund)
done_step

echo "cgaprt installed in $(pwd)/.venv in $(( $(date +%s) - t0 )) s"
