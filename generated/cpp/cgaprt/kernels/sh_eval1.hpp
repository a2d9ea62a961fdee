// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:41215732cdc2181b
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval/family.py).
// 1 band(s). Convention: real orthonormal SH, flat index l(l+1)+m, z-up (theta from +z), (x, y, z) a
// unit vector. CsPhase = false: no Condon-Shortley phase (Y_1^-1 = +0.4886 y; the CGA construction,
// three.js, sphericart); CsPhase = true: with it (odd m negated; DirectXMath, the paper's Table 2).
#pragma once
#include <algorithm>
#include <cstddef>

#include "cgaprt/kernels/detail/common.hpp"
#include "cgaprt/kernels/detail/staging.hpp"

namespace cgaprt {
namespace kernels {

namespace detail {
// The scalar code, forced inline: the batched loop below must inline it to vectorise across
// directions, and at 5+ bands sh_eval_1 is past gcc's inlining limits (a call per direction,
// the batch 1.5-3.8x slower than one direction per call: docs/generator-experiments.md, "Batched evaluation").
template <class T, bool CsPhase, std::size_t Stride>
CGAPRT_KERNEL_INLINE void sh_eval_1_scalar(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  out[0 * Stride] = T(0.28209479177387814);
}
}  // namespace detail

// Real orthonormal SH of 1 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 1 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 0 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_1(T x, T y, T z, T* out) {
  detail::sh_eval_1_scalar<T, CsPhase, Stride>(x, y, z, out);
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][1]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises across
// directions, then written out as rows by the staging transposes (detail/staging.hpp: AVX shuffles
// where compiled with AVX), not by a coefficient-outer loop: its stores 1 values apart made
// the batch slower than one direction per call (docs/generator-experiments.md, "Batched evaluation").
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_1(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = 8, NC = 1;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    load(i0, nb, xs, ys, zs);
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) detail::sh_eval_1_scalar<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][1].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_1(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_1<T, CsPhase>(
      n,
      [=](std::size_t i0, std::size_t nb, T* a, T* b, T* c) {  // a short block repeats its last direction
        if (nb == 8) {  // contiguous copies (a clamped index made gcc emit gathers)
          for (std::size_t j = 0; j < 8; ++j) a[j] = x[i0 + j], b[j] = y[i0 + j], c[j] = z[i0 + j];
          return;
        }
        for (std::size_t j = 0; j < 8; ++j) {
          const std::size_t i = i0 + std::min(j, nb - 1);
          a[j] = x[i], b[j] = y[i], c[j] = z[i];
        }
      },
      out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][1].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_1(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_1<T, CsPhase>(
      n,
      [=](std::size_t i0, std::size_t nb, T* a, T* b, T* c) {
        T rows[3][8];
        staging::load_rows(xyz + 3 * i0, 3, nb, 3, rows);  // a short block repeats its last direction
        for (std::size_t j = 0; j < 8; ++j) a[j] = rows[0][j], b[j] = rows[1][j], c[j] = rows[2][j];
      },
      out);
}

}  // namespace kernels
}  // namespace cgaprt
