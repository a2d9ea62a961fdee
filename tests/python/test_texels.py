"""Per-texel transfer (cgaprt.prt.texels, cgaprt.io.uv_atlas): accuracy against brute-force ray
casting at random surface points of a low-poly box and sphere on a ground plane (beside the
per-vertex bake at the same points), agreement across UV seams, storage and the command line."""

import cgaprt
import numpy as np
import pytest
from cgaprt.apps import assets
from cgaprt.io import uv_atlas
from cgaprt.prt import texels
from ray_reference import brute_force_shadowed

SAMPLES, BANDS, SEED = 256, 3, 0
BOX_CENTRE, BOX_ANGLE = np.array([0.85, 0.75]), np.radians(25.0)


def low_poly_scene():
    """The demo's ground, sphere and box (no knot), 620 triangles."""
    v, f = assets._merge(
        [
            assets.plane(half=2.2, n=5),
            assets.uv_sphere((-0.95, 0.55, 0.55), 0.55, 24, 13),
            assets.box((0.85, 0.75, 0.4), (0.8, 0.8, 0.8), angle_z_deg=25.0, n=2),
        ]
    )
    return v, f, assets.vertex_normals(v, f)


def _light():
    sun = np.array([0.4, -0.3, 0.85])
    sun /= np.linalg.norm(sun)
    light = 3.0 * cgaprt.sh_eval(sun[None], BANDS)[0]
    light[0] += 0.8 * np.sqrt(4 * np.pi)
    return light


@pytest.fixture(scope="module")
def scene():
    v, f, n = low_poly_scene()
    t = texels.bake_texels(v, f, n, atlas_size=256, samples=SAMPLES, bands=BANDS, seed=SEED)
    return v, f, n, t


def _visible_points(v, f, count, seed):
    """Random points, uniform by area, on the surface one can see: not the box's bottom face and
    not the ground under the box (both inside the closed box / the ground)."""
    rng = np.random.default_rng(seed)
    tri = v[f]
    g = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(g, axis=1)
    face = rng.choice(len(f), size=4 * count, p=area / area.sum())
    r1, r2 = rng.random((2, 4 * count))
    s = np.sqrt(r1)
    bary = np.stack([1 - s, s * (1 - r2), s * r2], axis=1)
    p = np.einsum("kc,kcd->kd", bary, tri[face])
    d = p[:, :2] - BOX_CENTRE
    x = d[:, 0] * np.cos(BOX_ANGLE) + d[:, 1] * np.sin(BOX_ANGLE)
    y = -d[:, 0] * np.sin(BOX_ANGLE) + d[:, 1] * np.cos(BOX_ANGLE)
    under_box = (np.abs(x) < 0.4) & (np.abs(y) < 0.4) & (p[:, 2] < 1e-6)
    bottom = (g[face, 2] < -0.5 * 2 * area[face]) & (p[:, 2] < 0.01)
    keep = np.flatnonzero(~under_box & ~bottom)[:count]
    return face[keep], bary[keep], p[keep]


def test_texel_shading_matches_brute_force_rays_and_beats_the_vertex_bake(scene):
    v, f, n, t = scene
    face, bary, p = _visible_points(v, f, 1000, seed=1)
    normal = np.einsum("kc,kcd->kd", bary, n[f[face]])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    ref = brute_force_shadowed(p, normal, v, f, SAMPLES, SEED, t.info["ray_offset"], BANDS)
    light = _light()
    truth = ref @ light
    scale = np.percentile(truth, 99)
    texel_err = np.abs(t.shade(t.uv_at(face, bary), light) - truth) / scale
    tv = cgaprt.bake(v, f, n, bands=BANDS, samples=SAMPLES, seed=SEED, progress=False)
    vertex = np.einsum("kc,kcd->kd", bary, tv[f[face]]) @ light
    vertex_err = np.abs(vertex - truth) / scale
    print(
        f"texels: mean {texel_err.mean():.4f} max {texel_err.max():.4f}; "
        f"vertices: mean {vertex_err.mean():.4f} max {vertex_err.max():.4f}"
    )
    assert texel_err.mean() <= 0.01 and texel_err.max() <= 0.05
    assert texel_err.mean() < vertex_err.mean() / 5 and texel_err.max() < vertex_err.max()


def _seam_edges(v, f, n, uvs):
    """Edges two faces share by position, with the same normals on both sides (not a crease) but
    different UVs: (UVs of the two endpoints on side one, the same on side two), each (E, 2, 2)."""
    key = np.unique(np.round(v, 6), axis=0, return_inverse=True)[1].reshape(-1)
    tri = v[f]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    edges = {}
    for fi in np.flatnonzero(area > 1e-12):
        for k in range(3):
            a, b = (k, (k + 1) % 3)
            e = tuple(sorted((key[f[fi, a]], key[f[fi, b]])))
            edges.setdefault(e, []).append((fi, a, b))
    one, two = [], []
    for lst in edges.values():
        if len(lst) != 2:
            continue
        (f1, a1, b1), (f2, a2, b2) = lst
        if key[f[f1, a1]] != key[f[f2, a2]]:
            a2, b2 = b2, a2
        if (
            np.abs(n[f[f1, a1]] - n[f[f2, a2]]).max() > 1e-3
            or np.abs(n[f[f1, b1]] - n[f[f2, b2]]).max() > 1e-3
        ):
            continue
        s1 = uvs[f1, [a1, b1]]
        s2 = uvs[f2, [a2, b2]]
        if np.abs(s1 - s2).max() > 1e-6:
            one.append(s1)
            two.append(s2)
    return np.array(one), np.array(two)


