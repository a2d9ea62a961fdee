"""Hostile --scheduler addresses (issue S): checked before Dask sees them (scheme tcp or tls, a
host, a port from 1 to 65535; local:N bounded by this machine's cores), refused at once in one line
naming --scheduler, instead of Dask internals or a wait for the connect timeout."""

import time

import cgaprt
import pytest
from cgaprt.prt.cluster import WORKERS_PER_CORE, check_scheduler, max_local_workers
from conftest import cli_process

BAD = [
    ("tcp://127.0.0.1:abc", "port 'abc' must be a number from 1 to 65535"),
    ("ucx://127.0.0.1:8786", "scheme 'ucx' is not supported"),
    ("inproc://127.0.0.1/1/2", "scheme 'inproc' is not supported"),
    ("ws://127.0.0.1:8786", "scheme 'ws' is not supported"),
    ("tcp://127.0.0.1:" + "9" * 300, "must be a number from 1 to 65535"),
    ("tcp://127.0.0.1:0", "port '0' must be a number from 1 to 65535"),
    ("tcp://127.0.0.1:-1", "port '-1' must be a number from 1 to 65535"),
    ("tcp://127.0.0.1:99999", "port '99999' must be a number from 1 to 65535"),
    ("tcp://127.0.0.1", "the port is required"),
    ("tcp://:8786", "the port is required"),
    ("tcp://exa mple:8786", "is not a host name or IP address"),
    ("tcp://[::zz]:8786", "is not an IPv6 address"),
    ("local:100000", "local:N takes N from 1 to"),
    ("local:0", "asks for 0 workers"),
    ("local:" + "9" * 5000, "local:N takes N from 1 to"),
    ("127.0.0.1:8786", "is not 'local', 'local:N' or an address"),
]


@pytest.mark.parametrize("address, message", BAD)
def test_bad_addresses_are_refused_at_once_naming_the_option(tmp_path, address, message):
    out = tmp_path / "t.npz"
    t0 = time.monotonic()
    r = cli_process("bake", "builtin:sphere", "--scheduler", address, "-o", out, "--no-progress")
    assert time.monotonic() - t0 < 8  # the connect timeout is 10 s
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert lines[0].startswith("cgaprt bake: error: argument --scheduler: ") and message in lines[0]
    assert len(lines[0]) < 400
    assert not out.exists()


def test_bake_many_checks_its_scheduler_too(tmp_path):
    job = tmp_path / "jobs.toml"
    job.write_text('[[asset]]\nmesh = "builtin:sphere"\n')
    r = cli_process("bake-many", job, "-o", tmp_path / "out", "--scheduler", "ucx://h:1")
    assert r.returncode == 2 and "argument --scheduler: " in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "out").exists()


@pytest.mark.parametrize("address, message", BAD[:8])
def test_the_python_api_refuses_them_before_dask(address, message):
    v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    t0 = time.monotonic()
    with pytest.raises(ValueError, match=r"^scheduler: ") as info:
        cgaprt.bake(v, f, samples=16, progress=False, scheduler=address)
    assert message in str(info.value) and time.monotonic() - t0 < 8


def test_the_local_bound_is_the_machine_and_good_addresses_pass():
    limit = max_local_workers()
    assert limit >= WORKERS_PER_CORE
    assert check_scheduler(f"local:{limit}") == f"local:{limit}"
    with pytest.raises(ValueError, match=f"from 1 to {limit}"):
        check_scheduler(f"local:{limit + 1}")
    for good in [
        "local",
        "local:1",
        "tcp://127.0.0.1:8786",
        "tls://sched.example.org:1",
        "tcp://[::1]:65535",
        "TCP://host-1.lan:8786",
    ]:
        assert check_scheduler(good) == good
