// File: runtime/include/cgaprt/rotation/sh_rotation_matrix.hpp
// Purpose: rotating many SH coefficient sets: the packed block-diagonal rotation matrix (one rotor,
// many sets: probes, SH-coloured splats) and the batched one-rotor-per-set path (per-frame lights,
// probe grids), for the exact kernel, the paper's method and the Ivanic-Ruedenberg baseline.
//
// Conventions: real orthonormal SH, flat index l(l+1)+m, z-up; cs_phase selects the coefficients'
// sign convention (false: no Condon-Shortley phase, cgaprt's default). Rotors are unit (w, x, y, z),
// R = w - x e23 - y e31 - z e12 (rotor.hpp). Every path rotates the FUNCTION: g(s) = f(R^-1 s).
// Coefficient sets are laid out [coef][channel] (bands^2 * channels values; RGB: channels = 3, one
// rotation applied to all channels); many sets are consecutive: [set][coef][channel].
//
// Packed block layout (the rotation matrix is block-diagonal, one (2l+1)x(2l+1) block per band):
//   blocks D_0, D_1, ..., D_{bands-1} stored one after another, each row-major;
//   block l starts at sh_rotation_block_offset(l) = l(2l-1)(2l+1)/3 = sum_{k<l} (2k+1)^2;
//   D_l[m'][m] (m', m in -l..l) is packed[offset(l) + (m'+l)(2l+1) + (m+l)];
//   c'_{l,m'} = sum_m D_l[m'][m] c_{l,m}. Total size sh_rotation_packed_size(bands)
//   = bands(2 bands - 1)(2 bands + 1)/3 (1, 10, 35, 84, 165, 286, 455, 680 for bands 1..8),
//   against bands^4 for the dense matrix.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace cgaprt {

constexpr std::size_t sh_rotation_block_offset(int l) {
  return static_cast<std::size_t>(l) * (2 * l - 1) * (2 * l + 1) / 3;
}
constexpr std::size_t sh_rotation_packed_size(int bands) { return sh_rotation_block_offset(bands); }

// exact: the generated kernel cgaprt::kernels::sh_rotate (a true rotation; the default).
// paper: cgaprt::kernels::sh_rotate_paper, the paper's Section 3.3 method. NOT a rotation: it scales
//        each coefficient and never mixes coefficients within a band (README.md ("The paper, checked")); kept
//        to reproduce and measure the paper.
// ivanic: the Ivanic-Ruedenberg recurrence (ivanic.hpp), runtime baseline for any band count.
enum class RotationMethod { exact, paper, ivanic };
RotationMethod rotation_method_from_string(const std::string& name);  // "exact" | "paper" | "ivanic"
const char* to_string(RotationMethod method);

// Largest band count a method supports (the generated kernels' max_bands; Ivanic: any, capped at 64).
int rotation_max_bands(RotationMethod method);

// One set: out = rotation of in by the unit rotor q. in == out is allowed.
template <class T>
void sh_rotate(RotationMethod method, int bands, bool cs_phase, const T q[4], const T* in, T* out, int channels);

// The packed blocks (layout above) of the rotation by the unit rotor q. For exact and paper they are
// read off the kernel by rotating the bands^2 unit basis vectors in one call (channels = bands^2), so
// they are the kernel's linear map exactly (the paper's map is diagonal; its off-diagonal entries are 0).
template <class T>
void sh_rotation_matrix(RotationMethod method, int bands, bool cs_phase, const T q[4], T* packed);
template <class T>
std::vector<T> sh_rotation_matrix(RotationMethod method, int bands, bool cs_phase, const T q[4]) {
  std::vector<T> packed(sh_rotation_packed_size(bands));
  sh_rotation_matrix(method, bands, cs_phase, q, packed.data());
  return packed;
}

// One rotor for many sets through its matrix: applies packed blocks to `sets` consecutive sets
// ([set][coef][channel]), 8 at a time as vectors. threads: 0 = default_thread_count(), 1 = calling thread.
// in == out is allowed (each set is read fully before it is written).
template <class T>
void apply_sh_rotation_matrix(int bands, const T* packed, std::size_t sets, const T* in, T* out, int channels,
                              int threads = 1);

// Path (a), one rotor per set: q is [sets][4] (unit rotors), in/out [set][coef][channel].
// in == out is allowed.
template <class T>
void sh_rotate_batch(RotationMethod method, int bands, bool cs_phase, std::size_t sets, const T* q, const T* in, T* out,
                     int channels, int threads = 1);

// Either path, chosen for the caller: `rotors` is 1 (the same rotor for every set) or `sets`.
// One rotor, exact or paper: the generated one-rotor kernels (kernels::sh_rotate_one_rotor: the
// rotor part once, the per-channel part vectorised across sets), faster than applying the packed
// matrix (docs/benchmarks.md: exact (b) one rotor against exact (b) packed matrix). One rotor,
// ivanic: the packed matrix for at least matrix_path_min_sets(bands) sets (building it costs about
// bands^2 single-channel rotations), path (a) with the rotor repeated below that. Otherwise path (a).
std::size_t matrix_path_min_sets(int bands);
template <class T>
void sh_rotate_sets(RotationMethod method, int bands, bool cs_phase, std::size_t rotors, const T* q, std::size_t sets,
                    const T* in, T* out, int channels, int threads = 1);

}  // namespace cgaprt
