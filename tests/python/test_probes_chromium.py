"""cgaprt probe volumes lighting a real three.js scene: web/probe_scene.html in Debian's chromium
(headless, playwright, SwiftShader WebGL2), three 0.187 from web/node_modules. A scene lit only by
the LightProbeGridWebGL that web/cgaprt_probes.mjs builds from our file renders what cgaprt computes
for three's sampling rule at the same pixels, also after the page turns the light by a rotor; and
on the two rooms of test_probes.py::test_no_leak_through_a_thin_wall, how much three's shader on
our grid and three's own GPU bake leak through the wall (the numbers of docs/probes.md)."""

import base64
import functools
import http.server
import threading
from importlib import resources

import cgaprt
import numpy as np
import pytest
from cgaprt.core.conventions import Y_UP_MATRIX
from cgaprt.io.engine_formats import to_y_up
from cgaprt.prt.probes import bake_probes, relight
from cgaprt.render.probe_sampler import probe_irradiance
from cgaprt.render.probe_web import save_three_probes, three_atlas
from chromium import CHROMIUM, FLAGS, requires_browser, sync_playwright
from node_tools import WEB
from probe_scenes import rooms

pytest.importorskip("embreex")

K1 = np.sqrt(3 / (4 * np.pi))
ALBEDO = 0.5
ROTOR = cgaprt.Rotor.from_axis_angle((1.0, 0.5, 0.3), 70, degrees=True)


requires_web = pytest.mark.skipif(
    not (WEB / "node_modules" / "three").is_dir(), reason="needs `npm ci` in web/ (three.js)"
)


GLSL = resources.files("cgaprt").joinpath("glsl")  # the generated snippets the package ships


class _Handler(http.server.SimpleHTTPRequestHandler):
    """web/ at /, the package's generated GLSL at /glsl/ (as `cgaprt view` serves it), the test's
    files at /data/."""

    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".mjs": "text/javascript",
        ".js": "text/javascript",
    }

    def translate_path(self, path):
        path = path.split("?", 1)[0]
        if path.startswith("/data/"):
            return str(self.server.data / path.removeprefix("/data/"))
        if path.startswith("/glsl/"):
            return str(GLSL.joinpath(path.removeprefix("/glsl/")))
        return super().translate_path(path)

    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    data = tmp_path_factory.mktemp("probe_page")
    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(_Handler, directory=str(WEB))
    )
    httpd.data = data
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    messages = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
        pg = browser.new_page()
        pg.on(
            "console",
            lambda m: (
                messages.append(f"{m.type}: {m.text}") if m.type in ("error", "warning") else None
            ),
        )
        pg.on("pageerror", lambda e: messages.append(f"pageerror: {e}"))
        pg.goto(f"http://127.0.0.1:{httpd.server_address[1]}/probe_scene.html")
        pg.wait_for_function("window.cgaprtScene !== undefined")
        yield pg, data, messages
        browser.close()
    httpd.shutdown()
    httpd.server_close()


def _array(text, dtype, shape):
    return np.frombuffer(base64.b64decode(text), dtype).reshape(shape)


def _y(p):
    """z-up points to three's frame, as lists."""
    return (np.asarray(p, float) @ Y_UP_MATRIX.T).tolist()


def _frame(out):
    h, w = out["height"], out["width"]
    color = _array(out["color"], np.uint8, (h, w, 4))
    pos = _array(out["position"], np.float32, (h, w, 4))
    nrm = _array(out["normal"], np.float32, (h, w, 4))
    hit = pos[..., 3] == 1
    to_z = Y_UP_MATRIX  # a y-up vector v is Y_UP_MATRIX^T v in z-up: rows @ Y_UP_MATRIX
    return color[hit][:, :3] / 255.0, pos[hit][:, :3] @ to_z, nrm[hit][:, :3] @ to_z


def _three_rule(grid, rad, pos, nrm):
    """cgaprt's evaluation of three's rule: plain trilinear of the probes' irradiance at
    x + n * spacing / 2 (clamped to the outer probes), clamped at 0, times albedo / pi."""
    assert np.allclose(grid.spacing, grid.spacing[0])  # three's per-axis offset is then a scalar
    lo = np.asarray(grid.origin)
    hi = lo + np.asarray(grid.spacing) * grid.resolution
    sample = pos + nrm * np.asarray(grid.spacing) / 2
    margin = 0.01 * np.asarray(grid.spacing)
    assert np.all((sample >= lo - margin) & (sample <= hi + margin))  # three's inside test
    e = probe_irradiance(grid, pos, nrm, radiance=rad, rule="trilinear", normal_bias=0.5)
    return np.maximum(e, 0) * ALBEDO / np.pi


def _atlas(pg, grid):
    """The page's current atlas, (7 * (nz + 2), ny, nx, 4) in three's resolution."""
    shape = three_atlas(grid, np.zeros((9, 3))).shape
    return _array(pg.evaluate("window.cgaprtScene.atlas()"), np.float32, shape)


