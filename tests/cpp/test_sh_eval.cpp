// One direction of the generated SH (sh_eval, the dispatching entry, and sh_eval_N: the scalar
// recurrence, and from 3 bands in float the lane-vector form, generator/families/sh_eval_lanes.py)
// against an independent reference: libstdc++'s std::assoc_legendre (C++17 special functions; no
// Condon-Shortley phase) times cos/sin(m phi) and the orthonormal factor, in long double. Every band
// count, both conventions, float and double, the poles; nothing written past the n^2 outputs.
#include <gtest/gtest.h>

#include <cgaprt/kernels/sh_eval.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Real orthonormal SH, index l(l+1)+m, z-up; cs: with the Condon-Shortley phase (odd m negated).
std::vector<long double> reference_sh(int bands, bool cs, long double x, long double y, long double z) {
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double phi = std::atan2(y, x);
  std::vector<long double> out(std::size_t(bands) * std::size_t(bands));
  for (int l = 0; l < bands; ++l)
    for (int m = -l; m <= l; ++m) {
      const int a = m < 0 ? -m : m;
      long double ratio = 1;  // (l - |m|)! / (l + |m|)!
      for (int k = l - a + 1; k <= l + a; ++k) ratio /= k;
      const long double n = std::sqrt((a ? 2.0L : 1.0L) * (2 * l + 1) / (4 * pi) * ratio);
      const long double p = std::assoc_legendre(unsigned(l), unsigned(a), static_cast<double>(z));
      const long double t = m > 0 ? std::cos(a * phi) : m < 0 ? std::sin(a * phi) : 1.0L;
      out[std::size_t(l * (l + 1) + m)] = (cs && a % 2 ? -1 : 1) * n * p * t;
    }
  return out;
}

template <class T>
void check_directions(double tolerance) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (int bands = 1; bands <= cgaprt::kernels::max_bands; ++bands)
    for (bool cs : {false, true})
      for (int i = 0; i < 300; ++i) {
        double v[3] = {g(rng), g(rng), g(rng)};
        if (i < 3) v[0] = v[1] = 0, v[2] = i == 0 ? 1 : -1;  // the poles
        const double r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        const T x = T(v[0] / r), y = T(v[1] / r), z = T(v[2] / r);
        const auto want = reference_sh(bands, cs, x, y, z);
        std::vector<T> got(want.size() + 9, T(12345));  // sentinels after the n^2 values
        cgaprt::kernels::sh_eval<T>(bands, cs, x, y, z, got.data());
        for (std::size_t k = 0; k < want.size(); ++k)
          ASSERT_NEAR(double(got[k]), double(want[k]), tolerance)
              << "bands " << bands << " cs " << cs << " coefficient " << k << " at (" << x << ", " << y << ", " << z
              << ")";
        for (std::size_t k = want.size(); k < got.size(); ++k) ASSERT_EQ(got[k], T(12345)) << "bands " << bands;
      }
}

TEST(ShEvalOneDirection, FloatAgainstAssocLegendre) { check_directions<float>(4e-6); }
TEST(ShEvalOneDirection, DoubleAgainstAssocLegendre) { check_directions<double>(1e-12); }

// One direction per call (the lane form where there is one) and the batched kernel (the scalar
// recurrence vectorised across directions) agree in float.
TEST(ShEvalOneDirection, AgreesWithTheBatchedKernel) {
  std::mt19937_64 rng(6);
  std::normal_distribution<float> g;
  const std::size_t n = 37;
  std::vector<float> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float a = g(rng), b = g(rng), c = g(rng), r = std::sqrt(a * a + b * b + c * c);
    x[i] = a / r, y[i] = b / r, z[i] = c / r;
  }
  for (int bands = 1; bands <= cgaprt::kernels::max_bands; ++bands) {
    const std::size_t nc = std::size_t(bands) * std::size_t(bands);
    std::vector<float> batch(n * nc), one(nc);
    cgaprt::kernels::sh_eval_batch<float>(bands, false, n, x.data(), y.data(), z.data(), batch.data());
    for (std::size_t i = 0; i < n; ++i) {
      cgaprt::kernels::sh_eval<float>(bands, false, x[i], y[i], z[i], one.data());
      for (std::size_t k = 0; k < nc; ++k)
        ASSERT_NEAR(one[k], batch[i * nc + k], 4e-6f) << "bands " << bands << " direction " << i;
    }
  }
}

// Both batched layouts against one direction per call, at counts that leave every tail of the
// direct batch (2 and 4 directions per vector, cpp_direct_rows.hpp.j2) and the staged one (8),
// both conventions. Double is the same scalar kernel (equal without FP contraction, which the
// library's flags turn off; a caller's -march with FMA may fuse the two paths differently), float
// within the lane form's rounding. Nothing is written past the n rows.
template <class T>
void check_batch_layouts(T tolerance) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  for (std::size_t n : {0, 1, 2, 3, 4, 5, 6, 7, 9, 11, 37}) {
    std::vector<T> x(n), y(n), z(n), xyz(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = g(rng), b = g(rng), c = g(rng), r = std::sqrt(a * a + b * b + c * c);
      x[i] = xyz[3 * i] = T(a / r), y[i] = xyz[3 * i + 1] = T(b / r), z[i] = xyz[3 * i + 2] = T(c / r);
    }
    for (int bands = 1; bands <= cgaprt::kernels::max_bands; ++bands)
      for (bool cs : {false, true}) {
        const std::size_t nc = std::size_t(bands) * std::size_t(bands);
        std::vector<T> soa(n * nc + 5, T(12345)), aos(n * nc + 5, T(12345)), one(nc);
        cgaprt::kernels::sh_eval_batch<T>(bands, cs, n, x.data(), y.data(), z.data(), soa.data());
        cgaprt::kernels::sh_eval_batch_aos<T>(bands, cs, n, xyz.data(), aos.data());
        for (std::size_t i = 0; i < n; ++i) {
          cgaprt::kernels::sh_eval<T>(bands, cs, x[i], y[i], z[i], one.data());
          for (std::size_t k = 0; k < nc; ++k) {
            ASSERT_NEAR(one[k], soa[i * nc + k], tolerance)
                << "SoA bands " << bands << " cs " << cs << " n " << n << " direction " << i;
            ASSERT_NEAR(one[k], aos[i * nc + k], tolerance)
                << "AoS bands " << bands << " cs " << cs << " n " << n << " direction " << i;
          }
        }
        for (std::size_t k = n * nc; k < soa.size(); ++k) {
          ASSERT_EQ(soa[k], T(12345)) << "SoA wrote past n = " << n << " at bands " << bands;
          ASSERT_EQ(aos[k], T(12345)) << "AoS wrote past n = " << n << " at bands " << bands;
        }
      }
  }
}

TEST(ShEvalBatch, DoubleLayoutsEqualOneDirectionExactly) { check_batch_layouts<double>(1e-15); }
TEST(ShEvalBatch, FloatLayoutsAgreeWithOneDirection) { check_batch_layouts<float>(4e-6f); }

// A band count outside the generated range throws, naming it (the check is inline, the message not).
TEST(ShEvalOneDirection, BandsOutsideTheGeneratedRangeThrow) {
  float out[128] = {};
  for (int bands : {0, -3, cgaprt::kernels::max_bands + 1}) {
    try {
      cgaprt::kernels::sh_eval<float>(bands, false, 0.f, 0.f, 1.f, out);
      ADD_FAILURE() << "bands " << bands << " did not throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("bands=" + std::to_string(bands) + " is outside"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
