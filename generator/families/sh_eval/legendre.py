"""The normalised associated-Legendre recurrence of the real SH (sh_eval.py's module doc)."""

from __future__ import annotations

import sympy as sp


def _norm(l: int, m: int):
    return sp.sqrt(
        (2 if m else 1)
        * sp.Rational(2 * l + 1, 4)
        / sp.pi
        * sp.factorial(l - m)
        / sp.factorial(l + m)
    )


def legendre_factor(l: int, m: int, z, F: dict):
    """F_l^m = N_l^m Q_l^m(z) (sh_eval.py's module doc) from F[l - 1], F[l - 2] of the same m: the
    one place
    the recurrence is written (the scalar kernel keeps each as a temporary, the lane form expands
    them into polynomials, sh_eval/lanes.py)."""
    if l == m:
        return _norm(l, m) * (sp.factorial2(2 * m - 1) if m else 1)
    if l == m + 1:
        return _norm(l, m) / _norm(l - 1, m) * (2 * m + 1) * z * F[l - 1]
    a = _norm(l, m) / _norm(l - 1, m) * sp.Rational(2 * l - 1, l - m)
    b = _norm(l, m) / _norm(l - 2, m) * sp.Rational(l + m - 1, l - m)
    return a * z * F[l - 1] - b * F[l - 2]
