"""Shadowed transfer by brute force: rays through embreex (Embree 4, a different build and BVH than
cgaprt's), SH from scipy (no cgaprt code but its sphere samples)."""

import math

import cgaprt
import numpy as np
import pytest
from sh_reference import real_sh_scipy


def brute_force_shadowed(
    vertices, normals, mesh_vertices, mesh_faces, samples, seed, offset, bands, albedo=1.0
):
    """Rays cast through embreex (Embree 4, a different build and BVH), SH accumulated in numpy."""
    rtcs = pytest.importorskip("embreex.rtcore_scene")
    mc = pytest.importorskip("embreex.mesh_construction")
    scene = rtcs.EmbreeScene()
    mc.TriangleMesh(scene, np.ascontiguousarray(mesh_vertices[mesh_faces], dtype=np.float32))
    dirs, w = cgaprt.sphere_samples(samples, "montecarlo", seed)
    dirs32 = dirs.astype(np.float32)
    Y = real_sh_scipy(dirs, bands, cs_phase=False)
    out = np.zeros((len(vertices), bands * bands))
    off = np.float32(offset)
    for v, (p, n) in enumerate(zip(vertices.astype(np.float32), normals.astype(np.float32))):
        cos = dirs @ n.astype(np.float64)
        sel = cos > 0
        org = np.repeat((p + off * n)[None], sel.sum(), axis=0)
        hit = scene.run(org, np.ascontiguousarray(dirs32[sel]), query="OCCLUDED")
        visible = hit == -1  # embreex reports the blocking geometry id, -1 when the ray is free
        c = albedo / math.pi * w[sel] * cos[sel] * visible
        out[v] = c @ Y[sel]
    return out
