// generated from the cgaprt-gen templates by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:cd52ed6646b0f46f
// regenerate: cgaprt-gen SPEC... --out generated
// What every generated kernel header shares: per-compiler loop and inlining hints, and the
// accessors through which one kernel body reads and writes coefficients in every memory layout.
// Valid C++14; no warnings under -Wall -Wextra -Wpedantic -Wshadow (g++, clang++).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

// Square roots that cannot set errno, for the vectorised loops of the batched kernels. Under
// -fmath-errno (gcc's and clang's default) std::sqrt may set errno, and gcc and clang then keep every
// loop holding one scalar, whatever pragma or optimize attribute is added (gcc 12 ignores
// optimize("no-math-errno") for the sqrt builtin); so the rotor part's one root is taken out of those
// loops (cpp_sh_rotate_band.hpp.j2): a first loop records its arguments for a block (RecordRoot),
// roots_of takes their roots with the x86 vector instructions (IEEE square roots, as std::sqrt, never
// errno), and the loop runs with them given (GivenRoot). Under -fno-math-errno (__NO_MATH_ERRNO__)
// and elsewhere roots_of is a std::sqrt loop, which the compiler vectorises where it may.
#if !defined(__NO_MATH_ERRNO__) && (defined(__GNUC__) || defined(__clang__)) && defined(__SSE2__)
#define CGAPRT_VECTOR_ROOTS 1
#include <immintrin.h>
#else
#define CGAPRT_VECTOR_ROOTS 0
#endif

// The loop below has no loop-carried dependences through memory (stage arrays, distinct rows).
// clang: no hint. Its only equivalent, `loop vectorize(assume_safety)`, also forces vectorisation
// and warns (-Wpass-failed) on the loops it then declines; the stage arrays are locals it can see.
#if defined(__clang__)
#define CGAPRT_IVDEP
#elif defined(__GNUC__)
#define CGAPRT_IVDEP _Pragma("GCC ivdep")
#elif defined(_MSC_VER)
#define CGAPRT_IVDEP __pragma(loop(ivdep))
#else
#define CGAPRT_IVDEP
#endif

// The loop over one block's lanes in the batched evaluation: its lanes are independent, and it must
// reach the vectoriser whole. gcc fully unrolls a short constant-count loop before vectorising, and
// with AVX-512 then vectorised the unrolled 3-band evaluation only in part (the batch 2x slower than
// at AVX2). clang, not told the lanes are independent, wanted run-time alias checks between the
// caller's x, y, z and the stage, and kept the loop scalar from 4 bands (1.5-2.4x the loop of
// one-direction calls); the loop always vectorises, so assume_safety cannot warn here.
#if defined(__clang__)
#define CGAPRT_LANE_LOOP _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define CGAPRT_LANE_LOOP _Pragma("GCC ivdep") _Pragma("GCC unroll 1")
#else
#define CGAPRT_LANE_LOOP CGAPRT_IVDEP
#endif

// The per-band bodies are written once and inlined into every shape (single set, batched, one
// rotor, structure-of-arrays), where the compiler vectorises them across sets; they are too large
// for the inliner's own heuristics, so inlining is forced.
#if defined(__GNUC__) || defined(__clang__)
#define CGAPRT_KERNEL_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define CGAPRT_KERNEL_INLINE __forceinline
#else
#define CGAPRT_KERNEL_INLINE inline
#endif

// A kernel entry that keeps its own code generation whatever the caller (not inlined into it).
#if defined(__GNUC__) || defined(__clang__)
#define CGAPRT_KERNEL_NOINLINE inline __attribute__((noinline))
#elif defined(_MSC_VER)
#define CGAPRT_KERNEL_NOINLINE inline __declspec(noinline)
#else
#define CGAPRT_KERNEL_NOINLINE inline
#endif

