"""PRT shading: per-vertex exit radiance from transfer vectors and light coefficients.

The formula (the GLSL vertex-shader snippet computes exactly this)::

    rgb_v = sum_{i=0}^{n^2-1} T_v[i] * L[i]        (L[i] is an RGB triple, i = l(l+1)+m)

and for an RGB transfer (V, n^2, 3) (a coloured albedo, cgaprt.prt.colour) channel by channel,
rgb_v[c] = sum_i T_v[i, c] * L[i, c].

T (from cgaprt.bake) already contains the albedo and the Lambert 1/pi, so nothing else is
multiplied in: a uniform unit radiance (L_0 = sqrt(4 pi) per channel) gives rgb = albedo for an
unoccluded vertex. No tone mapping, no gamma: the result is linear radiance.
"""

from __future__ import annotations

import numpy as np

from .. import _core
from ..core import validate
from ..core.conventions import bands_from_count, cs_phase_signs, num_coeffs
from ..io.transfer import Transfer

__all__ = ["shade"]


def shade(
    transfer, light_coeffs, *, cs_phase: bool | None = None, albedo=None, threads: int = 0
) -> np.ndarray:
    """rgb (V, 3) = sum_i T[v, i] * L[i, :], batched in C++ (float32 transfer -> float32 result,
    float64 -> float64).

    transfer: a cgaprt.Transfer or a (V, n^2) or RGB (V, n^2, 3) array. light_coeffs: (m^2, 3)
    RGB or (m^2,) grey SH coefficients of the incident radiance. When m != n the sum runs over
    the common bands: the transfer is band-limited, so the light's higher bands contribute
    nothing (orthonormality), and missing light bands count as zero.
    cs_phase: SH convention of light_coeffs. None: the transfer's. The transfer's convention is
    ``transfer.info["cs_phase"]`` for a Transfer and False (the library default) for a plain array;
    when they differ the light is converted (odd-m coefficients negated).
    albedo: optional extra factor, a number, (3,), (V,) or (V, 3), multiplied into the result: for
    colour when the transfer was baked with albedo=1. (The bake's albedo is already inside T.)
    """
    t_cs = transfer.cs_phase if isinstance(transfer, Transfer) else False
    T = transfer.coeffs if isinstance(transfer, Transfer) else np.asarray(transfer)
    if not (T.ndim == 2 or (T.ndim == 3 and T.shape[2] == 3)):
        raise ValueError(f"transfer: expected shape (V, n^2) or (V, n^2, 3), got {T.shape}")
    bands = bands_from_count(T.shape[1], "transfer")
    if T.dtype != np.float32:
        T = np.ascontiguousarray(T, dtype=np.float64)
    else:
        T = np.ascontiguousarray(T)
    L = np.asarray(light_coeffs, dtype=np.float64)
    if L.ndim == 1:
        L = np.repeat(L[:, None], 3, axis=1)
    if L.ndim != 2 or L.shape[1] != 3:
        raise ValueError(
            f"light_coeffs: expected shape (n^2, 3) or (n^2,), got {np.shape(light_coeffs)}"
        )
    if not np.all(np.isfinite(L)):
        raise ValueError("light_coeffs: not finite (NaN or infinite values)")
    # NaN in, NaN out would hide a broken transfer file until someone looks at the picture.
    if not np.isfinite(T).all():
        bad = int(np.count_nonzero(~np.isfinite(T.reshape(len(T), -1)).all(axis=1)))
        raise ValueError(f"transfer: {bad} of {T.shape[0]} vertices have non-finite coefficients")
    light_bands = bands_from_count(L.shape[0], "light_coeffs")
    Lx = np.zeros((num_coeffs(bands), 3))
    k = num_coeffs(min(bands, light_bands))
    Lx[:k] = L[:k]
    if cs_phase is not None and validate.flag("cs_phase", cs_phase) != t_cs:
        Lx *= cs_phase_signs(bands)[:, None]
    if T.ndim == 2:
        rgb = _core.prt_shade(T, Lx, validate.threads(threads))
    else:  # channel c of an RGB transfer shades with channel c of the light only
        rgb = np.stack(
            [
                _core.prt_shade(np.ascontiguousarray(T[:, :, c]), Lx, validate.threads(threads))[
                    :, c
                ]
                for c in range(3)
            ],
            axis=1,
        )
    if albedo is not None:
        a = np.asarray(albedo, dtype=rgb.dtype)
        if a.ndim == 1 and a.shape[0] == T.shape[0] and a.shape[0] != 3:
            a = a[:, None]
        try:
            rgb = rgb * a
        except ValueError as exc:
            raise ValueError(
                f"albedo: shape {np.shape(albedo)} does not broadcast to ({T.shape[0]}, 3)"
            ) from exc
    return rgb
