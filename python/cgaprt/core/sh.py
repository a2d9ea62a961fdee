"""SH evaluation and convention conversion (conventions: cgaprt/core/conventions.py)."""

from __future__ import annotations

import numpy as np

from .. import _core
from .._meta import MAX_BANDS
from . import validate
from .conventions import bands_from_count, cs_phase_signs


def _float_array(a, name: str) -> np.ndarray:
    a = np.asarray(a)
    if a.dtype not in (np.float32, np.float64):
        if not (np.issubdtype(a.dtype, np.number) and not np.iscomplexobj(a)):
            raise ValueError(f"{name} must be a real float array, got dtype {a.dtype}")
        a = a.astype(np.float64)
    return a


def sh_eval(dirs, bands: int, cs_phase: bool = False, threads: int = 0) -> np.ndarray:
    """Real orthonormal SH of `bands` bands at directions `dirs` (..., 3) -> (..., bands^2).

    Index l(l+1)+m; z-up (theta from +z). Directions need not be unit: each row is divided by its
    length first (in the C++ pass that feeds the kernel), so sh_eval(d) == sh_eval(5 * d): the
    result depends on the direction only, never on the length (these are not solid harmonics).
    A zero or non-finite direction is an error naming its row. cs_phase=False (default): no
    Condon-Shortley phase (the paper's CGA construction,
    three.js, sphericart); True: with it (DirectXMath, the paper's Table 2). float32 stays float32.
    The kernel is generated from specs/sh_eval.cga for 1..cgaprt.MAX_BANDS bands. threads: worker
    threads for large inputs (0: all cores; inputs under 65,536 directions use one).
    """
    if (
        isinstance(bands, bool)
        or not isinstance(bands, (int, np.integer))
        or not 1 <= bands <= MAX_BANDS
    ):
        raise ValueError(f"bands must be an integer in 1..{MAX_BANDS}, got {bands!r}")
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 0:
        raise ValueError(f"threads must be a non-negative integer (0: all cores), got {threads!r}")
    d = _float_array(dirs, "dirs")
    if d.ndim < 1 or d.shape[-1] != 3:
        raise ValueError(f"dirs must have shape (..., 3), got {d.shape}")
    flat = np.ascontiguousarray(d.reshape(-1, 3))
    fn = _core.sh_eval_f32 if flat.dtype == np.float32 else _core.sh_eval_f64
    return fn(flat, int(bands), validate.flag("cs_phase", cs_phase), int(threads)).reshape(
        d.shape[:-1] + (bands * bands,)
    )


def convert_convention(coeffs, cs_phase_from: bool, cs_phase_to: bool) -> np.ndarray:
    """Convert coefficients between the two sign conventions: negates every odd-m coefficient when
    they differ. coeffs: (..., n^2) or (..., n^2, 3) (RGB is recognised by a last axis of 3 whose
    second-to-last axis is a square). Returns a new array of the same dtype."""
    c = _float_array(coeffs, "coeffs")
    if c.ndim == 0:
        raise ValueError("coeffs must be an array of SH coefficients, got a scalar")
    rgb = (
        c.ndim >= 2 and c.shape[-1] == 3 and _is_square(c.shape[-2]) and not _is_square(c.shape[-1])
    )
    count = c.shape[-2] if rgb else c.shape[-1]
    signs = cs_phase_signs(bands_from_count(count, "coeffs")).astype(c.dtype)
    if bool(cs_phase_from) == bool(cs_phase_to):
        return c.copy()
    return c * (signs[:, None] if rgb else signs)


def _is_square(n: int) -> bool:
    r = int(np.sqrt(n))
    return r * r == n and n > 0
