"""Texel transfer in colour (cgaprt.prt.texels): an RGB albedo makes interreflected texel transfer
three-channel (H, W, n^2, 3). A white box beside a red wall at 1 bounce (the scene of
test_colour_bleeding): the box's side facing the wall turns red, and the texel bake matches the
independent path tracer (tests/support/path_tracer.py) channel by channel."""

import cgaprt
import numpy as np
import pytest
from cgaprt.cli import main
from cgaprt.io.coefficients import Coefficients, write_coefficients
from cgaprt.prt import texels
from cgaprt.render import renderer
from chromium import requires_browser
from node_tools import requires_node, validate
from path_tracer import trace
from test_colour_bleeding import WHITE, box_beside_a_red_wall
from test_interreflection import LIGHT_SH, bound, light
from test_texel_shading import EXPOSURE, SIZE, _light, viewer_texel_frame

pytest.importorskip("embreex")

PATHS = 40_000


def locate(v, f, points):
    """(face (P,), barycentrics (P, 3)) of surface points: the first face that contains each."""
    tri = v[f]
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    g = np.cross(b - a, c - a)
    g2 = (g * g).sum(1)
    faces, barys = [], []
    for q in np.asarray(points, np.float64):
        dist = np.abs(((q - a) * g).sum(1)) / np.sqrt(g2)
        l0 = (np.cross(c - b, q - b) * g).sum(1) / g2
        l1 = (np.cross(a - c, q - c) * g).sum(1) / g2
        inside = (dist < 1e-9) & (l0 > -1e-9) & (l1 > -1e-9) & (1 - l0 - l1 > -1e-9)
        i = int(np.flatnonzero(inside)[0])
        faces.append(i)
        barys.append([l0[i], l1[i], 1 - l0[i] - l1[i]])
    return np.array(faces), np.array(barys)


@pytest.fixture(scope="module")
def bleeding():
    v, f, n, albedo = box_beside_a_red_wall(n=2)
    t = texels.bake_texels(
        v, f, n, atlas_size=128, mode="interreflected", bounces=1, albedo=albedo, samples=1024
    )
    return v, f, n, albedo, t


def test_the_side_facing_a_red_wall_is_red_and_matches_the_path_tracer(bleeding):
    v, f, n, albedo, t = bleeding
    assert t.coeffs.shape == (128, 128, 9, 3) and t.channels == 3 and t.info["channels"] == 3
    facing = np.array([[0.3, 0.0, 0.25], [0.3, 0.125, 0.125], [0.3, -0.125, 0.375]])
    points = np.vstack([facing, [[0.8, 0.0, 0.25]]])  # the last faces away from the wall
    normals = np.array([[-1.0, 0, 0]] * 3 + [[1.0, 0, 0]])
    face, bary = locate(v, f, points)
    assert np.allclose(n[f[face]], normals[:, None])  # the faces the normals say
    shaded = t.shade(t.uv_at(face, bary), LIGHT_SH)
    r, g, b = shaded.T
    assert np.all(g == b) and np.all(r[:3] > 1.5 * g[:3]), shaded
    ref, stderr, back_hits = trace(
        v, f, n, points, normals, light, albedo[f[:, 0]], bounces=1, paths=PATHS, seed=3,
        point_albedo=np.tile(WHITE, (len(points), 1)),
    )  # fmt: skip
    assert back_hits == 0
    expected = ref.sum(axis=1)
    assert np.all(np.abs(shaded - expected) <= bound(stderr[:, 1])), (shaded, expected)
    assert abs(shaded[3, 0] - shaded[3, 1]) < 0.02 * shaded[3, 1], shaded[3]


