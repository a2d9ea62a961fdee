"""An independent reference for interreflected transfer: a small Monte Carlo path tracer on
trimesh's
Embree ray caster (embreex), sharing no code with cgaprt's bake.

Model (the one cgaprt's transfer describes): Lambertian surfaces of albedo rho (grey, or RGB per
face: each channel is its own path weight over the same paths), lit by a distant
light
of radiance L(w); the exit radiance at a point x with shading normal n is
    L_o(x) = (rho / pi) * integral over n's hemisphere of L_in(x, w) (n . w) dw,
L_in = L(w) where the ray escapes, else L_o at the hit. Each path samples w with density (n . w) /
pi,
so every step multiplies the path's weight by rho; a path that escapes after k hits adds
rho^(k+1) L(w) to the k-bounce term. The shading normal at a hit is the barycentric interpolation of
the vertex normals (the flat faces of the test scenes make it the face normal). A ray hitting a
triangle's back ends its path (the test scenes are built so that none does; `back_hits` counts
them).
"""

from __future__ import annotations

import numpy as np
import trimesh
from trimesh.ray.ray_pyembree import RayMeshIntersector


def _cosine_directions(n: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """One direction per row of the unit normals n, with density (n . w) / pi (Malley's method)."""
    u1, u2 = rng.random(len(n)), rng.random(len(n))
    r, phi = np.sqrt(u1), 2 * np.pi * u2
    local = np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0.0, 1 - u1))], 1)
    helper = np.where(np.abs(n[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    t = np.cross(n, helper)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    b = np.cross(n, t)
    return local[:, :1] * t + local[:, 1:2] * b + local[:, 2:] * n


def trace(
    vertices,
    faces,
    normals,
    points,
    point_normals,
    light,
    albedo,
    bounces: int,
    paths: int,
    seed: int = 0,
    offset: float = 1e-5,
    point_albedo=None,
):
    """Exit radiance at `points` (P, 3) with unit normals (P, 3) under light(w) -> (N,) radiance.

    albedo: a number, or RGB per face (F, 3) (each hit takes its face's); then point_albedo (P, 3)
    is the albedo at the points and every result gains a last axis of the 3 channels.
    Returns (terms, stderr, back_hits): terms (P, bounces + 1), term k the k-bounce radiance; stderr
    (P, bounces + 1) the standard error of the cumulative sums terms[:, :k + 1].sum(1) over the
    paths."""
    faces = np.asarray(faces)
    mesh = trimesh.Trimesh(vertices, faces, process=False, validate=False)
    caster = RayMeshIntersector(mesh)
    face_n = np.asarray(mesh.face_normals)
    vn = np.asarray(normals, dtype=np.float64)
    rng = np.random.default_rng(seed)
    count = len(points)
    x = np.repeat(np.asarray(points, np.float64), paths, 0)  # every path's current point
    n = np.repeat(np.asarray(point_normals, np.float64), paths, 0)  # its shading normal
    g = n.copy()  # the side its next ray leaves from
    rgb = np.ndim(albedo) == 2
    face_albedo = np.asarray(albedo, np.float64) if rgb else np.full((len(faces), 1), albedo)
    start = np.asarray(point_albedo, np.float64) if rgb else np.full((count, 1), albedo)
    channels = face_albedo.shape[1]
    contrib = np.zeros((count * paths, bounces + 1, channels))
    weight = np.repeat(start, paths, 0)
    active = np.arange(len(x))
    back_hits = 0
    for k in range(bounces + 1):
        w = _cosine_directions(n[active], rng)
        tri, ray, loc = caster.intersects_id(
            x[active] + offset * g[active], w, multiple_hits=False, return_locations=True
        )
        escaped = np.ones(len(active), bool)
        escaped[ray] = False
        contrib[active[escaped], k] = weight[active[escaped]] * light(w[escaped])[:, None]
        front = np.einsum("ij,ij->i", face_n[tri], w[ray]) < 0
        back_hits += int((~front).sum())
        ray, tri, loc = ray[front], tri[front], loc[front]
        nxt = active[ray]
        bary = trimesh.triangles.points_to_barycentric(mesh.triangles[tri], loc)
        ns = np.einsum("ij,ijk->ik", bary, vn[faces[tri]])
        x[nxt], n[nxt], g[nxt] = loc, ns / np.linalg.norm(ns, axis=1, keepdims=True), face_n[tri]
        weight[nxt] *= face_albedo[tri]
        active = nxt
    per_path = contrib.reshape(count, paths, bounces + 1, channels)
    cumulative = np.cumsum(per_path, axis=2)
    stderr = cumulative.std(axis=1, ddof=1) / np.sqrt(paths)
    terms = per_path.mean(axis=1)
    if not rgb:
        terms, stderr = terms[..., 0], stderr[..., 0]
    return terms, stderr, back_hits
