// File: runtime/include/cgaprt/prt/projection.hpp
// Purpose: SH projection of functions sampled on the sphere: c_i = sum_n w_n f(s_n) Y_i(s_n), the
// quadrature form of c_i = integral of f Y_i over the sphere (real orthonormal SH, l(l+1)+m order,
// z-up). Used with the sample sets of sphere_samples.hpp (stratified Monte-Carlo or Gauss-Legendre).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "cgaprt/prt/sphere_samples.hpp"

namespace cgaprt {

enum class ProjectionMethod {
  quadrature,  // quadrature_sphere_samples: deterministic Gauss-Legendre in cos(theta) x uniform phi
  montecarlo,  // stratified_sphere_samples: Green 2003 / the paper's Section 4, seeded
};

// Sums in fixed blocks of this many samples, added in block order: the result is the same for every
// thread count.
inline constexpr std::size_t projection_block = 4096;

// Weighted SH sums of sampled values. dirs [n][3] unit directions, weights [n], values [n][channels]
// (T = float or double); returns [bands^2][channels] doubles. cs_phase as in the SH kernels (false: no
// Condon-Shortley phase). Throws std::invalid_argument on bad bands / channels or a non-finite value.
template <class T>
std::vector<double> project_samples(int bands, bool cs_phase, std::size_t n, const double* dirs, const double* weights,
                                    const T* values, int channels, int threads = 0);

// Projects a C++ function. f(n, x, y, z, out) fills out[n][channels] for n directions (structure of
// arrays); it is called from one thread at a time, on blocks of at most projection_block directions.
// `samples` is the total number of directions for both methods; `seed` is used by montecarlo only.
std::vector<double> project_function(
    const std::function<void(std::size_t, const double*, const double*, const double*, double*)>& f, int channels,
    int bands, ProjectionMethod method, std::size_t samples, std::uint64_t seed, bool cs_phase, int threads = 0);

// The sample set a method uses (exactly `samples` directions, weights summing to 4 pi).
SphereSamples projection_samples(ProjectionMethod method, std::size_t samples, std::uint64_t seed);

}  // namespace cgaprt
