"""Interreflected transfer against an independent path tracer (tests/support/path_tracer.py, on
trimesh's
Embree ray caster), and the white furnace: uniform unit light and albedo 1 must shade every vertex
of
a closed mesh to 1 as the bounces grow (a point sees the sky, radiance 1, or surface tending to
1)."""

import cgaprt
import numpy as np
import pytest
import trimesh
from path_tracer import trace

pytest.importorskip("embreex")

K1 = np.sqrt(3 / (4 * np.pi))  # Y_1m = K1 * (y, z, x): cgaprt's orthonormal SH, index l(l+1)+m


def light(w):
    """A sky brighter above and towards +x; band <= 1, so 3-band transfer shades it exactly."""
    return 1.0 + 0.6 * w[:, 2] + 0.3 * w[:, 0]


LIGHT_SH = np.zeros((9, 3))
LIGHT_SH[0] = np.sqrt(4 * np.pi)
LIGHT_SH[2] = 0.6 / K1
LIGHT_SH[3] = 0.3 / K1


def grid(origin, u, v, n):
    """An n x n quad grid over origin + [0, 1] u + [0, 1] v with its own vertices, facing u x v."""
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    verts = (
        np.asarray(origin, float)
        + (i.reshape(-1, 1) * np.asarray(u, float) + j.reshape(-1, 1) * np.asarray(v, float)) / n
    )
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = (
        idx[:-1, :-1].ravel(),
        idx[1:, :-1].ravel(),
        idx[1:, 1:].ravel(),
        idx[:-1, 1:].ravel(),
    )
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    normal = np.cross(u, v) / np.linalg.norm(np.cross(u, v))
    return verts, faces, np.tile(normal, (len(verts), 1))


def combine(*parts):
    vs, fs, ns, offset = [], [], [], 0
    for v, f, n in parts:
        vs.append(v), fs.append(f + offset), ns.append(n)
        offset += len(v)
    return np.concatenate(vs), np.concatenate(fs), np.concatenate(ns)


def box_corner(n=16):
    """The inside of a cube's corner: floor z = 0 and walls x = 0, y = 0, each [0, 1]^2 (open,
    flat)."""
    return combine(
        grid([0, 0, 0], [1, 0, 0], [0, 1, 0], n),
        grid([0, 0, 0], [0, 1, 0], [0, 0, 1], n),
        grid([0, 0, 0], [0, 0, 1], [1, 0, 0], n),
    )


def sphere_over_plane():
    """A sphere of radius 0.5 centred 0.75 above a 4 x 4 plane (radial normals)."""
    s = trimesh.creation.icosphere(subdivisions=3, radius=0.5)
    sv = np.asarray(s.vertices)
    sphere = (
        sv + [0, 0, 0.75],
        np.asarray(s.faces),
        sv / np.linalg.norm(sv, axis=1, keepdims=True),
    )
    return combine(grid([-2, -2, 0], [4, 0, 0], [0, 4, 0], 20), sphere)


def nearest(v, points):
    return [int(np.argmin(np.linalg.norm(v - p, axis=1))) for p in points]


SCENES = {
    "box corner": (
        box_corner,
        [[0.25, 0.25, 0], [0.5, 0.125, 0], [0, 0.25, 0.25], [0.0625, 0, 0.5]],
    ),
    "sphere over plane": (
        sphere_over_plane,
        [[0, 0, 0], [0.6, 0, 0], [0, 0, 0.25], [0.5, 0, 0.75]],
    ),
}
ALBEDO = 0.8
PATHS = 40_000
SAMPLES = 4096
# The Monte Carlo bound: |bake - path tracer| <= 4 sqrt(se^2 + BAKE_STD^2) + INTERPOLATION, se the
# path
# tracer's standard error (independent paths), BAKE_STD the bake's own (4,096 stratified directions:
# the
# standard deviation over seeds 0-5 was at most 0.0027 at these points), INTERPOLATION for the
# bake's
# linear interpolation of the previous pass over each hit triangle (the path tracer evaluates the
# hit point).
BAKE_STD = 0.003
INTERPOLATION = 0.005


def bound(stderr):
    return 4 * np.sqrt(stderr**2 + BAKE_STD**2) + INTERPOLATION


