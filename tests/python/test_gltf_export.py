"""glTF 2.0 export (cgaprt/io/gltf.py, `cgaprt export`): validated by the Khronos glTF-Validator,
read by
three.js's GLTFLoader, shaded the same in the y-up frame, and refusing bad input cleanly."""

import json

import cgaprt
import node_tools
import numpy as np
import pytest
from cgaprt.io.coefficients import Coefficients, write_coefficients
from cgaprt.io.engine_formats import Y_UP_MATRIX, to_format
from conftest import cli_process
from ray_reference import brute_force_shadowed
from scenes import two_mesh_gltf


def _torus_on_plane():
    """A small z-up scene: a ground quad grid and a box above it (the box shadows the ground)."""
    import trimesh

    ground = trimesh.creation.box(extents=(4.0, 4.0, 0.1))
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    box.apply_translation((0, 0, 1.0))
    ground = ground.subdivide().subdivide()
    return trimesh.util.concatenate([ground, box])


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    d = tmp_path_factory.mktemp("gltf")
    tm = _torus_on_plane()
    tm.export(d / "scene.ply")
    mesh = cgaprt.load_mesh(d / "scene.ply")
    t = cgaprt.bake(mesh, bands=3, mode="shadowed", samples=128, return_info=True, progress=False)
    cgaprt.save_transfer(d / "t.npz", t)
    light = Coefficients(np.random.default_rng(3).normal(size=(9, 3)), source="random")
    write_coefficients(d / "light.json", light)
    return d, mesh, cgaprt.load_transfer(d / "t.npz"), light


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_round_trip_and_y_up_shading(baked, suffix):
    d, mesh, t, light = baked
    out = cgaprt.export_gltf(d / f"s{suffix}", mesh, t, light)
    g = cgaprt.read_gltf(out)
    assert np.allclose(g["positions"], mesh.vertices @ Y_UP_MATRIX.T, atol=0)
    assert np.array_equal(g["faces"], mesh.faces)
    assert np.allclose(np.linalg.norm(g["meshes"][0]["normals"], axis=1), 1, atol=1e-6)
    info = g["info"]
    assert (
        info["bands"] == 3
        and info["cs_phase"] is False
        and info["attributes"] == ["_PRT_T0", "_PRT_T1", "_PRT_T2"]
    )
    assert info["mesh_hash"] == t.info["mesh_hash"] and info["baked_up"] == "z"
    # y-up transfer . y-up light == z-up transfer . z-up light at every vertex
    light_y = np.array(g["light"]["coefficients"])
    z_up = cgaprt.shade(t, light.coeffs).astype(np.float64)
    y_up = g["transfer"] @ light_y
    assert np.abs(y_up - z_up).max() <= 1e-5 * np.abs(z_up).max()
    # the light is three's LightProbe numbers
    assert np.allclose(light_y.reshape(-1), to_format(light, "threejs")["object"]["sh"], atol=1e-12)


def test_up_y_bake_round_trips_to_the_file_frame(tmp_path):
    import trimesh

    tm = trimesh.creation.icosphere(subdivisions=2)
    tm.export(tmp_path / "ball.obj")
    r = cli_process(
        "bake",
        tmp_path / "ball.obj",
        "-o",
        tmp_path / "b.npz",
        "--up",
        "y",
        "--samples",
        "64",
        "--no-progress",
    )
    assert r.returncode == 0, r.stderr
    r = cli_process(
        "export", tmp_path / "ball.obj", "--transfer", tmp_path / "b.npz", "-o", tmp_path / "b.glb"
    )
    assert r.returncode == 0, r.stderr
    g = cgaprt.read_gltf(tmp_path / "b.glb")
    assert np.array_equal(
        g["positions"].astype(np.float32), cgaprt.load_mesh(tmp_path / "ball.obj").vertices
    )
    assert g["info"]["baked_up"] == "y"


