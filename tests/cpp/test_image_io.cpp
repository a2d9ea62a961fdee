// File: tests/cpp/test_image_io.cpp
// Purpose: image readers on small files written here: PFM and RGBE round trips, and clean errors for
// truncated, corrupt, absurd and non-image files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "cgaprt/io/image.hpp"

namespace {
std::string temp_path(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/cgaprt_test_" + std::to_string(::getpid()) + "_" + name;
}

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string p = temp_path(name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string pfm_bytes(int w, int h, const std::vector<float>& rgb_bottom_up) {
  std::string s = "PF\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1.0\n";
  s.append(reinterpret_cast<const char*>(rgb_bottom_up.data()), rgb_bottom_up.size() * 4);  // little-endian host
  return s;
}

void expect_error_naming(const std::string& path, const char* fragment) {
  try {
    cgaprt::read_image(path);
    ADD_FAILURE() << path << ": no error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
  std::remove(path.c_str());
}
}  // namespace

TEST(ImageIO, PfmRoundTripFlipsRowsToTopFirst) {
  std::vector<float> bottom_up;
  for (int i = 0; i < 2 * 3 * 3; ++i) bottom_up.push_back(float(i) * 0.5f);
  const std::string p = write_file("ok.pfm", pfm_bytes(3, 2, bottom_up));
  const cgaprt::Image img = cgaprt::read_image(p);
  ASSERT_EQ(img.width, 3u);
  ASSERT_EQ(img.height, 2u);
  for (int c = 0; c < 9; ++c) {
    EXPECT_EQ(img.rgb[c], bottom_up[9 + c]);  // top row = last stored row
    EXPECT_EQ(img.rgb[9 + c], bottom_up[c]);
  }
  std::remove(p.c_str());
}

TEST(ImageIO, RgbeFlatPixelsDecode) {
  // 2x1 flat (width < 8) RGBE: (128, 64, 32, 129) -> (1, 0.5, 0.25); (0, 0, 0, 0) -> 0
  std::string s = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n";
  const unsigned char px[8] = {128, 64, 32, 129, 0, 0, 0, 0};
  s.append(reinterpret_cast<const char*>(px), 8);
  const std::string p = write_file("flat.hdr", s);
  const cgaprt::Image img = cgaprt::read_image(p);
  ASSERT_EQ(img.width, 2u);
  EXPECT_FLOAT_EQ(img.rgb[0], 1.0f);
  EXPECT_FLOAT_EQ(img.rgb[1], 0.5f);
  EXPECT_FLOAT_EQ(img.rgb[2], 0.25f);
  EXPECT_EQ(img.rgb[3], 0.0f);
  std::remove(p.c_str());
  // truncated by one byte
  expect_error_naming(write_file("flat_cut.hdr", s.substr(0, s.size() - 1)), "truncated");
}

TEST(ImageIO, RgbeZeroRunIsRefusedInsteadOfHanging) {
  std::string s = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n";
  s += std::string("\x02\x02\x00\x08", 4) + std::string(64, '\0');
  expect_error_naming(write_file("zero.hdr", s), "zero-length run");
}

TEST(ImageIO, ErrorsNameTheFile) {
  expect_error_naming(write_file("empty.exr", ""), "empty");
  expect_error_naming(write_file("text.pfm", "not an image at all"), "not a supported image file");
  expect_error_naming(write_file("absurd.pfm", "PF\n4000000000 2\n-1\n"), "absurd");
  expect_error_naming(write_file("trunc.pfm", pfm_bytes(4, 4, std::vector<float>(20, 1.0f))), "truncated");
  expect_error_naming(write_file("absurd.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 99999999 +X 99999999\n"),
                      "absurd");
  expect_error_naming(write_file("magic.exr", std::string("\x76\x2f\x31\x01", 4)), "truncated");
  expect_error_naming(temp_path("does_not_exist.hdr"), "cannot open");
  std::vector<float> nan_px(3 * 4, 1.0f);
  nan_px[4] = std::nanf("");
  expect_error_naming(write_file("nan.pfm", pfm_bytes(2, 2, nan_px)), "not finite");
}

TEST(ImageIO, SanitiseReplacesNonFinite) {
  std::vector<float> px(3 * 4, 1.0f);
  px[4] = std::nanf("");
  px[6] = INFINITY;
  const std::string p = write_file("sanitise.pfm", pfm_bytes(2, 2, px));
  cgaprt::ImageReadOptions o;
  o.sanitize_nonfinite = true;
  const cgaprt::Image img = cgaprt::read_pfm(p, o);
  EXPECT_EQ(img.sanitized, 2u);
  for (float v : img.rgb) EXPECT_TRUE(std::isfinite(v));
  EXPECT_THROW(cgaprt::read_exr(p), std::runtime_error);  // wrong format for the explicit reader
  std::remove(p.c_str());
}
