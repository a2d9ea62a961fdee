// generated from specs/sh_rotate.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:bc19a37e0bd069de
// regenerate: cgaprt-gen specs/sh_rotate.cga --out generated
// Exact SH rotation from a rotor (specs/sh_rotate.cga, generator/families/rotation/exact.py).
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

// The rotor part: 45 operations; its 9 results are what the per-channel part needs.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_3_setup(T R_w, T R_x, T R_y, T R_z, T& d1_00_out, T& d1_01_out, T& d1_02_out, T& d1_10_out, T& d1_11_out, T& d1_12_out, T& d1_20_out, T& d1_21_out, T& d1_22_out) {
  const T k0 = R_x * R_x;
  const T k1 = R_z * R_z;
  const T k2 = R_w * R_w;
  const T k3 = R_y * R_y;
  const T k4 = k2 + k3;
  const T k5 = -k0;
  const T k6 = -k1;
  const T k7 = T(2.0) * R_w;
  const T k8 = R_x * k7;
  const T k9 = R_z * k7;
  const T k10 = T(2.0) * R_y;
  const T k11 = k2 - k3;
  const T k12 = R_y * k7;
  const T n2 = k0 + k1 + k4;
  const T inv_n2 = (T(1.0) / n2);
  const T d1_00 = inv_n2 * (k4 + k5 + k6);
  const T d1_01 = inv_n2 * (-k8 + T(2.0) * R_y * R_z);
  const T d1_02 = inv_n2 * (k9 + R_x * k10);
  const T d1_10 = inv_n2 * (k8 + R_z * k10);
  const T d1_11 = inv_n2 * (k1 + k11 + k5);
  const T d1_12 = inv_n2 * (-k12 + T(2.0) * R_x * R_z);
  const T d1_20 = inv_n2 * (-k9 + T(2.0) * R_x * R_y);
  const T d1_21 = inv_n2 * (k12 + T(2.0) * R_x * R_z);
  const T d1_22 = inv_n2 * (k0 + k11 + k6);
  d1_00_out = d1_00;
  d1_01_out = d1_01;
  d1_02_out = d1_02;
  d1_10_out = d1_10;
  d1_11_out = d1_11;
  d1_12_out = d1_12;
  d1_20_out = d1_20;
  d1_21_out = d1_21;
  d1_22_out = d1_22;
}

// The per-channel part, written once for every shape: 95 operations. Reads in[0..9) and
// writes out[0..9) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_3_apply(T d1_00, T d1_01, T d1_02, T d1_10, T d1_11, T d1_12, T d1_20, T d1_21, T d1_22, In in, Out out) {
  const T c0 = in[0];
  const T c1 = in[1];
  const T c2 = in[2];
  const T c3 = in[3];
  const T c4 = in[4];
  const T c5 = in[5];
  const T c6 = in[6];
  const T c7 = in[7];
  const T c8 = in[8];
  const T v0 = c1 * d1_00 + c2 * d1_01 + c3 * d1_02;
  const T v1 = c1 * d1_10 + c2 * d1_11 + c3 * d1_12;
  const T v2 = c1 * d1_20 + c2 * d1_21 + c3 * d1_22;
  const T v3 = T(0.5773502691896257) * c6;
  const T v4 = c8 - v3;
  const T v5 = -c8 - v3;
  const T v6 = T(2.0) * v3;
  const T v7 = c4 * d1_20 + c7 * d1_21 + d1_22 * v4;
  const T v8 = c4 * d1_00 + c7 * d1_01 + d1_02 * v4;
  const T v9 = c4 * d1_10 + c7 * d1_11 + d1_12 * v4;
  const T v10 = c4 * d1_22 + c5 * d1_21 + d1_20 * v5;
  const T v11 = c4 * d1_02 + c5 * d1_01 + d1_00 * v5;
  const T v12 = c4 * d1_12 + c5 * d1_11 + d1_10 * v5;
  const T v13 = c5 * d1_20 + c7 * d1_22 + d1_21 * v6;
  const T v14 = c5 * d1_00 + c7 * d1_02 + d1_01 * v6;
  const T v15 = c5 * d1_10 + c7 * d1_12 + d1_11 * v6;
  const T v16 = d1_20 * v10 + d1_21 * v13 + d1_22 * v7;
  const T v17 = d1_00 * v11 + d1_01 * v14 + d1_02 * v8;
  const T v18 = d1_20 * v11 + d1_21 * v14 + d1_22 * v8;
  const T v19 = d1_00 * v12 + d1_01 * v15 + d1_02 * v9;
  const T v20 = d1_20 * v12 + d1_21 * v15 + d1_22 * v9;
  const T v21 = -(T(0.8660254037844386) * v16) - T(0.8660254037844386) * v17;
  const T v22 = T(0.5) * v16 - T(0.5) * v17;
  out[0] = c0;
  out[1] = v0;
  out[2] = v1;
  out[3] = v2;
  out[4] = v18;
  out[5] = v19;
  out[6] = v21;
  out[7] = v20;
  out[8] = v22;
}

