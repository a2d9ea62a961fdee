#!/bin/sh
# Build cgaprt for another band count end to end and check it: CGAPRT_BANDS=N pip install (kernels
# regenerated for 1..N at configure time, runtime, Python; one instruction-set level, baseline, at
# -O0 to keep the build short: these checks are of values, not speed) into DIR/site, then, with
# that package first on the path, at N bands:
# cgaprt project of an analytic light and of an image, sh_eval against scipy, the projection of known
# coefficients (re-projection) and of an image (its 8-band prefix), and the exact rotation (double)
# against re-projection of the rotated function and against the Ivanic-Ruedenberg recurrence.
# Usage (from a clone, after scripts/install-debian.sh): sh scripts/check-bands.sh N [DIR]
set -eu
cd "$(dirname "$0")/.."
n=${1:?usage: check-bands.sh N [DIR]}
dir=${2:-build/bands$n}
rm -rf "$dir/site"
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)  # absolute: the checks run with it on PYTHONPATH
CGAPRT_BANDS=$n CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
  .venv/bin/python -m pip install -q --no-deps --no-build-isolation --target "$dir/site" -C cmake.define.CGAPRT_ISA_LEVELS=baseline -C cmake.define.CGAPRT_OPTIMIZE=-O0 .
PYTHONPATH="$dir/site" .venv/bin/python -m cgaprt.cli project builtin:paper --bands "$n" -o "$dir/paper.json"
PYTHONPATH="$dir/site" .venv/bin/python -c "
import numpy as np, sys
h, w = 64, 128
img = np.random.default_rng(3).random((h, w, 3), dtype=np.float32)
with open(sys.argv[1], 'wb') as f:  # PFM: bottom row first
    f.write(b'PF\\n%d %d\\n-1.0\\n' % (w, h)); f.write(img[::-1].astype('<f4').tobytes())
" "$dir/noise.pfm"
PYTHONPATH="$dir/site" .venv/bin/python -m cgaprt.cli project "$dir/noise.pfm" --layout latlong --bands "$n" -o "$dir/noise.json"
PYTHONPATH="$dir/site" .venv/bin/python - "$n" <<'PY'
import sys

import numpy as np

sys.path.insert(0, "tests/support")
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

# re-projection: g(s) = f(R^-1 s) projected by a product rule exact for degree 2(n - 1)
x, w = np.polynomial.legendre.leggauss(n + 1)
nphi = 2 * n + 1
phi = (np.arange(nphi) + 0.5) * 2 * np.pi / nphi
ct, wt, ph = np.repeat(x, nphi), np.repeat(w, nphi) * 2 * np.pi / nphi, np.tile(phi, len(x))
s = np.stack([np.sqrt(1 - ct * ct) * np.cos(ph), np.sqrt(1 - ct * ct) * np.sin(ph), ct], axis=1)
g = real_sh_scipy(s @ q.matrix(), n) @ c  # f(M^T s): s @ M = (M^T s) row by row
reproj = (real_sh_scipy(s, n) * wt[:, None]).T @ g
perr = np.abs(cgaprt.rotate(c, q) - reproj).max()
assert perr < 1e-10, f"exact rotation at {n} bands against re-projection: max difference {perr}"

# projection: of a band-limited function by quadrature, exact (re-projection of known coefficients);
# of an image, its first 8 bands equal the committed kernels' 8-band projection
c = rng.normal(size=(n * n, 3))
pf = cgaprt.project_function(lambda d: real_sh_scipy(d, n) @ c, n, samples=4 * n * n * 4)
pe = np.abs(pf - c).max()
assert pe < 1e-10, f"project_function at {n} bands against the projected coefficients: max difference {pe}"
img = np.random.default_rng(3).random((64, 128, 3), dtype=np.float32)
# the same nodes per texel at both band counts (the automatic choice grows with the band count)
p8 = cgaprt.project_envmap(img, 8, layout="latlong", subsamples=4)
pi = np.abs(cgaprt.project_envmap(img, n, layout="latlong", subsamples=4)[:64] - p8).max()
assert pi < 1e-12, f"project_envmap at {n} bands: its first 8 bands differ from the 8-band projection by {pi}"
print(f"cgaprt at {n} bands ({cgaprt.__file__}): sh_eval vs scipy {err:.1e}, exact rotation vs Ivanic {rerr:.1e}, "
      f"vs re-projection {perr:.1e}; projection of known coefficients {pe:.1e}, image prefix {pi:.1e}")
PY
