// File: tests/cpp/test_ivanic.cpp
// Purpose: the Ivanic-Ruedenberg blocks as a representation of SO(3): orthogonality, homomorphism,
// inverse = transpose, identity, band 1 = permuted 3x3 matrix, closed-form band-2 entries, CS phase.
// (Re-projection of the rotated function is tested in Python against scipy's SH: tests/python/test_ivanic.py.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "cgaprt/rotation/ivanic.hpp"
#include "cgaprt/rotation/sh_rotation_matrix.hpp"

namespace {
using cgaprt::Rotord;
using cgaprt::sh_rotation_block_offset;
constexpr int kBands = 12;  // beyond the generated kernels' 8: the recurrence is for any l

Rotord random_rotor(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Rotord::from_quaternion(g(rng), g(rng), g(rng), g(rng));
}

// Max |A B - C| over every block, A B as block products.
double product_error(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c,
                     bool transpose_b = false) {
  double err = 0;
  for (int l = 0; l < kBands; ++l) {
    const int n = 2 * l + 1;
    const double *A = &a[sh_rotation_block_offset(l)], *B = &b[sh_rotation_block_offset(l)],
                 *C = &c[sh_rotation_block_offset(l)];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0;
        for (int k = 0; k < n; ++k) s += A[i * n + k] * (transpose_b ? B[j * n + k] : B[k * n + j]);
        err = std::fmax(err, std::fabs(s - C[i * n + j]));
      }
  }
  return err;
}

std::vector<double> identity_blocks() {
  std::vector<double> id(cgaprt::sh_rotation_packed_size(kBands), 0.0);
  for (int l = 0; l < kBands; ++l)
    for (int i = 0; i < 2 * l + 1; ++i) id[sh_rotation_block_offset(l) + i * (2 * l + 1) + i] = 1;
  return id;
}
}  // namespace

TEST(Ivanic, PackedLayoutSizes) {
  const std::size_t expected[] = {1, 10, 35, 84, 165, 286, 455, 680};
  for (int b = 1; b <= 8; ++b) EXPECT_EQ(cgaprt::sh_rotation_packed_size(b), expected[b - 1]);
}

TEST(Ivanic, OrthogonalHomomorphismInverseIdentity) {
  std::mt19937_64 rng(11);
  const auto id = identity_blocks();
  for (bool cs : {false, true}) {
    for (int k = 0; k < 20; ++k) {
      const auto r1 = random_rotor(rng), r2 = random_rotor(rng);
      const auto d1 = cgaprt::ivanic_rotation_blocks(kBands, cs, r1),
                 d2 = cgaprt::ivanic_rotation_blocks(kBands, cs, r2);
      EXPECT_LT(product_error(d1, d1, id, true), 1e-12) << "D D^T = I";
      EXPECT_LT(product_error(d1, d2, cgaprt::ivanic_rotation_blocks(kBands, cs, r1 * r2)), 1e-12) << "D(R1 R2)";
      EXPECT_LT(product_error(d1, cgaprt::ivanic_rotation_blocks(kBands, cs, r1.inverse()), id), 1e-12) << "D(~R)";
    }
    const auto d = cgaprt::ivanic_rotation_blocks(kBands, cs, Rotord::identity());
    for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d[i], id[i], 1e-15);
  }
}

