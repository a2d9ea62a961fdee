// File: tests/cpp/test_envmap.cpp
// Purpose: env-map layouts and projection: exact solid angles, constant maps, the cube table's
// seams, thread-count independence, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "cgaprt/io/envmap.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;
using cgaprt::EnvLayout;

struct Shape {
  EnvLayout layout;
  std::size_t w, h;
};
const Shape kShapes[] = {{EnvLayout::latlong, 64, 32},
                         {EnvLayout::angular_probe, 48, 48},
                         {EnvLayout::cube_faces, 12, 72},
                         {EnvLayout::cube_cross_horizontal, 48, 36},
                         {EnvLayout::cube_cross_vertical, 36, 48}};

std::vector<float> constant_map(const Shape& s, float r, float g, float b) {
  std::vector<double> dirs, solid;
  cgaprt::envmap_texel_geometry(s.layout, s.w, s.h, 0, dirs, solid);
  std::vector<float> img(s.w * s.h * 3, 0.0f);
  for (std::size_t t = 0; t < s.w * s.h; ++t)
    if (solid[t] > 0) img[3 * t] = r, img[3 * t + 1] = g, img[3 * t + 2] = b;
  return img;
}
}  // namespace

TEST(EnvMap, SolidAnglesSumToFourPi) {
  for (const Shape& s : kShapes) {
    std::vector<double> dirs, solid;
    cgaprt::envmap_texel_geometry(s.layout, s.w, s.h, 0, dirs, solid);
    double total = 0;
    for (double w : solid) total += w;
    EXPECT_NEAR(total, 4 * kPi, 1e-9) << cgaprt::layout_name(s.layout);
  }
}

TEST(EnvMap, LatLongBandAreasAreExact) {
  std::vector<double> dirs, solid;
  cgaprt::envmap_texel_geometry(EnvLayout::latlong, 10, 5, 2, dirs, solid);
  for (std::size_t i = 0; i < 5; ++i) {
    const double exact = (std::cos(kPi * i / 5) - std::cos(kPi * (i + 1) / 5)) * 2 * kPi / 10;
    for (std::size_t j = 0; j < 10; ++j) EXPECT_NEAR(solid[i * 10 + j], exact, 1e-15);
  }
}

TEST(EnvMap, ConstantMapProjectsToDcOnly) {
  for (const Shape& s : kShapes) {
    const std::vector<float> img = constant_map(s, 1.0f, 2.0f, 0.5f);
    for (int bands : {1, 3, 6}) {
      const std::vector<double> c = cgaprt::project_envmap(img.data(), s.w, s.h, s.layout, bands, false);
      ASSERT_EQ(c.size(), std::size_t(bands * bands * 3));
      const double dc = std::sqrt(4 * kPi);
      EXPECT_NEAR(c[0], dc, 1e-9);
      EXPECT_NEAR(c[1], 2 * dc, 1e-9);
      EXPECT_NEAR(c[2], 0.5 * dc, 1e-9);
      for (std::size_t i = 3; i < c.size(); ++i)
        EXPECT_NEAR(c[i], 0.0, 1e-8) << cgaprt::layout_name(s.layout) << " " << i;
    }
  }
}

TEST(EnvMap, DirectionalDipoleGivesBandOne) {
  // L(s) = s.z sampled at the nodes would be exact; with a texel image it is exact up to the texel
  // discretisation: c_{1,0} -> sqrt(4 pi / 3), other band-1 terms 0.
  const std::size_t w = 256, h = 128;
  std::vector<double> dirs, solid;
  cgaprt::envmap_texel_geometry(EnvLayout::latlong, w, h, 0, dirs, solid);
  std::vector<double> img(w * h * 3);
  for (std::size_t t = 0; t < w * h; ++t) img[3 * t] = img[3 * t + 1] = img[3 * t + 2] = dirs[3 * t + 2];
  const std::vector<double> c = cgaprt::project_envmap(img.data(), w, h, EnvLayout::latlong, 2, false);
  EXPECT_NEAR(c[0], 0.0, 1e-12);
  EXPECT_NEAR(c[3 * 2], std::sqrt(4 * kPi / 3), 2e-4);
  EXPECT_NEAR(c[3 * 1], 0.0, 1e-12);
  EXPECT_NEAR(c[3 * 3], 0.0, 1e-12);
}

