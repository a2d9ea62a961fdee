"""Rotating SH coefficient sets by rotors: the exact kernel (default), the paper's method, Ivanic.

Conventions (cgaprt/core/conventions.py, cgaprt/core/rotor.py):
- real orthonormal SH, index l(l+1)+m, z-up; ``cs_phase`` says which sign convention the
  coefficients use (False: no Condon-Shortley phase, the default; True: with it);
- rotors are (w, x, y, z), R = w - x e23 - y e31 - z e12 (= quaternion; scipy from_quat([x, y, z,
w]));
- a rotation rotates the FUNCTION: the result represents g(s) = f(R^-1 s), so a light at
  direction d moves to R d.

Methods:
- ``"exact"``: the generated rotor kernel (a true rotation; orthogonal, a group representation).
- ``"paper"``: the paper's Section 3.3 method, faithfully. It is NOT a rotation (it scales each
  coefficient by Y_i(R p_i) / Y_i(p_i) and never mixes coefficients within a band; see
  README.md ("The paper, checked")). Kept only to reproduce and measure the paper.
- ``"ivanic"``: the Ivanic-Ruedenberg recurrence in the runtime (baseline, any band count).
"""

from __future__ import annotations

import numpy as np

from .. import _core
from . import validate
from .conventions import bands_from_count
from .rotor import as_rotor_array, rotor_components

__all__ = ["rotate", "sh_rotation_matrix", "ROTATION_METHODS"]

ROTATION_METHODS = ("exact", "paper", "ivanic")


def _check_method(method) -> str:
    if method not in ROTATION_METHODS:
        raise ValueError(f"method must be one of {ROTATION_METHODS}, got {method!r}")
    return method


def _coeff_array(coeffs) -> np.ndarray:
    """dtype check only: finiteness is checked by the C++ rotation, chunk by chunk as it reads."""
    c = np.asarray(coeffs)
    if np.issubdtype(c.dtype, np.integer) or c.dtype == np.bool_:
        c = c.astype(np.float64)
    elif c.dtype not in (np.float32, np.float64):
        raise ValueError(f"coeffs must be real float32 or float64, got dtype {c.dtype}")
    return c


def _as_sets(c: np.ndarray) -> tuple[np.ndarray, bool]:
    """coeffs -> ((N, n^2, C) view, batched?). Accepted: (n^2,), (n^2, 3), (N, n^2), (N, n^2, 3).
    A 2-d array whose last axis is 3 is RGB (n^2, 3): 3 is not a square, so it cannot be n^2."""
    if c.ndim == 1:
        bands_from_count(c.shape[0], "coeffs")
        return c.reshape(1, -1, 1), False
    if c.ndim == 2:
        if c.shape[1] == 3:
            bands_from_count(c.shape[0], "coeffs (n^2, 3)")
            return c.reshape(1, c.shape[0], 3), False
        bands_from_count(c.shape[1], "coeffs (N, n^2)")
        return c.reshape(c.shape[0], c.shape[1], 1), True
    if c.ndim == 3:
        if c.shape[2] != 3:
            raise ValueError(f"coeffs with 3 axes must be (N, n^2, 3) RGB, got shape {c.shape}")
        bands_from_count(c.shape[1], "coeffs (N, n^2, 3)")
        return c, True
    raise ValueError(
        f"coeffs must be (n^2,), (n^2, 3), (N, n^2) or (N, n^2, 3), got shape {c.shape}"
    )


