// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:cd98d0f8c59eddb4
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval/family.py).
// 2 band(s). Convention: real orthonormal SH, flat index l(l+1)+m, z-up (theta from +z), (x, y, z) a
// unit vector. CsPhase = false: no Condon-Shortley phase (Y_1^-1 = +0.4886 y; the CGA construction,
// three.js, sphericart); CsPhase = true: with it (odd m negated; DirectXMath, the paper's Table 2).
#pragma once
#include <algorithm>
#include <cstddef>

#include "cgaprt/kernels/detail/common.hpp"

namespace cgaprt {
namespace kernels {

// Real orthonormal SH of 2 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 4 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 3 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_2(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  const T p1_0 = T(0.4886025119029199) * z;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][4]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// stored coefficient-outer (full blocks), which gcc vectorises too.
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_2(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = 8, NC = 4;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) sh_eval_2<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    if (nb == B) {
      for (std::size_t k = 0; k < NC; ++k)
        for (std::size_t j = 0; j < B; ++j) out[(i0 + j) * NC + k] = stage[k][j];
    } else {
      for (std::size_t j = 0; j < nb; ++j)
        for (std::size_t k = 0; k < NC; ++k) out[(i0 + j) * NC + k] = stage[k][j];
    }
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][4].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_2(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_2<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][4].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_2(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_2<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

}  // namespace kernels
}  // namespace cgaprt
