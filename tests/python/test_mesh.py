"""Mesh loading (trimesh: OBJ, PLY, STL, glTF, .gz), hashing and normals from files."""

from __future__ import annotations

import gzip

import cgaprt
import numpy as np
import pytest
import trimesh
from conftest import NO_DATA_REASON, SHARED_DATA

DATA = SHARED_DATA / "mesh"


def sample_mesh():
    m = trimesh.creation.icosphere(subdivisions=2)
    m.vertices = m.vertices * [1.0, 0.7, 1.3] + [0.1, 0.2, 0.3]
    return m


@pytest.mark.parametrize("ext", ["obj", "ply", "glb", "off"])
def test_formats_round_trip_vertices_and_faces(tmp_path, ext):
    m = sample_mesh()
    path = tmp_path / f"m.{ext}"
    m.export(path)
    loaded = cgaprt.load_mesh(
        path, up="z"
    )  # as stored (a glTF file would be turned z-up by default)
    assert loaded.vertices.dtype == np.float32 and loaded.faces.dtype == np.int64
    assert loaded.vertices.shape == m.vertices.shape and loaded.faces.shape == m.faces.shape
    # same triangles (as vertex positions), in the same order
    np.testing.assert_allclose(loaded.vertices[loaded.faces], m.vertices[m.faces], atol=1e-5)
    assert loaded.source == str(path)


def test_stl_is_merged_into_a_connected_mesh(tmp_path):
    m = sample_mesh()
    path = tmp_path / "m.stl"
    m.export(path)
    loaded = cgaprt.load_mesh(path)
    assert loaded.vertices.shape == m.vertices.shape  # STL stores 3 corners per face; merged back
    np.testing.assert_allclose(loaded.vertices[loaded.faces], m.vertices[m.faces], atol=1e-5)


@pytest.mark.parametrize("ext", ["ply", "obj", "stl"])
def test_gzipped_files(tmp_path, ext):
    m = sample_mesh()
    raw = tmp_path / f"m.{ext}"
    m.export(raw)
    gz = tmp_path / f"m.{ext}.gz"
    gz.write_bytes(gzip.compress(raw.read_bytes()))
    a, b = cgaprt.load_mesh(raw), cgaprt.load_mesh(gz)
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.faces, b.faces)


def test_obj_normals_are_kept_and_missing_normals_stay_none(tmp_path):
    obj = tmp_path / "n.obj"
    obj.write_text(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\n"
        "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0.6 0.8\n"
        "f 1//1 2//2 3//3\nf 2//2 4//4 3//3\n"
    )
    m = cgaprt.load_mesh(obj)
    assert m.normals is not None
    np.testing.assert_allclose(m.normals[3], [0, 0.6, 0.8], atol=1e-6)
    plain = tmp_path / "p.obj"
    plain.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert cgaprt.load_mesh(plain).normals is None


def test_gltf_scene_transforms_are_applied(tmp_path):
    a = trimesh.creation.box()
    b = trimesh.creation.box()
    scene = trimesh.Scene()
    scene.add_geometry(a, node_name="a")
    t = np.eye(4)
    t[:3, 3] = [5.0, 0.0, 0.0]
    scene.add_geometry(b, node_name="b", transform=t)
    path = tmp_path / "s.glb"
    scene.export(path)
    m = cgaprt.load_mesh(path)
    assert m.faces.shape == (24, 3) and m.vertices.shape[0] == 16
    assert m.vertices[:, 0].max() == pytest.approx(5.5)
    assert m.faces.max() == 15


def test_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such mesh file"):
        cgaprt.load_mesh(tmp_path / "missing.obj")
    bad = tmp_path / "x.xyz"
    bad.write_text("1 2 3\n")
    with pytest.raises(ValueError, match="unsupported mesh file type 'xyz'"):
        cgaprt.load_mesh(bad)
    empty = tmp_path / "e.obj"
    empty.write_text("# nothing\n")
    with pytest.raises(ValueError, match="e.obj"):
        cgaprt.load_mesh(empty)


