"""The probe-volume sampler: irradiance at surface points from a cgaprt.prt.probes.ProbeGrid.

The rule (``rule="weighted"``, the default; vectorised Python reference), at a point x with unit
normal n:

1. x' = x + normal_bias * min(spacing) * n (off the surface, so the probes' own view of it does not
   shadow it);
2. the 8 probes of the cell around x' (cell centres; clamped to the grid) with trilinear weights t;
3. each probe i (at its baked position p_i, offset included) is weighted by
   w_i = t_i * valid_i * crush(side_i * vis_i), where valid_i is 1 for a VALID or OFFSET probe and 0
   otherwise, side_i = (max(0, dir(x' -> p_i) . n) + side_floor)^2 and vis_i Chebyshev's bound
   from the probe's depth texel in direction p_i -> x' at r = |x' - p_i|: 1 if r <= mean, else
   (var / (var + (r - mean)^2))^3; crush(w) = w^3 / 0.04 below 0.2 (DDGI's crushing of small
   weights), else w;
4. E(x) = sum_i w_i E_i(n) / sum_i w_i, E_i(n) the probe's irradiance (cosine-convolved radiance
   SH at n); where every w_i is 0, plain trilinear over the usable probes, and failing that over
   all eight.

``rule="trilinear"``: plain trilinear interpolation of E_i(n) at x' (no validity, side or
visibility): what a GPU's hardware filter over the probe texture gives.

The same rule in GLSL: probe_sampler.glsl beside this module (probe_sampler_glsl(); its buffers
from glsl_buffers), checked against this reference on llvmpipe by tests/python/test_probes_glsl.py.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.irradiance import cosine_lobe
from ..prt.probes import ProbeGrid, octahedral_texel, radiance_irradiance, relight

__all__ = ["probe_irradiance", "probe_sampler_glsl", "glsl_buffers", "RULES", "GLSL_PATH"]

RULES = ("weighted", "trilinear")
_CORNERS = np.array([[i >> 2 & 1, i >> 1 & 1, i & 1] for i in range(8)])


def probe_irradiance(
    grid: ProbeGrid,
    positions,
    normals,
    light=None,
    *,
    radiance=None,
    rule: str = "weighted",
    normal_bias: float = 0.25,
    side_floor: float = 0.2,
) -> np.ndarray:
    """Irradiance (Q, C) at points (Q, 3) with unit normals (Q, 3) (module docstring), under the
    distant light ``light`` (n^2,) or (n^2, 3), or from the probes' radiance already relit
    (``radiance``, as cgaprt.prt.probes.relight returns it)."""
    if rule not in RULES:
        raise ValueError(f"rule must be one of {RULES}, got {rule!r}")
    if (light is None) == (radiance is None):
        raise ValueError("give exactly one of light and radiance")
    rad = relight(grid, light) if radiance is None else np.asarray(radiance)
    x = np.asarray(positions, np.float64).reshape(-1, 3)
    n = np.asarray(normals, np.float64).reshape(-1, 3)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    res = np.array(grid.resolution)
    xb = x + normal_bias * float(np.min(grid.spacing)) * n
    g = (xb - grid.origin) / grid.spacing - 0.5
    i0 = np.clip(np.floor(g).astype(np.int64), 0, np.maximum(res - 2, 0))
    frac = np.clip(g - i0, 0.0, 1.0)
    idx = np.minimum(i0[:, None, :] + _CORNERS[None], res - 1)  # (Q, 8, 3)
    tri = np.prod(np.where(_CORNERS[None], frac[:, None, :], 1 - frac[:, None, :]), axis=2)
    ix, iy, iz = idx[..., 0], idx[..., 1], idx[..., 2]
    q = len(x)
    corner_rad = rad[ix, iy, iz]  # (Q, 8, n^2, C)
    e = radiance_irradiance(
        corner_rad.reshape((q * 8,) + corner_rad.shape[2:]), np.repeat(n, 8, axis=0)
    ).reshape(q, 8, -1)
    if rule == "trilinear":
        return np.einsum("qk,qkc->qc", tri, e)
    usable = grid.usable()[ix, iy, iz]
    probe = grid.positions()[ix, iy, iz]  # (Q, 8, 3)
    to_probe = probe - xb[:, None, :]
    r = np.linalg.norm(to_probe, axis=2)
    safe = np.maximum(r, 1e-12)[..., None]
    side = (np.maximum(0.0, np.einsum("qkj,qj->qk", to_probe / safe, n)) + side_floor) ** 2
    d = grid.depth.shape[3]
    texel = octahedral_texel(np.where(r[..., None] > 1e-12, -to_probe / safe, [0, 0, 1.0]), d)
    moments = grid.depth[ix, iy, iz].reshape(q, 8, d * d, 2)
    mm = np.take_along_axis(moments, texel[..., None, None], axis=2)[:, :, 0].astype(np.float64)
    mean, var = mm[..., 0], np.maximum(mm[..., 1], 1e-8)
    cheb = var / (var + np.maximum(r - mean, 0.0) ** 2)
    vis = np.where(r <= mean, 1.0, cheb**3)
    w = side * vis
    w = np.where(w < 0.2, w**3 / 0.04, w)
    w = tri * usable * w
    total = w.sum(axis=1)
    fallback = tri * usable
    none = total <= 0
    w[none] = fallback[none]
    total = w.sum(axis=1)
    none = total <= 0
    w[none] = tri[none]
    return np.einsum("qk,qkc->qc", w, e) / w.sum(axis=1, keepdims=True)


GLSL_PATH = Path(__file__).with_name("probe_sampler.glsl")


def probe_sampler_glsl() -> str:
    """The GLSL of the same rule (probe_sampler.glsl beside this module; its header says how to
    bind the buffers that glsl_buffers makes)."""
    return GLSL_PATH.read_text(encoding="utf-8")


def glsl_buffers(grid: ProbeGrid, radiance) -> dict[str, np.ndarray]:
    """The three storage buffers and the uniforms of probe_sampler.glsl for a grid and its relit
    radiance (relight's (nx, ny, nz, n^2, 3)): float32 arrays in the shader's layout."""
    rad = np.ascontiguousarray(radiance, dtype=np.float32)
    if rad.shape[:3] != grid.resolution or rad.shape[-1] != 3:
        raise ValueError(f"radiance: expected shape {grid.resolution} + (n^2, 3), got {rad.shape}")
    info = np.concatenate(
        [grid.offset.astype(np.float32), grid.usable()[..., None].astype(np.float32)], axis=-1
    )
    return {
        "radiance": rad.reshape(-1),
        "info": np.ascontiguousarray(info.reshape(-1, 4)),
        "depth": np.ascontiguousarray(grid.depth.astype(np.float32).reshape(-1, 2)),
        "u_probe_origin": grid.origin.astype(np.float32),
        "u_probe_spacing": grid.spacing.astype(np.float32),
        "u_probe_resolution": np.array(grid.resolution, np.int32),
        "u_probe_depth_resolution": np.int32(grid.depth.shape[3]),
        "u_probe_lobe": cosine_lobe(grid.bands).astype(np.float32),
    }
