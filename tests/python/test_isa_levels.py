"""Issue N: one build runs on every x86-64 CPU, dispatches to the best level it runs, and every
level
(and every CPU) gives the same bits, except rotation between levels with and without FMA, which
stays within a bound (the rule: docs/portability.md, isa_digest.FUSED)."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import cgaprt
import numpy as np
import pytest
from cgaprt import _cpu
from isa_digest import FUSED, is_rotation

HERE = Path(__file__).resolve().parents[1] / "support"
DIGEST = [sys.executable, str(HERE / "isa_digest.py")]
# Rotation with and without fused multiply-adds: per set, the largest difference in any coefficient,
# in units of the float type's epsilon times that set's coefficient norm. Measured at most 10.3
# (exact, double, 8 bands, batched); 32 leaves room and is still ~1e-14 in double, 4e-6 in float.
ROTATION_BOUND_EPS = 32
LEVELS = [level for level in ("baseline", "avx2", "avx512") if _cpu.runs(level)]
pytestmark = pytest.mark.skipif(
    cgaprt.ISA_LEVEL == "native", reason="a CGAPRT_NATIVE=ON build has one level"
)


class Run(dict):
    """One run of isa_digest.py: its digests, and the file with its rotation outputs."""

    def __init__(self, digests: dict, arrays: Path):
        super().__init__(digests)
        self.arrays = arrays


def _digests(env_extra: dict, tmp: Path, prefix=()) -> Run:
    env = dict(os.environ, **env_extra)
    arrays = tmp / f"rotations-{len(list(tmp.glob('*.npz')))}.npz"
    r = subprocess.run(
        [*prefix, *DIGEST, str(arrays)], env=env, capture_output=True, text=True, timeout=1500
    )
    assert r.returncode == 0, r.stderr[-3000:]
    return Run(json.loads(r.stdout), arrays)


def _rotation_excess(got: Run, expected: Run, names) -> dict:
    """Rotation outputs farther apart than ROTATION_BOUND_EPS, with their distance in those
    units."""
    a, b = np.load(got.arrays), np.load(expected.arrays)
    out = {}
    for name in names:
        x, y, c = (
            a[name].astype(np.float64),
            b[name].astype(np.float64),
            b[name + "_input"].astype(np.float64),
        )
        axis = (
            -2 if c.ndim == 3 else 0
        )  # the coefficient axis: (sets, n^2, channels), (n^2, channels), (n^2,)
        norm = np.sqrt((c * c).sum(axis=axis, keepdims=True))
        units = float((np.abs(x - y) / (norm * np.finfo(b[name].dtype).eps)).max())
        if units > ROTATION_BOUND_EPS:
            out[name] = units
    return out


def _differing(got: Run, expected: Run) -> dict:
    """The outputs that break the rule: digests that differ where bits must agree, and rotation
    outputs beyond the bound where FMA use differs between the two levels."""
    same_rounding = FUSED[got["level"]] == FUSED[expected["level"]]
    differ = {k for k, v in got.items() if k != "level" and expected[k] != v}
    broken = {k: got[k] for k in differ if not (is_rotation(k) and not same_rounding)}
    broken.update(
        _rotation_excess(
            got, expected, sorted(k for k in differ if is_rotation(k) and not same_rounding)
        )
    )
    return broken


@pytest.fixture(scope="module")
def native_digests(tmp_path_factory):
    return _digests({}, tmp_path_factory.mktemp("isa"))


def test_import_picks_the_best_level_this_cpu_runs():
    assert cgaprt.ISA_LEVEL == (os.environ.get("CGAPRT_ISA") or LEVELS[-1])
    r = subprocess.run(
        [sys.executable, "-m", "cgaprt.cli", "--version"], capture_output=True, text=True
    )
    assert f"instruction set {cgaprt.ISA_LEVEL}" in r.stdout


@pytest.mark.parametrize("level", LEVELS)
def test_every_level_gives_the_same_bits(level, native_digests):
    forced = _digests({"CGAPRT_ISA": level}, native_digests.arrays.parent)
    assert forced["level"] == level
    assert _differing(forced, native_digests) == {}


@pytest.mark.parametrize(
    "value,message", [("sse9", "CGAPRT_ISA='sse9': expected one of baseline, avx2, avx512")]
)
def test_a_bad_level_is_refused_in_one_line(value, message):
    r = subprocess.run(
        [sys.executable, "-c", "import cgaprt"],
        env=dict(os.environ, CGAPRT_ISA=value),
        capture_output=True,
        text=True,
    )
    assert r.returncode != 0 and message in r.stderr


QEMU = shutil.which("qemu-x86_64")


@pytest.mark.skipif(QEMU is None, reason="qemu-user (apt-packages.txt) is not installed")
@pytest.mark.parametrize("cpu,level", [("Nehalem", "baseline"), ("Haswell", "avx2")])
def test_older_cpus_load_their_level_and_match(cpu, level, native_digests):
    """Under qemu-user as an older CPU: the import picks that CPU's level (no SIGILL) and every
    output has this machine's bits, under the rule. OPENBLAS_CORETYPE names the emulated CPU to
    numpy's OpenBLAS: on a Zen 4 host its own detection under qemu-user picked an AVX kernel and
    numpy's import-time check died with SIGILL as a Nehalem (numpy 2.3 and 2.4 alike)."""
    emulated = _digests(
        {"OPENBLAS_CORETYPE": cpu}, native_digests.arrays.parent, prefix=(QEMU, "-cpu", cpu)
    )
    assert emulated["level"] == level
    assert _differing(emulated, native_digests) == {}


@pytest.mark.skipif(len(LEVELS) < 2, reason="this CPU runs one level only")
def test_a_cluster_of_workers_at_different_levels_bakes_the_local_bits():
    """Dask workers forcing different levels (a farm of mixed CPUs) give the local bake's bits."""
    distributed = pytest.importorskip("distributed")
    from cgaprt.apps import assets

    workers = {
        f"w-{level}": {
            "cls": distributed.Nanny,
            "options": {"nthreads": 1, "env": {"CGAPRT_ISA": level}},
        }
        for level in LEVELS
    }
    scheduler = {"cls": distributed.Scheduler, "options": {"dashboard_address": None}}
    v, f = assets._merge([assets.plane(1.5, 21), assets.uv_sphere((0, 0, 0.6), 0.5, 24, 13)])
    kw = dict(bands=3, mode="interreflected", bounces=2, samples=64, seed=3, progress=False)
    local = cgaprt.bake(v, f, **kw)
    with (
        distributed.SpecCluster(scheduler=scheduler, workers=workers) as cluster,
        distributed.Client(cluster) as client,
    ):
        client.wait_for_workers(len(LEVELS))
        levels = client.run(lambda: __import__("cgaprt").ISA_LEVEL)
        assert sorted(levels.values()) == sorted(LEVELS)
        with distributed.get_task_stream(client) as tasks:
            remote = cgaprt.bake(v, f, scheduler=client, chunk_size=100, **kw)
    assert len({t["worker"] for t in tasks.data}) == len(LEVELS), (
        "every level's worker baked chunks"
    )
    assert np.array_equal(local, remote)
