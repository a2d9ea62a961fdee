// generated from the cgaprt-gen templates by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:cd52ed6646b0f46f
// regenerate: cgaprt-gen SPEC... --out generated
// The direct batch of the evaluation (templates/cpp_direct_rows.hpp.j2): W directions per W-lane
// vector run a band's scalar kernel, and each group of W adjacent coefficients is transposed in
// registers into W output rows as soon as it is known, with no stage. For double at SSE2 (W = 2)
// and AVX2 (W = 4), and float at SSE2 (W = 4), the staged batch, which writes every value twice,
// took 0.75-1.3x the time of one direction per call (docs/generator-experiments.md, "Batched SH
// evaluation"). The kernels write their coefficients in index order for this
// (generator/families/sh_eval/direct.py).
// Values are those of the scalar kernel: the same operations, lane by lane. Valid C++14.
#pragma once
#include <cstddef>
#include <type_traits>

#include "cgaprt/kernels/detail/common.hpp"

namespace cgaprt {
namespace kernels {
namespace detail {

// The lane count of the direct batch for T at the level compiled for; 0: the staged batch, which
// measured faster for float with AVX and for both types at AVX-512.
#if CGAPRT_LANE_VECTORS && defined(__SSE2__) && !defined(__AVX512F__)
#define CGAPRT_DIRECT_BATCH 1
#else
#define CGAPRT_DIRECT_BATCH 0
#endif
template <class T>
struct DirectWidth : std::integral_constant<int, 0> {};
#if CGAPRT_DIRECT_BATCH
#if defined(__AVX__)
template <>
struct DirectWidth<double> : std::integral_constant<int, 4> {};
#else
template <>
struct DirectWidth<double> : std::integral_constant<int, 2> {};
template <>
struct DirectWidth<float> : std::integral_constant<int, 4> {};
#endif

// Lanes<T, W> (detail/common.hpp) holds W directions, one per lane.

// held[0..W-2] and last: coefficients k0..k0+W-1 of W directions (lane d: direction d). Stored as
// row pieces o[d * NC + k0 ..], one vector store per direction.
template <std::size_t NC, class T, class V>
CGAPRT_KERNEL_INLINE void store_transposed(std::integral_constant<int, 2>, T* o, const V* held, V last) {
  lanes_store(o, __builtin_shufflevector(held[0], last, 0, 2));
  lanes_store(o + NC, __builtin_shufflevector(held[0], last, 1, 3));
}
template <std::size_t NC, class T, class V>
CGAPRT_KERNEL_INLINE void store_transposed(std::integral_constant<int, 4>, T* o, const V* held, V last) {
  const V t0 = __builtin_shufflevector(held[0], held[1], 0, 4, 2, 6);  // d0 d0 d2 d2
  const V t1 = __builtin_shufflevector(held[0], held[1], 1, 5, 3, 7);  // d1 d1 d3 d3
  const V t2 = __builtin_shufflevector(held[2], last, 0, 4, 2, 6);
  const V t3 = __builtin_shufflevector(held[2], last, 1, 5, 3, 7);
  lanes_store(o, __builtin_shufflevector(t0, t2, 0, 1, 4, 5));
  lanes_store(o + NC, __builtin_shufflevector(t1, t3, 0, 1, 4, 5));
  lanes_store(o + 2 * NC, __builtin_shufflevector(t0, t2, 2, 3, 6, 7));
  lanes_store(o + 3 * NC, __builtin_shufflevector(t1, t3, 2, 3, 6, 7));
}

// xyz[3 d + axis] of W double directions to c[axis][d] (float goes through a block, below).
// Gathered from scalars: the 4 doubles of AVX, whose shuffles across 128-bit halves took 1.2-1.7x
// as long at 2 and 3 bands.
template <class V>
CGAPRT_KERNEL_INLINE void deinterleave(std::integral_constant<int, 4>, const double* p, V* c) {
  for (int axis = 0; axis < 3; ++axis)
    for (int d = 0; d < 4; ++d) c[axis][d] = p[3 * d + axis];
}
// Three whole vector loads and shuffles: the 2 doubles of SSE2.
template <class V>
CGAPRT_KERNEL_INLINE void deinterleave(std::integral_constant<int, 2>, const double* p, V* c) {
  V a, b, e;  // x0 y0 | z0 x1 | y1 z1
  lanes_load(a, p), lanes_load(b, p + 2), lanes_load(e, p + 4);
  c[0] = __builtin_shufflevector(a, b, 0, 3);
  c[1] = __builtin_shufflevector(a, e, 1, 2);
  c[2] = __builtin_shufflevector(b, e, 0, 3);
}

// The W output rows o[d * NC ..] as the scalar kernel's out[k]: coefficients arrive in index order,
// k is a constant once inlined, and the first W - 1 of each group are held until the group is full.
// A short last group (NC is 1 mod 4 for odd band counts) is stored lane by lane.
template <class T, int W, std::size_t NC>
struct DirectRows {
  typedef typename Lanes<T, W>::V V;
  T* o;
  V* held;
  struct Slot {
    const DirectRows* r;
    std::size_t k;
    CGAPRT_KERNEL_INLINE void operator=(const Lanes<T, W>& p) const {
      const std::size_t j = k % W, k0 = k - j;
      if (j + 1 == W) {
        store_transposed<NC>(std::integral_constant<int, W>{}, r->o + k0, r->held, p.v);
      } else if (k + 1 < NC) {
        r->held[j] = p.v;
      } else {
        for (int d = 0; d < W; ++d) {
          for (std::size_t i = 0; i < j; ++i) r->o[std::size_t(d) * NC + k0 + i] = r->held[i][d];
          r->o[std::size_t(d) * NC + k] = p.v[d];
        }
      }
    }
  };
  CGAPRT_KERNEL_INLINE Slot operator[](std::size_t k) const { return Slot{this, k}; }
};
#endif

// K: a band's sh_eval_N_rows (NC coefficients; eval on one direction, or on Lanes into DirectRows;
// direct: whether that band count takes this path). soa() and aos() return false where the
// direct batch does not apply, and the caller runs its staged batch.
template <class T>
struct DirectBatch {
  template <class K>
  static CGAPRT_KERNEL_INLINE bool soa(K, std::size_t n, const T* x, const T* y, const T* z, T* out) {
    return soa_(Use<K>{}, K{}, n, x, y, z, out);
  }
  template <class K>
  static CGAPRT_KERNEL_INLINE bool aos(K, std::size_t n, const T* xyz, T* out) {
    return aos_(Use<K>{}, K{}, n, xyz, out);
  }