TEST(EnvMap, CrossAndFacesAgreeAndThreadsDoNotMatter) {
  const std::size_t S = 16;
  std::vector<double> fd, fs, cd, cs;
  cgaprt::envmap_texel_geometry(EnvLayout::cube_faces, S, 6 * S, 0, fd, fs);
  cgaprt::envmap_texel_geometry(EnvLayout::cube_cross_vertical, 3 * S, 4 * S, 0, cd, cs);
  auto f = [](const double* d) { return std::exp(d[0] - 0.5 * d[1] + 0.25 * d[2]); };
  std::vector<double> faces(6 * S * S * 3), cross(12 * S * S * 3, 0.0);
  for (std::size_t t = 0; t < 6 * S * S; ++t) faces[3 * t] = faces[3 * t + 1] = faces[3 * t + 2] = f(&fd[3 * t]);
  for (std::size_t t = 0; t < 12 * S * S; ++t)
    if (cs[t] > 0) cross[3 * t] = cross[3 * t + 1] = cross[3 * t + 2] = f(&cd[3 * t]);
  const auto a = cgaprt::project_envmap(faces.data(), S, 6 * S, EnvLayout::cube_faces, 4, true, {0, 1});
  const auto b = cgaprt::project_envmap(cross.data(), 3 * S, 4 * S, EnvLayout::cube_cross_vertical, 4, true, {0, 2});
  const auto c = cgaprt::project_envmap(faces.data(), S, 6 * S, EnvLayout::cube_faces, 4, true, {0, 3});
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i], b[i], 1e-12);
    EXPECT_EQ(a[i], c[i]);
  }
}

TEST(EnvMap, LayoutNamesInferenceAndShapeChecks) {
  EXPECT_EQ(cgaprt::parse_layout("equirectangular"), EnvLayout::latlong);
  EXPECT_EQ(cgaprt::parse_layout("vcross"), EnvLayout::cube_cross_vertical);
  EXPECT_EQ(cgaprt::layout_name(cgaprt::parse_layout("probe")), "angular_probe");
  EXPECT_THROW(cgaprt::parse_layout("sphere"), std::invalid_argument);
  EXPECT_EQ(cgaprt::infer_layout(200, 100, "x"), EnvLayout::latlong);
  EXPECT_EQ(cgaprt::infer_layout(100, 100, "x"), EnvLayout::angular_probe);
  EXPECT_EQ(cgaprt::infer_layout(400, 300, "x"), EnvLayout::cube_cross_horizontal);
  EXPECT_EQ(cgaprt::infer_layout(300, 400, "x"), EnvLayout::cube_cross_vertical);
  EXPECT_THROW(cgaprt::infer_layout(300, 100, "x"), std::invalid_argument);
  EXPECT_THROW(cgaprt::check_layout_shape(EnvLayout::angular_probe, 20, 10, "x"), std::invalid_argument);
  EXPECT_THROW(cgaprt::check_layout_shape(EnvLayout::cube_faces, 10, 50, "x"), std::invalid_argument);
  EXPECT_THROW(cgaprt::check_layout_shape(EnvLayout::latlong, 0, 10, "x"), std::invalid_argument);
  const std::vector<float> img(8 * 4 * 3, 1.0f);
  EXPECT_THROW(cgaprt::project_envmap(img.data(), 8, 4, EnvLayout::latlong, 0, false), std::invalid_argument);
  EXPECT_THROW(cgaprt::project_envmap(img.data(), 8, 4, EnvLayout::latlong, 3, false, {9, 0}), std::invalid_argument);
  std::vector<float> bad = img;
  bad[3 * 5 + 1] = std::nanf("");
  EXPECT_THROW(cgaprt::project_envmap(bad.data(), 8, 4, EnvLayout::latlong, 3, false), std::invalid_argument);
}

TEST(EnvMap, AutoSubsamplesGrowForSmallMapsAndManyBands) {
  EXPECT_EQ(cgaprt::auto_subsamples(EnvLayout::latlong, 1024, 512, 3), 2);
  EXPECT_GT(cgaprt::auto_subsamples(EnvLayout::latlong, 32, 16, 8), 3);
  EXPECT_LE(cgaprt::auto_subsamples(EnvLayout::latlong, 4, 2, 8), 8);
}
