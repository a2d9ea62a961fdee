// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval/family.py).
// Every band count 1..8 behind one run-time `bands` argument; include sh_evalN.hpp
// instead for one band count. Convention: real orthonormal SH, flat index l(l+1)+m, z-up (theta from +z), (x, y, z) a unit
// vector. CsPhase = false: no Condon-Shortley phase (Y_1^-1 = +0.4886 y; the CGA construction,
// three.js, sphericart); CsPhase = true: with it (odd m negated; DirectXMath, the paper's Table 2).
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

#include "cgaprt/kernels/sh_eval1.hpp"
#include "cgaprt/kernels/sh_eval2.hpp"
#include "cgaprt/kernels/sh_eval3.hpp"
#include "cgaprt/kernels/sh_eval4.hpp"
#include "cgaprt/kernels/sh_eval5.hpp"
#include "cgaprt/kernels/sh_eval6.hpp"
#include "cgaprt/kernels/sh_eval7.hpp"
#include "cgaprt/kernels/sh_eval8.hpp"

namespace cgaprt {
namespace kernels {

// Band counts generated into this header (regenerate with --bands N for more).
constexpr int max_bands = 8;

namespace detail {
// The check inline, the message out of line (throw_bands): clang did not inline the whole, a call
// per direction (docs/generator.md, "One direction per call").
CGAPRT_KERNEL_INLINE void check_bands(int bands) {
  if (bands < 1 || bands > max_bands) throw_bands(bands, max_bands);
}
}  // namespace detail

// Runtime dispatch over band count and convention; out receives bands^2 values. Always inline (as
// gcc does anyway): clang kept it out of line, a call per direction (docs/generator-experiments.md).
template <class T>
CGAPRT_KERNEL_INLINE void sh_eval(int bands, bool cs_phase, T x, T y, T z, T* out) {
  detail::check_bands(bands);
  switch (bands) {
    case 1: return cs_phase ? sh_eval_1<T, true>(x, y, z, out) : sh_eval_1<T, false>(x, y, z, out);
    case 2: return cs_phase ? sh_eval_2<T, true>(x, y, z, out) : sh_eval_2<T, false>(x, y, z, out);
    case 3: return cs_phase ? sh_eval_3<T, true>(x, y, z, out) : sh_eval_3<T, false>(x, y, z, out);
    case 4: return cs_phase ? sh_eval_4<T, true>(x, y, z, out) : sh_eval_4<T, false>(x, y, z, out);
    case 5: return cs_phase ? sh_eval_5<T, true>(x, y, z, out) : sh_eval_5<T, false>(x, y, z, out);
    case 6: return cs_phase ? sh_eval_6<T, true>(x, y, z, out) : sh_eval_6<T, false>(x, y, z, out);
    case 7: return cs_phase ? sh_eval_7<T, true>(x, y, z, out) : sh_eval_7<T, false>(x, y, z, out);
    case 8: return cs_phase ? detail::sh_eval_8_call<T, true>(x, y, z, out) : detail::sh_eval_8_call<T, false>(x, y, z, out);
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

}  // namespace kernels
}  // namespace cgaprt
