"""Argument checks shared by every public function: type, range and finiteness, before any
allocation
or C++ call. Each raises ValueError naming the argument, the value given and what is allowed.

Booleans are not integers here (``bands=True`` is refused), integral floats are not integers either
(``bands=2.5`` or ``2.0`` is refused rather than truncated), and a flag must be a real bool (numpy's
included): ``cs_phase="no"`` is refused instead of reading as true.
"""

from __future__ import annotations

import numbers
import os

from .._meta import MAX_BANDS

# More threads than this is a typo, not a machine: each thread reserves its stack up front.
MAX_THREADS = 1024
# Bake sphere samples: past a million the shared sample table (n^2 + 4 floats per sample) alone is
# gigabytes, and the estimate has long converged.
MAX_SAMPLES = 1 << 20
# Bounces after the first reuse its kept hits (about 1 s each for the 100k-vertex dragon): a scan's
# nearly closed pockets need about 256 to reach the white-furnace value (docs/bake.md).
MAX_BOUNCES = 1024


def integer(name: str, value, lo: int, hi: int | None = None, why: str = "") -> int:
    """An int (Python or numpy, not bool) in [lo, hi]."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer, got {value!r} ({type(value).__name__})")
    v = int(value)
    if v < lo or (hi is not None and v > hi):
        allowed = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise ValueError(f"{name} must be {allowed}{why}, got {v}")
    return v


def bands(value, max_bands: int | None = None) -> int:
    """A band count this build has kernels for (1..cgaprt.MAX_BANDS)."""
    return integer(
        "bands",
        value,
        1,
        MAX_BANDS if max_bands is None else max_bands,
        " (this build's kernels; rebuild with CGAPRT_BANDS for more)",
    )


def threads(value) -> int:
    """A worker thread count: 0 means all cores."""
    return integer("threads", value, 0, MAX_THREADS, " (0: all cores)")


def flag(name: str, value) -> bool:
    """A real bool: strings such as "no" would otherwise read as true."""
    if isinstance(value, bool):
        return value
    if type(value).__name__ == "bool_":  # numpy.bool_ without importing numpy here
        return bool(value)
    raise ValueError(f"{name} must be True or False, got {value!r} ({type(value).__name__})")


def number(name: str, value, lo: float | None = None, hi: float | None = None) -> float:
    """A finite real number (not bool) in [lo, hi]."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a number, got {value!r} ({type(value).__name__})")
    v = float(value)
    if v != v or v in (float("inf"), float("-inf")):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        allowed = f">= {lo}" if hi is None else f"<= {hi}" if lo is None else f"in [{lo}, {hi}]"
        raise ValueError(f"{name} must be {allowed}, got {value!r}")
    return v


def memory(name: str, nbytes: int, what: str) -> None:
    """Refuses a request whose result alone would not fit in this machine's memory (before
    allocating)."""
    total = _physical_memory()
    if total and nbytes > total:
        raise ValueError(
            f"{name}: {what} needs {nbytes / 2**30:.1f} GiB, more than this machine's "
            f"{total / 2**30:.1f} GiB of memory"
        )


def _physical_memory() -> int:
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return 0
