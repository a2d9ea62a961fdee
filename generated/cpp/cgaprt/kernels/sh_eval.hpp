// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:2fa722b27ba4759b
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval.py).
// Convention: real orthonormal SH, flat index l(l+1)+m, z-up (theta from +z), (x, y, z) a unit
// vector. CsPhase = false: no Condon-Shortley phase (Y_1^-1 = +0.4886 y; the CGA construction,
// three.js, sphericart); CsPhase = true: with it (odd m negated; DirectXMath, the paper's Table 2).
#pragma once
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

// Staging transposes of the batched kernels (templates/cpp_staging.hpp.j2): 8 rows of a row-major
// array (one coefficient set or direction per row) to and from [column][row] blocks the compiler
// vectorises across rows. Included by every kernel header that batches; guarded so several can be
// included together.
#ifndef CGAPRT_KERNELS_STAGING
#define CGAPRT_KERNELS_STAGING
#include <algorithm>
#include <cstddef>
#include <type_traits>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace cgaprt::kernels::staging {

constexpr std::size_t kRows = 8;  // generator/backends/cpp.py BATCH_LANES
static_assert(kRows == 8, "the AVX transposes below are written for blocks of 8 rows");

// dst[k][j] = src[min(j, rows - 1) * stride + k] for j < 8, k < count: a short block (rows < 8)
// repeats its last row so the vector loop runs on defined values.
template <class T>
inline void load_rows_plain(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows]) {
  if (rows == kRows) {  // k outer: gcc vectorises this transpose
    for (int k = 0; k < count; ++k)
      for (std::size_t j = 0; j < kRows; ++j) dst[k][j] = src[j * stride + std::size_t(k)];
    return;
  }
  for (std::size_t j = 0; j < kRows; ++j)
    for (int k = 0; k < count; ++k) dst[k][j] = src[std::min(j, rows - 1) * stride + std::size_t(k)];
}

// dst[j * stride + k] = src[k][j] for j < rows, k < count.
template <class T>
inline void store_rows_plain(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows) {
  if (rows == kRows) {
    for (int k = 0; k < count; ++k)
      for (std::size_t j = 0; j < kRows; ++j) dst[j * stride + std::size_t(k)] = src[k][j];
    return;
  }
  for (std::size_t j = 0; j < rows; ++j)
    for (int k = 0; k < count; ++k) dst[j * stride + std::size_t(k)] = src[k][j];
}

#if defined(__AVX__)
// AVX versions: 128-bit row pieces go into the two lanes of a 256-bit register (rows i and i + 4
// for float, i and i + 2 for double) and in-lane unpacks finish the transpose, about one shuffle
// per element where gcc's own transpose of the loops above takes two to three. Ragged last columns
// use masked loads and scalar stores, never touching memory past a row's `count` values.
inline __m128i lane_mask32(int valid) {
  return _mm_setr_epi32(valid > 0 ? -1 : 0, valid > 1 ? -1 : 0, valid > 2 ? -1 : 0, valid > 3 ? -1 : 0);
}
inline __m128i lane_mask64(int valid) { return _mm_set_epi64x(valid > 1 ? -1 : 0, valid > 0 ? -1 : 0); }

// Row j of a block; a full block (Full) needs neither the clamp nor, when storing, the row test.
template <bool Full, class P>
struct Rows {
  P base;
  std::size_t stride, rows;
  P operator[](std::size_t j) const { return base + (Full ? j : std::min(j, rows - 1)) * stride; }
  bool has(std::size_t j) const { return Full || j < rows; }
};

template <bool Masked, class R>  // columns k..k+cols-1 (cols <= 4) of the 8 rows
inline void load_columns(const R& row, int k, int cols, float (*dst)[kRows]) {
  const __m128i mask = lane_mask32(cols);
  __m256 r[4];  // rows i | i + 4
  for (int i = 0; i < 4; ++i) {
    const __m128 lo = Masked ? _mm_maskload_ps(row[i] + k, mask) : _mm_loadu_ps(row[i] + k);
    const __m128 hi = Masked ? _mm_maskload_ps(row[i + 4] + k, mask) : _mm_loadu_ps(row[i + 4] + k);
    r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1);
  }
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  const __m256 col[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xEE),
                         _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xEE)};
  for (int c = 0; c < (Masked ? cols : 4); ++c) _mm256_storeu_ps(dst[k + c], col[c]);
}

