"""`cgaprt demo` end to end: files, report, and pixels (not blank, lit from the light's side,
rotation visible, exact rotation == re-projecting the rotated light from scratch)."""

from __future__ import annotations

import cgaprt
import cli_reference as ref
import numpy as np
import pytest
from cgaprt import cli
from cgaprt.apps import demo, lights, paper_data
from cgaprt.render import renderer as render
from cli_fixtures import api, requires_gl  # noqa: F401  (fixture)
from demo_outputs import DEMO_FILES
from PIL import Image

pytestmark = [pytest.mark.gl, requires_gl]

SIZE = (320, 240)


def _png(path):
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "out"
    result = demo.run(out, size=SIZE, samples=256, progress=False, keep_arrays=True)
    yield out, result


def test_demo_writes_every_file(demo_run):
    out, result = demo_run
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(DEMO_FILES)
    g = cgaprt.read_gltf(
        out / "scene.glb"
    )  # the glTF hand-off: the same transfer, y-up, with the light
    assert g["transfer"].shape == result["transfer"].shape
    assert g["light"]["bands"] == 3
    for name in ("unrotated.png", "rotated_exact.png", "rotated_paper.png", "difference.png"):
        assert _png(out / name).shape == (SIZE[1], SIZE[0], 3)
    h, w, _ = _png(out / "contact_sheet.png").shape
    assert w == 2 * SIZE[0] and h > 2 * SIZE[1]
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]  # no staging left behind


def test_report_has_table2_beside_the_paper(demo_run):
    out, result = demo_run
    text = (out / "report.md").read_text()
    assert "Table 2" in text and "0.39809 -0.21072 0.28598" in text and "Timings" in text
    # the CS-phase coefficients in the report agree with the paper's printed input (Monte Carlo
    # there)
    row = next(line for line in text.splitlines() if line.startswith("| cgaprt, paper's method"))
    ours_input = np.array(row.split("|")[2].split(), dtype=float)
    np.testing.assert_allclose(ours_input, paper_data.TABLE2_INPUT, atol=3e-3)
    ours_rot = np.array(row.split("|")[3].split(), dtype=float)
    np.testing.assert_allclose(ours_rot, paper_data.TABLE2_ROTATED_Y190, atol=6e-3)


def test_pictures_are_not_blank_and_rotation_is_visible(demo_run):
    out, result = demo_run
    pix = {
        n: _png(out / f"{n}.png").astype(float)
        for n in ("unrotated", "rotated_exact", "rotated_paper")
    }
    for img in pix.values():
        assert img.std() > 10  # structure, not a flat frame
    assert np.abs(pix["unrotated"] - pix["rotated_exact"]).mean() > 10
    assert np.abs(pix["rotated_paper"] - pix["rotated_exact"]).mean() > 2


def test_lit_from_above_the_top_of_the_sphere_is_brighter(demo_run):
    # The paper's light is mainly a disc around +z: on the demo sphere (centre and radius from
    # assets.demo_scene) a camera-facing point high on the sphere is brighter than a low one.
    _, result = demo_run
    cam = render.frame_mesh(
        result["scene"].vertices, SIZE, **{k: v for k, v in result["view"].items() if k != "size"}
    )
    centre, radius = np.array([-0.95, 0.55, 0.55]), 0.55
    to_cam = cam.eye - centre
    h = to_cam[:2] / np.linalg.norm(to_cam[:2])

    def pixel(elev_deg):
        e = np.radians(elev_deg)
        p = centre + radius * np.array([np.cos(e) * h[0], np.cos(e) * h[1], np.sin(e)])
        c = cam.mvp() @ np.r_[p, 1.0]
        x, y = (c[:2] / c[3] + 1) / 2 * np.array(SIZE)
        return result["images"]["unrotated"][int(SIZE[1] - y), int(x)]

    top, low = pixel(50.0), pixel(-20.0)
    assert top[3] == 1 and low[3] == 1
    assert render.luminance(top[:3]) > 1.5 * render.luminance(low[:3])


def test_exact_rotation_equals_reprojected_rotated_light(demo_run):
    _, result = demo_run
    r = ref.rot_matrix(result["rotor"])
    # g(s) = f(R^-1 s); rows s: R^-1 s = s @ R
    reprojected = ref.project(lambda s: lights.paper_light(s @ r), 3)
    np.testing.assert_allclose(result["exact"][:, 0], reprojected, atol=2e-4)
    scene, t = result["scene"], result["transfer"]
    img = render.render_prt(
        scene.vertices, scene.faces, t, np.repeat(reprojected[:, None], 3, 1), **result["view"]
    )
    exact = result["images"]["exact"]
    scale = np.percentile(render.luminance(np.abs(result["images"]["unrotated"][..., :3])), 99)
    assert np.abs(img - exact).max() < 2e-3 * scale
    # ... while the paper's method is far from it
    assert np.abs(result["images"]["paper"] - exact).max() > 0.05 * scale


def test_demo_command_line(tmp_path, capsys, api):  # noqa: F811
    rc = cli.main(
        ["demo", "-o", str(tmp_path / "d"), "--size", "64x48", "--samples", "16", "--no-progress"]
    )
    out = capsys.readouterr()
    assert rc == 0, out.err
    assert (tmp_path / "d" / "report.md").is_file() and "wrote 11 files" in out.out


def test_demo_into_missing_parent_writes_nothing(tmp_path, capsys, api):  # noqa: F811
    rc = cli.main(["demo", "-o", str(tmp_path / "no" / "such"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 1 and err.count("\n") == 1 and err.startswith("cgaprt demo: error:")
    assert list(tmp_path.iterdir()) == []


def test_report_says_where_the_rotated_light_comes_from(demo_run):
    """The report's sentence on the rotated picture is checked against the rotated light itself: the
    brightest direction near the horizon of the exact-rotated SH light, seen from the demo
    camera."""
    out, result = demo_run
    el = np.radians(np.linspace(-20, 20, 21))
    az = np.radians(np.arange(0, 360, 1.0))
    A, E = np.meshgrid(az, el)
    dirs = np.stack([np.cos(E) * np.cos(A), np.cos(E) * np.sin(A), np.sin(E)], axis=-1).reshape(
        -1, 3
    )
    radiance = cgaprt.sh_eval(dirs, 3) @ result["exact"][:, 0]
    peak = np.degrees(A.reshape(-1)[np.argmax(radiance)])
    lobe = demo.rotated_lobe()
    assert abs((peak - lobe["azimuth"] + 180) % 360 - 180) < 10
    from_camera = abs((peak - demo.VIEW["azimuth_deg"] + 180) % 360 - 180)
    report = (out / "report.md").read_text()
    assert from_camera > 90 and "lit from behind" in report and "front" not in report
