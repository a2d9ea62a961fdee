// File: python/bindings/bind_rotate.cpp
// Purpose: cgaprt._core entry points for SH rotation (exact / paper / Ivanic), wrapped by
// python/cgaprt/rotate.py, which does the shape handling; rotor and coefficient checks are here.
// Conventions: see runtime/include/cgaprt/rotation/sh_rotation_matrix.hpp (rotors (w, x, y, z) unit,
// coefficients [set][coef][channel], rotations rotate the function).
#include <pybind11/numpy.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "bindings.hpp"
#include "cgaprt/rotation/ivanic.hpp"
#include "cgaprt/rotation/parallel.hpp"
#include "cgaprt/rotation/sh_rotation_matrix.hpp"

namespace py = pybind11;

namespace cgaprt::python {
namespace {

template <class T>
using carray = py::array_t<T, py::array::c_style>;

int bands_of(py::ssize_t count, const char* what) {
  py::ssize_t b = 0;
  while ((b + 1) * (b + 1) <= count) ++b;
  if (b < 1 || b * b != count)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(count) +
                                " coefficients is not a square n^2 (expected 1, 4, 9, 16, ...)");
  return static_cast<int>(b);
}

// Rotor and coefficient checks, done here rather than in numpy: a numpy pre-pass over 2^18 rotors
// cost more than the kernel itself. The kernels normalise by |q|^2 themselves (one square root
// in their rotor part), so a rotor only has to be finite and non-zero, with a length for which
// |q|^2 neither overflows nor underflows in T; other rotors (|q|^2 outside [2^-12, 2^12]) are
// scaled by their largest component first (what cgaprt.Rotor does in float64). The checks run chunk
// by chunk on the kernels' threads, next to the kernel's own reads and writes of the chunk (see run()).
constexpr std::size_t kChunkSets = 512;  // a multiple of the kernels' 8-set staging blocks

template <class T>
using bits_of = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

// Branch-free so it vectorises: the largest magnitude (sign bit cleared, compared as an integer)
// reaches the all-ones exponent only for inf or NaN. A max-reduction is one operation per vector;
// testing each exponent for equality took twice as long (docs/generator-experiments.md, "Runtime choices").
template <class T>
bool all_finite(const T* p, std::size_t n) {
  using U = bits_of<T>;
  constexpr U magnitude = sizeof(T) == 4 ? U(0x7fffffffu) : U(0x7fffffffffffffffull);
  constexpr U infinity = sizeof(T) == 4 ? U(0x7f800000u) : U(0x7ff0000000000000ull);
  U largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    U b;
    std::memcpy(&b, p + i, sizeof b);
    b &= magnitude;
    largest = b > largest ? b : largest;
  }
  return largest < infinity;
}

#if defined(__AVX2__)
// float with AVX2: four independent maxima (gcc's loop above keeps one dependency chain, one
// vector a cycle): faster in the per-set call (docs/generator-experiments.md, "Runtime choices").
bool all_finite(const float* p, std::size_t n) {
  const __m256i magnitude = _mm256_set1_epi32(0x7fffffff);
  __m256i m0 = _mm256_setzero_si256(), m1 = m0, m2 = m0, m3 = m0;
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    const auto at = [&](std::size_t k) {
      return _mm256_and_si256(magnitude, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + i + k)));
    };
    m0 = _mm256_max_epu32(m0, at(0));
    m1 = _mm256_max_epu32(m1, at(8));
    m2 = _mm256_max_epu32(m2, at(16));
    m3 = _mm256_max_epu32(m3, at(24));
  }
  const __m256i largest_finite = _mm256_set1_epi32(0x7f7fffff);
  const __m256i m = _mm256_max_epu32(_mm256_max_epu32(m0, m1), _mm256_max_epu32(m2, m3));
  const bool finite =
      _mm256_movemask_epi8(_mm256_cmpeq_epi32(_mm256_max_epu32(m, largest_finite), largest_finite)) == -1;
  return finite && all_finite<float>(p + i, n - i);
}
#endif

template <class R>
R largest_component(const R* q) {
  return std::max(std::max(std::fabs(q[0]), std::fabs(q[1])), std::max(std::fabs(q[2]), std::fabs(q[3])));
}

// True when every rotor of q[0..n) has |q|^2 in [2^-12, 2^12]: then it is finite (NaN and inf fail
// the comparison) and |q|^2 is safe in T. One branch-free pass, so it vectorises across rotors.
template <class R>
bool rotors_ready(const R* q, std::size_t n) {
  int bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const R n2 =
        q[4 * i] * q[4 * i] + q[4 * i + 1] * q[4 * i + 1] + q[4 * i + 2] * q[4 * i + 2] + q[4 * i + 3] * q[4 * i + 3];
    bad |= !((n2 >= R(1.0 / 4096)) & (n2 <= R(4096)));  // & not &&: no branch, so it vectorises
  }
  return bad == 0;
}

