// File: runtime/include/cgaprt/prt/sphere_samples.hpp
// Purpose: direction sets with quadrature weights over the unit sphere, shared by SH projection and the
// PRT bake. z-up: theta from +z, phi from +x towards +y. Weights sum to 4*pi, so
// sum_i w_i f(s_i) approximates the integral of f over the sphere.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cgaprt {

struct SphereSamples {
  std::vector<double> x, y, z;  // unit directions, structure of arrays
  std::vector<double> weight;   // solid-angle weight of each direction (sum 4*pi)
  std::size_t size() const { return x.size(); }
};

// Stratified Monte-Carlo (Green 2003, the paper's Section 4): exactly `samples` equal-area strata in
// (cos theta, phi), one uniformly jittered direction in each; weights 4*pi/samples. Rows of strata
// have equal cell counts up to one, each row's height proportional to its count, so every stratum
// has area 4*pi/samples. Deterministic for a given (samples, seed): splitmix64, no std distributions.
SphereSamples stratified_sphere_samples(std::size_t samples, std::uint64_t seed);

// Deterministic product quadrature: Gauss-Legendre in cos theta times uniform phi, exactly `samples`
// directions: rows = max(1, round(sqrt(samples/2))) Gauss-Legendre nodes, the directions split over
// rows as evenly as possible. Exact for polynomials of degree < 2*rows in cos theta and azimuthal
// frequency < (directions per row), i.e. for SH products up to band ~min(rows, samples/rows/2).
SphereSamples quadrature_sphere_samples(std::size_t samples);

// Gauss-Legendre nodes and weights on [-1, 1] (weights sum to 2), by Newton iteration on P_n.
void gauss_legendre(std::size_t n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace cgaprt
