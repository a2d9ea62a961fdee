"""Hostile glTF input (issue S): cgaprt's own glTF reader (cgaprt/io/gltf_read.py) refuses each
class of bad file with one line naming the file and the JSON path, in bounded time and memory, and
reads the legal features (external buffers, sparse accessors, degenerate node transforms)
correctly; `export` never writes NaN or Infinity."""

import json
import os
import struct
import subprocess
import sys

import cgaprt
import numpy as np
import pytest
from conftest import cli_process

TIMEOUT = 120  # seconds for any one subprocess: a hang fails instead of blocking the suite


def _glb(doc: dict, blob: bytes = b"", json_bytes: bytes | None = None) -> bytes:
    js = json.dumps(doc).encode() if json_bytes is None else json_bytes
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    chunks = struct.pack("<II", len(js), 0x4E4F534A) + js
    if blob:
        chunks += struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def _triangle_doc(vertices=None, indices=(0, 1, 2), nodes=None, uri=None):
    """A one-mesh document over one buffer: POSITION (float VEC3), then UNSIGNED_SHORT indices."""
    v = np.asarray(
        vertices if vertices is not None else [[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32
    )
    i = np.asarray(indices, np.uint16)
    blob = v.tobytes() + i.tobytes()
    blob += b"\0" * (-len(blob) % 4)
    buffer = {"byteLength": len(blob)}
    if uri is not None:
        buffer["uri"] = uri
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": nodes or [{"mesh": 0, "name": "tri"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(v), "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": len(i), "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": v.nbytes},
            {"buffer": 0, "byteOffset": v.nbytes, "byteLength": i.nbytes},
        ],
        "buffers": [buffer],
    }
    return doc, blob


