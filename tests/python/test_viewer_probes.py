"""`cgaprt view` on a .glb with a CGAPRT_probe_volume: the moving sphere and box lit per pixel by
the probe grid, in Debian's chromium (playwright, headless, SwiftShader WebGL2). The page's pixels
are compared with cgaprt's Python sampler (render/probe_sampler.py) at the objects' surface points,
found here by casting each pixel's ray at the exact sphere and box (an independent path: the page
reads the probes from the .glb, the reference from the .npz they were exported from)."""

import base64
import io
import json

import cgaprt
import numpy as np
import pytest
import trimesh
from cgaprt.cli import main
from cgaprt.core.conventions import Z_UP_FROM_Y_UP
from cgaprt.io.coefficients import Coefficients, write_coefficients
from cgaprt.io.engine_formats import from_y_up
from cgaprt.prt.probes import load_probes
from cgaprt.render import renderer as render
from cgaprt.render.probe_sampler import probe_irradiance
from cgaprt.render.viewer import ViewerServer
from chromium import CHROMIUM, FLAGS, requires_browser, sync_playwright
from probe_scenes import voxel_mesh

pytest.importorskip("embreex")

SIZE = (320, 240)
K1 = np.sqrt(3 / (4 * np.pi))
F = Z_UP_FROM_Y_UP  # glTF world -> the bake's z-up frame
# bake-frame (z-up) centres: in the open, and under the roof; the box aside in the open
SPHERE_LIT, SPHERE_SHADE, BOX = (0.45, 0.45, 0.2), (1.55, 0.45, 0.2), (0.3, 0.8, 0.15)
ROTOR = tuple(cgaprt.Rotor.from_axis_angle((1.0, 0.2, 0.4), 80, degrees=True).as_array())


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """A floor 2 x 1 with a roof over its x > 1 half (z-up), its transfer, a small probe bake and
    a light mostly from above, exported as one .glb."""
    d = tmp_path_factory.mktemp("viewer_probes")
    occ = np.zeros((4, 2, 3), bool)
    occ[:, :, 0] = True  # the floor, z in [-0.1, 0]
    occ[2:, :, 2] = True  # the roof, z in [0.6, 0.7] over x in [1, 2]
    v, f, _ = voxel_mesh([0, 0.5, 1, 1.5, 2], [0, 0.5, 1], [-0.1, 0, 0.6, 0.7], occ)
    trimesh.Trimesh(v, f, process=True).export(d / "shelter.obj")
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi) * np.array([0.3, 0.27, 0.24])
    light[2] = 0.55 / K1  # + z: from above
    light[3] = [0.2 / K1, 0.15 / K1, 0.1 / K1]  # + x
    light[6] = 0.3
    write_coefficients(d / "light.json", Coefficients(light, cs_phase=False, source="test"))
    mesh = str(d / "shelter.obj")
    fast = ["--samples", "64", "--no-progress"]
    jobs = [
        ["bake", mesh, "-o", d / "t.npz", *fast],
        ["bake-probes", mesh, "-o", d / "p.npz", "--resolution", "8,4,4",
         "--bounds", "0,0,0,2,1,0.8", "--surface-samples", "64", "--depth-resolution", "8",
         *fast],
        ["export", mesh, "--transfer", d / "t.npz", "--coeffs", d / "light.json",
         "--probes", d / "p.npz", "-o", d / "scene.glb"],
    ]  # fmt: skip
    for job in jobs:
        assert main([str(a) for a in job]) == 0, job
    return d


@pytest.fixture(scope="module")
def viewer(scene):
    server = ViewerServer(scene / "scene.glb", port=0, size=SIZE, background="flat").start()
    messages = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
        page = browser.new_page(viewport={"width": SIZE[0] + 40, "height": SIZE[1] + 200})
        page.on("console", lambda m: messages.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: messages.append(f"pageerror: {e}"))
        page.goto(server.url)
        page.evaluate("window.cgaprt.ready")
        yield page, server, messages
        browser.close()
    server.stop()


