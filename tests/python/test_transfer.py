"""Transfer files: round trip, atomic writes, and clear errors for files of another mesh."""

from __future__ import annotations

import json

import cgaprt
import numpy as np
import pytest
import trimesh


def sphere():
    m = trimesh.creation.icosphere(subdivisions=2)
    return m.vertices.astype(np.float32), m.faces


def baked(**kw):
    v, f = sphere()
    kw.setdefault("samples", 64)
    return v, f, cgaprt.bake(v, f, mode="shadowed", progress=False, return_info=True, **kw)


def test_round_trip_keeps_coefficients_and_metadata(tmp_path):
    v, f, tr = baked(bands=4, seed=9, cs_phase=True)
    path = cgaprt.save_transfer(tmp_path / "t.npz", tr)
    back = cgaprt.load_transfer(path, mesh=(v, f))
    np.testing.assert_array_equal(back.coeffs, tr.coeffs)
    assert back.info == tr.info
    for key, value in dict(
        bands=4,
        cs_phase=True,
        mode="shadowed",
        samples=64,
        seed=9,
        bounces=0,
        albedo=1.0,
        vertex_count=len(v),
        format_version=1,
        cgaprt_version=cgaprt.__version__,
    ).items():
        assert back.info[key] == value, key
    assert back.info["mesh_hash"] == cgaprt.mesh_hash(v, f)
    assert back.bands == 4 and back.cs_phase and back.mode == "shadowed"
    # a plain numpy archive with a JSON metadata string
    with np.load(path) as z:
        assert json.loads(str(z["metadata"]))["format"] == "cgaprt-transfer"
        assert z["transfer"].dtype == np.float32


def test_per_vertex_albedo_is_stored(tmp_path):
    v, f = sphere()
    albedo = np.linspace(0.1, 0.9, len(v)).astype(np.float32)
    tr = cgaprt.bake(
        v, f, mode="shadowed", samples=32, albedo=albedo, progress=False, return_info=True
    )
    back = cgaprt.load_transfer(cgaprt.save_transfer(tmp_path / "a.npz", tr))
    assert back.info["albedo"] == "per-vertex"
    np.testing.assert_array_equal(back.albedo, albedo)


def test_other_mesh_is_rejected(tmp_path):
    v, f, tr = baked()
    path = cgaprt.save_transfer(tmp_path / "t.npz", tr)
    other = trimesh.creation.icosphere(subdivisions=1)
    with pytest.raises(ValueError, match=r"baked for 162 vertices, the mesh has 42"):
        cgaprt.load_transfer(path, mesh=(other.vertices, other.faces))
    moved = v.copy()
    moved[0] += 0.01
    with pytest.raises(ValueError, match="mesh hash mismatch"):
        cgaprt.load_transfer(path, mesh=(moved, f))
    with pytest.raises(ValueError, match="mesh hash mismatch"):
        cgaprt.load_transfer(path, mesh=cgaprt.Mesh(vertices=v, faces=f[:, [0, 2, 1]]))
    cgaprt.load_transfer(path, mesh=cgaprt.Mesh(vertices=v, faces=f))  # the right mesh loads


def test_atomic_write_replaces_and_leaves_no_temp(tmp_path):
    _, _, a = baked(seed=1)
    _, _, b = baked(seed=2)
    path = tmp_path / "t.npz"
    cgaprt.save_transfer(path, a)
    cgaprt.save_transfer(path, b)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.npz"]
    np.testing.assert_array_equal(cgaprt.load_transfer(path).coeffs, b.coeffs)


def test_failed_write_leaves_nothing(tmp_path, monkeypatch):
    _, _, a = baked()

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez", broken)
    with pytest.raises(OSError, match="disk full"):
        cgaprt.save_transfer(tmp_path / "t.npz", a)
    assert list(tmp_path.iterdir()) == []


def test_bad_files_give_clear_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such transfer file"):
        cgaprt.load_transfer(tmp_path / "none.npz")
    junk = tmp_path / "junk.npz"
    junk.write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="junk.npz: not a readable .npz"):
        cgaprt.load_transfer(junk)
    other = tmp_path / "other.npz"
    np.savez(other, x=np.zeros(3))
    with pytest.raises(ValueError, match="not a cgaprt transfer file"):
        cgaprt.load_transfer(other)
    _, _, tr = baked()
    future = dict(tr.info, format_version=99)
    path = tmp_path / "future.npz"
    np.savez(path, transfer=tr.coeffs, metadata=np.array(json.dumps(future)))
    with pytest.raises(ValueError, match="format_version 99 is newer"):
        cgaprt.load_transfer(path)
    wrong = tmp_path / "wrong.npz"
    np.savez(wrong, transfer=tr.coeffs[:, :4], metadata=np.array(json.dumps(tr.info)))
    with pytest.raises(ValueError, match="does not match its metadata"):
        cgaprt.load_transfer(wrong)


def test_save_plain_array_names_the_metadata_it_needs(tmp_path):
    with pytest.raises(ValueError, match=r"missing metadata info\['cs_phase'\].*; mesh=: the mesh"):
        cgaprt.save_transfer(tmp_path / "t.npz", np.zeros((3, 9), np.float32))
    with pytest.raises(ValueError, match="not a square"):
        cgaprt.save_transfer(tmp_path / "t.npz", np.zeros((3, 8), np.float32))
    assert list(tmp_path.iterdir()) == []


def test_save_plain_array_with_its_mesh_loads_and_shades_again(tmp_path):
    """A bare array plus cs_phase and the mesh is a complete transfer file: load_transfer checks it
    against the mesh and shade uses its convention."""
    v, f = np.eye(3), np.array([[0, 1, 2]])
    mesh = cgaprt.Mesh(vertices=v.astype(np.float32), faces=f)
    coeffs = np.arange(27, dtype=np.float32).reshape(3, 9) / 27
    cgaprt.save_transfer(tmp_path / "t.npz", coeffs, info={"cs_phase": True}, mesh=mesh)
    t = cgaprt.load_transfer(tmp_path / "t.npz", mesh)
    assert t.cs_phase and t.info["mesh_up"] == "z"
    light = np.random.default_rng(0).normal(size=(9, 3))
    np.testing.assert_allclose(cgaprt.shade(t, light, cs_phase=True), coeffs @ light, rtol=1e-6)


def test_up_y_bake_loads_with_the_mesh_as_its_file_holds_it(tmp_path):
    """`cgaprt bake --up y` then load_transfer(path, load_mesh(file)): the same mesh, not a hash
    mismatch."""
    from conftest import cli_process

    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "ball.obj")
    r = cli_process(
        "bake",
        tmp_path / "ball.obj",
        "-o",
        tmp_path / "b.npz",
        "--up",
        "y",
        "--samples",
        "16",
        "--no-progress",
    )
    assert r.returncode == 0, r.stderr
    mesh = cgaprt.load_mesh(tmp_path / "ball.obj")
    t = cgaprt.load_transfer(tmp_path / "b.npz", mesh)
    assert t.info["mesh_up"] == "y" and t.vertex_count == mesh.vertex_count
    moved = cgaprt.Mesh(vertices=mesh.vertices + np.float32(0.5), faces=mesh.faces)
    with pytest.raises(ValueError, match="mesh hash mismatch"):
        cgaprt.load_transfer(tmp_path / "b.npz", moved)