def _cgaprt(*args, limit_bytes=None):
    """`cgaprt ARGS` in a subprocess with a timeout and optionally an address-space limit."""

    def limit():
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))

    return subprocess.run(
        [sys.executable, "-m", "cgaprt.cli", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
        preexec_fn=limit if limit_bytes else None,
    )


def _refused(tmp_path, path, *fragments, limit_bytes=None):
    """`cgaprt bake path` fails with one line naming the file and each fragment, no output."""
    out = tmp_path / "t.npz"
    r = _cgaprt("bake", path, "--samples", "8", "--no-progress", "-o", out, limit_bytes=limit_bytes)
    assert r.returncode != 0 and r.returncode > 0, (r.returncode, r.stderr)  # not a signal
    assert "Traceback" not in r.stderr, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("cgaprt bake: error: "), lines[0]
    assert os.path.basename(str(path)) in lines[0], lines[0]
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    assert not out.exists()
    return lines[0]


def _write(tmp_path, name, doc, blob=b""):
    path = tmp_path / name
    path.write_bytes(_glb(doc, blob))
    return path


# -- memory: a scene whose instances would not fit ---------------------------------------------


def _big_mesh_doc(instances: int, distinct_nodes: bool):
    """A mesh of 10,000 vertices (a grid) placed `instances` times: by one node listed that many
    times in the scene, or by that many nodes."""
    n = 100
    x, y = np.meshgrid(np.arange(n, dtype=np.float32), np.arange(n, dtype=np.float32))
    v = np.stack([x.ravel(), y.ravel(), np.zeros(n * n, np.float32)], axis=1)
    q = (np.arange(n - 1)[:, None] * n + np.arange(n - 1)[None, :]).ravel()
    faces = np.concatenate([np.stack([q, q + 1, q + n], 1), np.stack([q + 1, q + n + 1, q + n], 1)])
    doc, blob = _triangle_doc(v, faces.ravel())
    if distinct_nodes:
        doc["nodes"] = [{"mesh": 0, "translation": [0, 0, float(k)]} for k in range(instances)]
        doc["scenes"] = [{"nodes": list(range(instances))}]
    else:
        doc["scenes"] = [{"nodes": [0] * instances}]
    return doc, blob


def test_one_node_listed_3000_times_is_refused(tmp_path):
    path = _write(tmp_path, "scene.glb", *_big_mesh_doc(3000, distinct_nodes=False))
    assert path.stat().st_size < 400_000
    _refused(tmp_path, path, "scenes[0].nodes[1]", "listed again", limit_bytes=2 << 30)


def test_3000_instances_beyond_the_memory_budget_are_refused_before_allocating(tmp_path):
    path = _write(tmp_path, "scene.glb", *_big_mesh_doc(3000, distinct_nodes=True))
    _refused(tmp_path, path, "scenes[0]", "3000 mesh instances", "GiB", limit_bytes=2 << 30)


# -- buffers: FIFOs, devices, traversal, short files -------------------------------------------


def test_buffer_naming_a_fifo_is_refused_without_reading_it(tmp_path):
    os.mkfifo(tmp_path / "pipe.bin")
    doc, _ = _triangle_doc(uri="pipe.bin")
    path = tmp_path / "fifo.gltf"
    path.write_text(json.dumps(doc))
    _refused(tmp_path, path, "buffers[0].uri", "FIFO")


@pytest.mark.parametrize(
    "uri, message",
    [
        ("/dev/zero", "not a relative path"),
        ("file:///dev/zero", "not a relative path"),
        ("../outside.bin", "out of the glTF file's folder"),
        ("sub/../../outside.bin", "out of the glTF file's folder"),
        ("zero.bin", "link leading out"),  # a symbolic link to /dev/zero
        ("folder.bin", "a directory"),
        ("short.bin", "fewer than the"),
    ],
)
def test_buffer_uris_outside_regular_files_beside_the_file_are_refused(tmp_path, uri, message):
    (tmp_path / "zero.bin").symlink_to("/dev/zero")
    (tmp_path / "folder.bin").mkdir()
    (tmp_path / "short.bin").write_bytes(b"\0" * 5)
    (tmp_path.parent / "outside.bin").write_bytes(b"\0" * 64)
    doc, _ = _triangle_doc(uri=uri)
    path = tmp_path / "ext.gltf"
    path.write_text(json.dumps(doc))
    _refused(tmp_path, path, "buffers[0].uri", message)


# -- accessors ------------------------------------------------------------------------------------


def _mutated(mutate):
    doc, blob = _triangle_doc()
    mutate(doc)
    return doc, blob


@pytest.mark.parametrize(
    "mutate, fragments",
    [
        (lambda d: d["accessors"][0].update(count=-1), ["accessors[0].count: -1 is negative"]),
        (lambda d: d["accessors"][0].update(count=0), ["accessors[0].count: 0 is below 1"]),
        (lambda d: d["accessors"][0].update(count=4), ["accessors[0]", "need 48 bytes"]),
        (lambda d: d["accessors"][0].update(byteOffset=2), ["accessors[0].byteOffset", "multiple"]),
        (lambda d: d["accessors"][0].update(type="VEC2"), ["attributes.POSITION", "VEC3"]),
        (lambda d: d["accessors"][0].update(componentType=5123), ["POSITION must be VEC3"]),
        (lambda d: d["accessors"][1].update(type="VEC3", count=1), ["primitives[0].indices"]),
        (lambda d: d["accessors"][1].update(count=2), ["indices", "not a multiple of 3"]),
        (lambda d: d["bufferViews"][0].update(byteLength=10**6), ["bufferViews[0]", "runs past"]),
        (lambda d: d["bufferViews"][0].update(byteStride=8), ["byteStride 8", "less than"]),
        (lambda d: d["buffers"][0].update(byteLength=-5), ["buffers[0].byteLength: -5"]),
        (lambda d: d.update(extensionsRequired=["KHR_draco_mesh_compression"]), ["draco"]),
        (lambda d: d.update(asset={"version": "1.0"}), ["asset.version"]),
    ],
)
def test_accessors_and_views_are_checked_as_the_specification_asks(tmp_path, mutate, fragments):
    path = _write(tmp_path, "acc.glb", *_mutated(mutate))
    line = _refused(tmp_path, path, *fragments[:1])
    with pytest.raises(ValueError) as info:
        cgaprt.load_mesh(path)
    assert str(info.value) in line
    for fragment in fragments:
        assert fragment in str(info.value)


def test_face_indices_past_the_vertex_count_are_refused(tmp_path):
    path = _write(tmp_path, "idx.glb", *_triangle_doc(indices=(0, 1, 7)))
    _refused(tmp_path, path, "meshes[0].primitives[0].indices", "index 7", "3 vertices")


def test_non_finite_positions_and_matrices_are_refused(tmp_path):
    path = _write(tmp_path, "nan.glb", *_triangle_doc([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0]]))
    _refused(tmp_path, path, "attributes.POSITION", "vertex 1", "not finite")
    doc, blob = _triangle_doc(nodes=[{"mesh": 0, "scale": [1e300, 1, 1], "children": [1]}, {}])
    doc["nodes"][1] = {"mesh": 0, "scale": [1e300, 1, 1]}
    path = _write(tmp_path, "overflow.glb", doc, blob)
    _refused(tmp_path, path, "nodes[1]", "overflows")  # one line: no RuntimeWarning before it


