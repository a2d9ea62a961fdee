"""`cgaprt view`'s WebGPU path (render/web/webgpu.js, the generated WGSL) against its WebGL2 path
(the generated GLSL), both in the same headless Chromium: Debian's chromium through playwright,
WebGPU on its SwiftShader adapter, WebGL2 on SwiftShader through ANGLE. The same scene, camera,
light rotor and object rotors are drawn by both and the pixels compared.

No `vulkan` marker: SwiftShader's Vulkan is loaded by Chromium's GPU process, not by pytest's, so
the llvmpipe OpenGL contexts of later tests are not affected (tests/conftest.py)."""

import base64
import io
import json

import numpy as np
import pytest
from cgaprt.core.rotor import Rotor
from cgaprt.render.viewer import ViewerApp, ViewerServer
from chromium import CHROMIUM, WEBGPU_FLAGS, sync_playwright
from conftest import cli_process

SIZE = (320, 240)
FLAT = np.round(255 * np.array([0.18, 0.18, 0.2]) ** (1 / 2.4) * 1.055 - 0.055 * 255)


def _rotor(axis, degrees):
    return tuple(float(v) for v in Rotor.from_axis_angle(axis, np.radians(degrees)).as_array())


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    from scenes import two_mesh_gltf

    d = tmp_path_factory.mktemp("viewer_webgpu")
    two_mesh_gltf(d / "in.glb")
    r = cli_process("bake", d / "in.glb", "-o", d / "t.npz", "--samples", "128", "--no-progress")
    assert r.returncode == 0, r.stderr
    r = cli_process(
        "export", d / "in.glb", "--transfer", d / "t.npz", "--env", "builtin:paper", "-o",
        d / "scene.glb",
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    return d / "scene.glb"


class Page:
    def __init__(self, browser, url, messages, hide_webgpu=False):
        self.page = browser.new_page(viewport={"width": SIZE[0] + 40, "height": SIZE[1] + 200})
        if hide_webgpu:  # a browser without WebGPU
            self.page.add_init_script("delete Navigator.prototype.gpu")
        self.page.on(
            "console",
            lambda m: (
                messages.append(f"{m.type}: {m.text}") if m.type in ("error", "warning") else 0
            ),
        )
        self.page.on("pageerror", lambda e: messages.append(f"pageerror: {e}"))
        self.page.goto(url)
        self.page.evaluate("window.cgaprt.ready")
        self.gpu = self.page.evaluate("window.cgaprt.gpu")

    def call(self, js):
        self.page.evaluate(f"(() => {{ const v = window.cgaprt; {js}; }})()")

    def grab(self):
        url = self.page.evaluate(
            "async () => { await window.cgaprt.nextFrame(); await window.cgaprt.nextFrame();"
            " return document.getElementById('view').toDataURL('image/png'); }"
        )
        from PIL import Image

        png = base64.b64decode(url.split(",", 1)[1])
        return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(np.float64)


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None or sync_playwright is None:
        pytest.skip(
            "needs Debian's chromium and the playwright package (scripts/install-debian.sh)"
        )
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=WEBGPU_FLAGS, headless=True)
        yield b
        b.close()


@pytest.fixture(scope="module")
def pages(scene, browser):
    """(WebGL2 page, WebGPU page, console messages) on one server (flat background)."""
    server = ViewerServer(scene, port=0, size=SIZE, background="flat").start()
    messages = []
    try:
        gl = Page(browser, server.url + "?gpu=webgl2", messages)
        gpu = Page(browser, server.url + "?gpu=webgpu", messages)
        if gpu.gpu != "webgpu":
            note = gpu.page.inner_text("#note")
            pytest.skip(f"headless Chromium gave no WebGPU here ({note})")
        assert gl.gpu == "webgl2"
        yield gl, gpu, messages
    finally:
        server.stop()


def _set(page, light, objects, method="exact", background="flat"):
    page.call(
        f"v.setMethod('{method}'); v.setBackground('{background}'); "
        f"v.setRotor(...{json.dumps(light)})"
    )
    for i, q in enumerate(objects):
        page.call(f"v.setObjectRotor({i}, ...{json.dumps(q)})")


def _covered(*images):
    """Pixels some image draws the mesh on (not the flat background)."""
    return np.any([np.abs(im - FLAT).max(axis=2) > 1 for im in images], axis=0)


def _diff(a, b, mask):
    d = np.abs(a - b)[mask]
    return d.mean(), np.percentile(d, 99)


IDENTITY = (1.0, 0.0, 0.0, 0.0)
TILT = _rotor((1, 0.3, 0.2), 70)