def test_five_bands_pack_into_vec4_groups(tmp_path):
    mesh = cgaprt.Mesh(
        vertices=np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32),
        faces=np.array([[0, 1, 2]]),
    )
    t = cgaprt.bake(mesh, bands=5, mode="unshadowed", samples=64, return_info=True, progress=False)
    g = cgaprt.read_gltf(cgaprt.export_gltf(tmp_path / "tri.glb", mesh, t))
    assert g["info"]["attributes"] == [f"_PRT_T{k}" for k in range(7)]  # 25 = 6 x 4 + 1
    z = np.array(t.coeffs, np.float64)
    back = cgaprt.io.engine_formats.from_y_up(g["transfer"])
    assert np.allclose(back, z, atol=1e-6)


@node_tools.requires_node
def test_validator_and_three_gltf_loader(baked):
    d, mesh, t, light = baked
    glb = cgaprt.export_gltf(d / "v.glb", mesh, t, light)
    gltf = cgaprt.export_gltf(d / "v.gltf", mesh, t)
    for report in node_tools.validate(glb, gltf):
        assert (report["errors"], report["warnings"]) == (0, 0), report["messages"]
    r = node_tools.three({"glb": str(glb)})
    attrs = r["glb_attributes"]
    g = cgaprt.read_gltf(glb)
    got = np.column_stack(
        [
            np.array(attrs[n.lower()]["array"]).reshape(len(mesh.vertices), -1)
            for n in g["info"]["attributes"]
        ]
    )
    assert np.array_equal(got.astype(np.float32), g["transfer"].astype(np.float32))
    assert np.array_equal(
        np.array(attrs["position"]["array"]).reshape(-1, 3).astype(np.float32),
        g["positions"].astype(np.float32),
    )
    assert r["glb_mesh_extras"]["cgaprt"]["bands"] == 3
    assert r["glb_scene_extras"]["cgaprt_light"]["frame"] == "glTF (y-up)"


@node_tools.requires_node
def test_validator_rejects_a_broken_file(baked, tmp_path):
    """The validator check can fail: a file with a wrong accessor count is reported."""
    d, mesh, t, _ = baked
    out = cgaprt.export_gltf(tmp_path / "bad.gltf", mesh, t)
    doc = json.loads(out.read_text())
    doc["accessors"][0]["count"] += 1
    out.write_text(json.dumps(doc))
    (report,) = node_tools.validate(out)
    assert report["errors"] > 0


def test_cli_export_with_env_and_errors(baked, tmp_path):
    d, mesh, t, _ = baked
    r = cli_process(
        "export",
        d / "scene.ply",
        "--transfer",
        d / "t.npz",
        "--env",
        "builtin:paper",
        "-o",
        tmp_path / "p.glb",
    )
    assert r.returncode == 0, r.stderr
    assert cgaprt.read_gltf(tmp_path / "p.glb")["light"]["bands"] == 3
    # a transfer that belongs to another mesh
    import trimesh

    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "other.obj")
    cases = [
        (
            ("export", tmp_path / "other.obj", "--transfer", d / "t.npz", "-o", tmp_path / "x.glb"),
            "vertices",
        ),
        (
            ("export", d / "scene.ply", "--transfer", d / "t.npz", "-o", tmp_path / "x.fbx"),
            ".glb or .gltf",
        ),
        (
            ("export", d / "scene.ply", "--transfer", d / "light.json", "-o", tmp_path / "x.glb"),
            "not a readable .npz",
        ),
    ]
    for args, msg in cases:
        r = cli_process(*args)
        assert r.returncode != 0 and msg in r.stderr and r.stderr.count("\n") == 1, (args, r.stderr)
    assert not list(tmp_path.glob("x.*")) and not list(tmp_path.glob(".x.*"))


def test_read_gltf_refuses_other_files(tmp_path):
    (tmp_path / "a.glb").write_bytes(b"glTF\x02\x00\x00\x00\x10\x00\x00\x00")
    with pytest.raises(ValueError, match="a.glb"):
        cgaprt.read_gltf(tmp_path / "a.glb")
    (tmp_path / "b.gltf").write_text(json.dumps({"asset": {"version": "2.0"}}))
    with pytest.raises(ValueError, match="b.gltf"):
        cgaprt.read_gltf(tmp_path / "b.gltf")


