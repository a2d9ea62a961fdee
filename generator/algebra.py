"""The algebra G(4,1) of Conformal Geometric Algebra, defined once, as data.

Both the symbolic engine (generator/multivector.py) and the numeric reference
(cgaprt/reference.py) read these tables; nothing else defines the algebra.

Basis (README.md, "Conventions" and "The paper, checked"):
    e1, e2, e3   Euclidean, square +1
    e+ (ep)      square +1
    e- (em)      square -1
    e0   = (e- - e+) / 2   the origin
    einf = e- + e+         the point at infinity;   e0 . einf = -1
Blades are bitmaps over (e1, e2, e3, ep, em): bit k set means basis vector k is a factor, in
increasing bit order (e.g. 0b00011 = e1^e2 = e12). The pseudoscalar is I = e1 e2 e3 ep em.
"""

from __future__ import annotations

from fractions import Fraction

BASIS_NAMES = ("e1", "e2", "e3", "ep", "em")
METRIC = (1, 1, 1, 1, -1)  # square of each basis vector
DIMENSION = len(BASIS_NAMES)
BLADE_COUNT = 1 << DIMENSION  # 32
PSEUDOSCALAR = BLADE_COUNT - 1

# Null basis as linear combinations of the orthonormal basis vectors: name -> {bitmap: coefficient}.
NULL_VECTORS = {
    "e0": {0b01000: Fraction(-1, 2), 0b10000: Fraction(1, 2)},  # (em - ep) / 2
    "einf": {0b01000: Fraction(1), 0b10000: Fraction(1)},  # em + ep
}


def grade(blade: int) -> int:
    return bin(blade).count("1")


def blade_name(blade: int) -> str:
    """'1' for the scalar, else e.g. 'e12', 'e1ep', 'e123epem'."""
    if blade == 0:
        return "1"
    parts = [BASIS_NAMES[k] for k in range(DIMENSION) if blade >> k & 1]
    digits = "".join(p[1:] for p in parts if p[1:].isdigit())
    return ("e" + digits if digits else "") + "".join(p for p in parts if not p[1:].isdigit())


def _reorder_sign(a: int, b: int) -> int:
    """Sign from moving the factors of blade b past those of blade a into canonical order."""
    a >>= 1
    swaps = 0
    while a:
        swaps += bin(a & b).count("1")
        a >>= 1
    return -1 if swaps & 1 else 1


def _blade_product(a: int, b: int) -> tuple[int, int]:
    """Geometric product of basis blades: (sign, blade) with e_a e_b = sign * e_(a xor b)."""
    sign = _reorder_sign(a, b)
    common = a & b
    for k in range(DIMENSION):
        if common >> k & 1:
            sign *= METRIC[k]
    return sign, a ^ b


# GEOMETRIC_PRODUCT[a][b] = (sign, blade): the one product table every engine uses.
GEOMETRIC_PRODUCT = [[_blade_product(a, b) for b in range(BLADE_COUNT)] for a in range(BLADE_COUNT)]


def outer_sign(a: int, b: int) -> int:
    """Coefficient of e_(a|b) in e_a ^ e_b (0 when the blades share a factor)."""
    return 0 if a & b else GEOMETRIC_PRODUCT[a][b][0]


def left_contraction_sign(a: int, b: int) -> int:
    """Coefficient in e_a _| e_b: the grade(b)-grade(a) part of e_a e_b (0 unless a is inside b)."""
    return GEOMETRIC_PRODUCT[a][b][0] if (a & b) == a else 0


def inner_sign(a: int, b: int) -> int:
    """Hestenes inner product as the `clifford` package's `|`: the |grade(a)-grade(b)| part of
    e_a e_b, and 0 when either factor is a scalar."""
    if a == 0 or b == 0:
        return 0
    sign, blade = GEOMETRIC_PRODUCT[a][b]
    return sign if grade(blade) == abs(grade(a) - grade(b)) else 0


def reverse_sign(blade: int) -> int:
    g = grade(blade)
    return -1 if (g * (g - 1) // 2) & 1 else 1


# I^-1 = I / (I I): I I = -1 in G(4,1), so I^-1 = -I. Dual: X* = X I^-1 (README: the paper,
# checked).
PSEUDOSCALAR_SQUARE = GEOMETRIC_PRODUCT[PSEUDOSCALAR][PSEUDOSCALAR][0]
