"""Built-in procedural meshes (no download needed): the demo scene and a few primitives.

Every mesh is z-up (the SH convention), returned as a cgaprt.Mesh with vertices (V, 3) float64,
faces (F, 3) int32 (counter-clockwise seen from outside) and unit vertex normals (V, 3). PRT is
per vertex, so surfaces that should show shadows are finely tessellated.

The meshes are the same bits on every CPU (issue N): their sines and cosines come from mpmath, not
numpy or libm, whose results differ in the last bit between CPUs with and without FMA (measured
under qemu-x86_64 -cpu Nehalem), and no product goes through BLAS.
"""

from __future__ import annotations

from typing import Callable

import mpmath
import numpy as np

from ..io.mesh import Mesh


def _elementwise(f, x) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    return np.array([float(f(mpmath.mpf(float(v)))) for v in x.ravel()]).reshape(x.shape)


def _sin(x) -> np.ndarray:
    """Correctly rounded sin, the same on every CPU (mpmath at double precision)."""
    return _elementwise(mpmath.sin, x)


def _cos(x) -> np.ndarray:
    return _elementwise(mpmath.cos, x)


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals (unit; +z for isolated vertices)."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    n = np.zeros_like(v)
    for k in range(3):
        np.add.at(n, f[:, k], fn)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    out = np.where(length > 0, n / np.where(length > 0, length, 1.0), np.array([0.0, 0.0, 1.0]))
    return out


def _grid_faces(nu: int, nv: int, wrap_u: bool, wrap_v: bool) -> np.ndarray:
    """Faces of a (nu x nv) vertex grid, index u * nv + v, optionally wrapping around."""
    cu = nu if wrap_u else nu - 1
    cv = nv if wrap_v else nv - 1
    i, j = np.meshgrid(np.arange(cu), np.arange(cv), indexing="ij")
    i1, j1 = (i + 1) % nu, (j + 1) % nv
    a, b, c, d = i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1
    return np.concatenate(
        [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)]
    )


def parametric(
    fn: Callable[[np.ndarray, np.ndarray], np.ndarray], nu: int, nv: int, wrap_u=False, wrap_v=False
) -> tuple[np.ndarray, np.ndarray]:
    """Vertices fn(u, v) -> (..., 3) on u, v in [0, 1] (end point left out where wrapped) and
    faces."""
    u = np.linspace(0, 1, nu, endpoint=not wrap_u)
    v = np.linspace(0, 1, nv, endpoint=not wrap_v)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    return fn(uu, vv).reshape(-1, 3), _grid_faces(nu, nv, wrap_u, wrap_v)


def _finish(parts: list[tuple[np.ndarray, np.ndarray]]) -> Mesh:
    verts, faces, off = [], [], 0
    for v, f in parts:
        verts.append(v)
        faces.append(f + off)
        off += len(v)
    v = np.concatenate(verts).astype(np.float64)
    f = np.concatenate(faces).astype(np.int32)
    return Mesh(v, f, vertex_normals(v, f))


def plane(half: float = 1.0, n: int = 65, z: float = 0.0):
    """Square [-half, half]^2 at height z, facing +z."""
    return parametric(
        lambda u, v: np.stack([(2 * u - 1) * half, (2 * v - 1) * half, np.full_like(u, z)], -1),
        n,
        n,
    )


def uv_sphere(centre, radius: float, n_lon: int = 48, n_lat: int = 25):
    """UV sphere; the poles are collapsed grid rows (degenerate triangles there are harmless)."""
    c = np.asarray(centre, dtype=np.float64)

    def fn(u, v):
        phi, theta = 2 * np.pi * u, np.pi * v
        st = _sin(theta)
        return c + radius * np.stack([st * _cos(phi), st * _sin(phi), _cos(theta)], -1)

    v, f = parametric(fn, n_lon, n_lat, wrap_u=True)
    return v, f[:, ::-1].copy()  # (phi, theta) grid winds clockwise seen from outside: flip