@pytest.mark.parametrize("scene", SCENES)
def test_bounces_match_the_path_tracer(scene):
    build, points = SCENES[scene]
    v, f, n = build()
    idx = nearest(v, points)
    ref, stderr, back_hits = trace(
        v, f, n, v[idx], n[idx], light, ALBEDO, bounces=2, paths=PATHS, seed=1
    )
    assert (
        back_hits == 0
    )  # the scenes are built so that the path tracer's one-sided rule never matters
    assert np.all(ref[:, 1:].sum(axis=1) > 0.1)  # the bounces are large enough to see
    for bounces in (1, 2):
        t = cgaprt.bake(
            v,
            f,
            n,
            mode="interreflected",
            bounces=bounces,
            albedo=ALBEDO,
            samples=SAMPLES,
            progress=False,
        )
        shaded = cgaprt.shade(t[idx], LIGHT_SH)[:, 0]
        expected = ref[:, : bounces + 1].sum(axis=1)
        assert np.all(np.abs(shaded - expected) <= bound(stderr[:, bounces])), (
            bounces,
            shaded,
            expected,
        )


def dimpled_sphere_with_a_seam_and_a_flipped_face():
    """A closed sphere with a deep dimple (concave), its faces over x > 0 on their own copies of the
    vertices they share with the rest (a seam along a meridian circle) and one face wound
    backwards."""
    s = trimesh.creation.icosphere(subdivisions=3)
    v = np.asarray(s.vertices)
    v = v * (1 - 0.45 * np.exp(-np.sum((v - [0, 0, 1]) ** 2, axis=1) / 0.15))[:, None]
    f = np.asarray(s.faces).copy()
    east = v[f].mean(axis=1)[:, 0] > 0
    shared = np.intersect1d(f[east].ravel(), f[~east].ravel())
    copy = {int(i): len(v) + k for k, i in enumerate(shared)}
    f[east] = np.vectorize(lambda i: copy.get(int(i), int(i)))(f[east])
    v = np.concatenate([v, v[shared]])
    f[7] = f[7][::-1]
    return v, f, len(shared)


def test_white_furnace_on_a_closed_concave_mesh():
    v, f, seam = dimpled_sphere_with_a_seam_and_a_flipped_face()
    furnace = np.zeros((9, 3))
    furnace[0] = np.sqrt(4 * np.pi)  # L = 1 everywhere
    t = cgaprt.bake(
        v,
        f,
        mode="interreflected",
        bounces=8,
        albedo=1.0,
        samples=1024,
        progress=False,
        return_info=True,
    )
    checks = t.info["mesh_checks"]
    assert checks["seam_vertices"] == seam > 10 and checks["flipped_faces"] == 1
    assert not checks["winding_consistent"] and checks["open_faces"] == 0
    shaded = cgaprt.shade(t.coeffs, furnace)[:, 0]
    assert shaded.min() >= 0.95 and np.percentile(shaded, 1) >= 0.98, (
        shaded.min(),
        np.percentile(shaded, 1),
    )
    direct = cgaprt.shade(
        cgaprt.bake(v, f, mode="shadowed", samples=1024, progress=False), furnace
    )[:, 0]
    assert direct.min() < 0.8  # the dimple shadows itself: the bounces carry real energy here


def test_furnace_with_albedo_matches_the_path_tracer():
    """Albedo rho < 1 in the furnace: the 8-bounce transfer approaches the path tracer's exit
    radiance."""
    v, f, _ = dimpled_sphere_with_a_seam_and_a_flipped_face()
    f[7] = f[7][::-1]  # wound as its neighbours again: the path tracer gets the repaired mesh
    unique, weld = np.unique(v, axis=0, return_inverse=True)
    weld = weld.reshape(-1)
    normals = np.asarray(trimesh.Trimesh(unique, weld[f], process=False).vertex_normals)[weld]
    deepest = np.argsort(np.linalg.norm(v, axis=1))[
        :4
    ]  # the dimple's bottom: several bounces matter
    ref, stderr, back_hits = trace(
        v,
        f,
        normals,
        v[deepest],
        normals[deepest],
        lambda w: np.ones(len(w)),
        0.6,
        bounces=8,
        paths=PATHS,
        seed=2,
    )
    assert back_hits == 0
    furnace = np.zeros((9, 3))
    furnace[0] = np.sqrt(4 * np.pi)
    t = cgaprt.bake(
        v, f, normals, mode="interreflected", bounces=8, albedo=0.6, samples=SAMPLES, progress=False
    )
    shaded = cgaprt.shade(t[deepest], furnace)[:, 0]
    np.testing.assert_array_less(np.abs(shaded - ref.sum(axis=1)), bound(stderr[:, -1]))


