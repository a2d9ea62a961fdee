// File: runtime/src/irradiance.cpp
// Purpose: cosine-lobe convolution, SH windows and irradiance at normals (irradiance.hpp).
#include "cgaprt/prt/irradiance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/rotation/parallel.hpp"

namespace cgaprt {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check_bands(int bands, int channels) {
  if (bands < 1 || bands > kernels::max_bands)
    throw std::invalid_argument("bands must be in [1, " + std::to_string(kernels::max_bands) + "], got " +
                                std::to_string(bands));
  if (channels < 1) throw std::invalid_argument("channels must be >= 1, got " + std::to_string(channels));
}

// A_l * window_l per band.
std::vector<double> band_factors(int bands, SHWindow window, double width) {
  std::vector<double> f = sh_window(window, bands, width > 0.0 ? width : double(bands));
  for (int l = 0; l < bands; ++l) f[std::size_t(l)] *= cosine_lobe(l);
  return f;
}

}  // namespace

double cosine_lobe(int l) {
  if (l < 0) throw std::invalid_argument("cosine_lobe: band l must be >= 0, got " + std::to_string(l));
  if (l == 0) return kPi;
  if (l == 1) return 2.0 * kPi / 3.0;
  if (l % 2) return 0.0;
  // l! / (2^l ((l/2)!)^2) = C(l, l/2) / 4^(l/2), built up without overflow
  const int h = l / 2;
  double c = 1.0;
  for (int k = 1; k <= h; ++k) c *= double(h + k) / double(k) / 4.0;
  const double sign = (h - 1) % 2 ? -1.0 : 1.0;
  return 2.0 * kPi * sign / (double(l + 2) * double(l - 1)) * c;
}

SHWindow parse_window(const std::string& name) {
  if (name == "none") return SHWindow::none;
  if (name == "hanning" || name == "hann") return SHWindow::hanning;
  if (name == "lanczos") return SHWindow::lanczos;
  throw std::invalid_argument("unknown SH window '" + name + "' (expected none, hanning or lanczos)");
}

std::vector<double> sh_window(SHWindow window, int bands, double width) {
  if (bands < 1) throw std::invalid_argument("sh_window: bands must be >= 1, got " + std::to_string(bands));
  if (window != SHWindow::none && !(width > 0.0 && std::isfinite(width)))
    throw std::invalid_argument("sh_window: width must be a positive number, got " + std::to_string(width));
  std::vector<double> f(std::size_t(bands), 1.0);
  for (int l = 0; l < bands && window != SHWindow::none; ++l) {
    const double t = double(l) / width;
    if (t >= 1.0) {
      f[std::size_t(l)] = 0.0;
    } else if (window == SHWindow::hanning) {
      f[std::size_t(l)] = 0.5 * (1.0 + std::cos(kPi * t));
    } else if (l > 0) {
      f[std::size_t(l)] = std::sin(kPi * t) / (kPi * t);
    }
  }
  return f;
}

template <class T>
void irradiance_coeffs(int bands, int channels, const T* in, T* out, SHWindow window, double width) {
  check_bands(bands, channels);
  const std::vector<double> f = band_factors(bands, window, width);
  for (int l = 0; l < bands; ++l)
    for (int i = l * l; i < (l + 1) * (l + 1); ++i)
      for (int c = 0; c < channels; ++c) {
        const std::size_t k = std::size_t(i) * std::size_t(channels) + std::size_t(c);
        out[k] = T(f[std::size_t(l)] * double(in[k]));
      }
}

template <class T>
void irradiance_at(int bands, bool cs_phase, std::size_t n, const T* normals, const T* radiance_coeffs, int channels,
                   T* out, SHWindow window, double width, int threads) {
  check_bands(bands, channels);
  const std::size_t n2 = std::size_t(bands) * std::size_t(bands), nc = std::size_t(channels);
  std::vector<double> e(n2 * nc);  // irradiance coefficients in double
  const std::vector<double> f = band_factors(bands, window, width);
  for (int l = 0; l < bands; ++l)
    for (std::size_t i = std::size_t(l * l); i < std::size_t((l + 1) * (l + 1)); ++i)
      for (std::size_t c = 0; c < nc; ++c) e[i * nc + c] = f[std::size_t(l)] * double(radiance_coeffs[i * nc + c]);
  constexpr std::size_t block = 1024;
  const std::size_t blocks = (n + block - 1) / block;
  parallel_for(blocks, threads, [&](std::size_t begin, std::size_t end, int) {
    std::vector<double> x(block), y(block), z(block), sh(block * n2);
    for (std::size_t b = begin; b < end; ++b) {
      const std::size_t i0 = b * block, m = std::min(block, n - i0);
      for (std::size_t i = 0; i < m; ++i) {
        const double a = double(normals[3 * (i0 + i)]), bb = double(normals[3 * (i0 + i) + 1]),
                     c = double(normals[3 * (i0 + i) + 2]);
        const double len = std::sqrt(a * a + bb * bb + c * c);
        if (!(len > 0.0) || !std::isfinite(len))
          throw std::invalid_argument("normal " + std::to_string(i0 + i) + " is zero or not finite");
        x[i] = a / len, y[i] = bb / len, z[i] = c / len;
      }
      kernels::sh_eval_batch<double>(bands, cs_phase, m, x.data(), y.data(), z.data(), sh.data());
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t c = 0; c < nc; ++c) {
          double s = 0.0;
          for (std::size_t k = 0; k < n2; ++k) s += sh[i * n2 + k] * e[k * nc + c];
          out[(i0 + i) * nc + c] = T(s);
        }
    }
  });
}

template void irradiance_coeffs<float>(int, int, const float*, float*, SHWindow, double);
template void irradiance_coeffs<double>(int, int, const double*, double*, SHWindow, double);
template void irradiance_at<float>(int, bool, std::size_t, const float*, const float*, int, float*, SHWindow, double,
                                   int);
template void irradiance_at<double>(int, bool, std::size_t, const double*, const double*, int, double*, SHWindow,
                                    double, int);

}  // namespace cgaprt
