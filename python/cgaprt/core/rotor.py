"""Rotors: the 4-number rotations every cgaprt rotation API takes (numpy, float64).

Convention (shared with runtime/include/cgaprt/rotation/rotor.hpp; see the paper notes):

- Components (w, x, y, z) mean the rotor R = w - x e23 - y e31 - z e12 of G(3) (and of the
  conformal algebra G(4,1)), applied to a vector as v' = R v ~R. That is the unit quaternion
  w + x i + y j + z k, i.e. ``scipy.spatial.transform.Rotation.from_quat([x, y, z, w])``
  (scipy puts the scalar last). The paper prints rotors as [a, b, c, d] = (w, x, y, z).
- A rotation by angle t about the unit axis n (right-handed: counter-clockwise looking down n)
  is R = cos(t/2) - sin(t/2) n I3, the components (cos(t/2), sin(t/2) n).
- Composition: ``(r1 * r2)`` applies r2 first, then r1.
- Matrices are 3x3 and act on column vectors, v' = M v.
- A Rotor is always unit: constructors normalise, and reject zero or non-finite input with a
  ValueError naming the argument. R and -R are the same rotation.
"""

from __future__ import annotations

import numpy as np

__all__ = ["Rotor", "as_rotor_array", "rotor_components"]


def _vector3(v, name: str) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64)
    if a.shape != (3,):
        raise ValueError(f"{name} must be a 3-vector, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a}")
    scale = float(np.max(np.abs(a)))
    if scale == 0:
        raise ValueError(f"{name} must be non-zero")
    a = a / scale  # the largest component 1: the norm neither overflows (1e308) nor underflows
    return a / np.linalg.norm(a)


def _finite_scalar(v, name: str) -> float:
    a = np.asarray(v, dtype=np.float64)
    if a.shape != ():
        raise ValueError(f"{name} must be a scalar, got shape {a.shape}")
    if not np.isfinite(a):
        raise ValueError(f"{name} must be finite, got {float(a)}")
    return float(a)


def _normalise_rows(q: np.ndarray, name: str) -> np.ndarray:
    """Normalise (..., 4) rotor components; ValueError for zero or non-finite rows."""
    if not np.all(np.isfinite(q)):
        bad = np.argwhere(~np.all(np.isfinite(q.reshape(-1, 4)), axis=1)).ravel()
        raise ValueError(
            f"{name}: rotor components must be finite (non-finite rotor at index "
            f"{bad[:5].tolist()})"
        )
    # Scale by the largest component first so huge or tiny rotors neither overflow nor underflow.
    scale = np.max(np.abs(q), axis=-1, keepdims=True)
    if np.any(scale == 0):
        bad = np.argwhere(scale.reshape(-1) == 0).ravel()
        raise ValueError(
            f"{name}: a zero rotor is not a rotation (zero rotor at index {bad[:5].tolist()})"
        )
    q = q / scale
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def rotor_components(rotor, name: str = "rotor") -> np.ndarray:
    """A `Rotor`, a (4,) or an (N, 4) array-like of (w, x, y, z) -> its components, NOT normalised:
    float32 and float64 kept (no copy), other real types as float64. Shape and dtype are checked
    here; finiteness and zero rotors where they are used (the C++ rotation checks them in its own
    pass, cgaprt.rotate; `as_rotor_array` here)."""
    if isinstance(rotor, Rotor):
        return rotor.as_array()
    q = np.asarray(rotor)
    if q.dtype == object or not (
        np.issubdtype(q.dtype, np.floating) or np.issubdtype(q.dtype, np.integer)
    ):
        raise ValueError(
            f"{name} must be a Rotor or a real (4,) / (N, 4) array of (w, x, y, z), got dtype "
            f"{q.dtype}"
        )
    if q.ndim not in (1, 2) or q.shape[-1] != 4:
        raise ValueError(
            f"{name} must be a Rotor or a (4,) / (N, 4) array of (w, x, y, z), got shape {q.shape}"
        )
    return q if q.dtype in (np.float32, np.float64) else q.astype(np.float64)


def as_rotor_array(rotor, name: str = "rotor") -> np.ndarray:
    """A `Rotor`, a (4,) or an (N, 4) array-like of (w, x, y, z) -> normalised float64 (4,) or (N,
    4)."""
    return _normalise_rows(rotor_components(rotor, name).astype(np.float64), name)


