"""Colour through the command line: `cgaprt bake --albedo file` bakes the glTF's colours (COLOR_0
times the material's baseColorFactor) as an RGB transfer; `cgaprt render` shades it; `cgaprt
export` packs it as _PRT_T{k}_R/_G/_B attributes that the Khronos validator accepts and that read
back as the .npz channels (cgaprt/io/gltf.py)."""

import json

import cgaprt
import node_tools
import numpy as np
import pytest
from cgaprt.cli.inputs import load_mesh
from cgaprt.io.engine_formats import to_y_up
from cgaprt.io.gltf_read import load_document
from cli_fixtures import requires_gl
from conftest import cli_process
from scenes import two_mesh_gltf
from test_colour_bleeding import write_gltf

pytest.importorskip("embreex")

RED, WHITE = [0.8, 0.1, 0.1, 1.0], [0.8, 0.8, 0.8, 1.0]


def coloured_scene(path, ground=RED, box=WHITE):
    """two_mesh_gltf (a box floating above a ground slab) with a baseColorFactor per mesh."""
    two_mesh_gltf(path)
    doc = json.loads(path.read_text())
    factors = {"ground": ground, "box": box}
    doc["materials"] = []
    for m in doc["meshes"]:
        m["primitives"][0]["material"] = len(doc["materials"])
        doc["materials"].append({"pbrMetallicRoughness": {"baseColorFactor": factors[m["name"]]}})
    path.write_text(json.dumps(doc))
    return path


def bake(tmp_path, mesh, *extra):
    out = tmp_path / "t.npz"
    r = cli_process("bake", mesh, "-o", out, "--albedo", "file", "--no-progress", *extra)
    assert r.returncode == 0, r.stderr
    return out, r.stdout


@pytest.fixture(scope="module")
def rgb_bake(tmp_path_factory):
    d = tmp_path_factory.mktemp("colour_cli")
    scene = coloured_scene(d / "scene.gltf")
    out, stdout = bake(d, scene, "--mode", "interreflected", "--samples", "256")
    return d, scene, out, stdout


def test_bake_albedo_file_is_the_rgb_bake_of_the_file_colours(rgb_bake):
    d, scene, out, stdout = rgb_bake
    assert "RGB (V, n^2, 3)" in stdout
    mesh, parts = load_mesh(scene, with_parts=True)
    z_up = cgaprt.io.mesh.to_z_up(mesh, "y")
    t = cgaprt.load_transfer(out, z_up)
    assert (
        t.channels == 3 and t.info["channels"] == 3 and t.coeffs.shape == (len(z_up.vertices), 9, 3)
    )
    assert np.array_equal(t.albedo, z_up.colours)
    ground = next(p for p in parts if p.name == "ground")
    rows = slice(ground.vertex_start, ground.vertex_start + ground.vertex_count)
    assert np.allclose(z_up.colours[rows], RED[:3]) and np.allclose(
        np.delete(z_up.colours, rows, 0), WHITE[:3]
    )
    # the same bake in process (same sample set): bit for bit
    same = cgaprt.bake(
        z_up.vertices, z_up.faces, z_up.normals, mode="interreflected", samples=256,
        albedo=z_up.colours, progress=False,
    )  # fmt: skip
    assert np.array_equal(same, t.coeffs)
    # the white box's underside, above the red ground, turns red; its top stays white
    light = cgaprt.project_function(lambda s: np.ones(len(s)), 3)
    box = np.delete(np.arange(len(z_up.vertices)), rows)
    low = box[z_up.vertices[box, 2] < np.median(z_up.vertices[box, 2])]
    high = np.setdiff1d(box, low)
    rgb = cgaprt.shade(t.coeffs, np.repeat(light[:, None], 3, axis=1))
    assert np.all(rgb[low, 0] > 1.05 * rgb[low, 1]), rgb[low]
    assert np.all(rgb[high, 0] < 1.02 * rgb[high, 1]), rgb[high]


def test_grey_file_colours_keep_one_channel(tmp_path):
    scene = coloured_scene(tmp_path / "grey.gltf", ground=WHITE, box=WHITE)
    out, stdout = bake(tmp_path, scene, "--samples", "64")
    t = cgaprt.load_transfer(out)
    assert t.channels == 1 and t.coeffs.ndim == 2 and "RGB" not in stdout
    assert np.allclose(t.albedo, 0.8)


def test_colour_0_times_base_colour_factor(tmp_path):
    gltf = write_gltf(
        tmp_path / "tri.gltf", [[255, 0, 0], [0, 255, 0], [0, 0, 255]], [1, 0.5, 1, 1], 5121
    )
    out, _ = bake(tmp_path, gltf, "--samples", "16", "--mode", "unshadowed")
    t = cgaprt.load_transfer(out)
    np.testing.assert_allclose(t.albedo, [[1, 0, 0], [0, 0.5, 0], [0, 0, 1]], atol=1e-6)
    # unshadowed: T[v, :, c] = albedo[v, c] * (the albedo-1 transfer)
    one = cgaprt.bake(
        *(lambda m: (m.vertices, m.faces))(cgaprt.load_mesh(gltf)),
        samples=16,
        mode="unshadowed",
        progress=False,
    )
    np.testing.assert_allclose(t.coeffs, one[:, :, None] * t.albedo[:, None, :], rtol=1e-6, atol=0)


