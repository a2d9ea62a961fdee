#!/bin/sh
# Smoke-test a built wheel as a user gets it: fresh venv, binary-only install, bundled libraries,
# `cgaprt demo`, and a fast subset of tests/ run against the INSTALLED package.
#   usage: scripts/smoke-wheel.sh dist/cgaprt-*.whl     (PYTHON: interpreter, default python3)
set -eu
[ $# -eq 1 ] && [ -f "$1" ] || { echo "usage: $0 DIST_WHEEL" >&2; exit 2; }
WHL=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
REPO=$(cd "$(dirname "$0")/.." && pwd)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/cgaprt-smoke.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
# The temp dir as cwd and no PYTHONPATH: neither the clone nor its python/ may shadow the wheel.
cd "$TMP"; unset PYTHONPATH
t0=$(date +%s)
step() { ts=$(date +%s); echo "== [smoke] $*"; }
done_step() { echo "   done in $(( $(date +%s) - ts )) s (total $(( $(date +%s) - t0 )) s)"; }
fail() { echo "smoke-wheel: FAIL: $*" >&2; exit 1; }

step "venv and pip install $(basename "$WHL")"
"${PYTHON:-python3}" -m venv venv
PY=$TMP/venv/bin/python
$PY -m pip install -q --upgrade pip
ti=$(date +%s)
# --only-binary: a user without a compiler must get everything (cgaprt and its dependencies) as wheels.
$PY -m pip install -q --only-binary=:all: "$WHL"
echo "   pip install took $(( $(date +%s) - ti )) s"
SITE=$($PY -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')
where=$($PY -c 'import cgaprt; print(cgaprt.__file__)')
case $where in "$SITE"/*) ;; *) fail "import cgaprt resolved to $where, not to $SITE" ;; esac
done_step

step "ldd: every cgaprt/_core*.so finds Embree and OpenEXR inside $SITE"
# Checked per file (one extension per instruction-set level); a copy that fell back to
# /usr/lib would work here and break on a machine without libembree3 / libopenexr.
n=0
for so in "$SITE"/cgaprt/_core*.so; do
  [ -f "$so" ] || fail "no cgaprt/_core*.so in $SITE/cgaprt"
  n=$((n + 1)); out=$(ldd "$so")
  ! echo "$out" | grep -q "not found" || fail "$so: unresolved libraries:
$(echo "$out" | grep 'not found')"
  for lib in libembree3 libOpenEXR; do
    paths=$(echo "$out" | awk -v l="$lib" 'index($1, l) == 1 { print $3 }')
    [ -n "$paths" ] || fail "$so does not link $lib at all"
    for p in $paths; do
      case $p in "$SITE"/*) echo "   $(basename "$so"): $lib -> ${p#"$SITE"/}" ;;
        *) fail "$(basename "$so"): $lib resolves to $p, outside the installed wheel (not repaired by auditwheel?)" ;;
      esac
    done
  done
  # Anything else from the system must be on the manylinux list (glibc, libstdc++, libgcc_s, libz):
  # catches a new dependency (TBB, Imath, ...) that was left out of the wheel.
  other=$(echo "$out" | awk -v s="$SITE/" '$2 == "=>" && index($3, s) != 1 { print $1 }' |
          grep -Ev '^(libc|libm|libstdc\+\+|libgcc_s|libz|libpthread|libdl|librt)\.so\.[0-9]+$|^ld-linux' || true)
  [ -z "$other" ] || fail "$(basename "$so") loads these from the system, not from the wheel: $other"
done
echo "   $n extension(s) checked"
done_step

step "cgaprt demo -o $TMP/demo"
"$TMP"/venv/bin/cgaprt demo -o "$TMP/demo" --no-progress
for f in unrotated.png rotated_exact.png rotated_paper.png difference.png contact_sheet.png \
         light.json light_rotated_exact.json light_rotated_paper.json transfer.npz scene.glb report.md; do
  [ -s "$TMP/demo/$f" ] || fail "cgaprt demo did not write $f"
done
done_step

step "tests from $REPO/tests against the installed wheel"
# Only what these tests import beyond cgaprt's own dependencies: the helpers' scipy, and OpenEXR's
# Python package so test_envmap's EXR files exercise the bundled libOpenEXR.
$PY -m pip install -q --only-binary=:all: pytest scipy OpenEXR
# A plugin from the temp dir (cwd is on sys.path with -m) fails the run if the tests imported
# cgaprt from anywhere but site-packages (tests/conftest.py puts tests/support/ on sys.path).
cat >wheel_guard.py <<EOF
import sys
def pytest_collection_finish(session):
    f = sys.modules["cgaprt"].__file__
    assert f.startswith("$SITE/"), f"tests imported cgaprt from {f}, not from the wheel"
    print(f"\ncgaprt under test: {f}")
EOF
# -p no:cacheprovider: write nothing into the clone. Rotation, the Embree bake and
# image input (EXR through the bundled OpenEXR) are the parts of _core a broken graft would break.
$PY -m pytest -p wheel_guard -p no:cacheprovider -q -rs "$REPO/tests/python/test_rotate.py" "$REPO/tests/python/test_bake.py" \
  "$REPO/tests/python/test_envmap.py"
done_step
echo "smoke-wheel: OK ($(basename "$WHL"), $(( $(date +%s) - t0 )) s)"
