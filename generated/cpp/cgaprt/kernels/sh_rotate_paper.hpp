// generated from specs/sh_rotate_paper.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:2ebe41c9741038c0
// regenerate: cgaprt-gen specs/sh_rotate_paper.cga --out generated
// The paper's per-coefficient scaling 'rotation' (specs/sh_rotate_paper.cga) — not a rotation.
// Every band count 1..8 behind one run-time `bands` argument; include sh_rotate_paperN.hpp instead for one
// band count (a few kilobytes each). Convention: real orthonormal SH, index l(l+1)+m, z-up. The rotor
// q = (w, x, y, z) is R = w - x e23 - y e31 - z e12 (the quaternion; the paper's [a, b, c, d]); the
// function is rotated, g(s) = f(R^-1 s). Coefficients are [coef][channel]: in[k * channels + c],
// bands^2 * channels values; in may equal out. cs_phase = false: no Condon-Shortley phase; true: with it.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

#include "cgaprt/kernels/sh_rotate_paper1.hpp"
#include "cgaprt/kernels/sh_rotate_paper2.hpp"
#include "cgaprt/kernels/sh_rotate_paper3.hpp"
#include "cgaprt/kernels/sh_rotate_paper4.hpp"
#include "cgaprt/kernels/sh_rotate_paper5.hpp"
#include "cgaprt/kernels/sh_rotate_paper6.hpp"
#include "cgaprt/kernels/sh_rotate_paper7.hpp"
#include "cgaprt/kernels/sh_rotate_paper8.hpp"

namespace cgaprt {
namespace kernels {

// Runtime dispatch over band count and convention; always inline (clang kept it out of line, a call
// per set).
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_paper(int bands, bool cs_phase, const T* q, const T* in, T* out, int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_paper_1_single<T>(q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_paper_2_single<T>(q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_paper_3_single<T>(q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_paper_4_single<T>(q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_paper_5_single<T>(q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_paper_6_single<T>(q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_paper_7_single<T>(q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_paper_8_single<T>(q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

// Batched dispatch: n coefficient sets, one rotor each (q [n][4], in/out [n][bands^2][channels]).
template <class T>
inline void sh_rotate_paper_many(int bands, bool cs_phase, std::size_t n, const T* q, const T* in, T* out, int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_paper_1_many<T>(n, q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_paper_2_many<T>(n, q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_paper_3_many<T>(n, q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_paper_4_many<T>(n, q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_paper_5_many<T>(n, q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_paper_6_many<T>(n, q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_paper_7_many<T>(n, q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_paper_8_many<T>(n, q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

// One rotor for n sets (layout as in _many, q is [4]).
template <class T>
inline void sh_rotate_paper_one_rotor(int bands, bool cs_phase, std::size_t n, const T* q, const T* in, T* out, int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_paper_1_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_paper_2_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_paper_3_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_paper_4_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_paper_5_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_paper_6_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_paper_7_one_rotor<T>(n, q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_paper_8_one_rotor<T>(n, q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

// Structure-of-arrays dispatch (layout as in the _soa kernels).
template <class T>
inline void sh_rotate_paper_soa(int bands, bool cs_phase, std::size_t n, std::size_t ld, const T* q, const T* in, T* out,
                          int channels) {
  switch (bands) {
    case 1: return detail::sh_rotate_paper_1_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 2: return detail::sh_rotate_paper_2_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 3: return detail::sh_rotate_paper_3_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 4: return detail::sh_rotate_paper_4_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 5: return detail::sh_rotate_paper_5_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 6: return detail::sh_rotate_paper_6_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 7: return detail::sh_rotate_paper_7_soa<T>(n, ld, q, in, out, channels, cs_phase);
    case 8: return detail::sh_rotate_paper_8_soa<T>(n, ld, q, in, out, channels, cs_phase);
    default:
      detail::throw_bands(bands, 8);
  }
}

}  // namespace kernels
}  // namespace cgaprt