@requires_gl
def test_render_shades_the_rgb_file(rgb_bake, tmp_path):
    d, scene, out, _ = rgb_bake
    png = tmp_path / "r.png"
    r = cli_process(
        "render", scene, "--transfer", out, "--env", "builtin:paper", "-o", png, "--size", "96x64"
    )
    assert r.returncode == 0, r.stderr
    from PIL import Image

    img = np.asarray(Image.open(png).convert("RGB"), np.int64)
    assert (img[..., 0] - img[..., 1]).max() > 60  # the red ground is drawn red


@node_tools.requires_node
def test_export_packs_rgb_channels_and_validates(rgb_bake, tmp_path):
    d, scene, out, _ = rgb_bake
    glb = tmp_path / "s.glb"
    r = cli_process("export", scene, "--transfer", out, "--env", "builtin:paper", "-o", glb)
    assert r.returncode == 0, r.stderr
    (report,) = node_tools.validate(glb)
    assert (report["errors"], report["warnings"]) == (0, 0), report["messages"]
    t = cgaprt.load_transfer(out)
    expected = to_y_up(np.asarray(t.coeffs, np.float64)).astype(np.float32)  # glTF's y-up frame
    g = load_document(glb)
    blob = g.buffer(0)
    doc = g.doc
    for m in doc["meshes"]:
        info, attrs = m["extras"]["cgaprt"], m["primitives"][0]["attributes"]
        assert info["channels"] == 3
        start = info["first_vertex"]
        for c, suffix in enumerate("RGB"):
            columns = []
            for k in range(3):  # 9 coefficients: VEC4, VEC4, SCALAR
                acc = doc["accessors"][attrs[f"_PRT_T{k}_{suffix}"]]
                view = doc["bufferViews"][acc["bufferView"]]
                width = {"VEC4": 4, "SCALAR": 1}[acc["type"]]
                a = np.frombuffer(blob, "<f4", acc["count"] * width, view["byteOffset"])
                columns.append(a.reshape(acc["count"], width))
            got = np.hstack(columns)
            assert np.array_equal(got, expected[start : start + len(got), :, c])
    back = cgaprt.read_gltf(glb)["transfer"]
    assert back.shape == t.coeffs.shape and np.array_equal(back.astype(np.float32), expected)


def test_albedo_file_without_colours_is_one_line_naming_the_file(tmp_path):
    plain = tmp_path / "plain.gltf"
    two_mesh_gltf(plain)
    r = cli_process("bake", plain, "-o", tmp_path / "t.npz", "--albedo", "file", "--no-progress")
    assert r.returncode == 1 and r.stderr.count("\n") == 1, r.stderr
    assert str(plain) in r.stderr and "no vertex colours" in r.stderr
    assert not (tmp_path / "t.npz").exists()


@pytest.mark.parametrize("value", ["red", "0.5,0.5", "1,nan,1", "-1"])
def test_bad_albedo_argument_is_refused(tmp_path, value):
    r = cli_process("bake", "builtin:sphere", "-o", tmp_path / "t.npz", "--albedo", value)
    assert r.returncode == 2 and "argument --albedo: expected a number, R,G,B" in r.stderr
    assert not (tmp_path / "t.npz").exists()


def test_render_refuses_a_transfer_of_two_channels(rgb_bake, tmp_path):
    d, scene, out, _ = rgb_bake
    t = cgaprt.load_transfer(out)
    with np.load(out) as z:
        meta = json.loads(str(z["metadata"]))
    meta.pop("channels", None)
    bad = tmp_path / "two.npz"
    np.savez(bad, transfer=t.coeffs[:, :, :2], metadata=np.array(json.dumps(meta)))
    r = cli_process(
        "render", scene, "--transfer", bad, "--env", "builtin:paper", "-o", tmp_path / "o.png"
    )
    assert r.returncode == 1 and r.stderr.count("\n") == 1 and str(bad) in r.stderr, r.stderr
    assert not (tmp_path / "o.png").exists()


def test_view_refuses_an_rgb_export_in_one_line(rgb_bake, tmp_path):
    """The viewer's shaders read one channel: an RGB export is refused before serving, naming the
    file and the mesh."""
    _, scene, out, _ = rgb_bake
    glb = tmp_path / "s.glb"
    r = cli_process("export", scene, "--transfer", out, "--env", "builtin:paper", "-o", glb)
    assert r.returncode == 0, r.stderr
    r = cli_process("view", glb, "--no-browser", "--port", "0")
    lines = r.stderr.strip().splitlines()
    assert r.returncode != 0 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert str(glb) in lines[0] and "meshes[0]" in lines[0] and "RGB transfer" in lines[0]