class Rotor:
    """A unit rotor R = w - x e23 - y e31 - z e12 (= the quaternion (w, x, y, z)); see the module
    doc."""

    __slots__ = ("_q",)

    def __init__(self, w=1.0, x=0.0, y=0.0, z=0.0):
        q = np.array(
            [
                _finite_scalar(w, "w"),
                _finite_scalar(x, "x"),
                _finite_scalar(y, "y"),
                _finite_scalar(z, "z"),
            ]
        )
        self._q = _normalise_rows(q, "Rotor")
        self._q.setflags(write=False)

    # ----- constructors
    @classmethod
    def identity(cls) -> Rotor:
        return cls(1.0, 0.0, 0.0, 0.0)

    @classmethod
    def from_quaternion(cls, w, x, y, z) -> Rotor:
        """Scalar first: (w, x, y, z). Normalised."""
        return cls(w, x, y, z)

    @classmethod
    def from_array(cls, q) -> Rotor:
        """From a (4,) array-like (w, x, y, z)."""
        a = np.asarray(q, dtype=np.float64)
        if a.shape != (4,):
            raise ValueError(f"rotor must be a (4,) array of (w, x, y, z), got shape {a.shape}")
        return cls(*a)

    @classmethod
    def from_axis_angle(cls, axis, angle, degrees: bool = False) -> Rotor:
        """Rotation by `angle` about `axis` (any non-zero length), right-handed. The angle is in
        radians, or in degrees with degrees=True (what `--axis-angle X,Y,Z,DEG` takes on the command
        line); cgaprt/core/conventions.py says which unit each API uses."""
        n = _vector3(axis, "axis")
        t = _finite_scalar(angle, "angle (degrees)" if degrees else "angle (radians)")
        if degrees:
            t = np.radians(t)
        s = np.sin(t / 2)
        return cls(np.cos(t / 2), s * n[0], s * n[1], s * n[2])

    @classmethod
    def from_euler_xyz(cls, rx, ry, rz, degrees: bool = False) -> Rotor:
        """Extrinsic x-y-z angles (fixed axes, as the paper's tables): about x by rx, then about the
        fixed y by ry, then the fixed z by rz. = Rz * Ry * Rx = scipy's from_euler("xyz", ...)."""
        k = np.pi / 180 if degrees else 1.0
        ex = cls.from_axis_angle((1, 0, 0), _finite_scalar(rx, "rx") * k)
        ey = cls.from_axis_angle((0, 1, 0), _finite_scalar(ry, "ry") * k)
        ez = cls.from_axis_angle((0, 0, 1), _finite_scalar(rz, "rz") * k)
        return ez * ey * ex

    @classmethod
    def from_matrix(cls, m, tolerance: float = 1e-4) -> Rotor:
        """From a proper rotation matrix (3x3, acting on column vectors). It must be orthonormal
        with
        determinant +1 to within `tolerance` (max |M^T M - I| and |det M - 1|)."""
        a = np.asarray(m, dtype=np.float64)
        if a.shape != (3, 3):
            raise ValueError(f"matrix must have shape (3, 3), got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("matrix entries must be finite")
        err = np.max(np.abs(a.T @ a - np.eye(3)))
        if err > tolerance:
            raise ValueError(
                f"matrix is not orthonormal (max |M^T M - I| = {err:.3g} > {tolerance})"
            )
        det = np.linalg.det(a)
        if abs(det - 1) > tolerance:
            raise ValueError(
                f"matrix has determinant {det:.6g}; a rotation needs +1 (reflections are not "
                "rotors)"
            )
        tr = np.trace(a)
        # Shepperd: use the largest of 4w^2, 4x^2, 4y^2, 4z^2 as the pivot (no cancellation).
        if tr >= a[0, 0] and tr >= a[1, 1] and tr >= a[2, 2]:
            s = 2 * np.sqrt(1 + tr)
            q = (s / 4, (a[2, 1] - a[1, 2]) / s, (a[0, 2] - a[2, 0]) / s, (a[1, 0] - a[0, 1]) / s)
        elif a[0, 0] >= a[1, 1] and a[0, 0] >= a[2, 2]:
            s = 2 * np.sqrt(1 + a[0, 0] - a[1, 1] - a[2, 2])
            q = ((a[2, 1] - a[1, 2]) / s, s / 4, (a[0, 1] + a[1, 0]) / s, (a[0, 2] + a[2, 0]) / s)
        elif a[1, 1] >= a[2, 2]:
            s = 2 * np.sqrt(1 + a[1, 1] - a[0, 0] - a[2, 2])
            q = ((a[0, 2] - a[2, 0]) / s, (a[0, 1] + a[1, 0]) / s, s / 4, (a[1, 2] + a[2, 1]) / s)
        else:
            s = 2 * np.sqrt(1 + a[2, 2] - a[0, 0] - a[1, 1])
            q = ((a[1, 0] - a[0, 1]) / s, (a[0, 2] + a[2, 0]) / s, (a[1, 2] + a[2, 1]) / s, s / 4)
        return cls(*q)

    @classmethod
    def from_two_vectors(cls, a, b) -> Rotor:
        """The shortest-arc rotation taking the direction of `a` to that of `b`. For antiparallel
        vectors the axis is not unique: a half turn about (a x e), e the coordinate axis least
        aligned with a, is returned."""
        u, v = _vector3(a, "a"), _vector3(b, "b")
        h = u + v  # 1 + u.v = |u + v|^2 / 2 and u x v = u x (u + v): accurate near v = -u
        hh = float(h @ h)
        if hh > 16 * np.finfo(np.float64).eps ** 2:
            c = np.cross(u, h)
            return cls(hh / 2, *c)
        e = np.zeros(3)
        e[int(np.argmin(np.abs(u)))] = 1.0
        return cls(0.0, *np.cross(u, e))

    # ----- algebra
    def __mul__(self, other: Rotor) -> Rotor:
        """Geometric (= quaternion) product; (self * other) applies `other` first."""
        if not isinstance(other, Rotor):
            return NotImplemented
        w1, x1, y1, z1 = self._q
        w2, x2, y2, z2 = other._q
        return Rotor(
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        )

    def inverse(self) -> Rotor:
        """The reverse ~R (the inverse of a unit rotor, the quaternion conjugate)."""
        w, x, y, z = self._q
        return Rotor(w, -x, -y, -z)

    def normalised(self) -> Rotor:
        """A copy (a Rotor is always unit; kept for API symmetry with the C++ type)."""
        return Rotor(*self._q)

    def slerp(self, other: Rotor, t) -> Rotor:
        """Spherical linear interpolation along the shorter arc from self (t = 0) to other (t =
        1)."""
        if not isinstance(other, Rotor):
            raise ValueError(f"other must be a Rotor, got {type(other).__name__}")
        t = _finite_scalar(t, "t")
        a, b = self._q, other._q
        d = float(a @ b)
        if d < 0:  # R and -R are the same rotation: take the short way
            b, d = -b, -d
        if d > 1 - 16 * np.finfo(np.float64).eps:
            return Rotor(*((1 - t) * a + t * b))
        theta = np.arccos(min(d, 1.0))
        s = np.sin(theta)
        return Rotor(*((np.sin((1 - t) * theta) / s) * a + (np.sin(t * theta) / s) * b))

    # ----- views
    def matrix(self) -> np.ndarray:
        """The (3, 3) float64 matrix of v -> R v ~R (acting on column vectors)."""
        w, x, y, z = self._q
        return np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
            ]
        )

    def apply(self, v) -> np.ndarray:
        """Rotate vectors: (3,) or (..., 3) -> same shape, R v ~R."""
        a = np.asarray(v, dtype=np.float64)
        if a.shape[-1:] != (3,):
            raise ValueError(f"v must have shape (3,) or (..., 3), got {a.shape}")
        return a @ self.matrix().T

    def as_array(self) -> np.ndarray:
        """(w, x, y, z) as a new float64 (4,) array."""
        return self._q.copy()

    @property
    def w(self) -> float:
        return float(self._q[0])

    @property
    def x(self) -> float:
        return float(self._q[1])

    @property
    def y(self) -> float:
        return float(self._q[2])

    @property
    def z(self) -> float:
        return float(self._q[3])

    def angle(self) -> float:
        """Rotation angle in [0, pi]."""
        return float(2 * np.arctan2(np.linalg.norm(self._q[1:]), abs(self._q[0])))

    def __repr__(self) -> str:
        w, x, y, z = self._q
        return f"Rotor(w={w:.9g}, x={x:.9g}, y={y:.9g}, z={z:.9g})"