#if defined(__AVX__)
// float rotors with AVX, 8 at a time: squares, then three horizontal adds give the 8 squared
// lengths. gcc's vectorisation of the template above shuffles the stride-4 loads and was a third as
// fast (docs/generator-experiments.md, "Runtime choices").
bool rotors_ready(const float* q, std::size_t n) {
  const __m256 lo = _mm256_set1_ps(1.0f / 4096), hi = _mm256_set1_ps(4096.0f);
  __m256 ok = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 a = _mm256_loadu_ps(q + 4 * i), b = _mm256_loadu_ps(q + 4 * i + 8);
    const __m256 c = _mm256_loadu_ps(q + 4 * i + 16), d = _mm256_loadu_ps(q + 4 * i + 24);
    const __m256 ab = _mm256_hadd_ps(_mm256_mul_ps(a, a), _mm256_mul_ps(b, b));
    const __m256 cd = _mm256_hadd_ps(_mm256_mul_ps(c, c), _mm256_mul_ps(d, d));
    const __m256 n2 = _mm256_hadd_ps(ab, cd);  // the 8 rotors' |q|^2, lanes permuted (order is irrelevant)
    ok = _mm256_and_ps(ok, _mm256_and_ps(_mm256_cmp_ps(n2, lo, _CMP_GE_OQ), _mm256_cmp_ps(n2, hi, _CMP_LE_OQ)));
  }
  return _mm256_movemask_ps(ok) == 0xff && rotors_ready<float>(q + 4 * i, n - i);  // the template: the tail
}
#endif

// Copies n rotors into dst as T, each scaled by its largest component unless rotors_ready;
// false if one is zero or not finite (dst is then incomplete).
template <class T, class R>
bool prepare_rotors(const R* q, std::size_t n, T* dst) {
  for (std::size_t i = 0; i < n; ++i) {
    const R* r = q + 4 * i;
    if (!all_finite(r, 4)) return false;
    const R m = largest_component(r);
    if (!(m > 0)) return false;
    const R s = rotors_ready(r, 1) ? R(1) : m;
    for (int k = 0; k < 4; ++k) dst[4 * i + k] = static_cast<T>(r[k] / s);
  }
  return true;
}

std::string index_list(const std::vector<std::size_t>& indices) {  // as Python prints a list
  std::string s = "[";
  for (std::size_t i = 0; i < indices.size(); ++i) s += (i ? ", " : "") + std::to_string(indices[i]);
  return s + "]";
}

// The error for a rotor array that failed the checks, worded as cgaprt.rotor's: the first five
// non-finite rotors if there are any, else the first five zero ones.
template <class R>
[[noreturn]] void throw_bad_rotors(const R* q, std::size_t n) {
  std::vector<std::size_t> nonfinite, zero;
  for (std::size_t i = 0; i < n; ++i) {
    if (!all_finite(q + 4 * i, 4)) {
      if (nonfinite.size() < 5) nonfinite.push_back(i);
    } else if (!(largest_component(q + 4 * i) > 0) && zero.size() < 5) {
      zero.push_back(i);
    }
  }
  if (!nonfinite.empty())
    throw std::invalid_argument("rotor: rotor components must be finite (non-finite rotor at index " +
                                index_list(nonfinite) + ")");
  throw std::invalid_argument("rotor: a zero rotor is not a rotation (zero rotor at index " + index_list(zero) + ")");
}

