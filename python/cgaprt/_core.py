"""The native extension, the build for the best instruction-set level this CPU runs.

cgaprt's C++ is compiled once per level (python/CMakeLists.txt): baseline x86-64 (SSE2), avx2
(x86-64-v3: AVX2, FMA, BMI2) and avx512 (x86-64-v4), with -ffp-contract=off but for rotation at
the FMA levels: every output but rotation is bit-identical across levels, and rotation within a
tested bound (the rule: docs/portability.md); a CGAPRT_NATIVE=ON build has one level, `native`.
This module is replaced in sys.modules by the chosen extension, so `from . import _core` gives it.
The environment variable CGAPRT_ISA (baseline, avx2, avx512), read once here, forces a level.
"""

import importlib
import os
import sys
from importlib.util import find_spec

from . import _cpu

LEVELS = ("avx512", "avx2", "baseline")  # best first


def _built() -> list:
    return [
        level
        for level in ("native",) + LEVELS
        if find_spec(f"{__package__}._core_{level}") is not None
    ]


def _choose() -> str:
    built = _built()
    if built == ["native"]:
        return "native"
    forced = os.environ.get("CGAPRT_ISA", "").strip()
    if forced:
        if forced not in LEVELS:
            raise ImportError(
                f"CGAPRT_ISA={forced!r}: expected one of {', '.join(reversed(LEVELS))}"
            )
        if forced not in built:
            raise ImportError(
                f"CGAPRT_ISA={forced}: this cgaprt was built without that level "
                f"(built: {', '.join(built)})"
            )
        if not _cpu.runs(forced):
            raise ImportError(f"CGAPRT_ISA={forced}: this CPU does not run {forced} code")
        return forced
    for level in LEVELS:
        if level in built and _cpu.runs(level):
            return level
    raise ImportError(f"no cgaprt extension for this CPU (built: {', '.join(built) or 'none'})")


_module = importlib.import_module(f"{__package__}._core_{_choose()}")
sys.modules[__name__] = _module