def test_back_faces_black_inside_a_closed_box_two_sided_on_an_open_surface():
    """A triangle inside a closed box sees only the box's back faces: no light (direct or bounced).
    A
    floor under an open quad facing up sees that quad's back: its front's transfer comes back."""
    box = trimesh.creation.box(extents=[2, 2, 2])
    inner = np.array([[-0.1, -0.1, 0], [0.1, -0.1, 0], [0, 0.1, 0]])
    v = np.concatenate([box.vertices, inner])
    f = np.concatenate([box.faces, [[8, 9, 10]]])
    t = cgaprt.bake(
        v,
        f,
        mode="interreflected",
        bounces=2,
        albedo=0.9,
        samples=256,
        progress=False,
        return_info=True,
    )
    assert np.all(t.coeffs[8:] == 0) and t.coeffs[:8, 0].min() > 0.05
    assert t.info["mesh_checks"]["open_faces"] == 1  # the inner triangle; the box is closed
    floor, quad = (
        grid([-2, -2, 0], [4, 0, 0], [0, 4, 0], 4),
        grid([-1, -1, 1], [2, 0, 0], [0, 2, 0], 2),
    )
    v, f, n = combine(floor, quad)
    shadowed = cgaprt.bake(v, f, n, mode="shadowed", samples=1024, progress=False)
    bounced = cgaprt.bake(v, f, n, mode="interreflected", bounces=1, samples=1024, progress=False)
    centre = int(np.argmin(np.linalg.norm(v, axis=1)))  # the floor's centre, under the quad
    assert bounced[centre, 0] > shadowed[centre, 0] + 0.1


def test_repair_false_bakes_the_mesh_as_given():
    v, f, _ = dimpled_sphere_with_a_seam_and_a_flipped_face()
    repaired = cgaprt.bake(v, f, mode="shadowed", samples=64, progress=False, return_info=True)
    given = cgaprt.bake(
        v, f, mode="shadowed", samples=64, progress=False, return_info=True, repair=False
    )
    for key in (
        "seam_vertices",
        "winding_consistent",
        "flipped_faces",
        "open_faces",
    ):  # the checks run either way
        assert given.info["mesh_checks"][key] == repaired.info["mesh_checks"][key], key
    assert (
        not given.info["mesh_checks"]["repaired"]
        and given.info["mesh_checks"]["folded_vertices"] > 0
    )
    assert (
        given.info["mesh_hash"] == repaired.info["mesh_hash"]
    )  # the hash is of the user's faces either way
    _, first, inverse = np.unique(v, axis=0, return_index=True, return_inverse=True)
    twin = first[inverse.reshape(-1)]  # the first vertex at each position
    copies = np.flatnonzero(twin != np.arange(len(v)))
    # welded, a seam copy shades like its twin; as given, each copy has its own one-sided normal
    gap = lambda t: np.abs(t[copies, 0] - t[twin[copies], 0]).max()  # noqa: E731
    assert gap(repaired.coeffs) < 0.5 * gap(given.coeffs)


def test_a_face_doubled_back_to_back_is_dropped():
    """Scanned meshes hold faces repeated with the opposite winding: their normals cancel at their
    corners (zero transfer there). The repair drops the repeat: the bake is the clean mesh's, bit
    for bit."""
    s = trimesh.creation.icosphere(subdivisions=2)
    v, f = np.asarray(s.vertices), np.asarray(s.faces)
    doubled = np.concatenate([f, f[:1, ::-1]])
    kw = dict(mode="interreflected", bounces=1, samples=256, progress=False)
    clean = cgaprt.bake(v, f, **kw)
    t = cgaprt.bake(v, doubled, return_info=True, **kw)
    assert t.info["mesh_checks"]["duplicate_faces"] == 1 and np.array_equal(t.coeffs, clean)
    as_given = cgaprt.bake(v, doubled, repair=False, return_info=True, **kw)
    assert as_given.info["mesh_checks"]["duplicate_faces"] == 1 and not np.array_equal(
        as_given.coeffs, clean
    )
