"""RGB albedo for the per-vertex bake: when it is grey, and the three-channel transfer when not.

Grey: every vertex's three channels are equal once converted to float32 (exact equality, no
tolerance, so a grey file bakes bit for bit what the same number or (V,) array bakes). A grey RGB
albedo becomes a number (all vertices equal) or a (V,) array and keeps the one-channel transfer.

Otherwise the transfer is (V, n^2, 3) float32: ``T[v, i, c]`` is channel c (R, G, B) of SH
coefficient i = l(l+1)+m, so ``rgb[v, c] = sum_i T[v, i, c] L[i, c]``, and ``T[:, :, c]`` is the
one-channel transfer a bake with the per-vertex albedo ``albedo[:, c]`` gives (to float32
rounding). It costs one bake, not three: the sample set does not depend on the albedo
(cgaprt/prt/prt.hpp: seed, samples, bands), and each pass is linear in the receiving vertex's
albedo, ``T0_v = rho_v D_v`` and ``T(b)_v = rho_v B_v(T(b-1))``, so the rays are traced once with
albedo 1 and every channel scales the rows by its own rho. The bounces of the three channels share
the context's hit cache (it is enabled by asking for at least two bounces), so only the first
channel's first bounce casts rays.
"""

from __future__ import annotations

import time

import numpy as np

from .. import _core
from ..io.transfer import RGB_LAYOUT

__all__ = ["albedo_argument", "bake_rgb", "RGB_LAYOUT"]


def albedo_argument(albedo, vertex_count: int):
    """(C++ albedo argument: float or (V,) float32, the (V,) or (V, 3) array to store or None,
    the (V, 3) float32 RGB albedo when it is not grey else None)."""
    a = np.asarray(albedo)
    if a.dtype.kind not in "biuf":
        raise ValueError(f"albedo: expected numbers, got {a.dtype} {a.shape}")
    if a.ndim == 0:
        value = float(a)
        if not np.isfinite(value) or value < 0:
            raise ValueError(f"albedo: must be finite and >= 0, got {albedo}")
        return value, None, None
    a = np.ascontiguousarray(a, dtype=np.float32)
    rgb_shapes = ((3,), (vertex_count, 3))
    if a.shape not in ((vertex_count,),) + rgb_shapes:
        raise ValueError(
            f"albedo: expected a number or shape ({vertex_count},), (3,) or ({vertex_count}, 3), "
            f"got {a.shape}"
        )
    if a.shape == (vertex_count,):  # per-vertex grey, as before RGB (also for a 3-vertex mesh)
        return a, a, None  # the C++ bake checks its values
    if not np.all(np.isfinite(a) & (a >= 0)):
        bad = int(np.flatnonzero(~(np.isfinite(a) & (a >= 0)).reshape(len(a), -1).all(1))[0])
        raise ValueError(f"albedo: entry {bad} is {a[bad].tolist()}, must be finite and >= 0")
    rgb = np.ascontiguousarray(np.broadcast_to(a, (vertex_count, 3)))
    if np.array_equal(rgb[:, 0], rgb[:, 1]) and np.array_equal(rgb[:, 0], rgb[:, 2]):
        grey = np.ascontiguousarray(rgb[:, 0])
        if a.shape == (3,):
            return float(a[0]), None, None
        return grey, grey, None
    return None, rgb, rgb


def bake_rgb(
    prepared,
    rgb: np.ndarray,
    *,
    bands: int,
    cs_phase: bool,
    mode: str,
    samples: int,
    seed: int,
    bounces: int,
    ray_offset: float,
    threads: int,
    ray_query: str,
    progress=None,
    progress_interval: int = 4096,
):
    """((V, n^2, 3) float32 transfer, stats dict) of the module docstring; progress(done, total)
    counts vertices over the direct pass and three passes per bounce (False cancels)."""
    interreflected = mode == "interreflected"
    # Two bounces at least: the context then keeps each vertex's first-bounce hits for reuse.
    ctx_bounces = max(bounces, 2) if interreflected else bounces
    start = time.perf_counter()
    ctx = _core.BakeContext(
        prepared, bands, cs_phase, mode, samples, seed, ctx_bounces, 1.0, ray_offset, threads,
        ray_query,
    )  # fmt: skip
    nv = ctx.vertex_count
    passes = 1 + (3 * bounces if interreflected else 0)

    def pass_progress(k):
        if progress is None:
            return None
        return lambda done, total: progress(k * nv + done, passes * nv)

    unit, occlusion = ctx.direct(0, nv, pass_progress(0), progress_interval)
    out = unit[:, :, None] * rgb[:, None, :]
    intersection = 0
    if interreflected and bounces:
        for c in range(3):
            prev = np.ascontiguousarray(out[:, :, c])
            for b in range(bounces):
                rows, rays = ctx.bounce(
                    0, nv, prev, pass_progress(1 + c * bounces + b), progress_interval
                )
                intersection += rays
                prev = rows * rgb[:, c : c + 1]
                out[:, :, c] += prev
    stats = {
        "ray_offset": ctx.ray_offset,
        "occlusion_rays": occlusion,
        "intersection_rays": intersection,  # per channel, summed (the estimate's count)
        "seconds": time.perf_counter() - start,
        "scene_build_seconds": ctx.scene_build_seconds,
        "threads": ctx.threads,
    }
    return np.ascontiguousarray(out, dtype=np.float32), stats
