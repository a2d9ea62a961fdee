// generated from specs/sh_rotate_paper.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:2ebe41c9741038c0
// regenerate: cgaprt-gen specs/sh_rotate_paper.cga --out generated
// The paper's per-coefficient scaling 'rotation' (specs/sh_rotate_paper.cga) — not a rotation.
// 3 band(s), every shape. Convention: real orthonormal SH, index l(l+1)+m, z-up. The rotor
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

// The rotor part: 112 operations; its 8 results are what the per-channel part needs.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_3_setup(T R_w, T R_x, T R_y, T R_z, T& d1_out, T& d2_out, T& d3_out, T& d4_out, T& d5_out, T& d6_out, T& d7_out, T& d8_out) {
  const T inv_n2 = (T(1.0) / (R_w * R_w + R_x * R_x + R_y * R_y + R_z * R_z));
  const T m00 = inv_n2 * (R_w * R_w + R_x * R_x - R_y * R_y - R_z * R_z);
  const T m01 = inv_n2 * (-(T(2.0) * R_w * R_z) + T(2.0) * R_x * R_y);
  const T m02 = inv_n2 * (T(2.0) * R_w * R_y + T(2.0) * R_x * R_z);
  const T m10 = inv_n2 * (T(2.0) * R_w * R_z + T(2.0) * R_x * R_y);
  const T m11 = inv_n2 * (R_w * R_w - R_x * R_x + R_y * R_y - R_z * R_z);
  const T m12 = inv_n2 * (-(T(2.0) * R_w * R_x) + T(2.0) * R_y * R_z);
  const T m20 = inv_n2 * (-(T(2.0) * R_w * R_y) + T(2.0) * R_x * R_z);
  const T m21 = inv_n2 * (T(2.0) * R_w * R_x + T(2.0) * R_y * R_z);
  const T m22 = inv_n2 * (R_w * R_w - R_x * R_x - R_y * R_y + R_z * R_z);
  const T r1_y = T(1.0) * m11;
  const T d1 = T(1.0) * r1_y;
  const T r2_z = m22;
  const T y2_p1_0 = T(0.4886025119029199) * r2_z;
  const T d2 = T(2.046653415892977) * y2_p1_0;
  const T r3_x = T(1.0) * m00;
  const T d3 = T(1.0) * r3_x;
  const T r4_x = T(0.7071067811865476) * m00 + T(0.7071067811865476) * m01;
  const T r4_y = T(0.7071067811865476) * m10 + T(0.7071067811865476) * m11;
  const T y4_s2 = T(2.0) * r4_x * r4_y;
  const T d4 = T(1.0) * y4_s2;
  const T r5_y = T(0.7071067811865476) * m11 + T(0.7071067811865476) * m12;
  const T r5_z = T(0.7071067811865476) * m21 + T(0.7071067811865476) * m22;
  const T y5_p2_1 = T(1.0925484305920792) * r5_z;
  const T d5 = T(1.830582465727538) * y5_p2_1 * r5_y;
  const T r6_z = m22;
  const T y6_p1_0 = T(0.4886025119029199) * r6_z;
  const T y6_p2_0 = T(1.9364916731037085) * y6_p1_0 * r6_z - T(0.31539156525252);
  const T d6 = T(1.5853309190424043) * y6_p2_0;
  const T r7_x = T(0.7071067811865476) * m00 + T(0.7071067811865476) * m02;
  const T r7_z = T(0.7071067811865476) * m20 + T(0.7071067811865476) * m22;
  const T y7_p2_1 = T(1.0925484305920792) * r7_z;
  const T d7 = T(1.830582465727538) * y7_p2_1 * r7_x;
  const T r8_x = T(1.0) * m00;
  const T r8_y = T(1.0) * m10;
  const T y8_c2 = r8_x * r8_x - r8_y * r8_y;
  const T d8 = T(1.0) * y8_c2;
  d1_out = d1;
  d2_out = d2;
  d3_out = d3;
  d4_out = d4;
  d5_out = d5;
  d6_out = d6;
  d7_out = d7;
  d8_out = d8;
}

