"""`cgaprt view` in a real browser: Debian's chromium through playwright, headless, software WebGL2
(SwiftShader). The page's frames are compared with cgaprt's own renderer (render.py on Mesa
llvmpipe) for the same camera, light, rotors and display transform."""

import base64
import io
import json

import cgaprt
import numpy as np
import pytest
from cgaprt.core.rotor import Rotor
from cgaprt.render import renderer as render
from cgaprt.render.viewer import ViewerServer
from chromium import CHROMIUM, FLAGS, requires_browser, sync_playwright
from conftest import cli_process

SIZE = (320, 240)


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    from scenes import two_mesh_gltf

    d = tmp_path_factory.mktemp("viewer")
    two_mesh_gltf(d / "in.glb")
    assert (
        cli_process(
            "bake", d / "in.glb", "-o", d / "t.npz", "--samples", "128", "--no-progress"
        ).returncode
        == 0
    )
    r = cli_process(
        "export",
        d / "in.glb",
        "--transfer",
        d / "t.npz",
        "--env",
        "builtin:paper",
        "-o",
        d / "scene.glb",
    )
    assert r.returncode == 0, r.stderr
    return d / "scene.glb"


def _reference(glb, env_rotor, object_rotors, exposure, method="exact"):
    """cgaprt's renderer: each object turned about its centre, shaded with the light rotated by
    (object rotor)^-1 (light rotor), the display transform of render.to_display."""
    g = cgaprt.read_gltf(glb)
    light = np.array(g["light"]["coefficients"])
    cam = render.frame_mesh(g["positions"], SIZE, azimuth_deg=-60, elevation_deg=25, up="y")
    verts, colors, offset = [], [], 0
    for m, q_obj in zip(g["meshes"], object_rotors):
        n = len(m["positions"])
        world = g["positions"][offset : offset + n]
        offset += n
        centre = (world.min(axis=0) + world.max(axis=0)) / 2
        r = Rotor(*q_obj)
        verts.append((world - centre) @ r.matrix().T + centre)
        q = (r.inverse() * Rotor(*env_rotor)).as_array()
        colors.append(cgaprt.shade(m["transfer"], cgaprt.rotate(light, q, method=method)))
    img = render.render_colors(
        np.concatenate(verts), g["faces"], np.concatenate(colors), SIZE, camera=cam
    )
    return render.to_display(img, exposure=exposure)


class Page:
    def __init__(self, page):
        self.page = page

    def grab(self):
        self.page.evaluate(
            "async () => { await window.cgaprt.nextFrame(); await window.cgaprt.nextFrame(); }"
        )
        url = self.page.evaluate("document.getElementById('view').toDataURL('image/png')")
        from PIL import Image

        return np.asarray(
            Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB")
        )


@pytest.fixture(scope="module")
def viewer(scene):
    server = ViewerServer(scene, port=0, size=SIZE, background="flat").start()
    messages = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
        page = browser.new_page(viewport={"width": SIZE[0] + 40, "height": SIZE[1] + 200})
        page.on(
            "console",
            lambda m: (
                messages.append(f"{m.type}: {m.text}") if m.type in ("error", "warning") else None
            ),
        )
        page.on("pageerror", lambda e: messages.append(f"pageerror: {e}"))
        page.goto(server.url)
        page.evaluate("window.cgaprt.ready")
        yield Page(page), server, messages
        browser.close()
    server.stop()


def _js(values):
    return json.dumps([float(v) for v in values])


def _close(a, b):
    d = np.abs(a.astype(np.float64) - b.astype(np.float64))
    return d.mean(), np.percentile(d, 99)


@requires_browser
@pytest.mark.parametrize(
    "env_rotor, object_rotors",
    [
        ((1, 0, 0, 0), [(1, 0, 0, 0)] * 2),
        (tuple(Rotor.from_axis_angle((0, 1, 0), np.radians(190)).as_array()), [(1, 0, 0, 0)] * 2),
        (
            tuple(Rotor.from_axis_angle((1, 0.3, 0.2), np.radians(70)).as_array()),
            [(1, 0, 0, 0)] * 2,
        ),
        (
            tuple(Rotor.from_axis_angle((1, 0.3, 0.2), np.radians(70)).as_array()),
            [(1, 0, 0, 0), tuple(Rotor.from_axis_angle((0, 1, 0), np.radians(40)).as_array())],
        ),
    ],
)
def test_frames_match_cgaprt_render(viewer, scene, env_rotor, object_rotors):
    page, server, messages = viewer
    exposure = server.config["exposure"]
    page.page.evaluate(
        f"window.cgaprt.setMethod('exact'); window.cgaprt.setRotor(...{_js(env_rotor)})"
    )
    for i, q in enumerate(object_rotors):
        page.page.evaluate(f"window.cgaprt.setObjectRotor({i}, ...{_js(q)})")
    got = page.grab()
    want = _reference(scene, env_rotor, object_rotors, exposure)
    mean, p99 = _close(got, want)
    print(f"viewer vs render: mean {mean:.3f}/255, p99 {p99:.1f}/255")  # shown with pytest -rP
    assert mean <= 2 and p99 <= 8, (mean, p99)
    assert not messages, messages


@requires_browser
def test_drag_and_method_change_the_picture(viewer, scene):
    page, server, messages = viewer
    for i in range(2):
        page.page.evaluate(f"window.cgaprt.setObjectRotor({i}, 1, 0, 0, 0)")
    q = tuple(Rotor.from_axis_angle((1, 0.3, 0.2), np.radians(70)).as_array())
    page.page.evaluate(f"window.cgaprt.setMethod('exact'); window.cgaprt.setRotor(...{_js(q)})")
    exact = page.grab()
    page.page.evaluate("window.cgaprt.setMethod('paper')")
    paper = page.grab()
    assert (
        _close(paper, _reference(scene, q, [(1, 0, 0, 0)] * 2, server.config["exposure"], "paper"))[
            0
        ]
        <= 2
    )
    assert np.abs(paper.astype(float) - exact).mean() > 2  # the paper's method is not a rotation
    page.page.evaluate("window.cgaprt.setMethod('exact')")
    box = page.page.locator("#view").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.page.mouse.move(x, y)
    page.page.mouse.down()
    page.page.mouse.move(x + 80, y + 30, steps=8)
    page.page.mouse.up()
    dragged = page.grab()
    assert not np.allclose(page.page.evaluate("window.cgaprt.getRotor()"), q)
    assert np.abs(dragged.astype(float) - exact).mean() > 1
    assert not messages, messages


def test_bad_inputs_are_one_line(tmp_path, scene):
    (tmp_path / "bad.glb").write_bytes(b"not a glb")
    r = cli_process("view", tmp_path / "bad.glb", "--no-browser")
    assert r.returncode == 1 and "bad.glb" in r.stderr and r.stderr.count("\n") == 1, r.stderr
    import trimesh

    trimesh.creation.box().export(
        tmp_path / "plain.glb"
    )  # a valid glTF without transfer attributes
    r = cli_process("view", tmp_path / "plain.glb", "--no-browser")
    assert r.returncode == 1 and "not a glTF file written by cgaprt export" in r.stderr, r.stderr
    busy = ViewerServer(scene, port=0)
    try:
        port = busy.url.rsplit(":", 1)[1].strip("/")
        r = cli_process("view", scene, "--no-browser", "--port", port)
        assert (
            r.returncode == 1
            and f"cannot listen on 127.0.0.1:{port}" in r.stderr
            and r.stderr.count("\n") == 1
        ), r.stderr
    finally:
        busy.stop()
