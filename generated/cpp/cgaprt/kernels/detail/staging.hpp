// generated from the cgaprt-gen templates by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:cd52ed6646b0f46f
// regenerate: cgaprt-gen SPEC... --out generated
// Staging transposes of the batched kernels (templates/cpp_staging.hpp.j2): 8 rows of a row-major
// array (one coefficient set or direction per row) to and from [column][row] blocks the compiler
// vectorises across rows. Valid C++14. Every function is forced inline, so that the column count
// is a constant and the loops unroll: gcc kept them out of line behind the band dispatch
// (sh_eval_batch), and the batched evaluation took 2x the time of one-direction calls.
#pragma once
#include <algorithm>
#include <cstddef>
#include <type_traits>

#include "cgaprt/kernels/detail/common.hpp"
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace cgaprt {
namespace kernels {
namespace staging {

constexpr std::size_t kRows = 8;  // generator/backends/cpp.py BATCH_LANES
static_assert(kRows == 8, "the AVX transposes below are written for blocks of 8 rows");

// dst[k][j] = src[min(j, rows - 1) * stride + k] for j < 8, k < count: a short block (rows < 8)
// repeats its last row so the vector loop runs on defined values.
template <class T>
CGAPRT_KERNEL_INLINE void load_rows_plain(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows]) {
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
CGAPRT_KERNEL_INLINE void store_rows_plain(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows) {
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
CGAPRT_KERNEL_INLINE __m128i lane_mask32(int valid) {
  return _mm_setr_epi32(valid > 0 ? -1 : 0, valid > 1 ? -1 : 0, valid > 2 ? -1 : 0, valid > 3 ? -1 : 0);
}
CGAPRT_KERNEL_INLINE __m128i lane_mask64(int valid) { return _mm_set_epi64x(valid > 1 ? -1 : 0, valid > 0 ? -1 : 0); }

// Row j of a block; a full block (Full) needs neither the clamp nor, when storing, the row test.
template <bool Full, class P>
struct Rows {
  P base;
  std::size_t stride, rows;
  P operator[](std::size_t j) const { return base + (Full ? j : std::min(j, rows - 1)) * stride; }
  bool has(std::size_t j) const { return Full || j < rows; }
};

template <bool Masked, class R>  // columns k..k+cols-1 (cols <= 4) of the 8 rows
CGAPRT_KERNEL_INLINE void load_columns(const R& row, int k, int cols, float (*dst)[kRows]) {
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
CGAPRT_KERNEL_INLINE void store_columns(const float (*src)[kRows], int k, const R& row) {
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
CGAPRT_KERNEL_INLINE void load_columns(const R& row, int k, int cols, double (*dst)[kRows]) {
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
CGAPRT_KERNEL_INLINE void store_columns(const double (*src)[kRows], int k, const R& row) {
  for (std::size_t a = 0; a < kRows; a += 4) {
    const __m256d c0 = _mm256_loadu_pd(src[k] + a), c1 = _mm256_loadu_pd(src[k + 1] + a);
    const __m256d r[2] = {_mm256_unpacklo_pd(c0, c1), _mm256_unpackhi_pd(c0, c1)};  // rows a + i | a + i + 2
    for (std::size_t i = 0; i < 2; ++i) {
      if (row.has(a + i)) _mm_storeu_pd(row[a + i] + k, _mm256_castpd256_pd128(r[i]));
      if (row.has(a + i + 2)) _mm_storeu_pd(row[a + i + 2] + k, _mm256_extractf128_pd(r[i], 1));
    }
  }
}

// Full 256-bit rows: columns k..k+7 of the 8 float rows (an 8x8 transpose) or k..k+3 of the
// double ones (two 4x4), one 32-byte store per row piece. Half the stores of the 128-bit pieces
// above; from 6 bands the batched evaluation was slower than a loop of one-direction calls
// without them (docs/generator-experiments.md, "Batched SH evaluation").
template <class R>
CGAPRT_KERNEL_INLINE void store_columns_wide(const float (*src)[kRows], int k, const R& row) {
  __m256 c[8], t[8], u[8];
  for (int i = 0; i < 8; ++i) c[i] = _mm256_loadu_ps(src[k + i]);
  for (int i = 0; i < 8; i += 2) t[i] = _mm256_unpacklo_ps(c[i], c[i + 1]), t[i + 1] = _mm256_unpackhi_ps(c[i], c[i + 1]);
  for (int i = 0; i < 8; i += 4) {
    u[i] = _mm256_shuffle_ps(t[i], t[i + 2], 0x44), u[i + 1] = _mm256_shuffle_ps(t[i], t[i + 2], 0xEE);
    u[i + 2] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0x44), u[i + 3] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0xEE);
  }
  for (std::size_t i = 0; i < 4; ++i) {  // u[i]: rows i | i + 4 of columns k..k+3; u[i + 4]: of k+4..k+7
    if (row.has(i)) _mm256_storeu_ps(row[i] + k, _mm256_permute2f128_ps(u[i], u[i + 4], 0x20));
    if (row.has(i + 4)) _mm256_storeu_ps(row[i + 4] + k, _mm256_permute2f128_ps(u[i], u[i + 4], 0x31));
  }
}

template <class R>
CGAPRT_KERNEL_INLINE void store_columns_wide(const double (*src)[kRows], int k, const R& row) {
  for (std::size_t a = 0; a < kRows; a += 4) {
    __m256d c[4];
    for (int i = 0; i < 4; ++i) c[i] = _mm256_loadu_pd(src[k + i] + a);
    const __m256d t0 = _mm256_unpacklo_pd(c[0], c[1]), t1 = _mm256_unpackhi_pd(c[0], c[1]);
    const __m256d t2 = _mm256_unpacklo_pd(c[2], c[3]), t3 = _mm256_unpackhi_pd(c[2], c[3]);
    const __m256d r[4] = {_mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t1, t3, 0x20),
                          _mm256_permute2f128_pd(t0, t2, 0x31), _mm256_permute2f128_pd(t1, t3, 0x31)};
    for (std::size_t i = 0; i < 4; ++i)
      if (row.has(a + i)) _mm256_storeu_pd(row[a + i] + k, r[i]);
  }
}

template <class T, class R>
CGAPRT_KERNEL_INLINE void load_rows_avx(const R& row, int count, T (*dst)[kRows]) {
  constexpr int W = 16 / sizeof(T);  // columns per 128-bit piece (256-bit pieces measured no faster here)
  int k = 0;
  for (; k + W <= count; k += W) load_columns<false>(row, k, W, dst);
  if (k < count) load_columns<true>(row, k, count - k, dst);
}

template <class T>
CGAPRT_KERNEL_INLINE void load_rows_avx(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows]) {
  if (rows == kRows) load_rows_avx(Rows<true, const T*>{src, stride, rows}, count, dst);
  else load_rows_avx(Rows<false, const T*>{src, stride, rows}, count, dst);
}

template <class T, class R>
CGAPRT_KERNEL_INLINE void store_rows_avx(const T (*src)[kRows], int count, const R& row) {
  constexpr int W = 16 / sizeof(T);  // columns per 128-bit piece
  const int wide = count / (2 * W) * (2 * W), narrow = count / W * W;  // bounds gcc can fold
  for (int k = 0; k < wide; k += 2 * W) store_columns_wide(src, k, row);
  for (int k = wide; k < narrow; k += W) store_columns(src, k, row);
  for (int k = narrow; k < count; ++k)  // ragged columns one by one: faster here than masked stores
    for (std::size_t j = 0; j < kRows; ++j)
      if (row.has(j)) row[j][k] = src[k][j];
}

template <class T>
CGAPRT_KERNEL_INLINE void store_rows_avx(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows) {
  if (rows == kRows) store_rows_avx(src, count, Rows<true, T*>{dst, stride, rows});
  else store_rows_avx(src, count, Rows<false, T*>{dst, stride, rows});
}

#endif

// What the kernels call: the AVX versions for float and double where compiled with AVX, the plain
// loops otherwise (chosen by a tag, C++14 has no `if constexpr`).
template <class T>
struct has_avx_rows : std::false_type {};
#if defined(__AVX__)
template <>
struct has_avx_rows<float> : std::true_type {};
template <>
struct has_avx_rows<double> : std::true_type {};
template <class T>
CGAPRT_KERNEL_INLINE void load_rows_tagged(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows], std::true_type) {
  load_rows_avx(src, stride, rows, count, dst);
}
template <class T>
CGAPRT_KERNEL_INLINE void store_rows_tagged(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows, std::true_type) {
  store_rows_avx(src, count, dst, stride, rows);
}
#endif
template <class T>
CGAPRT_KERNEL_INLINE void load_rows_tagged(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows], std::false_type) {
  load_rows_plain(src, stride, rows, count, dst);
}
template <class T>
CGAPRT_KERNEL_INLINE void store_rows_tagged(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows, std::false_type) {
  store_rows_plain(src, count, dst, stride, rows);
}

// After a block is loaded: clang would forward the transposes' stores into the loop that reads the
// block and keep it scalar (2-band batched rotation, header-only: 4.6x; as in roots_of). An empty
// asm that may rewrite the block (no instruction) leaves each value to that loop's loads.
template <class T>
CGAPRT_KERNEL_INLINE void loaded(T (*block)[kRows]) {
#if defined(__clang__)
  __asm__("" : : "r"(block) : "memory");
#else
  (void)block;
#endif
}

// dst[c][j] = src[3 j + c] for c < 3, j < 8: a full block of interleaved (x, y, z) directions.
template <class T>
CGAPRT_KERNEL_INLINE void deinterleave_xyz(const T* src, T (*dst)[kRows]) {
  for (std::size_t j = 0; j < kRows; ++j) dst[0][j] = src[3 * j], dst[1][j] = src[3 * j + 1], dst[2][j] = src[3 * j + 2];
}
#if defined(__AVX2__)
// Float with AVX2: three loads, two blends and a lane permute per row. gcc's own deinterleave of
// the loop above took about half the batched evaluation's time at 3 bands.
CGAPRT_KERNEL_INLINE void deinterleave_xyz(const float* src, float (*dst)[kRows]) {
  const __m256 m0 = _mm256_loadu_ps(src), m1 = _mm256_loadu_ps(src + 8), m2 = _mm256_loadu_ps(src + 16);
  // x: element 3j sits in m0 (j = 0..2), m1 (j = 3..5), m2 (j = 6, 7) at lanes 0 3 6 | 1 4 7 | 2 5
  const __m256 x = _mm256_blend_ps(_mm256_blend_ps(m0, m1, 0x92), m2, 0x24);  // 0 9 18 3 12 21 6 15
  const __m256 y = _mm256_blend_ps(_mm256_blend_ps(m0, m1, 0x24), m2, 0x49);  // 16 1 10 19 4 13 22 7
  const __m256 z = _mm256_blend_ps(_mm256_blend_ps(m0, m1, 0x49), m2, 0x92);  // 8 17 2 11 20 5 14 23
  _mm256_storeu_ps(dst[0], _mm256_permutevar8x32_ps(x, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5)));
  _mm256_storeu_ps(dst[1], _mm256_permutevar8x32_ps(y, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6)));
  _mm256_storeu_ps(dst[2], _mm256_permutevar8x32_ps(z, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7)));
}
#endif
template <class T>
CGAPRT_KERNEL_INLINE void load_xyz_rows(const T* src, T (*dst)[kRows]) {
  deinterleave_xyz(src, dst);
  loaded(dst);
}

template <class T>
CGAPRT_KERNEL_INLINE void load_rows(const T* src, std::size_t stride, std::size_t rows, int count, T (*dst)[kRows]) {
  load_rows_tagged(src, stride, rows, count, dst, has_avx_rows<T>{});
  loaded(dst);
}
template <class T>
CGAPRT_KERNEL_INLINE void store_rows(const T (*src)[kRows], int count, T* dst, std::size_t stride, std::size_t rows) {
  store_rows_tagged(src, count, dst, stride, rows, has_avx_rows<T>{});
}

}  // namespace staging
}  // namespace kernels
}  // namespace cgaprt
