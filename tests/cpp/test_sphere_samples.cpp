#include <gtest/gtest.h>

#include <cmath>

#include "cgaprt/prt/sphere_samples.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;
double integrate(const cgaprt::SphereSamples& s, double (*f)(double, double, double)) {
  double acc = 0;
  for (std::size_t i = 0; i < s.size(); ++i) acc += s.weight[i] * f(s.x[i], s.y[i], s.z[i]);
  return acc;
}
}  // namespace

TEST(SphereSamples, ExactCountsUnitDirectionsAndTotalWeight) {
  for (std::size_t n : {1u, 7u, 1000u, 1023u}) {
    for (const auto& s : {cgaprt::stratified_sphere_samples(n, 3), cgaprt::quadrature_sphere_samples(n)}) {
      ASSERT_EQ(s.size(), n);
      double w = 0;
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR(s.x[i] * s.x[i] + s.y[i] * s.y[i] + s.z[i] * s.z[i], 1.0, 1e-12);
        w += s.weight[i];
      }
      EXPECT_NEAR(w, 4 * kPi, 1e-9);
    }
  }
}

TEST(SphereSamples, QuadratureIntegratesPolynomialsExactly) {
  const auto s = cgaprt::quadrature_sphere_samples(2000);
  // integral of z^4 over the sphere = 4 pi / 5; of x^2 y^2 = 4 pi / 15.
  EXPECT_NEAR(integrate(s, [](double, double, double z) { return z * z * z * z; }), 4 * kPi / 5, 1e-12);
  EXPECT_NEAR(integrate(s, [](double x, double y, double) { return x * x * y * y; }), 4 * kPi / 15, 1e-12);
}

TEST(SphereSamples, StratifiedIsSeededAndUnbiased) {
  const auto a = cgaprt::stratified_sphere_samples(4096, 1), b = cgaprt::stratified_sphere_samples(4096, 1),
             c = cgaprt::stratified_sphere_samples(4096, 2);
  EXPECT_EQ(a.x, b.x);
  EXPECT_NE(a.x, c.x);
  // Plain Monte Carlo has a standard error of ~0.06 here (4pi std(z^2)/sqrt(N)); strata cut it ~20x.
  EXPECT_NEAR(integrate(a, [](double, double, double z) { return z * z; }), 4 * kPi / 3, 6e-3);
}

TEST(SphereSamples, RejectsZeroSamples) {
  EXPECT_THROW(cgaprt::stratified_sphere_samples(0, 0), std::invalid_argument);
  EXPECT_THROW(cgaprt::quadrature_sphere_samples(0), std::invalid_argument);
}
