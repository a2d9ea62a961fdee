// File: runtime/src/sphere_samples.cpp
// Purpose: stratified and Gauss-Legendre sphere sample sets (see sphere_samples.hpp).
#include "cgaprt/prt/sphere_samples.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cgaprt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// splitmix64: tiny, well-mixed, and bit-identical on every platform (std distributions are not).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

void push_direction(SphereSamples& s, double cos_theta, double phi, double weight) {
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  s.x.push_back(sin_theta * std::cos(phi));
  s.y.push_back(sin_theta * std::sin(phi));
  s.z.push_back(cos_theta);
  s.weight.push_back(weight);
}

void check_count(std::size_t samples) {
  if (samples == 0) throw std::invalid_argument("samples must be a positive number of directions, got 0");
  if (samples > (std::size_t{1} << 32))
    throw std::invalid_argument("samples=" + std::to_string(samples) + " is absurdly large (limit 2^32)");
}

// Splits `total` items over `parts` rows as evenly as possible; returns the first index of row i.
std::size_t row_start(std::size_t total, std::size_t parts, std::size_t i) { return total * i / parts; }

}  // namespace

SphereSamples stratified_sphere_samples(std::size_t samples, std::uint64_t seed) {
  check_count(samples);
  const std::size_t rows = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(double(samples))));
  SplitMix64 rng{seed};
  SphereSamples s;
  s.x.reserve(samples);
  s.y.reserve(samples);
  s.z.reserve(samples);
  s.weight.reserve(samples);
  const double w = 4.0 * kPi / double(samples);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t begin = row_start(samples, rows, r), end = row_start(samples, rows, r + 1);
    const std::size_t cells = end - begin;
    for (std::size_t c = 0; c < cells; ++c) {
      // u in the row's share of [0, 1) (height proportional to its cell count), v in the cell's phi range.
      const double row_u0 = double(begin) / double(samples), row_u1 = double(end) / double(samples);
      const double uu = row_u0 + (row_u1 - row_u0) * rng.uniform();
      const double vv = (double(c) + rng.uniform()) / double(cells);
      push_direction(s, 1.0 - 2.0 * uu, 2.0 * kPi * vv, w);
    }
  }
  return s;
}

void gauss_legendre(std::size_t n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double x = std::cos(kPi * (double(i) + 0.75) / (double(n) + 0.5));  // Tricomi's initial guess
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;  // P_0, P_1; recurrence up to P_n
      for (std::size_t k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / double(k);
        p0 = p1;
        p1 = pk;
      }
      dp = double(n) * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    nodes[i] = x;
    weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
}

SphereSamples quadrature_sphere_samples(std::size_t samples) {
  check_count(samples);
  const std::size_t rows =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(std::sqrt(double(samples) / 2.0))));
  std::vector<double> nodes, weights;
  gauss_legendre(rows, nodes, weights);
  SphereSamples s;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t count = row_start(samples, rows, r + 1) - row_start(samples, rows, r);
    for (std::size_t c = 0; c < count; ++c)
      push_direction(s, nodes[r], 2.0 * kPi * (double(c) + 0.5) / double(count),
                     weights[r] * 2.0 * kPi / double(count));
  }
  return s;
}

}  // namespace cgaprt
