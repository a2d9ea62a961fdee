"""Environment maps: HDR image input, layouts, and projection onto real SH.

Frame: z-up, theta from +z, phi from +x towards +y (cgaprt/core/conventions.py). Texel (row, col) of
a
W x H image has row 0 at the top; u = (col + 1/2)/W, v = (row + 1/2)/H at texel centres.

Layouts (``layout=``; C++ reference: runtime/include/cgaprt/io/envmap.hpp):

- ``"latlong"`` (alias ``"equirectangular"``): Blender/Cycles-compatible equirectangular map.
  theta = pi v (top row +z), phi = pi - 2 pi u, so the left edge looks along -x, u = 1/4 along +y,
  the
  centre column along +x and u = 3/4 along -y.
- ``"angular_probe"`` (aliases ``"probe"``, ``"angular"``): Debevec's angular map. With a = 2u - 1
  (right), b = 1 - 2v (up) and r = sqrt(a^2 + b^2) <= 1, the angle from the view axis is pi r
  (Debevec:
  r = acos(-Dz) / (pi sqrt(Dx^2 + Dy^2)) in his y-up, look-along -z frame). cgaprt's view axis is +x
  and image up is +z, so image right is -y: d = (cos(pi r), -sin(pi r) a/r, sin(pi r) b/r).
  Texel solid angle density: pi sin(pi r) / r per unit area of (a, b), zero outside the disc.
- ``"cube_faces"`` (alias ``"cube"``): a (6, S, S, 3) array (or six files) in OpenGL order
  +x, -x, +y, -y, +z, -z; face texel (i, j) has s = (j + 1/2)/S, t = (i + 1/2)/S, sc = 2s - 1,
  tc = 2t - 1 and, by the OpenGL cube-map table applied to cgaprt's own axes,
  +x: (1, -tc, -sc), -x: (-1, -tc, sc), +y: (sc, 1, tc), -y: (sc, -1, -tc), +z: (sc, -tc, 1),
  -z: (-sc, -tc, -1) (normalised).
- ``"cube_cross_horizontal"`` (alias ``"hcross"``), 4:3, faces unrotated::

          [+y]
    [-x]  [+z]  [+x]  [-z]
          [-y]

- ``"cube_cross_vertical"`` (alias ``"vcross"``), 3:4: the same with -z below -y, rotated 180
degrees.

Inference (``layout=None``): 2:1 -> latlong, 1:1 -> angular_probe, 4:3 -> horizontal cross, 3:4 ->
vertical cross, a (6, S, S, 3) array or six paths -> cube_faces; anything else is a ValueError
asking
for ``layout=``.

Projection treats the image as piecewise constant over its texels and integrates each texel exactly:
a k x k Gauss-Legendre rule per texel whose weights add up to the texel's exact solid angle
(lat-long:
the band area (cos theta0 - cos theta1) dphi, the rule running in z = cos theta and phi; cube
texels:
the atan formula; the probe's rim texels are integrated in polar coordinates). k is chosen from the
texel size and band count unless given, so a constant map gives its DC term and zeros.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np

from .. import _core
from ..core import validate

LAYOUTS = ("latlong", "angular_probe", "cube_faces", "cube_cross_horizontal", "cube_cross_vertical")


def read_image(path: str | os.PathLike, *, sanitize: bool = False) -> np.ndarray:
    """Reads a Radiance .hdr, OpenEXR (any compression OpenEXR 3 reads, DWAB included; half or
    float) or
    PFM file, chosen by its magic bytes, into a (H, W, 3) float32 array, top row first (greyscale
    files
    are replicated to RGB).

    NaN / Inf texels raise a ValueError naming the file and the texel unless ``sanitize=True``,
    which
    replaces every non-finite channel value by 0. Malformed, truncated, non-image or absurdly sized
    files raise ValueError naming the file (sizes are checked before anything is allocated); a
    missing file raises FileNotFoundError.
    """
    return _read(path, sanitize)[0]


def _read(path, sanitize: bool) -> tuple[np.ndarray, int]:
    p = os.fspath(path)
    if not os.path.exists(p):
        raise FileNotFoundError(f"{p}: no such file")
    try:
        return _core._read_image(p, validate.flag("sanitize", sanitize))
    except RuntimeError as exc:  # the C++ readers' one-line "PATH: what was wrong"
        raise ValueError(str(exc)) from None


class EnvMap:
    """An environment map: texels plus the layout that says which direction each texel sees.

    Attributes:
        data: float32 or float64 array, (H, W, 3), or (6, S, S, 3) for ``"cube_faces"``; used in
        place
            (no copy) by :func:`project_envmap`.
        layout: one of :data:`LAYOUTS` (canonical name).
        path: the file(s) it was read from, or None.
        sanitized: number of texels whose non-finite values were replaced (``sanitize=True``).

    :func:`project_envmap` accepts an EnvMap, a path, six paths, or a bare array (with ``layout=``
    or
    an inferable shape).
    """

    __slots__ = ("data", "layout", "path", "sanitized")

    def __init__(self, data: np.ndarray, layout: str | None = None, path=None, sanitized: int = 0):
        data = np.asarray(data)
        if data.dtype not in (np.float32, np.float64):
            data = data.astype(np.float64)
        self.data = data
        self.layout = _resolve_layout(data, layout, "EnvMap" if path is None else str(path))
        self.path = path
        self.sanitized = int(sanitized)

    @property
    def shape(self) -> tuple[int, ...]:
        return self.data.shape

    def project(self, bands: int, cs_phase: bool = False, **kwargs) -> np.ndarray:
        """Same as ``project_envmap(self, bands, cs_phase=cs_phase)``."""
        return project_envmap(self, bands, cs_phase=cs_phase, **kwargs)

    def texel_directions(self, subsamples: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(directions, solid_angles) of every texel, shaped like the data (see
        envmap_texel_directions)."""
        h, w = _image_hw(self.data, self.layout)
        d, s = envmap_texel_directions(self.layout, w, h, subsamples)
        if self.layout == "cube_faces":
            return d.reshape(self.data.shape), s.reshape(self.data.shape[:3])
        return d, s

    def __repr__(self) -> str:
        return (
            f"EnvMap(layout={self.layout!r}, shape={self.data.shape}, "
            f"dtype={self.data.dtype}, path={self.path!r})"
        )


