"""Colour bleeding: an RGB albedo makes interreflected transfer three-channel (cgaprt.prt.colour).
A white box beside a red wall at 1 bounce: the box's side facing the wall turns red, and the bake
matches the independent path tracer (tests/support/path_tracer.py) channel by channel."""

import cgaprt
import numpy as np
import pytest
from path_tracer import trace
from test_interreflection import LIGHT_SH, SAMPLES, bound, combine, grid, light, nearest

pytest.importorskip("embreex")

WHITE, RED = (0.8, 0.8, 0.8), (0.8, 0.1, 0.1)
PATHS = 40_000


def box_beside_a_red_wall(n=8):
    """A red wall x = 0 (y in [-1, 1], z in [0, 1.5], facing +x) and a closed white box
    [0.3, 0.8] x [-0.25, 0.25] x [0, 0.5] beside it; (vertices, faces, normals, (V, 3) albedo)."""
    wall = grid([0, -1, 0], [0, 2, 0], [0, 0, 1.5], 24)
    lo, s = np.array([0.3, -0.25, 0.0]), 0.5
    x, y, z = np.eye(3) * s
    box = [  # six faces, each u x v pointing out of the box
        grid(lo, z, y, n),
        grid(lo + x, y, z, n),
        grid(lo, x, z, n),
        grid(lo + y, z, x, n),
        grid(lo, y, x, n),
        grid(lo + z, x, y, n),
    ]
    v, f, nrm = combine(wall, *box)
    albedo = np.tile(np.float32(WHITE), (len(v), 1))
    albedo[: len(wall[0])] = RED
    return v, f, nrm, albedo


def test_the_side_facing_a_red_wall_is_red_and_matches_the_path_tracer():
    v, f, n, albedo = box_beside_a_red_wall()
    idx = nearest(v, [[0.3, 0.0, 0.25], [0.3, 0.125, 0.125], [0.3, -0.125, 0.375]])
    assert np.allclose(n[idx], [-1, 0, 0])  # the side facing the wall
    t = cgaprt.bake(
        v, f, n, mode="interreflected", bounces=1, albedo=albedo, samples=SAMPLES,
        progress=False, return_info=True,
    )  # fmt: skip
    assert t.coeffs.shape == (len(v), 9, 3) and t.info["channels"] == 3
    shaded = cgaprt.shade(t.coeffs[idx], LIGHT_SH)
    r, g, b = shaded.T
    assert np.all(g == b) and np.all(r > 1.1 * g), shaded  # G and B are the same arithmetic
    ref, stderr, back_hits = trace(
        v, f, n, v[idx], n[idx], light, albedo[f[:, 0]], bounces=1, paths=PATHS, seed=3,
        point_albedo=albedo[idx],
    )  # fmt: skip
    assert back_hits == 0
    expected = ref.sum(axis=1)  # (points, channels)
    assert np.all(np.abs(shaded - expected) <= bound(stderr[:, 1])), (shaded, expected)
    far = nearest(v, [[0.8, 0.0, 0.25]])  # the side facing away sees no wall: it stays white
    away = cgaprt.shade(t.coeffs[far], LIGHT_SH)[0]
    assert abs(away[0] - away[1]) < 0.02 * away[1], away


def test_each_channel_is_the_grey_bake_with_that_channels_albedo():
    """One set of rays for three channels: channel c equals a one-channel bake with the per-vertex
    albedo albedo[:, c] (same sample set), to float32 rounding."""
    v, f, n, albedo = box_beside_a_red_wall(n=4)
    kw = dict(mode="interreflected", bounces=2, samples=256, progress=False)
    rgb = cgaprt.bake(v, f, n, albedo=albedo, **kw)
    for c in range(3):
        grey = cgaprt.bake(v, f, n, albedo=np.ascontiguousarray(albedo[:, c]), **kw)
        np.testing.assert_allclose(rgb[:, :, c], grey, rtol=0, atol=1e-6 * np.abs(grey).max())


def test_a_grey_albedo_keeps_one_channel_bit_for_bit():
    v, f, n, _ = box_beside_a_red_wall(n=4)
    kw = dict(mode="interreflected", bounces=1, samples=256, progress=False)
    one = cgaprt.bake(v, f, n, albedo=0.5, **kw)
    assert np.array_equal(cgaprt.bake(v, f, n, albedo=(0.5, 0.5, 0.5), **kw), one)
    per_vertex = np.full((len(v), 3), 0.5, np.float32)
    assert np.array_equal(cgaprt.bake(v, f, n, albedo=per_vertex, **kw), one)


