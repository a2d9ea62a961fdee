"""Running the pinned JavaScript tools of web/ (three.js, the Khronos glTF-Validator) from tests.
Tests that need them skip with the reason when node or `npm ci` in web/ is missing (CI installs
both)."""

from __future__ import annotations

import json
import shutil
import subprocess

import pytest
from conftest import REPO

WEB = REPO / "web"


def available() -> str | None:
    """None when the tools can run, else why not."""
    if shutil.which("node") is None:
        return "node is not installed"
    for pkg in ("three", "gltf-validator"):
        if not (WEB / "node_modules" / pkg).is_dir():
            return f"web/node_modules/{pkg} missing (run `npm ci` in web/)"
    return None


requires_node = pytest.mark.skipif(available() is not None, reason=str(available()))


def validate(*files) -> list[dict]:
    """glTF-Validator reports, one per file (errors, warnings, infos, hints, messages)."""
    r = subprocess.run(
        ["node", str(WEB / "tools" / "validate_gltf.mjs"), *map(str, files)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    if r.returncode not in (0, 1) or not r.stdout.strip():
        raise RuntimeError(f"validate_gltf.mjs failed ({r.returncode}): {r.stderr.strip()}")
    return [json.loads(line) for line in r.stdout.splitlines() if line.strip()]


def three(job: dict) -> dict:
    """Runs web/tools/three_check.mjs on `job` (see that file) and returns its answer."""
    r = subprocess.run(
        ["node", str(WEB / "tools" / "three_check.mjs")],
        input=json.dumps(job),
        capture_output=True,
        text=True,
        timeout=120,
    )
    if r.returncode != 0:
        raise RuntimeError(f"three_check.mjs failed ({r.returncode}): {r.stderr.strip()}")
    return json.loads(r.stdout)
