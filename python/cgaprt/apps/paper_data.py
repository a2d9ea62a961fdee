"""Numbers printed in the paper ("Real-time rendering under distant illumination with Conformal
Geometric Algebra"), transcribed for side-by-side comparison in the demo and `cgaprt reproduce`.

Table 2 coefficients carry the Condon-Shortley phase (they are reproduced by projecting the light
of equation 29 onto CS-phase real SH; README.md ("The paper, checked")). Rotors are printed [a, b,
c, d]
meaning R = a - b e23 - c e31 - d e12, i.e. the quaternion (w, x, y, z).
"""

from __future__ import annotations

# Table 2: light of equation 29 projected (3 bands, CS phase), and rotated 190 deg about y by the
# paper's method (equations 26-28).
TABLE2_INPUT = (0.39809, -0.21072, 0.28598, 0.28165, -0.31430, -0.00145, 0.13110, 0.00041, 0.09321)
TABLE2_ROTATED_Y190 = (
    0.39809,
    -0.21072,
    -0.28164,
    -0.27737,
    0.309526,
    0.001428,
    0.12517,
    0.00038,
    0.09039,
)
# Not printed in the paper: the exact rotation of TABLE2_INPUT (README: the paper, checked), for
# reference.
NOTES_EXACT_Y190 = (
    0.39809,
    -0.21072,
    -0.33054,
    -0.22771,
    0.30927,
    0.05601,
    0.12773,
    -0.02251,
    0.09516,
)

# Table 3: average time in milliseconds per rotation of a light's coefficients, two datasets per
# band count: (bands, rotation matrices [Ivanic], CGA rotors (the paper's method)).
TABLE3_MS = (
    (3, 9.746e-06, 2.239e-06),
    (3, 10.054e-06, 2.312e-06),
    (4, 16.141e-06, 3.211e-06),
    (4, 18.357e-06, 3.749e-06),
    (5, 31.183e-06, 4.991e-06),
    (5, 33.615e-06, 4.948e-06),
    (6, 49.796e-06, 6.074e-06),
    (6, 50.510e-06, 6.141e-06),
)

# Table 7: "Mean Square Error (%)" of the paper's method against rotation matrices for six rotors
# [a, b, c, d] (environment map and MSE definition not stated in the paper).
TABLE7 = (
    ((-0.54, -0.0, 0.83, -0.0), 2.97),
    ((0.08, 0.59, 0.11, 0.79), 2.62),
    ((-0.72, 0.28, 0.58, -0.23), 2.71349),
    ((0.19, -0.67, 0.39, -0.59), 3.08619),
    ((-0.23, -0.0, 0.97, -0.0), 1.52144),
    ((-0.09, -0.21, 0.41, 0.87), 4.15277),
)

# Tables 8 (y axis), 9 (x axis), 10 (z axis): MSE (%) ranges over the angle ranges 0-90, 91-180,
# 181-270, 271-360 degrees, for three (unnamed) environment maps x bands 3..6. The paper prints
# each range as "0-max" / "max-0"; stored here is the maximum of each range.
ANGLE_RANGES = ((0, 90), (91, 180), (181, 270), (271, 360))
TABLE_AXIS_MAX = {
    "y": {  # Table 8
        0: {
            3: (2.76, 2.76, 2.77, 2.77),
            4: (2.82, 2.82, 2.84, 2.84),
            5: (2.75, 2.75, 2.78, 2.78),
            6: (2.74, 2.74, 2.79, 2.79),
        },
        1: {
            3: (1.42, 1.42, 1.37, 1.37),
            4: (1.44, 1.44, 1.39, 1.39),
            5: (1.46, 1.46, 1.41, 1.41),
            6: (1.46, 1.46, 1.40, 1.40),
        },
        2: {
            3: (3.48, 3.48, 3.48, 3.48),
            4: (3.62, 3.62, 3.62, 3.62),
            5: (3.77, 3.77, 3.78, 3.78),
            6: (3.77, 3.77, 3.77, 3.77),
        },
    },
    "x": {  # Table 9
        0: {
            3: (9.73, 9.73, 11.10, 11.10),
            4: (9.79, 9.79, 11.78, 11.78),
            5: (9.83, 9.83, 11.90, 11.90),
            6: (9.81, 9.81, 11.90, 11.90),
        },
        1: {
            3: (3.37, 3.37, 3.40, 3.40),
            4: (3.39, 3.39, 3.43, 3.43),
            5: (3.42, 3.42, 3.40, 3.40),
            6: (3.43, 3.43, 3.41, 3.41),
        },
        2: {
            3: (8.37, 8.37, 3.25, 3.25),
            4: (8.39, 8.39, 3.24, 3.24),
            5: (8.48, 8.48, 3.23, 3.23),
            6: (8.48, 8.48, 3.23, 3.23),
        },
    },
    "z": {  # Table 10
        0: {3: (10.68,) * 4, 4: (10.61,) * 4, 5: (10.61,) * 4, 6: (10.60,) * 4},
        1: {3: (3.23,) * 4, 4: (3.23,) * 4, 5: (3.23,) * 4, 6: (3.24,) * 4},
        2: {3: (5.48,) * 4, 4: (5.48,) * 4, 5: (5.48,) * 4, 6: (5.46,) * 4},
    },
}
AXIS_TABLE_NUMBER = {"y": 8, "x": 9, "z": 10}
