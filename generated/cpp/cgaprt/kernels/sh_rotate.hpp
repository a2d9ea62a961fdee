// generated from specs/sh_rotate.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:bc19a37e0bd069de
// regenerate: cgaprt-gen specs/sh_rotate.cga --out generated
// Exact SH rotation from a rotor (specs/sh_rotate.cga, generator/families/rotation/exact.py).
// Every band count 1..8 behind one run-time `bands` argument; include sh_rotateN.hpp instead for one
// band count (a few kilobytes each). Convention: real orthonormal SH, index l(l+1)+m, z-up. The rotor
// q = (w, x, y, z) is R = w - x e23 - y e31 - z e12 (the quaternion; the paper's [a, b, c, d]); the
// function is rotated, g(s) = f(R^-1 s). Coefficients are [coef][channel]: in[k * channels + c],
// bands^2 * channels values; in may equal out. cs_phase = false: no Condon-Shortley phase; true: with it.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

#include "cgaprt/kernels/sh_rotate1.hpp"
#include "cgaprt/kernels/sh_rotate2.hpp"
#include "cgaprt/kernels/sh_rotate3.hpp"
#include "cgaprt/kernels/sh_rotate4.hpp"
#include "cgaprt/kernels/sh_rotate5.hpp"
#include "cgaprt/kernels/sh_rotate6.hpp"
#include "cgaprt/kernels/sh_rotate7.hpp"
#include "cgaprt/kernels/sh_rotate8.hpp"

namespace cgaprt {
namespace kernels {

// Runtime dispatch over band count and convention; always inline (clang kept it out of line, a call
// per set).
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate(int bands, bool cs_phase, const T* q, const T* in, T* out, int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_1_single<T>(q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_2_single<T>(q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_3_single<T>(q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_4_single<T>(q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_5_single<T>(q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_6_single<T>(q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_7_single<T>(q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_8_single<T>(q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

// Batched dispatch: n coefficient sets, one rotor each (q [n][4], in/out [n][bands^2][channels]).
template <class T>
inline void sh_rotate_many(int bands, bool cs_phase, std::size_t n, const T* q, const T* in, T* out, int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_1_many<T>(n, q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_2_many<T>(n, q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_3_many<T>(n, q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_4_many<T>(n, q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_5_many<T>(n, q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_6_many<T>(n, q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_7_many<T>(n, q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_8_many<T>(n, q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

// One rotor for n sets (layout as in _many, q is [4]).
template <class T>
inline void sh_rotate_one_rotor(int bands, bool cs_phase, std::size_t n, const T* q, const T* in, T* out, int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_1_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_2_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_3_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_4_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_5_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_6_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_7_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_8_one_rotor<T>(n, q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

// Structure-of-arrays dispatch (layout as in the _soa kernels).
template <class T>
inline void sh_rotate_soa(int bands, bool cs_phase, std::size_t n, std::size_t ld, const T* q, const T* in, T* out,
                          int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_1_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_2_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_3_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_4_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_5_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_6_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_7_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_8_soa<T>(n, ld, q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

}  // namespace kernels
}  // namespace cgaprt
