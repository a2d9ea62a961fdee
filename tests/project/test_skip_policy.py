"""CGAPRT_NO_SKIP=1 turns a skip into a failure, except the missing-data skip
(tests/support/skip_policy.py)."""

import os
import subprocess
import sys
from pathlib import Path

from skip_policy import NO_DATA_REASON

TESTS = Path(__file__).resolve().parents[1] / "support"

CASES = f"""
import pytest

def test_passes():
    pass

@pytest.mark.skip(reason="an optional tool is missing")
def test_skipped_for_a_tool():
    pass

@pytest.mark.skipif(True, reason={NO_DATA_REASON!r})
def test_skipped_for_data():
    pass

def test_skips_inside():
    pytest.skip("skipped at run time")
"""

MODULE_SKIP = """
import pytest
pytest.importorskip("no_such_module_for_cgaprt")

def test_never_runs():
    pass
"""


def _pytest(tmp_path, no_skip):
    env = dict(os.environ, PYTHONPATH=str(TESTS))
    env.pop("CGAPRT_NO_SKIP", None)
    if no_skip:
        env["CGAPRT_NO_SKIP"] = "1"
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-p",
            "skip_policy",
            "-q",
            "-p",
            "no:cacheprovider",
            "--continue-on-collection-errors",
            "--rootdir",
            str(tmp_path),
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
    )


def test_unexpected_skips_fail_only_when_asked(tmp_path):
    (tmp_path / "test_cases.py").write_text(CASES)
    (tmp_path / "test_module_skip.py").write_text(MODULE_SKIP)
    relaxed = _pytest(tmp_path, no_skip=False)
    assert relaxed.returncode == 0, relaxed.stdout
    assert "1 passed, 4 skipped" in relaxed.stdout
    strict = _pytest(tmp_path, no_skip=True)
    assert strict.returncode == 1, strict.stdout
    summary = strict.stdout.split("short test summary")[-1]
    assert "test_skipped_for_a_tool" in summary and "test_skips_inside" in summary, strict.stdout
    assert "ERROR test_module_skip.py" in summary and "test_skipped_for_data" not in summary, (
        strict.stdout
    )
    assert "1 failed, 1 passed, 1 skipped, 2 errors" in summary, (
        strict.stdout
    )  # setup-time skips count as errors
