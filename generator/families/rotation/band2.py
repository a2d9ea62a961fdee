"""Band 2 of the SH as a quadratic form: its rotation is S' = M S M^T, M the band-1 matrix. Used by
the 3-band exact rotation's scalar form (exact.py) and its column form (columns.py)."""

from __future__ import annotations

import sympy as sp

from ...exact import real


def band2_form(c: list, let) -> list:
    """Band 2 as a symmetric traceless form: f(s) = s^T S s with (no CS phase, scaled by 2/k,
    k = sqrt(15/pi)/2) S_xy = c_-2, S_yz = c_-1, S_xz = c_1, S_xx = c_2 - u, S_yy = -c_2 - u,
    S_zz = 2u, u = c_0/sqrt(3). S in Cartesian order (x, y, z) from c = [c_-2 .. c_2]; let(e) names
    a temporary (returns what stands for it)."""
    u = let(real(1 / sp.sqrt(3)) * c[2])
    return [[let(c[4] - u), c[0], c[3]], [c[0], let(-c[4] - u), c[1]], [c[3], c[1], let(2 * u)]]


def band2_outputs(xx, yy, xy, yz, xz, let) -> list:
    """[c'_-2 .. c'_2] from the entries of the rotated form S'. Traceless: S'_zz = -(S'_xx + S'_yy),
    so c'_0 = S'_zz sqrt(3)/2 and c'_2 = (S'_xx - S'_yy)/2."""
    return [xy, yz, let(real(-sp.sqrt(3) / 2) * (xx + yy)), xz, let(sp.Float("0.5") * (xx - yy))]