// coeffs (N, n^2, C) contiguous, T; rotors (N, 4) or (1, 4) contiguous, R (float32 or float64,
// any non-zero length). sh_rotate_sets picks the kernel path: one rotor for many sets (b), else
// one rotor per set (a).
template <class T, class R>
py::array rotate_sets(const carray<T>& coeffs, const carray<R>& rotors, const std::string& method_name, bool cs_phase,
                      int threads, const py::object& out_arg) {
  if (coeffs.ndim() != 3) throw std::invalid_argument("coeffs must be (N, n^2, channels)");
  if (rotors.ndim() != 2 || rotors.shape(1) != 4) throw std::invalid_argument("rotor must be (N, 4)");
  if (threads < 0) throw std::invalid_argument("threads must be >= 0, got " + std::to_string(threads));
  const auto method = rotation_method_from_string(method_name);
  const std::size_t sets = static_cast<std::size_t>(coeffs.shape(0));
  const int bands = bands_of(coeffs.shape(1), "coeffs");
  const int channels = static_cast<int>(coeffs.shape(2));
  const std::size_t nrot = static_cast<std::size_t>(rotors.shape(0));
  if (nrot != 1 && nrot != sets)
    throw std::invalid_argument("rotor: got " + std::to_string(nrot) + " rotors for " + std::to_string(sets) +
                                " coefficient sets (need 1 or one per set)");
  // The result: a new array, or the caller's `out` (same shape and dtype, C-contiguous, writeable;
  // it may be coeffs itself). A fresh 2^18-set result costs page faults the kernel never sees.
  py::array out;
  if (out_arg.is_none()) {
    out = carray<T>({coeffs.shape(0), coeffs.shape(1), coeffs.shape(2)});
  } else {
    out = py::reinterpret_borrow<py::array>(out_arg);
    const bool fits = out.dtype().is(py::dtype::of<T>()) && out.ndim() == 3 && out.shape(0) == coeffs.shape(0) &&
                      out.shape(1) == coeffs.shape(1) && out.shape(2) == coeffs.shape(2) &&
                      (out.flags() & py::array::c_style) && out.writeable();
    if (!fits)
      throw std::invalid_argument("out must be a writeable C-contiguous array of the coefficients' shape and dtype");
  }
  const T* in = coeffs.data();
  const R* q = rotors.data();
  T* dst = static_cast<T*>(out.mutable_data());
  const std::size_t per_set = static_cast<std::size_t>(bands) * bands * channels;
  T one[4];  // the single rotor, checked once
  const bool one_rotor = nrot == 1 && sets != 1;
  std::atomic<bool> bad_coeffs{false}, bad_rotors{false};
  py::gil_scoped_release release;
  if (nrot == 1 && !prepare_rotors(q, 1, one)) throw_bad_rotors(q, 1);
  const bool in_place = dst == in || method == RotationMethod::ivanic;  // ivanic: checked before (see below)
  auto run = [&](std::size_t begin, std::size_t end) {
    T local[4 * kChunkSets];
    for (std::size_t s = begin; s < end; s += kChunkSets) {
      const std::size_t count = std::min(kChunkSets, end - s);
      const T* ci = in + per_set * s;
      T* co = dst + per_set * s;
      if (in_place && !all_finite(ci, per_set * count)) {
        bad_coeffs = true;
        continue;
      }
      const T* qc = one;
      // Rotors of the coefficients' type are checked after the kernel has read them (then they
      // are in L1; a pass before the kernel was the first to touch them in memory, and cost a tenth
      // of the call at 3 bands). A chunk with a rotor that needs scaling runs
      // again from scaled copies; one with a bad rotor is an error anyway. In place, the input is
      // gone after the kernel, so the rotors are checked before it.
      bool rotors_after = false;
      if (!one_rotor && nrot != 1) {
        const R* qs = q + 4 * s;
        if constexpr (std::is_same_v<T, R>) {
          rotors_after = !in_place;
          if (rotors_after || rotors_ready(qs, count)) qc = qs;
        }
        if (qc == one) {
          if (!prepare_rotors(qs, count, local)) {
            bad_rotors = true;
            continue;
          }
          qc = local;
        }
      }
      sh_rotate_sets(method, bands, cs_phase, one_rotor ? 1 : count, qc, count, ci, co, channels, 1);
      if (rotors_after && !rotors_ready(qc, count)) {
        if (!prepare_rotors(q + 4 * s, count, local)) {
          bad_rotors = true;
          continue;
        }
        sh_rotate_sets(method, bands, cs_phase, count, local, count, ci, co, channels, 1);
      }
      // Exact and paper kernels carry a NaN or inf coefficient into their output (every input
      // reaches some output through products and sums), so the check reads the chunk's output
      // while it is still in L1; a non-finite output from finite input (float overflow) is not an
      // error. Checking the input first instead costs a separate pass over memory.
      if (!in_place && !all_finite(co, per_set * count) && !all_finite(ci, per_set * count)) bad_coeffs = true;
    }
  };
  if (one_rotor && method == RotationMethod::ivanic) {
    // One matrix for all sets (built once, not per chunk): check every set, then one call.
    const bool finite = all_finite(in, per_set * sets);
    if (!finite) bad_coeffs = true;
    else sh_rotate_sets(method, bands, cs_phase, 1, one, sets, in, dst, channels, threads);
  } else if (threads == 1 || sets < 2 * kChunkSets) {
    run(0, sets);
  } else {
    const std::size_t chunks = (sets + kChunkSets - 1) / kChunkSets;
    parallel_for(chunks, threads == 0 ? default_thread_count() : threads,
                 [&](std::size_t c0, std::size_t c1, int) { run(c0 * kChunkSets, std::min(sets, c1 * kChunkSets)); });
  }
  if (bad_coeffs) throw std::invalid_argument("coeffs must be finite (found NaN or inf)");
  if (bad_rotors) throw_bad_rotors(q, nrot);
  py::gil_scoped_acquire acquire;  // the result's conversion touches Python objects
  return out;
}

