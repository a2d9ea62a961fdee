// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// Real spherical harmonics (specs/sh_eval.cga, generator/families/sh_eval/family.py).
// 8 band(s). Convention: real orthonormal SH, flat index l(l+1)+m, z-up (theta from +z), (x, y, z) a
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
// 32 vector operations, 8 blends, 8 vectors gathered from scalars, 31 scalar operations
// and 8 stores, against 176 scalar operations and 64 stores. eval() returns false where
// there is no lane form (double, no vector extension, or x86 without AVX): the scalar code runs.
template <class T, bool CsPhase>
struct sh_eval_8_lanes {
  static CGAPRT_KERNEL_INLINE bool eval(T, T, T, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <bool CsPhase>
struct sh_eval_8_lanes<float, CsPhase> {
  typedef float T;
  typedef LaneVector<T, 8>::type V;
  static CGAPRT_KERNEL_INLINE bool eval(T x, T y, T z, T* out) {
    // (x + iy)^m = C_m + i S_m
    const T c2 = x * x - y * y, s2 = T(2.f) * x * y;
    const T c3 = c2 * x - s2 * y, s3 = c2 * y + s2 * x;
    const T c4 = c2 * c2 - s2 * s2, s4 = T(2.f) * c2 * s2;
    const T c5 = c4 * x - s4 * y, s5 = c4 * y + s4 * x;
    const T c6 = c3 * c3 - s3 * s3, s6 = T(2.f) * c3 * s3;
    const T c7 = c6 * x - s6 * y, s7 = c6 * y + s6 * x;
    const T z2 = z * z;
    const V zv = (z - V{}), ones = (T(1.f) - V{});
    // out[0..8): (l, m) = (0,0) (1,-1) (1,0) (1,1) (2,-2) (2,-1) (2,0) (2,1)
    V h0 = (CsPhase ? V{0, 0, 0, 0, 0, 0, T(0.9461747f), 0} : V{0, 0, 0, 0, 0, 0, T(0.9461747f), 0});
    h0 = h0 * z2 + (CsPhase ? V{T(0.2820948f), T(-0.48860252f), T(0.48860252f), T(-0.48860252f), T(0.54627424f), T(-1.0925485f), T(-0.31539157f), T(-1.0925485f)} : V{T(0.2820948f), T(0.48860252f), T(0.48860252f), T(0.48860252f), T(0.54627424f), T(1.0925485f), T(-0.31539157f), T(1.0925485f)});
    lanes_store(out + 0, h0 * (V{T(1.f), y, T(1.f), x, s2, y, T(1.f), x} * __builtin_shufflevector(ones, zv, 0, 1, 10, 3, 4, 13, 6, 15)));
    // out[8..16): (l, m) = (2,2) (3,-3) (3,-2) (3,-1) (3,0) (3,1) (3,2) (3,3)
    V h1 = (CsPhase ? V{0, 0, 0, T(-2.285229f), T(1.8658817f), T(-2.285229f), 0, 0} : V{0, 0, 0, T(2.285229f), T(1.8658817f), T(2.285229f), 0, 0});
    h1 = h1 * z2 + (CsPhase ? V{T(0.54627424f), T(-0.5900436f), T(1.4453057f), T(0.4570458f), T(-1.119529f), T(0.4570458f), T(1.4453057f), T(-0.5900436f)} : V{T(0.54627424f), T(0.5900436f), T(1.4453057f), T(-0.4570458f), T(-1.119529f), T(-0.4570458f), T(1.4453057f), T(0.5900436f)});
    lanes_store(out + 8, h1 * (V{c2, s3, s2, y, T(1.f), x, c2, c3} * __builtin_shufflevector(ones, zv, 0, 1, 10, 3, 12, 5, 14, 7)));
    // out[16..24): (l, m) = (4,-4) (4,-3) (4,-2) (4,-1) (4,0) (4,1) (4,2) (4,3)
    V h2 = (CsPhase ? V{0, 0, 0, 0, T(3.7024941f), 0, 0, 0} : V{0, 0, 0, 0, T(3.7024941f), 0, 0, 0});
    h2 = h2 * z2 + (CsPhase ? V{0, 0, T(3.3116114f), T(-4.683326f), T(-3.1735663f), T(-4.683326f), T(3.3116114f), 0} : V{0, 0, T(3.3116114f), T(4.683326f), T(-3.1735663f), T(4.683326f), T(3.3116114f), 0});
    h2 = h2 * z2 + (CsPhase ? V{T(0.6258357f), T(-1.7701308f), T(-0.47308734f), T(2.0071397f), T(0.31735665f), T(2.0071397f), T(-0.47308734f), T(-1.7701308f)} : V{T(0.6258357f), T(1.7701308f), T(-0.47308734f), T(-2.0071397f), T(0.31735665f), T(-2.0071397f), T(-0.47308734f), T(1.7701308f)});
    lanes_store(out + 16, h2 * (V{s4, s3, s2, y, T(1.f), x, c2, c3} * __builtin_shufflevector(ones, zv, 0, 9, 2, 11, 4, 13, 6, 15)));
    // out[24..32): (l, m) = (4,4) (5,-5) (5,-4) (5,-3) (5,-2) (5,-1) (5,0) (5,1)
    V h3 = (CsPhase ? V{0, 0, 0, 0, 0, T(-9.51188f), T(7.3678703f), T(-9.51188f)} : V{0, 0, 0, 0, 0, T(9.51188f), T(7.3678703f), T(9.51188f)});
    h3 = h3 * z2 + (CsPhase ? V{0, 0, 0, T(-4.403145f), T(7.190305f), T(6.3412533f), T(-8.1865225f), T(6.3412533f)} : V{0, 0, 0, T(4.403145f), T(7.190305f), T(-6.3412533f), T(-8.1865225f), T(-6.3412533f)});
    h3 = h3 * z2 + (CsPhase ? V{T(0.6258357f), T(-0.6563821f), T(2.0756624f), T(0.4892383f), T(-2.3967683f), T(-0.45294666f), T(1.7542548f), T(-0.45294666f)} : V{T(0.6258357f), T(0.6563821f), T(2.0756624f), T(-0.4892383f), T(-2.3967683f), T(0.45294666f), T(1.7542548f), T(0.45294666f)});
    lanes_store(out + 24, h3 * (V{c4, s5, s4, s3, s2, y, T(1.f), x} * __builtin_shufflevector(ones, zv, 0, 1, 10, 3, 12, 5, 14, 7)));
    // out[32..40): (l, m) = (5,2) (5,3) (5,4) (5,5) (6,-6) (6,-5) (6,-4) (6,-3)
    V h4 = (CsPhase ? V{T(7.190305f), T(-4.403145f), 0, 0, 0, 0, T(5.550214f), T(-10.133258f)} : V{T(7.190305f), T(4.403145f), 0, 0, 0, 0, T(5.550214f), T(10.133258f)});
    h4 = h4 * z2 + (CsPhase ? V{T(-2.3967683f), T(0.4892383f), T(2.0756624f), T(-0.6563821f), T(0.6831841f), T(-2.366619f), T(-0.5045649f), T(2.7636158f)} : V{T(-2.3967683f), T(-0.4892383f), T(2.0756624f), T(0.6563821f), T(0.6831841f), T(2.366619f), T(-0.5045649f), T(-2.7636158f)});
    lanes_store(out + 32, h4 * (V{c2, c3, c4, c5, s6, s5, s4, s3} * __builtin_shufflevector(ones, zv, 8, 1, 10, 3, 4, 13, 6, 15)));
    // out[40..48): (l, m) = (6,-2) (6,-1) (6,0) (6,1) (6,2) (6,3) (6,4) (6,5)
    V h5 = (CsPhase ? V{0, 0, T(14.684485f), 0, 0, 0, 0, 0} : V{0, 0, T(14.684485f), 0, 0, 0, 0, 0});
    h5 = h5 * z2 + (CsPhase ? V{T(15.199886f), T(-19.226505f), T(-20.0243f), T(-19.226505f), T(15.199886f), 0, 0, 0} : V{T(15.199886f), T(19.226505f), T(-20.0243f), T(19.226505f), T(15.199886f), 0, 0, 0});
    h5 = h5 * z2 + (CsPhase ? V{T(-8.290848f), T(17.478642f), T(6.674766f), T(17.478642f), T(-8.290848f), T(-10.133258f), T(5.550214f), 0} : V{T(-8.290848f), T(-17.478642f), T(6.674766f), T(-17.478642f), T(-8.290848f), T(10.133258f), T(5.550214f), 0});
    h5 = h5 * z2 + (CsPhase ? V{T(0.46060264f), T(-2.913107f), T(-0.317846f), T(-2.913107f), T(0.46060264f), T(2.7636158f), T(-0.5045649f), T(-2.366619f)} : V{T(0.46060264f), T(2.913107f), T(-0.317846f), T(2.913107f), T(0.46060264f), T(-2.7636158f), T(-0.5045649f), T(2.366619f)});
    lanes_store(out + 40, h5 * (V{s2, y, T(1.f), x, c2, c3, c4, c5} * __builtin_shufflevector(ones, zv, 0, 9, 2, 11, 4, 13, 6, 15)));
    // out[48..56): (l, m) = (6,6) (7,-7) (7,-6) (7,-5) (7,-4) (7,-3) (7,-2) (7,-1)
    V h6 = (CsPhase ? V{0, 0, 0, 0, 0, 0, 0, T(-38.75226f)} : V{0, 0, 0, 0, 0, 0, 0, T(38.75226f)});
    h6 = h6 * z2 + (CsPhase ? V{0, 0, 0, 0, 0, T(-22.373627f), T(31.641087f), T(44.714146f)} : V{0, 0, 0, 0, 0, T(22.373627f), T(31.641087f), T(-44.714146f)});
    h6 = h6 * z2 + (CsPhase ? V{0, 0, 0, T(-6.7459025f), T(13.491805f), T(10.326289f), T(-24.339298f), T(-12.194767f)} : V{0, 0, 0, T(6.7459025f), T(13.491805f), T(-10.326289f), T(-24.339298f), T(12.194767f)});
    h6 = h6 * z2 + (CsPhase ? V{T(0.6831841f), T(-0.70716274f), T(2.6459606f), T(0.5189156f), T(-3.1134934f), T(-0.4693768f), T(3.3189952f), T(0.45165804f)} : V{T(0.6831841f), T(0.70716274f), T(2.6459606f), T(-0.5189156f), T(-3.1134934f), T(0.4693768f), T(3.3189952f), T(-0.45165804f)});
    lanes_store(out + 48, h6 * (V{c6, s7, s6, s5, s4, s3, s2, y} * __builtin_shufflevector(ones, zv, 0, 1, 10, 3, 12, 5, 14, 7)));
    // out[56..64): (l, m) = (7,0) (7,1) (7,2) (7,3) (7,4) (7,5) (7,6) (7,7)
    V h7 = (CsPhase ? V{T(29.293955f), T(-38.75226f), 0, 0, 0, 0, 0, 0} : V{T(29.293955f), T(38.75226f), 0, 0, 0, 0, 0, 0});
    h7 = h7 * z2 + (CsPhase ? V{T(-47.321003f), T(44.714146f), T(31.641087f), T(-22.373627f), 0, 0, 0, 0} : V{T(-47.321003f), T(-44.714146f), T(31.641087f), T(22.373627f), 0, 0, 0, 0});
    h7 = h7 * z2 + (CsPhase ? V{T(21.509546f), T(-12.194767f), T(-24.339298f), T(10.326289f), T(13.491805f), T(-6.7459025f), 0, 0} : V{T(21.509546f), T(12.194767f), T(-24.339298f), T(-10.326289f), T(13.491805f), T(6.7459025f), 0, 0});
    h7 = h7 * z2 + (CsPhase ? V{T(-2.3899498f), T(0.45165804f), T(3.3189952f), T(-0.4693768f), T(-3.1134934f), T(0.5189156f), T(2.6459606f), T(-0.70716274f)} : V{T(-2.3899498f), T(-0.45165804f), T(3.3189952f), T(0.4693768f), T(-3.1134934f), T(-0.5189156f), T(2.6459606f), T(0.70716274f)});
    lanes_store(out + 56, h7 * (V{T(1.f), x, c2, c3, c4, c5, c6, c7} * __builtin_shufflevector(ones, zv, 8, 1, 10, 3, 12, 5, 14, 7)));
    return true;
  }
};
#endif
}  // namespace detail

namespace detail {
// The scalar code, forced inline: the batched loop below must inline it to vectorise across
// directions, and at 5+ bands sh_eval_8 is past gcc's inlining limits (a call per direction,
// the batch 1.5-3.8x slower than one direction per call: docs/generator-experiments.md, "Batched SH evaluation").
// T is float, double or detail::Lanes (W directions); Out is T* or detail::DirectRows. Coefficients
// are written in index order (generator/families/sh_eval/direct.py).
template <class T, bool CsPhase, std::size_t Stride, class Out = T*>
CGAPRT_KERNEL_INLINE void sh_eval_8_scalar(T x, T y, T z, Out out) {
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
  const T s6 = c5 * y + s5 * x;
  out[36 * Stride] = T(0.6831841051919143) * s6;
  const T p6_5 = T(2.366619162231752) * z;
  out[37 * Stride] = odd * (p6_5 * s5);
  const T p6_4 = T(2.6739483914241875) * p5_4 * z - T(0.5045649007287242);
  out[38 * Stride] = p6_4 * s4;
  const T p6_3 = -(T(0.9251848886516145) * p4_3) + T(2.3013683530231086) * p5_3 * z;
  out[39 * Stride] = odd * (p6_3 * s3);
  const T p6_2 = -(T(0.9736101204623269) * p4_2) + T(2.1139418156609704) * p5_2 * z;
  out[40 * Stride] = p6_2 * s2;
  const T p6_1 = -(T(0.9952267030562386) * p4_1) + T(2.0213149892370277) * p5_1 * z;
  out[41 * Stride] = odd * (p6_1 * y);
  const T p6_0 = -(T(1.0015420209622192) * p4_0) + T(1.9930434571835662) * p5_0 * z;
  out[42 * Stride] = p6_0;
  out[43 * Stride] = odd * (p6_1 * x);
  out[44 * Stride] = c2 * p6_2;
  out[45 * Stride] = odd * (c3 * p6_3);
  out[46 * Stride] = c4 * p6_4;
  out[47 * Stride] = odd * (c5 * p6_5);
  const T c6 = c5 * x - s5 * y;
  out[48 * Stride] = T(0.6831841051919143) * c6;
  const T s7 = c6 * y + s6 * x;
  out[49 * Stride] = odd * (T(0.7071627325245962) * s7);
  const T p7_6 = T(2.6459606618019) * z;
  out[50 * Stride] = p7_6 * s6;
  const T p7_5 = T(2.850438562747845) * p6_5 * z - T(0.5189155787202603);
  out[51 * Stride] = odd * (p7_5 * s5);
  const T p7_4 = -(T(0.9090909090909091) * p5_4) + T(2.4308621740219887) * p6_4 * z;
  out[52 * Stride] = p7_4 * s4;
  const T p7_3 = -(T(0.959403223600247) * p5_3) + T(2.207940216581962) * p6_3 * z;
  out[53 * Stride] = odd * (p7_3 * s3);
  const T p7_2 = -(T(0.9847319278346619) * p5_2) + T(2.0816659994661326) * p6_2 * z;
  out[54 * Stride] = p7_2 * s2;
  const T p7_1 = -(T(0.9971550440218321) * p5_1) + T(2.0155644370746373) * p6_1 * z;
  out[55 * Stride] = odd * (p7_1 * y);
  const T p7_0 = -(T(1.000927213921958) * p5_0) + T(1.9948914348241344) * p6_0 * z;
  out[56 * Stride] = p7_0;
  out[57 * Stride] = odd * (p7_1 * x);
  out[58 * Stride] = c2 * p7_2;
  out[59 * Stride] = odd * (c3 * p7_3);
  out[60 * Stride] = c4 * p7_4;
  out[61 * Stride] = odd * (c5 * p7_5);
  out[62 * Stride] = c6 * p7_6;
  const T c7 = c6 * x - s6 * y;
  out[63 * Stride] = odd * (T(0.7071627325245962) * c7);
}

// What detail::DirectBatch runs: one direction, or W in Lanes written to W rows.
template <bool CsPhase>
struct sh_eval_8_rows {
  static constexpr std::size_t NC = 64;
  static constexpr bool direct = true;  // generator/families/sh_eval/direct.py
  template <class T, class Out>
  static CGAPRT_KERNEL_INLINE void eval(T x, T y, T z, Out out) {
    sh_eval_8_scalar<T, CsPhase, 1, Out>(x, y, z, out);
  }
};
}  // namespace detail

// Real orthonormal SH of 8 band(s) at the unit direction (x, y, z): out[l(l+1)+m], 64 values.
// z-up; no Condon-Shortley phase (cs=true: odd m negated).
// Straight-line code: 176 operations. Coefficient i is written to out[i * Stride].
// One float direction (Stride 1) runs in lane vectors where the compiler has them (above).
template <class T, bool CsPhase = false, std::size_t Stride = 1>
inline void sh_eval_8(T x, T y, T z, T* out) {
  if (Stride == 1 && detail::sh_eval_8_lanes<T, CsPhase>::eval(x, y, z, out)) return;
  detail::sh_eval_8_scalar<T, CsPhase, Stride>(x, y, z, out);
}

namespace detail {
// One direction as the dispatching sh_eval calls it: out of line from 8 bands, its code generation its
// own wherever the caller is. Below 8 bands the lane form is small, and inline it was faster
// (docs/generator.md, "One direction per call").
template <class T, bool CsPhase>
CGAPRT_KERNEL_NOINLINE void sh_eval_8_call(T x, T y, T z, T* out) {
  sh_eval_8<T, CsPhase>(x, y, z, out);
}
}  // namespace detail

// One block of 8 directions, evaluated into a [coefficient][direction] stage (the loop
// vectorises across directions) and written out as rows by the staging transposes; load(i0, nb,
// scratch) returns its x, y, z rows, a short block repeating its last direction.
template <class T, bool CsPhase, bool Full, class Load>
CGAPRT_KERNEL_INLINE void sh_eval_block_8(Load load, std::size_t i0, std::size_t nb, T* __restrict out) {
  constexpr std::size_t B = 8, NC = 64;
  T scratch[3][B], stage[NC][B];
  const detail::DirectionRows<T> rows = load(i0, Full ? B : nb, scratch);
  const T* __restrict x = rows.x;
  const T* __restrict y = rows.y;
  const T* __restrict z = rows.z;
  CGAPRT_LANE_LOOP
  for (std::size_t j = 0; j < B; ++j) detail::sh_eval_8_scalar<T, CsPhase, B>(x[j], y[j], z[j], &stage[0][j]);
  staging::store_rows(stage, int(NC), out + i0 * NC, NC, Full ? B : nb);
}

// Batched over directions read through load(); out row-major [n][64]. Full blocks and
// the short last one are compiled apart, so that full blocks read in place and store without row
// tests (docs/generator-experiments.md, "Batched SH evaluation").
template <class T, bool CsPhase, class Load>
inline void sh_eval_blocks_8(std::size_t n, Load load, T* __restrict out) {
  constexpr std::size_t B = 8;
  const std::size_t full = n / B * B;
  for (std::size_t i0 = 0; i0 < full; i0 += B) sh_eval_block_8<T, CsPhase, true>(load, i0, B, out);
  if (full < n) sh_eval_block_8<T, CsPhase, false>(load, full, n - full, out);
}

// Batched over structure-of-arrays directions x[i], y[i], z[i]; out row-major [n][64].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_8(std::size_t n, const T* __restrict x, const T* __restrict y,
                                  const T* __restrict z, T* __restrict out) {
  if (detail::DirectBatch<T>::soa(detail::sh_eval_8_rows<CsPhase>{}, n, x, y, z, out)) return;
  sh_eval_blocks_8<T, CsPhase>(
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

// Batched over interleaved directions xyz[3 i + 0..2] (numpy (n, 3)); out row-major [n][64].
template <class T, bool CsPhase = false>
inline void sh_eval_batch_aos_8(std::size_t n, const T* __restrict xyz, T* __restrict out) {
  if (detail::DirectBatch<T>::aos(detail::sh_eval_8_rows<CsPhase>{}, n, xyz, out)) return;
  sh_eval_blocks_8<T, CsPhase>(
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
