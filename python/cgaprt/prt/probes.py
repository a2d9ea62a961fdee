"""Relightable probe volumes: PRT for the space between surfaces (docs/probes.md).

A probe at point x stores a matrix M (n^2 x n^2) taking the distant light's SH radiance L to the SH
of the radiance arriving at x: ``radiance_at_x = M @ L`` (``relight``). With the stratified sphere
sample set (directions d_k, weights w_k = 4 pi / S; cgaprt.sphere_samples), one ray per sample::

    M = sum_k w_k Y(d_k) c_k^T,   c_k = Y(d_k)   the ray escapes (it carries the distant light),
                                  c_k = T_hit    it hits a triangle's front (winding normal against
                                                 the ray): the surface's exit radiance is T_hit . L,
                                                 T_hit the surface transfer (cgaprt.bake, mode
                                                 "interreflected" with the same bounces and albedo)
                                                 interpolated with the hit's barycentrics,
                                  c_k = 0        it hits a back face (and counts toward invalidity).

Leak control (DDGI's three tools, Majercik et al. 2019):

- validity: the fraction of a probe's rays that hit back faces; above ``max_backface`` (0.1) the
  probe is inside geometry.
- virtual offset: an invalid probe is moved just past its nearest back-face hit (at most
  ``max_offset`` cells away) and baked again there, keeping its grid slot; the move is stored in
  ``offset``. It is kept if it is valid there.
- dilation: an invalid probe that cannot be offset gets the mean M of its valid (or already
  dilated) 26-neighbours, for consumers that interpolate without weights (a GPU's trilinear
  filter, three.js's LightProbeGrid); the weighted sampler (cgaprt.render.probe_sampler) skips it.

Depth moments for Chebyshev visibility: per probe an octahedral map (``depth_resolution``^2 texels,
z-up octahedron) of the mean distance to the first hit and its variance over ``depth_rays`` jittered
rays per texel, distances clamped to ``max_distance`` (an escape counts as max_distance).

Layout: probe (ix, iy, iz) sits at ``origin + (i + 0.5) * spacing`` (cell centres of the bounds,
three.js's LightProbeGrid layout) plus its offset; arrays are indexed [ix, iy, iz, ...].
"""

from __future__ import annotations

import json
import os
import time
from contextlib import ExitStack
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import _core
from .._meta import __version__
from ..core import validate
from ..core.conventions import SH_BASIS
from ..core.irradiance import cosine_lobe
from ..core.projection import sphere_samples
from ..core.sh import sh_eval
from ..io import atomic
from ..io.mesh import Mesh, as_mesh_arrays, mesh_hash
from ..io.mesh_checks import prepare
from .bake import bake
from .cluster import check_cluster_arguments
from .probes_cluster import ProbeRunner, open_client

__all__ = [
    "ProbeGrid",
    "ProbeTracer",
    "bake_probes",
    "grid_layout",
    "relight",
    "radiance_irradiance",
    "save_probes",
    "load_probes",
    "octahedral_texel",
    "VALID",
    "OFFSET",
    "DILATED",
    "EMPTY",
    "MAX_PROBES",
]

FORMAT = "cgaprt-probes"
FORMAT_VERSION = 1
VALID, OFFSET, DILATED, EMPTY = 0, 1, 2, 3  # ProbeGrid.state
MAX_PROBES = 1 << 24  # 256^3; the grid's memory is checked against the machine's as well
_CHUNK_RAYS = 1 << 17  # rays per tracing chunk (bounds the gather's temporary arrays)
_PROJECT_VALUES = 1 << 20  # float64 sums of one projection block (8 MB)


