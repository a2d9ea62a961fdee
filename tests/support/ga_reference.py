"""A plain numeric reference implementation of G(4,1) — the tests' ground truth (a test helper, not
part of the package; it uses the installed kernel generator's algebra tables, cgaprt.generator).

Dense: a multivector is a float64 array of shape (..., 32) indexed by blade bitmap (the tables of
cgaprt/generator/algebra.py; cross-checked against the `clifford` package in the tests). Every
product is one einsum with a 32x32x32 sign tensor: no sparsity, no simplification, easy to audit.
Batched: leading axes broadcast, so 10,000 random inputs are one array.
"""

from __future__ import annotations

import numpy as np
from cgaprt.generator import algebra, cga

N = algebra.BLADE_COUNT


def _tensor(sign_of) -> np.ndarray:
    t = np.zeros((N, N, N))
    for a in range(N):
        for b in range(N):
            s = sign_of(a, b)
            if s:
                t[a, b, a ^ b] = s
    return t


GEOMETRIC = _tensor(lambda a, b: algebra.GEOMETRIC_PRODUCT[a][b][0])
OUTER = _tensor(algebra.outer_sign)
INNER = _tensor(algebra.inner_sign)
LEFT_CONTRACTION = _tensor(algebra.left_contraction_sign)
REVERSE = np.array([algebra.reverse_sign(b) for b in range(N)], dtype=float)
GRADE = np.array([algebra.grade(b) for b in range(N)])


class MV:
    """A dense multivector (or a batch of them): .v has shape (..., 32)."""

    __slots__ = ("v",)

    def __init__(self, v):
        self.v = np.asarray(v, dtype=np.float64)

    @staticmethod
    def _lift(x) -> "MV":
        if isinstance(x, MV):
            return x
        x = np.asarray(x, dtype=np.float64)
        v = np.zeros(x.shape + (N,))
        v[..., 0] = x
        return MV(v)

    def _prod(self, other, table):
        other = MV._lift(other)
        return MV(np.einsum("...i,...j,ijk->...k", self.v, other.v, table))

    def __mul__(self, o):
        return self._prod(o, GEOMETRIC)

    def __rmul__(self, o):
        return MV._lift(o)._prod(self, GEOMETRIC)

    def __xor__(self, o):
        return self._prod(o, OUTER)

    def __or__(self, o):
        return self._prod(o, INNER)

    def lc(self, o):
        return self._prod(o, LEFT_CONTRACTION)

    def __add__(self, o):
        o = MV._lift(o)
        return MV(self.v + o.v)

    __radd__ = __add__

    def __sub__(self, o):
        return MV(self.v - MV._lift(o).v)

    def __rsub__(self, o):
        return MV(MV._lift(o).v - self.v)

    def __neg__(self):
        return MV(-self.v)

    def __truediv__(self, o):
        if isinstance(o, MV):
            return self * o.inverse()
        return MV(self.v / np.asarray(o)[..., None])

    def __invert__(self):
        return MV(self.v * REVERSE)

    def dual(self):
        ipinv = np.zeros(N)
        ipinv[algebra.PSEUDOSCALAR] = algebra.PSEUDOSCALAR_SQUARE  # I^-1 = I / (I I)
        return self * MV(ipinv)

    def grade(self, k):
        return MV(self.v * (GRADE == k))

    def scalar_part(self):
        return self.v[..., 0]

    def is_scalar(self):
        return bool(np.all(self.v[..., 1:] == 0))

    def inverse(self):
        """Versor inverse ~X / (X ~X)."""
        return ~self / (self * ~self).scalar_part()

    @property
    def terms(self):  # blades with any non-zero coefficient (for kind checks in spec_eval)
        return {b for b in range(N) if np.any(self.v[..., b] != 0)}


class NumericAlgebra:
    """The `alg` of generator/cga.py and generator/spec_eval.py for reference multivectors."""

    half = 0.5
    pi = np.pi

    @staticmethod
    def basis(name: str) -> MV:
        v = np.zeros(N)
        if name in algebra.NULL_VECTORS:
            for b, c in algebra.NULL_VECTORS[name].items():
                v[b] = float(c)
        else:
            v[1 << algebra.BASIS_NAMES.index(name)] = 1.0
        return MV(v)

    scalar_mv = staticmethod(MV._lift)

    @staticmethod
    def vector(xyz) -> MV:
        xyz = np.asarray(xyz, dtype=np.float64)
        v = np.zeros(xyz.shape[:-1] + (N,))
        v[..., 1], v[..., 2], v[..., 4] = xyz[..., 0], xyz[..., 1], xyz[..., 2]
        return MV(v)

    @staticmethod
    def rotor(wxyz) -> MV:
        q = np.asarray(wxyz, dtype=np.float64)
        return cga.rotor_from_components(NumericAlgebra, q[..., 0], q[..., 1], q[..., 2], q[..., 3])

    @staticmethod
    def number(text: str) -> float:
        return float(text)

    @staticmethod
    def euclidean_part(X: MV) -> MV:
        v = np.zeros_like(X.v)
        v[..., [1, 2, 4]] = X.v[..., [1, 2, 4]]
        return MV(v)

    @staticmethod
    def reciprocal(s):
        return 1.0 / s

    @staticmethod
    def sqrt_clamped(s):
        return np.sqrt(np.maximum(s, 0.0))  # equation 16's clamp (README: the paper, checked)

    @staticmethod
    def abs(s):
        return np.abs(s)

    cos = staticmethod(np.cos)
    sin = staticmethod(np.sin)


NumericAlgebra.e0 = NumericAlgebra.basis("e0")
NumericAlgebra.einf = NumericAlgebra.basis("einf")


# The entities of generator/cga.py, bound to the reference algebra.
def up(x):
    return cga.up(NumericAlgebra, NumericAlgebra.vector(x))


def down(X: MV) -> np.ndarray:
    d = cga.down(NumericAlgebra, X).v
    return np.stack([d[..., 1], d[..., 2], d[..., 4]], axis=-1)


def evaluate_spec(path, inputs: dict) -> dict:
    """Run a spec on the reference algebra. inputs: name -> MV (vectors via NumericAlgebra.vector,
    rotors via NumericAlgebra.rotor). Returns {output name: MV}."""
    from pathlib import Path

    from cgaprt.generator.spec_eval import expand_spec
    from cgaprt.generator.spec_parser import parse_spec

    text = Path(path).read_text(encoding="utf-8")
    return expand_spec(parse_spec(text, str(path)), NumericAlgebra, inputs).outputs