namespace cgaprt {
namespace kernels {
namespace detail {

// A band count outside the generated range: the message out of line, so that the dispatchers'
// checks stay inline (clang kept a check with the message inside out of line: a call per use).
[[noreturn]] CGAPRT_KERNEL_NOINLINE void throw_bands(int bands, int max_bands) {
  throw std::invalid_argument("bands=" + std::to_string(bands) + " is outside the generated range 1.." +
                              std::to_string(max_bands) + " (regenerate with cgaprt-gen --bands N)");
}

constexpr std::size_t kBlock = 8;  // sets per structure-of-arrays block (generator/backends/cpp.py)

// Element k of one channel in a flat array: p[k * Stride] (Stride = 0: the stride is a run-time value s).
// The x, y, z rows of one block of directions of the batched evaluation (sh_eval_batch_N).
template <class T>
struct DirectionRows {
  const T* x;
  const T* y;
  const T* z;
};

template <class V, std::size_t Stride = 0>
struct Strided {
  V* p;
  V& operator[](std::size_t k) const { return p[k * Stride]; }
};
template <class V>
struct Strided<V, 0> {
  V* p;
  std::size_t s;
  V& operator[](std::size_t k) const { return p[k * s]; }
};

// Band 0 alone rotates by the identity, so the 1-band batched shapes copy `count` values (in may
// equal out). Their staged loop took 3x the copy's time with clang, header-only (bench_consumer).
template <class T>
CGAPRT_KERNEL_INLINE void copy_sets(std::size_t count, const T* in, T* out) {
  if (in != out) std::memmove(out, in, count * sizeof(T));
}

// Element k of set j in a staged block [column][set]: rows[k * Channels][j] (Channels = 0: run-time c).
template <class V, std::size_t Channels = 0>
struct Staged {
  V (*rows)[kBlock];
  std::size_t j;
  V& operator[](std::size_t k) const { return rows[k * Channels][j]; }
};
template <class V>
struct Staged<V, 0> {
  V (*rows)[kBlock];
  std::size_t j;
  std::size_t c;
  V& operator[](std::size_t k) const { return rows[k * c][j]; }
};

// Lane vectors for SIMD within one coefficient set (the single-set exact rotation,
// generator/families/rotation/lanes.py): the GCC/Clang vector extension with
// __builtin_shufflevector (gcc >= 12, clang). Elsewhere the kernels use their scalar form.
#if defined(__has_builtin) && (defined(__GNUC__) || defined(__clang__))
#if __has_builtin(__builtin_shufflevector)
#define CGAPRT_LANE_VECTORS 1
#endif
#endif
#ifndef CGAPRT_LANE_VECTORS
#define CGAPRT_LANE_VECTORS 0
#endif
// The 8-lane float forms (32-byte vectors) on x86 need AVX. Without it gcc builds their broadcasts,
// vectors of scalars and shuffles in memory, as scalar stores and reloads whose store forwarding
// fails: at the baseline level the 3-band float sh_eval took 21 ns a call against 3 ns for the
// scalar code, and the 4-band single-set float rotation 177 ns against 51 ns in double
// (docs/generator-experiments.md, "Lane forms without AVX"). There the scalar forms run.
#if CGAPRT_LANE_VECTORS && (defined(__AVX__) || !(defined(__x86_64__) || defined(__i386__)))
#define CGAPRT_WIDE_LANES 1
#else
#define CGAPRT_WIDE_LANES 0
#endif

#if CGAPRT_LANE_VECTORS
template <class T, int W>
struct LaneVector {  // W lanes
  typedef T type __attribute__((vector_size(W * sizeof(T))));
};
// By reference, not by value: vector arguments and results change the ABI without AVX (-Wpsabi).
template <class V, class T>
CGAPRT_KERNEL_INLINE void lanes_load(V& v, const T* p) {
  std::memcpy(&v, p, sizeof v);
}
template <class T, class V>
CGAPRT_KERNEL_INLINE void lanes_store(T* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

// W values in the lanes of one vector, with lane-wise arithmetic; a scalar (a literal T(c), a rotor
// value) converts by broadcasting, so scalar kernel code instantiated on it reads unchanged.
template <class T, int W>
struct Lanes {
  typedef typename LaneVector<T, W>::type V;
  V v;
  CGAPRT_KERNEL_INLINE Lanes(T s) : v(s - V{}) {}  // s - 0 is s: a plain broadcast (x + 0 is not, for -0)
  explicit CGAPRT_KERNEL_INLINE Lanes(V x) : v(x) {}
  friend CGAPRT_KERNEL_INLINE Lanes operator+(Lanes a, Lanes b) { return Lanes(a.v + b.v); }
  friend CGAPRT_KERNEL_INLINE Lanes operator-(Lanes a, Lanes b) { return Lanes(a.v - b.v); }
  friend CGAPRT_KERNEL_INLINE Lanes operator*(Lanes a, Lanes b) { return Lanes(a.v * b.v); }
  friend CGAPRT_KERNEL_INLINE Lanes operator-(Lanes a) { return Lanes(-a.v); }
};

// RGB in lanes: the three channels of one coefficient in lanes 0..2 of a 4-lane float vector, so a
// per-channel part (_apply) instantiated with T = Rgb runs once for all three channels of a single
// set instead of three times (16 bytes: the baseline ABI of x86-64 and AArch64, no -Wpsabi).
typedef Lanes<float, 4> Rgb;
// Coefficient k of an interleaved RGB set ([NC][3] floats) as one Rgb. Every load but the last reads
// 4 floats (lane 3 is the next coefficient's red, unused); every store but the last writes 4, so
// stores must come in increasing k (as _apply's do: each overwrites the lane its predecessor spilled
// over); the last coefficient reads and writes 3, nothing past the set.
template <std::size_t NC>
struct RgbIn {
  const float* p;
  CGAPRT_KERNEL_INLINE Rgb operator[](std::size_t k) const {
    Rgb r(0.0f);
    std::memcpy(&r.v, p + 3 * k, k + 1 < NC ? sizeof r.v : 3 * sizeof(float));
    return r;
  }
};
template <std::size_t NC>
struct RgbOut {
  struct Slot {
    float* p;
    bool last;
    CGAPRT_KERNEL_INLINE void operator=(const Rgb& r) const { std::memcpy(p, &r.v, last ? 3 * sizeof(float) : sizeof r.v); }
  };
  float* p;
  CGAPRT_KERNEL_INLINE Slot operator[](std::size_t k) const { return Slot{p + 3 * k, k + 1 == NC}; }
};
#endif

// c ? a : b for the generated selects (generator/backends/cpp.py), as a blend of the bits of a and
// b: both arms are computed, and no branch is left. Under -ftrapping-math (the compilers' default,
// as an engine builds) gcc sinks an arm's division into the branch of a ?: and does not speculate it
// back, so a batched loop holding one keeps its control flow and stays scalar (even with the arm
// computed before the ?:); the blend vectorises under either flag. Values are those of c ? a : b.
template <class T>
CGAPRT_KERNEL_INLINE T pick(bool c, T a, T b) {
  static_assert(sizeof(T) == 4 || sizeof(T) == 8, "pick: float or double");
  typedef typename std::conditional<sizeof(T) == 4, std::uint32_t, std::uint64_t>::type U;
  U ua, ub;
  std::memcpy(&ua, &a, sizeof a);
  std::memcpy(&ub, &b, sizeof b);
  const U mask = U(0) - U(c);
  const U r = (ua & mask) | (ub & ~mask);
  T t;
  std::memcpy(&t, &r, sizeof t);
  return t;
}

// The rotor part's square root (detail::*_setup's Root): std::sqrt; record the argument (the
// results of that call are unused); or a root taken before.
struct StdRoot {
  template <class T>
  CGAPRT_KERNEL_INLINE T operator()(T x) const {
    return std::sqrt(x);
  }
};
template <class T>
struct RecordRoot {
  T* slot;
  CGAPRT_KERNEL_INLINE T operator()(T x) const {
    *slot = x;
    return T(1);
  }
};
template <class T>
struct GivenRoot {
  T root;
  CGAPRT_KERNEL_INLINE T operator()(T) const { return root; }
};

// v[j] = sqrt(v[j]) for a block, correctly rounded as std::sqrt, without errno (above).
template <std::size_t B>
CGAPRT_KERNEL_INLINE void sqrt_each(float (&v)[B]) {
#if CGAPRT_VECTOR_ROOTS && defined(__AVX__)
  if (B % 8 == 0) {
    for (std::size_t j = 0; j < B; j += 8) _mm256_storeu_ps(v + j, _mm256_sqrt_ps(_mm256_loadu_ps(v + j)));
    return;
  }
#endif
#if CGAPRT_VECTOR_ROOTS
  if (B % 4 == 0) {
    for (std::size_t j = 0; j < B; j += 4) _mm_storeu_ps(v + j, _mm_sqrt_ps(_mm_loadu_ps(v + j)));
    return;
  }
#endif
  for (std::size_t j = 0; j < B; ++j) v[j] = std::sqrt(v[j]);
}
template <std::size_t B>
CGAPRT_KERNEL_INLINE void sqrt_each(double (&v)[B]) {
#if CGAPRT_VECTOR_ROOTS && defined(__AVX__)
  if (B % 4 == 0) {
    for (std::size_t j = 0; j < B; j += 4) _mm256_storeu_pd(v + j, _mm256_sqrt_pd(_mm256_loadu_pd(v + j)));
    return;
  }
#endif
#if CGAPRT_VECTOR_ROOTS
  if (B % 2 == 0) {
    for (std::size_t j = 0; j < B; j += 2) _mm_storeu_pd(v + j, _mm_sqrt_pd(_mm_loadu_pd(v + j)));
    return;
  }
#endif
  for (std::size_t j = 0; j < B; ++j) v[j] = std::sqrt(v[j]);
}

// The block's roots, for the loop that reads them as roots[j] (GivenRoot). clang would forward the
// first root from sqrt_each's vector store into that loop and load the others in its latch: a phi
// its loop vectoriser rejects ("value that could not be identified as reduction is used outside
// the loop"), which kept clang's batched rotation scalar from 4 bands. An empty asm that may rewrite
// the block (no instruction) leaves every root to that loop's own load. gcc needs no such barrier.
template <class T, std::size_t B>
CGAPRT_KERNEL_INLINE void roots_of(T (&v)[B]) {
  sqrt_each(v);
#if defined(__clang__)
  __asm__("" : "+m"(v));
#endif
}

// out[i][ch] = in[i][ch] * d[i], a set of NC coefficients of `channels` channels (in may equal out):
// the paper's per-channel part where its factors d come from lane vectors (a loop the compiler
// vectorises, with the channel counts engines use as constants).
template <std::size_t NC, class T>
CGAPRT_KERNEL_INLINE void scale_each(const T* d, const T* in, T* out, int channels) {
  if (channels == 1) {
    for (std::size_t i = 0; i < NC; ++i) out[i] = in[i] * d[i];
  } else if (channels == 3) {
    for (std::size_t i = 0; i < NC; ++i)
      for (std::size_t ch = 0; ch < 3; ++ch) out[3 * i + ch] = in[3 * i + ch] * d[i];
  } else {
    const std::size_t c = std::size_t(channels);
    for (std::size_t i = 0; i < NC; ++i)
      for (std::size_t ch = 0; ch < c; ++ch) out[c * i + ch] = in[c * i + ch] * d[i];
  }
}

}  // namespace detail
}  // namespace kernels
}  // namespace cgaprt