@dataclass
class ProbeGrid:
    """A baked probe volume (module docstring). Arrays indexed [ix, iy, iz, ...]."""

    origin: np.ndarray  # (3,) float64: the bounds' low corner (z-up frame)
    spacing: np.ndarray  # (3,) float64: cell size; the bounds are origin + resolution * spacing
    transfer: np.ndarray  # (nx, ny, nz, n^2, n^2) float32: M, radiance_at_probe = M @ L
    backface: np.ndarray  # (nx, ny, nz) float32: back-face fraction where the probe was baked
    state: np.ndarray  # (nx, ny, nz) uint8: VALID, OFFSET, DILATED or EMPTY
    offset: np.ndarray  # (nx, ny, nz, 3) float32: baked position - grid position
    depth: np.ndarray  # (nx, ny, nz, D, D, 2) float16: mean distance, its variance per texel
    info: dict = field(default_factory=dict)

    @property
    def resolution(self) -> tuple[int, int, int]:
        return tuple(int(s) for s in self.transfer.shape[:3])

    @property
    def bands(self) -> int:
        return int(round(np.sqrt(self.transfer.shape[-1])))

    @property
    def max_distance(self) -> float:
        return float(self.info["max_distance"])

    def grid_positions(self) -> np.ndarray:
        """(nx, ny, nz, 3) float64: the probes' grid positions (cell centres)."""
        axes = [
            self.origin[a] + (np.arange(n) + 0.5) * self.spacing[a]
            for a, n in enumerate(self.resolution)
        ]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)

    def positions(self) -> np.ndarray:
        """(nx, ny, nz, 3) float64: where each probe was baked (grid position plus offset)."""
        return self.grid_positions() + self.offset

    def usable(self) -> np.ndarray:
        """(nx, ny, nz) bool: the probes a weighted sampler uses (valid or offset)."""
        return (self.state == VALID) | (self.state == OFFSET)


