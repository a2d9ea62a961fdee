"""Independent references for the CLI / renderer / demo tests (scipy and brute force, no cgaprt
numerics): real SH from scipy's complex SH, Gauss-Legendre projection, rotation by re-projecting
the rotated function, the paper's per-coefficient scaling, and a ray-cast PRT bake (trimesh).

They double as stand-ins (installed by conftest.py) for cgaprt API calls that have not landed in
this branch yet, so the command line can be tested end to end before the rest of cgaprt exists.
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy.special import sph_harm_y


def sh_eval(dirs, bands, cs_phase=False):
    """Real orthonormal SH (N, n^2), index l(l+1)+m, z-up; without the CS phase unless asked."""
    d = np.asarray(dirs, dtype=np.float64).reshape(-1, 3)
    theta = np.arccos(np.clip(d[:, 2], -1, 1))
    phi = np.arctan2(d[:, 1], d[:, 0])
    out = np.zeros((len(d), bands * bands))
    for l in range(bands):
        for m in range(-l, l + 1):
            y = sph_harm_y(l, abs(m), theta, phi)  # includes the CS phase (-1)^m
            if m > 0:
                v = math.sqrt(2) * (-1) ** m * y.real
            elif m < 0:
                v = math.sqrt(2) * (-1) ** m * y.imag
            else:
                v = y.real
            if cs_phase and m % 2:
                v = -v
            out[:, l * (l + 1) + m] = v
    return out


def quadrature(n_theta=48, n_phi=96):
    """Gauss-Legendre in cos(theta) x uniform phi: (dirs (N, 3), weights (N,)), exact for
    polynomials of degree < min(2 n_theta, n_phi) on the sphere."""
    x, w = np.polynomial.legendre.leggauss(n_theta)
    phi = (np.arange(n_phi) + 0.5) * 2 * np.pi / n_phi
    ct, ph = np.meshgrid(x, phi, indexing="ij")
    st = np.sqrt(1 - ct**2)
    dirs = np.stack([st * np.cos(ph), st * np.sin(ph), ct], -1).reshape(-1, 3)
    weights = (w[:, None] * np.full(n_phi, 2 * np.pi / n_phi)[None, :]).reshape(-1)
    return dirs, weights


def project(f, bands, cs_phase=False, n_theta=256, n_phi=512):
    """SH coefficients of f (scalar (N,) or RGB (N, 3)) by quadrature; (n^2,) or (n^2, 3)."""
    dirs, w = quadrature(n_theta, n_phi)
    vals = np.asarray(f(dirs), dtype=np.float64)
    y = sh_eval(dirs, bands, cs_phase)
    return np.einsum("n,ni,n...->i...", w, y, vals)


def rot_matrix(q):
    w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@functools.lru_cache(maxsize=None)
def _quad_basis(bands, cs_phase):
    dirs, w = quadrature(2 * bands + 2, 4 * bands + 4)
    return dirs, w, sh_eval(dirs, bands, cs_phase)


def rotate_exact(coeffs, q, cs_phase=False):
    """g(s) = f(R^-1 s): D_ij = integral Y_i(s) Y_j(R^-1 s) ds by quadrature (exact for band-limited
    f)."""
    c = np.asarray(coeffs, dtype=np.float64)
    bands = math.isqrt(c.shape[0])
    dirs, w, y = _quad_basis(bands, bool(cs_phase))
    rinv = rot_matrix(q).T
    d = np.einsum("n,ni,nj->ij", w, y, sh_eval(dirs @ rinv.T, bands, cs_phase))
    return d @ c


@functools.lru_cache(maxsize=None)
def lobe_directions(bands):
    """p_i per the README's 'The paper, checked': azimuth 0 for m >= 0, pi/(2|m|) for m < 0, polar
    angle of the largest value."""
    theta = np.linspace(0, np.pi, 20001)
    out = np.zeros((bands * bands, 3))
    out.setflags(write=True)
    for l in range(bands):
        for m in range(-l, l + 1):
            phi = 0.0 if m >= 0 else np.pi / (2 * abs(m))
            dirs = np.stack(
                [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1
            )
            i = l * (l + 1) + m
            k = int(np.argmax(sh_eval(dirs, l + 1)[:, i]))
            out[i] = dirs[k]
    return out


def rotate_paper(coeffs, q, cs_phase=False):
    """The paper's equations 26-28: L'_i = L_i Y_i(R p_i) / Y_i(p_i) (a scaling, not a rotation)."""
    c = np.asarray(coeffs, dtype=np.float64)
    bands = math.isqrt(c.shape[0])
    p = lobe_directions(bands)
    rp = p @ rot_matrix(q).T
    idx = np.arange(bands * bands)
    d = sh_eval(rp, bands)[idx, idx] / sh_eval(p, bands)[idx, idx]
    return c * (d[:, None] if c.ndim == 2 else d)


def stratified_dirs(samples, seed=0):
    rng = np.random.default_rng(seed)
    k = int(math.isqrt(samples))
    i, j = np.meshgrid(np.arange(k), np.arange(k), indexing="ij")
    u = ((i + rng.random((k, k))) / k).reshape(-1)
    v = ((j + rng.random((k, k))) / k).reshape(-1)
    z = 1 - 2 * u
    r = np.sqrt(np.maximum(0, 1 - z * z))
    return np.stack([r * np.cos(2 * np.pi * v), r * np.sin(2 * np.pi * v), z], -1)


def bake(
    vertices,
    faces,
    normals=None,
    bands=3,
    mode="unshadowed",
    samples=256,
    bounces=1,
    albedo=1.0,
    seed=0,
    progress=False,
):
    """T_v,i = albedo/pi * integral Y_i(s) max(0, n.s) V(s) ds by stratified Monte Carlo (no CS)."""
    import trimesh

    mesh = trimesh.Trimesh(np.asarray(vertices, float), np.asarray(faces), process=False)
    n = mesh.vertex_normals if normals is None else np.asarray(normals, float)
    dirs = stratified_dirs(samples, seed)
    y = sh_eval(dirs, bands)
    cos = np.maximum(n @ dirs.T, 0.0)
    if mode == "shadowed":
        v = np.asarray(vertices, float)
        eps = 1e-4 * float(np.ptp(v, axis=0).max())
        vis = np.ones_like(cos)
        for s in range(len(dirs)):
            lit = cos[:, s] > 0
            if lit.any():
                o = v[lit] + eps * n[lit]
                hit = mesh.ray.intersects_any(o, np.repeat(dirs[s : s + 1], lit.sum(), 0))
                vis[np.flatnonzero(lit)[hit], s] = 0.0
        cos = cos * vis
    elif mode != "unshadowed":
        raise ValueError(f"reference bake supports unshadowed/shadowed, not {mode!r}")
    return (albedo / np.pi * 4 * np.pi / len(dirs) * cos @ y).astype(np.float32)
