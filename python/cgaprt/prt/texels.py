"""Per-texel transfer: relightable SH lightmaps (the transfer of cgaprt.prt.bake, stored per texel
of a UV atlas instead of per vertex, so a low-poly mesh keeps its shadows).

Definition: texel t of the atlas (cgaprt.io.uv_atlas) has a sample point p_t on the surface, the
centre of the texel mapped through the triangle that covers it (clamped into that triangle for
texels that straddle its edge), with the shading normal N_t interpolated there, and

    T_t[i] = (rho_t / pi) * sum_j V_t(w_j) max(N_t . w_j, 0) Y_i(w_j) w_j   (+ bounces)

over the stratified sample set ``cgaprt.sphere_samples(samples, "montecarlo", seed)`` (directions
w_j, weights 4 pi / samples), the same set for every texel, as the per-vertex bake. Shading is the
bilinear lookup of T at a surface point's UV times the light: ``shade_texels``.

- Rays start at p_t + ray_offset * E_t (E_t the bake's offset normals interpolated; ray_offset
  defaults to 1e-4 times the bounding-box diagonal, as ``info["ray_offset"]`` of cgaprt.bake),
  cast through cgaprt's Embree scene (``_core.RayScene.intersect``) in chunks.
- ``interreflected``: each bounce adds, for every ray that hits a triangle's front (or either side
  of an open surface), (rho_t / pi) max(N_t . w, 0) w_j times the previous bounce's transfer read
  at the hit point's UV (bilinear, from the dilated texture); the back of a closed surface gives
  nothing.
- Texels inside geometry (more than half of their rays hit the back of a closed surface: a ground
  texel under a box, a wall's texel straddling a corner) are moved to the nearest free point
  within about a texel along the surface (rays in the tangent plane and along the normal, past the
  first back face they cross) and baked again; those still inside are dropped and filled from
  their neighbours like the gutters.
- Gutters: the empty texels around every chart are filled from their neighbours (padding + 2
  rings, cgaprt.io.uv_atlas.dilate), so bilinear filtering never reads an empty texel.

Colour: the albedo rho_t is interpolated from a number, an RGB triple, or per-vertex values (V,)
or (V, 3), times a base colour texture sampled at the texel's point (``base_colour``,
cgaprt.io.base_colour). When its three channels are equal everywhere (float32 values compared
exactly) the transfer has one channel; otherwise it is (H, W, n^2, 3): channel c is the bake with
albedo rho[:, c] (T is linear in the receiving texel's albedo, so the rays are cast once and every
channel scales the same rows; a bounce reads the three channels' textures at once).

Storage (``save_texels``, an .npz): ``transfer`` (H, W, n^2) or (H, W, n^2, 3) float16 (default)
or float32, or uint8 / uint16 with per-coefficient ``scale`` and ``bias`` ((n^2,) or (n^2, 3);
value = q * scale + bias; the error is
measured and recorded in the metadata); ``coverage`` (H, W) uint8 (COVERAGE names the values);
``uvs`` (F, 3, 2) float32 per-corner atlas UVs; ``metadata`` a JSON object (format
"cgaprt-texel-transfer"). docs/texels.md has the details.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import _core
from .._meta import __version__
from ..core import validate
from ..core.conventions import SH_BASIS
from ..core.projection import sphere_samples
from ..core.sh import sh_eval
from ..io import atomic
from ..io.mesh import Mesh, as_mesh_arrays, mesh_hash
from ..io.mesh_checks import prepare
from ..io.uv_atlas import UVAtlas, dilate, generate_atlas, rasterise
from .cluster import check_cluster_arguments
from .texels_cluster import bake_texels_on_cluster

__all__ = [
    "TexelTransfer",
    "bake_texels",
    "texel_samples",
    "sample_bilinear",
    "shade_texels",
    "save_texels",
    "load_texels",
    "quantize",
    "COVERAGE",
    "FORMAT",
]

FORMAT = "cgaprt-texel-transfer"
FORMAT_VERSION = 1
MODES = ("unshadowed", "shadowed", "interreflected")
# coverage values: what each texel of the texture holds
COVERAGE = {"empty": 0, "gutter": 1, "baked": 2, "moved": 3, "inside": 4}
INSIDE_FRACTION = 0.5  # more than this share of a texel's rays on back faces: inside geometry
STORE_DTYPES = ("float16", "float32")
_PROJECT_VALUES = 1 << 22  # float64 values of a chunk's projection (32 MB)


@dataclass(frozen=True, eq=False)
class TexelSamples:
    """The sample point of every covered texel: flat texel index (row * width + column), its
    face, barycentrics in that face, position, unit shading normal, ray-offset direction and the
    world-space size of one texel there."""

    texel: np.ndarray
    face: np.ndarray
    bary: np.ndarray
    position: np.ndarray
    normal: np.ndarray
    offset_normal: np.ndarray
    footprint: np.ndarray


@dataclass(frozen=True, eq=False)
class TexelTransfer:
    """A texel bake: ``coeffs`` (H, W, n^2) float32, or (H, W, n^2, 3) for an RGB albedo (gutters
    filled), ``coverage`` (H, W) uint8 (COVERAGE), the atlas and the metadata."""

    coeffs: np.ndarray
    coverage: np.ndarray
    atlas: UVAtlas
    info: dict = field(default_factory=dict)

    @property
    def bands(self) -> int:
        return int(math.isqrt(self.coeffs.shape[2]))

    @property
    def channels(self) -> int:
        return 1 if self.coeffs.ndim == 3 else int(self.coeffs.shape[3])

    def uv_at(self, faces_of_points, bary) -> np.ndarray:
        """UVs (K, 2) of surface points given by face index (K,) and barycentrics (K, 3)."""
        return np.einsum("kc,kcd->kd", bary, self.atlas.uvs[np.asarray(faces_of_points)])

    def shade(self, uv, light) -> np.ndarray:
        return shade_texels(self, uv, light)


def _unit(a: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(a, axis=-1, keepdims=True)
    return a / np.where(n > 0, n, 1.0)


def texel_samples(
    vertices, faces, normals, offset_normals, atlas: UVAtlas, skip_faces=None, reach: float = 1.0
):
    """The sample points of the atlas's covered texels (cgaprt.io.uv_atlas.rasterise; reach 1.0:
    every texel a bilinear lookup inside a triangle reads is baked at its nearest point of that
    triangle, not only those its square touches)."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    texel, face, bary = rasterise(atlas, skip_faces=skip_faces, reach=reach)
    corners = f[face]
    pos = np.einsum("kc,kcd->kd", bary, v[corners])
    # the normal of a texel outside its triangle continues the triangle's normal field linearly
    # (the barycentrics of the texel centre itself, not clamped): bilinear lookups at the edge
    # then see the same normals from both sides of a UV seam (the position stays clamped, so
    # rays start on the surface)
    raw = _plane_barycentric(atlas, face, texel)
    nrm = _unit(np.einsum("kc,kcd->kd", raw, np.asarray(normals, np.float64)[corners]))
    off = _unit(np.einsum("kc,kcd->kd", bary, np.asarray(offset_normals, np.float64)[corners]))
    tri = v[f]
    geo = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area3 = 0.5 * np.linalg.norm(geo, axis=1)
    uvt = atlas.uvs.astype(np.float64) * [atlas.width, atlas.height]
    e1, e2 = uvt[:, 1] - uvt[:, 0], uvt[:, 2] - uvt[:, 0]
    area_uv = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    scale = np.sqrt(area3 / np.maximum(area_uv, 1e-300))  # world length per texel
    # a zero or backwards interpolated normal (a fold): the face's own normal instead
    g = _unit(geo[face])
    bad = (nrm * g).sum(1) <= 1e-3
    nrm[bad] = g[bad]
    bad = (off * g).sum(1) <= 1e-3
    off[bad] = g[bad]
    return TexelSamples(texel, face, bary, pos, nrm, off, scale[face])


