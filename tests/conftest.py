import os
import sys
from pathlib import Path

# Test helpers (tests/sh_reference.py, ...) import as plain modules.
sys.path.insert(0, str(Path(__file__).parent))

REPO = Path(__file__).resolve().parent.parent
# Optional real data (tests using it skip when absent): $CGAPRT_DATA, else shared/data beside the clone.
SHARED_DATA = Path(os.environ.get("CGAPRT_DATA") or REPO.parent / "shared" / "data")


def cli_process(*args):
    """`cgaprt ARGS` in a fresh Python process (exit status, stdout and stderr as the user sees them)."""
    import subprocess

    return subprocess.run([sys.executable, "-m", "cgaprt.cli", *map(str, args)], capture_output=True, text=True)