template <class R>  // columns k..k+3 of the 8 rows
inline void store_columns(const float (*src)[kRows], int k, const R& row) {
  __m256 col[4];
  for (int c = 0; c < 4; ++c) col[c] = _mm256_loadu_ps(src[k + c]);
  const __m256 t0 = _mm256_unpacklo_ps(col[0], col[1]), t1 = _mm256_unpackhi_ps(col[0], col[1]);
  const __m256 t2 = _mm256_unpacklo_ps(col[2], col[3]), t3 = _mm256_unpackhi_ps(col[2], col[3]);
  const __m256 r[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xEE),
                       _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xEE)};  // rows i | i + 4
  for (std::size_t i = 0; i < 4; ++i) {
    if (row.has(i)) _mm_storeu_ps(row[i] + k, _mm256_castps256_ps128(r[i]));
    if (row.has(i + 4)) _mm_storeu_ps(row[i + 4] + k, _mm256_extractf128_ps(r[i], 1));
  }
}

template <bool Masked, class R>  // columns k, k + 1 (cols <= 2) of the 8 rows
inline void load_columns(const R& row, int k, int cols, double (*dst)[kRows]) {
  const __m128i mask = lane_mask64(cols);
  for (std::size_t a = 0; a < kRows; a += 4) {
    __m256d r[2];  // rows a + i | a + i + 2
    for (std::size_t i = 0; i < 2; ++i) {
      const __m128d lo = Masked ? _mm_maskload_pd(row[a + i] + k, mask) : _mm_loadu_pd(row[a + i] + k);
      const __m128d hi = Masked ? _mm_maskload_pd(row[a + i + 2] + k, mask) : _mm_loadu_pd(row[a + i + 2] + k);
      r[i] = _mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1);
    }
    _mm256_storeu_pd(dst[k] + a, _mm256_unpacklo_pd(r[0], r[1]));
    if (!Masked || cols > 1) _mm256_storeu_pd(dst[k + 1] + a, _mm256_unpackhi_pd(r[0], r[1]));
  }
}

template <class R>  // columns k, k + 1 of the 8 rows
inline void store_columns(const double (*src)[kRows], int k, const R& row) {
  for (std::size_t a = 0; a < kRows; a += 4) {
    const __m256d c0 = _mm256_loadu_pd(src[k] + a), c1 = _mm256_loadu_pd(src[k + 1] + a);
    const __m256d r[2] = {_mm256_unpacklo_pd(c0, c1), _mm256_unpackhi_pd(c0, c1)};  // rows a + i | a + i + 2
    for (std::size_t i = 0; i < 2; ++i) {
      if (row.has(a + i)) _mm_storeu_pd(row[a + i] + k, _mm256_castpd256_pd128(r[i]));
      if (row.has(a + i + 2)) _mm_storeu_pd(row[a + i + 2] + k, _mm256_extractf128_pd(r[i], 1));
    }
  }
}

template <class T, class R>
inline void load_rows_avx(const R& row, int count, T (*dst)[kRows]) {
  constexpr int W = 16 / sizeof(T);  // columns per 128-bit piece
  int k = 0;
  for (; k + W <= count; k += W) load_columns<false>(row, k, W, dst);
  if (k < count) load_columns<true>(row, k, count - k, dst);
}

template <class T>
inline void load_rows_avx(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows]) {
  if (rows == kRows) load_rows_avx(Rows<true, const T*>{src, stride, rows}, count, dst);
  else load_rows_avx(Rows<false, const T*>{src, stride, rows}, count, dst);
}

template <class T, class R>
inline void store_rows_avx(const T (*src)[kRows], int count, const R& row) {
  constexpr int W = 16 / sizeof(T);
  int k = 0;
  for (; k + W <= count; k += W) store_columns(src, k, row);
  for (; k < count; ++k)  // ragged columns one by one: faster here than masked stores
    for (std::size_t j = 0; j < kRows; ++j)
      if (row.has(j)) row[j][k] = src[k][j];
}

template <class T>
inline void store_rows_avx(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows) {
  if (rows == kRows) store_rows_avx(src, count, Rows<true, T*>{dst, stride, rows});
  else store_rows_avx(src, count, Rows<false, T*>{dst, stride, rows});
}

#endif

// What the kernels call: the AVX versions for float and double where compiled with AVX.
template <class T>
inline void load_rows(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows]) {
#if defined(__AVX__)
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) return load_rows_avx(src, stride, rows, count, dst);
#endif
  load_rows_plain(src, stride, rows, count, dst);
}

template <class T>
inline void store_rows(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows) {
#if defined(__AVX__)
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) return store_rows_avx(src, count, dst, stride, rows);
#endif
  store_rows_plain(src, count, dst, stride, rows);
}

}  // namespace cgaprt::kernels::staging
#endif

