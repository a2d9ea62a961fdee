// generated from specs/probe_relight.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:15b8a8853b2528b9
// regenerate: cgaprt-gen specs/probe_relight.cga --out generated
// Probe-volume relight, radiance = M L (specs/probe_relight.cga, docs/probes.md).
// radiance[p][k][c] = sum_j m[p][k][j] light[j][c] for probes p < count, K = bands^2: m [count][K][K],
// light [K][3], radiance [count][K][3], row-major float, the colour channels sharing M. The loops
// have compile-time bounds and are unrolled: straight-line code over the K terms of a row.
#pragma once
#include <cstddef>

#include "cgaprt/kernels/detail/common.hpp"

#if defined(__GNUC__) || defined(__clang__)
#define CGAPRT_UNROLL_ROW _Pragma("GCC unroll 64")
#else
#define CGAPRT_UNROLL_ROW
#endif

namespace cgaprt {
namespace kernels {
namespace detail {

template <std::size_t K>
CGAPRT_KERNEL_NOINLINE void probe_relight_k(std::size_t count, const float* m, const float* light, float* radiance) {
#if CGAPRT_LANE_VECTORS
  Rgb::V l[K];  // the channels in lanes: a row is one sum of K products
  for (std::size_t j = 0; j < K; ++j) l[j] = RgbIn<K>{light}[j].v;
  for (std::size_t p = 0; p < count; ++p) {
    const float* row = m + p * K * K;
    const RgbOut<K> out{radiance + p * K * 3};
    for (std::size_t k = 0; k < K; ++k, row += K) {
      Rgb s = Rgb(row[0]) * Rgb(l[0]);
      CGAPRT_UNROLL_ROW
      for (std::size_t j = 1; j < K; ++j) s = s + Rgb(row[j]) * Rgb(l[j]);
      out[k] = s;
    }
  }
#else
  for (std::size_t r = 0; r < count * K; ++r) {
    const float* row = m + r * K;
    for (std::size_t c = 0; c < 3; ++c) {
      float s = row[0] * light[c];
      CGAPRT_UNROLL_ROW
      for (std::size_t j = 1; j < K; ++j) s += row[j] * light[3 * j + c];
      radiance[3 * r + c] = s;
    }
  }
#endif
}

}  // namespace detail

inline void probe_relight(int bands, std::size_t count, const float* m, const float* light, float* radiance) {
  switch (bands) {
    case 1: return detail::probe_relight_k<1>(count, m, light, radiance);
    case 2: return detail::probe_relight_k<4>(count, m, light, radiance);
    case 3: return detail::probe_relight_k<9>(count, m, light, radiance);
    case 4: return detail::probe_relight_k<16>(count, m, light, radiance);
    case 5: return detail::probe_relight_k<25>(count, m, light, radiance);
    case 6: return detail::probe_relight_k<36>(count, m, light, radiance);
    case 7: return detail::probe_relight_k<49>(count, m, light, radiance);
    case 8: return detail::probe_relight_k<64>(count, m, light, radiance);
    default: detail::throw_bands(bands, 8);
  }
}

}  // namespace kernels
}  // namespace cgaprt
