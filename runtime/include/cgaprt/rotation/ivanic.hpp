// File: runtime/include/cgaprt/rotation/ivanic.hpp
// Purpose: the Ivanic-Ruedenberg SH rotation (J. Phys. Chem. 100, 6342 (1996), with the errata of
// J. Phys. Chem. A 102, 9099 (1998)), written plainly for any band count: the baseline the
// generated rotor kernels are measured against, and an independent second reference for them.
//
// Conventions (cgaprt's, see python/cgaprt/conventions.py): real orthonormal SH, flat index
// l(l+1)+m, band 1 ordered (y, z, x), z-up. The recurrence itself is written for real SH WITHOUT
// the Condon-Shortley phase (its band-1 block is the 3x3 rotation matrix with rows and columns
// permuted into (y, z, x) order); cs_phase=true returns C D C with C = diag((-1)^m).
// Semantics: the blocks rotate the FUNCTION by the rotation matrix M, g(s) = f(M^T s):
// c'_{l,m'} = sum_m D_l[m'][m] c_{l,m}. Block layout: see sh_rotation_matrix.hpp (packed blocks).
#pragma once

#include <vector>

#include "cgaprt/rotation/rotor.hpp"
#include "cgaprt/rotation/sh_rotation_matrix.hpp"

namespace cgaprt {

// Writes the blocks D_0..D_{bands-1} for the proper rotation matrix m (row-major, acting on column
// vectors) into packed[sh_rotation_packed_size(bands)]. No allocation; any bands >= 1 (throws
// std::invalid_argument otherwise). The matrix is used as given (not re-orthonormalised).
template <class T>
void ivanic_rotation_blocks(int bands, bool cs_phase, const T m[9], T* packed);

template <class T>
std::vector<T> ivanic_rotation_blocks(int bands, bool cs_phase, const T m[9]) {
  std::vector<T> packed(sh_rotation_packed_size(bands));
  ivanic_rotation_blocks(bands, cs_phase, m, packed.data());
  return packed;
}

// Same blocks from a rotor (its .matrix()).
template <class T>
std::vector<T> ivanic_rotation_blocks(int bands, bool cs_phase, const Rotor<T>& r) {
  const auto m = r.matrix();
  return ivanic_rotation_blocks(bands, cs_phase, m.data());
}

// One coefficient set: builds the blocks from the unit rotor q = (w, x, y, z) into `workspace`
// (sh_rotation_packed_size(bands) values; nullptr = allocate) and applies them.
// in/out: [coef][channel], bands^2 * channels values; in == out is allowed.
template <class T>
void sh_rotate_ivanic(int bands, bool cs_phase, const T q[4], const T* in, T* out, int channels,
                      T* workspace = nullptr);

}  // namespace cgaprt
