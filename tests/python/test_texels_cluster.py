"""The texel bake on a Dask cluster (cgaprt.prt.texels_cluster): bit-identical to the local texel
bake for shadowed and interreflected modes and two chunk sizes (ranges that cut through charts and
through the texels moved out of the box), from Python and from the command line; bad schedulers
and --chunk-size without --scheduler are one-line errors; bounce_rows gives the same bits when it
works in blocks. One LocalCluster of 2 worker processes
(1 task slot each) serves the whole module."""

import numpy as np
import pytest
from cgaprt.apps import assets
from cgaprt.prt import texels
from conftest import cli_process
from dask_cluster import two_worker_client

distributed = pytest.importorskip("distributed")

KW = dict(atlas_size=64, samples=64, bands=3, seed=3, albedo=0.8)


def box_and_sphere_on_ground():
    """A closed box standing on the ground (texels inside it and moved out of it) and a sphere
    above it (shadows, interreflection), 620 triangles."""
    v, f = assets._merge(
        [
            assets.plane(half=2.2, n=5),
            assets.uv_sphere((-0.95, 0.55, 0.55), 0.55, 24, 13),
            assets.box((0.85, 0.75, 0.4), (0.8, 0.8, 0.8), angle_z_deg=25.0, n=2),
        ]
    )
    return v, f, assets.vertex_normals(v, f)


V, F, N = box_and_sphere_on_ground()


@pytest.fixture(scope="module")
def client():
    with two_worker_client() as c:
        yield c


@pytest.fixture(scope="module")
def local_bakes():
    return {
        mode: texels.bake_texels(V, F, N, mode=mode, bounces=1, **KW)
        for mode in ("shadowed", "interreflected")
    }


@pytest.mark.parametrize("mode", ["shadowed", "interreflected"])
@pytest.mark.parametrize("chunk_size", [97, 1000])
def test_cluster_texel_bake_is_bit_identical_to_the_local_one(
    client, local_bakes, mode, chunk_size
):
    local = local_bakes[mode]
    remote = texels.bake_texels(
        V, F, N, mode=mode, bounces=1, scheduler=client, chunk_size=chunk_size, **KW
    )
    assert local.info["texels_moved"] > 0 and local.info["texels_inside"] > 0
    assert remote.coeffs.dtype == local.coeffs.dtype == np.float32
    assert np.array_equal(remote.coeffs, local.coeffs)
    assert np.array_equal(remote.coverage, local.coverage)
    for key in ("rays", "texels_baked", "texels_moved", "texels_inside", "texels_gutter"):
        assert remote.info[key] == local.info[key], key
    c = remote.info["cluster"]
    covered = local.info["texels_baked"] + local.info["texels_inside"]
    ranges = -(-covered // chunk_size)
    assert c["workers"] == 2 and c["chunk_size"] == chunk_size
    assert c["tasks"] == ranges * (2 if mode == "interreflected" else 1)
    assert "cluster" not in local.info


def test_rgb_texel_bake_on_the_cluster_is_bit_identical(client):
    """A colour albedo (red ground, the rest white): the bounces scatter all three channels'
    texture at once."""
    rgb = np.ones((len(V), 3))
    rgb[np.abs(V[:, 2]) < 1e-9] = (0.8, 0.2, 0.1)
    kw = dict(KW, albedo=rgb, mode="interreflected", bounces=2)
    local = texels.bake_texels(V, F, N, **kw)
    remote = texels.bake_texels(V, F, N, scheduler=client, chunk_size=500, **kw)
    assert local.channels == 3 and np.array_equal(remote.coeffs, local.coeffs)


def test_cli_on_the_cluster_matches_local(client, tmp_path):
    args = ["bake-texels", "builtin:sphere", "--atlas-size", "64", "--samples", "32"]
    args += ["--mode", "interreflected", "--float32"]
    r = cli_process(*args, "-o", tmp_path / "local.npz")
    assert r.returncode == 0, r.stderr
    address = client.scheduler.address
    r = cli_process(
        *args, "-o", tmp_path / "cluster.npz", "--scheduler", address, "--chunk-size", "150"
    )
    assert r.returncode == 0, r.stderr
    assert f"on 2 workers of {address}" in r.stdout
    a, b = texels.load_texels(tmp_path / "local.npz"), texels.load_texels(tmp_path / "cluster.npz")
    assert np.array_equal(a.coeffs, b.coeffs) and np.array_equal(a.coverage, b.coverage)


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--scheduler", "127.0.0.1:8786"], "argument --scheduler: '127.0.0.1:8786' is not"),
        (["--scheduler", "local:0"], "argument --scheduler: 'local:0' asks for 0 workers"),
        (["--scheduler", "udp://h:1"], "argument --scheduler: 'udp://h:1': scheme 'udp'"),
        (["--chunk-size", "100"], "--chunk-size is for a bake on a cluster; give --scheduler too"),
    ],
)
def test_cli_refuses_a_bad_scheduler_in_one_line(tmp_path, extra, message):
    r = cli_process("bake-texels", "builtin:sphere", "-o", tmp_path / "t.npz", *extra)
    assert r.returncode != 0 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cgaprt bake-texels: error:"), r.stderr
    assert message in lines[0], lines[0]
    assert list(tmp_path.iterdir()) == []


def test_python_refuses_a_bad_scheduler_or_chunk_size_before_baking():
    for kwargs, message in [
        (dict(scheduler="127.0.0.1:8786"), "scheduler: '127.0.0.1:8786' is not 'local'"),
        (dict(scheduler=42), "scheduler: expected None, 'local'"),
        (dict(scheduler="local:1", chunk_size=0), "chunk_size: must be a positive integer"),
        (dict(chunk_size=100), "chunk_size: only for a bake on a cluster"),
    ]:
        with pytest.raises(ValueError, match=message):
            texels.bake_texels(V, F, N, **KW, **kwargs)


def test_bounce_rows_in_blocks_give_the_same_bits(monkeypatch):
    rng = np.random.default_rng(5)
    texture = rng.random((16, 16, 9)).astype(np.float32)
    rows = np.sort(rng.integers(0, 600, 2000))  # about 3 hits a texel, some none
    hits = (rows, rng.random(len(rows)), rng.random((len(rows), 2)))
    whole = texels.bounce_rows(texture, hits, 700)
    reference = np.zeros((700, 9))
    np.add.at(reference, rows, texels.sample_bilinear(texture, hits[2]) * hits[1][:, None])
    assert np.allclose(whole, reference, rtol=1e-12, atol=0)
    monkeypatch.setattr(texels, "_PROJECT_VALUES", 9 * 7)  # blocks of about 7 hits
    assert np.array_equal(texels.bounce_rows(texture, hits, 700), whole)