namespace cgaprt::kernels {

// Band counts generated into this header (regenerate with --bands N for more).
inline constexpr int max_bands = 8;

// Real orthonormal SH of 1 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 1 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 0 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_1(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  out[0 * Stride] = T(0.28209479177387814);
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][1]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_1(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 1;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_1<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][1].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_1(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_1<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][1].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_1(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_1<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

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
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_2(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 4;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_2<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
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

// Real orthonormal SH of 3 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 9 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 16 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_3(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  const T c2 = (x * x) - (y * y);
  const T s2 = T(2.0) * x * y;
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = (T(1.9364916731037085) * p1_0 * z) - T(0.31539156525252);
  const T p2_1 = T(1.0925484305920792) * z;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
  out[4 * Stride] = T(0.5462742152960396) * s2;
  out[5 * Stride] = odd * (p2_1 * y);
  out[6 * Stride] = p2_0;
  out[7 * Stride] = odd * (p2_1 * x);
  out[8 * Stride] = T(0.5462742152960396) * c2;
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][9]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_3(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 9;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_3<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][9].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_3(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_3<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][9].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_3(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_3<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

// Real orthonormal SH of 4 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 16 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 36 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_4(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  const T c2 = (x * x) - (y * y);
  const T s2 = T(2.0) * x * y;
  const T c3 = (c2 * x) - (s2 * y);
  const T s3 = (c2 * y) + (s2 * x);
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = (T(1.9364916731037085) * p1_0 * z) - T(0.31539156525252);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + (T(1.9720265943665387) * p2_0 * z);
  const T p2_1 = T(1.0925484305920792) * z;
  const T p3_1 = (T(2.091650066335189) * p2_1 * z) - T(0.4570457994644657);
  const T p3_2 = T(1.4453057213202771) * z;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
  out[4 * Stride] = T(0.5462742152960396) * s2;
  out[5 * Stride] = odd * (p2_1 * y);
  out[6 * Stride] = p2_0;
  out[7 * Stride] = odd * (p2_1 * x);
  out[8 * Stride] = T(0.5462742152960396) * c2;
  out[9 * Stride] = odd * (T(0.5900435899266435) * s3);
  out[10 * Stride] = p3_2 * s2;
  out[11 * Stride] = odd * (p3_1 * y);
  out[12 * Stride] = p3_0;
  out[13 * Stride] = odd * (p3_1 * x);
  out[14 * Stride] = c2 * p3_2;
  out[15 * Stride] = odd * (T(0.5900435899266435) * c3);
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][16]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_4(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 16;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_4<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][16].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_4(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_4<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][16].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_4(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_4<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

// Real orthonormal SH of 5 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 25 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 62 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_5(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  const T c2 = (x * x) - (y * y);
  const T s2 = T(2.0) * x * y;
  const T c3 = (c2 * x) - (s2 * y);
  const T s3 = (c2 * y) + (s2 * x);
  const T c4 = (c3 * x) - (s3 * y);
  const T s4 = (c3 * y) + (s3 * x);
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = (T(1.9364916731037085) * p1_0 * z) - T(0.31539156525252);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + (T(1.9720265943665387) * p2_0 * z);
  const T p4_0 = -(T(1.0062305898749053) * p2_0) + (T(1.984313483298443) * p3_0 * z);
  const T p2_1 = T(1.0925484305920792) * z;
  const T p3_1 = (T(2.091650066335189) * p2_1 * z) - T(0.4570457994644657);
  const T p4_1 = -(T(0.9797958971132712) * p2_1) + (T(2.04939015319192) * p3_1 * z);
  const T p3_2 = T(1.4453057213202771) * z;
  const T p4_2 = (T(2.29128784747792) * p3_2 * z) - T(0.47308734787878);
  const T p4_3 = T(1.7701307697799304) * z;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
  out[4 * Stride] = T(0.5462742152960396) * s2;
  out[5 * Stride] = odd * (p2_1 * y);
  out[6 * Stride] = p2_0;
  out[7 * Stride] = odd * (p2_1 * x);
  out[8 * Stride] = T(0.5462742152960396) * c2;
  out[9 * Stride] = odd * (T(0.5900435899266435) * s3);
  out[10 * Stride] = p3_2 * s2;
  out[11 * Stride] = odd * (p3_1 * y);
  out[12 * Stride] = p3_0;
  out[13 * Stride] = odd * (p3_1 * x);
  out[14 * Stride] = c2 * p3_2;
  out[15 * Stride] = odd * (T(0.5900435899266435) * c3);
  out[16 * Stride] = T(0.6258357354491761) * s4;
  out[17 * Stride] = odd * (p4_3 * s3);
  out[18 * Stride] = p4_2 * s2;
  out[19 * Stride] = odd * (p4_1 * y);
  out[20 * Stride] = p4_0;
  out[21 * Stride] = odd * (p4_1 * x);
  out[22 * Stride] = c2 * p4_2;
  out[23 * Stride] = odd * (c3 * p4_3);
  out[24 * Stride] = T(0.6258357354491761) * c4;
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][25]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_5(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 25;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_5<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][25].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_5(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_5<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][25].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_5(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_5<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

// Real orthonormal SH of 6 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 36 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 94 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_6(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  const T c2 = (x * x) - (y * y);
  const T s2 = T(2.0) * x * y;
  const T c3 = (c2 * x) - (s2 * y);
  const T s3 = (c2 * y) + (s2 * x);
  const T c4 = (c3 * x) - (s3 * y);
  const T s4 = (c3 * y) + (s3 * x);
  const T c5 = (c4 * x) - (s4 * y);
  const T s5 = (c4 * y) + (s4 * x);
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = (T(1.9364916731037085) * p1_0 * z) - T(0.31539156525252);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + (T(1.9720265943665387) * p2_0 * z);
  const T p4_0 = -(T(1.0062305898749053) * p2_0) + (T(1.984313483298443) * p3_0 * z);
  const T p5_0 = -(T(1.002853072844814) * p3_0) + (T(1.98997487421324) * p4_0 * z);
  const T p2_1 = T(1.0925484305920792) * z;
  const T p3_1 = (T(2.091650066335189) * p2_1 * z) - T(0.4570457994644657);
  const T p4_1 = -(T(0.9797958971132712) * p2_1) + (T(2.04939015319192) * p3_1 * z);
  const T p5_1 = -(T(0.9910312089651149) * p3_1) + (T(2.03100960115899) * p4_1 * z);
  const T p3_2 = T(1.4453057213202771) * z;
  const T p4_2 = (T(2.29128784747792) * p3_2 * z) - T(0.47308734787878);
  const T p5_2 = -(T(0.9476070829586857) * p3_2) + (T(2.1712405933672376) * p4_2 * z);
  const T p4_3 = T(1.7701307697799304) * z;
  const T p5_3 = (T(2.48746859276655) * p4_3 * z) - T(0.4892382994352504);
  const T p5_4 = T(2.075662314881041) * z;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
  out[4 * Stride] = T(0.5462742152960396) * s2;
  out[5 * Stride] = odd * (p2_1 * y);
  out[6 * Stride] = p2_0;
  out[7 * Stride] = odd * (p2_1 * x);
  out[8 * Stride] = T(0.5462742152960396) * c2;
  out[9 * Stride] = odd * (T(0.5900435899266435) * s3);
  out[10 * Stride] = p3_2 * s2;
  out[11 * Stride] = odd * (p3_1 * y);
  out[12 * Stride] = p3_0;
  out[13 * Stride] = odd * (p3_1 * x);
  out[14 * Stride] = c2 * p3_2;
  out[15 * Stride] = odd * (T(0.5900435899266435) * c3);
  out[16 * Stride] = T(0.6258357354491761) * s4;
  out[17 * Stride] = odd * (p4_3 * s3);
  out[18 * Stride] = p4_2 * s2;
  out[19 * Stride] = odd * (p4_1 * y);
  out[20 * Stride] = p4_0;
  out[21 * Stride] = odd * (p4_1 * x);
  out[22 * Stride] = c2 * p4_2;
  out[23 * Stride] = odd * (c3 * p4_3);
  out[24 * Stride] = T(0.6258357354491761) * c4;
  out[25 * Stride] = odd * (T(0.6563820568401701) * s5);
  out[26 * Stride] = p5_4 * s4;
  out[27 * Stride] = odd * (p5_3 * s3);
  out[28 * Stride] = p5_2 * s2;
  out[29 * Stride] = odd * (p5_1 * y);
  out[30 * Stride] = p5_0;
  out[31 * Stride] = odd * (p5_1 * x);
  out[32 * Stride] = c2 * p5_2;
  out[33 * Stride] = odd * (c3 * p5_3);
  out[34 * Stride] = c4 * p5_4;
  out[35 * Stride] = odd * (T(0.6563820568401701) * c5);
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][36]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_6(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 36;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_6<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][36].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_6(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_6<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][36].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_6(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_6<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

// Real orthonormal SH of 7 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 49 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 132 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_7(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  const T c2 = (x * x) - (y * y);
  const T s2 = T(2.0) * x * y;
  const T c3 = (c2 * x) - (s2 * y);
  const T s3 = (c2 * y) + (s2 * x);
  const T c4 = (c3 * x) - (s3 * y);
  const T s4 = (c3 * y) + (s3 * x);
  const T c5 = (c4 * x) - (s4 * y);
  const T s5 = (c4 * y) + (s4 * x);
  const T c6 = (c5 * x) - (s5 * y);
  const T s6 = (c5 * y) + (s5 * x);
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = (T(1.9364916731037085) * p1_0 * z) - T(0.31539156525252);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + (T(1.9720265943665387) * p2_0 * z);
  const T p4_0 = -(T(1.0062305898749053) * p2_0) + (T(1.984313483298443) * p3_0 * z);
  const T p5_0 = -(T(1.002853072844814) * p3_0) + (T(1.98997487421324) * p4_0 * z);
  const T p6_0 = -(T(1.0015420209622192) * p4_0) + (T(1.9930434571835662) * p5_0 * z);
  const T p2_1 = T(1.0925484305920792) * z;
  const T p3_1 = (T(2.091650066335189) * p2_1 * z) - T(0.4570457994644657);
  const T p4_1 = -(T(0.9797958971132712) * p2_1) + (T(2.04939015319192) * p3_1 * z);
  const T p5_1 = -(T(0.9910312089651149) * p3_1) + (T(2.03100960115899) * p4_1 * z);
  const T p6_1 = -(T(0.9952267030562386) * p4_1) + (T(2.0213149892370277) * p5_1 * z);
  const T p3_2 = T(1.4453057213202771) * z;
  const T p4_2 = (T(2.29128784747792) * p3_2 * z) - T(0.47308734787878);
  const T p5_2 = -(T(0.9476070829586857) * p3_2) + (T(2.1712405933672376) * p4_2 * z);
  const T p6_2 = -(T(0.9736101204623269) * p4_2) + (T(2.1139418156609704) * p5_2 * z);
  const T p4_3 = T(1.7701307697799304) * z;
  const T p5_3 = (T(2.48746859276655) * p4_3 * z) - T(0.4892382994352504);
  const T p6_3 = -(T(0.9251848886516145) * p4_3) + (T(2.3013683530231086) * p5_3 * z);
  const T p5_4 = T(2.075662314881041) * z;
  const T p6_4 = (T(2.6739483914241875) * p5_4 * z) - T(0.5045649007287242);
  const T p6_5 = T(2.366619162231752) * z;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
  out[4 * Stride] = T(0.5462742152960396) * s2;
  out[5 * Stride] = odd * (p2_1 * y);
  out[6 * Stride] = p2_0;
  out[7 * Stride] = odd * (p2_1 * x);
  out[8 * Stride] = T(0.5462742152960396) * c2;
  out[9 * Stride] = odd * (T(0.5900435899266435) * s3);
  out[10 * Stride] = p3_2 * s2;
  out[11 * Stride] = odd * (p3_1 * y);
  out[12 * Stride] = p3_0;
  out[13 * Stride] = odd * (p3_1 * x);
  out[14 * Stride] = c2 * p3_2;
  out[15 * Stride] = odd * (T(0.5900435899266435) * c3);
  out[16 * Stride] = T(0.6258357354491761) * s4;
  out[17 * Stride] = odd * (p4_3 * s3);
  out[18 * Stride] = p4_2 * s2;
  out[19 * Stride] = odd * (p4_1 * y);
  out[20 * Stride] = p4_0;
  out[21 * Stride] = odd * (p4_1 * x);
  out[22 * Stride] = c2 * p4_2;
  out[23 * Stride] = odd * (c3 * p4_3);
  out[24 * Stride] = T(0.6258357354491761) * c4;
  out[25 * Stride] = odd * (T(0.6563820568401701) * s5);
  out[26 * Stride] = p5_4 * s4;
  out[27 * Stride] = odd * (p5_3 * s3);
  out[28 * Stride] = p5_2 * s2;
  out[29 * Stride] = odd * (p5_1 * y);
  out[30 * Stride] = p5_0;
  out[31 * Stride] = odd * (p5_1 * x);
  out[32 * Stride] = c2 * p5_2;
  out[33 * Stride] = odd * (c3 * p5_3);
  out[34 * Stride] = c4 * p5_4;
  out[35 * Stride] = odd * (T(0.6563820568401701) * c5);
  out[36 * Stride] = T(0.6831841051919143) * s6;
  out[37 * Stride] = odd * (p6_5 * s5);
  out[38 * Stride] = p6_4 * s4;
  out[39 * Stride] = odd * (p6_3 * s3);
  out[40 * Stride] = p6_2 * s2;
  out[41 * Stride] = odd * (p6_1 * y);
  out[42 * Stride] = p6_0;
  out[43 * Stride] = odd * (p6_1 * x);
  out[44 * Stride] = c2 * p6_2;
  out[45 * Stride] = odd * (c3 * p6_3);
  out[46 * Stride] = c4 * p6_4;
  out[47 * Stride] = odd * (c5 * p6_5);
  out[48 * Stride] = T(0.6831841051919143) * c6;
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][49]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_7(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 49;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_7<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][49].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_7(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_7<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][49].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_7(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_7<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

// Real orthonormal SH of 8 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 64 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 176 operations. Coefficient i is written to out[i * Stride].
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_8(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  constexpr T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  const T c2 = (x * x) - (y * y);
  const T s2 = T(2.0) * x * y;
  const T c3 = (c2 * x) - (s2 * y);
  const T s3 = (c2 * y) + (s2 * x);
  const T c4 = (c3 * x) - (s3 * y);
  const T s4 = (c3 * y) + (s3 * x);
  const T c5 = (c4 * x) - (s4 * y);
  const T s5 = (c4 * y) + (s4 * x);
  const T c6 = (c5 * x) - (s5 * y);
  const T s6 = (c5 * y) + (s5 * x);
  const T c7 = (c6 * x) - (s6 * y);
  const T s7 = (c6 * y) + (s6 * x);
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = (T(1.9364916731037085) * p1_0 * z) - T(0.31539156525252);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + (T(1.9720265943665387) * p2_0 * z);
  const T p4_0 = -(T(1.0062305898749053) * p2_0) + (T(1.984313483298443) * p3_0 * z);
  const T p5_0 = -(T(1.002853072844814) * p3_0) + (T(1.98997487421324) * p4_0 * z);
  const T p6_0 = -(T(1.0015420209622192) * p4_0) + (T(1.9930434571835662) * p5_0 * z);
  const T p7_0 = -(T(1.000927213921958) * p5_0) + (T(1.9948914348241344) * p6_0 * z);
  const T p2_1 = T(1.0925484305920792) * z;
  const T p3_1 = (T(2.091650066335189) * p2_1 * z) - T(0.4570457994644657);
  const T p4_1 = -(T(0.9797958971132712) * p2_1) + (T(2.04939015319192) * p3_1 * z);
  const T p5_1 = -(T(0.9910312089651149) * p3_1) + (T(2.03100960115899) * p4_1 * z);
  const T p6_1 = -(T(0.9952267030562386) * p4_1) + (T(2.0213149892370277) * p5_1 * z);
  const T p7_1 = -(T(0.9971550440218321) * p5_1) + (T(2.0155644370746373) * p6_1 * z);
  const T p3_2 = T(1.4453057213202771) * z;
  const T p4_2 = (T(2.29128784747792) * p3_2 * z) - T(0.47308734787878);
  const T p5_2 = -(T(0.9476070829586857) * p3_2) + (T(2.1712405933672376) * p4_2 * z);
  const T p6_2 = -(T(0.9736101204623269) * p4_2) + (T(2.1139418156609704) * p5_2 * z);
  const T p7_2 = -(T(0.9847319278346619) * p5_2) + (T(2.0816659994661326) * p6_2 * z);
  const T p4_3 = T(1.7701307697799304) * z;
  const T p5_3 = (T(2.48746859276655) * p4_3 * z) - T(0.4892382994352504);
  const T p6_3 = -(T(0.9251848886516145) * p4_3) + (T(2.3013683530231086) * p5_3 * z);
  const T p7_3 = -(T(0.959403223600247) * p5_3) + (T(2.207940216581962) * p6_3 * z);
  const T p5_4 = T(2.075662314881041) * z;
  const T p6_4 = (T(2.6739483914241875) * p5_4 * z) - T(0.5045649007287242);
  const T p7_4 = -(T(0.9090909090909091) * p5_4) + (T(2.4308621740219887) * p6_4 * z);
  const T p6_5 = T(2.366619162231752) * z;
  const T p7_5 = (T(2.850438562747845) * p6_5 * z) - T(0.5189155787202603);
  const T p7_6 = T(2.6459606618019) * z;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
  out[4 * Stride] = T(0.5462742152960396) * s2;
  out[5 * Stride] = odd * (p2_1 * y);
  out[6 * Stride] = p2_0;
  out[7 * Stride] = odd * (p2_1 * x);
  out[8 * Stride] = T(0.5462742152960396) * c2;
  out[9 * Stride] = odd * (T(0.5900435899266435) * s3);
  out[10 * Stride] = p3_2 * s2;
  out[11 * Stride] = odd * (p3_1 * y);
  out[12 * Stride] = p3_0;
  out[13 * Stride] = odd * (p3_1 * x);
  out[14 * Stride] = c2 * p3_2;
  out[15 * Stride] = odd * (T(0.5900435899266435) * c3);
  out[16 * Stride] = T(0.6258357354491761) * s4;
  out[17 * Stride] = odd * (p4_3 * s3);
  out[18 * Stride] = p4_2 * s2;
  out[19 * Stride] = odd * (p4_1 * y);
  out[20 * Stride] = p4_0;
  out[21 * Stride] = odd * (p4_1 * x);
  out[22 * Stride] = c2 * p4_2;
  out[23 * Stride] = odd * (c3 * p4_3);
  out[24 * Stride] = T(0.6258357354491761) * c4;
  out[25 * Stride] = odd * (T(0.6563820568401701) * s5);
  out[26 * Stride] = p5_4 * s4;
  out[27 * Stride] = odd * (p5_3 * s3);
  out[28 * Stride] = p5_2 * s2;
  out[29 * Stride] = odd * (p5_1 * y);
  out[30 * Stride] = p5_0;
  out[31 * Stride] = odd * (p5_1 * x);
  out[32 * Stride] = c2 * p5_2;
  out[33 * Stride] = odd * (c3 * p5_3);
  out[34 * Stride] = c4 * p5_4;
  out[35 * Stride] = odd * (T(0.6563820568401701) * c5);
  out[36 * Stride] = T(0.6831841051919143) * s6;
  out[37 * Stride] = odd * (p6_5 * s5);
  out[38 * Stride] = p6_4 * s4;
  out[39 * Stride] = odd * (p6_3 * s3);
  out[40 * Stride] = p6_2 * s2;
  out[41 * Stride] = odd * (p6_1 * y);
  out[42 * Stride] = p6_0;
  out[43 * Stride] = odd * (p6_1 * x);
  out[44 * Stride] = c2 * p6_2;
  out[45 * Stride] = odd * (c3 * p6_3);
  out[46 * Stride] = c4 * p6_4;
  out[47 * Stride] = odd * (c5 * p6_5);
  out[48 * Stride] = T(0.6831841051919143) * c6;
  out[49 * Stride] = odd * (T(0.7071627325245962) * s7);
  out[50 * Stride] = p7_6 * s6;
  out[51 * Stride] = odd * (p7_5 * s5);
  out[52 * Stride] = p7_4 * s4;
  out[53 * Stride] = odd * (p7_3 * s3);
  out[54 * Stride] = p7_2 * s2;
  out[55 * Stride] = odd * (p7_1 * y);
  out[56 * Stride] = p7_0;
  out[57 * Stride] = odd * (p7_1 * x);
  out[58 * Stride] = c2 * p7_2;
  out[59 * Stride] = odd * (c3 * p7_3);
  out[60 * Stride] = c4 * p7_4;
  out[61 * Stride] = odd * (c5 * p7_5);
  out[62 * Stride] = c6 * p7_6;
  out[63 * Stride] = odd * (T(0.7071627325245962) * c7);
}

// Batched over directions read through load(i, x, y, z); out is row-major [n][64]. Blocks of
// 8 directions are evaluated into a [coefficient][direction] stage so the loop vectorises, then
// transposed into the rows (staging::store_rows).
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_8(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = staging::kRows, NC = 64;
  for (std::size_t i0 = 0; i0 < n; i0 += B) {
    const std::size_t nb = std::min(B, n - i0);
    T xs[B], ys[B], zs[B], stage[NC][B];
    for (std::size_t j = 0; j < B; ++j) load(i0 + std::min(j, nb - 1), xs[j], ys[j], zs[j]);
#pragma GCC ivdep
    for (std::size_t j = 0; j < B; ++j) sh_eval_8<T, CsPhase, B>(xs[j], ys[j], zs[j], &stage[0][j]);
    staging::store_rows(stage, int(NC), out + i0 * NC, NC, nb);
  }
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][64].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_8(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  sh_eval_blocks_8<T, CsPhase>(n, [=](std::size_t i, T& a, T& b, T& c) { a = x[i], b = y[i], c = z[i]; }, out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][64].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_8(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  sh_eval_blocks_8<T, CsPhase>(
      n, [=](std::size_t i, T& a, T& b, T& c) { a = xyz[3 * i], b = xyz[3 * i + 1], c = xyz[3 * i + 2]; }, out);
}

namespace detail {
inline void check_bands(int bands) {
  if (bands < 1 || bands > max_bands)
    throw std::invalid_argument("bands=" + std::to_string(bands) + " is outside the generated range 1.." +
                                std::to_string(max_bands) + " (regenerate with cgaprt-gen --bands N)");
}
}  // namespace detail

// Runtime dispatch over band count and convention; out receives bands^2 values.
template <class T>
inline void sh_eval(int bands, bool cs_phase, T x, T y, T z, T* out) {
  detail::check_bands(bands);
  switch (bands) {
    case 1: return cs_phase ? sh_eval_1<T, true>(x, y, z, out) : sh_eval_1<T, false>(x, y, z, out);
    case 2: return cs_phase ? sh_eval_2<T, true>(x, y, z, out) : sh_eval_2<T, false>(x, y, z, out);
    case 3: return cs_phase ? sh_eval_3<T, true>(x, y, z, out) : sh_eval_3<T, false>(x, y, z, out);
    case 4: return cs_phase ? sh_eval_4<T, true>(x, y, z, out) : sh_eval_4<T, false>(x, y, z, out);
    case 5: return cs_phase ? sh_eval_5<T, true>(x, y, z, out) : sh_eval_5<T, false>(x, y, z, out);
    case 6: return cs_phase ? sh_eval_6<T, true>(x, y, z, out) : sh_eval_6<T, false>(x, y, z, out);
    case 7: return cs_phase ? sh_eval_7<T, true>(x, y, z, out) : sh_eval_7<T, false>(x, y, z, out);
    case 8: return cs_phase ? sh_eval_8<T, true>(x, y, z, out) : sh_eval_8<T, false>(x, y, z, out);
  }
}

// Batched dispatch: directions as SoA arrays of length n; out row-major [n][bands^2].
template <class T>
inline void sh_eval_batch(int bands, bool cs_phase, std::size_t n, const T* x, const T* y, const T* z, T* out) {
  detail::check_bands(bands);
  switch (bands) {
    case 1: return cs_phase ? sh_eval_batch_1<T, true>(n, x, y, z, out) : sh_eval_batch_1<T, false>(n, x, y, z, out);
    case 2: return cs_phase ? sh_eval_batch_2<T, true>(n, x, y, z, out) : sh_eval_batch_2<T, false>(n, x, y, z, out);
    case 3: return cs_phase ? sh_eval_batch_3<T, true>(n, x, y, z, out) : sh_eval_batch_3<T, false>(n, x, y, z, out);
    case 4: return cs_phase ? sh_eval_batch_4<T, true>(n, x, y, z, out) : sh_eval_batch_4<T, false>(n, x, y, z, out);
    case 5: return cs_phase ? sh_eval_batch_5<T, true>(n, x, y, z, out) : sh_eval_batch_5<T, false>(n, x, y, z, out);
    case 6: return cs_phase ? sh_eval_batch_6<T, true>(n, x, y, z, out) : sh_eval_batch_6<T, false>(n, x, y, z, out);
    case 7: return cs_phase ? sh_eval_batch_7<T, true>(n, x, y, z, out) : sh_eval_batch_7<T, false>(n, x, y, z, out);
    case 8: return cs_phase ? sh_eval_batch_8<T, true>(n, x, y, z, out) : sh_eval_batch_8<T, false>(n, x, y, z, out);
  }
}

// Batched dispatch over interleaved directions xyz[3 i + 0..2]; out row-major [n][bands^2].
template <class T>
inline void sh_eval_batch_aos(int bands, bool cs_phase, std::size_t n, const T* xyz, T* out) {
  detail::check_bands(bands);
  switch (bands) {
    case 1: return cs_phase ? sh_eval_batch_aos_1<T, true>(n, xyz, out) : sh_eval_batch_aos_1<T, false>(n, xyz, out);
    case 2: return cs_phase ? sh_eval_batch_aos_2<T, true>(n, xyz, out) : sh_eval_batch_aos_2<T, false>(n, xyz, out);
    case 3: return cs_phase ? sh_eval_batch_aos_3<T, true>(n, xyz, out) : sh_eval_batch_aos_3<T, false>(n, xyz, out);
    case 4: return cs_phase ? sh_eval_batch_aos_4<T, true>(n, xyz, out) : sh_eval_batch_aos_4<T, false>(n, xyz, out);
    case 5: return cs_phase ? sh_eval_batch_aos_5<T, true>(n, xyz, out) : sh_eval_batch_aos_5<T, false>(n, xyz, out);
    case 6: return cs_phase ? sh_eval_batch_aos_6<T, true>(n, xyz, out) : sh_eval_batch_aos_6<T, false>(n, xyz, out);
    case 7: return cs_phase ? sh_eval_batch_aos_7<T, true>(n, xyz, out) : sh_eval_batch_aos_7<T, false>(n, xyz, out);
    case 8: return cs_phase ? sh_eval_batch_aos_8<T, true>(n, xyz, out) : sh_eval_batch_aos_8<T, false>(n, xyz, out);
  }
}

}  // namespace cgaprt::kernels
