// File: runtime/src/sh_rotation_matrix.cpp
// Purpose: packed SH rotation matrices and the batched rotation paths (see sh_rotation_matrix.hpp).
// The generated kernels are compiled once, in the per-band instance translation units
// (runtime/src/kernel_instances.cpp.in); this file only calls them.
#define CGAPRT_EXTERN_KERNELS
#include "cgaprt/rotation/sh_rotation_matrix.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "cgaprt/rotation/ivanic.hpp"
#include "cgaprt/kernels/sh_eval.hpp"  // kernels::max_bands (the rotation headers share the generated range)
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/kernels/sh_rotate_paper.hpp"
#include "cgaprt/rotation/parallel.hpp"

namespace cgaprt {
namespace {

constexpr int kIvanicMaxBands = 64;

void check_args(RotationMethod method, int bands, int channels, const char* fn) {
  const int max_bands = rotation_max_bands(method);
  if (bands < 1 || bands > max_bands)
    throw std::invalid_argument(std::string(fn) + ": bands must be in [1, " + std::to_string(max_bands) +
                                "] for method '" + to_string(method) + "', got " + std::to_string(bands));
  if (channels < 1)
    throw std::invalid_argument(std::string(fn) + ": channels must be >= 1, got " + std::to_string(channels));
}

// One set. The generated kernels allow in == out; the Ivanic path copies `in` into `scratch` then.
template <class T>
void rotate_one(RotationMethod method, int bands, bool cs_phase, const T q[4], const T* in, T* out, int channels,
                std::vector<T>& scratch, std::vector<T>& blocks) {
  switch (method) {
    case RotationMethod::exact: kernels::sh_rotate<T>(bands, cs_phase, q, in, out, channels); return;
    case RotationMethod::paper: kernels::sh_rotate_paper<T>(bands, cs_phase, q, in, out, channels); return;
    case RotationMethod::ivanic:
      if (in == out) {
        scratch.assign(in, in + static_cast<std::size_t>(bands) * bands * channels);
        in = scratch.data();
      }
      blocks.resize(sh_rotation_packed_size(bands));
      sh_rotate_ivanic(bands, cs_phase, q, in, out, channels, blocks.data());
      return;
  }
}

// Path (b) on up to 8 sets (one staging block of the generated kernels): transpose them into
// [coef * channel][set] with the kernels' staging transposes, multiply by the blocks with the 8 sets
// as 256-bit vectors (apply_lanes), transpose back. The block is read whole before it is written, so
// in == out is fine; a short block (rows < 8) computes its sets exactly as a full one does.
// Lanes [Off, Off + W) of every staged row through the blocks, one W-lane vector a row (GCC/Clang
// vector extension). Written explicitly because the auto-vectoriser, given a fixed-length inner loop,
// vectorised the j loop instead (gathers: several times slower for one channel).
template <class T, int C, int W, int Off>  // C > 0: channel count known at compile time (1, 3)
void apply_lanes(int bands, const T* packed, int c, T (*tin)[8], T (*tout)[8]) {
  typedef T vec __attribute__((vector_size(W * sizeof(T))));
  auto row = [&](int r) {
    vec v;
    std::memcpy(&v, tin[r] + Off, sizeof v);
    return v;
  };
  for (int k = 0; k < c; ++k) {
    const vec v = packed[0] * row(k);  // band 0
    std::memcpy(tout[k] + Off, &v, sizeof v);
  }
  for (int l = 1; l < bands; ++l) {
    const int size = 2 * l + 1, base = l * l;
    const T* block = packed + sh_rotation_block_offset(l);
    if constexpr (C > 0) {  // accumulators in registers
      // R output rows at once: one multiply-add chain per output is latency-bound, R independent
      // chains share each row load. Every output keeps its own summation order, so values do not
      // depend on R.
      auto rows = [&](auto r_count, int i) {
        constexpr int R = decltype(r_count)::value;
        vec acc[R][C] = {};
        for (int j = 0; j < size; ++j) {
          vec x[C];
          for (int k = 0; k < C; ++k) x[k] = row((base + j) * C + k);
          for (int r = 0; r < R; ++r) {
            const T d = block[(i + r) * size + j];
            for (int k = 0; k < C; ++k) acc[r][k] += d * x[k];
          }
        }
        for (int r = 0; r < R; ++r)
          for (int k = 0; k < C; ++k) std::memcpy(tout[(base + i + r) * C + k] + Off, &acc[r][k], sizeof acc[r][k]);
      };
      // C = 1: 4 rows (4 accumulators); C = 3: 2 rows (6), within AVX2's 16 vector registers.
      constexpr int kGroup = C == 1 ? 4 : 2;
      int i = 0;
      for (; i + kGroup <= size; i += kGroup) rows(std::integral_constant<int, kGroup>{}, i);
      if (kGroup == 4 && i + 2 <= size) rows(std::integral_constant<int, 2>{}, i), i += 2;
      for (; i < size; ++i) rows(std::integral_constant<int, 1>{}, i);
    } else {
      for (int i = 0; i < size; ++i)
        for (int k = 0; k < c; ++k) {
          vec acc{};
          for (int j = 0; j < size; ++j) acc += block[i * size + j] * row((base + j) * c + k);
          std::memcpy(tout[(base + i) * c + k] + Off, &acc, sizeof acc);
        }
    }
  }
}

// The staged rows of 8 sets as pieces of kLaneBytes: 32 with AVX (8 floats, 4 doubles: a row of 8
// doubles as one 512-bit vector spilled its accumulators in the AVX2 build, docs/portability.md),
// 16 without. There gcc builds a 32-byte vector's broadcasts in memory: at the baseline level the
// float 8-band RGB apply took 1.8-2.0 us a set as 8-lane vectors, 0.27-0.40 as 4-lane pieces.
// Each lane computes the same operations whatever the width, so the values do not depend on it.
#if defined(__AVX__)
constexpr int kLaneBytes = 32;
#else
constexpr int kLaneBytes = 16;
#endif
template <class T, int C, int W, int... Piece>
void apply_pieces(std::integer_sequence<int, Piece...>, int bands, const T* packed, int c, T (*tin)[8], T (*tout)[8]) {
  (apply_lanes<T, C, W, Piece * W>(bands, packed, c, tin, tout), ...);
}

template <class T, int C>
void apply_rows(int bands, const T* packed, std::size_t rows, const T* in, T* out, int channels, T (*tin)[8],
                T (*tout)[8]) {
  using kernels::staging::kRows;
  static_assert(kRows == 8, "tin/tout rows are 8 sets wide");
  const int c = C > 0 ? C : channels, count = bands * bands * c;
  kernels::staging::load_rows(in, std::size_t(count), rows, count, tin);
  constexpr int W = kLaneBytes / int(sizeof(T));
  apply_pieces<T, C, W>(std::make_integer_sequence<int, 8 / W>{}, bands, packed, c, tin, tout);
  kernels::staging::store_rows(tout, count, out, std::size_t(count), rows);
}

template <class T>
void apply_rows_any(int bands, const T* packed, std::size_t rows, const T* in, T* out, int channels, T (*tin)[8],
                    T (*tout)[8]) {
  if (channels == 1) apply_rows<T, 1>(bands, packed, rows, in, out, 1, tin, tout);
  else if (channels == 3) apply_rows<T, 3>(bands, packed, rows, in, out, 3, tin, tout);
  else apply_rows<T, 0>(bands, packed, rows, in, out, channels, tin, tout);
}

// Runs body(begin, end) over [0, sets) on `threads` threads (0 = default) with chunk boundaries at
// multiples of kChunkSets, so the kernels' 8-set blocks fall on the same sets whatever the thread
// count: results are bitwise independent of `threads`.
constexpr std::size_t kChunkSets = 16;
static_assert(kChunkSets % kernels::staging::kRows == 0, "chunks must hold whole staging blocks");

template <class Body>
void for_set_blocks(std::size_t sets, int threads, std::size_t min_parallel, const Body& body) {
  if (threads == 1 || sets < min_parallel) {
    body(std::size_t{0}, sets);
    return;
  }
  const std::size_t blocks = (sets + kChunkSets - 1) / kChunkSets;
  parallel_for(blocks, threads == 0 ? default_thread_count() : threads,
               [&](std::size_t b0, std::size_t b1, int) { body(b0 * kChunkSets, std::min(sets, b1 * kChunkSets)); });
}

}  // namespace

RotationMethod rotation_method_from_string(const std::string& name) {
  if (name == "exact") return RotationMethod::exact;
  if (name == "paper") return RotationMethod::paper;
  if (name == "ivanic") return RotationMethod::ivanic;
  throw std::invalid_argument("method must be 'exact', 'paper' or 'ivanic', got '" + name + "'");
}

const char* to_string(RotationMethod method) {
  switch (method) {
    case RotationMethod::exact: return "exact";
    case RotationMethod::paper: return "paper";
    case RotationMethod::ivanic: return "ivanic";
  }
  return "?";
}

int rotation_max_bands(RotationMethod method) {
  return method == RotationMethod::ivanic ? kIvanicMaxBands : kernels::max_bands;
}

template <class T>
void sh_rotate(RotationMethod method, int bands, bool cs_phase, const T q[4], const T* in, T* out, int channels) {
  check_args(method, bands, channels, "sh_rotate");
  std::vector<T> scratch, blocks;
  rotate_one(method, bands, cs_phase, q, in, out, channels, scratch, blocks);
}

template <class T>
void sh_rotation_matrix(RotationMethod method, int bands, bool cs_phase, const T q[4], T* packed) {
  check_args(method, bands, 1, "sh_rotation_matrix");
  if (method == RotationMethod::ivanic) {
    T m[9];
    Rotor<T>::from_array(q).matrix(m);
    ivanic_rotation_blocks(bands, cs_phase, m, packed);
    return;
  }
  // Rotate the n^2 unit basis vectors as n^2 channels of one set: in = identity laid out
  // [coef][channel], so out[i][j] = (D e_j)_i = D_ij.
  const int n2 = bands * bands;
  std::vector<T> eye(static_cast<std::size_t>(n2) * n2, T(0)), dense(eye.size());
  for (int i = 0; i < n2; ++i) eye[static_cast<std::size_t>(i) * n2 + i] = 1;
  std::vector<T> scratch, blocks;
  rotate_one(method, bands, cs_phase, q, eye.data(), dense.data(), n2, scratch, blocks);
  for (int l = 0; l < bands; ++l) {
    const int size = 2 * l + 1, base = l * l;
    T* block = packed + sh_rotation_block_offset(l);
    for (int i = 0; i < size; ++i)
      for (int j = 0; j < size; ++j) block[i * size + j] = dense[static_cast<std::size_t>(base + i) * n2 + base + j];
  }
}

template <class T>
void apply_sh_rotation_matrix(int bands, const T* packed, std::size_t sets, const T* in, T* out, int channels,
                              int threads) {
  check_args(RotationMethod::ivanic, bands, channels, "apply_sh_rotation_matrix");
  const std::size_t per_set = static_cast<std::size_t>(bands) * bands * channels;
  auto body = [&](std::size_t begin, std::size_t end) {
    using kernels::staging::kRows;
    std::vector<T> tin(per_set * kRows), tout(per_set * kRows);
    for (std::size_t s = begin; s < end; s += kRows)
      apply_rows_any(bands, packed, std::min(kRows, end - s), in + s * per_set, out + s * per_set, channels,
                     reinterpret_cast<T(*)[kRows]>(tin.data()), reinterpret_cast<T(*)[kRows]>(tout.data()));
  };
  for_set_blocks(sets, threads, 1024, body);  // small batches are not worth a thread start
}

template <class T>
void sh_rotate_batch(RotationMethod method, int bands, bool cs_phase, std::size_t sets, const T* q, const T* in, T* out,
                     int channels, int threads) {
  check_args(method, bands, channels, "sh_rotate_batch");
  const std::size_t per_set = static_cast<std::size_t>(bands) * bands * channels;
  // exact / paper: the generated batch entries, which transpose blocks of 8 rotors into
  // structure-of-arrays form so the rotor-dependent part vectorises across rotors.
  auto body = [&](std::size_t begin, std::size_t end) {
    const std::size_t count = end - begin;
    const T* qb = q + 4 * begin;
    const T* ib = in + per_set * begin;
    T* ob = out + per_set * begin;
    switch (method) {
      case RotationMethod::exact: kernels::sh_rotate_many<T>(bands, cs_phase, count, qb, ib, ob, channels); return;
      case RotationMethod::paper:
        kernels::sh_rotate_paper_many<T>(bands, cs_phase, count, qb, ib, ob, channels);
        return;
      case RotationMethod::ivanic: {
        std::vector<T> scratch, blocks;
        for (std::size_t s = 0; s < count; ++s)
          rotate_one(method, bands, cs_phase, qb + 4 * s, ib + s * per_set, ob + s * per_set, channels, scratch,
                     blocks);
        return;
      }
    }
  };
  for_set_blocks(sets, threads, 256, body);
}

std::size_t matrix_path_min_sets(int bands) { return 2 * static_cast<std::size_t>(bands) * bands; }

template <class T>
void sh_rotate_sets(RotationMethod method, int bands, bool cs_phase, std::size_t rotors, const T* q, std::size_t sets,
                    const T* in, T* out, int channels, int threads) {
  check_args(method, bands, channels, "sh_rotate_sets");
  if (rotors != 1 && rotors != sets)
    throw std::invalid_argument("sh_rotate_sets: got " + std::to_string(rotors) + " rotors for " +
                                std::to_string(sets) + " coefficient sets (need 1 or one per set)");
  if (rotors == 1 && method != RotationMethod::ivanic) {  // the generated one-rotor kernels: rotor part once
    const std::size_t per_set = static_cast<std::size_t>(bands) * bands * channels;
    auto body = [&](std::size_t begin, std::size_t end) {
      auto kernel =
          method == RotationMethod::exact ? kernels::sh_rotate_one_rotor<T> : kernels::sh_rotate_paper_one_rotor<T>;
      kernel(bands, cs_phase, end - begin, q, in + per_set * begin, out + per_set * begin, channels);
    };
    for_set_blocks(sets, threads, 256, body);
    return;
  }
  if (rotors == 1 && sets >= matrix_path_min_sets(bands)) {
    std::vector<T> packed(sh_rotation_packed_size(bands));
    sh_rotation_matrix(method, bands, cs_phase, q, packed.data());
    apply_sh_rotation_matrix(bands, packed.data(), sets, in, out, channels, threads);
    return;
  }
  if (rotors == 1 && sets > 1) {
    std::vector<T> repeated(4 * sets);
    for (std::size_t s = 0; s < sets; ++s) std::copy(q, q + 4, repeated.begin() + 4 * s);
    sh_rotate_batch(method, bands, cs_phase, sets, repeated.data(), in, out, channels, threads);
    return;
  }
  sh_rotate_batch(method, bands, cs_phase, sets, q, in, out, channels, threads);
}

#define CGAPRT_INSTANTIATE(T)                                                                                       \
  template void sh_rotate<T>(RotationMethod, int, bool, const T*, const T*, T*, int);                               \
  template void sh_rotation_matrix<T>(RotationMethod, int, bool, const T*, T*);                                     \
  template void apply_sh_rotation_matrix<T>(int, const T*, std::size_t, const T*, T*, int, int);                    \
  template void sh_rotate_batch<T>(RotationMethod, int, bool, std::size_t, const T*, const T*, T*, int, int);       \
  template void sh_rotate_sets<T>(RotationMethod, int, bool, std::size_t, const T*, std::size_t, const T*, T*, int, \
                                  int);
CGAPRT_INSTANTIATE(float)
CGAPRT_INSTANTIATE(double)
#undef CGAPRT_INSTANTIATE

}  // namespace cgaprt
