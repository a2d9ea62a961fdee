"""Hostile or careless CLI input (issue J): one line on stderr naming the option, a non-zero exit,
no traceback and no output file."""

import pytest
from conftest import cli_process


@pytest.mark.parametrize(
    "args, message",
    [
        (
            ["bake", "builtin:sphere", "--samples", str(2**64)],
            "--samples must be between 1 and 1048576, got 18446744073709551616",
        ),
        (["bake", "builtin:sphere", "--bounces", "100000"], "--bounces must be between 1 and 1024"),
    ],
)
def test_out_of_range_counts_are_refused_by_name(tmp_path, args, message):
    out = tmp_path / "t.npz"
    r = cli_process(*args, "-o", out)
    assert r.returncode == 2
    assert message in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not out.exists()


def test_bands_beyond_this_build_are_refused_by_argparse(tmp_path):
    import cgaprt

    out = tmp_path / "p.json"
    r = cli_process("project", "builtin:paper", "--bands", str(cgaprt.MAX_BANDS + 1), "-o", out)
    assert r.returncode == 2 and f"--bands must be between 1 and {cgaprt.MAX_BANDS}" in r.stderr
    assert "CGAPRT_BANDS" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_transfer_files_get_the_usual_file_mode(tmp_path):
    import os

    out = tmp_path / "t.npz"
    r = cli_process("bake", "builtin:sphere", "--samples", "16", "--no-progress", "-o", out)
    assert r.returncode == 0, r.stderr
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # was 0600 from a second atomic-write copy