def test_each_channel_is_the_grey_bake_with_that_channels_albedo(bleeding):
    v, f, n, albedo, _ = bleeding
    kw = dict(atlas_size=64, mode="interreflected", bounces=2, samples=128)
    rgb = texels.bake_texels(v, f, n, albedo=albedo, **kw)
    for c in range(3):
        grey = texels.bake_texels(v, f, n, albedo=np.ascontiguousarray(albedo[:, c]), **kw)
        assert grey.channels == 1
        np.testing.assert_allclose(
            rgb.coeffs[..., c], grey.coeffs, rtol=0, atol=1e-6 * np.abs(grey.coeffs).max()
        )


def test_a_grey_albedo_keeps_one_channel_bit_for_bit(bleeding):
    v, f, n, _, _ = bleeding
    kw = dict(atlas_size=64, mode="interreflected", bounces=1, samples=64)
    one = texels.bake_texels(v, f, n, albedo=0.5, **kw)
    for grey in [(0.5, 0.5, 0.5), np.full((len(v), 3), 0.5, np.float32)]:
        t = texels.bake_texels(v, f, n, albedo=grey, **kw)
        assert t.info["channels"] == 1 and np.array_equal(t.coeffs, one.coeffs)


@pytest.mark.parametrize("bits", [None, 8])
def test_rgb_texel_file_round_trip(bleeding, tmp_path, bits):
    t = bleeding[4]
    path = tmp_path / "t.npz"
    storage = texels.save_texels(path, t, bits=bits)
    back = texels.load_texels(path)
    assert back.coeffs.shape == t.coeffs.shape and back.info["channels"] == 3
    mask = t.coverage > 0
    err = np.abs(back.coeffs[mask] - t.coeffs[mask]).max()
    assert err <= storage["max_abs"] * (1 + 1e-6) + 1e-7
    assert err <= (1e-3 if bits is None else 4e-3) * np.abs(t.coeffs).max()


def test_bad_rgb_albedo_is_refused(bleeding):
    v, f, n, _, _ = bleeding
    for albedo, message in [((0.5, np.nan, 0.5), "finite"), ((0.5, 0.5), r"\(3,\) or")]:
        with pytest.raises(ValueError, match=f"albedo: .*{message}"):
            texels.bake_texels(v, f, n, atlas_size=32, albedo=albedo, samples=16)


def test_shade_rgb_transfer_with_one_light_channel(bleeding):
    t = bleeding[4]
    uv = np.array([[0.3, 0.4], [0.61, 0.52]])
    grey_light = LIGHT_SH[:, 0]
    np.testing.assert_allclose(t.shade(uv, grey_light), t.shade(uv, LIGHT_SH), rtol=1e-12)


# --- the base colour texture, sampled per texel ---------------------------------------------


def write_textured_quad(path, left=(255, 0, 0), right=(128, 128, 128), wrap=33071):
    """A unit quad in z = 0 (facing +z), TEXCOORD_0 = (x, y), whose material's baseColorTexture is
    a 4 x 4 PNG: the left two columns ``left``, the right two ``right`` (8-bit sRGB)."""
    import base64
    import io
    import json

    from PIL import Image

    img = np.zeros((4, 4, 3), np.uint8)
    img[:, :2], img[:, 2:] = left, right
    png = io.BytesIO()
    Image.fromarray(img).save(png, format="PNG")
    pos = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float32)
    uv = pos[:, :2].copy()
    idx = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    blobs = [pos.tobytes(), uv.tobytes(), idx.tobytes(), png.getvalue()]
    views, data = [], b""
    for b in blobs:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(b)})
        data += b + b"\0" * (-len(b) % 4)
    doc = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2,
                                    "material": 0}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
        "bufferViews": views,
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"wrapS": wrap, "wrapT": wrap}],
        "images": [{"bufferView": 3, "mimeType": "image/png"}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:;base64," + base64.b64encode(data).decode()}],
    }  # fmt: skip
    path.write_text(json.dumps(doc))
    return path


