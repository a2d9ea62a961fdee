// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval/family.py).
// 6 band(s). Convention: real orthonormal SH, flat index l(l+1)+m, z-up (theta from +z), (x, y, z) a
// unit vector. CsPhase = false: no Condon-Shortley phase (Y_1^-1 = +0.4886 y; the CGA construction,
// three.js, sphericart); CsPhase = true: with it (odd m negated; DirectXMath, the paper's Table 2).
#pragma once
#include <algorithm>
#include <cstddef>

#include "cgaprt/kernels/detail/common.hpp"
#include "cgaprt/kernels/detail/direct_rows.hpp"
#include "cgaprt/kernels/detail/staging.hpp"

namespace cgaprt {
namespace kernels {

namespace detail {
// One float direction in lane vectors: SIMD within the direction (generator/families/sh_eval/lanes.py):
// 20 vector operations, 2 blends, 5 vectors gathered from scalars, 21 scalar operations
// and 5 stores, against 94 scalar operations and 36 stores. eval() returns false where
// there is no lane form (double, no vector extension, or x86 without AVX): the scalar code runs.
template <class T, bool CsPhase>
struct sh_eval_6_lanes {
  static CGAPRT_KERNEL_INLINE bool eval(T, T, T, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <bool CsPhase>
struct sh_eval_6_lanes<float, CsPhase> {
  typedef float T;
  typedef LaneVector<T, 8>::type V;
  static CGAPRT_KERNEL_INLINE bool eval(T x, T y, T z, T* out) {
    // (x + iy)^m = C_m + i S_m
    const T c2 = x * x - y * y, s2 = T(2.f) * x * y;
    const T c3 = c2 * x - s2 * y, s3 = c2 * y + s2 * x;
    const T c4 = c2 * c2 - s2 * s2, s4 = T(2.f) * c2 * s2;
    const T c5 = c4 * x - s4 * y, s5 = c4 * y + s4 * x;
    const T z2 = z * z;
    const V zv = (z - V{}), ones = (T(1.f) - V{});
    // out[0..8): (l, m) = (0,0) (1,-1) (1,0) (1,1) (2,-2) (2,-1) (2,0) (2,1)
    V h0 = (CsPhase ? V{0, 0, 0, 0, 0, 0, T(0.9461747f), 0} : V{0, 0, 0, 0, 0, 0, T(0.9461747f), 0});
    h0 = h0 * zv + (CsPhase ? V{0, 0, T(0.48860252f), 0, 0, T(-1.0925485f), 0, T(-1.0925485f)} : V{0, 0, T(0.48860252f), 0, 0, T(1.0925485f), 0, T(1.0925485f)});
    h0 = h0 * zv + (CsPhase ? V{T(0.2820948f), T(-0.48860252f), 0, T(-0.48860252f), T(0.54627424f), 0, T(-0.31539157f), 0} : V{T(0.2820948f), T(0.48860252f), 0, T(0.48860252f), T(0.54627424f), 0, T(-0.31539157f), 0});
    lanes_store(out + 0, h0 * (V{T(1.f), y, T(1.f), x, s2, y, T(1.f), x}));
    // out[8..16): (l, m) = (2,2) (3,-3) (3,-2) (3,-1) (3,0) (3,1) (3,2) (3,3)
    V h1 = (CsPhase ? V{0, 0, 0, 0, T(1.8658817f), 0, 0, 0} : V{0, 0, 0, 0, T(1.8658817f), 0, 0, 0});
    h1 = h1 * zv + (CsPhase ? V{0, 0, 0, T(-2.285229f), 0, T(-2.285229f), 0, 0} : V{0, 0, 0, T(2.285229f), 0, T(2.285229f), 0, 0});
    h1 = h1 * zv + (CsPhase ? V{0, 0, T(1.4453057f), 0, T(-1.119529f), 0, T(1.4453057f), 0} : V{0, 0, T(1.4453057f), 0, T(-1.119529f), 0, T(1.4453057f), 0});
    h1 = h1 * zv + (CsPhase ? V{T(0.54627424f), T(-0.5900436f), 0, T(0.4570458f), 0, T(0.4570458f), 0, T(-0.5900436f)} : V{T(0.54627424f), T(0.5900436f), 0, T(-0.4570458f), 0, T(-0.4570458f), 0, T(0.5900436f)});
    lanes_store(out + 8, h1 * (V{c2, s3, s2, y, T(1.f), x, c2, c3}));
    // out[16..24): (l, m) = (4,-4) (4,-3) (4,-2) (4,-1) (4,0) (4,1) (4,2) (4,3)
    V h2 = (CsPhase ? V{0, 0, 0, 0, T(3.7024941f), 0, 0, 0} : V{0, 0, 0, 0, T(3.7024941f), 0, 0, 0});
    h2 = h2 * zv + (CsPhase ? V{0, 0, 0, T(-4.683326f), 0, T(-4.683326f), 0, 0} : V{0, 0, 0, T(4.683326f), 0, T(4.683326f), 0, 0});
    h2 = h2 * zv + (CsPhase ? V{0, 0, T(3.3116114f), 0, T(-3.1735663f), 0, T(3.3116114f), 0} : V{0, 0, T(3.3116114f), 0, T(-3.1735663f), 0, T(3.3116114f), 0});
    h2 = h2 * zv + (CsPhase ? V{0, T(-1.7701308f), 0, T(2.0071397f), 0, T(2.0071397f), 0, T(-1.7701308f)} : V{0, T(1.7701308f), 0, T(-2.0071397f), 0, T(-2.0071397f), 0, T(1.7701308f)});
    h2 = h2 * zv + (CsPhase ? V{T(0.6258357f), 0, T(-0.47308734f), 0, T(0.31735665f), 0, T(-0.47308734f), 0} : V{T(0.6258357f), 0, T(-0.47308734f), 0, T(0.31735665f), 0, T(-0.47308734f), 0});
    lanes_store(out + 16, h2 * (V{s4, s3, s2, y, T(1.f), x, c2, c3}));
    // out[24..32): (l, m) = (4,4) (5,-5) (5,-4) (5,-3) (5,-2) (5,-1) (5,0) (5,1)
    V h3 = (CsPhase ? V{0, 0, 0, 0, 0, T(-9.51188f), T(7.3678703f), T(-9.51188f)} : V{0, 0, 0, 0, 0, T(9.51188f), T(7.3678703f), T(9.51188f)});
    h3 = h3 * z2 + (CsPhase ? V{0, 0, 0, T(-4.403145f), T(7.190305f), T(6.3412533f), T(-8.1865225f), T(6.3412533f)} : V{0, 0, 0, T(4.403145f), T(7.190305f), T(-6.3412533f), T(-8.1865225f), T(-6.3412533f)});
    h3 = h3 * z2 + (CsPhase ? V{T(0.6258357f), T(-0.6563821f), T(2.0756624f), T(0.4892383f), T(-2.3967683f), T(-0.45294666f), T(1.7542548f), T(-0.45294666f)} : V{T(0.6258357f), T(0.6563821f), T(2.0756624f), T(-0.4892383f), T(-2.3967683f), T(0.45294666f), T(1.7542548f), T(0.45294666f)});
    lanes_store(out + 24, h3 * (V{c4, s5, s4, s3, s2, y, T(1.f), x} * __builtin_shufflevector(ones, zv, 0, 1, 10, 3, 12, 5, 14, 7)));
    // out[28..36): (l, m) = (5,-2) (5,-1) (5,0) (5,1) (5,2) (5,3) (5,4) (5,5)
    V h4 = (CsPhase ? V{0, T(-9.51188f), T(7.3678703f), T(-9.51188f), 0, 0, 0, 0} : V{0, T(9.51188f), T(7.3678703f), T(9.51188f), 0, 0, 0, 0});
    h4 = h4 * z2 + (CsPhase ? V{T(7.190305f), T(6.3412533f), T(-8.1865225f), T(6.3412533f), T(7.190305f), T(-4.403145f), 0, 0} : V{T(7.190305f), T(-6.3412533f), T(-8.1865225f), T(-6.3412533f), T(7.190305f), T(4.403145f), 0, 0});
    h4 = h4 * z2 + (CsPhase ? V{T(-2.3967683f), T(-0.45294666f), T(1.7542548f), T(-0.45294666f), T(-2.3967683f), T(0.4892383f), T(2.0756624f), T(-0.6563821f)} : V{T(-2.3967683f), T(0.45294666f), T(1.7542548f), T(0.45294666f), T(-2.3967683f), T(-0.4892383f), T(2.0756624f), T(0.6563821f)});
    lanes_store(out + 28, h4 * (V{s2, y, T(1.f), x, c2, c3, c4, c5} * __builtin_shufflevector(ones, zv, 8, 1, 10, 3, 12, 5, 14, 7)));
    return true;
  }
};
#endif
}  // namespace detail

namespace detail {
// The scalar code, forced inline: the batched loop below must inline it to vectorise across
// directions, and at 5+ bands sh_eval_6 is past gcc's inlining limits (a call per direction,
// the batch 1.5-3.8x slower than one direction per call: docs/generator-experiments.md, "Batched SH evaluation").
// T is float, double or detail::Lanes (W directions); Out is T* or detail::DirectRows. Coefficients
// are written in index order (generator/families/sh_eval/direct.py).
template <class T, bool CsPhase, std::size_t Stride, class Out = T*>
CGAPRT_KERNEL_INLINE void sh_eval_6_scalar(T x, T y, T z, Out out) {
  (void)x; (void)y; (void)z;
  const T odd = CsPhase ? T(-1) : T(1);  // sign of odd-m coefficients
  (void)odd;
  out[0 * Stride] = T(0.28209479177387814);
  out[1 * Stride] = odd * (T(0.4886025119029199) * y);
  const T p1_0 = T(0.4886025119029199) * z;
  out[2 * Stride] = p1_0;
  out[3 * Stride] = odd * (T(0.4886025119029199) * x);
  const T s2 = T(2.0) * x * y;
  out[4 * Stride] = T(0.5462742152960396) * s2;
  const T p2_1 = T(1.0925484305920792) * z;
  out[5 * Stride] = odd * (p2_1 * y);
  const T p2_0 = T(1.9364916731037085) * p1_0 * z - T(0.31539156525252);
  out[6 * Stride] = p2_0;
  out[7 * Stride] = odd * (p2_1 * x);
  const T c2 = x * x - y * y;
  out[8 * Stride] = T(0.5462742152960396) * c2;
  const T s3 = c2 * y + s2 * x;
  out[9 * Stride] = odd * (T(0.5900435899266435) * s3);
  const T p3_2 = T(1.4453057213202771) * z;
  out[10 * Stride] = p3_2 * s2;
  const T p3_1 = T(2.091650066335189) * p2_1 * z - T(0.4570457994644657);
  out[11 * Stride] = odd * (p3_1 * y);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + T(1.9720265943665387) * p2_0 * z;
  out[12 * Stride] = p3_0;
  out[13 * Stride] = odd * (p3_1 * x);
  out[14 * Stride] = c2 * p3_2;
  const T c3 = c2 * x - s2 * y;
  out[15 * Stride] = odd * (T(0.5900435899266435) * c3);
  const T s4 = c3 * y + s3 * x;
  out[16 * Stride] = T(0.6258357354491761) * s4;
  const T p4_3 = T(1.7701307697799304) * z;
  out[17 * Stride] = odd * (p4_3 * s3);
  const T p4_2 = T(2.29128784747792) * p3_2 * z - T(0.47308734787878);
  out[18 * Stride] = p4_2 * s2;
  const T p4_1 = -(T(0.9797958971132712) * p2_1) + T(2.04939015319192) * p3_1 * z;
  out[19 * Stride] = odd * (p4_1 * y);
  const T p4_0 = -(T(1.0062305898749053) * p2_0) + T(1.984313483298443) * p3_0 * z;
  out[20 * Stride] = p4_0;
  out[21 * Stride] = odd * (p4_1 * x);
  out[22 * Stride] = c2 * p4_2;
  out[23 * Stride] = odd * (c3 * p4_3);
  const T c4 = c3 * x - s3 * y;
  out[24 * Stride] = T(0.6258357354491761) * c4;
  const T s5 = c4 * y + s4 * x;
  out[25 * Stride] = odd * (T(0.6563820568401701) * s5);
  const T p5_4 = T(2.075662314881041) * z;
  out[26 * Stride] = p5_4 * s4;
  const T p5_3 = T(2.48746859276655) * p4_3 * z - T(0.4892382994352504);
  out[27 * Stride] = odd * (p5_3 * s3);
  const T p5_2 = -(T(0.9476070829586857) * p3_2) + T(2.1712405933672376) * p4_2 * z;
  out[28 * Stride] = p5_2 * s2;
  const T p5_1 = -(T(0.9910312089651149) * p3_1) + T(2.03100960115899) * p4_1 * z;
  out[29 * Stride] = odd * (p5_1 * y);
  const T p5_0 = -(T(1.002853072844814) * p3_0) + T(1.98997487421324) * p4_0 * z;
  out[30 * Stride] = p5_0;
  out[31 * Stride] = odd * (p5_1 * x);
  out[32 * Stride] = c2 * p5_2;
  out[33 * Stride] = odd * (c3 * p5_3);
  out[34 * Stride] = c4 * p5_4;
  const T c5 = c4 * x - s4 * y;
  out[35 * Stride] = odd * (T(0.6563820568401701) * c5);
}

// What detail::DirectBatch runs: one direction, or W in Lanes written to W rows.
template <bool CsPhase>
struct sh_eval_6_rows {
  static constexpr std::size_t NC = 36;
  static constexpr bool direct = true;  // generator/families/sh_eval/direct.py
  template <class T, class Out>
  static CGAPRT_KERNEL_INLINE void eval(T x, T y, T z, Out out) {
    sh_eval_6_scalar<T, CsPhase, 1, Out>(x, y, z, out);
  }
};
}  // namespace detail

// Real orthonormal SH of 6 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 36 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 94 operations. Coefficient i is written to out[i * Stride].
// One float direction (Stride 1) runs in lane vectors where the compiler has them (above).
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_6(T x, T y, T z, T* out) {
  if (Stride == 1 && detail::sh_eval_6_lanes<T, CsPhase>::eval(x, y, z, out)) return;
  detail::sh_eval_6_scalar<T, CsPhase, Stride>(x, y, z, out);
}

// One block of 8 directions, evaluated into a [coefficient][direction] stage (the loop
// vectorises across directions) and written out as rows by the staging transposes; load(i0, nb,
// scratch) returns its x, y, z rows, a short block repeating its last direction.
template <class T, bool CsPhase, bool Full, class Load>
CGAPRT_KERNEL_INLINE void sh_eval_block_6(Load load, std::size_t i0, std::size_t nb, T* __restrict out) {
  constexpr std::size_t B = 8, NC = 36;
  T scratch[3][B], stage[NC][B];
  const detail::DirectionRows<T> rows = load(i0, Full ? B : nb, scratch);
  const T* __restrict x = rows.x;
  const T* __restrict y = rows.y;
  const T* __restrict z = rows.z;
  CGAPRT_LANE_LOOP
  for (std::size_t j = 0; j < B; ++j) detail::sh_eval_6_scalar<T, CsPhase, B>(x[j], y[j], z[j], &stage[0][j]);
  staging::store_rows(stage, int(NC), out + i0 * NC, NC, Full ? B : nb);
}

// Batched over directions read through load(); out row-major [n][36]. Full blocks and
// the short last one are compiled apart, so that full blocks read in place and store without row
// tests (docs/generator-experiments.md, "Batched SH evaluation").
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_6(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = 8;
  const std::size_t full = n / B * B;
  for (std::size_t i0 = 0; i0 < full; i0 += B) sh_eval_block_6<T, CsPhase, true>(load, i0, B, out);
  if (full < n) sh_eval_block_6<T, CsPhase, false>(load, full, n - full, out);
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][36].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_6(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  if (detail::DirectBatch<T>::soa(detail::sh_eval_6_rows<CsPhase>{}, n, x, y, z, out)) return;
  sh_eval_blocks_6<T, CsPhase>(
      n,
      [=](std::size_t i0, std::size_t nb, T (*scratch)[8]) {
        if (nb == 8) return detail::DirectionRows<T>{x + i0, y + i0, z + i0};  // in place
        for (std::size_t j = 0; j < 8; ++j) {  // a copy whose index repeats the last direction
          const std::size_t i = i0 + std::min(j, nb - 1);
          scratch[0][j] = x[i], scratch[1][j] = y[i], scratch[2][j] = z[i];
        }
        return detail::DirectionRows<T>{scratch[0], scratch[1], scratch[2]};
      },
      out);
}

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][36].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_6(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  if (detail::DirectBatch<T>::aos(detail::sh_eval_6_rows<CsPhase>{}, n, xyz, out)) return;
  sh_eval_blocks_6<T, CsPhase>(
      n,
      [=](std::size_t i0, std::size_t nb, T (*scratch)[8]) {
        if (nb == 8) staging::load_xyz_rows(xyz + 3 * i0, scratch);  // unmasked: the masked loads took 2x the time
        else staging::load_rows(xyz + 3 * i0, 3, nb, 3, scratch);  // a short block repeats its last direction
        return detail::DirectionRows<T>{scratch[0], scratch[1], scratch[2]};
      },
      out);
}

}  // namespace kernels
}  // namespace cgaprt
