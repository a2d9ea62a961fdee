"""The bake on a Dask cluster (cgaprt.prt.cluster): bit-identical to the local bake for every mode,
chunk
size and a worker killed mid-bake; clear errors for a bad scheduler; bake-many with a broken entry.
One LocalCluster of 2 worker processes (1 task slot each) serves the whole module."""

import json
import os
import signal
import time

import cgaprt
import numpy as np
import pytest
import trimesh
from conftest import cli_process
from dask_cluster import two_worker_client

distributed = pytest.importorskip("distributed")
psutil = pytest.importorskip("psutil")


def sphere_on_plane():
    """A unit-radius icosphere resting above a 21 x 21 grid: shadows and interreflection both
    ways."""
    s = trimesh.creation.icosphere(subdivisions=2)
    sv = np.asarray(s.vertices) * 0.5 + [0.0, 0.0, 0.6]
    n = 20
    u, w = np.meshgrid(np.linspace(-1.5, 1.5, n + 1), np.linspace(-1.5, 1.5, n + 1), indexing="ij")
    pv = np.stack([u.ravel(), w.ravel(), np.zeros(u.size)], 1)
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = (
        idx[:-1, :-1].ravel(),
        idx[1:, :-1].ravel(),
        idx[1:, 1:].ravel(),
        idx[:-1, 1:].ravel(),
    )
    pf = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return np.concatenate([pv, sv]), np.concatenate([pf, np.asarray(s.faces) + len(pv)])


V, F = sphere_on_plane()
KW = dict(bands=3, samples=128, seed=7, albedo=0.8, progress=False)


