"""Shading from texel transfer: `cgaprt render --texels` (render_texels on Mesa llvmpipe) and the
viewer's WebGL2 page (texels.js, Debian's chromium on SwiftShader) draw a texel export alike, and
the texel render has no saw-tooth where the box meets the ground, which the per-vertex render of the
same low-poly scene has (tests/python/test_texels.py's scene: ground vertices 0.88 apart)."""

import base64
import io

import cgaprt
import numpy as np
import pytest
import trimesh
from cgaprt.cli import main
from cgaprt.io.coefficients import Coefficients, write_coefficients
from cgaprt.io.engine_formats import from_y_up, to_y_up
from cgaprt.io.transfer import load_transfer
from cgaprt.prt.texels import load_texels
from cgaprt.render import renderer as render
from cgaprt.render.viewer import ViewerServer
from chromium import CHROMIUM, FLAGS, requires_browser, sync_playwright
from test_texels import BOX_ANGLE, BOX_CENTRE, low_poly_scene

pytest.importorskip("embreex")

SIZE = (320, 240)
EXPOSURE = 0.9
BOX_HALF = 0.4  # the box of low_poly_scene: 0.8 wide, standing on the ground (z = 0)


def _light(sun=(0.4, -0.3, 0.85)):
    """A sun lobe plus sky, (9, 3) RGB, z-up."""
    sun = np.asarray(sun, dtype=np.float64) / np.linalg.norm(sun)
    light = 3.0 * cgaprt.sh_eval(sun[None], 3)[0]
    light[0] += 0.8 * np.sqrt(4 * np.pi)
    return np.stack([light, 0.95 * light, 0.9 * light], axis=1)  # (9, 3), slightly warm


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """The low-poly scene's per-vertex and texel bakes (128² atlas, 512 samples: little Monte
    Carlo noise in the profiles below) and their .glb."""
    d = tmp_path_factory.mktemp("texel_shading")
    v, f, _ = low_poly_scene()
    trimesh.Trimesh(v, f, process=False).export(d / "lp.obj")
    write_coefficients(d / "light.json", Coefficients(_light(), cs_phase=False, source="test"))
    mesh, fast = str(d / "lp.obj"), ["--samples", "512", "--up", "z"]
    jobs = [
        ["bake", mesh, "-o", d / "t.npz", *fast, "--no-progress"],
        ["bake-texels", mesh, "-o", d / "x.npz", *fast, "--atlas-size", "128"],
        ["export", mesh, "--transfer", d / "t.npz", "--texels", d / "x.npz",
         "--coeffs", d / "light.json", "-o", d / "scene.glb"],
    ]  # fmt: skip
    for job in jobs:
        assert main([str(a) for a in job]) == 0, job
    return d


def _grab(page):
    page.evaluate(
        "async () => { await window.cgaprt.nextFrame(); await window.cgaprt.nextFrame(); }"
    )
    url = page.evaluate("document.getElementById('view').toDataURL('image/png')")
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB"))


def viewer_texel_frame(glb, rotor=None):
    """The viewer page's frame of a texel export (uint8 RGB), the light turned by ``rotor`` when
    given; fails on any page or console error."""
    server = ViewerServer(glb, port=0, size=SIZE, exposure=EXPOSURE, background="flat").start()
    errors = []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
            page = browser.new_page(viewport={"width": SIZE[0] + 40, "height": SIZE[1] + 200})
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.goto(server.url)
            page.evaluate("window.cgaprt.ready")
            assert page.evaluate("window.cgaprt.texels") is True
            if rotor is not None:
                page.evaluate(f"window.cgaprt.setRotor({', '.join(str(float(c)) for c in rotor)})")
            got = _grab(page)
            browser.close()
    finally:
        server.stop()
    assert not errors, errors
    return got


