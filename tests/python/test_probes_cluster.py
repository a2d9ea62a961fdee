"""The probe bake on a Dask cluster (cgaprt.prt.probes_cluster): bit-identical to the local probe
bake, every array and every metadata field but the timings, for two chunk sizes (ranges that cut
through the offset and the dilated probes), from Python and from the command line; bad schedulers
and --chunk-size without --scheduler are one-line errors; the gather's projection gives the same
bits for a probe whatever the probes beside it. One LocalCluster of 2 worker processes (1 task slot
each) serves the whole module."""

import numpy as np
import pytest
import trimesh
from cgaprt.io.mesh_checks import prepare
from cgaprt.prt.probes import ProbeTracer, bake_probes, load_probes
from conftest import cli_process
from dask_cluster import two_worker_client
from probe_scenes import rooms

distributed = pytest.importorskip("distributed")

# A room with a box on the floor, the grid reaching into the walls: valid, offset and dilated probes
V, F, N = rooms([(0.0, 1.0)], 0, h=0.25, objects=[([0.5, 0.2, 0], [0.8, 0.5, 0.3])])
KW = dict(
    bounds=([-0.25] * 3, [1.25] * 3), resolution=(6, 5, 5), samples=64, surface_samples=64,
    bounces=1, albedo=0.8, max_offset=0.75, depth_resolution=4, depth_rays=2, seed=2,
)  # fmt: skip
ARRAYS = ("transfer", "backface", "state", "offset", "depth")
TIMINGS = ("seconds", "surface_seconds")


@pytest.fixture(scope="module")
def client():
    with two_worker_client() as c:
        yield c


@pytest.fixture(scope="module")
def local():
    return bake_probes(V, F, N, **KW)


def same_grid(a, b) -> None:
    for name in ARRAYS:
        x, y = getattr(a, name), getattr(b, name)
        assert x.dtype == y.dtype and np.array_equal(x, y), name
    assert np.array_equal(a.origin, b.origin) and np.array_equal(a.spacing, b.spacing)
    drop = set(TIMINGS) | {"cluster"}
    assert {k: v for k, v in a.info.items() if k not in drop} == {
        k: v for k, v in b.info.items() if k not in drop
    }


@pytest.mark.parametrize("chunk_size", [7, 64])
def test_cluster_probe_bake_is_bit_identical_to_the_local_one(client, local, chunk_size):
    states = local.info["states"]
    assert states["offset"] > 0 and states["dilated"] > 0 and states["valid"] > 0
    remote = bake_probes(V, F, N, scheduler=client, chunk_size=chunk_size, **KW)
    same_grid(local, remote)
    c = remote.info["cluster"]
    invalid = states["offset"] + states["dilated"] + states["empty"]
    tasks = -(-150 // chunk_size) + -(-invalid // chunk_size)
    assert c["workers"] == 2 and c["chunk_size"] == [chunk_size] * 2 and c["tasks"] == tasks
    assert c["surface"]["workers"] == 2 and "cluster" not in local.info


def test_cli_on_the_cluster_matches_local(client, tmp_path):
    scene = tmp_path / "room.obj"
    trimesh.Trimesh(V, F, process=False).export(scene)
    args = ["bake-probes", str(scene), "--resolution", "4,3,3", "--samples", "32"]
    args += ["--surface-samples", "32", "--depth-resolution", "4", "--no-progress"]
    r = cli_process(*args, "-o", tmp_path / "local.npz")
    assert r.returncode == 0, r.stderr
    address = client.scheduler.address
    r = cli_process(
        *args, "-o", tmp_path / "cluster.npz", "--scheduler", address, "--chunk-size", "5"
    )
    assert r.returncode == 0, r.stderr
    assert f"on 2 workers of {address}" in r.stdout
    same_grid(load_probes(tmp_path / "local.npz"), load_probes(tmp_path / "cluster.npz"))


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
    r = cli_process("bake-probes", "builtin:sphere", "-o", tmp_path / "p.npz", *extra)
    assert r.returncode != 0 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cgaprt bake-probes: error:"), r.stderr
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
            bake_probes(V, F, N, **KW, **kwargs)


def test_a_probe_gathers_the_same_bits_alone_or_with_others():
    rng = np.random.default_rng(4)
    surface = rng.random((len(V), 16)).astype(np.float32)  # 4 bands
    tracer = ProbeTracer(prepare(V, F, N)[1], surface, samples=48, seed=1)
    pos = rng.uniform(0.05, 0.95, (9, 3))
    together = tracer.gather(pos)
    for i in (0, 4, 8):
        alone = tracer.gather(pos[i : i + 1])
        for x, y in zip(together, alone):
            assert np.array_equal(x[i : i + 1], y)
    rows = np.zeros((48, 16), np.float32)
    rows[:, 0] = 1.0  # c_k = the constant: M's first column is sum_k w_k Y(d_k)
    m = tracer._project(rows, 48)[0]
    expected = (tracer.basis.astype(np.float64) * tracer.weights[:, None]).sum(axis=0)
    np.testing.assert_allclose(m[:, 0], expected, rtol=1e-6, atol=1e-7)
    assert np.all(m[:, 1:] == 0)


def test_a_given_surface_transfer_is_not_baked_again_on_the_cluster(client):
    import cgaprt

    surface = cgaprt.bake(V, F, N, mode="interreflected", samples=32, bounces=1, progress=False)
    kw = {k: v for k, v in KW.items() if k not in ("surface_samples", "bounces", "albedo")}
    local = bake_probes(V, F, N, surface_transfer=surface, **kw)
    remote = bake_probes(V, F, N, surface_transfer=surface, scheduler=client, chunk_size=40, **kw)
    same_grid(local, remote)
    assert remote.info["cluster"]["surface"] is None