 private:
  static constexpr int W = DirectWidth<T>::value;
  template <class K>
  using Use = std::integral_constant<bool, K::direct && W != 0>;

  template <class K>
  static CGAPRT_KERNEL_INLINE bool soa_(std::false_type, K, std::size_t, const T*, const T*, const T*, T*) {
    return false;
  }
  template <class K>
  static CGAPRT_KERNEL_INLINE bool aos_(std::false_type, K, std::size_t, const T*, T*) {
    return false;
  }
#if CGAPRT_DIRECT_BATCH
  template <class K>
  static CGAPRT_KERNEL_INLINE bool soa_(std::true_type, K, std::size_t n, const T* x, const T* y, const T* z, T* out) {
    typedef typename Lanes<T, W>::V V;
    std::size_t i = 0;
    for (; i + W <= n; i += W) {
      V a, b, c, held[W - 1];
      lanes_load(a, x + i), lanes_load(b, y + i), lanes_load(c, z + i);
      K::eval(Lanes<T, W>(a), Lanes<T, W>(b), Lanes<T, W>(c), DirectRows<T, W, K::NC>{out + i * K::NC, held});
    }
    for (std::size_t t = 0; t + 1 < W && i < n; ++t, ++i) K::eval(x[i], y[i], z[i], out + i * K::NC);  // the last n % W
    return true;
  }
  template <class K>
  static CGAPRT_KERNEL_INLINE bool aos_(std::true_type, K, std::size_t n, const T* xyz, T* out) {
    aos_in(std::is_same<T, float>{}, K{}, n, xyz, out);
    return true;
  }
  // Float: blocks of directions copied to structure-of-arrays first. Deinterleaved in registers
  // (seven shufps per 4 directions), the kernel took 0.78x the one-direction loop at 4 bands,
  // against 0.59x from SoA; through the block 0.70x. For double the block was slower (0.77-0.80x
  // at 2-4 bands against 0.62-0.71x).
  template <class K>
  static CGAPRT_KERNEL_INLINE void aos_in(std::true_type, K, std::size_t n, const T* xyz, T* out) {
    constexpr std::size_t B = 64;
    T x[B], y[B], z[B];
    for (std::size_t i0 = 0; i0 < n; i0 += B) {
      const std::size_t m = n - i0 < B ? n - i0 : B;
      for (std::size_t j = 0; j < m; ++j)
        x[j] = xyz[3 * (i0 + j)], y[j] = xyz[3 * (i0 + j) + 1], z[j] = xyz[3 * (i0 + j) + 2];
      soa_(std::true_type{}, K{}, m, x, y, z, out + i0 * K::NC);
    }
  }
  template <class K>
  static CGAPRT_KERNEL_INLINE void aos_in(std::false_type, K, std::size_t n, const T* xyz, T* out) {
    typedef typename Lanes<T, W>::V V;
    std::size_t i = 0;
    for (; i + W <= n; i += W) {
      V c[3], held[W - 1];
      deinterleave(std::integral_constant<int, W>{}, xyz + 3 * i, c);
      K::eval(Lanes<T, W>(c[0]), Lanes<T, W>(c[1]), Lanes<T, W>(c[2]), DirectRows<T, W, K::NC>{out + i * K::NC, held});
    }
    for (std::size_t t = 0; t + 1 < W && i < n; ++t, ++i)
      K::eval(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], out + i * K::NC);
  }
#endif
};

}  // namespace detail
}  // namespace kernels
}  // namespace cgaprt