@pytest.mark.parametrize(
    "albedo, message",
    [
        ((0.5, np.nan, 0.5), r"albedo: entry 1 is nan, must be finite and >= 0"),
        ((0.5, 0.5), r"albedo: expected a number or shape \(\d+,\), \(3,\) or"),
    ],
)
def test_bad_rgb_albedo_is_refused(albedo, message):
    v, f, n, _ = box_beside_a_red_wall(n=2)
    with pytest.raises(ValueError, match=message):
        cgaprt.bake(v, f, n, albedo=albedo, samples=16, progress=False)


def test_rgb_transfer_file_round_trip(tmp_path):
    v, f, n, albedo = box_beside_a_red_wall(n=2)
    t = cgaprt.bake(v, f, n, albedo=albedo, samples=64, progress=False, return_info=True)
    path = cgaprt.save_transfer(tmp_path / "t.npz", t)
    back = cgaprt.load_transfer(path, (v, f))
    assert back.channels == 3 and np.array_equal(back.coeffs, t.coeffs)
    assert np.array_equal(back.albedo, albedo) and back.info["layout"].startswith("(V, n^2, 3)")


def write_gltf(path, colours=None, factor=None, component=5126):
    """One triangle; COLOR_0 (float, or normalized UNSIGNED_BYTE with component 5121) and a
    material baseColorFactor when given."""
    import base64
    import json

    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32).tobytes()
    attrs, accessors, data = {"POSITION": 0}, [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
         "min": [0, 0, 0], "max": [1, 1, 0]}
    ], pos  # fmt: skip
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)}]
    if colours is not None:
        c = np.asarray(colours, np.uint8 if component == 5121 else np.float32)
        raw = c.tobytes() + b"\0" * (-len(c.tobytes()) % 4)
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(c.tobytes())})
        acc = {"bufferView": 1, "componentType": component, "count": 3, "type": "VEC3"}
        if component != 5126:
            acc["normalized"] = True
        accessors.append(acc)
        attrs["COLOR_0"] = 1
        data += raw
    prim = {"attributes": attrs}
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"mesh": 0}], "meshes": [{"primitives": [prim]}], "accessors": accessors,
           "bufferViews": views}  # fmt: skip
    if factor is not None:
        prim["material"] = 0
        doc["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": factor}}]
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    doc["buffers"] = [{"byteLength": len(data), "uri": uri}]
    path.write_text(json.dumps(doc))
    return path


def test_gltf_colours_are_colour_0_times_base_colour_factor(tmp_path):
    m = cgaprt.load_mesh(
        write_gltf(
            tmp_path / "c.gltf", [[255, 0, 0], [0, 255, 0], [0, 0, 51]], [1, 0.5, 1, 1], 5121
        )
    )
    np.testing.assert_allclose(m.colours, [[1, 0, 0], [0, 0.5, 0], [0, 0, 0.2]], atol=1e-6)
    grey = cgaprt.load_mesh(write_gltf(tmp_path / "g.gltf", factor=[0.4, 0.4, 0.4, 1]))
    t = cgaprt.bake(grey.vertices, grey.faces, albedo=grey.colours, samples=16, progress=False)
    assert t.shape == (3, 9)  # a grey file keeps one channel
    assert cgaprt.load_mesh(write_gltf(tmp_path / "n.gltf")).colours is None


@pytest.mark.parametrize(
    "kw, message",
    [
        (dict(colours=[[0, 0, 0], [1.5, 0, 0], [0, 0, 0]]), r"attributes\.COLOR_0: colour 1 of"),
        (dict(factor=[1, 2, 1, 1]), r"materials\[0\]\.pbrMetallicRoughness\.baseColorFactor: "),
        (dict(factor=[1, 1, 1]), r"baseColorFactor: expected 4 finite numbers"),
    ],
)
def test_bad_gltf_colours_are_refused_in_one_line(tmp_path, kw, message):
    path = write_gltf(tmp_path / "bad.gltf", **kw)
    with pytest.raises(ValueError, match=message) as err:
        cgaprt.load_mesh(path)
    assert str(path) in str(err.value) and "\n" not in str(err.value)