def grab(page):
    page.evaluate(
        "async () => { await window.cgaprt.nextFrame(); await window.cgaprt.nextFrame(); }"
    )
    url = page.evaluate("document.getElementById('view').toDataURL('image/png')")
    from PIL import Image

    png = base64.b64decode(url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(np.float64)


def place(page, sphere, box=BOX, rotor=(1, 0, 0, 0)):
    """Puts the objects at bake-frame centres, sets the light rotor (glTF frame)."""
    for i, c in enumerate((sphere, box)):
        page.evaluate(f"window.cgaprt.placeObject({i}, ...{json.dumps(list(F.T @ c))})")
    page.evaluate(f"window.cgaprt.setRotor(...{json.dumps([float(x) for x in rotor])})")


def rays(config):
    """Per pixel (rows from the top) the camera ray's origin and unit direction, glTF world."""
    inv = np.array(config["inv_view_proj"]).reshape(4, 4).T
    w, h = config["size"]
    x, y = np.meshgrid((np.arange(w) + 0.5) / w * 2 - 1, 1 - (np.arange(h) + 0.5) / h * 2)
    ndc = np.stack([x, y, np.zeros_like(x), np.ones_like(x)], axis=-1)
    near = ndc.copy()
    near[..., 2] = -1
    far = ndc.copy()
    far[..., 2] = 1
    a, b = near @ inv.T, far @ inv.T
    a, b = a[..., :3] / a[..., 3:], b[..., :3] / b[..., 3:]
    d = b - a
    return a, d / np.linalg.norm(d, axis=-1, keepdims=True)


def hits(config, sphere, box):
    """(t, point, normal) per pixel of the nearer of the exact sphere and box (glTF world; t inf
    where neither is hit)."""
    pc = config["probes"]
    o, d = rays(config)
    c, r = F.T @ sphere, pc["sphere_radius"]
    oc = o - c
    bq = np.einsum("hwk,hwk->hw", oc, d)
    disc = bq**2 - (np.einsum("hwk,hwk->hw", oc, oc) - r * r)
    ts = np.where(disc > 0, -bq - np.sqrt(np.maximum(disc, 0)), np.inf)
    ts = np.where(ts > 0, ts, np.inf)
    cb, hb = F.T @ box, pc["box_half"]
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (cb - hb - o) / d, (cb + hb - o) / d
    tn, tf = np.minimum(t1, t2).max(axis=-1), np.maximum(t1, t2).min(axis=-1)
    tb = np.where((tn < tf) & (tn > 0), tn, np.inf)
    t = np.minimum(ts, tb)
    p = o + np.where(np.isfinite(t), t, 0)[..., None] * d
    n_sphere = (p - c) / r
    axis = np.argmax(np.abs(p - cb) / hb, axis=-1)
    n_box = np.zeros_like(p)
    np.put_along_axis(
        n_box, axis[..., None], np.sign(np.take_along_axis(p - cb, axis[..., None], -1)), -1
    )
    n = np.where((ts <= tb)[..., None], n_sphere, n_box)
    return t, p, n


def reference(scene, config, sphere, box=BOX, rotor=(1, 0, 0, 0)):
    """The display pixels cgaprt predicts where the objects are (others 0) and the mask of the
    objects' interior pixels (two pixels in from every edge)."""
    grid = load_probes(scene / "p.npz")
    light = from_y_up(cgaprt.rotate(np.array(config["light"]), np.array(rotor, float)))
    t, p, n = hits(config, np.array(sphere), np.array(box))
    mask = np.isfinite(t)
    e = probe_irradiance(grid, p[mask] @ F.T, n[mask] @ F.T, light)
    img = np.zeros(t.shape + (4,))
    img[mask, :3] = config["probes"]["albedo"] / np.pi * e
    img[mask, 3] = 1
    want = render.to_display(img, exposure=config["exposure"]).astype(np.float64)
    inner = mask.copy()
    for axis in (0, 1):
        for shift in (-2, -1, 1, 2):
            inner &= np.roll(mask, shift, axis=axis)
    # and away from depth jumps between the two objects and from the box's edges
    jump = np.zeros_like(mask)
    tt = np.where(mask, t, 0)
    for axis in (0, 1):
        for shift in (-2, -1, 1, 2):
            jump |= np.abs(np.roll(tt, shift, axis=axis) - tt) > 0.05
            jump |= np.einsum("hwk,hwk->hw", np.roll(n, shift, axis=axis), n) < 0.9
    return want, inner & ~jump


def stats(got, want, mask):
    diff = np.abs(got - want)[mask]
    return diff.mean(), np.percentile(diff, 99)


@requires_browser
@pytest.mark.parametrize("rotor", [(1, 0, 0, 0), ROTOR])
def test_objects_match_the_python_sampler(viewer, scene, rotor):
    page, server, messages = viewer
    place(page, SPHERE_LIT, rotor=rotor)
    got = grab(page)
    want, mask = reference(scene, server.config, SPHERE_LIT, rotor=rotor)
    assert mask.sum() > 600, mask.sum()
    mean, p99 = stats(got, want, mask)
    print(f"objects vs probe_irradiance: mean {mean:.3f}/255, p99 {p99:.2f}/255 over {mask.sum()}")
    assert mean <= 2 and p99 <= 8, (mean, p99)
    assert not messages, messages


@requires_browser
def test_rotor_changes_the_shading_as_predicted(viewer, scene):
    page, server, messages = viewer
    place(page, SPHERE_LIT)
    before = grab(page)
    want0, mask0 = reference(scene, server.config, SPHERE_LIT)
    place(page, SPHERE_LIT, rotor=ROTOR)
    after = grab(page)
    want1, mask1 = reference(scene, server.config, SPHERE_LIT, rotor=ROTOR)
    m = mask0 & mask1
    predicted, seen = (want1 - want0)[m], (after - before)[m]
    assert np.abs(predicted).mean() > 5  # the rotor matters at these pixels
    assert np.abs(seen - predicted).mean() <= 2, np.abs(seen - predicted).mean()
    assert np.corrcoef(seen.ravel(), predicted.ravel())[0, 1] > 0.98
    assert not messages, messages


@requires_browser
def test_moving_into_the_shade_darkens_as_predicted(viewer, scene):
    page, server, messages = viewer
    place(page, SPHERE_LIT, box=SPHERE_SHADE)  # the box out of the way under the roof
    cfg = server.config
    lit_img = grab(page)
    want_lit, mask_lit = reference(scene, cfg, SPHERE_LIT, box=SPHERE_SHADE)
    place(page, SPHERE_SHADE, box=SPHERE_LIT)
    shade_img = grab(page)
    want_shade, mask_shade = reference(scene, cfg, SPHERE_SHADE, box=SPHERE_LIT)
    # the sphere's own pixels: where the exact sphere alone is hit
    t_lit, _, _ = hits(cfg, np.array(SPHERE_LIT), np.array((9.0, 9.0, 9.0)))
    t_shade, _, _ = hits(cfg, np.array(SPHERE_SHADE), np.array((9.0, 9.0, 9.0)))
    on_lit, on_shade = mask_lit & np.isfinite(t_lit), mask_shade & np.isfinite(t_shade)
    assert on_shade.sum() > 150, on_shade.sum()
    got = lit_img[on_lit].mean(), shade_img[on_shade].mean()
    want = want_lit[on_lit].mean(), want_shade[on_shade].mean()
    print(f"sphere mean display value lit {got[0]:.1f} shaded {got[1]:.1f}; predicted {want}")
    assert want[1] < 0.9 * want[0]  # the roof's shade is real (display values: sRGB)
    assert abs(got[0] - want[0]) <= 2 and abs(got[1] - want[1]) <= 2, (got, want)
    assert stats(shade_img, want_shade, mask_shade)[0] <= 2
    assert not messages, messages


@requires_browser
def test_the_probe_toggle_draws_the_probes(viewer, scene):
    page, server, messages = viewer
    place(page, SPHERE_LIT)
    page.evaluate("window.cgaprt.setShowProbes(false)")
    off = grab(page)
    page.click("#show-probes")  # the checkbox, as a user would
    on = grab(page)
    page.evaluate("window.cgaprt.setShowProbes(false)")
    # each probe's centre pixel changed (the probes the scene does not hide)
    cfg = server.config
    pc = cfg["probes"]
    grid = load_probes(scene / "p.npz")
    vp = np.array(cfg["view_proj"]).reshape(4, 4).T
    world = grid.positions().reshape(-1, 3) @ F  # bake -> glTF: F.T @ x
    clip = np.c_[world, np.ones(len(world))] @ vp.T
    ndc = clip[:, :2] / clip[:, 3:]
    w, h = cfg["size"]
    px = (
        np.floor((ndc[:, 0] + 1) / 2 * w).astype(int),
        np.floor((1 - ndc[:, 1]) / 2 * h).astype(int),
    )
    inside = (px[0] >= 0) & (px[0] < w) & (px[1] >= 0) & (px[1] < h)
    changed = np.abs(on - off).max(axis=-1)[px[1][inside], px[0][inside]] > 0
    assert inside.sum() >= 64 and changed.mean() > 0.5, (inside.sum(), changed.mean())
    assert np.abs(on - off).max(axis=-1).astype(bool).sum() > 4 * len(world)
    assert pc["resolution"] == [8, 4, 4]
    assert not messages, messages


def test_a_bad_probe_extension_is_one_line(scene, tmp_path):
    from cgaprt.io.gltf_read import load_document

    doc = load_document(scene / "scene.glb")
    data = (scene / "scene.glb").read_bytes()
    n = int.from_bytes(data[12:16], "little")
    js = json.loads(data[20 : 20 + n])
    js["scenes"][0]["extensions"]["CGAPRT_probe_volume"]["resolution"] = [8, 4, 5]
    text = json.dumps(js).encode()
    text += b" " * (-len(text) % 4)
    rest = data[20 + n :]
    out = (12 + 8 + len(text) + len(rest)).to_bytes(4, "little")
    glb = data[:8] + out + len(text).to_bytes(4, "little") + data[16:20] + text + rest
    (tmp_path / "bad.glb").write_bytes(glb)
    assert doc.doc["scenes"][0]["extensions"]
    from conftest import cli_process

    r = cli_process("view", tmp_path / "bad.glb", "--no-browser", "--port", "0")
    assert r.returncode == 1 and r.stderr.count("\n") == 1, r.stderr
    assert "bad.glb" in r.stderr and "accessors.transfer" in r.stderr, r.stderr