def _same_atlas(got, want):
    """Equal to float rounding: the GPU sums 9 float32 products, packAtlas in float64."""
    np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-5 * np.abs(want).max())
    print(f"GPU atlas: max |difference| {np.abs(got - want).max() / np.abs(want).max():.2e} of max")


def _close(got, want):
    d = np.abs(got - np.clip(want, 0, 1)) * 255
    return d.mean(), np.percentile(d, 99)


@requires_browser
@requires_web
def test_three_scene_lit_by_our_probes_matches_cgaprt(page, tmp_path):
    pg, data, messages = page
    v, f, n = rooms([(0.0, 1.0)], 0, h=0.25, objects=[([0.5, 0.25, 0], [0.75, 0.5, 0.25])])
    grid = bake_probes(
        v, f, n, bounds=([0, 0, 0], [1, 1, 1]), resolution=(4, 4, 4), samples=256,
        surface_samples=256, bounces=1, albedo=ALBEDO, depth_resolution=4,
    )  # fmt: skip
    save_three_probes(data / "room.bin", grid)
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi) * np.array([1.0, 0.8, 0.6])
    light[2] = 0.6 / K1
    light[3] = [0.3 / K1, 0.1 / K1, -0.2 / K1]
    light[6] = 0.2
    spheres = [
        {"center": _y([x, y, 0.45]), "radius": 0.1} for x in (0.25, 0.5, 0.75) for y in (0.3, 0.7)
    ]
    cfg = {
        "probes": "/data/room.bin",
        "light": to_y_up(light).reshape(-1).tolist(),
        "size": [256, 192],
        "camera": {"position": _y([0.5, -0.3, 0.9]), "target": _y([0.5, 0.5, 0.2]), "fov": 55},
        "albedo": ALBEDO,
        "floor": [0, -1, 1, 0],
        "spheres": spheres,
    }
    pg.evaluate("cfg => window.cgaprtScene.setup(cfg)", cfg)
    _, p, nz = _frame(pg.evaluate("window.cgaprtScene.render()"))
    # scaled so that the brightest pixel is 0.85 of white: the test uses most of the 8-bit range
    light *= 0.85 / _three_rule(grid, relight(grid, light), p, nz).max()
    pg.evaluate("l => window.cgaprtScene.setLight(l)", to_y_up(light).reshape(-1).tolist())
    got, p, nz = _frame(pg.evaluate("window.cgaprtScene.render()"))
    assert len(got) > 0.4 * 256 * 192  # the floor and spheres fill much of the view
    mean, p99 = _close(got, _three_rule(grid, relight(grid, light), p, nz))
    print(f"three.js vs cgaprt: mean {mean:.3f}/255, p99 {p99:.2f}/255 over {len(got)} pixels")
    assert mean <= 2 and p99 <= 8, (mean, p99)

    pg.evaluate("q => window.cgaprtScene.setRotor(...q)", ROTOR.as_array().tolist())
    turned, p2, n2 = _frame(pg.evaluate("window.cgaprtScene.render()"))
    np.testing.assert_array_equal(p2, p)  # the same pixels, relit
    want = _three_rule(grid, relight(grid, cgaprt.rotate(light, ROTOR)), p, nz)
    mean, p99 = _close(turned, want)
    change = np.abs(turned - got).mean() * 255
    print(
        f"rotated: mean {mean:.3f}/255, p99 {p99:.2f}/255; the rotor changed pixels by {change:.1f}"
    )
    assert mean <= 2 and p99 <= 8, (mean, p99)
    assert change > 10  # the check above sees the rotation
    cpu_turned = _atlas(pg, grid)

    # The GPU relight (ProbeRelightGPU, the generated GLSL). First the unturned light: the CPU
    # texture still holds the turned one, so the frame shows which texture three samples.
    pg.evaluate("g => window.cgaprtScene.useGPU(g)", "/glsl/probe_relight.glsl")
    pg.evaluate("l => window.cgaprtScene.setLight(l)", to_y_up(light).reshape(-1).tolist())
    _same_atlas(_atlas(pg, grid), three_atlas(grid, to_y_up(light)))
    gpu, p3, _ = _frame(pg.evaluate("window.cgaprtScene.render()"))
    np.testing.assert_array_equal(p3, p)
    assert np.abs(gpu - got).max() * 255 <= 1.01, np.abs(gpu - got).max() * 255
    pg.evaluate("q => window.cgaprtScene.setRotor(...q)", ROTOR.as_array().tolist())
    _same_atlas(_atlas(pg, grid), cpu_turned)
    gpu, p3, _ = _frame(pg.evaluate("window.cgaprtScene.render()"))
    np.testing.assert_array_equal(p3, p)
    mean, p99 = _close(gpu, want)
    print(f"rotated on the GPU: mean {mean:.3f}/255, p99 {p99:.2f}/255")
    assert mean <= 2 and p99 <= 8, (mean, p99)
    assert np.abs(gpu - turned).max() * 255 <= 1.01, np.abs(gpu - turned).max() * 255
    assert not messages, messages


SKY = np.zeros((9, 3))  # test_probes.py's sky: radiance 1 + 0.6 z + 0.3 x
SKY[0] = np.sqrt(4 * np.pi)
SKY[2] = 0.6 / K1
SKY[3] = 0.3 / K1


