"""Irradiance from SH radiance: cosine-lobe convolution (Funk-Hecke) with optional windowing.

Factors, written out (C++ reference: runtime/include/cgaprt/prt/irradiance.hpp):

- radiance L(s) = sum_i L_i Y_i(s): what project_envmap / project_function return;
- irradiance E(n) = integral of L(s) max(0, n.s) ds = sum_lm A_l L_lm Y_lm(n), with
  A_0 = pi, A_1 = 2 pi/3, A_l = 0 for odd l > 1 and, for even l >= 2,
  A_l = 2 pi (-1)^(l/2 - 1) / ((l + 2)(l - 1)) * l! / (2^l ((l/2)!)^2)   (A_2 = pi/4, A_4 = -pi/24).
- No Lambert 1/pi and no albedo are applied: diffuse outgoing radiance is B = albedo / pi * E.
  A constant radiance 1 gives E = pi and B = albedo. (Ramamoorthi-Hanrahan's 0.429043, 0.511664,
  0.743125, 0.886227, 0.247708 are the same A_l folded into a quadratic form; three.js's light
  probes
  store L and apply the A_l when shading.)
- The convolution scales whole bands, so it is the same with or without the Condon-Shortley phase;
  evaluating at normals needs the coefficients' convention (``cs_phase``).

Windows (``window=``, width w defaulting to the number of bands): ``"hanning"``:
(1 + cos(pi l / w)) / 2, ``"lanczos"``: sin(pi l / w) / (pi l / w), both 0 for l >= w.
"""

from __future__ import annotations

import numpy as np

from .. import _core
from . import validate
from .conventions import bands_from_count

WINDOWS = ("hanning", "lanczos")


def cosine_lobe(bands: int) -> np.ndarray:
    """(bands,) float64: A_l for l = 0..bands-1 (module docstring)."""
    bands = validate.integer("bands", bands, 1)
    return np.array([_core._cosine_lobe(l) for l in range(bands)])


def sh_window(bands: int, window: str | None = "hanning", width: float | None = None) -> np.ndarray:
    """(bands,) float64 per-band window factors (1 everywhere for ``window=None``)."""
    bands = validate.integer("bands", bands, 1)
    name = _window_name(window)
    return _core._sh_window(name, bands, _width(width))


def _window_name(window: str | None) -> str:
    if window is None:
        return "none"
    if window not in WINDOWS and window != "hann":
        raise ValueError(f"window must be None or one of {WINDOWS}, got {window!r}")
    return window


def _width(width: float | None) -> float:
    if width is None:
        return 0.0  # the C++ side reads <= 0 as "bands"
    w = float(width)
    if not (w > 0 and np.isfinite(w)):
        raise ValueError(f"window_width must be a positive number, got {width!r}")
    return w


def _as_coeff_matrix(coeffs, what: str = "coeffs") -> tuple[np.ndarray, bool, int]:
    c = np.asarray(coeffs)
    if c.dtype not in (np.float32, np.float64):
        c = c.astype(np.float64)
    if c.ndim not in (1, 2):
        raise ValueError(f"{what} must have shape (n^2,) or (n^2, channels), got {c.shape}")
    bands = bands_from_count(c.shape[0], what)
    scalar = c.ndim == 1
    return np.ascontiguousarray(c.reshape(c.shape[0], -1)), scalar, bands


def irradiance_coeffs(
    coeffs, window: str | None = None, *, window_width: float | None = None
) -> np.ndarray:
    """SH coefficients of the irradiance E from radiance coefficients L: E_lm = A_l w_l L_lm.

    ``coeffs``: (n^2,) or (n^2, C) (e.g. (n^2, 3) RGB), float32 or float64; the result has the same
    shape and dtype. No 1/pi and no albedo (module docstring). ``window``: None, "hanning" or
    "lanczos", of width ``window_width`` (default: the number of bands).
    """
    c, scalar, _ = _as_coeff_matrix(coeffs)
    out = _core._irradiance_coeffs(c, _window_name(window), _width(window_width))
    return out[:, 0] if scalar else out


def irradiance_at(
    normals,
    coeffs,
    window: str | None = None,
    cs_phase: bool = False,
    *,
    window_width: float | None = None,
    threads: int = 0,
) -> np.ndarray:
    """Irradiance E(n) = sum_lm A_l w_l L_lm Y_lm(n) at normals, from RADIANCE coefficients L.

    ``normals``: (..., 3), normalised here (a zero normal is a ValueError); float32 or float64 (the
    result has this dtype). ``coeffs``: (n^2,) or (n^2, C) radiance coefficients in the convention
    ``cs_phase`` (False: no Condon-Shortley phase, cgaprt's default). Returns (...,) or (..., C).
    Multiply by albedo / pi for a Lambertian surface's outgoing radiance.
    """
    nrm = np.asarray(normals)
    if nrm.dtype not in (np.float32, np.float64):
        nrm = nrm.astype(np.float64)
    if nrm.ndim < 1 or nrm.shape[-1] != 3:
        raise ValueError(f"normals must have shape (..., 3), got {nrm.shape}")
    lead = nrm.shape[:-1]
    c, scalar, bands = _as_coeff_matrix(coeffs)
    c = np.ascontiguousarray(c, dtype=nrm.dtype)
    flat = np.ascontiguousarray(nrm.reshape(-1, 3))
    out = _core._irradiance_at(
        flat,
        c,
        bands,
        validate.flag("cs_phase", cs_phase),
        _window_name(window),
        _width(window_width),
        validate.threads(threads),
    )
    return out.reshape(lead) if scalar else out.reshape(lead + (c.shape[1],))