// The Condon-Shortley variant C D(R) C, C = diag((-1)^m), is itself a rotation: C = D(Z) for Z the
// half turn about z, so C D(R) C = D(Z R Z), the rotor (w, -x, -y, z). One body serves both
// conventions; cs only negates two rotor components (a sign flip, no multiply in the latency chain).
// The float single set, one channel, as 3x3 matrix products in 4-lane vectors holding columns (generator/
// families/rotation/columns.py): 44 scalar and 38 vector operations, 14 broadcasts, 3 stores.
// rotate() returns false where there is no such form (double, or no vector extension): the scalar path runs.
template <class T>
struct sh_rotate_3_columns {
  static constexpr bool available = false;
  static CGAPRT_KERNEL_INLINE bool rotate(const T*, bool, const T*, T*) { return false; }
};
#if CGAPRT_LANE_VECTORS
template <>
struct sh_rotate_3_columns<float> {
  static constexpr bool available = true;
  typedef float T;
  typedef LaneVector<T, 4>::type V;
  // q = (w, x, y, z), cs negating x and y; in may equal out: every read comes before the stores.
  static CGAPRT_KERNEL_INLINE bool rotate(const T* q, bool cs, const T* in, T* out) {
    const T R_w = q[0], R_x = cs ? -q[1] : q[1], R_y = cs ? -q[2] : q[2], R_z = q[3];
    const T k0 = R_y * R_y;
    const T k1 = R_z * R_z;
    const T k2 = R_w * R_w;
    const T k3 = R_x * R_x;
    const T k4 = k2 + k3;
    const T k5 = -k0;
    const T k6 = -k1;
    const T k7 = T(2.0) * R_w;
    const T k8 = R_z * k7;
    const T k9 = T(2.0) * R_x;
    const T k10 = R_y * k7;
    const T k11 = k2 - k3;
    const T k12 = R_x * k7;
    const T n2 = k0 + k1 + k4, inv = T(1) / n2;
    const V m0 = V{k4 + k5 + k6, k8 + R_y * k9, -k10 + T(2.0) * R_x * R_z, T(0)}, m1 = V{-k8 + T(2.0) * R_x * R_y, k0 + k11 + k6, k12 + T(2.0) * R_y * R_z, T(0)}, m2 = V{k10 + R_z * k9, -k12 + T(2.0) * R_y * R_z, k1 + k11 + k5, T(0)};
    const V vinv = inv - V{}, vinv2 = vinv * vinv;
    const V r = (m0 * (in[3] - V{}) + m1 * (in[1] - V{}) + m2 * (in[2] - V{})) * vinv;
    const V c4 = (in[4] - V{}), c5 = (in[5] - V{}), c6 = (in[6] - V{}), c7 = (in[7] - V{}), c8 = (in[8] - V{});
    const V s0 = T(0.5773502691896257) * c6;
    const V s1 = c8 - s0;
    const V s2 = -c8 - s0;
    const V s3 = T(2.0) * s0;
    const V p0 = m0 * s1 + m1 * c4 + m2 * c7;
    const V p1 = m0 * c4 + m1 * s2 + m2 * c5;
    const V p2 = m0 * c7 + m1 * c5 + m2 * s3;
    const V u0 = (p0 * __builtin_shufflevector(m0, m0, 0, 0, 0, 0) + p1 * __builtin_shufflevector(m1, m1, 0, 0, 0, 0) + p2 * __builtin_shufflevector(m2, m2, 0, 0, 0, 0)) * vinv2;
    const V u1 = (p0 * __builtin_shufflevector(m0, m0, 1, 1, 1, 1) + p1 * __builtin_shufflevector(m1, m1, 1, 1, 1, 1) + p2 * __builtin_shufflevector(m2, m2, 1, 1, 1, 1)) * vinv2;
    const T xx = u0[0], yy = u1[1];
    const T o0 = -(T(0.8660254037844386) * xx) - T(0.8660254037844386) * yy;
    const T o1 = T(0.5) * xx - T(0.5) * yy;
    const V lo = __builtin_shufflevector((in[0] - V{}), r, 0, 5, 6, 4);
    V hi = __builtin_shufflevector(u0, u1, 1, 6, 0, 2);  // xy, yz, -, xz
    hi[2] = o0;
    lanes_store(out, lo);
    lanes_store(out + 4, hi);
    out[8] = o1;
    return true;
  }
};
#endif

