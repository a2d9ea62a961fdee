"""Hostile or careless CLI input (issue J): one line on stderr naming the option, a non-zero exit,
no traceback and no output file."""
import pytest

from conftest import cli_process


@pytest.mark.parametrize("args, message", [
    (["bake", "builtin:sphere", "--samples", str(2**64)], "--samples must be between 1 and 1048576, got 18446744073709551616"),
    (["bake", "builtin:sphere", "--bounces", "100000"], "--bounces must be between 1 and 64"),
])
def test_out_of_range_counts_are_refused_by_name(tmp_path, args, message):
    out = tmp_path / "t.npz"
    r = cli_process(*args, "-o", out)
    assert r.returncode == 2
    assert message in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not out.exists()