@pytest.fixture(scope="module")
def client():
    with two_worker_client() as c:
        pids = set(c.run(os.getpid).values())
        yield c
        pids |= set(c.run(os.getpid).values())  # workers restarted by the kill test
    deadline = time.monotonic() + 10
    while any(psutil.pid_exists(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(psutil.pid_exists(p) for p in pids), "worker processes left running"


@pytest.mark.parametrize(
    "mode, bounces, chunk_size",
    [
        ("unshadowed", 1, None),
        ("shadowed", 1, None),
        ("shadowed", 1, 37),
        ("interreflected", 2, None),
        ("interreflected", 2, 100),
        ("interreflected", 2, 10_000),
    ],
)
def test_bit_identical_to_local_bake(client, mode, bounces, chunk_size):
    local = cgaprt.bake(V, F, mode=mode, bounces=bounces, return_info=True, **KW)
    remote = cgaprt.bake(
        V,
        F,
        mode=mode,
        bounces=bounces,
        scheduler=client,
        chunk_size=chunk_size,
        return_info=True,
        **KW,
    )
    assert np.array_equal(local.coeffs, remote.coeffs)
    assert np.abs(local.coeffs).max() > 0.1
    for key in ("occlusion_rays", "intersection_rays", "ray_offset", "mesh_hash"):
        assert remote.info[key] == local.info[key], key
    c = remote.info["cluster"]
    assert c["workers"] == 2 and c["task_slots"] == 2
    assert c["tasks"] == -(-len(V) // c["chunk_size"]) * (
        1 + (bounces if mode == "interreflected" else 0)
    )


def test_per_vertex_albedo_and_progress_callback(client):
    albedo = np.linspace(0.2, 0.9, len(V)).astype(np.float32)
    calls = []
    local = cgaprt.bake(V, F, mode="interreflected", bounces=1, **{**KW, "albedo": albedo})
    remote = cgaprt.bake(
        V,
        F,
        mode="interreflected",
        bounces=1,
        scheduler=client,
        chunk_size=64,
        **{**KW, "albedo": albedo, "progress": lambda d, t: calls.append((d, t))},
    )
    assert np.array_equal(local, remote)
    assert calls[-1] == (2 * len(V), 2 * len(V)) and all(
        b[0] > a[0] for a, b in zip(calls, calls[1:])
    )
    with pytest.raises(cgaprt.BakeCancelled):
        cgaprt.bake(
            V,
            F,
            mode="shadowed",
            scheduler=client,
            chunk_size=64,
            **{**KW, "progress": lambda d, t: False},
        )


def test_worker_killed_mid_bake_gives_the_same_transfer(client, tmp_path):
    kw = dict(mode="interreflected", bounces=2, **KW)
    local = cgaprt.bake(V, F, **kw)
    victim = {}

    def kill_one_worker(
        done, total
    ):  # on the client, after the first finished task: others still queued
        if not victim:
            addr, pid = sorted(client.run(os.getpid).items())[0]
            victim.update(addr=addr, pid=pid, done=done)
            os.kill(pid, signal.SIGKILL)

    out = tmp_path / "t.npz"
    cgaprt.bake(
        V, F, scheduler=client, chunk_size=16, output=out, **{**kw, "progress": kill_one_worker}
    )
    assert victim["done"] < len(V) * 3 // 4  # the kill came while most of the work was still to do
    assert (
        not psutil.pid_exists(victim["pid"])
        or psutil.Process(victim["pid"]).status() == psutil.STATUS_ZOMBIE
    )
    assert np.array_equal(cgaprt.load_transfer(out).coeffs, local)
    client.wait_for_workers(
        2, timeout=30
    )  # the nanny restarts the worker for the tests after this one


def test_bad_scheduler_address_is_one_clear_error(tmp_path, monkeypatch):
    import dask

    with dask.config.set({"cgaprt.connect-timeout": "1s"}):
        t0 = time.monotonic()
        with pytest.raises(OSError, match=r"scheduler 'tcp://127\.0\.0\.1:1': cannot connect"):
            cgaprt.bake(
                V,
                F,
                mode="shadowed",
                scheduler="tcp://127.0.0.1:1",
                output=tmp_path / "t.npz",
                **KW,
            )
        assert time.monotonic() - t0 < 5
    for bad, message in [
        ("127.0.0.1:8786", "is not 'local', 'local:N' or an address"),
        ("local:0", "asks for 0 workers"),
        (42, "expected None, 'local'"),
    ]:
        with pytest.raises(ValueError, match=message):
            cgaprt.bake(V, F, scheduler=bad, **KW)
    with pytest.raises(ValueError, match="chunk_size: must be a positive integer"):
        cgaprt.bake(V, F, scheduler="local:1", chunk_size=0, **KW)
    with pytest.raises(ValueError, match="chunk_size: only for a bake on a cluster"):
        cgaprt.bake(V, F, chunk_size=100, **KW)
    assert list(tmp_path.iterdir()) == []

    monkeypatch.setenv("DASK_CGAPRT__CONNECT_TIMEOUT", "1s")
    r = cli_process(
        "bake", "builtin:sphere", "-o", tmp_path / "t.npz", "--scheduler", "tcp://127.0.0.1:1"
    )
    assert r.returncode == 1 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(
        "cgaprt bake: error: scheduler 'tcp://127.0.0.1:1': cannot connect"
    )
    r = cli_process("bake", "builtin:sphere", "-o", tmp_path / "t.npz", "--chunk-size", "100")
    assert (
        r.returncode == 1
        and r.stderr
        == "cgaprt bake: error: --chunk-size is for a bake on a cluster; give --scheduler too\n"
    )
    assert list(tmp_path.iterdir()) == []


def test_ctrl_c_during_a_cluster_bake_leaves_no_file(client, tmp_path):
    import subprocess
    import sys

    out = tmp_path / "t.npz"
    p = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "cgaprt.cli",
            "bake",
            "builtin:sphere",
            "-o",
            str(out),
            "--mode",
            "interreflected",
            "--bounces",
            "3",
            "--samples",
            "8192",
            "--chunk-size",
            "16",
            "--scheduler",
            client.scheduler.address,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    # (SIGINT back to its default in the child: a shell without job control starts background jobs
    # with it ignored, and Python then never turns it into KeyboardInterrupt.)

    def bake_tasks(dask_scheduler):
        return sum(str(k).startswith("cgaprt-direct-") for k in dask_scheduler.tasks)

    deadline = time.monotonic() + 60
    while (
        client.run_on_scheduler(bake_tasks) == 0
        and p.poll() is None
        and time.monotonic() < deadline
    ):
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    assert p.returncode == 130 and stderr == "cgaprt bake: interrupted\n" and stdout == ""
    assert list(tmp_path.iterdir()) == []
    deadline = (
        time.monotonic() + 10
    )  # the scheduler forgets the bake's tasks once its client is gone
    while client.run_on_scheduler(bake_tasks) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert client.run_on_scheduler(bake_tasks) == 0


def _write_mesh(path):
    trimesh.Trimesh(V, F, process=False).export(path)


def test_cli_bake_on_the_cluster_matches_local(client, tmp_path):
    mesh = tmp_path / "scene.ply"
    _write_mesh(mesh)
    address = client.scheduler.address
    args = (
        "bake",
        mesh,
        "--mode",
        "interreflected",
        "--bounces",
        "2",
        "--samples",
        "64",
        "--no-progress",
    )
    r_local = cli_process(*args, "-o", tmp_path / "local.npz")
    r_cluster = cli_process(
        *args, "-o", tmp_path / "cluster.npz", "--scheduler", address, "--chunk-size", "200"
    )
    assert r_local.returncode == 0 and r_cluster.returncode == 0, r_cluster.stderr
    assert f"on 2 workers of {address}" in r_cluster.stdout
    local, cluster = (
        cgaprt.load_transfer(tmp_path / "local.npz"),
        cgaprt.load_transfer(tmp_path / "cluster.npz"),
    )
    assert np.array_equal(local.coeffs, cluster.coeffs)
    assert cluster.info["cluster"]["chunk_size"] == 200 and "cluster" not in local.info


def test_bake_many_reports_a_broken_entry_and_finishes_the_others(client, tmp_path):
    _write_mesh(tmp_path / "scene.ply")
    job = tmp_path / "job.toml"
    job.write_text(
        '[defaults]\nsamples = 64\nmode = "shadowed"\n\n'
        '[[asset]]\nmesh = "scene.ply"\n\n'
        '[[asset]]\nname = "missing"\nmesh = "no_such_mesh.ply"\n\n'
        '[[asset]]\nname = "glow"\nmesh = "scene.ply"\nmode = "interreflected"\nbounces = 2\nseed '
        "= 3\n"
        'up = "y"\nrepair = false\n'
    )
    out = tmp_path / "out"
    r = cli_process(
        "bake-many", job, "-o", out, "--scheduler", client.scheduler.address, "--no-progress"
    )
    assert r.returncode == 1
    assert r.stderr.strip().splitlines() == [r.stderr.strip()]
    assert r.stderr.startswith("cgaprt bake-many: error: 1 of 3 entries failed: missing: mesh file")
    assert sorted(p.name for p in out.iterdir()) == ["glow.npz", "scene.npz", "summary.json"]
    summary = json.loads((out / "summary.json").read_text())
    entries = {e["name"]: e for e in summary["entries"]}
    assert summary["failed"] == 1 and list(entries) == ["scene", "missing", "glow"]
    assert (
        entries["missing"]["status"] == "error"
        and "no_such_mesh.ply" in entries["missing"]["error"]
    )
    for name in ("scene", "glow"):
        assert entries[name]["status"] == "ok" and entries[name]["error"] is None
        assert entries[name]["seconds"] > 0 and entries[name]["occlusion_rays"] > 0
    assert entries["glow"]["intersection_rays"] > 0
    # each transfer is what a local bake of the entry's mesh and fields gives
    glow = cgaprt.load_transfer(out / "glow.npz")
    mesh = cgaprt.load_mesh(tmp_path / "scene.ply", up="y")
    expected = cgaprt.bake(
        mesh.vertices,
        mesh.faces,
        mesh.normals,
        bands=3,
        mode="interreflected",
        samples=64,
        bounces=2,
        seed=3,
        progress=False,
        repair=False,
    )
    assert np.array_equal(glow.coeffs, expected) and glow.info["mesh_up"] == "y"
    assert entries["glow"]["repair"] is False and not glow.info["mesh_checks"]["repaired"]


def test_bake_many_job_file_errors(tmp_path):
    cases = [
        ("[[asset]]\nmesh = 'a.ply'\ncolour = 1\n", "[[asset]] 1 has unknown field(s) ['colour']"),
        ("[defaults]\nmode = 'shadowed'\n", "needs one or more [[asset]] tables"),
        ("[[asset]]\nmesh = 'a.ply'\n[[asset]]\nmesh = 'b/a.ply'\n", "repeated: ['a']"),
        ("[[asset]]\nname = 'x'\n", "[[asset]] 1 needs mesh"),
        ("[[asset]\n", "is not valid TOML"),
    ]
    for text, message in cases:
        job = tmp_path / "job.toml"
        job.write_text(text)
        r = cli_process("bake-many", job, "-o", tmp_path / "out")
        assert r.returncode == 1 and message in r.stderr, (text, r.stderr)
        assert not (tmp_path / "out").exists()
    job.write_text(
        "[[asset]]\nmesh = 'builtin:sphere'\nbands = 0\n[[asset]]\nname = 's'\nmesh = "
        "'builtin:sphere'\n"
        "samples = 16\n[[asset]]\nname = 'q'\nmesh = 'builtin:sphere'\nsamples = 'many'\n"
    )
    r = cli_process("bake-many", job, "-o", tmp_path / "out", "--no-progress")
    assert (
        r.returncode == 1
        and "2 of 3 entries failed: sphere: bands: must be between 1 and" in r.stderr
    )
    assert "q: samples: expected int, got 'many'" in r.stderr
    job.write_text("[[asset]]\nmesh = 'builtin:sphere'\nrepair = 1\n")
    r = cli_process("bake-many", job, "-o", tmp_path / "out2", "--no-progress")
    assert r.returncode == 1 and "sphere: repair: expected bool, got 1" in r.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["s.npz", "summary.json"]
