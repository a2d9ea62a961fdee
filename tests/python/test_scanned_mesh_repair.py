"""Scanned meshes (the Stanford dragon's decimations): faces doubled back to back, open patches and
one-rings that bend back past the ray offset. A small synthetic mesh holds all three: an open "book"
of two strips hinged at a 5 degree angle, the second strip's faces doubled back to back.

Before the repair a vertex whose faces are all doubled had a cancelled (zero) normal and zero
transfer; before the self-hit rule (cgaprt/prt/prt_bake.cpp) a hinge vertex's rays started 0.04
offsets from its own faces and nearly all hit them at once, gathering the vertex's own transfer: its
white furnace stayed at 0.32 (0.99 with the rule; the dragon: 0.28). No data files needed."""

from __future__ import annotations

import cgaprt
import numpy as np
import trimesh

FURNACE = np.zeros((9, 3))
FURNACE[0] = np.sqrt(4 * np.pi)  # L = 1 in every direction
KW = dict(mode="interreflected", bands=3, samples=512, bounces=8, albedo=1.0, progress=False)


def book(angle_deg=5.0, n=8, width=0.25):
    """Two open strips hinged along the y axis: A in z = 0 (x in [0, width]), B folded up over A by
    `angle_deg`, both facing into the wedge between them. Returns vertices, faces (B's doubled back
    to back), the hinge vertices and B's doubled faces' count."""
    phi = np.radians(angle_deg)
    y = np.linspace(0.0, 1.0, n + 1)
    hinge = np.stack([np.zeros_like(y), y, np.zeros_like(y)], 1)
    a_out = np.stack([np.full_like(y, width), y, np.zeros_like(y)], 1)
    b_out = np.stack(
        [np.full_like(y, width * np.cos(phi)), y, np.full_like(y, width * np.sin(phi))], 1
    )
    v = np.concatenate([hinge, a_out, b_out])
    h, a, b = np.arange(n + 1), np.arange(n + 1) + n + 1, np.arange(n + 1) + 2 * (n + 1)
    fa, fb = [], []
    for i in range(n):
        fa += [[h[i], a[i], a[i + 1]], [h[i], a[i + 1], h[i + 1]]]  # normal +z
        fb += [[h[i], h[i + 1], b[i + 1]], [h[i], b[i + 1], b[i]]]  # normal into the wedge
    fa, fb = np.array(fa), np.array(fb)
    faces = np.concatenate([fa, fb, fb[:, ::-1]])  # B doubled back to back
    return v, faces, h, len(fb)


def furnace(t):
    return cgaprt.shade(t, FURNACE)[:, 0]


def test_book_geometry_is_what_the_docstring_says():
    v, f, hinge, doubled = book()
    m = trimesh.Trimesh(v, f, process=False, validate=False)
    n = m.face_normals
    assert np.allclose(n[: 2 * 8], [0, 0, 1])  # strip A faces up
    assert np.all(n[2 * 8 : 4 * 8, 2] < -0.99)  # strip B faces down, into the wedge
    assert np.allclose(n[4 * 8 :], -n[2 * 8 : 4 * 8])  # its doubles face the other way
    assert doubled == 16


def test_doubled_faces_cancel_without_repair_and_not_with_it():
    v, f, hinge, doubled = book()
    raw = cgaprt.bake(v, f, repair=False, return_info=True, **KW)
    used = np.unique(f)
    zero = np.all(raw.coeffs[used] == 0, axis=1)
    # strip B's outer vertices have only doubled faces: their normals cancel, their transfer is 0
    assert raw.info["vertices_without_normal"] >= 8 and zero.sum() >= 8
    fixed = cgaprt.bake(v, f, return_info=True, **KW)
    assert fixed.info["mesh_checks"]["duplicate_faces"] == doubled
    assert fixed.info["vertices_without_normal"] == 0
    assert fixed.info["mesh_checks"]["open_faces"] == 2 * doubled  # open: two-sided
    assert not np.any(np.all(fixed.coeffs[used] == 0, axis=1))


def test_hinge_vertices_do_not_gather_their_own_transfer():
    """The hinge vertices' rays leave 0.04 offsets from both strips; passing their own faces within
    the offset, they see the sky and the strips like their neighbours do."""
    v, f, hinge, _ = book()
    t = cgaprt.bake(v, f, return_info=True, **KW)
    s = furnace(t.coeffs)
    assert s[hinge].min() >= 0.9, s[hinge]
    # the self-hit re-casts are rays of their own (a few per hinge ray at most)
    assert t.info["intersection_rays"] > 0
