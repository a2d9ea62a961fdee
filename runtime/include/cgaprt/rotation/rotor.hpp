// File: runtime/include/cgaprt/rotation/rotor.hpp
// Purpose: the rotor type every rotation API of cgaprt takes (header-only, float or double).
//
// Convention (README.md, "Conventions" and "The paper, checked"):
//   components (w, x, y, z) mean the even multivector R = w - x e23 - y e31 - z e12 of G(3)
//   (the same rotor in G(4,1)), applied to a vector as v' = R v ~R. With that reading the rotor
//   IS the unit quaternion w + x i + y j + z k (i = -e23, j = -e31, k = -e12 is an algebra
//   isomorphism), i.e. scipy's Rotation.from_quat([x, y, z, w]). The paper prints rotors as
//   [a, b, c, d] = (w, x, y, z).
//   A rotation by angle t (right-handed, counter-clockwise looking down the axis) about the unit
//   axis n is R = cos(t/2) - sin(t/2) n I3, i.e. (cos(t/2), sin(t/2) n).
//   Composition: (R1 * R2) applies R2 first, then R1 (geometric / quaternion product).
//   Matrices are 3x3 row-major, acting on column vectors: v' = M v.
// Every constructor rejects zero and non-finite input (std::invalid_argument) and normalises a
// non-unit rotor, so a Rotor is always a unit rotor.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace cgaprt {

template <class T>
struct Rotor {
  static_assert(std::is_floating_point_v<T>, "Rotor<T> needs a floating-point T");
  T w = 1, x = 0, y = 0, z = 0;  // always unit length (see the constructors)

  static Rotor identity() { return Rotor{}; }

