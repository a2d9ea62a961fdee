"""Exact constants: how every number the generator prints is derived and rounded.

The rule (docs/generator.md, "Exact constants"): constants are derived exactly in sympy (square
roots of rationals, roots of integer polynomials) or, where no closed form is used, by a fixed
mpmath algorithm at DIGITS significant digits; they travel through the IR as DIGITS-digit sympy
Floats; the backends print the correctly rounded double or float of that value. No machine
floating point (numpy, BLAS, libm) is on the way from spec to text, so generation gives the same
bytes on every CPU. mpmath's arithmetic is integer-based and platform-independent.
"""

from __future__ import annotations

from contextlib import contextmanager

import mpmath
import sympy as sp

DIGITS = 50
# The precisions of the targets' scalar types (IEEE binary64, binary32), in significand bits.
DOUBLE_BITS, FLOAT_BITS = 53, 24

_ledger: list | None = None


def real(e) -> sp.Float:
    """The exact real number e (a sympy expression without symbols, an mpf or a Python number) as a
    DIGITS-digit sympy Float, the form constants take in the IR."""
    if isinstance(e, sp.Float) and e._prec >= mpmath.libmp.dps_to_prec(DIGITS):
        return e
    if isinstance(e, mpmath.mpf):
        return sp.Float(e, DIGITS)
    return sp.Float(sp.N(sp.sympify(e), DIGITS), DIGITS)


def _rounded(e, bits: int) -> float:
    """e rounded once, to nearest (ties to even), to a `bits`-bit significand: the correctly rounded
    double (53) or float (24). Exponent range is not modelled: callers check the float range."""
    if isinstance(e, float):
        v = mpmath.mpf(e)
    else:
        with mpmath.workdps(DIGITS + 10):
            v = mpmath.mpf(sp.N(sp.sympify(e), DIGITS + 10))
    with mpmath.workprec(bits):
        out = float(+v)  # unary plus rounds to the working precision; then float() is exact
    if _ledger is not None:
        _ledger.append((e, bits, out))
    return out


def to_double(e) -> float:
    return _rounded(e, DOUBLE_BITS)


def to_float32(e) -> float:
    """The correctly rounded float of e, as the Python float holding it exactly."""
    return _rounded(e, FLOAT_BITS)


def shortest_float32(f: float) -> str:
    """The shortest %g decimal that a correctly rounding reader (a C++ float literal with an f
    suffix,
    a GLSL float literal) turns back into the float f."""
    for digits in range(1, 10):
        text = f"{f:.{digits}g}"
        with mpmath.workprec(FLOAT_BITS):
            if float(+mpmath.mpf(text)) == f:
                return text
    raise AssertionError(f"no 9-digit decimal reads back as {f!r}")  # 9 digits always suffice


@contextmanager
def ledger():
    """Records (value, significand bits, rounded) for every constant rounded inside the block (the
    test that checks every constant in generated/ uses it)."""
    global _ledger
    _ledger = []
    try:
        yield _ledger
    finally:
        _ledger = None
