// File: tests/cpp/test_rotor.cpp
// Purpose: cgaprt::Rotor against closed-form rotations, group laws, round trips and error handling.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "cgaprt/rotation/rotor.hpp"

namespace {
using cgaprt::Rotord;
using cgaprt::Rotorf;
constexpr double kPi = 3.14159265358979323846;

Rotord random_rotor(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Rotord::from_quaternion(g(rng), g(rng), g(rng), g(rng));
}

// Same rotation (R and -R are): |<a, b>| = 1.
void expect_same_rotation(const Rotord& a, const Rotord& b, double tol) {
  EXPECT_NEAR(std::fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z), 1.0, tol);
}

void expect_matrix_near(const std::array<double, 9>& a, const std::array<double, 9>& b, double tol) {
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(a[i], b[i], tol) << "entry " << i;
}
}  // namespace

TEST(Rotor, AxisAngleMatchesClosedFormMatrices) {
  const double t = 0.7, c = std::cos(t), s = std::sin(t);
  // Right-handed, counter-clockwise: about z, x goes to (c, s, 0).
  expect_matrix_near(Rotord::from_axis_angle({0, 0, 1}, t).matrix(), {c, -s, 0, s, c, 0, 0, 0, 1}, 1e-15);
  expect_matrix_near(Rotord::from_axis_angle({1, 0, 0}, t).matrix(), {1, 0, 0, 0, c, -s, 0, s, c}, 1e-15);
  expect_matrix_near(Rotord::from_axis_angle({0, 2, 0}, t).matrix(), {c, 0, s, 0, 1, 0, -s, 0, c}, 1e-15);
  // Component reading R = w - x e23 - y e31 - z e12: about +z by t is (cos t/2, 0, 0, sin t/2).
  const auto r = Rotord::from_axis_angle({0, 0, 5}, t);
  EXPECT_NEAR(r.w, std::cos(t / 2), 1e-16);
  EXPECT_NEAR(r.z, std::sin(t / 2), 1e-16);
}

TEST(Rotor, MatrixIsOrthonormalAndApplyAgrees) {
  std::mt19937_64 rng(1);
  for (int k = 0; k < 100; ++k) {
    const auto r = random_rotor(rng);
    const auto m = r.matrix();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double d = m[0 + i] * m[0 + j] + m[3 + i] * m[3 + j] + m[6 + i] * m[6 + j];
        EXPECT_NEAR(d, i == j ? 1.0 : 0.0, 1e-14);
      }
    const auto v = r.apply({1, 2, 3});
    EXPECT_NEAR(v[0], m[0] + 2 * m[1] + 3 * m[2], 1e-14);
  }
}

TEST(Rotor, CompositionAppliesRightOperandFirst) {
  const auto rx = Rotord::from_axis_angle({1, 0, 0}, kPi / 2), rz = Rotord::from_axis_angle({0, 0, 1}, kPi / 2);
  // rz * rx: x-rotation first maps y to z; z-rotation then leaves z. So y -> z.
  const auto v = (rz * rx).apply({0, 1, 0});
  EXPECT_NEAR(v[0], 0, 1e-15);
  EXPECT_NEAR(v[1], 0, 1e-15);
  EXPECT_NEAR(v[2], 1, 1e-15);
  std::mt19937_64 rng(2);
  for (int k = 0; k < 50; ++k) {
    const auto a = random_rotor(rng), b = random_rotor(rng);
    const auto p = (a * b).apply({0.3, -0.4, 0.5});
    const auto q = a.apply(b.apply({0.3, -0.4, 0.5}));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], q[i], 1e-14);
    expect_same_rotation(a * a.inverse(), Rotord::identity(), 1e-15);
  }
}