@pytest.mark.parametrize(
    "light, objects, method",
    [
        (IDENTITY, [IDENTITY] * 2, "exact"),
        (_rotor((0, 1, 0), 190), [IDENTITY] * 2, "exact"),
        (TILT, [IDENTITY, _rotor((0, 1, 0), 40)], "exact"),
        (TILT, [IDENTITY] * 2, "paper"),
    ],
)
def test_webgpu_frame_matches_webgl2(pages, light, objects, method):
    gl, gpu, messages = pages
    for page in (gl, gpu):
        _set(page, light, objects, method)
    a, b = gl.grab(), gpu.grab()
    mask = _covered(a, b)
    assert mask.mean() > 0.2  # the scene is in the picture
    mean, p99 = _diff(a, b, mask)
    print(f"WebGPU vs WebGL2 ({method}): mean {mean:.3f}/255, p99 {p99:.1f}/255, covered pixels")
    assert mean <= 2 and p99 <= 8, (mean, p99)
    assert not messages, messages


def test_environment_background_matches(pages):
    """The display pass's SH background (cgaprt_shN on each pixel's view ray), every pixel."""
    gl, gpu, messages = pages
    for page in (gl, gpu):
        _set(page, TILT, [IDENTITY] * 2, background="env")
    a, b = gl.grab(), gpu.grab()
    for page in (gl, gpu):
        page.call("v.setBackground('flat')")
    d = np.abs(a - b)
    p99 = np.percentile(d, 99)
    print(f"WebGPU vs WebGL2 (env background): mean {d.mean():.3f}/255, p99 {p99:.1f}/255")
    assert d.mean() <= 2 and p99 <= 8, (d.mean(), p99)
    assert np.abs(a - FLAT).max(axis=2).mean() > 5  # not the flat background
    assert not messages, messages


def test_a_rotor_change_moves_both_alike(pages):
    gl, gpu, messages = pages
    frames = {}
    for name, page in (("gl", gl), ("gpu", gpu)):
        _set(page, IDENTITY, [IDENTITY] * 2)
        before = page.grab()
        _set(page, _rotor((0.2, 1, -0.4), 120), [IDENTITY] * 2)
        frames[name] = (before, page.grab())
    (gl0, gl1), (gpu0, gpu1) = frames["gl"], frames["gpu"]
    mask = _covered(gl0, gl1, gpu0, gpu1)
    change_gl, change_gpu = gl1 - gl0, gpu1 - gpu0
    assert np.abs(change_gl[mask]).mean() > 5  # the rotor moved the shading
    mean, p99 = _diff(change_gl, change_gpu, mask)
    print(f"change WebGPU vs change WebGL2: mean {mean:.3f}/255, p99 {p99:.1f}/255")
    assert mean <= 2 and p99 <= 8, (mean, p99)
    assert np.corrcoef(change_gl[mask].ravel(), change_gpu[mask].ravel())[0, 1] > 0.99
    assert not messages, messages


def test_no_webgpu_falls_back_to_webgl2_with_a_line(scene, browser):
    server = ViewerServer(scene, port=0, size=SIZE, background="flat", gpu="webgpu").start()
    messages = []
    try:
        page = Page(browser, server.url, messages, hide_webgpu=True)  # config.json says webgpu
        note = page.page.inner_text("#note")
        assert page.gpu == "webgl2"
        assert note.startswith("WebGPU is not available") and "\n" not in note, note
        assert page.page.locator("#note").is_visible()
        assert "WebGL2" in page.page.inner_text("#stats")
        assert np.abs(page.grab() - FLAT).max(axis=2).mean() > 5  # it draws the scene
        url_wins = Page(browser, server.url + "?gpu=webgl2", messages)
        assert url_wins.gpu == "webgl2" and url_wins.page.inner_text("#note") == ""
    finally:
        server.stop()
    assert not messages, messages


def test_config_names_the_api_and_bad_values_are_one_line(scene, tmp_path):
    assert ViewerApp(scene).config["gpu"] == "webgl2"
    assert ViewerApp(scene, gpu="webgpu").config["gpu"] == "webgpu"
    with pytest.raises(ValueError, match="^--gpu must be one of webgl2, webgpu, got 'vulkan'$"):
        ViewerApp(scene, gpu="vulkan")
    app = ViewerApp(scene)
    for lang in ("glsl", "wgsl"):
        status, _, body = app.route(f"/{lang}/sh_eval.{lang}")
        assert status == 200 and b"cgaprt_prt_shade" in body
    assert app.route("/webgpu.js")[0] == 200
    assert app.route("/wgsl/sh_eval.glsl")[0] == 404
    r = cli_process("view", scene, "--no-browser", "--gpu", "vulkan")
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert "--gpu" in r.stderr and "'vulkan'" in r.stderr, r.stderr
