// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval/family.py).
// 2 band(s). Convention: real orthonormal SH, flat index l(l+1)+m, z-up (theta from +z), (x, y, z) a
// unit vector. CsPhase = false: no Condon-Shortley phase (Y_1^-1 = +0.4886 y; the CGA construction,
// three.js, sphericart); CsPhase = true: with it (odd m negated; DirectXMath, the paper's Table 2).
#pragma once
#include <algorithm>
#include <cstddef>

#include "cgaprt/kernels/detail/common.hpp"
#include "cgaprt/kernels/detail/direct_rows.hpp"
#include "cgaprt/kernels/detail/staging.hpp"

namespace cgaprt {
namespace kernels {

namespace detail {
// The scalar code, forced inline: the batched loop below must inline it to vectorise across
// directions, and at 5+ bands sh_eval_2 is past gcc's inlining limits (a call per direction,
// the batch 1.5-3.8x slower than one direction per call: docs/generator-experiments.md, "Batched SH evaluation").
// T is float, double or detail::Lanes (W directions); Out is T* or detail::DirectRows. Coefficients
// are written in index order (generator/families/sh_eval/direct.py).
template <class T, bool CsPhase, std::size_t Stride, class Out = T*>
CGAPRT_KERNEL_INLINE void sh_eval_2_scalar(T x, T y, T z, Out out) {
  (void)x; (void)y; (void)z;
  const T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  const T p1_0 = T(0.4886025119029199) * z;
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
}

// What detail::DirectBatch runs: one direction, or W in Lanes written to W rows.
template <bool CsPhase>
struct sh_eval_2_rows {
  static constexpr std::size_t NC = 4;
  static constexpr bool direct = true;  // generator/families/sh_eval/direct.py
  template <class T, class Out>
  static CGAPRT_KERNEL_INLINE void eval(T x, T y, T z, Out out) {
    sh_eval_2_scalar<T, CsPhase, 1, Out>(x, y, z, out);
  }
};
}  // namespace detail

// Real orthonormal SH of 2 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 4 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 3 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_2(T x, T y, T z, T* out) {
  detail::sh_eval_2_scalar<T, CsPhase, Stride>(x, y, z, out);
}

// One block of 8 directions, evaluated into a [coefficient][direction] stage (the loop
// vectorises across directions) and written out as rows by the staging transposes; load(i0, nb,
// scratch) returns its x, y, z rows, a short block repeating its last direction.
template <class T, bool CsPhase, bool Full, class Load>
CGAPRT_KERNEL_INLINE void sh_eval_block_2(Load load, std::size_t i0, std::size_t nb, T* __restrict out) {
  constexpr std::size_t B = 8, NC = 4;
  T scratch[3][B], stage[NC][B];
  const detail::DirectionRows<T> rows = load(i0, Full ? B : nb, scratch);
  const T* __restrict x = rows.x;
  const T* __restrict y = rows.y;
  const T* __restrict z = rows.z;
  CGAPRT_LANE_LOOP
  for (std::size_t j = 0; j < B; ++j) detail::sh_eval_2_scalar<T, CsPhase, B>(x[j], y[j], z[j], &stage[0][j]);
  staging::store_rows(stage, int(NC), out + i0 * NC, NC, Full ? B : nb);
}

// Batched over directions read through load(); out row-major [n][4]. Full blocks and
// the short last one are compiled apart, so that full blocks read in place and store without row
// tests (docs/generator-experiments.md, "Batched SH evaluation").
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_2(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = 8;
  const std::size_t full = n / B * B;
  for (std::size_t i0 = 0; i0 < full; i0 += B) sh_eval_block_2<T, CsPhase, true>(load, i0, B, out);
  if (full < n) sh_eval_block_2<T, CsPhase, false>(load, full, n - full, out);
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][4].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_2(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  if (detail::DirectBatch<T>::soa(detail::sh_eval_2_rows<CsPhase>{}, n, x, y, z, out)) return;
  sh_eval_blocks_2<T, CsPhase>(
      n,
      [=](std::size_t i0, std::size_t nb, T (*scratch)[8]) {
        if (nb == 8) return detail::DirectionRows<T>{x + i0, y + i0, z + i0};  // in place
        for (std::size_t j = 0; j < 8; ++j) {  // a copy whose index repeats the last direction
          const std::size_t i = i0 + std::min(j, nb - 1);
          scratch[0][j] = x[i], scratch[1][j] = y[i], scratch[2][j] = z[i];
        }
        return detail::DirectionRows<T>{scratch[0], scratch[1], scratch[2]};
      },
      out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][4].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_2(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  if (detail::DirectBatch<T>::aos(detail::sh_eval_2_rows<CsPhase>{}, n, xyz, out)) return;
  sh_eval_blocks_2<T, CsPhase>(
      n,
      [=](std::size_t i0, std::size_t nb, T (*scratch)[8]) {
        if (nb == 8) staging::load_xyz_rows(xyz + 3 * i0, scratch);  // unmasked: the masked loads took 2x the time
        else staging::load_rows(xyz + 3 * i0, 3, nb, 3, scratch);  // a short block repeats its last direction
        return detail::DirectionRows<T>{scratch[0], scratch[1], scratch[2]};
      },
      out);
}

}  // namespace kernels
}  // namespace cgaprt
