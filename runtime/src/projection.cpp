// File: runtime/src/projection.cpp
// Purpose: SH projection of sampled functions (projection.hpp): blocks of samples evaluated with the
// generated SH kernels, per-block partial sums in double, reduced in block order.
#include "cgaprt/prt/projection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/rotation/parallel.hpp"

namespace cgaprt {
namespace {

void check_args(int bands, int channels) {
  if (bands < 1 || bands > kernels::max_bands)
    throw std::invalid_argument("bands must be in [1, " + std::to_string(kernels::max_bands) + "], got " +
                                std::to_string(bands));
  if (channels < 1) throw std::invalid_argument("channels must be >= 1, got " + std::to_string(channels));
}

// Adds sum_i w_i v_i Y(s_i) over one block into out[n2][channels].
template <class T>
void accumulate_block(int bands, bool cs_phase, std::size_t n, const double* x, const double* y, const double* z,
                      const double* w, const T* values, int channels, std::vector<double>& sh, double* out) {
  const std::size_t n2 = std::size_t(bands) * std::size_t(bands), nc = std::size_t(channels);
  sh.resize(n * n2);
  kernels::sh_eval_batch<double>(bands, cs_phase, n, x, y, z, sh.data());
  for (std::size_t i = 0; i < n; ++i) {
    const double* yi = &sh[i * n2];
    for (std::size_t ch = 0; ch < nc; ++ch) {
      const double v = double(values[i * nc + ch]);
      if (!std::isfinite(v))
        throw std::invalid_argument("function value " + std::to_string(i) + " (channel " + std::to_string(ch) +
                                    ") is not finite (NaN or Inf)");
      const double wv = w[i] * v;
      if (wv == 0.0) continue;
      for (std::size_t c = 0; c < n2; ++c) out[c * nc + ch] += wv * yi[c];
    }
  }
}

std::vector<double> reduce(const std::vector<double>& partial, std::size_t blocks, std::size_t size) {
  std::vector<double> result(size, 0.0);
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t c = 0; c < size; ++c) result[c] += partial[b * size + c];
  return result;
}

}  // namespace

template <class T>
std::vector<double> project_samples(int bands, bool cs_phase, std::size_t n, const double* dirs, const double* weights,
                                    const T* values, int channels, int threads) {
  check_args(bands, channels);
  const std::size_t size = std::size_t(bands) * std::size_t(bands) * std::size_t(channels);
  const std::size_t blocks = (n + projection_block - 1) / projection_block;
  std::vector<double> partial(blocks * size, 0.0);
  parallel_for(blocks, threads, [&](std::size_t begin, std::size_t end, int) {
    std::vector<double> x, y, z, sh;
    for (std::size_t b = begin; b < end; ++b) {
      const std::size_t i0 = b * projection_block, m = std::min(projection_block, n - i0);
      x.resize(m), y.resize(m), z.resize(m);
      for (std::size_t i = 0; i < m; ++i) {
        x[i] = dirs[3 * (i0 + i)], y[i] = dirs[3 * (i0 + i) + 1], z[i] = dirs[3 * (i0 + i) + 2];
      }
      accumulate_block(bands, cs_phase, m, x.data(), y.data(), z.data(), weights + i0,
                       values + i0 * std::size_t(channels), channels, sh, &partial[b * size]);
    }
  });
  return reduce(partial, blocks, size);
}

template std::vector<double> project_samples<float>(int, bool, std::size_t, const double*, const double*, const float*,
                                                    int, int);
template std::vector<double> project_samples<double>(int, bool, std::size_t, const double*, const double*,
                                                     const double*, int, int);

SphereSamples projection_samples(ProjectionMethod method, std::size_t samples, std::uint64_t seed) {
  return method == ProjectionMethod::montecarlo ? stratified_sphere_samples(samples, seed)
                                                : quadrature_sphere_samples(samples);
}

std::vector<double> project_function(
    const std::function<void(std::size_t, const double*, const double*, const double*, double*)>& f, int channels,
    int bands, ProjectionMethod method, std::size_t samples, std::uint64_t seed, bool cs_phase, int threads) {
  check_args(bands, channels);
  const SphereSamples s = projection_samples(method, samples, seed);
  const std::size_t n = s.size(), nc = std::size_t(channels);
  // f runs single-threaded (it may not be thread-safe); the SH sums run in parallel afterwards.
  std::vector<double> values(n * nc);
  for (std::size_t i0 = 0; i0 < n; i0 += projection_block) {
    const std::size_t m = std::min(projection_block, n - i0);
    f(m, &s.x[i0], &s.y[i0], &s.z[i0], &values[i0 * nc]);
  }
  const std::size_t size = std::size_t(bands) * std::size_t(bands) * nc;
  const std::size_t blocks = (n + projection_block - 1) / projection_block;
  std::vector<double> partial(blocks * size, 0.0);
  parallel_for(blocks, threads, [&](std::size_t begin, std::size_t end, int) {
    std::vector<double> sh;
    for (std::size_t b = begin; b < end; ++b) {
      const std::size_t i0 = b * projection_block, m = std::min(projection_block, n - i0);
      accumulate_block(bands, cs_phase, m, &s.x[i0], &s.y[i0], &s.z[i0], &s.weight[i0], &values[i0 * nc], channels, sh,
                       &partial[b * size]);
    }
  });
  return reduce(partial, blocks, size);
}

}  // namespace cgaprt
