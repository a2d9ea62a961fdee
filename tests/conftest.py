import os
import sys
from pathlib import Path

# Test helpers (tests/support/sh_reference.py, ...) import as plain modules.
sys.path.insert(0, str(Path(__file__).parent / "support"))

REPO = Path(__file__).resolve().parent.parent
# Optional real data (tests using it skip with NO_DATA_REASON when absent): $CGAPRT_DATA, else the
# data folder beside the clone.
SHARED_DATA = Path(os.environ.get("CGAPRT_DATA") or REPO.parent / "shared" / "data")

# CGAPRT_NO_SKIP=1: every skip but NO_DATA_REASON fails (tests/support/skip_policy.py).
from skip_policy import (  # noqa: E402,F401
    NO_DATA_REASON,  # noqa: E402,F401
    pytest_make_collect_report,
    pytest_runtest_makereport,
)


def cli_process(*args):
    """`cgaprt ARGS` in a fresh Python process (exit status, stdout and stderr as the user sees
    them)."""
    import subprocess

    return subprocess.run(
        [sys.executable, "-m", "cgaprt.cli", *map(str, args)], capture_output=True, text=True
    )


def pytest_collection_modifyitems(session, config, items):
    """Tests marked vulkan run last. Once Mesa's lavapipe (Vulkan, through wgpu) is loaded into a
    process, llvmpipe can no longer compile shaders for the OpenGL contexts that process creates
    after it (moderngl: "cannot create program"); the renderer's tests create theirs lazily."""
    late = [item for item in items if item.get_closest_marker("vulkan")]
    items[:] = [item for item in items if not item.get_closest_marker("vulkan")] + late