@requires_browser
@pytest.mark.parametrize("axis, degrees", [((0, 1, 0), 0.0), ((1, 0.3, 0.2), 70.0)])
def test_viewer_matches_cgaprt_render(scene, axis, degrees):
    """The page's frame against render_texels with the page's camera (the glTF world, y up) and the
    light turned as the page turns it (the rotor acts in the glTF frame; the texels are z-up)."""
    q = cgaprt.Rotor.from_axis_angle(axis, np.radians(degrees)).as_array()
    g = cgaprt.read_gltf(scene / "scene.glb")
    tex = load_texels(scene / "x.npz")
    assert len(g["faces"]) == len(tex.atlas.uvs)
    light = from_y_up(cgaprt.rotate(to_y_up(_light()), q))
    cam = render.frame_mesh(g["positions"], SIZE, azimuth_deg=-60, elevation_deg=25, up="y")
    img = render.render_texels(g["positions"], g["faces"], tex.atlas.uvs, tex.coeffs, light,
                               SIZE, camera=cam)  # fmt: skip
    want = render.to_display(img, exposure=EXPOSURE)
    got = viewer_texel_frame(scene / "scene.glb", q)
    covered = img[..., 3] > 0.5
    d = np.abs(got.astype(np.float64) - want)[covered]
    mean, p99 = d.mean(), np.percentile(d, 99)
    print(f"viewer vs render --texels: mean {mean:.3f}/255, p99 {p99:.1f}/255")
    assert mean <= 2 and p99 <= 8, (mean, p99)


def _boundary_spread(image, cam):
    """Along the box's camera-facing bottom edge (the middle 80%, away from the corners): for each
    of 60 positions s, the distance from the wall at which the ground's luminance first climbs
    half way from its value at the wall (2 mm out) to its value 0.5 out, read from the image's
    pixels at the projected ground points. Returns the RMS deviation of that distance from its
    quadratic trend over s (the saw-tooth; the trend is the corners' slow influence) and its
    mean."""
    a = BOX_ANGLE
    along = np.array([np.cos(a), np.sin(a)])
    out = np.array([np.sin(a), -np.cos(a)])  # the wall's outward normal, towards the camera
    dist = np.linspace(0.002, 0.5, 250)
    found = []
    lum = render.luminance(np.maximum(image[..., :3], 0))
    h, w = lum.shape
    for s in np.linspace(-0.8, 0.8, 60) * BOX_HALF:
        xy = BOX_CENTRE + s * along + (BOX_HALF + dist)[:, None] * out
        p = np.c_[xy, np.zeros(len(xy)), np.ones(len(xy))] @ cam.mvp().T
        ndc = p[:, :2] / p[:, 3:]
        col = np.clip(((ndc[:, 0] + 1) / 2 * w).astype(int), 0, w - 1)
        row = np.clip(((1 - ndc[:, 1]) / 2 * h).astype(int), 0, h - 1)
        profile = lum[row, col]
        half = (profile[0] + profile[-1]) / 2
        found.append(dist[np.argmax(profile >= half)])
    found = np.array(found)
    trend = np.polyval(np.polyfit(np.arange(len(found)), found, 2), np.arange(len(found)))
    return float(np.sqrt(np.mean((found - trend) ** 2))), float(found.mean())


def test_no_saw_tooth_at_the_box_base(scene):
    v, f, _ = low_poly_scene()
    size = (800, 600)
    cam = render.frame_mesh(v, size, azimuth_deg=-60, elevation_deg=35)
    t = load_transfer(scene / "t.npz")
    tex = load_texels(scene / "x.npz")
    light = _light(sun=(-0.3, 0.64, 0.7))  # from behind the box: its shadow falls on this edge
    per_vertex = render.render_prt(v, f, t.coeffs, light, size, camera=cam)
    per_texel = render.render_texels(v, f, tex.atlas.uvs, tex.coeffs, light, size, camera=cam)
    sv, mv = _boundary_spread(per_vertex, cam)
    st, mt = _boundary_spread(per_texel, cam)
    print(f"shadow boundary along the edge: vertex RMS {sv:.4f} (mean {mv:.3f}), "
          f"texel RMS {st:.4f} (mean {mt:.3f})")  # fmt: skip
    assert st < 0.3 * sv, (st, sv)


def test_render_texels_refuses_another_mesh(scene, tmp_path, capsys):
    other = trimesh.creation.box().export(tmp_path / "box.obj")
    assert other is not None
    args = ["render", str(tmp_path / "box.obj"), "--up", "z", "--texels", str(scene / "x.npz"),
            "--env", "builtin:paper", "-o", str(tmp_path / "out.png")]  # fmt: skip
    assert main(args) != 0
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "baked for another mesh" in err, err
    assert not (tmp_path / "out.png").exists()
