"""Symbolic multivectors of G(4,1) over sympy, sparse by blade (tables from algebra.py).

A Multivector maps blade bitmaps to sympy expressions; products expand and drop zero blades as
they go, so an expression is "expanded whole" before simplification.
"""

from __future__ import annotations

import sympy as sp

from . import algebra


class Multivector:
    __slots__ = ("terms",)

    def __init__(self, terms: dict[int, sp.Expr] | None = None):
        self.terms = {b: c for b, c in (terms or {}).items() if c != 0}

    # --- construction -------------------------------------------------------------------------
    @staticmethod
    def scalar(value) -> "Multivector":
        return Multivector({0: sp.sympify(value)})

    @staticmethod
    def basis(name: str) -> "Multivector":
        if name in algebra.NULL_VECTORS:
            return Multivector(
                {
                    b: sp.Rational(c.numerator, c.denominator)
                    for b, c in algebra.NULL_VECTORS[name].items()
                }
            )
        return Multivector({1 << algebra.BASIS_NAMES.index(name): sp.Integer(1)})

    @staticmethod
    def vector(components) -> "Multivector":
        """Euclidean vector x e1 + y e2 + z e3."""
        return Multivector({1 << k: sp.sympify(c) for k, c in enumerate(components)})

    @staticmethod
    def pseudoscalar() -> "Multivector":
        return Multivector({algebra.PSEUDOSCALAR: sp.Integer(1)})

    @staticmethod
    def _lift(x) -> "Multivector":
        return x if isinstance(x, Multivector) else Multivector.scalar(x)

    # --- linear structure ---------------------------------------------------------------------
    def __add__(self, other):
        other = Multivector._lift(other)
        out = dict(self.terms)
        for b, c in other.terms.items():
            out[b] = sp.expand(out.get(b, 0) + c)
        return Multivector(out)

    __radd__ = __add__

    def __neg__(self):
        return Multivector({b: -c for b, c in self.terms.items()})

    def __sub__(self, other):
        return self + (-Multivector._lift(other))

    def __rsub__(self, other):
        return Multivector._lift(other) - self

    # --- products -----------------------------------------------------------------------------
    def _product(self, other, sign_of) -> "Multivector":
        other = Multivector._lift(other)
        out: dict[int, sp.Expr] = {}
        for a, ca in self.terms.items():
            for b, cb in other.terms.items():
                s = sign_of(a, b)
                if s:
                    blade = a ^ b
                    out[blade] = out.get(blade, 0) + s * ca * cb
        return Multivector({b: sp.expand(c) for b, c in out.items()})

    def __mul__(self, other):  # geometric product
        return self._product(other, lambda a, b: algebra.GEOMETRIC_PRODUCT[a][b][0])

    def __rmul__(self, other):
        return Multivector._lift(other) * self

    def __xor__(self, other):  # outer product
        return self._product(other, algebra.outer_sign)

    def __or__(self, other):  # inner product (clifford's `|`)
        return self._product(other, algebra.inner_sign)

    def lc(self, other):  # left contraction
        return self._product(other, algebra.left_contraction_sign)

    def __truediv__(self, other):
        if isinstance(other, Multivector):
            return self * other.inverse()
        return Multivector({b: c / sp.sympify(other) for b, c in self.terms.items()})

    # --- unary --------------------------------------------------------------------------------
    def __invert__(self):  # reverse
        return Multivector({b: algebra.reverse_sign(b) * c for b, c in self.terms.items()})

    def dual(self):  # X* = X I^-1, I^-1 = I / (I I)
        return self * Multivector({algebra.PSEUDOSCALAR: sp.Integer(algebra.PSEUDOSCALAR_SQUARE)})

    def grade(self, k: int):
        return Multivector({b: c for b, c in self.terms.items() if algebra.grade(b) == k})

    def scalar_part(self) -> sp.Expr:
        return self.terms.get(0, sp.Integer(0))

    def inverse(self):
        """Versor inverse ~X / (X ~X); X ~X must be a scalar (true for versors and blades)."""
        norm = self * ~self
        if any(b != 0 for b in norm.terms):
            raise ValueError("inverse of a multivector whose X~X is not a scalar")
        n = norm.scalar_part()
        if n == 0:
            raise ZeroDivisionError("inverse of a null multivector")
        return ~self / n

    def is_scalar(self) -> bool:
        return all(b == 0 for b in self.terms)

    def map(self, f):
        return Multivector({b: f(c) for b, c in self.terms.items()})

    def __repr__(self):
        if not self.terms:
            return "0"
        return " + ".join(f"({c})*{algebra.blade_name(b)}" for b, c in sorted(self.terms.items()))
