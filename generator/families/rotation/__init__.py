"""SH rotation from a rotor: the exact family (exact.py: the rotor's sandwich, quarter turns and
z rotations) and the paper's family (paper.py: the per-coefficient scaling of the paper's method).
Their fast forms, used at the band counts where they were measured to win, live beside them:
lanes.py (SIMD within one set), rgb_lanes.py (three channels), points.py (re-evaluation at fixed
points), columns.py (3 bands as 3x3 matrix products; band 2's quadratic form is band2.py),
paper_lanes.py (the paper's factors in lane vectors)."""
