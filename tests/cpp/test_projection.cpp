// File: tests/cpp/test_projection.cpp
// Purpose: function projection and irradiance in C++: Green 2003's light, orthonormality, A_l against
// the projection of the clamped cosine, determinism across thread counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cgaprt/prt/irradiance.hpp"
#include "cgaprt/prt/projection.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;

// The paper's light (equation 29 as corrected in the README ("The paper, checked")), z-up.
void paper_light(std::size_t n, const double* x, const double* y, const double* z, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = std::acos(std::clamp(z[i], -1.0, 1.0)), phi = std::atan2(y[i], x[i]);
    out[i] =
        std::max(0.0, 5 * std::cos(theta) - 4) + std::max(0.0, -4 * std::sin(theta - kPi) * std::cos(phi - 2.5) - 3);
  }
}
}  // namespace

TEST(Projection, GreensLightQuadrature) {
  const double green[9] = {0.398802, -0.210524, 0.286532, 0.281817, -0.314993, 0, 0.131378, 0, 0.093179};
  const auto c = cgaprt::project_function(paper_light, 1, 3, cgaprt::ProjectionMethod::quadrature, 1000000, 0, true);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(c[i], green[i], 1e-5) << i;
}

TEST(Projection, MonteCarloIsSeededAndThreadIndependent) {
  using cgaprt::ProjectionMethod;
  const auto a = cgaprt::project_function(paper_light, 1, 4, ProjectionMethod::montecarlo, 30000, 5, false, 1);
  const auto b = cgaprt::project_function(paper_light, 1, 4, ProjectionMethod::montecarlo, 30000, 5, false, 2);
  const auto c = cgaprt::project_function(paper_light, 1, 4, ProjectionMethod::montecarlo, 30000, 6, false, 2);
  ASSERT_EQ(a.size(), 16u);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i], b[i]);
    differs = differs || a[i] != c[i];
  }
  EXPECT_TRUE(differs);
}

TEST(Projection, ClampedCosineGivesTheCosineLobe) {
  // Funk-Hecke: integral of max(0, z) Y_l0 = A_l * Y_l0(+z) = A_l sqrt((2l+1)/(4 pi)).
  auto f = [](std::size_t n, const double*, const double*, const double* z, double* out) {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::max(0.0, z[i]);
  };
  const int bands = 7;
  const auto c = cgaprt::project_function(f, 1, bands, cgaprt::ProjectionMethod::quadrature, 2000000, 0, false);
  for (int l = 0; l < bands; ++l) {
    EXPECT_NEAR(c[std::size_t(l * (l + 1))], cgaprt::cosine_lobe(l) * std::sqrt((2 * l + 1) / (4 * kPi)), 2e-6) << l;
    for (int m = -l; m <= l; ++m)
      if (m != 0) EXPECT_NEAR(c[std::size_t(l * (l + 1) + m)], 0.0, 1e-9);
  }
}

TEST(Irradiance, ClosedFormAndWindows) {
  EXPECT_DOUBLE_EQ(cgaprt::cosine_lobe(0), kPi);
  EXPECT_DOUBLE_EQ(cgaprt::cosine_lobe(1), 2 * kPi / 3);
  EXPECT_NEAR(cgaprt::cosine_lobe(2), kPi / 4, 1e-15);
  EXPECT_EQ(cgaprt::cosine_lobe(3), 0.0);
  EXPECT_NEAR(cgaprt::cosine_lobe(4), -kPi / 24, 1e-15);
  EXPECT_THROW(cgaprt::cosine_lobe(-1), std::invalid_argument);
  const auto h = cgaprt::sh_window(cgaprt::SHWindow::hanning, 3, 3.0);
  EXPECT_NEAR(h[1], 0.75, 1e-15);
  EXPECT_NEAR(h[2], 0.25, 1e-15);
  EXPECT_THROW(cgaprt::parse_window("box"), std::invalid_argument);
}

TEST(Irradiance, ConstantRadianceGivesPi) {
  std::vector<double> c(9, 0.0), e(2);
  c[0] = std::sqrt(4 * kPi);
  const double n[6] = {0, 0, 1, 0.3, -2, 0.1};
  cgaprt::irradiance_at(3, false, 2, n, c.data(), 1, e.data());
  EXPECT_NEAR(e[0], kPi, 1e-14);
  EXPECT_NEAR(e[1], kPi, 1e-14);
}