def _plane_barycentric(atlas: UVAtlas, face: np.ndarray, texel: np.ndarray) -> np.ndarray:
    """Barycentrics (K, 3) of texel centres in their face's UV triangle, not clamped (limited to
    [-1, 2] so a sliver's far texel does not extrapolate wildly)."""
    w = atlas.width
    c = np.stack([texel % w + 0.5, texel // w + 0.5], axis=1)
    tri = atlas.uvs[face].astype(np.float64) * [atlas.width, atlas.height]
    a, b, d = tri[:, 0], tri[:, 1], tri[:, 2]
    e1, e2, q = b - a, d - a, c - a
    den = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    den = np.where(den != 0, den, 1.0)
    l1 = (q[:, 0] * e2[:, 1] - q[:, 1] * e2[:, 0]) / den
    l2 = (e1[:, 0] * q[:, 1] - e1[:, 1] * q[:, 0]) / den
    return np.clip(np.stack([1 - l1 - l2, l1, l2], axis=1), -1.0, 2.0)


class _Tracer:
    """Rays of the texel bake through cgaprt's Embree scene, in chunks of about `chunk_rays`.
    Every texel's values come from elementwise numpy and per-row reductions of its own rays only
    (no matrix products: BLAS picks kernels by the number of rows, so a texel's bits would depend
    on how many texels share its chunk), so a range of texels bakes to the same bits alone."""

    def __init__(self, prepared, vertices, faces, uvs, sample_set, offset, threads, chunk):
        self.scene = _core.RayScene(prepared)
        pos = np.asarray(prepared.positions, dtype=np.float64)
        tri = np.asarray(prepared.triangles, dtype=np.int64)
        self.tri_pos = pos[tri]
        self.tri_normal = _unit(
            np.cross(
                self.tri_pos[:, 1] - self.tri_pos[:, 0], self.tri_pos[:, 2] - self.tri_pos[:, 0]
            )
        )
        self.two_sided = np.asarray(prepared.two_sided, dtype=bool)
        self.face_ids = np.asarray(prepared.face_ids, dtype=np.int64)
        self.vertices = np.asarray(vertices, dtype=np.float64)
        self.faces = np.asarray(faces, dtype=np.int64)
        self.uvs = np.asarray(uvs, dtype=np.float64)
        self.dirs, self.weights, self.Y = sample_set
        self.dirs32 = self.dirs.astype(np.float32)
        self.offset = offset
        self.threads = threads
        half = max(1, len(self.dirs) // 2)
        # the projection holds (rays, n^2) float64: at most _PROJECT_VALUES of them per chunk
        self.chunk = max(1, min(chunk, _PROJECT_VALUES // self.Y.shape[1]) // half)

    def _cos(self, normal):
        """(K, S) N . w_j, elementwise (the same bits whatever K)."""
        d = self.dirs
        return normal[:, 0:1] * d[:, 0] + normal[:, 1:2] * d[:, 1] + normal[:, 2:3] * d[:, 2]

    def _project(self, rows, cols, wgt, k):
        """(K, n^2) sum_j wgt Y(w_j) over each row's entries (rows sorted, cols ascending)."""
        out = np.zeros((k, self.Y.shape[1]))
        if len(rows):
            starts = np.flatnonzero(np.r_[True, rows[1:] != rows[:-1]])
            out[rows[starts]] = np.add.reduceat(wgt[:, None] * self.Y[cols], starts, axis=0)
        return out

    def _hit_faces_bary(self, prim, org, d, t):
        """Input face and barycentrics of hit points (the faces as given, not as prepared)."""
        face = self.face_ids[prim]
        p = org + t[:, None] * d
        tri = self.vertices[self.faces[face]]
        a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
        v0, v1, v2 = b - a, c - a, p - a
        d00, d01, d11 = (v0 * v0).sum(1), (v0 * v1).sum(1), (v1 * v1).sum(1)
        d20, d21 = (v2 * v0).sum(1), (v2 * v1).sum(1)
        den = d00 * d11 - d01 * d01
        den = np.where(den != 0, den, 1.0)
        l1 = (d11 * d20 - d01 * d21) / den
        l2 = (d00 * d21 - d01 * d20) / den
        bary = np.clip(np.stack([1 - l1 - l2, l1, l2], axis=1), 0.0, 1.0)
        bary /= np.maximum(bary.sum(1, keepdims=True), 1e-12)
        return face, bary

    def cast(self, position, normal, offset_normal, visibility: bool, want_hits: bool):
        """(T0 (K, n^2) without rho / pi, inside fraction (K,), hits or None, rays cast): hits are
        (row, weight, face, barycentrics) of the rays that see a lit side of a surface."""
        k = len(position)
        out = np.zeros((k, self.Y.shape[1]))
        inside = np.zeros(k)
        hits = []
        rays = 0
        for s in range(0, k, self.chunk):
            e = min(k, s + self.chunk)
            cos = self._cos(normal[s:e])
            rows, cols = np.nonzero(cos > 0)
            wgt = self.weights[cols] * cos[rows, cols]
            if not visibility:
                out[s:e] = self._project(rows, cols, wgt, e - s)
                continue
            org = (position[s:e] + self.offset * offset_normal[s:e])[rows]
            d = self.dirs[cols]
            prim, t, _, _ = self.scene.intersect(
                org.astype(np.float32), self.dirs32[cols], 0.0, np.inf, self.threads, "stream"
            )
            rays += len(rows)
            hit = prim >= 0
            miss = ~hit
            out[s:e] = self._project(rows[miss], cols[miss], wgt[miss], e - s)
            hp = prim[hit]
            back = (d[hit] * self.tri_normal[hp]).sum(1) > 0
            closed_back = back & ~self.two_sided[hp]
            n_rays = np.bincount(rows, minlength=e - s)
            n_in = np.bincount(rows[hit][closed_back], minlength=e - s)
            inside[s:e] = n_in / np.maximum(n_rays, 1)
            if want_hits:
                lit = ~closed_back
                face, bary = self._hit_faces_bary(
                    hp[lit], org[hit][lit], d[hit][lit], t[hit][lit].astype(np.float64)
                )
                hits.append((rows[hit][lit] + s, wgt[hit][lit], face, bary))
        if not want_hits:
            return out, inside, None, rays
        if hits:
            merged = tuple(np.concatenate([h[i] for h in hits]) for i in range(4))
        else:
            merged = (np.zeros(0, np.int64), np.zeros(0), np.zeros(0, np.int64), np.zeros((0, 3)))
        return out, inside, merged, rays

    def relocate(self, position, normal, footprint):
        """New sample points for texels inside geometry: the nearest point within about a texel,
        along 8 tangent directions and the normal, just past the first back face crossed; (new
        positions, moved (K,) bool, rays cast)."""
        k = len(position)
        helper = np.where(np.abs(normal[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
        t1 = _unit(np.cross(normal, helper))
        t2 = np.cross(normal, t1)
        ang = np.arange(8) * (np.pi / 4)
        dirs = np.cos(ang)[None, :, None] * t1[:, None] + np.sin(ang)[None, :, None] * t2[:, None]
        dirs = np.concatenate([dirs, normal[:, None]], axis=1)  # (K, 9, 3)
        org = np.repeat(position + self.offset * normal, 9, axis=0)
        d = dirs.reshape(-1, 3)
        reach = 1.5 * np.repeat(footprint, 9)
        prim, t, _, _ = self.scene.intersect(
            org.astype(np.float32), d.astype(np.float32), 0.0, np.inf, self.threads, "stream"
        )
        t = t.astype(np.float64)
        ok = prim >= 0
        ok[ok] &= (d[ok] * self.tri_normal[prim[ok]]).sum(1) > 0  # leaving through a back face
        ok &= t <= reach
        t = np.where(ok, t, np.inf).reshape(k, 9)
        best = np.argmin(t, axis=1)
        tb = t[np.arange(k), best]
        moved = np.isfinite(tb)
        step = tb + 2 * self.offset + 0.05 * footprint
        new = position + np.where(moved, step, 0.0)[:, None] * dirs[np.arange(k), best]
        return new, moved, len(org)

    def direct(self, samples: TexelSamples, begin: int, end: int, visibility, want_hits):
        """Pass 0 of texels [begin, end) of ``samples``, texels inside geometry moved and cast
        again: (T0 (K, n^2) without rho / pi, inside (K,) bool, moved (K,) bool, hits or None,
        rays cast); hits are (row from begin, weight, UV of the hit point) sorted by row."""
        sl = slice(begin, end)
        position, normal, off = (
            samples.position[sl].copy(),
            samples.normal[sl],
            samples.offset_normal[sl],
        )
        t0, inside_frac, hits, rays = self.cast(position, normal, off, visibility, want_hits)
        moved = np.zeros(len(position), dtype=bool)
        inside = inside_frac > INSIDE_FRACTION
        if inside.any():
            idx = np.flatnonzero(inside)
            new, ok, n = self.relocate(position[idx], normal[idx], samples.footprint[sl][idx])
            rays += n
            idx = idx[ok]
            if len(idx):
                position[idx] = new[ok]
                t_new, frac_new, hits_new, n = self.cast(
                    position[idx], normal[idx], off[idx], visibility, want_hits
                )
                rays += n
                t0[idx] = t_new
                inside_frac[idx] = frac_new
                moved[idx] = True
                if want_hits:
                    keep = ~moved[hits[0]]
                    rows = np.concatenate([hits[0][keep], idx[hits_new[0]]])
                    order = np.argsort(rows, kind="stable")
                    hits = tuple(
                        np.concatenate([a[keep], b])[order] for a, b in zip(hits[1:], hits_new[1:])
                    )
                    hits = (rows[order],) + hits
            inside = inside_frac > INSIDE_FRACTION
        if want_hits:
            rows, wgt, face, bary = hits
            corner = self.uvs[face]  # (H, 3, 2): the hit's UV, elementwise as above
            uv = (
                bary[:, 0:1] * corner[:, 0]
                + bary[:, 1:2] * corner[:, 1]
                + bary[:, 2:3] * corner[:, 2]
            )
            hits = (rows, wgt, uv)
        return t0, inside, moved, hits, rays


def bounce_rows(texture: np.ndarray, hits, count: int) -> np.ndarray:
    """(count, n^2): the sum over each texel's hits of weight x the texture (H, W, n^2) read
    bilinearly at the hit's UV, without rho / pi; hits as _Tracer.direct returns them."""
    rows, wgt, uv = hits
    out = np.zeros((count, texture.shape[-1]))
    if not len(rows):
        return out
    starts = np.flatnonzero(np.r_[True, rows[1:] != rows[:-1]])
    # blocks of whole texels of about `step` hits: each texel's sum is the same, the lookup's
    # temporaries stay bounded
    step = max(1, _PROJECT_VALUES // texture.shape[-1])
    marks = np.arange(0, len(rows), step)
    blocks = np.unique(starts[np.searchsorted(starts, marks, side="right") - 1])
    for a, b in zip(blocks, np.r_[blocks[1:], len(rows)]):
        seg = starts[(starts >= a) & (starts < b)]
        gathered = sample_bilinear(texture, uv[a:b]) * wgt[a:b, None]
        out[rows[seg]] = np.add.reduceat(gathered, seg - a, axis=0)
    return out


def sample_set(samples: int, *, bands: int, seed: int):
    """(directions (S, 3), weights (S,), Y (S, n^2)): the one sample set of every texel."""
    dirs, weights = sphere_samples(samples, "montecarlo", seed)
    return dirs, weights, sh_eval(dirs, bands)


def sample_bilinear(texture: np.ndarray, uv) -> np.ndarray:
    """Bilinear lookup of texture (H, W, ...) at uv (K, 2) -> (K, ...), as a GL sampler with
    clamp-to-edge: texel centres at ((i + 0.5) / W, (j + 0.5) / H), row j at v
    (cgaprt.io.uv_atlas)."""
    tex = np.asarray(texture)
    h, w = tex.shape[:2]
    if tex.ndim != 3:
        flat = sample_bilinear(tex.reshape(h, w, -1), uv)
        return flat.reshape((len(flat),) + tex.shape[2:])
    uv = np.asarray(uv, dtype=np.float64)
    x = uv[:, 0] * w - 0.5
    y = uv[:, 1] * h - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    x0, y0 = x0.astype(np.int64), y0.astype(np.int64)
    xa, xb = np.clip(x0, 0, w - 1), np.clip(x0 + 1, 0, w - 1)
    ya, yb = np.clip(y0, 0, h - 1), np.clip(y0 + 1, 0, h - 1)
    t = tex.astype(np.float64, copy=False)
    return (
        (1 - fx) * (1 - fy) * t[ya, xa]
        + fx * (1 - fy) * t[ya, xb]
        + (1 - fx) * fy * t[yb, xa]
        + fx * fy * t[yb, xb]
    )


def shade_texels(transfer: TexelTransfer, uv, light) -> np.ndarray:
    """The exit radiance at surface points of UV uv (K, 2): the bilinear lookup of the transfer
    texture times the light's SH coefficients (n^2,) -> (K,), or (n^2, 3) -> (K, 3) RGB; an RGB
    transfer gives (K, 3) either way, channel c dotted with the light's channel c (the Python
    reference of the generated GLSL lookup, generated/glsl/texel_transfer.glsl)."""
    light = np.asarray(light, dtype=np.float64)
    n2 = transfer.coeffs.shape[2]
    if light.shape[0] != n2:
        raise ValueError(f"light: {light.shape[0]} coefficients, the texels have {n2}")
    t = sample_bilinear(transfer.coeffs, uv)
    if t.ndim == 2:
        return t @ light
    if light.ndim == 1:
        return np.einsum("kic,i->kc", t, light)
    return np.einsum("kic,ic->kc", t, light)


def _vertex_albedo(albedo, vertex_count: int):
    """((V,) or (V, 3) float64 albedo, its metadata entry) of bake_texels's albedo argument: an
    RGB albedo whose channels are equal (exactly) becomes one channel, so it bakes what the number
    or the (V,) array bakes."""
    a = np.asarray(albedo)
    if a.dtype.kind not in "biuf":
        raise ValueError(f"albedo: expected numbers, got {a.dtype} {a.shape}")
    a = a.astype(np.float64)
    shapes = ((), (vertex_count,), (3,), (vertex_count, 3))
    if a.shape not in shapes:
        raise ValueError(
            f"albedo: expected a number or shape ({vertex_count},), (3,) or ({vertex_count}, 3), "
            f"got {a.shape}"
        )
    if not (np.isfinite(a).all() and (a >= 0).all()):
        raise ValueError("albedo: must be finite and >= 0")
    if a.ndim == 0:
        return np.full(vertex_count, float(a)), float(a)
    if a.shape == (vertex_count,):  # per-vertex grey (also for a 3-vertex mesh)
        return a, "per-vertex"
    rgb = np.ascontiguousarray(np.broadcast_to(a, (vertex_count, 3)))
    grey = np.array_equal(rgb[:, 0], rgb[:, 1]) and np.array_equal(rgb[:, 0], rgb[:, 2])
    if a.shape == (3,):
        return (rgb[:, 0].copy(), float(a[0])) if grey else (rgb, [float(x) for x in a])
    return (rgb[:, 0].copy(), "per-vertex") if grey else (rgb, "per-vertex RGB")


def _texel_albedo(rho_v: np.ndarray, faces: np.ndarray, s: TexelSamples, base_colour):
    """The albedo at every texel's sample point: (K,) or (K, 3) (the latter only where some texel's
    channels differ), the vertex albedo interpolated times the base colour texture there."""
    corners = faces[s.face]
    if rho_v.ndim == 1:
        rho = np.einsum("kc,kc->k", s.bary, rho_v[corners])
    else:
        rho = np.einsum("kc,kcd->kd", s.bary, rho_v[corners])
    if base_colour is not None:
        rho = (rho[:, None] if rho.ndim == 1 else rho) * base_colour.at(s.face, s.bary)
    if (
        rho.ndim == 2
        and np.array_equal(rho[:, 0], rho[:, 1])
        and np.array_equal(rho[:, 0], rho[:, 2])
    ):
        rho = rho[:, 0].copy()
    return rho


def _fill(tex_flat, filled_flat, shape, rings):
    h, w = shape
    tex, mask = dilate(tex_flat.reshape(h, w, -1), filled_flat.reshape(h, w), rings)
    return tex, mask


def bake_texels(
    vertices,
    faces=None,
    normals=None,
    *,
    atlas: UVAtlas | None = None,
    atlas_size: int | None = None,
    texel_density: float | None = None,
    padding: int = 2,
    bands: int = 3,
    mode: str = "shadowed",
    samples: int = 256,
    bounces: int = 1,
    albedo=1.0,
    base_colour=None,
    seed: int = 0,
    threads: int = 0,
    ray_offset: float | None = None,
    repair: bool = True,
    chunk_rays: int = 1 << 20,
    scheduler=None,
    chunk_size: int | None = None,
) -> TexelTransfer:
    """Bakes per-texel transfer (the module docstring has the definition). vertices: (V, 3) or a
    cgaprt.Mesh (then omit faces). atlas: a cgaprt.io.uv_atlas.UVAtlas (the mesh's own UVs,
    choose_atlas), or None for an xatlas atlas of ``atlas_size`` / ``texel_density`` with
    ``padding``. bands, mode ("unshadowed", "shadowed", "interreflected"), samples, bounces, seed,
    threads and ray_offset as cgaprt.bake; albedo: a number, an RGB triple, or a (V,) or (V, 3)
    array (interpolated); base_colour: None or a cgaprt.io.base_colour.BaseColour (textures
    sampled per texel, multiplying the albedo). A colour that is not grey gives the RGB transfer
    (H, W, n^2, 3) (module docstring). scheduler: None bakes here; "local[:N]",
    "tcp://HOST:PORT" or a distributed.Client bake ranges of ``chunk_size`` texels (default
    automatic) as Dask tasks, bit-identical to the local bake (cgaprt.prt.texels_cluster)."""
    t_start = time.perf_counter()
    if chunk_size is not None and scheduler is None:
        raise ValueError("chunk_size: only for a bake on a cluster (give scheduler=...)")
    if scheduler is not None:
        check_cluster_arguments(scheduler, chunk_size)
    mesh_up = vertices.up if isinstance(vertices, Mesh) else "z"
    v, f, n = as_mesh_arrays(vertices, faces, normals)
    if mode not in MODES:
        raise ValueError(f"mode: {mode!r} is not one of {MODES}")
    bands = validate.bands(bands)
    samples = validate.integer("samples", samples, 1, validate.MAX_SAMPLES)
    bounces = validate.integer("bounces", bounces, 0, validate.MAX_BOUNCES)
    seed = validate.integer("seed", seed, 0, 2**64 - 1)
    threads = validate.threads(threads)
    rho_v, albedo_info = _vertex_albedo(albedo, len(v))
    if ray_offset is not None and not (np.isfinite(ray_offset) and ray_offset >= 0):
        raise ValueError(f"ray_offset: must be finite and >= 0, got {ray_offset}")
    if atlas is None:
        atlas = generate_atlas(
            v, f, n, atlas_size=atlas_size, texel_density=texel_density, padding=padding
        )
    elif atlas.uvs.shape != (len(f), 3, 2):
        raise ValueError(f"atlas: UVs for {atlas.uvs.shape[0]} faces, the mesh has {len(f)}")
    h, w = atlas.height, atlas.width
    validate.memory(
        "bake_texels",
        h * w * bands * bands * 8 * 4,
        f"the transfer of a {w}x{h} atlas at {bands} bands",
    )
    checks, prepared = prepare(v, f, n, repair=repair)
    if np.asarray(prepared.positions).shape[0] != len(v):
        raise ValueError("bake_texels: the prepared mesh renumbered its vertices (unexpected)")
    used = np.zeros(len(f), dtype=bool)
    used[np.asarray(prepared.face_ids, dtype=np.int64)] = True
    offset = 1e-4 * float(prepared.bbox_diagonal) if ray_offset is None else float(ray_offset)
    s = texel_samples(v, f, prepared.normals, prepared.offset_normals, atlas, skip_faces=~used)
    rho = _texel_albedo(rho_v, f, s, base_colour)
    if base_colour is not None:
        albedo_info = f"{albedo_info} x base colour texture"
    rgb = rho.ndim == 2
    # (K, 1) or (K, 3): the receiving texel's albedo / pi, per channel
    rho_pi = (rho if rgb else rho[:, None]) / np.pi
    shadowed = mode != "unshadowed"
    want_hits = mode == "interreflected" and bounces > 0
    rings = atlas.padding + 2
    k = len(s.texel)

    def texture(values, valid):
        flat = np.zeros((h * w, values.shape[1]), dtype=np.float32)
        flat[s.texel[valid]] = values[valid]
        filled = np.zeros(h * w, dtype=bool)
        filled[s.texel[valid]] = True
        return _fill(flat, filled, (h, w), rings)

    def assemble(t0, inside, bounce):
        """The transfer (K, n^2 x channels), coefficient-major, from pass 0 and ``bounce``
        (texture -> rows without rho / pi, the previous pass read at every texel's hits, all
        channels at once) for each bounce."""
        valid = ~inside
        scale = rho_pi.reshape(k, 1, -1)
        t0 = (t0[:, :, None] * scale).reshape(k, -1)
        coeffs = t0
        for _ in range(bounces if want_hits else 0):
            rows = bounce(texture(coeffs, valid)[0]).reshape(scale.shape[0], -1, scale.shape[2])
            coeffs = t0 + (rows * scale).reshape(k, -1)
        return coeffs

    tracer_args = dict(
        prepared=prepared,
        vertices=v,
        faces=f,
        uvs=atlas.uvs,
        sample_set=sample_set(samples, bands=bands, seed=seed),
        offset=offset,
        threads=threads,
        chunk=chunk_rays,
    )
    cluster = None
    if scheduler is None:
        tracer = _Tracer(**tracer_args)
        t0, inside, moved, hits, rays = tracer.direct(s, 0, k, shadowed, want_hits)
        coeffs = assemble(t0, inside, lambda tex: bounce_rows(tex, hits, k))
    else:
        coeffs, inside, moved, rays, cluster = bake_texels_on_cluster(
            scheduler,
            chunk_size,
            tracer_args,
            s,
            (shadowed, want_hits),
            assemble,
            _Tracer,
            bounce_rows,
        )
    if not np.isfinite(coeffs).all():
        raise ValueError(
            "bake_texels: the transfer is not finite (an albedo above 1 makes interreflection "
            "diverge); nothing written"
        )
    valid = ~inside
    tex, mask = texture(coeffs, valid)
    if rgb:
        tex = tex.reshape(h, w, bands * bands, 3)
    coverage = np.zeros(h * w, dtype=np.uint8)
    coverage[mask.reshape(-1)] = COVERAGE["gutter"]
    coverage[s.texel[valid]] = COVERAGE["baked"]
    coverage[s.texel[valid & moved]] = COVERAGE["moved"]
    coverage[s.texel[~valid]] = COVERAGE["inside"]
    seconds = time.perf_counter() - t_start
    info = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "cgaprt_version": __version__,
        "bands": bands,
        "cs_phase": False,
        "sh_basis": SH_BASIS,
        "normalization": "rgb = sum_i T(uv)[i] * L[i]; T includes the albedo and the Lambert 1/pi",
        "mode": mode,
        "samples": samples,
        "sampling": "stratified",
        "seed": seed,
        "bounces": bounces if mode == "interreflected" else 0,
        "albedo": albedo_info,
        "channels": 3 if rgb else 1,
        "layout": "(H, W, n^2, 3): T[j, i, k, c], channel c (R, G, B) of coefficient k"
        if rgb
        else "(H, W, n^2): T[j, i, k]",
        "mesh_hash": mesh_hash(v, f),
        "mesh_up": mesh_up,
        "vertex_count": int(len(v)),
        "face_count": int(len(f)),
        "degenerate_faces": int(prepared.degenerate_faces),
        "repaired": bool(checks.repaired) if checks is not None else False,
        "atlas": atlas.to_dict(),
        "texels_baked": int(valid.sum()),
        "texels_moved": int((valid & moved).sum()),
        "texels_inside": int((~valid).sum()),
        "texels_gutter": int((coverage == COVERAGE["gutter"]).sum()),
        "ray_offset": offset,
        "rays": int(rays),
        "seconds": seconds,
    }
    if cluster is not None:
        info["cluster"] = cluster
    return TexelTransfer(coeffs=tex, coverage=coverage.reshape(h, w), atlas=atlas, info=info)


# --- storage --------------------------------------------------------------------------------------


def quantize(coeffs: np.ndarray, bits: int, mask: np.ndarray | None = None):
    """Per-coefficient linear quantisation of (H, W, ...) values to ``bits`` (8 or 16) bits:
    (q, scale (...), bias (...), error dict) with value ~ q * scale + bias; the error (max and RMS
    of the absolute difference, and the max relative to the largest |value|) over ``mask`` texels.
    """
    if bits not in (8, 16):
        raise ValueError(f"quantize: bits must be 8 or 16, got {bits!r}")
    x = np.asarray(coeffs, dtype=np.float64)
    sel = x.reshape((-1,) + x.shape[2:]) if mask is None else x[np.asarray(mask, dtype=bool)]
    if len(sel) == 0:
        sel = x.reshape((-1,) + x.shape[2:])
    lo, hi = sel.min(axis=0), sel.max(axis=0)
    levels = (1 << bits) - 1
    scale = np.where(hi > lo, (hi - lo) / levels, 1.0)
    q = np.clip(np.rint((x - lo) / scale), 0, levels).astype(np.uint8 if bits == 8 else np.uint16)
    back = q * scale + lo
    return q, scale.astype(np.float32), lo.astype(np.float32), _error(x, back, mask)


def _error(x, back, mask) -> dict:
    d = np.abs(np.asarray(back, np.float64) - x)
    if mask is not None and np.any(mask):
        d, x = d[np.asarray(mask, bool)], x[np.asarray(mask, bool)]
    peak = float(np.abs(x).max()) if x.size else 0.0
    return {
        "max_abs": float(d.max()) if d.size else 0.0,
        "rms": float(np.sqrt(np.mean(d**2))) if d.size else 0.0,
        "max_relative_to_peak": float(d.max() / peak) if d.size and peak > 0 else 0.0,
    }


def save_texels(path, transfer: TexelTransfer, dtype: str = "float16", bits: int | None = None):
    """Writes a texel bake to ``path`` (.npz) atomically: float16 (default) or float32, or with
    ``bits`` 8 / 16 quantised per coefficient; returns the storage error (dict, also in the
    metadata's ``storage``)."""
    if dtype not in STORE_DTYPES:
        raise ValueError(f"dtype: expected one of {STORE_DTYPES}, got {dtype!r}")
    mask = transfer.coverage > 0
    arrays = {
        "coverage": np.ascontiguousarray(transfer.coverage, dtype=np.uint8),
        "uvs": np.ascontiguousarray(transfer.atlas.uvs, dtype=np.float32),
    }
    if bits is not None:
        q, scale, bias, err = quantize(transfer.coeffs, bits, mask)
        arrays.update(transfer=q, scale=scale, bias=bias)
        storage = {"encoding": f"uint{bits}", "formula": "value = q * scale + bias", **err}
    else:
        stored = transfer.coeffs.astype(dtype)
        if not np.isfinite(stored).all():
            raise ValueError(f"dtype: the transfer overflows {dtype}; use float32")
        arrays["transfer"] = stored
        storage = {"encoding": dtype, **_error(transfer.coeffs, stored, mask)}
    meta = dict(transfer.info, storage=storage)
    arrays["metadata"] = np.array(json.dumps(meta, sort_keys=True))

    def write(tmp: Path) -> None:
        with open(tmp, "wb") as fh:
            np.savez_compressed(fh, **arrays)

    atomic.write_with(os.fspath(path), write)
    return storage


def load_texels(path) -> TexelTransfer:
    """Reads a file save_texels wrote (float32 values, dequantised)."""
    with np.load(os.fspath(path), allow_pickle=False) as z:
        meta = json.loads(str(z["metadata"]))
        if meta.get("format") != FORMAT:
            raise ValueError(f"{path}: not a texel transfer file (format {meta.get('format')!r})")
        raw = z["transfer"]
        if raw.dtype.kind == "u":
            coeffs = (raw * z["scale"].astype(np.float64) + z["bias"]).astype(np.float32)
        else:
            coeffs = raw.astype(np.float32)
        coverage, uvs = z["coverage"], z["uvs"]
    a = meta["atlas"]
    atlas = UVAtlas(
        uvs=uvs,
        width=int(a["width"]),
        height=int(a["height"]),
        padding=int(a["padding"]),
        source=str(a["source"]),
        charts=a.get("charts"),
    )
    if coeffs.shape[:2] != (atlas.height, atlas.width):
        raise ValueError(f"{path}: transfer {coeffs.shape} does not match the atlas size")
    return TexelTransfer(coeffs=coeffs, coverage=coverage, atlas=atlas, info=meta)