@requires_browser
@requires_web
def test_leak_of_three_shader_and_three_bake(page):
    """The two rooms of test_no_leak_through_a_thin_wall (the same bake): irradiance on the closed
    room's floor within one cell of the wall, as a fraction of the lit room's mean floor
    irradiance, at the pixels of a floor seen from above (each rule's own lit mean): three's
    shader on our grid, three's own GPU bake, and cgaprt's sampler and plain trilinear."""
    pg, data, messages = page
    nx = 8
    cell = 2.0 / (nx - 0.1)
    wall = 0.1 * cell
    v, f, n = rooms([(0.0, 1.0), (1.0 + wall, 2.0 + wall)], 0, h=0.125)
    grid = bake_probes(
        v, f, n, bounds=([0, 0, 0], [2 + wall, 1, 1]), resolution=(nx, 4, 4), samples=512,
        surface_samples=512, bounces=1, albedo=ALBEDO,
    )  # fmt: skip
    save_three_probes(data / "rooms.bin", grid)
    cfg = {
        "probes": "/data/rooms.bin",
        "light": to_y_up(SKY).reshape(-1).tolist(),
        "size": [64, 64],
        "camera": {"position": [1, 2, 0.5], "target": [1, 0, -0.5], "fov": 50},
        "albedo": ALBEDO,
        "floor": [0, -1, 2 + wall, 0],
        "spheres": [],
    }
    pg.evaluate("cfg => window.cgaprtScene.setup(cfg)", cfg)
    measure = {"rect": [0, -1, 2 + wall, 0], "size": [324, 160]}

    def floor():
        out = pg.evaluate("m => window.cgaprtScene.floorIrradiance(m)", measure)
        h, w = out["height"], out["width"]
        e = _array(out["irradiance"], np.float32, (h, w, 4)).reshape(-1, 4)
        pos = _array(out["position"], np.float32, (h, w, 4)).reshape(-1, 4)
        hit = pos[:, 3] == 1
        return e[hit, 0].astype(np.float64), pos[hit, :3] @ Y_UP_MATRIX

    e_ours, pos = floor()
    x, y = pos[:, 0], pos[:, 1]
    lit = (x >= 0.05) & (x <= 0.95) & (y >= 0.05) & (y <= 0.95)
    dark = (x >= 1 + wall + 0.005) & (x <= 1 + wall + cell) & (y >= 0.05) & (y <= 0.95)
    assert lit.sum() > 1000 and dark.sum() > 200

    def ratio(e):
        return e[dark].max() / e[lit].mean()

    up = np.tile([0, 0, 1.0], (len(pos), 1))
    rad = relight(grid, SKY)
    weighted = probe_irradiance(grid, pos, up, radiance=rad)[:, 0]
    plain = probe_irradiance(grid, pos, up, radiance=rad, rule="trilinear")[:, 0]
    # three's rule in Python: the offset is spacing_z / 2 = min(spacing) / 2 for these normals
    three_rule = probe_irradiance(grid, pos, up, radiance=rad, rule="trilinear", normal_bias=0.5)
    scale = e_ours[lit].mean()
    np.testing.assert_allclose(e_ours, three_rule[:, 0], rtol=0, atol=2e-3 * scale)

    vertices = v[f].reshape(-1, 3) @ Y_UP_MATRIX.T
    normals = n[f].reshape(-1, 3) @ Y_UP_MATRIX.T
    rows = {
        "cgaprt weighted sampler": weighted,
        "cgaprt plain trilinear": plain,
        "three's shader on our grid": e_ours,
    }
    vertices = v[f].reshape(-1, 3) @ Y_UP_MATRIX.T
    normals = n[f].reshape(-1, 3) @ Y_UP_MATRIX.T
    for size in (8, 32):  # three's default cube map size, and finer
        bake = {
            "vertices": vertices.ravel().tolist(),
            "normals": normals.ravel().tolist(),
            "albedo": ALBEDO,
            "light": to_y_up(SKY).reshape(-1).tolist(),
            "options": {"cubemapSize": size, "near": 0.005, "far": 100, "bounces": 2},
        }
        pg.evaluate("b => window.cgaprtScene.bake(b)", bake)
        rows[f"three's GPU bake, {size}^2 cube faces"], pos_three = floor()
        np.testing.assert_array_equal(pos_three, pos)
    for name, e in rows.items():
        mean = e[dark].mean() / e[lit].mean()
        print(f"{name}: leak {ratio(e):.4f} (mean {mean:.4f}), lit mean {e[lit].mean():.4f}")
    print(f"{lit.sum()} lit, {dark.sum()} dark pixels")
    baked = [e for name, e in rows.items() if "bake" in name]
    assert ratio(weighted) <= 0.02
    # three's bake sees the same light through the opening: the lit floors agree
    for e in baked:
        np.testing.assert_allclose(e[lit].mean(), e_ours[lit].mean(), rtol=0.1)
    assert min(ratio(e) for e in [e_ours, *baked]) > 0.1  # three's shader reads through the wall
    assert not messages, messages