// The single set's RGB: the per-channel part once, the three channels in the lanes of one vector
// per coefficient (detail/common.hpp, Rgb), float, from 3 bands (at 2, three scalar passes were
// faster: docs/generator.md). rotate() returns false where there is no such form (double, fewer
// bands, or no vector extension): the per-channel loop runs.
template <class T>
struct sh_rotate_3_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_LANE_VECTORS
template <>
struct sh_rotate_3_rgb<float> {
  static CGAPRT_KERNEL_INLINE bool rotate(float e_d1_00, float e_d1_01, float e_d1_02, float e_d1_10, float e_d1_11, float e_d1_12, float e_d1_20, float e_d1_21, float e_d1_22, const float* in, float* out) {
    sh_rotate_3_apply<Rgb>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, RgbIn<9>{in}, RgbOut<9>{out});
    return true;
  }
};
#endif

// One set, q = [4], in/out [9][channels]. Inline in every caller: at this size an out-of-line
// call cost up to 22% (n = 3, bench/).
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_3_single(const T* q, const T* in, T* out, int channels, bool cs) {

  if (channels == 1 && sh_rotate_3_columns<T>::rotate(q, cs, in, out)) return;
  T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
  sh_rotate_3_setup<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
  // The exact rotation: one channel and RGB with their strides as constants, so the compiler
  // vectorises within the set; the paper's diagonal map got slower that way, so it keeps the
  // run-time stride (docs/generator-experiments.md, "Smaller choices").
  if (channels == 1) {
    sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{in, 1}, Strided<T>{out, 1});
    return;
  }
  if (channels == 3) {
    if (sh_rotate_3_rgb<T>::rotate(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, in, out)) return;
    for (std::size_t ch = 0; ch < 3; ++ch)
      sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{in + ch, 3}, Strided<T>{out + ch, 3});
    return;
  }
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][9][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_3_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(9) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_3_single<T>(q + 4 * s, in + s * stride, out + s * stride, channels, cs);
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
          T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
          sh_rotate_3_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
          sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
        }
      } else {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
          sh_rotate_3_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
          sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T, 3>{stage_in + 0, j}, Staged<T, 3>{stage_out + 0, j});
          sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T, 3>{stage_in + 1, j}, Staged<T, 3>{stage_out + 1, j});
          sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T, 3>{stage_in + 2, j}, Staged<T, 3>{stage_out + 2, j});
        }
      }
      if (channels == 1) staging::store_rows(stage_out, 9, out + r0 * 9, 9, nb);
      else staging::store_rows(stage_out, 27, out + r0 * 27, 27, nb);
      continue;
    }
    T stage_rotor[9][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
      sh_rotate_3_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
      stage_rotor[0][j] = e_d1_00;
      stage_rotor[1][j] = e_d1_01;
      stage_rotor[2][j] = e_d1_02;
      stage_rotor[3][j] = e_d1_10;
      stage_rotor[4][j] = e_d1_11;
      stage_rotor[5][j] = e_d1_12;
      stage_rotor[6][j] = e_d1_20;
      stage_rotor[7][j] = e_d1_21;
      stage_rotor[8][j] = e_d1_22;
    }
    T stage_in[9 * kMaxStagedChannels][B], stage_out[9 * kMaxStagedChannels][B];
    const int count = 9 * channels;  // whole sets in, whole sets out; column K * channels + ch
    const std::size_t c = std::size_t(channels);
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    for (std::size_t ch = 0; ch < c; ++ch) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_00 = stage_rotor[0][j], e_d1_01 = stage_rotor[1][j], e_d1_02 = stage_rotor[2][j], e_d1_10 = stage_rotor[3][j], e_d1_11 = stage_rotor[4][j], e_d1_12 = stage_rotor[5][j], e_d1_20 = stage_rotor[6][j], e_d1_21 = stage_rotor[7][j], e_d1_22 = stage_rotor[8][j];
        sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][9][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_3_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(9) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_3_single<T>(q, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
  sh_rotate_3_setup<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
  const std::size_t c = std::size_t(channels);
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_in[9 * kMaxStagedChannels][B], stage_out[9 * kMaxStagedChannels][B];
    const int count = 9 * channels;  // column K * channels + ch; the rotor part is loop-invariant
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j)
        sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
    } else if (channels == 3) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T, 3>{stage_in + ch, j}, Staged<T, 3>{stage_out + ch, j});
      }
    } else {
      for (std::size_t ch = 0; ch < c; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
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
void sh_rotate_3_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  const std::size_t c = std::size_t(channels), cld = c * ld;
  if (channels == 1) {
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
      sh_rotate_3_setup<T>(q[j], sx * q[ld + j], sx * q[2 * ld + j], q[3 * ld + j], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
      sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{in + j, ld}, Strided<T>{out + j, ld});
    }
    return;
  }
  if (channels == 3) {  // RGB: the rotor part once, then the three channels, in one loop
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
      sh_rotate_3_setup<T>(q[j], sx * q[ld + j], sx * q[2 * ld + j], q[3 * ld + j], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
      sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{in + 0 * ld + j, cld}, Strided<T>{out + 0 * ld + j, cld});
      sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{in + 1 * ld + j, cld}, Strided<T>{out + 1 * ld + j, cld});
      sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{in + 2 * ld + j, cld}, Strided<T>{out + 2 * ld + j, cld});
    }
    return;
  }
  constexpr std::size_t B = kBlock;
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_rotor[9][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < nb; ++j) {
      const std::size_t s = r0 + j;
      T e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22;
      sh_rotate_3_setup<T>(q[s], sx * q[ld + s], sx * q[2 * ld + s], q[3 * ld + s], e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22);
      stage_rotor[0][j] = e_d1_00;
      stage_rotor[1][j] = e_d1_01;
      stage_rotor[2][j] = e_d1_02;
      stage_rotor[3][j] = e_d1_10;
      stage_rotor[4][j] = e_d1_11;
      stage_rotor[5][j] = e_d1_12;
      stage_rotor[6][j] = e_d1_20;
      stage_rotor[7][j] = e_d1_21;
      stage_rotor[8][j] = e_d1_22;
    }
    for (std::size_t ch = 0; ch < c; ++ch) {
      const T* ci = in + ch * ld + r0;
      T* co = out + ch * ld + r0;
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < nb; ++j) {
        T e_d1_00 = stage_rotor[0][j], e_d1_01 = stage_rotor[1][j], e_d1_02 = stage_rotor[2][j], e_d1_10 = stage_rotor[3][j], e_d1_11 = stage_rotor[4][j], e_d1_12 = stage_rotor[5][j], e_d1_20 = stage_rotor[6][j], e_d1_21 = stage_rotor[7][j], e_d1_22 = stage_rotor[8][j];
        sh_rotate_3_apply<T>(e_d1_00, e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, Strided<const T>{ci + j, cld}, Strided<T>{co + j, cld});
      }
    }
  }
}

}  // namespace detail

// Exact rotation of 3 band(s) (9 coefficients) by the rotor q = (w, x, y, z):
// rotates the function, g(s) = f(R^-1 s). q need not be unit (normalised by |q|^2).
// Band 1: the rotor sandwich; bands l >= 2: band 2 as the quadratic form M S M^T.
// The shapes (layouts as documented on detail::sh_rotate_3_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_3(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_3_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_3_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_3_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_3_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_3_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_3_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_3_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_3_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_3_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_3_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_3_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_3_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_3_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
