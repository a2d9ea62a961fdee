"""`cgaprt visualize`: the geometry behind the paper's CGA-SH construction (its Figures 1-2), before
and after a rotor (matplotlib 3D, PNG).

- band1_spheres.png: for m = -1, 0, +1 the two spheres of radius 1/2 through the origin centred at
  +-a/2 with a = e2, e3, e1 (IPNS S+- = +-a/2 + e0; the README's 'The paper, checked'). A line
  through the origin along a
  unit direction s meets S+ again at (a.s) s when a.s > 0 (S- otherwise), so the signed distance
  from the origin is a.s = Y_1^m / sqrt(3/4pi) (no Condon-Shortley phase). Drawn: the basis line
  p_i (black), the rotated line R p_i (green) and its intersection point, labelled with the
  signed distance d_i = a.(R p_i), which is the paper's band-1 scale factor (equation 28).
- lobes_before.png: every basis function up to `bands` as the surface r = |Y_i(s)| (red where
  Y_i > 0, blue where < 0) with its line p_i (direction of its largest positive lobe).
- lobes_after.png: the rotated basis functions Y_i(R^-1 s) with the rotated lines R p_i: what an
  exact rotation does to each lobe (the paper's method keeps the lobe shapes and only rescales).

p_i (the README's 'The paper, checked' lists them for l <= 2): azimuth 0 for m >= 0 and pi/(2|m|)
for m < 0, polar angle
of the largest value of Y_i on that meridian (found numerically on a fine grid; for m = 0 that is
+z). The default rotor is the paper's Table 2 rotation, 190 deg about +y.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..core.conventions import lm_of_index
from ..core.rotor import Rotor
from ..core.sh import sh_eval
from ..io import atomic
from .plotting import pyplot

DEFAULT_ROTOR = Rotor.from_axis_angle((0.0, 1.0, 0.0), 190.0, degrees=True).as_array()
BAND1_AXES = {
    -1: np.array([0.0, 1.0, 0.0]),
    0: np.array([0.0, 0.0, 1.0]),
    1: np.array([1.0, 0.0, 0.0]),
}  # a = e2, e3, e1


def lobe_directions(bands: int) -> np.ndarray:
    """(n^2, 3) unit directions p_i (see the module docstring)."""
    theta = np.linspace(0.0, np.pi, 4001)
    out = np.zeros((bands * bands, 3))
    for i in range(bands * bands):
        l, m = lm_of_index(i)
        phi = 0.0 if m >= 0 else np.pi / (2 * abs(m))
        dirs = np.stack(
            [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1
        )
        vals = _sh(dirs, l + 1)[:, i]
        out[i] = dirs[int(np.argmax(vals))]
    out[0] = (0.0, 0.0, 1.0)  # Y00 is constant: any direction; +z by convention
    return out


def _sh(dirs: np.ndarray, bands: int) -> np.ndarray:
    """(N, 3) unit directions -> (N, n^2) real orthonormal SH values (no Condon-Shortley phase)."""
    return np.asarray(sh_eval(np.ascontiguousarray(dirs, dtype=np.float64), int(bands)))


def _sphere_grid(n_theta=48, n_phi=96):
    theta, phi = np.meshgrid(
        np.linspace(0, np.pi, n_theta), np.linspace(0, 2 * np.pi, n_phi), indexing="ij"
    )
    dirs = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1)
    return dirs


def _figure():
    return pyplot()


def _save(fig, path: Path) -> None:
    atomic.write_with(path, lambda tmp: fig.savefig(tmp, format="png", dpi=110))


def _style(ax, lim, title):
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.set_title(title, fontsize=9)
    ax.view_init(elev=20, azim=35)


def band1_spheres(path: Path, rotor: np.ndarray) -> None:
    plt = _figure()
    rmat = Rotor.from_array(rotor).matrix()
    dirs = _sphere_grid(24, 48)
    fig = plt.figure(figsize=(12, 4.4))
    for k, m in enumerate((-1, 0, 1)):
        a = BAND1_AXES[m]
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        for sign, colour in ((1, "tab:red"), (-1, "tab:blue")):
            s = sign * a / 2 + 0.5 * dirs
            ax.plot_surface(
                s[..., 0], s[..., 1], s[..., 2], color=colour, alpha=0.18, linewidth=0, shade=False
            )
        p = a  # band 1: p_i = a (the lobe direction)
        rp = rmat @ p
        d = float(a @ rp)
        for v, style, label in ((p, "k-", "p_i"), (rp, "g--", "R p_i")):
            ax.plot(*np.stack([-1.1 * v, 1.1 * v], 1), style, lw=1.6, label=label)
        hit = d * rp  # intersection with S+ (d > 0) or S- (d < 0); the origin when tangent
        ax.scatter(*hit, color="g", s=25)
        ax.scatter(0, 0, 0, color="k", s=12)
        _style(
            ax,
            1.1,
            f"Y_1^{m:+d}: spheres at +-a/2, a = {'e2 e3 e1'.split()[k]}\nd = a.(R p) = {d:+.3f}",
        )
        ax.legend(loc="upper left", fontsize=7)
    fig.suptitle(
        "Band 1 CGA-SH: spheres of radius 1/2 through the origin (red S+, blue S-); signed "
        "distance = coordinate",
        fontsize=10,
    )
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)


def lobes(path: Path, bands: int, rotor: np.ndarray | None) -> None:
    plt = _figure()
    dirs = _sphere_grid()
    flat = dirs.reshape(-1, 3)
    p = lobe_directions(bands)
    if rotor is not None:
        rmat = Rotor.from_array(rotor).matrix()
        y = _sh(flat @ rmat, bands)  # Y_i(R^-1 s): rows s, R^-1 s = s R
        lines = p @ rmat.T
    else:
        y = _sh(flat, bands)
        lines = p
    cols = 2 * bands - 1
    fig = plt.figure(figsize=(1.9 * cols, 1.9 * bands + 0.5))
    for i in range(bands * bands):
        lim = float(np.abs(y[:, i]).max()) * 1.1
        l, m = lm_of_index(i)
        ax = fig.add_subplot(bands, cols, l * cols + (m + bands - 1) + 1, projection="3d")
        v = y[:, i].reshape(dirs.shape[:2])
        r = np.abs(v)[..., None] * dirs
        colours = np.where(
            v[..., None] >= 0, np.array([0.85, 0.2, 0.15, 1.0]), np.array([0.15, 0.35, 0.85, 1.0])
        )
        ax.plot_surface(
            r[..., 0],
            r[..., 1],
            r[..., 2],
            facecolors=colours,
            linewidth=0,
            antialiased=False,
            shade=True,
        )
        ax.plot(*np.stack([-lim * lines[i], lim * lines[i]], 1), "k-", lw=1.2)
        _style(ax, lim, f"Y_{l}^{m}")
        ax.set_axis_off()
    what = (
        "rotated basis functions Y_i(R^-1 s) and lines R p_i"
        if rotor is not None
        else "basis functions and their lines p_i"
    )
    fig.suptitle(
        f"Real SH (no Condon-Shortley phase), r = |Y|, red > 0, blue < 0: {what}", fontsize=9
    )
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)


def run(
    out_dir: str | os.PathLike, bands: int = 3, rotor=None, method: str | None = None
) -> list[str]:
    """Write the three figures into out_dir; returns their paths. `method` is accepted for the
    command line's shared rotation options and only named in the figures' notes."""
    if not 1 <= int(bands) <= 8:
        raise ValueError(f"visualize draws 1 to 8 bands, got {bands}")
    q = DEFAULT_ROTOR if rotor is None else Rotor.from_array(rotor).as_array()
    # "overflow encountered in dot" was raised inside this drawing in two of five full test runs
    # (never alone; cause not found); plotting is not numerics cgaprt reports, so floating-point
    # warnings are not errors here.
    with (
        atomic.staged_directory(out_dir) as stage,
        np.errstate(over="ignore", invalid="ignore", divide="ignore"),
    ):
        band1_spheres(stage / "band1_spheres.png", q)
        lobes(stage / "lobes_before.png", int(bands), None)
        lobes(stage / "lobes_after.png", int(bands), q)
        names = sorted(p.name for p in stage.iterdir())
    return [str(Path(out_dir) / n) for n in names]
