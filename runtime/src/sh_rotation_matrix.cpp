// File: runtime/src/sh_rotation_matrix.cpp
// Purpose: packed SH rotation matrices and the batched rotation paths (see sh_rotation_matrix.hpp).
#include "cgaprt/sh_rotation_matrix.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "cgaprt/ivanic.hpp"
#include "cgaprt/kernels/sh_eval.hpp"  // kernels::max_bands (the rotation headers share the generated range)
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/kernels/sh_rotate_paper.hpp"
#include "cgaprt/parallel.hpp"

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

// out = D in for one set, D packed; in and out must not alias. C > 0: channel count known at compile
// time (1 and 3, the common cases, so the inner loops unroll); C = 0: `channels` at run time.
template <class T, int C>
inline void apply_blocks(int bands, const T* packed, const T* in, T* out, int channels) {
  const std::size_t c = C > 0 ? static_cast<std::size_t>(C) : static_cast<std::size_t>(channels);
  for (std::size_t k = 0; k < c; ++k) out[k] = packed[0] * in[k];  // band 0
  for (int l = 1; l < bands; ++l) {
    const int size = 2 * l + 1;
    const T* block = packed + sh_rotation_block_offset(l);
    const T* src = in + static_cast<std::size_t>(l * l) * c;
    T* dst = out + static_cast<std::size_t>(l * l) * c;
    for (int i = 0; i < size; ++i) {
      const T* row = block + i * size;
      T acc[C > 0 ? C : 1] = {};
      if constexpr (C > 0) {
        for (int j = 0; j < size; ++j)
          for (int k = 0; k < C; ++k) acc[k] += row[j] * src[j * C + k];
        for (int k = 0; k < C; ++k) dst[i * C + k] = acc[k];
      } else {
        T* row_out = dst + i * c;
        for (std::size_t k = 0; k < c; ++k) row_out[k] = 0;
        for (int j = 0; j < size; ++j) {
          const T d = row[j];
          const T* col_in = src + j * c;
          for (std::size_t k = 0; k < c; ++k) row_out[k] += d * col_in[k];
        }
      }
    }
  }
}

template <class T>
inline void apply_blocks_any(int bands, const T* packed, const T* in, T* out, int channels) {
  if (channels == 1) apply_blocks<T, 1>(bands, packed, in, out, 1);
  else if (channels == 3) apply_blocks<T, 3>(bands, packed, in, out, 3);
  else apply_blocks<T, 0>(bands, packed, in, out, channels);
}

// Path (b) on kTileSets sets at once: transpose them into a tile [coef][lane] whose lanes are the
// (set, channel) pairs, multiply by the blocks with the lanes innermost (vectorises across sets
// whatever the band), transpose back. The whole tile is read before it is written, so in == out is
// fine. Tiles: bands^2 * kTileSets * channels values each (24 KB for 8 bands, RGB, double).
constexpr std::size_t kTileSets = 16;

// C > 0: channel count known at compile time (1, 3), so a tile row (16 C lanes) is a fixed number of
// vector registers and the accumulator stays in registers; C = 0: `channels` at run time.
template <class T, int C>
void apply_tile(int bands, const T* packed, const T* in, T* out, int channels, T* __restrict tin,
                T* __restrict tout) {
  const std::size_t n2 = static_cast<std::size_t>(bands) * bands;
  const std::size_t c = C > 0 ? static_cast<std::size_t>(C) : static_cast<std::size_t>(channels);
  const std::size_t lanes = kTileSets * c, per_set = n2 * c;
  for (std::size_t s = 0; s < kTileSets; ++s)
    for (std::size_t j = 0; j < n2; ++j)
      for (std::size_t k = 0; k < c; ++k) tin[j * lanes + s * c + k] = in[s * per_set + j * c + k];
  for (std::size_t w = 0; w < lanes; ++w) tout[w] = packed[0] * tin[w];
  for (int l = 1; l < bands; ++l) {
    const int size = 2 * l + 1;
    const T* block = packed + sh_rotation_block_offset(l);
    const std::size_t base = static_cast<std::size_t>(l) * l;
    for (int i = 0; i < size; ++i) {
      const T* row = block + i * size;
      if constexpr (C > 0) {
        // GCC/Clang vector extension, 32-byte vectors (AVX; two SSE ops without it): a tile row is
        // kTileSets * C lanes = kRow vectors. Written explicitly because the auto-vectoriser, given a
        // fixed-length inner loop, vectorised the j loop instead (gathers; 3-4x slower for one channel).
        typedef T vec __attribute__((vector_size(32)));
        constexpr int kRow = static_cast<int>(kTileSets * C * sizeof(T) / 32);
        static_assert(kTileSets * C * sizeof(T) % 32 == 0, "tile rows must be whole vectors");
        vec acc[kRow];
        for (int r = 0; r < kRow; ++r) acc[r] = vec{};
        for (int j = 0; j < size; ++j) {
          const T d = row[j];
          const T* x = tin + (base + j) * lanes;
          for (int r = 0; r < kRow; ++r) {
            vec v;
            std::memcpy(&v, x + r * (32 / sizeof(T)), sizeof v);
            acc[r] += d * v;
          }
        }
        std::memcpy(tout + (base + i) * lanes, acc, sizeof acc);
      } else {
        T* o = tout + (base + i) * lanes;
        for (std::size_t w = 0; w < lanes; ++w) o[w] = 0;
        for (int j = 0; j < size; ++j) {
          const T d = row[j];
          const T* x = tin + (base + j) * lanes;
          for (std::size_t w = 0; w < lanes; ++w) o[w] += d * x[w];
        }
      }
    }
  }
  for (std::size_t s = 0; s < kTileSets; ++s)
    for (std::size_t j = 0; j < n2; ++j)
      for (std::size_t k = 0; k < c; ++k) out[s * per_set + j * c + k] = tout[j * lanes + s * c + k];
}