// The per-channel part, written once for every shape: 8 operations. Reads in[0..9) and
// writes out[0..9) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_3_apply(T d1, T d2, T d3, T d4, T d5, T d6, T d7, T d8, In in, Out out) {
  const T c0 = in[0];
  const T c1 = in[1];
  const T c2 = in[2];
  const T c3 = in[3];
  const T c4 = in[4];
  const T c5 = in[5];
  const T c6 = in[6];
  const T c7 = in[7];
  const T c8 = in[8];
  const T v0 = c1 * d1;
  const T v1 = c2 * d2;
  const T v2 = c3 * d3;
  const T v3 = c4 * d4;
  const T v4 = c5 * d5;
  const T v5 = c6 * d6;
  const T v6 = c7 * d7;
  const T v7 = c8 * d8;
  out[0] = c0;
  out[1] = v0;
  out[2] = v1;
  out[3] = v2;
  out[4] = v3;
  out[5] = v4;
  out[6] = v5;
  out[7] = v6;
  out[8] = v7;
}

// The Condon-Shortley phase does not change this map: it scales each coefficient, and C d C = d for
// a diagonal d (cs is accepted for a uniform API).
// The single set's RGB: the per-channel part once, the three channels in the lanes of one vector
// per coefficient (detail/common.hpp, Rgb), float, from 3 bands (at 2, three scalar passes were
// faster: docs/generator.md). rotate() returns false where there is no such form (double, fewer
// bands, or no vector extension): the per-channel loop runs.
template <class T>
struct sh_rotate_paper_3_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_LANE_VECTORS
template <>
struct sh_rotate_paper_3_rgb<float> {
  static CGAPRT_KERNEL_INLINE bool rotate(float e_d1, float e_d2, float e_d3, float e_d4, float e_d5, float e_d6, float e_d7, float e_d8, const float* in, float* out) {
    sh_rotate_paper_3_apply<Rgb>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, RgbIn<9>{in}, RgbOut<9>{out});
    return true;
  }
};
#endif

