"""Independent SH reference for the tests: scipy's complex SH turned into real SH.

scipy.special.sph_harm_y(l, m, theta, phi) includes the Condon-Shortley phase, so real SH with
it are Y_lm = sqrt(2) Re(Y_l^m) (m > 0), sqrt(2) Im(Y_l^|m|) (m < 0), Y_l^0 (m = 0) (e.g.
Y_11 = -0.4886 x, as DirectXMath); without it, odd m flips sign.
"""

import numpy as np
from scipy.special import sph_harm_y


def real_sh_scipy(dirs, bands, cs_phase=False):
    d = np.asarray(dirs, dtype=np.float64)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    theta = np.arccos(np.clip(d[..., 2], -1, 1))
    phi = np.arctan2(d[..., 1], d[..., 0])
    out = np.zeros(d.shape[:-1] + (bands * bands,))
    for l in range(bands):
        for m in range(-l, l + 1):
            y = sph_harm_y(l, abs(m), theta, phi)
            if m > 0:
                v = np.sqrt(2) * y.real
            elif m < 0:
                v = np.sqrt(2) * y.imag
            else:
                v = y.real
            if not cs_phase and m % 2:
                v = -v
            out[..., l * (l + 1) + m] = v
    return out


def random_directions(n, seed=0):
    rng = np.random.default_rng(seed)
    d = rng.standard_normal((n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True)