TEST(Ivanic, BandOneIsThePermutedMatrix) {
  std::mt19937_64 rng(12);
  const auto r = random_rotor(rng);
  const auto m = r.matrix();
  const auto d = cgaprt::ivanic_rotation_blocks(2, false, r);
  const int axis[3] = {1, 2, 0};  // (y, z, x)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(d[1 + i * 3 + j], m[axis[i] * 3 + axis[j]]);
  const auto dcs = cgaprt::ivanic_rotation_blocks(2, true, r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(dcs[1 + i * 3 + j], ((i + j) % 2 ? -1 : 1) * m[axis[i] * 3 + axis[j]]);
}

TEST(Ivanic, BandTwoUnderAQuarterTurnAboutZ) {
  // Y_2^-2 ~ xy and Y_2^2 ~ x^2 - y^2. Rotating the function by +90 deg about z, g(s) = f(Rz^-1 s)
  // with Rz^-1 (x, y) = (y, -x): xy -> -xy, x^2 - y^2 -> -(x^2 - y^2); Y_2^-1 ~ yz -> -xz,
  // Y_2^1 ~ xz -> yz; Y_2^0 unchanged. So D_2 e_{-2} = -e_{-2}, e_{-1} -> -e_{1}, e_{1} -> e_{-1}.
  const auto r = Rotord::from_axis_angle({0, 0, 1}, 3.14159265358979323846 / 2);
  const auto d = cgaprt::ivanic_rotation_blocks(3, false, r);
  const double* b = &d[sh_rotation_block_offset(2)];
  auto at = [&](int mp, int m) { return b[(mp + 2) * 5 + (m + 2)]; };
  EXPECT_NEAR(at(-2, -2), -1, 1e-15);
  EXPECT_NEAR(at(2, 2), -1, 1e-15);
  EXPECT_NEAR(at(0, 0), 1, 1e-15);
  EXPECT_NEAR(at(1, -1), -1, 1e-15);
  EXPECT_NEAR(at(-1, 1), 1, 1e-15);
}

TEST(Ivanic, FloatAgreesWithDouble) {
  std::mt19937_64 rng(13);
  const auto r = random_rotor(rng);
  const auto m = r.matrix();
  const float mf[9] = {float(m[0]), float(m[1]), float(m[2]), float(m[3]), float(m[4]),
                       float(m[5]), float(m[6]), float(m[7]), float(m[8])};
  const auto dd = cgaprt::ivanic_rotation_blocks(8, false, m.data());
  const auto df = cgaprt::ivanic_rotation_blocks(8, false, mf);
  for (std::size_t i = 0; i < dd.size(); ++i) EXPECT_NEAR(df[i], dd[i], 2e-6);
}

TEST(Ivanic, RejectsBadBands) {
  const auto m = Rotord::identity().matrix();
  std::vector<double> buf(cgaprt::sh_rotation_packed_size(1));
  EXPECT_THROW(cgaprt::ivanic_rotation_blocks(0, false, m.data(), buf.data()), std::invalid_argument);
  EXPECT_THROW(cgaprt::ivanic_rotation_blocks(65, false, m.data(), buf.data()), std::invalid_argument);
}

namespace {
// Reference: rotate each set with its own blocks, by hand.
std::vector<double> rotate_by_hand(int bands, const std::vector<double>& blocks, const double* in, int channels) {
  std::vector<double> out(static_cast<std::size_t>(bands) * bands * channels, 0.0);
  for (int l = 0; l < bands; ++l)
    for (int i = 0; i < 2 * l + 1; ++i)
      for (int j = 0; j < 2 * l + 1; ++j)
        for (int k = 0; k < channels; ++k)
          out[(l * l + i) * channels + k] +=
              blocks[sh_rotation_block_offset(l) + i * (2 * l + 1) + j] * in[(l * l + j) * channels + k];
  return out;
}
}  // namespace

TEST(RotationPaths, BatchedAndMatrixPathsEqualPerSetRotation) {
  using cgaprt::RotationMethod;
  std::mt19937_64 rng(14);
  std::normal_distribution<double> g;
  const int bands = 6, channels = 3;
  const std::size_t sets = 300, per = bands * bands * channels;
  std::vector<double> q(4 * sets), in(per * sets), out(per * sets);
  for (std::size_t s = 0; s < sets; ++s) random_rotor(rng).to_array(&q[4 * s]);
  for (auto& v : in) v = g(rng);
  for (int threads : {1, 2}) {
    cgaprt::sh_rotate_batch(RotationMethod::ivanic, bands, false, sets, q.data(), in.data(), out.data(), channels,
                            threads);
    for (std::size_t s = 0; s < sets; s += 37) {
      const auto ref = rotate_by_hand(
          bands, cgaprt::ivanic_rotation_blocks(bands, false, Rotord::from_array(&q[4 * s])), &in[per * s], channels);
      for (std::size_t i = 0; i < per; ++i) EXPECT_NEAR(out[per * s + i], ref[i], 1e-13);
    }
    // Path (b): one rotor for every set; in place.
    const auto blocks = cgaprt::sh_rotation_matrix(RotationMethod::ivanic, bands, false, q.data());
    std::vector<double> inplace = in;
    cgaprt::apply_sh_rotation_matrix(bands, blocks.data(), sets, inplace.data(), inplace.data(), channels, threads);
    for (std::size_t s = 0; s < sets; s += 37) {
      const auto ref = rotate_by_hand(bands, blocks, &in[per * s], channels);
      for (std::size_t i = 0; i < per; ++i) EXPECT_NEAR(inplace[per * s + i], ref[i], 1e-13);
    }
  }
}

TEST(RotationPaths, MethodNamesAndArgumentChecks) {
  using cgaprt::RotationMethod;
  EXPECT_EQ(cgaprt::rotation_method_from_string("paper"), RotationMethod::paper);
  EXPECT_STREQ(cgaprt::to_string(RotationMethod::ivanic), "ivanic");
  EXPECT_THROW(cgaprt::rotation_method_from_string("fast"), std::invalid_argument);
  const double q[4] = {1, 0, 0, 0}, in[9] = {};
  double out[9];
  EXPECT_THROW(cgaprt::sh_rotate(RotationMethod::exact, 0, false, q, in, out, 1), std::invalid_argument);
  EXPECT_THROW(cgaprt::sh_rotate(RotationMethod::ivanic, 3, false, q, in, out, 0), std::invalid_argument);
}

TEST(RotationPaths, GeneratedExactKernelEqualsIvanic) {
  using cgaprt::RotationMethod;
  std::mt19937_64 rng(15);
  for (int bands = 1; bands <= 8; ++bands) {
    for (bool cs : {false, true}) {
      const auto r = random_rotor(rng);
      double q[4];
      r.to_array(q);
      const auto exact = cgaprt::sh_rotation_matrix(RotationMethod::exact, bands, cs, q);
      const auto ivanic = cgaprt::ivanic_rotation_blocks(bands, cs, r);
      ASSERT_EQ(exact.size(), ivanic.size());
      for (std::size_t i = 0; i < exact.size(); ++i) EXPECT_NEAR(exact[i], ivanic[i], 1e-12) << "bands " << bands;
      // The batched path (a) with one set per rotor agrees with the matrix.
      const std::size_t sets = 20, per = static_cast<std::size_t>(bands) * bands;
      std::vector<double> qs(4 * sets), in(per * sets), out(per * sets);
      std::normal_distribution<double> g;
      for (std::size_t s = 0; s < sets; ++s) r.to_array(&qs[4 * s]);
      for (auto& v : in) v = g(rng);
      cgaprt::sh_rotate_batch(RotationMethod::exact, bands, cs, sets, qs.data(), in.data(), out.data(), 1);
      for (std::size_t s = 0; s < sets; s += 7) {
        const auto ref = rotate_by_hand(bands, ivanic, &in[per * s], 1);
        for (std::size_t i = 0; i < per; ++i) EXPECT_NEAR(out[per * s + i], ref[i], 1e-12);
      }
    }
  }
}