def test_mesh_hash_identifies_geometry_and_faces():
    m = sample_mesh()
    v, f = m.vertices.astype(np.float32), m.faces
    h = cgaprt.mesh_hash(v, f)
    assert h.startswith("sha256:") and h == cgaprt.mesh_hash(
        v.astype(np.float64), f.astype(np.int32)
    )
    v2 = v.copy()
    v2[10, 1] += 1e-3
    assert cgaprt.mesh_hash(v2, f) != h
    assert cgaprt.mesh_hash(v, f[:, [0, 2, 1]]) != h
    assert cgaprt.mesh_hash(v, f[:-1]) != h


def test_bake_accepts_a_mesh_object():
    m = cgaprt.Mesh(vertices=sample_mesh().vertices.astype(np.float32), faces=sample_mesh().faces)
    T = cgaprt.bake(m, samples=64, progress=False)
    np.testing.assert_array_equal(T, cgaprt.bake(m.vertices, m.faces, samples=64, progress=False))
    with pytest.raises(ValueError, match="either a Mesh"):
        cgaprt.bake(m, m.faces, progress=False)


@pytest.mark.skipif(not (DATA / "glmark2-bunny.obj").is_file(), reason=NO_DATA_REASON)
def test_shared_bunny_and_dragon():
    bunny = cgaprt.load_mesh(DATA / "glmark2-bunny.obj")
    assert bunny.vertices.shape == (34835, 3) and bunny.faces.shape == (69666, 3)
    dragon = cgaprt.load_mesh(DATA / "dragon_vrip_res4.ply.gz")
    assert dragon.vertices.shape[0] > 1000 and dragon.faces.max() < dragon.vertices.shape[0]


def test_truncated_ascii_ply_is_refused(tmp_path):
    """trimesh reads a cut-off ASCII PLY without complaint; the header's counts catch it."""
    import trimesh

    trimesh.creation.icosphere(subdivisions=3).export(tmp_path / "full.ply", encoding="ascii")
    data = (tmp_path / "full.ply").read_bytes()
    assert cgaprt.load_mesh(tmp_path / "full.ply").vertex_count == 642
    for cut in (0.5, 0.9):  # cut after a whole line, as a failed copy does
        (tmp_path / "cut.ply").write_bytes(data[: data.rindex(b"\n", 0, int(len(data) * cut)) + 1])
        with pytest.raises(
            ValueError, match="cut.ply: the header declares 642 vertices.*truncated or corrupt"
        ):
            cgaprt.load_mesh(tmp_path / "cut.ply")


def test_load_mesh_up_matches_bake_up(tmp_path):
    """bake(load_mesh(p, up="y")) is the CLI's `bake p --up y`: same mesh hash, same transfer
    (a new user ran into it)."""
    from conftest import cli_process

    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "ball.obj")
    r = cli_process(
        "bake",
        tmp_path / "ball.obj",
        "-o",
        tmp_path / "cli.npz",
        "--up",
        "y",
        "--samples",
        "64",
        "--no-progress",
    )
    assert r.returncode == 0, r.stderr
    mesh = cgaprt.load_mesh(tmp_path / "ball.obj", up="y")
    assert mesh.up == "y"
    t = cgaprt.bake(mesh, samples=64, progress=False, return_info=True)
    from_cli = cgaprt.load_transfer(tmp_path / "cli.npz", mesh)
    assert (
        t.info["mesh_hash"] == from_cli.info["mesh_hash"]
        and t.info["mesh_up"] == from_cli.info["mesh_up"] == "y"
    )
    np.testing.assert_array_equal(t.coeffs, from_cli.coeffs)
    as_stored = cgaprt.load_mesh(tmp_path / "ball.obj")
    np.testing.assert_array_equal(as_stored.vertices[:, 1], mesh.vertices[:, 2])  # y-up -> z-up
    with pytest.raises(ValueError, match="up: the file's up axis must be one of"):
        cgaprt.load_mesh(tmp_path / "ball.obj", up="x")
    assert (
        cgaprt.io.mesh.default_up("scene.glb") == "y"
        and cgaprt.io.mesh.default_up("ball.obj") == "z"
    )
