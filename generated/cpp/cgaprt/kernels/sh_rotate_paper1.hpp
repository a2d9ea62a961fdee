// generated from specs/sh_rotate_paper.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:2ebe41c9741038c0
// regenerate: cgaprt-gen specs/sh_rotate_paper.cga --out generated
// The paper's per-coefficient scaling 'rotation' (specs/sh_rotate_paper.cga) — not a rotation.
// 1 band(s), every shape. Convention: real orthonormal SH, index l(l+1)+m, z-up. The rotor
// q = (w, x, y, z) is R = w - x e23 - y e31 - z e12 (the quaternion; the paper's [a, b, c, d]); the
// function is rotated, g(s) = f(R^-1 s). Coefficients are [coef][channel]; in may equal out.
// CsPhase = false: no Condon-Shortley phase; true: with it (odd m negated in and out).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "cgaprt/kernels/detail/common.hpp"
#include "cgaprt/kernels/detail/staging.hpp"

namespace cgaprt {
namespace kernels {
namespace detail {

// The rotor part: 0 operations; its 0 results are what the per-channel part needs.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_1_setup(T, T, T, T) {
}

// The per-channel part, written once for every shape: 0 operations. Reads in[0..1) and
// writes out[0..1) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_1_apply(In in, Out out) {
  const T c0 = in[0];
  out[0] = c0;
}

// The Condon-Shortley phase does not change this map: it scales each coefficient, and C d C = d for
// a diagonal d (cs is accepted for a uniform API).
// The single set's RGB: the per-channel part once, the three channels in the lanes of one vector
// per coefficient (detail/common.hpp, Rgb), float, from 3 bands (at 2, three scalar passes were
// faster: docs/generator.md). rotate() returns false where there is no such form (double, fewer
// bands, or no vector extension): the per-channel loop runs.
template <class T>
struct sh_rotate_paper_1_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(const T*, T*) { return false; }
};

// One set, q = [4], in/out [1][channels]. Inline in every caller: at this size an out-of-line
// call cost up to 22% (n = 3, bench/).
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_1_single(const T* q, const T* in, T* out, int channels, bool cs) {
  (void)q;
  (void)cs;

  if (channels == 3 && sh_rotate_paper_1_rgb<T>::rotate(in, out)) return;
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_paper_1_apply<T>(Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][1][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_paper_1_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)q, (void)cs;
  copy_sets(n * std::size_t(channels), in, out);
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][1][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_paper_1_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)q, (void)cs;
  copy_sets(n * std::size_t(channels), in, out);
}

// Many sets stored structure-of-arrays (what probe grids and GPU buffers hold): element (set j,
// coefficient k, channel c) at in[(k * channels + c) * ld + j], rotor component i of set j at
// q[i * ld + j] (i = w, x, y, z); ld >= n. No transposes: loads and stores are contiguous. Pad ld
// (e.g. n + 16) when ld * sizeof(T) would be a multiple of 4096: rows 4 KB apart alias in L1 (2x slower).
template <class T>
void sh_rotate_paper_1_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)q, (void)cs;
  for (std::size_t r = 0; r < std::size_t(channels); ++r) copy_sets(n, in + r * ld, out + r * ld);
}

}  // namespace detail

// The paper's method for 1 band(s): c'_i = d_i c_i, d_i = Y_i(R p_i) / Y_i(p_i).
// NOT a rotation (README: the paper, checked); shipped to reproduce the paper's Table 2 and to measure against exact.
// The shapes (layouts as documented on detail::sh_rotate_paper_1_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_1(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_1_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_1_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_1_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_1_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_1_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_1_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_1_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_PAPER_1_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_paper_1_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_1_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_1_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_PAPER_1_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_PAPER_1_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
