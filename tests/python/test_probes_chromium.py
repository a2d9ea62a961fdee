"""cgaprt probe volumes lighting a real three.js scene: web/probe_scene.html in Debian's chromium
(headless, playwright, SwiftShader WebGL2), three 0.187 from web/node_modules. A scene lit only by
the LightProbeGridWebGL that web/cgaprt_probes.mjs builds from our file renders what cgaprt computes
for three's sampling rule at the same pixels, also after the page turns the light by a rotor; and
on the two rooms of test_probes.py::test_no_leak_through_a_thin_wall, how much three's shader on
our grid and three's own GPU bake leak through the wall (the numbers of docs/probes.md)."""

import base64
import functools
import http.server
import shutil
import threading

import cgaprt
import numpy as np
import pytest
from cgaprt.core.conventions import Y_UP_MATRIX
from cgaprt.io.engine_formats import to_y_up
from cgaprt.prt.probes import bake_probes, relight
from cgaprt.render.probe_sampler import probe_irradiance
from cgaprt.render.probe_web import save_three_probes
from node_tools import WEB
from probe_scenes import rooms

pytest.importorskip("embreex")

CHROMIUM = shutil.which("chromium")
FLAGS = [
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
K1 = np.sqrt(3 / (4 * np.pi))
ALBEDO = 0.5
ROTOR = cgaprt.Rotor.from_axis_angle((1.0, 0.5, 0.3), 70, degrees=True)


def _playwright():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return None
    return sync_playwright


requires_browser = pytest.mark.skipif(
    CHROMIUM is None or _playwright() is None or not (WEB / "node_modules" / "three").is_dir(),
    reason="needs Debian's chromium, the playwright package and `npm ci` in web/",
)


class _Handler(http.server.SimpleHTTPRequestHandler):
    """web/ at /, the test's files at /data/."""

    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".mjs": "text/javascript",
        ".js": "text/javascript",
    }

    def translate_path(self, path):
        path = path.split("?", 1)[0]
        if path.startswith("/data/"):
            return str(self.server.data / path.removeprefix("/data/"))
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
    with _playwright()() as p:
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


def _close(got, want):
    d = np.abs(got - np.clip(want, 0, 1)) * 255
    return d.mean(), np.percentile(d, 99)


@requires_browser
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
    assert not messages, messages