# -- JSON and container ---------------------------------------------------------------------------


def test_json_chunk_that_is_not_utf8_names_the_file(tmp_path):
    doc, blob = _triangle_doc()
    raw = json.dumps(doc).replace('"tri"', '"tri\\u00e9"').encode().replace(b"\\u00e9", b"\xe9")
    path = tmp_path / "latin.glb"
    path.write_bytes(_glb(doc, blob, json_bytes=raw))
    line = _refused(tmp_path, path, "GLB JSON chunk: not UTF-8")
    assert "charset_normalizer" not in line


def test_deep_json_is_refused_without_recursion_error(tmp_path):
    doc, blob = _triangle_doc()
    raw = json.dumps(doc)[:-1] + ', "extras": ' + "[" * 100_000 + "]" * 100_000 + "}"
    path = tmp_path / "deep.glb"
    path.write_bytes(_glb(doc, blob, json_bytes=raw.encode()))
    line = _refused(tmp_path, path, "nested 100001 deep")
    assert "Recursion" not in line


def test_node_cycles_are_named(tmp_path):
    doc, blob = _triangle_doc(nodes=[{"mesh": 0}, {"children": [2]}, {"children": [1]}])
    path = _write(tmp_path, "cycle.glb", doc, blob)
    line = _refused(tmp_path, path, "nodes[", "cycle")
    assert "Iteration limit" not in line
    doc["nodes"] = [{"mesh": 0, "children": [0]}]
    _refused(tmp_path, _write(tmp_path, "self.glb", doc, blob), "nodes[0].children[0]", "cycle")


def test_truncated_and_garbage_glb_say_what_is_wrong(tmp_path):
    data = _glb(*_triangle_doc())
    (tmp_path / "cut.glb").write_bytes(data[:-7])
    _refused(tmp_path, tmp_path / "cut.glb", "GLB header: length")
    (tmp_path / "junk.glb").write_bytes(b"\x00" * 64)
    _refused(tmp_path, tmp_path / "junk.glb", "does not start with 'glTF'")
    bad = bytearray(data)
    struct.pack_into("<I", bad, 12, 10**6)  # the JSON chunk's length
    (tmp_path / "chunk.glb").write_bytes(bytes(bad))
    _refused(tmp_path, tmp_path / "chunk.glb", "GLB chunk 0", "past the end")


# -- legal features read correctly ----------------------------------------------------------------


def test_cgaprt_exported_gltf_with_its_bin_bakes(tmp_path):
    import trimesh

    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "ball.obj")
    r = cli_process(
        "bake", tmp_path / "ball.obj", "--samples", "8", "--no-progress", "-o", tmp_path / "b.npz"
    )
    assert r.returncode == 0, r.stderr
    r = cli_process(
        "export", tmp_path / "ball.obj", "--transfer", tmp_path / "b.npz", "-o", tmp_path / "x.gltf"
    )
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "x.bin").is_file()
    out = tmp_path / "x.npz"
    r = _cgaprt("bake", tmp_path / "x.gltf", "--samples", "8", "--no-progress", "-o", out)
    assert r.returncode == 0, r.stderr
    assert out.is_file()
    ball = cgaprt.load_mesh(tmp_path / "ball.obj")
    back = cgaprt.load_mesh(tmp_path / "x.gltf")  # y-up: turned back into the bake's z-up frame
    np.testing.assert_allclose(back.vertices, ball.vertices, atol=1e-6)
    np.testing.assert_array_equal(back.faces, ball.faces)


