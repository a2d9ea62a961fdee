"""Facts about this installation of cgaprt, each in one place: its version, and the band counts and
instruction-set level of the compiled kernels.

Imports only the compiled extension (``_core``, a leaf of the import graph), so that every module
may import this one. The version is written once, in the repository's file VERSION: the build
installs it beside this module (python/CMakeLists.txt) and pyproject.toml gives it to the
distribution's metadata; it is read from the installed file, else from the metadata, else (a source
tree on sys.path that was never installed) it is "0+unknown".
"""

from __future__ import annotations

from importlib import metadata as _metadata
from pathlib import Path

from . import _core


def _read_version() -> str:
    installed = Path(__file__).with_name("VERSION")
    if installed.is_file():
        return installed.read_text(encoding="utf-8").strip()
    try:
        return _metadata.version("cgaprt")
    except _metadata.PackageNotFoundError:
        return "0+unknown"


__version__ = _read_version()

MAX_BANDS = (
    _core.max_bands
)  # band counts of the compiled kernels: 1..MAX_BANDS (CGAPRT_BANDS at build time)
ISA_LEVEL = _core.ISA_LEVEL  # the instruction-set level of the loaded extension (cgaprt/_core.py)

__all__ = ["__version__", "MAX_BANDS", "ISA_LEVEL"]