def test_base_colour_texture_is_each_texels_albedo(tmp_path):
    """Unshadowed, so T is the albedo times the same rays' sum: the RGB bake over the albedo-1
    bake gives each texel's albedo, which must be the texture's linear colour at its UV (red left,
    sRGB grey 128 = 0.2158605 linear right; the texture's bilinear blend only within half an
    image pixel, 1/8, of u = 0.5)."""
    quad = write_textured_quad(tmp_path / "quad.gltf")
    kw = ["--mode", "unshadowed", "--samples", "64", "--up", "z", "--atlas-size", "32"]
    assert (
        main(["bake-texels", str(quad), "-o", str(tmp_path / "c.npz"), "--albedo", "file", *kw])
        == 0
    )
    assert main(["bake-texels", str(quad), "-o", str(tmp_path / "w.npz"), "--float32", *kw]) == 0
    rgb, white = texels.load_texels(tmp_path / "c.npz"), texels.load_texels(tmp_path / "w.npz")
    assert rgb.atlas.source == "TEXCOORD_0" and rgb.channels == 3
    baked = rgb.coverage >= texels.COVERAGE["baked"]
    albedo = rgb.coeffs[..., 0, :] / white.coeffs[..., 0, None]  # coefficient 0 > 0 facing up
    u = (np.arange(32) + 0.5) / 32
    left = baked & (u < 0.5 - 1 / 8)[None, :]
    right = baked & (u > 0.5 + 1 / 8)[None, :]
    assert left.sum() > 100 and right.sum() > 100
    grey = ((128 / 255 + 0.055) / 1.055) ** 2.4
    np.testing.assert_allclose(albedo[left], np.tile([1.0, 0, 0], (left.sum(), 1)), atol=2e-3)
    np.testing.assert_allclose(albedo[right], np.full((right.sum(), 3), grey), rtol=2e-3)
    mid = baked & (np.abs(u - 0.5) < 1 / 16)[None, :]  # between: a blend of the two
    assert np.all((albedo[mid, 1] > 0.01) & (albedo[mid, 1] < grey - 0.01))


def test_base_colour_sampling_wraps_as_the_sampler_says():
    from cgaprt.io.base_colour import sample_image

    img = np.zeros((1, 4, 1))
    img[0, 0] = 1.0  # column 0 lit
    uv = np.array([[0.0, 0.5]])  # halfway between column 3 (wrapped) and column 0
    assert sample_image(img, uv, ("repeat", "repeat"))[0, 0] == pytest.approx(0.5)
    assert sample_image(img, uv, ("clamp", "clamp"))[0, 0] == pytest.approx(1.0)
    assert sample_image(img, np.array([[-0.125, 0.5]]), ("mirror", "mirror"))[0, 0] == 1.0


def test_bad_base_colour_texture_is_one_line(tmp_path, capsys):
    quad = write_textured_quad(tmp_path / "quad.gltf", wrap=12345)
    out = tmp_path / "c.npz"
    assert main(["bake-texels", str(quad), "-o", str(out), "--albedo", "file", "--up", "z"]) != 0
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and str(quad) in err and not out.exists()
    assert err.endswith("samplers[0].wrapS: 12345 is not a glTF wrap mode"), err


# --- RGB texel transfer through the export, cgaprt render and the viewer -----------------------


def test_rgb_render_is_each_channel_rendered_alone(bleeding):
    """The GLSL's three-channel path (channel c's layers after channel c - 1's) against its
    one-channel path fed channel c's texture and light."""

    v, f, _, _, t = bleeding
    light = LIGHT_SH * [1.0, 0.7, 0.4]
    kw = dict(size=(160, 120), azimuth_deg=-120, elevation_deg=20, up="z")
    rgb = renderer.render_texels(v, f, t.atlas.uvs, t.coeffs, light, **kw)
    for c in range(3):
        one = renderer.render_texels(v, f, t.atlas.uvs, t.coeffs[..., c], light[:, c], **kw)
        np.testing.assert_allclose(rgb[..., c], one[..., c], rtol=1e-5, atol=1e-6)
    assert (rgb[..., 3] > 0.5).sum() > 1000


