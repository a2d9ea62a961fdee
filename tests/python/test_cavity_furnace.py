"""A nearly closed cavity in the white furnace: the scanned dragon's darkest vertices (its res2
decimation and the full scan) line two pockets that only about 0.1% of directions leave. With
albedo 1 their light comes in through the opening one bounce at a time, so 8 bounces leave them far
below 1 and the furnace reaches 1 only after hundreds of bounces; the bake keeps each vertex's
first-bounce hits and gathers later bounces from them (runtime/src/prt_bake.cpp), which must give
what tracing gives.

The synthetic cavity: a sphere facing inwards with a polar cap cut out. Every point of a sphere sees
any part of it with the form factor (its area) / (the sphere's area), so under uniform unit light an
inside point's K-bounce furnace is f (1 + (1 - f) + ... + (1 - f)^K) = 1 - (1 - f)^(K + 1), f the
cap's share of the sphere. No data files needed."""

from __future__ import annotations

import cgaprt
import numpy as np
import pytest
import trimesh
from cgaprt import _core
from cgaprt.io.mesh_checks import prepare

FURNACE = np.zeros((9, 3))
FURNACE[0] = np.sqrt(4 * np.pi)  # L = 1 in every direction
KW = dict(mode="interreflected", bands=3, samples=512, albedo=1.0, progress=False)
CAP_Z = 0.9  # the cut: a cap of 5% of the sphere (f = (1 - CAP_Z) / 2)


def cavity():
    """An icosphere of radius 1 with its faces turned inwards and the faces above z = CAP_Z cut
    away. Returns vertices, faces, the inside vertices well away from the rim, and f."""
    s = trimesh.creation.icosphere(subdivisions=4)
    keep = s.triangles_center[:, 2] < CAP_Z
    faces = s.faces[keep][:, ::-1]  # normals into the sphere
    inside = np.flatnonzero(s.vertices[:, 2] < CAP_Z - 0.2)
    return s.vertices.astype(np.float32), faces, inside, (1 - CAP_Z) / 2


def furnace(coeffs):
    return cgaprt.shade(coeffs, FURNACE)[:, 0]


def test_cavity_geometry_is_what_the_docstring_says():
    v, f, inside, cap = cavity()
    m = trimesh.Trimesh(v, f, process=False, validate=False)
    assert np.all(np.einsum("ij,ij->i", m.face_normals, m.triangles_center) < 0)  # inwards
    sphere_area = trimesh.creation.icosphere(subdivisions=4).area
    assert abs(1 - m.area / sphere_area - cap) < 0.003  # the cut's share of the area
    assert len(inside) > 2000


@pytest.mark.parametrize("bounces", [8, 64])
def test_cavity_furnace_follows_the_form_factor_series(bounces):
    """8 bounces leave the inside at 0.37 (not lost energy: the series says so); 64 bring it to
    0.964."""
    v, f, inside, cap = cavity()
    s = furnace(cgaprt.bake(v, f, bounces=bounces, **KW))[inside]
    expected = 1 - (1 - cap) ** (bounces + 1)
    # 0.01 absolute: the faceted sphere's form factors and the 512-sample estimate
    assert abs(s.mean() - expected) < 0.01, (s.mean(), expected)
    assert s.min() > expected - 0.03, (s.min(), expected)


def test_kept_hits_gather_what_tracing_gathers():
    """Bounce 2 from a context whose bounce 1 kept its hits equals bounce 2 traced by a fresh
    context (its first bounce call), bit for bit, with the same ray counts."""
    v, f, _, _ = cavity()
    _, pm = prepare(v, f, None)
    opts = dict(bands=3, cs_phase=False, mode="interreflected", samples=256, seed=3, bounces=2)
    opts.update(albedo=0.8, ray_offset=-1.0, threads=2, ray_query="stream")
    kept, fresh = _core.BakeContext(pm, **opts), _core.BakeContext(pm, **opts)
    n = kept.vertex_count
    t0, _ = kept.direct(0, n)
    t1, rays1 = kept.bounce(0, n, t0)
    t2_kept, rays_kept = kept.bounce(0, n, t1)
    t2_traced, rays_traced = fresh.bounce(0, n, t1)
    assert np.abs(t2_kept).max() > 1e-3
    assert np.array_equal(t2_kept, t2_traced)
    assert rays_kept == rays_traced == rays1