template <class T>
void apply_tile_any(int bands, const T* packed, const T* in, T* out, int channels, std::vector<T>& tin,
                    std::vector<T>& tout) {
  const std::size_t size = static_cast<std::size_t>(bands) * bands * kTileSets * channels;
  if (tin.size() < size) {
    tin.resize(size);
    tout.resize(size);
  }
  if (channels == 1) apply_tile<T, 1>(bands, packed, in, out, 1, tin.data(), tout.data());
  else if (channels == 3) apply_tile<T, 3>(bands, packed, in, out, 3, tin.data(), tout.data());
  else apply_tile<T, 0>(bands, packed, in, out, channels, tin.data(), tout.data());
}

// Runs body(begin, end) over [0, sets) on `threads` threads (0 = default) with chunk boundaries at
// multiples of kTileSets, so the batch kernels' 16-set blocks and scalar tails fall on the same sets
// whatever the thread count: results are bitwise independent of `threads`.
template <class Body>
void for_set_blocks(std::size_t sets, int threads, std::size_t min_parallel, const Body& body) {
  if (threads == 1 || sets < min_parallel) {
    body(std::size_t{0}, sets);
    return;
  }
  const std::size_t blocks = (sets + kTileSets - 1) / kTileSets;
  parallel_for(blocks, threads == 0 ? default_thread_count() : threads,
               [&](std::size_t b0, std::size_t b1, int) { body(b0 * kTileSets, std::min(sets, b1 * kTileSets)); });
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
    std::vector<T> tile_in, tile_out;
    std::size_t s = begin;
    for (; s + kTileSets <= end; s += kTileSets)
      apply_tile_any(bands, packed, in + s * per_set, out + s * per_set, channels, tile_in, tile_out);
    std::vector<T> scratch(per_set);
    for (; s < end; ++s) {  // the last < kTileSets sets, one at a time
      const T* src = in + s * per_set;
      T* dst = out + s * per_set;
      if (src == dst) {
        std::memcpy(scratch.data(), src, per_set * sizeof(T));
        src = scratch.data();
      }
      apply_blocks_any(bands, packed, src, dst, channels);
    }
  };
  for_set_blocks(sets, threads, 1024, body);  // small batches are not worth a thread start
}

template <class T>
void sh_rotate_batch(RotationMethod method, int bands, bool cs_phase, std::size_t sets, const T* q, const T* in,
                     T* out, int channels, int threads) {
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
      case RotationMethod::paper: kernels::sh_rotate_paper_many<T>(bands, cs_phase, count, qb, ib, ob, channels); return;
      case RotationMethod::ivanic: {
        std::vector<T> scratch, blocks;
        for (std::size_t s = 0; s < count; ++s)
          rotate_one(method, bands, cs_phase, qb + 4 * s, ib + s * per_set, ob + s * per_set, channels, scratch, blocks);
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

#define CGAPRT_INSTANTIATE(T)                                                                                \
  template void sh_rotate<T>(RotationMethod, int, bool, const T*, const T*, T*, int);                       \
  template void sh_rotation_matrix<T>(RotationMethod, int, bool, const T*, T*);                             \
  template void apply_sh_rotation_matrix<T>(int, const T*, std::size_t, const T*, T*, int, int);            \
  template void sh_rotate_batch<T>(RotationMethod, int, bool, std::size_t, const T*, const T*, T*, int, int); \
  template void sh_rotate_sets<T>(RotationMethod, int, bool, std::size_t, const T*, std::size_t, const T*, T*, int, int);
CGAPRT_INSTANTIATE(float)
CGAPRT_INSTANTIATE(double)
#undef CGAPRT_INSTANTIATE

}  // namespace cgaprt
