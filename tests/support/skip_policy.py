"""CGAPRT_NO_SKIP=1 (set by CI): a skipped test is a failure, except a skip for the one reason
CI cannot help, NO_DATA_REASON (the optional real data is absent). Loaded by conftest.py; a test
runs it as a plugin (-p skip_policy) on throwaway test files (tests/project/test_skip_policy.py)."""

from __future__ import annotations

import os

import pytest

NO_DATA_REASON = "no real test data (the data folder beside the clone, or $CGAPRT_DATA)"


def _enforced() -> bool:
    return os.environ.get("CGAPRT_NO_SKIP") == "1"


def _reason(longrepr) -> str:
    text = longrepr[2] if isinstance(longrepr, tuple) else str(longrepr)
    return text.removeprefix("Skipped: ")


def _fail_unexpected_skip(report) -> None:
    if report.skipped and not hasattr(report, "wasxfail") and _enforced():
        reason = _reason(report.longrepr)
        if reason != NO_DATA_REASON:
            report.outcome = "failed"
            report.longrepr = f"CGAPRT_NO_SKIP=1 and this was skipped: {reason}"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    _fail_unexpected_skip(outcome.get_result())


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    _fail_unexpected_skip(outcome.get_result())