@pytest.mark.parametrize("with_view", [True, False])
def test_sparse_accessor_moves_the_vertex_where_the_file_puts_it(tmp_path, with_view):
    doc, blob = _triangle_doc([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], (0, 1, 2, 1, 3, 2))
    sparse_idx = np.array([3], np.uint32).tobytes()
    sparse_val = np.array([[1.0, 1.0, 0.25]], np.float32).tobytes()
    start = len(blob)
    blob += sparse_idx + sparse_val
    doc["buffers"][0]["byteLength"] = len(blob)
    doc["bufferViews"] += [
        {"buffer": 0, "byteOffset": start, "byteLength": 4},
        {"buffer": 0, "byteOffset": start + 4, "byteLength": 12},
    ]
    doc["accessors"][0]["sparse"] = {
        "count": 1,
        "indices": {"bufferView": 2, "componentType": 5125},
        "values": {"bufferView": 3},
    }
    if not with_view:  # zeros, then the sparse values
        del doc["accessors"][0]["bufferView"]
    m = cgaprt.load_mesh(_write(tmp_path, "sparse.glb", doc, blob), up="z")
    np.testing.assert_array_equal(m.vertices[3], [1.0, 1.0, 0.25])
    expected_first = [1, 0, 0] if with_view else [0, 0, 0]
    np.testing.assert_array_equal(m.vertices[1], expected_first)
    # an index past the accessor's count is refused
    doc["accessors"][0]["sparse"]["count"] = 1
    bad = bytearray(blob)
    struct.pack_into("<I", bad, start, 9)
    path = _write(tmp_path, "sparse_bad.glb", doc, bytes(bad))
    _refused(tmp_path, path, "accessors[0].sparse.indices", "index 9")


def test_zero_scale_instance_is_dropped_with_one_warning_line(tmp_path):
    nodes = [{"mesh": 0, "name": "kept"}, {"mesh": 0, "name": "flat", "scale": [0, 0, 0]}]
    doc, blob = _triangle_doc(nodes=nodes)
    doc["scenes"] = [{"nodes": [0, 1]}]
    path = _write(tmp_path, "zero.glb", doc, blob)
    out = tmp_path / "z.npz"
    r = _cgaprt("bake", path, "--samples", "8", "--no-progress", "-o", out)
    assert r.returncode == 0, r.stderr
    assert out.is_file()
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "nodes[1] ('flat')" in lines[0] and "zero.glb" in lines[0], lines
    assert "Singular" not in r.stderr
    m = cgaprt.load_mesh(path)
    assert m.vertex_count == 3 and [p.name for p in m.parts] == ["kept"]


# -- export never writes NaN ----------------------------------------------------------------------


def test_export_refuses_a_transfer_whose_parts_matrix_holds_nan(tmp_path):
    import trimesh

    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "ball.obj")
    r = cli_process(
        "bake", tmp_path / "ball.obj", "--samples", "8", "--no-progress", "-o", tmp_path / "b.npz"
    )
    assert r.returncode == 0, r.stderr
    t = cgaprt.load_transfer(tmp_path / "b.npz")
    mesh = cgaprt.load_mesh(tmp_path / "ball.obj")
    matrix = [1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    matrix[5] = float("nan")
    part = {
        "name": "ball",
        "vertex_start": 0,
        "vertex_count": mesh.vertex_count,
        "face_start": 0,
        "face_count": len(mesh.faces),
        "matrix": matrix,
    }
    t.info["parts"] = [part]
    cgaprt.save_transfer(tmp_path / "nan.npz", t)
    for suffix in (".glb", ".gltf"):
        out = tmp_path / f"x{suffix}"
        r = _cgaprt("export", tmp_path / "ball.obj", "--transfer", tmp_path / "nan.npz", "-o", out)
        assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and "parts[0].matrix[5]" in lines[0] and "ball.obj" in lines[0]
        assert not out.exists() and not (tmp_path / "x.bin").exists()
    # other metadata: a NaN albedo is refused by name, not written as NaN into the JSON
    t.info["parts"] = []
    t.info["albedo"] = float("inf")
    with pytest.raises(ValueError, match=r"albedo is inf"):
        cgaprt.export_gltf(tmp_path / "y.glb", mesh, t)
    assert not (tmp_path / "y.glb").exists()