def box(centre, size, angle_z_deg: float = 0.0, n: int = 11):
    """Axis box of edge lengths `size` rotated about z; each face its own n x n grid (sharp
    edges)."""
    c, s = np.asarray(centre, float), np.asarray(size, float) / 2
    a = np.radians(angle_z_deg)
    ca, sa = float(_cos(a)), float(_sin(a))
    parts = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            o1, o2 = (axis + 1) % 3, (axis + 2) % 3
            if sign < 0:
                o1, o2 = o2, o1  # keep the winding counter-clockwise seen from outside

            def fn(u, v, axis=axis, sign=sign, o1=o1, o2=o2):
                p = np.zeros(u.shape + (3,))
                p[..., axis] = sign * s[axis]
                p[..., o1] = (2 * u - 1) * s[o1]
                p[..., o2] = (2 * v - 1) * s[o2]
                x, y = (
                    p[..., 0] * ca - p[..., 1] * sa,
                    p[..., 0] * sa + p[..., 1] * ca,
                )  # about z, elementwise
                return np.stack([x, y, p[..., 2]], -1) + c

            parts.append(parametric(fn, n, n))
    return _merge(parts)


def torus_knot(
    centre,
    p: int = 2,
    q: int = 3,
    scale: float = 0.25,
    tube: float = 0.12,
    n_u: int = 240,
    n_v: int = 16,
):
    """(p, q) torus knot tube; curve ((2 + cos q t) cos p t, (2 + cos q t) sin p t, -sin q t) *
    scale."""
    c = np.asarray(centre, float)
    t = np.linspace(0, 2 * np.pi, n_u, endpoint=False)

    def curve(t):
        r = 2 + _cos(q * t)
        return scale * np.stack([r * _cos(p * t), r * _sin(p * t), -_sin(q * t)], -1)

    h = 1e-4
    pts = curve(t)
    d1 = (curve(t + h) - curve(t - h)) / (2 * h)
    d2 = (curve(t + h) - 2 * pts + curve(t - h)) / (h * h)
    tan = d1 / np.linalg.norm(d1, axis=1, keepdims=True)
    bin_ = np.cross(tan, d2)
    bin_ /= np.linalg.norm(bin_, axis=1, keepdims=True)
    nor = np.cross(bin_, tan)
    ang = np.linspace(0, 2 * np.pi, n_v, endpoint=False)
    ring = _cos(ang)[None, :, None] * nor[:, None, :] + _sin(ang)[None, :, None] * bin_[:, None, :]
    verts = (c + pts[:, None, :] + tube * ring).reshape(-1, 3)
    faces = _grid_faces(n_u, n_v, True, True)
    # The frame (nor, bin, tan) is right-handed, so this grid winds clockwise seen from outside:
    # flip.
    return verts, faces[:, ::-1].copy()


def _merge(parts):
    verts, faces, off = [], [], 0
    for v, f in parts:
        verts.append(v)
        faces.append(f + off)
        off += len(v)
    return np.concatenate(verts), np.concatenate(faces)


def demo_scene(detail: int = 1) -> Mesh:
    """The demo's scene: a ground plane with a sphere, a rotated box and a floating torus knot,
    which cast shadows on the ground and (the knot) on themselves. About 15k vertices at detail
    1."""
    d = max(1, int(detail))
    return _finish(
        [
            plane(half=2.2, n=96 * d + 1),
            uv_sphere((-0.95, 0.55, 0.55), 0.55, 48 * d, 25 * d),
            box((0.85, 0.75, 0.4), (0.8, 0.8, 0.8), angle_z_deg=25.0, n=12 * d),
            torus_knot((0.1, -0.8, 0.75), n_u=240 * d, n_v=16 * d),
        ]
    )


def unit_sphere(subdiv_lon: int = 64, subdiv_lat: int = 33) -> Mesh:
    """A unit sphere at the origin (for tests and irradiance previews)."""
    return _finish([uv_sphere((0.0, 0.0, 0.0), 1.0, subdiv_lon, subdiv_lat)])