TEST(Rotor, EulerXyzIsExtrinsic) {
  const double ax = 0.3, ay = -1.1, az = 2.0;
  const auto e = Rotord::from_euler_xyz(ax, ay, az);
  const auto ref = Rotord::from_axis_angle({0, 0, 1}, az) * Rotord::from_axis_angle({0, 1, 0}, ay) *
                   Rotord::from_axis_angle({1, 0, 0}, ax);
  expect_same_rotation(e, ref, 1e-15);
  // Known value (scipy Rotation.from_euler("xyz", [0.3, -1.1, 2.0]).as_quat(), scalar last).
  expect_same_rotation(e, Rotord::from_quaternion(0.389721891593, 0.503721700657, -0.172034837243, 0.751521995869),
                       1e-9);
}

TEST(Rotor, FromMatrixRoundTrip) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 200; ++k) {
    const auto r = random_rotor(rng);
    const auto m = r.matrix();
    expect_same_rotation(Rotord::from_matrix(m.data()), r, 1e-14);
  }
  // Half turns (trace -1) exercise the non-w branches.
  for (auto axis : {std::array<double, 3>{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 1}}) {
    const auto r = Rotord::from_axis_angle(axis, kPi);
    expect_same_rotation(Rotord::from_matrix(r.matrix().data()), r, 1e-14);
  }
  const double reflection[9] = {-1, 0, 0, 0, 1, 0, 0, 0, 1}, skew[9] = {1, 0.1, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_THROW(Rotord::from_matrix(reflection), std::invalid_argument);
  EXPECT_THROW(Rotord::from_matrix(skew), std::invalid_argument);
}

TEST(Rotor, FromTwoVectorsMapsAToB) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g;
  auto check = [](std::array<double, 3> a, std::array<double, 3> b, double tol) {
    const auto v = Rotord::from_two_vectors(a, b).apply(a);
    const double na = std::hypot(a[0], a[1], a[2]), nb = std::hypot(b[0], b[1], b[2]);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[i] / na, b[i] / nb, tol);
  };
  for (int k = 0; k < 100; ++k) check({g(rng), g(rng), g(rng)}, {g(rng), g(rng), g(rng)}, 1e-14);
  check({1, 0, 0}, {-1, 0, 0}, 1e-15);
  check({0, 0, 2}, {0, 0, -3}, 1e-15);
  check({1, 2, 3}, {-1, -2, -3}, 1e-15);
  check({1, 2, 3}, {-1, -2, -3 + 1e-9}, 1e-14);  // nearly antiparallel
  check({1, 2, 3}, {1, 2, 3}, 1e-15);
}

TEST(Rotor, SlerpEndpointsAndGeodesic) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) {
    const auto a = random_rotor(rng), b = random_rotor(rng);
    expect_same_rotation(Rotord::slerp(a, b, 0), a, 1e-14);
    expect_same_rotation(Rotord::slerp(a, b, 1), b, 1e-14);
    // Constant angular speed: the angle from a to slerp(t) is t times the angle from a to b.
    auto angle = [](const Rotord& p, const Rotord& q) {
      return 2 * std::acos(std::fmin(1.0, std::fabs(p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z)));
    };
    EXPECT_NEAR(angle(a, Rotord::slerp(a, b, 0.3)), 0.3 * angle(a, b), 1e-12);
  }
}

TEST(Rotor, RejectsZeroAndNonFiniteNormalisesTheRest) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Rotord::from_quaternion(0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(Rotord::from_quaternion(nan, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(Rotord::from_quaternion(1, inf, 0, 0), std::invalid_argument);
  EXPECT_THROW(Rotord::from_axis_angle({0, 0, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(Rotord::from_axis_angle({0, 0, 1}, nan), std::invalid_argument);
  EXPECT_THROW(Rotord::from_two_vectors({0, 0, 0}, {1, 0, 0}), std::invalid_argument);
  const auto r = Rotord::from_quaternion(2, 0, 0, 2);
  EXPECT_NEAR(r.w, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(r.z, std::sqrt(0.5), 1e-15);
  const auto big = Rotord::from_quaternion(1e300, 1e300, 0, 0);  // no overflow when normalising
  EXPECT_NEAR(big.w, std::sqrt(0.5), 1e-15);
  const auto f = Rotorf::from_quaternion(0, 3, 4, 0);
  EXPECT_NEAR(f.x, 0.6f, 1e-7f);
}