def _image_hw(data: np.ndarray, layout: str) -> tuple[int, int]:
    if layout == "cube_faces":
        return 6 * data.shape[1], data.shape[1]
    return data.shape[0], data.shape[1]


def _resolve_layout(data: np.ndarray, layout: str | None, what: str) -> str:
    if data.ndim == 4:
        if data.shape[0] != 6 or data.shape[1] != data.shape[2] or data.shape[3] != 3:
            raise ValueError(
                f"{what}: a cube_faces array must have shape (6, S, S, 3), got {data.shape}"
            )
        if layout is not None and _canonical(layout) != "cube_faces":
            raise ValueError(
                f"{what}: a (6, S, S, 3) array is a cube_faces map, not layout={layout!r}"
            )
        return "cube_faces"
    if data.ndim != 3 or data.shape[2] != 3:
        raise ValueError(
            f"{what}: an environment map must have shape (H, W, 3) or (6, S, S, 3), got "
            f"{data.shape}"
        )
    h, w = data.shape[:2]
    if layout is None:
        return _core._infer_layout(w, h, what)
    if _canonical(layout) == "cube_faces":
        raise ValueError(
            f"{what}: layout='cube_faces' needs a (6, S, S, 3) array or six face files, got shape "
            f"{data.shape}"
        )
    return _core._check_layout(layout, w, h, what)


def _canonical(layout: str) -> str:
    return _core._layout_name(layout)


