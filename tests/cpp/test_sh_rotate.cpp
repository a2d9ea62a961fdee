// Exact rotation kernels (generated from specs/sh_rotate.cga) against rotation matrices computed
// independently with scipy (rotation_fixtures.hpp, by tests/support/make_rotation_fixtures.py), against
// re-projection of the rotated function with cgaprt's own SH (a consistency check: an error
// shared by sh_eval and the rotation would cancel there, not in the fixtures), and the group
// laws; the paper's kernel against its Table 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/kernels/sh_rotate_paper.hpp"
#include "cgaprt/prt/sphere_samples.hpp"
#include "rotation_fixtures.hpp"

namespace {
using Quat = std::array<double, 4>;  // (w, x, y, z)
using Mat = std::vector<double>;     // row-major n2 x n2

Quat random_rotor(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Quat q{g(rng), g(rng), g(rng), g(rng)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& v : q) v /= n;
  return q;
}

Quat mul(const Quat& a, const Quat& b) {  // Hamilton product: (a b) applies b first
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// Rotation matrix of a unit quaternion (the textbook formula, independent of the generator).
std::array<double, 9> matrix(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

Mat rotation_of(int bands, bool cs, const Quat& q) {  // column j = rotated unit vector e_j
  const int n2 = bands * bands;
  Mat D(n2 * n2);
  std::vector<double> e(n2), out(n2);
  for (int j = 0; j < n2; ++j) {
    std::fill(e.begin(), e.end(), 0.0);
    e[j] = 1;
    cgaprt::kernels::sh_rotate<double>(bands, cs, q.data(), e.data(), out.data(), 1);
    for (int i = 0; i < n2; ++i) D[i * n2 + j] = out[i];
  }
  return D;
}

// D_ij = integral Y_i(s) Y_j(M^T s) ds by a quadrature exact for these degrees.
Mat reprojection(int bands, bool cs, const Quat& q) {
  const int n2 = bands * bands;
  const auto s = cgaprt::quadrature_sphere_samples(std::size_t(2 * (2 * bands + 2) * (2 * bands + 2)));
  const auto M = matrix(q);
  Mat D(n2 * n2, 0.0);
  std::vector<double> ys(n2), yr(n2);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double v[3] = {s.x[k], s.y[k], s.z[k]};
    double r[3];  // M^T s
    for (int a = 0; a < 3; ++a) r[a] = M[0 * 3 + a] * v[0] + M[1 * 3 + a] * v[1] + M[2 * 3 + a] * v[2];
    cgaprt::kernels::sh_eval<double>(bands, cs, v[0], v[1], v[2], ys.data());
    cgaprt::kernels::sh_eval<double>(bands, cs, r[0], r[1], r[2], yr.data());
    for (int i = 0; i < n2; ++i)
      for (int j = 0; j < n2; ++j) D[i * n2 + j] += s.weight[k] * ys[i] * yr[j];
  }
  return D;
}

double max_diff(const Mat& a, const Mat& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

Mat matmul(const Mat& a, const Mat& b, int n) {
  Mat c(n * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j) c[i * n + j] += a[i * n + k] * b[k * n + j];
  return c;
}
}  // namespace

class ExactRotation : public ::testing::TestWithParam<int> {};

TEST_P(ExactRotation, EqualsScipyFixtures) {
  const int bands = GetParam();
  if (bands > rotation_fixtures::kBands) GTEST_SKIP() << "fixtures hold 8 bands";
  for (int cs = 0; cs < 2; ++cs)
    for (int r = 0; r < rotation_fixtures::kRotors; ++r) {
      const auto& f = rotation_fixtures::kRotor[r];
      const Mat D = rotation_of(bands, cs == 1, Quat{f[0], f[1], f[2], f[3]});
      const int n2 = bands * bands;
      int offset = 0;
      double worst = 0;
      for (int l = 0; l < bands; ++l) {
        const int size = 2 * l + 1;
        for (int i = 0; i < size; ++i)
          for (int j = 0; j < size; ++j)
            worst = std::max(worst, std::abs(D[(l * l + i) * n2 + l * l + j] -
                                             rotation_fixtures::kBlocks[cs][r][offset + i * size + j]));
        offset += size * size;
      }
      EXPECT_LT(worst, 1e-12) << "rotor " << r << " cs " << cs;
    }
}

TEST_P(ExactRotation, EqualsReprojectionOfTheRotatedFunction) {
  const int bands = GetParam();
  std::mt19937_64 rng(bands);
  for (int trial = 0; trial < 4; ++trial) {
    const Quat q = random_rotor(rng);
    for (bool cs : {false, true}) EXPECT_LT(max_diff(rotation_of(bands, cs, q), reprojection(bands, cs, q)), 1e-12);
  }
  // Gimbal lock: a pure z rotation (|B| = 0) and a half-turn about a horizontal axis (|A| = 0).
  for (const Quat& q : {Quat{std::cos(0.4), 0, 0, std::sin(0.4)}, Quat{0, 0.6, 0.8, 0}, Quat{1, 0, 0, 0}})
    EXPECT_LT(max_diff(rotation_of(bands, false, q), reprojection(bands, false, q)), 1e-12);
}

TEST_P(ExactRotation, GroupLaws) {
  const int bands = GetParam(), n2 = bands * bands;
  std::mt19937_64 rng(100 + bands);
  const Quat q1 = random_rotor(rng), q2 = random_rotor(rng);
  const Mat D1 = rotation_of(bands, false, q1), D2 = rotation_of(bands, false, q2);
  EXPECT_LT(max_diff(rotation_of(bands, false, mul(q1, q2)), matmul(D1, D2, n2)), 1e-13);  // D(R1 R2) = D(R1) D(R2)
  Mat T(n2 * n2), I(n2 * n2, 0.0);
  for (int i = 0; i < n2; ++i) {
    I[i * n2 + i] = 1;
    for (int j = 0; j < n2; ++j) T[i * n2 + j] = D1[j * n2 + i];
  }
  EXPECT_LT(max_diff(matmul(D1, T, n2), I), 1e-13);                                           // orthogonal
  EXPECT_LT(max_diff(rotation_of(bands, false, {q1[0], -q1[1], -q1[2], -q1[3]}), T), 1e-13);  // D(~R) = D(R)^T
  EXPECT_LT(max_diff(rotation_of(bands, false, {1, 0, 0, 0}), I),
            1e-14);  // identity (X(90) blocks carry ~1e-16 rounding)
  // A non-unit rotor is normalised: scaling q changes nothing.
  EXPECT_LT(max_diff(rotation_of(bands, false, {3 * q1[0], 3 * q1[1], 3 * q1[2], 3 * q1[3]}), D1), 1e-13);
}

// The batched kernels (float and double; every channel path: fused 1 and 3, staged 2, one by one 5)
// equal the single-set kernel; so does the float single set (for one channel from 4 bands on, the lane
// vector form), in place, in both conventions.
void expect_batched_equal_single(int bands, int channels) {
  const int n2 = bands * bands, sets = 37;
  std::mt19937_64 rng(200 + bands);
  std::normal_distribution<double> g;
  std::vector<double> q(4 * sets), in(sets * n2 * channels), out(in.size()), one(n2 * channels);
  for (int r = 0; r < sets; ++r) {
    const Quat qr = random_rotor(rng);
    std::copy(qr.begin(), qr.end(), q.begin() + 4 * r);
  }
  for (double& v : in) v = g(rng);
  cgaprt::kernels::sh_rotate_many<double>(bands, true, sets, q.data(), in.data(), out.data(), channels);
  std::vector<float> qf(q.begin(), q.end()), inf(in.begin(), in.end()), outf(in.size());
  cgaprt::kernels::sh_rotate_many<float>(bands, true, sets, qf.data(), inf.data(), outf.data(), channels);
  for (int r = 0; r < sets; ++r) {
    cgaprt::kernels::sh_rotate<double>(bands, true, q.data() + 4 * r, in.data() + r * n2 * channels, one.data(),
                                       channels);
    for (int k = 0; k < n2 * channels; ++k) {
      // Relative: from 4 bands the single set's rotor part is setup_once (the same values, rounded
      // in another order: a few ulp).
      ASSERT_NEAR(out[r * n2 * channels + k], one[k], 1e-14 * (1 + std::abs(one[k]))) << "channels=" << channels;
      ASSERT_NEAR(outf[r * n2 * channels + k], one[k], 2e-5 * (1 + std::abs(one[k]))) << "channels=" << channels;
    }
    for (bool cs : {true, false}) {
      std::vector<double> ref(n2 * channels);
      cgaprt::kernels::sh_rotate<double>(bands, cs, q.data() + 4 * r, in.data() + r * n2 * channels, ref.data(),
                                         channels);
      std::vector<float> onef(inf.begin() + r * n2 * channels, inf.begin() + (r + 1) * n2 * channels);
      cgaprt::kernels::sh_rotate<float>(bands, cs, qf.data() + 4 * r, onef.data(), onef.data(), channels);
      for (int k = 0; k < n2 * channels; ++k)
        ASSERT_NEAR(onef[k], ref[k], 2e-5 * (1 + std::abs(ref[k])))
            << "float single, channels=" << channels << " cs=" << cs;
    }
  }
}

TEST_P(ExactRotation, BatchedAndMultiChannelEqualSingleAndFloatIsAccurate) {
  for (int channels : {1, 2, 3, 5}) expect_batched_equal_single(GetParam(), channels);
}

// Every batched layout and path (1 and 3 channels: fused loop; 2: staged rotor part; 5: one channel
// at a time; the short tail block; structure-of-arrays with a padded leading dimension, also in
// place) equals the single-set kernel, for the exact and the paper's kernels in both conventions.
template <class Single, class Many, class Soa>
void expect_batched_paths_equal_single(int bands, Single single, Many many, Soa soa) {
  const int n2 = bands * bands, sets = 37, ld = 41;
  std::mt19937_64 rng(300 + bands);
  std::normal_distribution<double> g;
  for (bool cs : {false, true})
    for (int channels : {1, 2, 3, 5}) {
      const int per = n2 * channels;
      std::vector<double> q(4 * sets), in(sets * per), out(in.size()), one(per);
      std::vector<double> q_soa(4 * ld), in_soa(per * ld), out_soa(per * ld);
      for (int r = 0; r < sets; ++r) {
        const Quat qr = random_rotor(rng);
        for (int c = 0; c < 4; ++c) q[4 * r + c] = q_soa[c * ld + r] = qr[c];
      }
      for (int r = 0; r < sets; ++r)
        for (int e = 0; e < per; ++e) in[r * per + e] = in_soa[e * ld + r] = g(rng);
      many(bands, cs, sets, q.data(), in.data(), out.data(), channels);
      soa(bands, cs, sets, ld, q_soa.data(), in_soa.data(), out_soa.data(), channels);
      std::vector<double> inplace_soa(in_soa);  // in == out, the partial last block included
      soa(bands, cs, sets, ld, q_soa.data(), inplace_soa.data(), inplace_soa.data(), channels);
      for (int e = 0; e < per; ++e)
        for (int r = 0; r < sets; ++r) ASSERT_EQ(inplace_soa[e * ld + r], out_soa[e * ld + r]) << "soa in place";
      for (int r = 0; r < sets; ++r) {
        single(bands, cs, q.data() + 4 * r, in.data() + r * per, one.data(), channels);
        for (int e = 0; e < per; ++e) {
          ASSERT_NEAR(out[r * per + e], one[e], 1e-13) << "many cs=" << cs << " channels=" << channels;
          ASSERT_NEAR(out_soa[e * ld + r], one[e], 1e-13) << "soa cs=" << cs << " channels=" << channels;
        }
      }
    }
}

TEST_P(ExactRotation, EveryBatchedLayoutEqualsSingle) {
  namespace k = cgaprt::kernels;
  expect_batched_paths_equal_single(GetParam(), k::sh_rotate<double>, k::sh_rotate_many<double>,
                                    k::sh_rotate_soa<double>);
  expect_batched_paths_equal_single(GetParam(), k::sh_rotate_paper<double>, k::sh_rotate_paper_many<double>,
                                    k::sh_rotate_paper_soa<double>);
}

// One rotor for many sets (path (b)'s generated kernel): every set equals the single-set kernel, for
// every channel path (1 and 3 vectorised, others one set at a time) and the short tail block.
template <class Single, class OneRotor>
void expect_one_rotor_equals_single(int bands, Single single, OneRotor one_rotor) {
  const int n2 = bands * bands, sets = 37;
  std::mt19937_64 rng(400 + bands);
  std::normal_distribution<double> g;
  const Quat q = random_rotor(rng);
  for (bool cs : {false, true})
    for (int channels : {1, 2, 3, 5}) {
      const int per = n2 * channels;
      std::vector<double> in(sets * per), out(in.size()), one(per);
      for (double& v : in) v = g(rng);
      one_rotor(bands, cs, sets, q.data(), in.data(), out.data(), channels);
      for (int r = 0; r < sets; ++r) {
        single(bands, cs, q.data(), in.data() + r * per, one.data(), channels);
        for (int e = 0; e < per; ++e)
          ASSERT_NEAR(out[r * per + e], one[e], 1e-13) << "cs=" << cs << " channels=" << channels << " set " << r;
      }
    }
}

TEST_P(ExactRotation, OneRotorForManySetsEqualsSingle) {
  namespace k = cgaprt::kernels;
  expect_one_rotor_equals_single(GetParam(), k::sh_rotate<double>, k::sh_rotate_one_rotor<double>);
  expect_one_rotor_equals_single(GetParam(), k::sh_rotate_paper<double>, k::sh_rotate_paper_one_rotor<double>);
}

INSTANTIATE_TEST_SUITE_P(Bands, ExactRotation, ::testing::Range(1, cgaprt::kernels::max_bands + 1));

// One float set of RGB (interleaved [coef][3]; from 3 bands the three channels run in the lanes of
// one vector per coefficient) against each channel rotated alone, both methods, out of place with
// guards before and after the output (its last coefficient is stored 3 wide, the others 4 wide),
// and in place.
class SingleSetRgb : public ::testing::TestWithParam<int> {};

TEST_P(SingleSetRgb, EqualsEachChannelAloneAndWritesOnlyTheSet) {
  namespace k = cgaprt::kernels;
  using Single = void (*)(int, bool, const float*, const float*, float*, int);
  const int bands = GetParam(), n2 = bands * bands, guard = 5;
  std::mt19937_64 rng(17);
  std::normal_distribution<float> g;
  for (Single single : {Single(k::sh_rotate<float>), Single(k::sh_rotate_paper<float>)})
    for (bool cs : {false, true})
      for (int trial = 0; trial < 20; ++trial) {
        const Quat qd = random_rotor(rng);
        const float q[4] = {float(qd[0]), float(qd[1]), float(qd[2]), float(qd[3])};
        std::vector<float> in(3 * n2), out(3 * n2 + 2 * guard, 777.0f), alone(n2), rotated(n2);
        for (float& v : in) v = g(rng);
        single(bands, cs, q, in.data(), out.data() + guard, 3);
        for (int i = 0; i < guard; ++i) {
          ASSERT_EQ(out[i], 777.0f) << "written before the set";
          ASSERT_EQ(out[guard + 3 * n2 + i], 777.0f) << "written after the set";
        }
        std::vector<float> inplace(in);
        single(bands, cs, q, inplace.data(), inplace.data(), 3);
        for (int ch = 0; ch < 3; ++ch) {
          for (int e = 0; e < n2; ++e) alone[e] = in[3 * e + ch];
          single(bands, cs, q, alone.data(), rotated.data(), 1);
          for (int e = 0; e < n2; ++e) {
            ASSERT_NEAR(out[guard + 3 * e + ch], rotated[e], 2e-5f * (1 + std::abs(rotated[e])))
                << "channel " << ch << " coefficient " << e << " cs " << cs;
            ASSERT_EQ(inplace[3 * e + ch], out[guard + 3 * e + ch])
                << "in place, channel " << ch << " coefficient " << e;
          }
        }
      }
}

INSTANTIATE_TEST_SUITE_P(Bands, SingleSetRgb, ::testing::Range(1, cgaprt::kernels::max_bands + 1));

// The float single set of both methods against the double kernel (from 4 bands one channel of the
// exact rotation takes the point form at 4 and 5 bands and lane vectors from 6, and the paper's
// factors come from lane vectors): every channel path, in place, both conventions, rotors far from
// unit length, and the gimbal-locked rotors (|B| = 0: about z only; |A| = 0: a half turn about a
// horizontal axis; the identity) that take the setup's fallback angles.
class FloatSingleSet : public ::testing::TestWithParam<int> {};

TEST_P(FloatSingleSet, EqualsDoubleInEveryChannelPath) {
  namespace k = cgaprt::kernels;
  using SingleF = void (*)(int, bool, const float*, const float*, float*, int);
  using SingleD = void (*)(int, bool, const double*, const double*, double*, int);
  const std::pair<SingleF, SingleD> methods[] = {{k::sh_rotate<float>, k::sh_rotate<double>},
                                                 {k::sh_rotate_paper<float>, k::sh_rotate_paper<double>}};
  const int bands = GetParam(), n2 = bands * bands;
  std::mt19937_64 rng(400 + bands);
  std::normal_distribution<double> g;
  for (const auto& method : methods)
    for (bool cs : {false, true})
      for (int channels : {1, 2, 3, 5})
        for (double length : {0.01, 1.0, 50.0})
          for (int trial = 0; trial < 13; ++trial) {
            const Quat locked[3] = {{0.8, 0, 0, 0.6}, {0, 0.6, -0.8, 0}, {1, 0, 0, 0}};
            const Quat qr = trial < 10 ? random_rotor(rng) : locked[trial - 10];
            const float qf[4] = {float(length * qr[0]), float(length * qr[1]), float(length * qr[2]),
                                 float(length * qr[3])};
            const double q[4] = {qf[0], qf[1], qf[2], qf[3]};
            std::vector<float> inf(n2 * channels), outf(inf.size());
            for (float& v : inf) v = float(g(rng));
            std::vector<double> in(inf.begin(), inf.end()), want(in.size());
            method.second(bands, cs, q, in.data(), want.data(), channels);
            method.first(bands, cs, qf, inf.data(), outf.data(), channels);
            std::vector<float> inplace(inf);
            method.first(bands, cs, qf, inplace.data(), inplace.data(), channels);
            for (int e = 0; e < n2 * channels; ++e) {
              ASSERT_NEAR(outf[e], want[e], 2e-5 * (1 + std::abs(want[e])))
                  << (method.first == methods[0].first ? "exact" : "paper") << ": coefficient " << e / channels
                  << " channel " << e % channels << " of " << channels << " cs " << cs << " |q| " << length;
              ASSERT_EQ(inplace[e], outf[e]) << "in place, element " << e;
            }
          }
}

INSTANTIATE_TEST_SUITE_P(Bands, FloatSingleSet, ::testing::Range(1, cgaprt::kernels::max_bands + 1));

TEST(PaperRotation, ReproducesTable2AndIsNotARotation) {
  // The paper's Table 2 (Condon-Shortley phase), 190 degrees about +y. The paper's method scales each
  // coefficient by Y_i(R p_i)/Y_i(p_i): NOT a rotation (the README ("The paper, checked")) — this test only pins the
  // reproduction.
  const double in[9] = {0.39809, -0.21072, 0.28598, 0.28165, -0.31430, -0.00145, 0.13110, 0.00041, 0.09321};
  const double printed[9] = {0.39809, -0.21072, -0.28164, -0.27737, 0.309526, 0.001428, 0.12517, 0.00038, 0.09039};
  const double half = 190.0 * M_PI / 360.0;
  const double q[4] = {std::cos(half), 0, std::sin(half), 0};
  double out[9];
  cgaprt::kernels::sh_rotate_paper<double>(3, true, q, in, out, 1);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(out[i], printed[i], 2e-5) << "coefficient " << i;
  // The exact rotation of the same input differs (the README ("The paper, checked") gives it).
  const double exact_want[9] = {0.39809, -0.21072, -0.33054, -0.22771, 0.30927, 0.05601, 0.12773, -0.02251, 0.09516};
  cgaprt::kernels::sh_rotate<double>(3, true, q, in, out, 1);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(out[i], exact_want[i], 1e-5) << "coefficient " << i;
}
