"""A probe volume for three.js: the file web/cgaprt_probes.mjs reads to build a LightProbeGridWebGL
(three 0.187's addon) and relight it in the browser, and the Python reference of what it computes.

three's frame is y-up (cgaprt.io.engine_formats: a z-up direction d is Y_UP_MATRIX @ d =
(x, z, -y) there) and its SphericalHarmonics3 holds 3-band radiance SH in the same real orthonormal
basis, so a probe's matrix becomes M' = C M C^T, C the 9 x 9 SH rotation of that frame change
(``to_y_up``), and three's grid has the axes (x, z, -y) of cgaprt's: three's probe
(jx, jy, jz) is cgaprt's (jx, ny - 1 - jz, jy), its resolution (nx, nz, ny), its centre and size the
bounds' in three's frame. Virtual offsets, validity and depth are not used by three's shader (it
samples trilinearly at worldPos + worldNormal * spacing / 2, clamped to the outer probes' centres):
the dilated transfer is what keeps its probes inside walls from reading black.

File (``save_three_probes``): the 8 bytes ``CGAPRTPB``, a little-endian uint32 n, n bytes of UTF-8
JSON (padded with spaces to a multiple of 4: ``format``, ``version``, ``resolution`` (three's),
``center``, ``size``, ``bands`` (3)), then float32 M' of every probe in three's texture order
(jx fastest, then jy, then jz), each 81 values row-major (out, in): radiance SH = M' @ light SH.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ..core.conventions import Y_UP_MATRIX
from ..io import atomic
from ..io.engine_formats import to_y_up
from ..prt.probes import ProbeGrid

__all__ = ["MAGIC", "three_frame", "three_transfer", "save_three_probes", "three_atlas"]

MAGIC = b"CGAPRTPB"
THREE_COEFFS = 9


def three_frame(grid: ProbeGrid) -> dict:
    """three's grid: resolution (nx, nz, ny), centre and size of the bounds in three's frame."""
    nx, ny, nz = grid.resolution
    size = np.asarray(grid.spacing) * np.array([nx, ny, nz])
    centre = np.asarray(grid.origin) + size / 2
    return {
        "resolution": [nx, nz, ny],
        "center": (Y_UP_MATRIX @ centre).tolist(),
        "size": [float(size[0]), float(size[2]), float(size[1])],
    }


def _sh_frame_matrix() -> np.ndarray:
    """C (9, 9): to_y_up(L) == C @ L for 3-band coefficients."""
    return np.stack([to_y_up(e) for e in np.eye(THREE_COEFFS)], axis=1)


def three_transfer(grid: ProbeGrid) -> np.ndarray:
    """(nz, ny, nx, 9, 9) float32 indexed [jz, jy, jx] (three's texture order): C M C^T of the first
    3 bands (a grid of more bands keeps its l <= 2 block, what three's L2 probes hold)."""
    if grid.bands < 3:
        raise ValueError(f"three.js probes need 3 bands, the grid has {grid.bands}")
    c = _sh_frame_matrix()
    m = np.asarray(grid.transfer[..., :THREE_COEFFS, :THREE_COEFFS], np.float64)
    m = np.einsum("ij,xyzjk,lk->xyzil", c, m, c)  # [ix, iy, iz]
    # three (jx, jy, jz) = cgaprt (jx, ny - 1 - jz, jy): axes (iz, iy reversed, ix) -> [jz, jy, jx]
    return np.ascontiguousarray(m[:, ::-1, :].transpose(1, 2, 0, 3, 4), dtype=np.float32)


def save_three_probes(path, grid: ProbeGrid) -> Path:
    """Writes the grid for web/cgaprt_probes.mjs (module docstring) atomically."""
    path = Path(os.fspath(path))
    header = {
        "format": "cgaprt-probes-three",
        "version": 1,
        "bands": 3,
        **three_frame(grid),
    }
    text = json.dumps(header, sort_keys=True, allow_nan=False).encode("utf-8")
    text += b" " * (-len(text) % 4)
    data = three_transfer(grid)

    def write(tmp: Path) -> None:
        with open(tmp, "wb") as fh:
            fh.write(MAGIC)
            fh.write(np.uint32(len(text)).tobytes())
            fh.write(text)
            fh.write(data.astype("<f4").tobytes())

    atomic.write_with(path, write)
    return path


def three_atlas(grid: ProbeGrid, light_y_up) -> np.ndarray:
    """The RGBA atlas three's LightProbeGridWebGL samples, (7 * (nz' + 2), ny', nx', 4) float32 for
    three's resolution (nx', ny', nz'), from a 3-band RGB light (9, 3) in three's frame: the seven
    packed sub-volumes, each with a copy of its first and last slice at its ends (the reference of
    web/cgaprt_probes.mjs's packing)."""
    light = np.asarray(light_y_up, np.float64).reshape(THREE_COEFFS, 3)
    rad = np.einsum("zyxij,jc->zyxic", three_transfer(grid).astype(np.float64), light)
    nz, ny, nx = rad.shape[:3]
    flat = rad.reshape(nz, ny, nx, 27)  # c0.rgb, c1.rgb, ... c8.rgb
    flat = np.concatenate([flat, np.zeros((nz, ny, nx, 1))], axis=-1)  # 28 = 7 texels x RGBA
    atlas = np.zeros((7, nz + 2, ny, nx, 4), np.float32)
    for t in range(7):
        sub = flat[..., 4 * t : 4 * t + 4]
        atlas[t, 1 : nz + 1] = sub
        atlas[t, 0] = sub[0]
        atlas[t, nz + 1] = sub[nz - 1]
    return atlas.reshape(7 * (nz + 2), ny, nx, 4)