def grid_layout(lo, hi, resolution=None, spacing=None) -> tuple[np.ndarray, np.ndarray, tuple]:
    """(origin, spacing, resolution) of a grid over the box [lo, hi]: ``resolution`` (nx, ny, nz)
    divides it exactly; ``spacing`` s makes ceil(size / s) cells per axis of exactly s, the box
    grown about its centre to fit."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    if (
        lo.shape != (3,)
        or hi.shape != (3,)
        or not (np.isfinite(lo).all() and np.isfinite(hi).all())
    ):
        raise ValueError("bounds: expected two finite 3-vectors")
    if not np.all(hi > lo):
        raise ValueError(f"bounds: the high corner {hi.tolist()} must exceed the low {lo.tolist()}")
    if (resolution is None) == (spacing is None):
        raise ValueError("give exactly one of resolution and spacing")
    if resolution is not None:
        res = tuple(validate.integer("resolution", int(r), 1, 4096) for r in resolution)
        if len(res) != 3:
            raise ValueError(f"resolution: expected 3 integers, got {len(res)}")
        return lo, (hi - lo) / np.array(res, float), res
    s = validate.number("spacing", spacing, 0.0)
    if s <= 0:
        raise ValueError(f"spacing must be > 0, got {spacing}")
    counts = np.ceil((hi - lo) / s - 1e-9).astype(np.int64)
    if np.any(counts > 4096):
        raise ValueError(f"spacing {s} gives {counts.tolist()} probes per axis (at most 4096)")
    res = tuple(int(max(1, c)) for c in counts)
    centre = (lo + hi) / 2
    size = np.array(res, float) * s
    return centre - size / 2, np.full(3, s), res


def octahedral_texel(dirs: np.ndarray, resolution: int) -> np.ndarray:
    """(N,) int64: the texel (row-major, v * D + u) of unit directions on a z-up octahedral map of
    D x D texels: p = d / |d|_1, the lower half (z < 0) folded as (1 - |y|, 1 - |x|) with x and y's
    signs, uv = (p.xy + 1) / 2."""
    d = np.asarray(dirs, np.float64)
    p = d / np.sum(np.abs(d), axis=-1, keepdims=True)
    x, y = p[..., 0], p[..., 1]
    lower = p[..., 2] < 0
    sx = np.where(x >= 0, 1.0, -1.0)
    sy = np.where(y >= 0, 1.0, -1.0)
    fx = np.where(lower, (1 - np.abs(y)) * sx, x)
    fy = np.where(lower, (1 - np.abs(x)) * sy, y)
    u = np.clip(((fx + 1) * 0.5 * resolution).astype(np.int64), 0, resolution - 1)
    v = np.clip(((fy + 1) * 0.5 * resolution).astype(np.int64), 0, resolution - 1)
    return v * resolution + u


def _octahedral_directions(resolution: int, per_texel: int, seed: int) -> np.ndarray:
    """(D * D * per_texel, 3) unit directions, per_texel jittered in each texel (texel-major)."""
    rng = np.random.default_rng(seed)
    v, u = np.meshgrid(np.arange(resolution), np.arange(resolution), indexing="ij")
    u = np.repeat(u.reshape(-1), per_texel) + rng.random(resolution * resolution * per_texel)
    v = np.repeat(v.reshape(-1), per_texel) + rng.random(resolution * resolution * per_texel)
    fx, fy = u / resolution * 2 - 1, v / resolution * 2 - 1
    fz = 1 - np.abs(fx) - np.abs(fy)
    lower = fz < 0
    x = np.where(lower, (1 - np.abs(fy)) * np.where(fx >= 0, 1.0, -1.0), fx)
    y = np.where(lower, (1 - np.abs(fx)) * np.where(fy >= 0, 1.0, -1.0), fy)
    d = np.stack([x, y, fz], axis=1)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


class ProbeTracer:
    """Traces probe rays in a scene with its surface transfer (the gather of the module docstring).

    prepared: the _core.PreparedMesh the surface transfer was baked on (cgaprt.io.mesh_checks
    prepare); transfer: (V, n^2) per-vertex surface transfer of that mesh."""

    def __init__(
        self, prepared, transfer, samples: int = 512, seed: int = 0, threads: int = 0
    ) -> None:
        self.prepared = prepared
        self.scene = _core.RayScene(prepared)
        self.transfer = np.ascontiguousarray(transfer, dtype=np.float32)
        nn = self.transfer.shape[1]
        self.bands = int(round(np.sqrt(nn)))
        self.threads = int(threads)
        tri = np.asarray(prepared.triangles)
        pos = np.asarray(prepared.positions, np.float64)
        self.triangles = tri
        self.face_normals = np.cross(
            pos[tri[:, 1]] - pos[tri[:, 0]], pos[tri[:, 2]] - pos[tri[:, 0]]
        )
        dirs, weights = sphere_samples(samples, "montecarlo", seed)
        self.dirs = dirs.astype(np.float32)
        self.weights = weights.astype(np.float32)
        self.basis = sh_eval(self.dirs, self.bands)  # (S, n^2) float32
        self.rays = 0

    def _cast(self, origins: np.ndarray, dirs: np.ndarray):
        """Per ray: (prim or -1, t, u, v, front hit, back hit)."""
        o = np.ascontiguousarray(origins, dtype=np.float32)
        d = np.ascontiguousarray(dirs, dtype=np.float32)
        prim, t, u, v = self.scene.intersect(o, d, 0.0, np.inf, self.threads, "stream")
        self.rays += len(o)
        hit = prim >= 0
        facing = np.einsum("ij,ij->i", self.face_normals[np.where(hit, prim, 0)], d)
        front = hit & (facing < 0)
        return prim, t, u, v, front, hit & ~front

    def _project(self, rows: np.ndarray, s: int) -> np.ndarray:
        """(c, n^2, n^2) float32 sum_k w_k Y(d_k) c_k^T of the rays' rows (c * s, n^2), summed in
        float64 over k in sample order, elementwise: no BLAS, whose bits depend on its thread
        count and the CPU's kernels (a Dask worker runs one BLAS thread), so a probe gets the same
        bits wherever and with whichever probes it is baked."""
        nn = rows.shape[1]
        wy = (self.basis * self.weights[:, None]).astype(np.float64)[:, :, None]  # (S, n^2, 1)
        count = len(rows) // s
        per_probe = rows.reshape(count, s, nn)
        out = np.empty((count, nn, nn), np.float32)
        step = max(1, _PROJECT_VALUES // (nn * nn))
        for a in range(0, count, step):
            b = min(count, a + step)
            block = per_probe[a:b].transpose(1, 0, 2).astype(np.float64)  # (S, c, n^2)
            acc = np.zeros((b - a, nn, nn))
            term = np.empty_like(acc)  # reused: no allocation per sample (Dask's malloc settings)
            for k in range(s):
                acc += np.multiply(wy[k], block[k, :, None, :], out=term)
            out[a:b] = acc
        return out

    def _chunks(self, count: int, per_probe: int):
        step = max(1, _CHUNK_RAYS // per_probe)
        for start in range(0, count, step):
            yield start, min(count, start + step)

    def gather(self, positions, light=None):
        """For probes at positions (P, 3): (M (P, n^2, n^2) float32, or with ``light`` (n^2, C)
        the radiance SH (P, n^2, C) summed ray by ray with that light; back-face fraction (P,);
        nearest back-face hit (P,) distance (inf: none) and (P, 3) its direction)."""
        pos = np.asarray(positions, np.float64).reshape(-1, 3)
        s, nn = len(self.dirs), self.basis.shape[1]
        count = len(pos)
        lit = None if light is None else np.asarray(light, np.float32).reshape(nn, -1)
        out = np.zeros((count, nn, nn if lit is None else lit.shape[1]), np.float32)
        backface = np.zeros(count, np.float32)
        near_t = np.full(count, np.inf)
        near_d = np.zeros((count, 3))
        wy = (self.basis * self.weights[:, None]).T.copy()  # (n^2, S)
        for a, b in self._chunks(count, s):
            c = b - a
            origins = np.repeat(pos[a:b], s, axis=0)
            dirs = np.tile(self.dirs, (c, 1))
            prim, t, u, v, front, back = self._cast(origins, dirs)
            rows = np.zeros((c * s, nn), np.float32)  # c_k of every ray
            escaped = prim < 0
            rows[escaped] = np.tile(self.basis, (c, 1))[escaped]
            tri = self.triangles[prim[front]]
            uf, vf = u[front][:, None], v[front][:, None]
            rows[front] = (
                (1 - uf - vf) * self.transfer[tri[:, 0]]
                + uf * self.transfer[tri[:, 1]]
                + vf * self.transfer[tri[:, 2]]
            )
            if lit is None:
                out[a:b] = self._project(rows, s)
            else:  # each ray's radiance first, then projected
                out[a:b] = np.matmul(wy, rows.reshape(c, s, nn) @ lit)
            back = back.reshape(c, s)
            backface[a:b] = back.mean(axis=1)
            tb = np.where(back, t.reshape(c, s), np.inf)
            k = np.argmin(tb, axis=1)
            near_t[a:b] = tb[np.arange(c), k]
            near_d[a:b] = self.dirs[k]
        return out, backface, near_t, near_d

    def depth_moments(
        self, positions, resolution: int, per_texel: int, max_distance: float, seed=0
    ):
        """(P, D, D, 2) float32: mean distance and its variance per octahedral texel."""
        pos = np.asarray(positions, np.float64).reshape(-1, 3)
        dirs = _octahedral_directions(resolution, per_texel, seed).astype(np.float32)
        n = len(dirs)
        out = np.zeros((len(pos), resolution * resolution, 2), np.float32)
        for a, b in self._chunks(len(pos), n):
            c = b - a
            prim, t, *_ = self._cast(np.repeat(pos[a:b], n, axis=0), np.tile(dirs, (c, 1)))
            dist = np.where(prim >= 0, np.minimum(t, max_distance), max_distance)
            dist = dist.astype(np.float64).reshape(c, resolution * resolution, per_texel)
            mean = dist.mean(axis=2)
            out[a:b, :, 0] = mean
            out[a:b, :, 1] = np.maximum(0.0, (dist**2).mean(axis=2) - mean**2)
        return out.reshape(len(pos), resolution, resolution, 2)


@dataclass(frozen=True)
class _PassOptions:
    """What the two passes of a probe bake need besides the tracer (picklable for Dask)."""

    max_backface: float
    nudge: float  # how far past its nearest back-face hit an invalid probe moves
    limit: float  # the longest move
    depth_resolution: int
    depth_rays: int
    max_distance: float
    seed: int


def _depth(tracer: ProbeTracer, positions: np.ndarray, opts: _PassOptions) -> np.ndarray:
    d = opts.depth_resolution
    if len(positions) == 0:
        return np.zeros((0, d, d, 2), np.float32)
    return tracer.depth_moments(positions, d, opts.depth_rays, opts.max_distance, opts.seed)


def first_pass(tracer: ProbeTracer, positions, opts: _PassOptions):
    """Probes at their grid positions (P, 3): (M, back-face fraction, nearest back-face hit
    distance and direction, depth moments (zero for the invalid probes: they may move), rays)."""
    rays = tracer.rays
    m, backface, near_t, near_d = tracer.gather(positions)
    valid = backface <= opts.max_backface
    depth = np.zeros((len(m), opts.depth_resolution, opts.depth_resolution, 2), np.float32)
    depth[valid] = _depth(tracer, positions[valid], opts)
    return m, backface, near_t, near_d, depth, tracer.rays - rays


def second_pass(tracer: ProbeTracer, positions, near_t, near_d, opts: _PassOptions):
    """Invalid probes (grid positions (P, 3) and their nearest back-face hits): the virtual offset,
    just past that hit into the free space in front of it, baked again and kept if valid there.
    Returns (kept (P,) bool, M and back-face fraction of the kept ones, baked positions (P, 3),
    depth moments there, rays)."""
    rays = tracer.rays
    movable = np.flatnonzero(np.isfinite(near_t) & (near_t + opts.nudge <= opts.limit))
    moved = positions[movable] + near_d[movable] * (near_t[movable] + opts.nudge)[:, None]
    nn = tracer.basis.shape[1]
    m, backface = np.zeros((0, nn, nn), np.float32), np.zeros(0, np.float32)
    if len(movable):
        m, backface, _, _ = tracer.gather(moved)
    ok = backface <= opts.max_backface
    kept = np.zeros(len(positions), bool)
    kept[movable[ok]] = True
    baked = np.array(positions, np.float64)
    baked[movable[ok]] = moved[ok]
    depth = _depth(tracer, baked, opts)
    return kept, m[ok], backface[ok], baked, depth, tracer.rays - rays


def _dilate(transfer: np.ndarray, state: np.ndarray, passes: int) -> None:
    """Fills the EMPTY probes (in place) with the mean of their filled 26-neighbours, pass by pass
    (a probe filled in pass k counts as a neighbour from pass k + 1); still EMPTY after
    ``passes``: M = 0."""
    res = state.shape
    for _ in range(passes):
        empty = np.argwhere(state == EMPTY)
        if len(empty) == 0:
            return
        filled = state != EMPTY
        updates = []
        for ix, iy, iz in empty:
            sl = tuple(slice(max(0, i - 1), min(n, i + 2)) for i, n in zip((ix, iy, iz), res))
            mask = filled[sl]
            if mask.any():
                updates.append(((ix, iy, iz), transfer[sl][mask].mean(axis=0)))
        if not updates:
            return
        for idx, m in updates:
            transfer[idx] = m
            state[idx] = DILATED


def bake_probes(
    vertices,
    faces=None,
    normals=None,
    *,
    bounds=None,
    resolution=None,
    spacing=None,
    margin: float = 0.05,
    bands: int = 3,
    samples: int = 512,
    surface_samples: int = 1024,
    bounces: int = 1,
    albedo=1.0,
    seed: int = 0,
    threads: int = 0,
    surface_transfer=None,
    max_backface: float = 0.1,
    max_offset: float = 0.5,
    dilate_passes: int = 4,
    depth_resolution: int = 16,
    depth_rays: int = 4,
    max_distance: float | None = None,
    repair: bool = True,
    progress=False,
    scheduler=None,
    chunk_size: int | None = None,
) -> ProbeGrid:
    """Bakes a probe volume of a scene (module docstring) and returns its ProbeGrid.

    bounds: ((x0, y0, z0), (x1, y1, z1)) in cgaprt's z-up frame; default the mesh's box grown by
    ``margin`` times its diagonal on every side. resolution (nx, ny, nz) or spacing (one of them;
    default resolution 8, 8, 8). samples: SH rays per probe; surface_samples, bounces, albedo: the
    surface bake (cgaprt.bake, interreflected) whose transfer the rays gather, unless
    ``surface_transfer`` (V, n^2) of the same mesh and repair setting is given. max_backface: the
    validity threshold; max_offset: the longest virtual offset in cells (of the smallest spacing);
    dilate_passes: dilation passes; depth_resolution, depth_rays: the octahedral depth map;
    max_distance: the depth clamp (default 2 cell diagonals). scheduler: None bakes here;
    "local[:N]", "tcp://HOST:PORT" or a distributed.Client bake the surface on that cluster
    (cgaprt.bake) and ranges of ``chunk_size`` probes (default automatic) as Dask tasks,
    bit-identical to the local bake (cgaprt.prt.probes_cluster).
    """
    if chunk_size is not None and scheduler is None:
        raise ValueError("chunk_size: only for a bake on a cluster (give scheduler=...)")
    if scheduler is not None:
        check_cluster_arguments(scheduler, chunk_size)
    v, f, n = as_mesh_arrays(vertices, faces, normals)
    bands = validate.bands(bands)
    samples = validate.integer("samples", samples, 1, validate.MAX_SAMPLES)
    bounces = validate.integer("bounces", bounces, 0, validate.MAX_BOUNCES)
    depth_resolution = validate.integer("depth_resolution", depth_resolution, 1, 64)
    depth_rays = validate.integer("depth_rays", depth_rays, 1, 1024)
    dilate_passes = validate.integer("dilate_passes", dilate_passes, 0, 1 << 16)
    max_backface = validate.number("max_backface", max_backface, 0.0, 1.0)
    max_offset = validate.number("max_offset", max_offset, 0.0)
    margin = validate.number("margin", margin, 0.0)
    threads = validate.threads(threads)
    if bounds is None:
        lo, hi = v.min(axis=0).astype(float), v.max(axis=0).astype(float)
        pad = margin * float(np.linalg.norm(hi - lo))
        lo, hi = lo - pad, hi + pad
        hi = np.maximum(hi, lo + 1e-6)  # a flat mesh still gets a box
    else:
        lo, hi = (np.asarray(b, float) for b in bounds)
    if resolution is None and spacing is None:
        resolution = (8, 8, 8)
    origin, step, res = grid_layout(lo, hi, resolution, spacing)
    count = int(np.prod(res))
    if count > MAX_PROBES:
        raise ValueError(f"resolution: {res} is {count} probes (at most {MAX_PROBES})")
    nn = bands * bands
    validate.memory(
        "bake_probes",
        count * (nn * nn * 4 + depth_resolution**2 * 4 + 32),
        f"{count} probes at {bands} bands",
    )
    if max_distance is None:
        max_distance = 2.0 * float(np.linalg.norm(step))
    max_distance = validate.number("max_distance", max_distance, 0.0)

    start = time.perf_counter()
    surface_cluster = None
    with ExitStack() as stack:
        client = None
        if scheduler is not None:
            client, threads = stack.enter_context(open_client(scheduler, threads))
        if surface_transfer is None:
            surface = bake(
                v, f, n, bands=bands, mode="interreflected", samples=surface_samples,
                bounces=bounces, albedo=albedo, seed=seed, threads=threads, progress=progress,
                repair=repair, scheduler=client, return_info=client is not None,
            )  # fmt: skip
            if client is not None:
                surface_cluster, surface = surface.info["cluster"], surface.coeffs
        else:
            surface = np.asarray(surface_transfer, np.float32)
            if surface.shape != (len(v), nn):
                raise ValueError(
                    f"surface_transfer: expected shape {(len(v), nn)}, got {surface.shape}"
                )
        surface_seconds = time.perf_counter() - start
        _, prepared = prepare(v, f, n, repair=repair)
        opts = _PassOptions(
            max_backface=max_backface,
            nudge=0.05 * float(step.min()),
            limit=max_offset * float(step.min()),
            depth_resolution=depth_resolution,
            depth_rays=depth_rays,
            max_distance=max_distance,
            seed=seed,
        )
        tracer_args = dict(prepared=prepared, transfer=surface, samples=samples, seed=seed)
        if client is None:
            tracer = ProbeTracer(**tracer_args, threads=threads)
            passes = (
                lambda pos: first_pass(tracer, pos, opts),
                lambda pos, t, d: second_pass(tracer, pos, t, d, opts),
            )
        else:
            runner = ProbeRunner(
                client, tracer_args, threads, opts, chunk_size, scheduler,
                (ProbeTracer, first_pass, second_pass),
            )  # fmt: skip
            stack.enter_context(runner)
            passes = (runner.first_pass, runner.second_pass)

        grid = ProbeGrid(
            origin=origin,
            spacing=step,
            transfer=np.zeros(res + (nn, nn), np.float32),
            backface=np.zeros(res, np.float32),
            state=np.zeros(res, np.uint8),
            offset=np.zeros(res + (3,), np.float32),
            depth=np.zeros(res + (depth_resolution, depth_resolution, 2), np.float16),
            info={},
        )
        gpos = grid.grid_positions().reshape(-1, 3)
        transfer = grid.transfer.reshape(count, nn, nn)
        transfer[:], backface, near_t, near_d, depth, rays = passes[0](gpos)
        state = np.full(count, VALID, np.uint8)
        bad = np.flatnonzero(backface > max_backface)
        state[bad] = EMPTY
        bake_pos = gpos.copy()
        if len(bad):
            kept, m2, backface2, baked, depth[bad], rays2 = passes[1](
                gpos[bad], near_t[bad], near_d[bad]
            )
            rays += rays2
            keep = bad[kept]
            transfer[keep] = m2
            backface[keep] = backface2
            bake_pos[bad] = baked
            state[keep] = OFFSET
        state3 = state.reshape(res)
        _dilate(grid.transfer, state3, dilate_passes)
        grid.depth[:] = depth.reshape(grid.depth.shape).astype(np.float16)
        grid.backface[:] = backface.reshape(res)
        grid.state[:] = state3
        grid.offset[:] = (bake_pos - gpos).reshape(res + (3,))
    grid.info = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "cgaprt_version": __version__,
        "bands": bands,
        "cs_phase": False,
        "sh_basis": SH_BASIS,
        "normalization": "radiance SH at a probe = transfer[ix, iy, iz] @ L (distant light L)",
        "resolution": list(res),
        "samples": samples,
        "surface_samples": surface_samples if surface_transfer is None else None,
        "bounces": bounces,
        "albedo": albedo if np.ndim(albedo) == 0 else "per-vertex",
        "seed": seed,
        "max_backface": max_backface,
        "max_offset": max_offset,
        "dilate_passes": dilate_passes,
        "depth_resolution": depth_resolution,
        "depth_rays": depth_rays,
        "max_distance": max_distance,
        "mesh_hash": mesh_hash(v, f),
        "mesh_up": vertices.up if isinstance(vertices, Mesh) else "z",
        "probe_rays": int(rays),
        "surface_seconds": surface_seconds,
        "seconds": time.perf_counter() - start,
        "states": {
            name: int(np.count_nonzero(state == code))
            for name, code in (
                ("valid", VALID),
                ("offset", OFFSET),
                ("dilated", DILATED),
                ("empty", EMPTY),
            )
        },  # fmt: skip
    }
    if scheduler is not None:
        grid.info["cluster"] = runner.info(surface_cluster)
    return grid


def relight(
    grid: ProbeGrid | np.ndarray, light, out: np.ndarray | None = None, threads: int = 0
) -> np.ndarray:
    """Radiance SH of every probe under the light L (n^2,) or RGB (n^2, 3): M @ L for each probe in
    float32, the three channels sharing M, by the generated kernel (specs/probe_relight.cga;
    ``threads`` 0: all cores). Returns (nx, ny, nz, n^2, C) float32 (C = 1 for a scalar light), or
    writes ``out`` (float32, C-contiguous, that shape). Rotating the light first (cgaprt.rotate)
    gives M (R L)."""
    m = grid.transfer if isinstance(grid, ProbeGrid) else np.asarray(grid)
    if m.ndim < 2 or m.shape[-1] != m.shape[-2]:
        raise ValueError(f"transfer: expected shape (..., n^2, n^2), got {m.shape}")
    nn = m.shape[-1]
    lit = np.asarray(light, np.float32)
    if lit.shape not in ((nn,), (nn, 1), (nn, 3)):
        raise ValueError(f"light: expected shape ({nn},) or ({nn}, 3), got {lit.shape}")
    channels = 3 if lit.shape == (nn, 3) else 1
    shape = m.shape[:-1] + (channels,)
    if out is not None and (out.shape != shape or out.dtype != np.float32):
        raise ValueError(
            f"out: expected a float32 array of shape {shape}, got {out.dtype} {out.shape}"
        )
    rgb = np.ascontiguousarray(np.broadcast_to(lit.reshape(nn, -1), (nn, 3)))
    m32 = np.ascontiguousarray(m, np.float32)
    threads = validate.threads(threads)
    if channels == 3 and out is not None and out.flags.c_contiguous:
        _core.probe_relight(m32, rgb, out, threads)
        return out
    res = np.empty(m.shape[:-1] + (3,), np.float32)
    _core.probe_relight(m32, rgb, res, threads)
    if out is None:
        return res if channels == 3 else res[..., :1].copy()
    out[...] = res[..., :channels]
    return out


def radiance_irradiance(radiance: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Irradiance E(n) = sum_lm A_l L_lm Y_lm(n) of radiance SH (N, n^2, C) at unit normals (N, 3)
    (cgaprt.core.irradiance's A_l; no albedo, no 1/pi): (N, C)."""
    nn = radiance.shape[-2]
    bands = int(round(np.sqrt(nn)))
    a = np.repeat(cosine_lobe(bands), 2 * np.arange(bands) + 1)
    y = sh_eval(np.asarray(normals, np.float64), bands)
    return np.einsum("ni,nic->nc", y * a, np.asarray(radiance, np.float64))