@pytest.fixture(scope="module")
def rgb_export(bleeding, tmp_path_factory):
    import trimesh

    v, f = bleeding[:2]
    d = tmp_path_factory.mktemp("texel_rgb")
    trimesh.Trimesh(v, f, process=False).export(d / "wall.obj")
    mesh = str(d / "wall.obj")
    write_coefficients(d / "light.json", Coefficients(_light(), cs_phase=False, source="test"))
    jobs = [
        ["bake", mesh, "-o", d / "t.npz", "--samples", "64", "--no-progress"],
        ["bake-texels", mesh, "-o", d / "x.npz", "--samples", "256", "--atlas-size", "128",
         "--mode", "interreflected", "--albedo", "0.8,0.35,0.2"],
        ["export", mesh, "--transfer", d / "t.npz", "--texels", d / "x.npz",
         "--coeffs", d / "light.json", "-o", d / "scene.glb"],
    ]  # fmt: skip
    for job in jobs:
        assert main([str(a) for a in job]) == 0, job
    return d


def test_rgb_export_has_one_texture_per_channel(rgb_export):
    from cgaprt.io import gltf_extensions as ext
    from cgaprt.io.gltf_read import load_document
    from cgaprt.render.viewer_texels import texel_config

    stored = texels.load_texels(rgb_export / "x.npz").coeffs.astype(np.float16)
    d = load_document(rgb_export / "scene.glb")
    e = d.doc["meshes"][0]["primitives"][0]["extensions"][ext.TEXEL_EXTENSION]
    assert e["channels"] == 3 and e["layers"] == 3 and "texture" not in e["accessors"]
    for c, name in enumerate(("texture_R", "texture_G", "texture_B")):
        words = d.accessor(e["accessors"][name]).view(np.float16)
        assert np.array_equal(words.reshape(-1), ext.texel_layers(stored[..., c]).reshape(-1))
    config = texel_config(rgb_export / "scene.glb", 3)
    assert config["channels"] == 3 and len(config["textures"]) == 3


@requires_browser
def test_viewer_shows_rgb_texels_as_cgaprt_render(rgb_export):
    """The page's frame of the RGB export against render_texels with the page's camera and light
    (mean <= 2/255, p99 <= 8/255 over covered pixels, as for one channel)."""
    g = cgaprt.read_gltf(rgb_export / "scene.glb")
    tex = texels.load_texels(rgb_export / "x.npz")
    light = _light()  # z-up, as the export's --coeffs (the page turns it by the identity)
    cam = renderer.frame_mesh(g["positions"], SIZE, azimuth_deg=-60, elevation_deg=25, up="y")
    img = renderer.render_texels(
        g["positions"], g["faces"], tex.atlas.uvs, tex.coeffs, light, SIZE, camera=cam
    )
    want = renderer.to_display(img, exposure=EXPOSURE)
    got = viewer_texel_frame(rgb_export / "scene.glb")
    d = np.abs(got.astype(np.float64) - want)[img[..., 3] > 0.5]
    mean, p99 = d.mean(), np.percentile(d, 99)
    print(f"viewer vs render --texels (RGB): mean {mean:.3f}/255, p99 {p99:.1f}/255")
    assert mean <= 2 and p99 <= 8, (mean, p99)
    red = want[..., 0].astype(float) - want[..., 2]
    assert np.percentile(red[img[..., 3] > 0.5], 50) > 10  # the albedo's colour shows