// One set, q = [4], in/out [9][channels]. Inline in every caller: at this size an out-of-line
// call cost up to 22% (n = 3, bench/).
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_3_single(const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;

  T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
  sh_rotate_paper_3_setup<T>(q[0], q[1], q[2], q[3], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
  if (channels == 3 && sh_rotate_paper_3_rgb<T>::rotate(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, in, out)) return;
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][9][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_paper_3_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(9) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_paper_3_single<T>(q + 4 * s, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_q[4][B];
    staging::load_rows(q + 4 * r0, 4, nb, 4, stage_q);
    if (channels == 1 || channels == 3) {  // one channel or RGB: rotor and coefficient work in one loop
      T stage_in[9 * 3][B], stage_out[9 * 3][B];
      // The counts as constants in each call, so that the inlined transposes unroll.
      if (channels == 1) staging::load_rows(in + r0 * 9, 9, nb, 9, stage_in);
      else staging::load_rows(in + r0 * 27, 27, nb, 27, stage_in);
      if (channels == 1) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
          sh_rotate_paper_3_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
          sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
        }
      } else {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
          sh_rotate_paper_3_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
          sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T, 3>{stage_in + 0, j}, Staged<T, 3>{stage_out + 0, j});
          sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T, 3>{stage_in + 1, j}, Staged<T, 3>{stage_out + 1, j});
          sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T, 3>{stage_in + 2, j}, Staged<T, 3>{stage_out + 2, j});
        }
      }
      if (channels == 1) staging::store_rows(stage_out, 9, out + r0 * 9, 9, nb);
      else staging::store_rows(stage_out, 27, out + r0 * 27, 27, nb);
      continue;
    }
    T stage_rotor[8][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
      sh_rotate_paper_3_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
      stage_rotor[0][j] = e_d1;
      stage_rotor[1][j] = e_d2;
      stage_rotor[2][j] = e_d3;
      stage_rotor[3][j] = e_d4;
      stage_rotor[4][j] = e_d5;
      stage_rotor[5][j] = e_d6;
      stage_rotor[6][j] = e_d7;
      stage_rotor[7][j] = e_d8;
    }
    T stage_in[9 * kMaxStagedChannels][B], stage_out[9 * kMaxStagedChannels][B];
    const int count = 9 * channels;  // whole sets in, whole sets out; column K * channels + ch
    const std::size_t c = std::size_t(channels);
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    for (std::size_t ch = 0; ch < c; ++ch) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1 = stage_rotor[0][j], e_d2 = stage_rotor[1][j], e_d3 = stage_rotor[2][j], e_d4 = stage_rotor[3][j], e_d5 = stage_rotor[4][j], e_d6 = stage_rotor[5][j], e_d7 = stage_rotor[6][j], e_d8 = stage_rotor[7][j];
        sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][9][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_paper_3_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(9) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_paper_3_single<T>(q, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  (void)cs;
  T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
  sh_rotate_paper_3_setup<T>(q[0], q[1], q[2], q[3], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
  const std::size_t c = std::size_t(channels);
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_in[9 * kMaxStagedChannels][B], stage_out[9 * kMaxStagedChannels][B];
    const int count = 9 * channels;  // column K * channels + ch; the rotor part is loop-invariant
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j)
        sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
    } else if (channels == 3) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T, 3>{stage_in + ch, j}, Staged<T, 3>{stage_out + ch, j});
      }
    } else {
      for (std::size_t ch = 0; ch < c; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets stored structure-of-arrays (what probe grids and GPU buffers hold): element (set j,
// coefficient k, channel c) at in[(k * channels + c) * ld + j], rotor component i of set j at
// q[i * ld + j] (i = w, x, y, z); ld >= n. No transposes: loads and stores are contiguous. Pad ld
// (e.g. n + 16) when ld * sizeof(T) would be a multiple of 4096: rows 4 KB apart alias in L1 (2x slower).
template <class T>
void sh_rotate_paper_3_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;
  const std::size_t c = std::size_t(channels), cld = c * ld;
  if (channels == 1) {
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
      sh_rotate_paper_3_setup<T>(q[j], q[ld + j], q[2 * ld + j], q[3 * ld + j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
      sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Strided<const T>{in + j, ld}, Strided<T>{out + j, ld});
    }
    return;
  }
  if (channels == 3) {  // RGB: the rotor part once, then the three channels, in one loop
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
      sh_rotate_paper_3_setup<T>(q[j], q[ld + j], q[2 * ld + j], q[3 * ld + j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
      sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Strided<const T>{in + 0 * ld + j, cld}, Strided<T>{out + 0 * ld + j, cld});
      sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Strided<const T>{in + 1 * ld + j, cld}, Strided<T>{out + 1 * ld + j, cld});
      sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Strided<const T>{in + 2 * ld + j, cld}, Strided<T>{out + 2 * ld + j, cld});
    }
    return;
  }
  constexpr std::size_t B = kBlock;
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_rotor[8][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < nb; ++j) {
      const std::size_t s = r0 + j;
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8;
      sh_rotate_paper_3_setup<T>(q[s], q[ld + s], q[2 * ld + s], q[3 * ld + s], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8);
      stage_rotor[0][j] = e_d1;
      stage_rotor[1][j] = e_d2;
      stage_rotor[2][j] = e_d3;
      stage_rotor[3][j] = e_d4;
      stage_rotor[4][j] = e_d5;
      stage_rotor[5][j] = e_d6;
      stage_rotor[6][j] = e_d7;
      stage_rotor[7][j] = e_d8;
    }
    for (std::size_t ch = 0; ch < c; ++ch) {
      const T* ci = in + ch * ld + r0;
      T* co = out + ch * ld + r0;
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < nb; ++j) {
        T e_d1 = stage_rotor[0][j], e_d2 = stage_rotor[1][j], e_d3 = stage_rotor[2][j], e_d4 = stage_rotor[3][j], e_d5 = stage_rotor[4][j], e_d6 = stage_rotor[5][j], e_d7 = stage_rotor[6][j], e_d8 = stage_rotor[7][j];
        sh_rotate_paper_3_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, Strided<const T>{ci + j, cld}, Strided<T>{co + j, cld});
      }
    }
  }
}

}  // namespace detail

// The paper's method for 3 band(s): c'_i = d_i c_i, d_i = Y_i(R p_i) / Y_i(p_i).
// NOT a rotation (README: the paper, checked); shipped to reproduce the paper's Table 2 and to measure against exact.
// The shapes (layouts as documented on detail::sh_rotate_paper_3_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_3(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_3_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_3_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_3_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_3_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_3_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_3_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_3_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_PAPER_3_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_paper_3_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_3_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_3_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_PAPER_3_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_PAPER_3_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