def rotate(
    coeffs, rotor, method: str = "exact", cs_phase: bool = False, threads: int = 0, out=None
) -> np.ndarray:
    """Rotate SH coefficients: the result represents g(s) = f(R^-1 s).

    coeffs: (n^2,), (n^2, 3) RGB, (N, n^2) or (N, n^2, 3); float32 or float64 (kept; integers
        become float64).
    rotor: a `Rotor`, a (4,) array (one rotor for every set) or an (N, 4) array (one per set), in
        (w, x, y, z) order, any non-zero length (the kernels normalise). Zero, NaN or wrongly
        shaped rotors, and NaN or infinite coefficients, raise ValueError (checked in C++ as the
        kernels read them, so a per-set rotor costs what the batched kernel costs).
    method: "exact" (default), "paper" (the paper's method: not a rotation) or "ivanic".
    cs_phase: False if the coefficients are without the Condon-Shortley phase (cgaprt's default),
        True if with it.
    threads: worker threads for large batches (0 = all cores); results do not depend on it.

    One rotor for many sets runs the rotor part once and the per-channel part for every set (for
    "ivanic": builds the block-diagonal matrix once, from 2 n^2 sets); one rotor per set runs the
    batched kernel. Either way the loop is in C++.
    out: optional result array (same shape and dtype as coeffs, C-contiguous, writeable; it may be
        coeffs itself, for rotation in place). Reusing one saves the page faults of a fresh result
        (for 2^18 sets of 6 bands they cost about as much as the rotation; bench_rotate_python.py).
        On an error its contents are unspecified.
    Returns a new array of the same shape and dtype as coeffs, or `out`.
    """
    method = _check_method(method)
    c = _coeff_array(coeffs)
    sets, batched = _as_sets(c)
    q = rotor_components(rotor, "rotor")
    if q.ndim == 2:
        if not batched and q.shape[0] != 1:
            raise ValueError(
                f"rotor: an (N, 4) array needs N coefficient sets, got {q.shape[0]} rotors for one "
                f"set of shape {c.shape}"
            )
        if batched and q.shape[0] != sets.shape[0]:
            raise ValueError(
                f"rotor: got {q.shape[0]} rotors for {sets.shape[0]} coefficient sets (need one "
                f"(4,) rotor or N = {sets.shape[0]})"
            )
    else:
        q = q.reshape(1, 4)
    if not isinstance(threads, (int, np.integer)) or threads < 0:
        raise ValueError(f"threads must be a non-negative integer, got {threads!r}")
    bands = bands_from_count(sets.shape[1])
    max_bands = _core.rotation_max_bands(method)
    if bands > max_bands:
        raise ValueError(f"coeffs: {bands} bands exceed method {method!r}'s maximum of {max_bands}")
    sets = np.ascontiguousarray(sets)
    q = np.ascontiguousarray(q)
    if out is None:
        return _core.rotate_sets(
            sets, q, method, validate.flag("cs_phase", cs_phase), int(threads)
        ).reshape(c.shape)
    if not (
        isinstance(out, np.ndarray)
        and out.shape == c.shape
        and out.dtype == c.dtype
        and out.flags.c_contiguous
        and out.flags.writeable
    ):
        raise ValueError(
            f"out must be a writeable C-contiguous array of shape {c.shape} and dtype {c.dtype}, "
            "got "
            f"{type(out).__name__} {getattr(out, 'shape', '')} {getattr(out, 'dtype', '')}"
        )
    _core.rotate_sets(
        sets, q, method, validate.flag("cs_phase", cs_phase), int(threads), out.reshape(sets.shape)
    )
    return out


def sh_rotation_matrix(
    rotor, bands: int, method: str = "exact", cs_phase: bool = False, dtype=np.float64
) -> np.ndarray:
    """The dense (n^2, n^2) block-diagonal matrix D of the rotation: rotate(c, rotor) == D @ c.

    Built in C++ as packed (2l+1)x(2l+1) blocks (layout documented in
    runtime/include/cgaprt/rotation/sh_rotation_matrix.hpp) and expanded here.
    """
    method = _check_method(method)
    if not isinstance(bands, (int, np.integer)) or bands < 1:
        raise ValueError(f"bands must be a positive integer, got {bands!r}")
    dtype = np.dtype(dtype)
    if dtype not in (np.float32, np.float64):
        raise ValueError(f"dtype must be float32 or float64, got {dtype}")
    q = as_rotor_array(rotor, "rotor")
    if q.shape != (4,):
        raise ValueError(f"rotor must be a single rotor (4,), got shape {q.shape}")
    packed = _core.rotation_blocks(
        int(bands),
        np.ascontiguousarray(q, dtype=dtype),
        method,
        validate.flag("cs_phase", cs_phase),
    )
    return unpack_blocks(packed, int(bands))


def unpack_blocks(packed: np.ndarray, bands: int) -> np.ndarray:
    """Packed blocks (D_0, D_1, ... each row-major) -> dense block-diagonal (n^2, n^2)."""
    n2 = bands * bands
    dense = np.zeros((n2, n2), dtype=packed.dtype)
    offset = 0
    for l in range(bands):
        size = 2 * l + 1
        dense[l * l : l * l + size, l * l : l * l + size] = packed[
            offset : offset + size * size
        ].reshape(size, size)
        offset += size * size
    if offset != packed.shape[0]:
        raise ValueError(
            f"packed blocks: expected {offset} values for {bands} bands, got {packed.shape[0]}"
        )
    return dense
