"""SH projection of functions on the sphere.

c_i = integral over the sphere of f(s) Y_i(s) ds, approximated by sum_n w_n f(s_n) Y_i(s_n) over one
of
two sample sets (runtime/include/cgaprt/prt/sphere_samples.hpp); real orthonormal SH, l(l+1)+m
order,
z-up (cgaprt/core/conventions.py).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .. import _core
from . import validate

METHODS = ("quadrature", "montecarlo")


def sphere_samples(
    samples: int, method: str = "montecarlo", seed: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """The sphere sample sets of cgaprt: directions (N, 3) float64 and solid-angle weights (N,)
    (sum 4 pi), N == samples exactly. :func:`project_function` and :func:`cgaprt.bake` (its
    "montecarlo" set, cast in float32) use exactly these.

    - ``"quadrature"``: deterministic Gauss-Legendre nodes in cos(theta) times uniform phi
      (rows = round(sqrt(samples / 2)), the directions shared out over the rows).
    - ``"montecarlo"``: stratified Monte-Carlo as in the paper (Section 4) and Green 2003:
    ``samples``
      equal-area strata in (cos theta, phi), one jittered direction in each, weights 4 pi / samples;
      reproducible for a given ``seed`` (splitmix64).
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    samples = int(samples)
    if samples < 1:
        raise ValueError(f"samples must be a positive number of directions, got {samples}")
    seed = int(seed)
    if not 0 <= seed < 2**64:
        raise ValueError(f"seed must be in [0, 2^64), got {seed}")
    return _core._sphere_samples(method, samples, seed)


def project_function(
    f: Callable[[np.ndarray], np.ndarray],
    bands: int,
    method: str = "quadrature",
    samples: int = 10_000,
    seed: int = 0,
    cs_phase: bool = False,
    *,
    threads: int = 0,
) -> np.ndarray:
    """Projects f onto ``bands`` bands of real orthonormal SH.

    f is called ONCE with all N = ``samples`` unit directions as a (N, 3) float64 array and must
    return
    (N,) (a scalar function) or (N, C) (e.g. C = 3 for RGB), float32 or float64.
    ``method``: ``"quadrature"`` (deterministic) or ``"montecarlo"`` (stratified, ``seed``ed); see
    :func:`sphere_samples`. ``samples`` is the total number of directions for both.
    ``cs_phase=False``: coefficients without the Condon-Shortley phase (cgaprt's default); True:
    with it
    (Green 2003, the paper's Table 2).

    Returns (bands^2,) or (bands^2, C) float64 in l(l+1)+m order (sums kept in double). The SH sums
    use
    all cores (``threads=0``) and do not depend on the thread count.
    """
    if not callable(f):
        raise TypeError(f"f must be callable, got {type(f).__name__}")
    bands, cs_phase, threads = (
        validate.bands(bands),
        validate.flag("cs_phase", cs_phase),
        validate.threads(threads),
    )
    dirs, weights = sphere_samples(samples, method, seed)
    n = dirs.shape[0]
    values = np.asarray(f(dirs))
    if values.dtype.kind not in "fiub":
        raise ValueError(f"f must return real numbers, got dtype {values.dtype}")
    if values.ndim == 0 or values.shape[0] != n or values.ndim > 2:
        raise ValueError(
            f"f returned shape {values.shape} for {n} directions; expected ({n},) or ({n}, C), "
            f"e.g. ({n}, 3)"
        )
    scalar = values.ndim == 1
    if values.dtype not in (np.float32, np.float64):
        values = values.astype(np.float64)
    values = np.ascontiguousarray(values.reshape(n, -1))
    if values.shape[1] < 1:
        raise ValueError(f"f returned shape {values.shape}: no channels")
    coeffs = _core._project_samples(dirs, weights, values, bands, cs_phase, threads)
    return coeffs[:, 0] if scalar else coeffs