def test_shading_agrees_across_uv_seams(scene):
    v, f, n, t = scene
    one, two = _seam_edges(v, f, n, t.atlas.uvs)
    assert len(one) > 20  # the sphere is cut into charts, and the box and ground are charts
    s = np.linspace(0.02, 0.98, 9)[None, :, None]
    a = (one[:, :1] * (1 - s) + one[:, 1:] * s).reshape(-1, 2)
    b = (two[:, :1] * (1 - s) + two[:, 1:] * s).reshape(-1, 2)
    light = _light()
    scale = np.percentile(t.shade(t.uv_at(*_visible_points(v, f, 1000, 2)[:2]), light), 99)
    diff = np.abs(t.shade(a, light) - t.shade(b, light)) / scale
    print(f"{len(one)} seam edges, max difference {diff.max():.4f} of the 99th percentile")
    assert diff.max() <= 0.01


def test_gutters_are_filled_and_inside_texels_are_handled(scene):
    _, _, _, t = scene
    c = t.coverage
    assert t.info["texels_inside"] > 0  # the ground under the box
    assert t.info["texels_moved"] > 0  # ground texels straddling the box's walls
    # every texel a bilinear lookup of a baked texel touches holds a value
    baked = np.isin(c, [texels.COVERAGE["baked"], texels.COVERAGE["moved"]])
    grown = baked.copy()
    grown[1:] |= baked[:-1]
    grown[:-1] |= baked[1:]
    grown[:, 1:] |= grown[:, :-1].copy()
    grown[:, :-1] |= grown[:, 1:].copy()
    assert np.all(c[grown] != texels.COVERAGE["empty"])


def test_storage_float16_and_quantised(scene, tmp_path):
    _, _, _, t = scene
    err = texels.save_texels(tmp_path / "t.npz", t)
    back = texels.load_texels(tmp_path / "t.npz")
    assert back.coeffs.shape == t.coeffs.shape and err["encoding"] == "float16"
    assert np.allclose(back.coeffs, t.coeffs, atol=1e-3)
    for bits, tol in ((8, 0.01), (16, 1e-4)):
        err = texels.save_texels(tmp_path / f"q{bits}.npz", t, bits=bits)
        back = texels.load_texels(tmp_path / f"q{bits}.npz")
        measured = np.abs(back.coeffs - t.coeffs)[t.coverage > 0].max()
        assert measured <= err["max_abs"] * 1.01 + 1e-7
        assert err["max_relative_to_peak"] < tol
        assert back.info["storage"]["encoding"] == f"uint{bits}"


def test_interreflection_adds_light_and_converges():
    v, f, n = low_poly_scene()
    atlas = uv_atlas.generate_atlas(v, f, n, atlas_size=64)
    kw = dict(atlas=atlas, samples=64, bands=2, albedo=0.7)
    shadowed = texels.bake_texels(v, f, n, mode="shadowed", **kw)
    one = texels.bake_texels(v, f, n, mode="interreflected", bounces=1, **kw)
    two = texels.bake_texels(v, f, n, mode="interreflected", bounces=2, **kw)
    m = shadowed.coverage >= texels.COVERAGE["baked"]
    d1 = (one.coeffs[..., 0] - shadowed.coeffs[..., 0])[m]
    d2 = (two.coeffs[..., 0] - one.coeffs[..., 0])[m]
    assert d1.min() >= -1e-6 and d1.mean() > 0.005
    assert 0 <= d2.mean() < d1.mean()


def test_rasterisation_is_conservative_and_mesh_uvs_are_used_as_given():
    # one triangle much smaller than a texel still gets its texel
    uvs = np.array([[[0.501, 0.501], [0.502, 0.501], [0.501, 0.502]]], dtype=np.float32)
    atlas = uv_atlas.UVAtlas(uvs=uvs, width=16, height=16, padding=2, source="given")
    texel, face, bary = uv_atlas.rasterise(atlas)
    assert list(texel) == [8 * 16 + 8] and list(face) == [0]
    assert np.allclose(bary.sum(1), 1)
    v, f, n = low_poly_scene()
    own = uv_atlas.generate_atlas(v, f, n, atlas_size=64).uvs
    a = uv_atlas.atlas_from_uvs(v, f, own, atlas_size=32, source="TEXCOORD_1")
    assert a.width == 32 and np.array_equal(a.uvs, own) and a.source == "TEXCOORD_1"
    assert uv_atlas.overlapping_texels(own, 64, 64) == 0
    with pytest.raises(ValueError, match="outside"):
        uv_atlas.atlas_from_uvs(v, f, own + 1.5)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--atlas-size", "4"], "--atlas-size must be between 8 and 8192"),
        (["--atlas-size", "big"], "--atlas-size must be an integer"),
        (["--texel-density", "-2"], "--texel-density must be a positive finite number"),
        (["--texel-density", "nan"], "--texel-density must be a positive finite number"),
        (["--texel-density", "1e9"], "texel_density: 1e+09 texels per unit"),
        (["--atlas-size", "64", "--texel-density", "10"], "not allowed with argument"),
    ],
)
def test_cli_refuses_bad_atlas_options_in_one_line(tmp_path, args, message):
    from conftest import cli_process

    out = tmp_path / "t.npz"
    r = cli_process("bake-texels", "builtin:sphere", "-o", out, *args)
    assert r.returncode != 0 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cgaprt bake-texels: error:"), r.stderr
    assert message in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_cli_bakes_a_small_atlas(tmp_path):
    from conftest import cli_process

    out = tmp_path / "t.npz"
    r = cli_process(
        "bake-texels", "builtin:sphere", "-o", out, "--atlas-size", "64", "--samples", "32"
    )
    assert r.returncode == 0, r.stderr
    assert "wrote" in r.stdout and "storage float16" in r.stdout
    t = texels.load_texels(out)
    assert t.coeffs.shape[2] == 9 and t.info["atlas"]["source"] == "xatlas"