def load_envmap(path, layout: str | None = None, *, sanitize: bool = False) -> EnvMap:
    """Reads an environment map (see :func:`read_image` for formats and errors).

    ``path`` is one file, or a sequence of six files holding the cube faces +x, -x, +y, -y, +z, -z
    (square, equal sizes). ``layout=None`` infers the layout from the shape (module docstring) and
    raises ValueError asking for ``layout=`` when the shape is ambiguous. Returns an :class:`EnvMap`
    whose ``data`` is float32.
    """
    if isinstance(path, (str, bytes, os.PathLike)):
        data, sanitized = _read(path, sanitize)
        return EnvMap(data, layout, path=os.fspath(path), sanitized=sanitized)
    if isinstance(path, Sequence):
        paths = [os.fspath(p) for p in path]
        if len(paths) != 6:
            raise ValueError(
                f"cube faces: expected 6 files (+x, -x, +y, -y, +z, -z), got {len(paths)}"
            )
        if layout is not None and _canonical(layout) != "cube_faces":
            raise ValueError(f"six face files make a cube_faces map, not layout={layout!r}")
        faces, total = [], 0
        for p in paths:
            img, n = _read(p, sanitize)
            if img.shape[0] != img.shape[1]:
                raise ValueError(
                    f"{p}: a cube face must be square, got {img.shape[1]}x{img.shape[0]}"
                )
            if faces and img.shape != faces[0].shape:
                raise ValueError(
                    f"{p}: face size {img.shape[1]}x{img.shape[0]} differs from {paths[0]} "
                    f"({faces[0].shape[1]}x{faces[0].shape[0]})"
                )
            faces.append(img)
            total += n
        return EnvMap(np.stack(faces), "cube_faces", path=tuple(paths), sanitized=total)
    raise TypeError(
        f"path must be a file path or a sequence of six paths, got {type(path).__name__}"
    )


def project_envmap(
    image_or_path,
    bands: int,
    layout: str | None = None,
    cs_phase: bool = False,
    *,
    subsamples: int | None = None,
    threads: int = 0,
) -> np.ndarray:
    """Projects an environment map onto ``bands`` bands of real orthonormal SH.

    ``image_or_path``: an :class:`EnvMap`, a path, six cube-face paths, or an array (H, W, 3) /
    (6, S, S, 3), float32 or float64 (used in place when C-contiguous). ``layout`` overrides or
    supplies
    the layout (ignored for an EnvMap, which has one). ``cs_phase=False`` (cgaprt's default) gives
    coefficients without the Condon-Shortley phase; True gives them with it.

    Returns (bands^2, 3) float64 in l(l+1)+m order: c_i = sum over texels of L_t times the integral
    of
    Y_i over the texel (exact solid angles; module docstring). ``subsamples`` is the number of
    Gauss-Legendre nodes per texel side; None picks the smallest k >= 2 with
    (bands h)^(2k) / (2k)! <= 1e-6 for texels of angular size h (2 for 512 x 256 maps and larger at
    3 bands); 1 is the centre direction times the exact solid angle. The result does not depend on
    ``threads`` (0 = all cores).
    """
    if isinstance(image_or_path, EnvMap):
        env = image_or_path
    elif isinstance(image_or_path, np.ndarray):
        env = EnvMap(image_or_path, layout)
    else:
        env = load_envmap(image_or_path, layout)
    bands, cs_phase, threads = (
        validate.bands(bands),
        validate.flag("cs_phase", cs_phase),
        validate.threads(threads),
    )
    k = (
        0
        if subsamples is None
        else validate.integer(
            "subsamples", subsamples, 1, 8, " Gauss-Legendre nodes per texel side, or None"
        )
    )
    return _core._project_envmap(env.data, env.layout, bands, cs_phase, k, threads)


def envmap_texel_directions(
    layout: str, width: int, height: int, subsamples: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Texel-centre directions (height, width, 3) and exact texel solid angles (height, width) of a
    width x height image in ``layout`` (for cube_faces: width = S, height = 6 S, faces stacked in
    order).
    Unused texels (outside the probe's disc, the cross's empty blocks) have direction 0 and solid
    angle
    0; probe texels cut by the rim take the direction of their centre pulled onto the rim. The solid
    angles sum to 4 pi (``subsamples`` only matters for the probe's interior texels). Useful to
    render
    an analytic function into a map: ``f(dirs)``.
    """
    k = 0 if subsamples is None else int(subsamples)
    return _core._envmap_texel_geometry(layout, int(width), int(height), k)