def test_gltf_scene_bakes_as_one_scene_and_exports_the_same_nodes(tmp_path):
    two_mesh_gltf(tmp_path / "in.glb")
    r = cli_process(
        "bake",
        tmp_path / "in.glb",
        "-o",
        tmp_path / "t.npz",
        "--mode",
        "shadowed",
        "--samples",
        "256",
        "--seed",
        "7",
        "--no-progress",
    )
    assert r.returncode == 0, r.stderr
    assert "2 meshes baked as one scene" in r.stdout and "up y" in r.stdout
    mesh = cgaprt.load_mesh(
        tmp_path / "in.glb"
    )  # glTF: y-up by default, turned z-up as the bake did
    assert mesh.up == "y"
    names = [p.name for p in mesh.parts]
    assert sorted(names) == ["box", "ground"]
    t = cgaprt.load_transfer(tmp_path / "t.npz")
    assert [p["name"] for p in t.info["parts"]] == names and t.info["mesh_up"] == "y"

    # the box shadows the ground (another mesh): brute-force rays at the most shadowed ground
    # vertices
    assert (
        cgaprt.load_transfer(tmp_path / "t.npz", mesh).vertex_count == mesh.vertex_count
    )  # same hash
    unshadowed = cgaprt.bake(mesh, bands=3, mode="unshadowed", samples=256, seed=7, progress=False)
    ground = mesh.parts[names.index("ground")]
    loss = (unshadowed[:, 0] - t.coeffs[:, 0])[
        ground.vertex_start : ground.vertex_start + ground.vertex_count
    ]
    assert loss.max() > 0.1
    pick = ground.vertex_start + np.argsort(loss)[-6:]
    v, n = mesh.vertices.astype(np.float64), mesh.normals.astype(np.float64)
    ref = brute_force_shadowed(v[pick], n[pick], v, mesh.faces, 256, 7, t.info["ray_offset"], 3)
    assert np.abs(t.coeffs[pick] - ref).max() < 1e-5

    r = cli_process(
        "export", tmp_path / "in.glb", "--transfer", tmp_path / "t.npz", "-o", tmp_path / "out.glb"
    )
    assert r.returncode == 0, r.stderr
    g = cgaprt.read_gltf(tmp_path / "out.glb")
    assert [m["name"] for m in g["meshes"]] == names
    file_frame = cgaprt.load_mesh(tmp_path / "in.glb", up="z")  # as stored
    assert np.allclose(
        g["positions"], file_frame.vertices, atol=1e-5
    )  # world positions in the file's own frame
    box_in = trimesh_node_matrix(tmp_path / "in.glb", "box")
    assert np.allclose(g["meshes"][names.index("box")]["matrix"], box_in, atol=1e-6)
    assert np.allclose(
        g["transfer"], cgaprt.io.engine_formats.to_y_up(t.coeffs.astype(np.float64)), atol=1e-6
    )
    if node_tools.available() is None:
        (report,) = node_tools.validate(tmp_path / "out.glb")
        assert (report["errors"], report["warnings"]) == (0, 0), report["messages"]


def trimesh_node_matrix(path, node):
    import trimesh

    return np.asarray(trimesh.load(path).graph[node][0])


def test_malformed_gltf_input_is_one_line(tmp_path):
    (tmp_path / "bad.glb").write_bytes(b"glTF\x02\x00\x00\x00" + b"\xff" * 40)
    r = cli_process(
        "bake", tmp_path / "bad.glb", "-o", tmp_path / "t.npz", "--samples", "16", "--no-progress"
    )
    assert r.returncode == 1 and "bad.glb" in r.stderr and r.stderr.count("\n") == 1, r.stderr
    assert not (tmp_path / "t.npz").exists()
