#!/bin/sh
# Build a portable (manylinux) binary wheel of cgaprt into dist/, from a clean clone on Debian 12
# with apt-packages.txt installed. Prints each step and its elapsed time.
#   PYTHON    interpreter the wheel is for (default python3; the wheel is tagged for its version)
#   WHEEL_PLAT  auditwheel policy to force (default: the highest one `auditwheel show` allows)
#   WHEEL_BUILD_PYTHON  the environment the build runs in (default: the script's own venv, given the
#             build requirements of pyproject.toml); CI gives .venv's python with its pip build
#             tree (CGAPRT_PIP_BUILD_DIR): same compiler commands, so nothing is compiled twice
set -eu
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
VENV=build/wheel-venv RAW=build/wheel-raw
t0=$(date +%s)
step() { ts=$(date +%s); echo "== [wheel] $*"; }
done_step() { echo "   done in $(( $(date +%s) - ts )) s (total $(( $(date +%s) - t0 )) s)"; }

step "venv: $VENV with pip, auditwheel and patchelf (throw-away: the tools never touch .venv)"
[ -x $VENV/bin/python ] || "$PY" -m venv $VENV
$VENV/bin/python -m pip install -q --upgrade pip auditwheel patchelf
BUILD_PY=${WHEEL_BUILD_PYTHON:-$VENV/bin/python}
$BUILD_PY -m pip install -q $($BUILD_PY -c \
  'import tomllib; print(*tomllib.load(open("pyproject.toml", "rb"))["build-system"]["requires"])')
# auditwheel runs `patchelf` from PATH; the PyPI one lives in the venv's bin/.
PATH="$PWD/$VENV/bin:$PATH"; export PATH
done_step

step "pip wheel: C++ build on ${CMAKE_BUILD_PARALLEL_LEVEL:=2} cores"
export CMAKE_BUILD_PARALLEL_LEVEL
rm -rf $RAW
# CGAPRT_NATIVE=OFF (the default, explicit here): a wheel must run on any x86-64; it carries one
# extension per instruction-set level and picks one at import. The persistent build dir makes a rerun
# incremental; CGAPRT_PIP_BUILD_DIR (CI) shares the tree of the source install.
$BUILD_PY -m pip wheel . --no-deps --no-build-isolation -w $RAW \
  -C cmake.define.CGAPRT_NATIVE=OFF -C build-dir="${CGAPRT_PIP_BUILD_DIR:-build/wheel-cmake}"
raw=$(ls $RAW/cgaprt-*.whl)
done_step

step "auditwheel: policy and external libraries of $(basename "$raw")"
# Every cgaprt/_core_<level>*.so of the wheel is checked and grafted alike:
# auditwheel walks all ELF files of the wheel, so no extension name appears here.
$VENV/bin/auditwheel show "$raw"
# --plat is needed: the default "auto" asks for manylinux_2_5 when libraries are still to graft, and
# then refuses because of the newer glibc symbols. sym_tag is the best policy the symbols allow
# (this Debian 12 build: manylinux_2_35, from hypot@GLIBC_2.35 in _core and GLIBC_2.34 in TBB/Embree).
plat=${WHEEL_PLAT:-$($VENV/bin/auditwheel show --json "$raw" 2>/dev/null |
  $VENV/bin/python -c 'import json, sys; print(json.load(sys.stdin)["sym_tag"])')}
done_step

step "auditwheel repair --plat $plat: bundle Embree, TBB, OpenEXR/Imath and their dependencies"
rm -rf build/wheel-fixed
$VENV/bin/auditwheel repair --plat "$plat" -w build/wheel-fixed "$raw"
mkdir -p dist
whl=dist/$(ls build/wheel-fixed)
mv build/wheel-fixed/*.whl dist/
done_step

echo "== [wheel] result"
$VENV/bin/auditwheel show "$whl"
echo "$whl: $(du -h "$whl" | cut -f1) ($(wc -c <"$whl") bytes); built in $(( $(date +%s) - t0 )) s"