template <class T>
py::array rotation_blocks(int bands, const carray<T>& rotor, const std::string& method_name, bool cs_phase) {
  if (rotor.ndim() != 1 || rotor.shape(0) != 4) throw std::invalid_argument("rotor must be (4,)");
  const auto method = rotation_method_from_string(method_name);
  if (bands < 1 || bands > rotation_max_bands(method))
    throw std::invalid_argument("bands must be in [1, " + std::to_string(rotation_max_bands(method)) +
                                "] for method '" + method_name + "', got " + std::to_string(bands));
  carray<T> out(static_cast<py::ssize_t>(sh_rotation_packed_size(bands)));
  sh_rotation_matrix(method, bands, cs_phase, rotor.data(), out.mutable_data());
  return out;
}

py::array ivanic_blocks(int bands, const carray<double>& matrix, bool cs_phase) {
  if (matrix.ndim() != 2 || matrix.shape(0) != 3 || matrix.shape(1) != 3)
    throw std::invalid_argument("matrix must have shape (3, 3)");
  if (bands < 1 || bands > rotation_max_bands(RotationMethod::ivanic))
    throw std::invalid_argument("bands must be in [1, " + std::to_string(rotation_max_bands(RotationMethod::ivanic)) +
                                "], got " + std::to_string(bands));
  carray<double> out(static_cast<py::ssize_t>(sh_rotation_packed_size(bands)));
  ivanic_rotation_blocks(bands, cs_phase, matrix.data(), out.mutable_data());
  return out;
}

bool is_float32(const py::array& a) { return a.dtype().is(py::dtype::of<float>()); }
bool is_float64(const py::array& a) { return a.dtype().is(py::dtype::of<double>()); }

}  // namespace

void bind_rotate(py::module_& m) {
  m.def(
      "rotate_sets",
      [](const py::array& coeffs, const py::array& rotors, const std::string& method, bool cs_phase, int threads,
         const py::object& out) {
        // Dispatch on dtype without converting (array_t<T, c_style> would copy a mismatched array).
        const bool r32 = is_float32(rotors), r64 = is_float64(rotors);
        if (!r32 && !r64) throw std::invalid_argument("rotor must be float32 or float64");
        if (is_float32(coeffs))
          return r32 ? rotate_sets<float, float>(coeffs.cast<carray<float>>(), rotors.cast<carray<float>>(), method,
                                                 cs_phase, threads, out)
                     : rotate_sets<float, double>(coeffs.cast<carray<float>>(), rotors.cast<carray<double>>(), method,
                                                  cs_phase, threads, out);
        if (is_float64(coeffs))
          return r32 ? rotate_sets<double, float>(coeffs.cast<carray<double>>(), rotors.cast<carray<float>>(), method,
                                                  cs_phase, threads, out)
                     : rotate_sets<double, double>(coeffs.cast<carray<double>>(), rotors.cast<carray<double>>(), method,
                                                   cs_phase, threads, out);
        throw std::invalid_argument("coeffs must be float32 or float64");
      },
      py::arg("coeffs"), py::arg("rotors"), py::arg("method"), py::arg("cs_phase"), py::arg("threads"),
      py::arg("out") = py::none(),
      "Rotate (N, n^2, C) coefficient sets by (N, 4) or (1, 4) rotors (w, x, y, z), any non-zero length. "
      "Checks that coefficients and rotors are finite and rotors non-zero. Rotates the function.");
  m.def(
      "rotation_blocks",
      [](int bands, const py::array& rotor, const std::string& method, bool cs_phase) {
        if (is_float32(rotor)) return rotation_blocks<float>(bands, rotor.cast<carray<float>>(), method, cs_phase);
        if (is_float64(rotor)) return rotation_blocks<double>(bands, rotor.cast<carray<double>>(), method, cs_phase);
        throw std::invalid_argument("rotor must be float32 or float64");
      },
      py::arg("bands"), py::arg("rotor"), py::arg("method"), py::arg("cs_phase"),
      "Packed block-diagonal SH rotation matrix (layout: cgaprt/rotation/sh_rotation_matrix.hpp).");
  m.def("ivanic_blocks", &ivanic_blocks, py::arg("bands"), py::arg("matrix"), py::arg("cs_phase"),
        "Ivanic-Ruedenberg packed blocks from a 3x3 rotation matrix (float64).");
  m.def(
      "rotation_max_bands",
      [](const std::string& method) { return rotation_max_bands(rotation_method_from_string(method)); },
      py::arg("method"));
}

}  // namespace cgaprt::python