@pytest.mark.parametrize("bands", [1, 2, 3, 5, 8])
@pytest.mark.parametrize("channels", [1, 3])
def test_generated_lookup_sums_every_coefficient(bands, channels):
    """The generated GLSL (glsl/texel_transfer.glsl) through render_texels on a texture whose
    texels are all the same random coefficients: every covered pixel is shade_texels's value, so
    each coefficient reaches its own light coefficient through the layer packing, at band counts
    that fill the last RGBA layer by 1, 4 and 1 (1, 2/8, 3/5 bands)."""

    rng = np.random.default_rng(bands * 10 + channels)
    n2 = bands * bands
    shape = (4, 4, n2) + ((3,) if channels == 3 else ())
    texel = rng.uniform(-1, 1, shape[2:]).astype(np.float32)
    coeffs = np.broadcast_to(texel, shape).copy()
    light = rng.uniform(-1, 1, (n2, 3))
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float64)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    uvs = v[f][..., :2]
    img = renderer.render_texels(v, f, uvs, coeffs, light, size=(64, 64), elevation_deg=60)
    covered = img[..., 3] == 1  # whole pixels (the edge's are blended with the background)
    want = texels.shade_texels(
        texels.TexelTransfer(coeffs, np.full((4, 4), 2, np.uint8), None), [[0.5, 0.5]], light
    )[0]
    assert covered.sum() > 500
    np.testing.assert_allclose(img[covered][:, :3], np.broadcast_to(want, (covered.sum(), 3)),
                               rtol=1e-5, atol=1e-5 * np.abs(light).sum())  # fmt: skip


@requires_node
def test_khronos_validator_accepts_rgb_texel_exports(rgb_export, tmp_path):
    """float16 (the fixture's) and uint8 RGB exports: 0 errors and 0 warnings; the uint8 one's
    scale and bias are channel-major (channel c's coefficient i at c n^2 + i) and dequantise the
    accessors' codes to the .npz's values."""
    from cgaprt.io import gltf_extensions as ext
    from cgaprt.io.gltf_read import load_document

    mesh = str(rgb_export / "wall.obj")
    job = ["bake-texels", mesh, "-o", tmp_path / "x8.npz", "--samples", "64", "--atlas-size", "64",
           "--mode", "interreflected", "--albedo", "0.8,0.35,0.2", "--quantize", "8"]  # fmt: skip
    assert main([str(a) for a in job]) == 0
    out = tmp_path / "x8.gltf"
    assert main(["export", mesh, "--transfer", str(rgb_export / "t.npz"), "--texels",
                 str(tmp_path / "x8.npz"), "-o", str(out)]) == 0  # fmt: skip
    for report in validate(rgb_export / "scene.glb", out):
        assert (report["errors"], report["warnings"]) == (0, 0), report["messages"]
    d = load_document(out)
    e = d.doc["meshes"][0]["primitives"][0]["extensions"][ext.TEXEL_EXTENSION]
    want = texels.load_texels(tmp_path / "x8.npz").coeffs  # dequantised (H, W, 9, 3)
    scale, bias = np.reshape(e["scale"], (3, 9)), np.reshape(e["bias"], (3, 9))
    for c, name in enumerate(("texture_R", "texture_G", "texture_B")):
        codes = d.accessor(e["accessors"][name]).reshape(e["layers"], 64, 64, 4)
        q = codes.transpose(1, 2, 0, 3).reshape(64, 64, -1)[..., :9]
        got = q * scale[c].astype(np.float32).astype(np.float64) + bias[c].astype(np.float32)
        np.testing.assert_allclose(got, want[..., c], rtol=0, atol=1e-6 * np.abs(want).max())


def test_cgaprt_render_draws_an_rgb_texel_file(rgb_export, tmp_path):
    """`cgaprt render --texels` on the RGB bake (albedo 0.8, 0.35, 0.2): the lit surfaces come out
    in the albedo's order of channels."""
    from PIL import Image

    out = tmp_path / "x.png"
    args = ["render", str(rgb_export / "wall.obj"), "--texels", str(rgb_export / "x.npz")]
    assert main([*args, "--env", "builtin:paper", "--size", "160x120", "-o", str(out)]) == 0
    img = np.asarray(Image.open(out).convert("RGB")).astype(np.float64)
    lit = img.sum(axis=2) > 60
    r, g, b = img[lit].mean(axis=0)
    assert lit.sum() > 1000 and r > g > b, (r, g, b)
