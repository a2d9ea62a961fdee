#!/bin/sh
# Build cgaprt for another band count end to end and check it: CGAPRT_BANDS=N pip install (kernels
# regenerated for 1..N at configure time, runtime, Python) into DIR/site, then, with that package
# first on the path: cgaprt project at N bands, sh_eval against scipy and the exact rotation against
# the Ivanic-Ruedenberg recurrence at N bands.
# Usage (from a clone, after scripts/install-debian.sh): sh scripts/check-bands.sh N [DIR]
set -eu
cd "$(dirname "$0")/.."
n=${1:?usage: check-bands.sh N [DIR]}
dir=${2:-build/bands$n}
rm -rf "$dir/site"
mkdir -p "$dir"
CGAPRT_BANDS=$n CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
  .venv/bin/python -m pip install -q --no-deps --target "$dir/site" .
PYTHONPATH="$PWD/$dir/site" .venv/bin/python -m cgaprt.cli project builtin:paper --bands "$n" -o "$dir/paper.json"
PYTHONPATH="$PWD/$dir/site" .venv/bin/python - "$n" <<'PY'
import sys

import numpy as np

sys.path.insert(0, "tests")
from sh_reference import real_sh_scipy  # the tests' independent scipy reference

import cgaprt

n = int(sys.argv[1])
assert cgaprt.MAX_BANDS == n, (cgaprt.__file__, cgaprt.MAX_BANDS)
rng = np.random.default_rng(1)
d = rng.normal(size=(64, 3))
d /= np.linalg.norm(d, axis=1, keepdims=True)
ref = real_sh_scipy(d, n)
err = np.abs(cgaprt.sh_eval(d, n) - ref).max()
assert err < 1e-10, f"sh_eval at {n} bands: max error {err}"
c = rng.normal(size=(n * n, 3))
q = cgaprt.Rotor.from_axis_angle([0.3, -0.5, 0.8], 1.1)
rerr = np.abs(cgaprt.rotate(c, q) - cgaprt.rotate(c, q, method="ivanic")).max()
assert rerr < 1e-9, f"exact rotation at {n} bands against Ivanic: max difference {rerr}"
print(f"cgaprt at {n} bands ({cgaprt.__file__}): sh_eval vs scipy {err:.1e}, exact rotation vs Ivanic {rerr:.1e}")
PY