def save_probes(path, grid: ProbeGrid) -> Path:
    """Writes the grid to an .npz atomically (arrays as ProbeGrid names them, plus ``metadata``)."""
    path = Path(os.fspath(path))
    meta = dict(grid.info)
    meta["origin"] = [float(x) for x in grid.origin]
    meta["spacing"] = [float(x) for x in grid.spacing]
    arrays = {
        "transfer": grid.transfer,
        "backface": grid.backface,
        "state": grid.state,
        "offset": grid.offset,
        "depth": grid.depth,
        "metadata": np.array(json.dumps(meta, sort_keys=True, allow_nan=False)),
    }

    def write(tmp: Path) -> None:
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)

    atomic.write_with(path, write)
    return path


def load_probes(path) -> ProbeGrid:
    """Reads a probe file written by save_probes (shapes checked against each other)."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"probe file {p!r} does not exist")
    with np.load(p, allow_pickle=False) as z:
        try:
            meta = json.loads(str(z["metadata"]))
            arrays = {
                k: np.asarray(z[k]) for k in ("transfer", "backface", "state", "offset", "depth")
            }
        except (KeyError, ValueError) as exc:
            raise ValueError(f"probe file {p!r}: not a cgaprt probe file ({exc})") from None
    if meta.get("format") != FORMAT:
        raise ValueError(f"probe file {p!r}: format is {meta.get('format')!r}, not {FORMAT!r}")
    res = arrays["transfer"].shape[:3]
    if arrays["transfer"].ndim != 5 or any(arrays[k].shape[:3] != res for k in arrays):
        raise ValueError(f"probe file {p!r}: arrays of inconsistent shapes")
    return ProbeGrid(
        origin=np.asarray(meta["origin"], float),
        spacing=np.asarray(meta["spacing"], float),
        info=meta,
        **arrays,
    )