  // (w, x, y, z) as above; normalised. Throws for zero or non-finite components.
  static Rotor from_quaternion(T w, T x, T y, T z) {
    if (!(std::isfinite(w) && std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
      throw std::invalid_argument("rotor: components (w, x, y, z) must be finite");
    // Scale before squaring so huge/tiny components neither overflow nor underflow.
    const T s = std::fmax(std::fmax(std::fabs(w), std::fabs(x)), std::fmax(std::fabs(y), std::fabs(z)));
    if (!(s > 0)) throw std::invalid_argument("rotor: all components are zero (a zero rotor is not a rotation)");
    w /= s;
    x /= s;
    y /= s;
    z /= s;
    const T n = std::sqrt(w * w + x * x + y * y + z * z);
    Rotor r;
    r.w = w / n;
    r.x = x / n;
    r.y = y / n;
    r.z = z / n;
    return r;
  }
  static Rotor from_array(const T q[4]) { return from_quaternion(q[0], q[1], q[2], q[3]); }

  // Rotation by `radians` about `axis` (any non-zero length; normalised here).
  static Rotor from_axis_angle(const std::array<T, 3>& axis, T radians) {
    if (!std::isfinite(radians)) throw std::invalid_argument("rotor: angle must be finite");
    const T n = norm3(axis, "rotor: axis");
    const T s = std::sin(radians / 2) / n;
    return from_quaternion(std::cos(radians / 2), s * axis[0], s * axis[1], s * axis[2]);
  }

  // Extrinsic x-y-z Euler angles (fixed axes, as the paper's tables): rotate about x by rx, then
  // about the fixed y by ry, then about the fixed z by rz. Equals Rz * Ry * Rx, and scipy's
  // Rotation.from_euler("xyz", [rx, ry, rz]) (lower case = extrinsic).
  static Rotor from_euler_xyz(T rx, T ry, T rz) {
    return from_axis_angle({0, 0, 1}, rz) * from_axis_angle({0, 1, 0}, ry) * from_axis_angle({1, 0, 0}, rx);
  }

  // From a proper rotation matrix (row-major m[9]). The matrix must be orthonormal with det +1 to
  // within `tolerance` (max abs entry of M^T M - I and |det - 1|); Shepperd's method picks the
  // best-conditioned of the four quaternion formulas.
  static Rotor from_matrix(const T m[9], T tolerance = T(1e-4)) {
    for (int i = 0; i < 9; ++i)
      if (!std::isfinite(m[i])) throw std::invalid_argument("rotor: matrix entries must be finite");
    T err = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        T d = m[0 * 3 + i] * m[0 * 3 + j] + m[1 * 3 + i] * m[1 * 3 + j] + m[2 * 3 + i] * m[2 * 3 + j];
        err = std::fmax(err, std::fabs(d - (i == j ? T(1) : T(0))));
      }
    const T det =
        m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
    if (err > tolerance)
      throw std::invalid_argument("rotor: matrix is not orthonormal (max |M^T M - I| = " + std::to_string(err) + ")");
    if (std::fabs(det - 1) > tolerance)
      throw std::invalid_argument("rotor: matrix has determinant " + std::to_string(det) +
                                  " (a reflection or not a rotation; need +1)");
    const T tr = m[0] + m[4] + m[8];
    if (tr >= m[0] && tr >= m[4] && tr >= m[8]) {
      const T s = std::sqrt(1 + tr) * 2;  // 4w
      return from_quaternion(s / 4, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s);
    }
    if (m[0] >= m[4] && m[0] >= m[8]) {
      const T s = std::sqrt(1 + m[0] - m[4] - m[8]) * 2;  // 4x
      return from_quaternion((m[7] - m[5]) / s, s / 4, (m[1] + m[3]) / s, (m[2] + m[6]) / s);
    }
    if (m[4] >= m[8]) {
      const T s = std::sqrt(1 + m[4] - m[0] - m[8]) * 2;  // 4y
      return from_quaternion((m[2] - m[6]) / s, (m[1] + m[3]) / s, s / 4, (m[5] + m[7]) / s);
    }
    const T s = std::sqrt(1 + m[8] - m[0] - m[4]) * 2;  // 4z
    return from_quaternion((m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, s / 4);
  }

  // The shortest-arc rotor taking direction a to direction b (any non-zero lengths). For
  // antiparallel a, b the axis is not unique: a half turn about an axis perpendicular to a is
  // returned (the coordinate axis least aligned with a, crossed with a).
  static Rotor from_two_vectors(const std::array<T, 3>& a, const std::array<T, 3>& b) {
    const T na = norm3(a, "rotor: first vector"), nb = norm3(b, "rotor: second vector");
    const std::array<T, 3> u{a[0] / na, a[1] / na, a[2] / na}, v{b[0] / nb, b[1] / nb, b[2] / nb};
    // Half-way quaternion (1 + u.v, u x v), with 1 + u.v = |u + v|^2 / 2 and u x v = u x (u + v):
    // both keep full relative accuracy as v approaches -u.
    const std::array<T, 3> h{u[0] + v[0], u[1] + v[1], u[2] + v[2]};
    const T hh = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    constexpr T eps = std::numeric_limits<T>::epsilon();
    if (hh > 16 * eps * eps) {
      const std::array<T, 3> c = cross(u, h);
      return from_quaternion(hh / 2, c[0], c[1], c[2]);
    }
    const T ax = std::fabs(u[0]), ay = std::fabs(u[1]), az = std::fabs(u[2]);
    std::array<T, 3> e{0, 0, 0};
    e[(ax <= ay && ax <= az) ? 0 : (ay <= az ? 1 : 2)] = 1;
    const std::array<T, 3> p = cross(u, e);
    return from_quaternion(0, p[0], p[1], p[2]);
  }

  // Geometric (= quaternion) product: (*this * o) applies o first.
  Rotor operator*(const Rotor& o) const {
    return from_quaternion(w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
                           w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w);
  }
  // Reverse ~R (= inverse of a unit rotor, = quaternion conjugate).
  Rotor inverse() const {
    Rotor r;
    r.w = w;
    r.x = -x;
    r.y = -y;
    r.z = -z;
    return r;
  }
  Rotor normalised() const { return from_quaternion(w, x, y, z); }

  // Spherical linear interpolation along the shorter arc (R and -R are the same rotation, so b is
  // negated when a.b < 0): t = 0 gives a, t = 1 gives b (up to sign).
  static Rotor slerp(const Rotor& a, Rotor b, T t) {
    if (!std::isfinite(t)) throw std::invalid_argument("rotor slerp: t must be finite");
    T d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    if (d < 0) {
      b.w = -b.w;
      b.x = -b.x;
      b.y = -b.y;
      b.z = -b.z;
      d = -d;
    }
    T ka = 1 - t, kb = t;
    if (d < T(1) - T(16) * std::numeric_limits<T>::epsilon()) {  // else nearly equal: lerp is exact enough
      const T theta = std::acos(std::fmin(d, T(1)));
      const T s = std::sin(theta);
      ka = std::sin((1 - t) * theta) / s;
      kb = std::sin(t * theta) / s;
    }
    return from_quaternion(ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z);
  }

  // The rotation matrix of v -> R v ~R, row-major, acting on column vectors.
  void matrix(T m[9]) const {
    const T xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
    m[0] = 1 - 2 * (yy + zz);
    m[1] = 2 * (xy - wz);
    m[2] = 2 * (xz + wy);
    m[3] = 2 * (xy + wz);
    m[4] = 1 - 2 * (xx + zz);
    m[5] = 2 * (yz - wx);
    m[6] = 2 * (xz - wy);
    m[7] = 2 * (yz + wx);
    m[8] = 1 - 2 * (xx + yy);
  }
  std::array<T, 9> matrix() const {
    std::array<T, 9> m;
    matrix(m.data());
    return m;
  }
  // R v ~R.
  std::array<T, 3> apply(const std::array<T, 3>& v) const {
    const auto m = matrix();
    return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
            m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
  }
  std::array<T, 4> as_array() const { return {w, x, y, z}; }
  void to_array(T q[4]) const {
    q[0] = w;
    q[1] = x;
    q[2] = y;
    q[3] = z;
  }

 private:
  static T norm3(const std::array<T, 3>& v, const char* what) {
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      throw std::invalid_argument(std::string(what) + " must be finite");
    const T n = std::hypot(v[0], v[1], v[2]);
    if (!(n > 0)) throw std::invalid_argument(std::string(what) + " must be non-zero");
    return n;
  }
  static std::array<T, 3> cross(const std::array<T, 3>& a, const std::array<T, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
};

using Rotord = Rotor<double>;
using Rotorf = Rotor<float>;

}  // namespace cgaprt
