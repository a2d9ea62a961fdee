// generated from specs/sh_rotate_paper.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:2ebe41c9741038c0
// regenerate: cgaprt-gen specs/sh_rotate_paper.cga --out generated
// The paper's per-coefficient scaling 'rotation' (specs/sh_rotate_paper.cga) — not a rotation.
// 5 band(s), every shape. Convention: real orthonormal SH, index l(l+1)+m, z-up. The rotor
// q = (w, x, y, z) is R = w - x e23 - y e31 - z e12 (the quaternion; the paper's [a, b, c, d]); the
// function is rotated, g(s) = f(R^-1 s). Coefficients are [coef][channel]; in may equal out.
// CsPhase = false: no Condon-Shortley phase; true: with it (odd m negated in and out).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "cgaprt/kernels/detail/common.hpp"
#include "cgaprt/kernels/detail/staging.hpp"

namespace cgaprt {
namespace kernels {
namespace detail {

// The rotor part: 376 operations; its 24 results are what the per-channel part needs.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_5_setup(T R_w, T R_x, T R_y, T R_z, T& d1_out, T& d2_out, T& d3_out, T& d4_out, T& d5_out, T& d6_out, T& d7_out, T& d8_out, T& d9_out, T& d10_out, T& d11_out, T& d12_out, T& d13_out, T& d14_out, T& d15_out, T& d16_out, T& d17_out, T& d18_out, T& d19_out, T& d20_out, T& d21_out, T& d22_out, T& d23_out, T& d24_out) {
  const T inv_n2 = (T(1.0) / (R_w * R_w + R_x * R_x + R_y * R_y + R_z * R_z));
  const T m00 = inv_n2 * (R_w * R_w + R_x * R_x - R_y * R_y - R_z * R_z);
  const T m01 = inv_n2 * (-(T(2.0) * R_w * R_z) + T(2.0) * R_x * R_y);
  const T m02 = inv_n2 * (T(2.0) * R_w * R_y + T(2.0) * R_x * R_z);
  const T m10 = inv_n2 * (T(2.0) * R_w * R_z + T(2.0) * R_x * R_y);
  const T m11 = inv_n2 * (R_w * R_w - R_x * R_x + R_y * R_y - R_z * R_z);
  const T m12 = inv_n2 * (-(T(2.0) * R_w * R_x) + T(2.0) * R_y * R_z);
  const T m20 = inv_n2 * (-(T(2.0) * R_w * R_y) + T(2.0) * R_x * R_z);
  const T m21 = inv_n2 * (T(2.0) * R_w * R_x + T(2.0) * R_y * R_z);
  const T m22 = inv_n2 * (R_w * R_w - R_x * R_x - R_y * R_y + R_z * R_z);
  const T r1_y = T(1.0) * m11;
  const T d1 = T(1.0) * r1_y;
  const T r2_z = m22;
  const T y2_p1_0 = T(0.4886025119029199) * r2_z;
  const T d2 = T(2.046653415892977) * y2_p1_0;
  const T r3_x = T(1.0) * m00;
  const T d3 = T(1.0) * r3_x;
  const T r4_x = T(0.7071067811865476) * m00 + T(0.7071067811865476) * m01;
  const T r4_y = T(0.7071067811865476) * m10 + T(0.7071067811865476) * m11;
  const T y4_s2 = T(2.0) * r4_x * r4_y;
  const T d4 = T(1.0) * y4_s2;
  const T r5_y = T(0.7071067811865476) * m11 + T(0.7071067811865476) * m12;
  const T r5_z = T(0.7071067811865476) * m21 + T(0.7071067811865476) * m22;
  const T y5_p2_1 = T(1.0925484305920792) * r5_z;
  const T d5 = T(1.830582465727538) * y5_p2_1 * r5_y;
  const T r6_z = m22;
  const T y6_p1_0 = T(0.4886025119029199) * r6_z;
  const T y6_p2_0 = T(1.9364916731037085) * y6_p1_0 * r6_z - T(0.31539156525252);
  const T d6 = T(1.5853309190424043) * y6_p2_0;
  const T r7_x = T(0.7071067811865476) * m00 + T(0.7071067811865476) * m02;
  const T r7_z = T(0.7071067811865476) * m20 + T(0.7071067811865476) * m22;
  const T y7_p2_1 = T(1.0925484305920792) * r7_z;
  const T d7 = T(1.830582465727538) * y7_p2_1 * r7_x;
  const T r8_x = T(1.0) * m00;
  const T r8_y = T(1.0) * m10;
  const T y8_c2 = r8_x * r8_x - r8_y * r8_y;
  const T d8 = T(1.0) * y8_c2;
  const T r9_x = T(0.8660254037844386) * m00 + T(0.5) * m01;
  const T r9_y = T(0.8660254037844386) * m10 + T(0.5) * m11;
  const T y9_c2 = r9_x * r9_x - r9_y * r9_y;
  const T y9_s2 = T(2.0) * r9_x * r9_y;
  const T y9_s3 = y9_s2 * r9_x + y9_c2 * r9_y;
  const T d9 = T(1.0) * y9_s3;
  const T r10_x = T(0.5773502691896257) * m00 + T(0.5773502691896257) * m01 + T(0.5773502691896257) * m02;
  const T r10_y = T(0.5773502691896257) * m10 + T(0.5773502691896257) * m11 + T(0.5773502691896257) * m12;
  const T r10_z = T(0.5773502691896257) * m20 + T(0.5773502691896257) * m21 + T(0.5773502691896257) * m22;
  const T y10_s2 = T(2.0) * r10_x * r10_y;
  const T y10_p3_2 = T(1.4453057213202771) * r10_z;
  const T d10 = T(1.7975962960832887) * y10_p3_2 * y10_s2;
  const T r11_y = T(0.5163977794943223) * m11 + T(0.8563488385776753) * m12;
  const T r11_z = T(0.5163977794943223) * m21 + T(0.8563488385776753) * m22;
  const T y11_p2_1 = T(1.0925484305920792) * r11_z;
  const T y11_p3_1 = T(2.091650066335189) * y11_p2_1 * r11_z - T(0.4570457994644657);
  const T d11 = T(1.588865663495393) * y11_p3_1 * r11_y;
  const T r12_z = m22;
  const T y12_p1_0 = T(0.4886025119029199) * r12_z;
  const T y12_p2_0 = T(1.9364916731037085) * y12_p1_0 * r12_z - T(0.31539156525252);
  const T y12_p3_0 = -(T(1.0183501544346312) * y12_p1_0) + T(1.9720265943665387) * y12_p2_0 * r12_z;
  const T d12 = T(1.3398491713813576) * y12_p3_0;
  const T r13_x = T(0.5163977794943223) * m00 + T(0.8563488385776753) * m02;
  const T r13_z = T(0.5163977794943223) * m20 + T(0.8563488385776753) * m22;
  const T y13_p2_1 = T(1.0925484305920792) * r13_z;
  const T y13_p3_1 = T(2.091650066335189) * y13_p2_1 * r13_z - T(0.4570457994644657);
  const T d13 = T(1.588865663495393) * y13_p3_1 * r13_x;
  const T r14_x = T(0.816496580927726) * m00 + T(0.5773502691896257) * m02;
  const T r14_y = T(0.816496580927726) * m10 + T(0.5773502691896257) * m12;
  const T r14_z = T(0.816496580927726) * m20 + T(0.5773502691896257) * m22;
  const T y14_c2 = r14_x * r14_x - r14_y * r14_y;
  const T y14_p3_2 = T(1.4453057213202771) * r14_z;
  const T d14 = T(1.7975962960832887) * y14_c2 * y14_p3_2;
  const T r15_x = T(1.0) * m00;
  const T r15_y = T(1.0) * m10;
  const T y15_c2 = r15_x * r15_x - r15_y * r15_y;
  const T y15_s2 = T(2.0) * r15_x * r15_y;
  const T y15_c3 = y15_c2 * r15_x - y15_s2 * r15_y;
  const T d15 = T(1.0) * y15_c3;
  const T r16_x = T(0.9238795325112867) * m00 + T(0.3826834323650898) * m01;
  const T r16_y = T(0.9238795325112867) * m10 + T(0.3826834323650898) * m11;
  const T y16_c2 = r16_x * r16_x - r16_y * r16_y;
  const T y16_s2 = T(2.0) * r16_x * r16_y;
  const T y16_c3 = y16_c2 * r16_x - y16_s2 * r16_y;
  const T y16_s3 = y16_s2 * r16_x + y16_c2 * r16_y;
  const T y16_s4 = y16_s3 * r16_x + y16_c3 * r16_y;
  const T d16 = T(1.0) * y16_s4;
  const T r17_x = T(0.75) * m00 + T(0.4330127018922193) * m01 + T(0.5) * m02;
  const T r17_y = T(0.75) * m10 + T(0.4330127018922193) * m11 + T(0.5) * m12;
  const T r17_z = T(0.75) * m20 + T(0.4330127018922193) * m21 + T(0.5) * m22;
  const T y17_c2 = r17_x * r17_x - r17_y * r17_y;
  const T y17_s2 = T(2.0) * r17_x * r17_y;
  const T y17_s3 = y17_s2 * r17_x + y17_c2 * r17_y;
  const T y17_p4_3 = T(1.7701307697799304) * r17_z;
  const T d17 = T(1.7395333092033773) * y17_p4_3 * y17_s3;
  const T r18_x = T(0.4629100498862757) * m00 + T(0.4629100498862757) * m01 + T(0.7559289460184545) * m02;
  const T r18_y = T(0.4629100498862757) * m10 + T(0.4629100498862757) * m11 + T(0.7559289460184545) * m12;
  const T r18_z = T(0.4629100498862757) * m20 + T(0.4629100498862757) * m21 + T(0.7559289460184545) * m22;
  const T y18_s2 = T(2.0) * r18_x * r18_y;
  const T y18_p3_2 = T(1.4453057213202771) * r18_z;
  const T y18_p4_2 = T(2.29128784747792) * y18_p3_2 * r18_z - T(0.47308734787878);
  const T d18 = T(1.6440468790069378) * y18_p4_2 * y18_s2;
  const T r19_y = T(0.40478769564164724) * m11 + T(0.9144106962722632) * m12;
  const T r19_z = T(0.40478769564164724) * m21 + T(0.9144106962722632) * m22;
  const T y19_p2_1 = T(1.0925484305920792) * r19_z;
  const T y19_p3_1 = T(2.091650066335189) * y19_p2_1 * r19_z - T(0.4570457994644657);
  const T y19_p4_1 = -(T(0.9797958971132712) * y19_p2_1) + T(2.04939015319192) * y19_p3_1 * r19_z;
  const T d19 = T(1.4153666750345653) * y19_p4_1 * r19_y;
  const T r20_z = m22;
  const T y20_p1_0 = T(0.4886025119029199) * r20_z;
  const T y20_p2_0 = T(1.9364916731037085) * y20_p1_0 * r20_z - T(0.31539156525252);
  const T y20_p3_0 = -(T(1.0183501544346312) * y20_p1_0) + T(1.9720265943665387) * y20_p2_0 * r20_z;
  const T y20_p4_0 = -(T(1.0062305898749053) * y20_p2_0) + T(1.984313483298443) * y20_p3_0 * r20_z;
  const T d20 = T(1.1816359006036774) * y20_p4_0;
  const T r21_x = T(0.40478769564164724) * m00 + T(0.9144106962722632) * m02;
  const T r21_z = T(0.40478769564164724) * m20 + T(0.9144106962722632) * m22;
  const T y21_p2_1 = T(1.0925484305920792) * r21_z;
  const T y21_p3_1 = T(2.091650066335189) * y21_p2_1 * r21_z - T(0.4570457994644657);
  const T y21_p4_1 = -(T(0.9797958971132712) * y21_p2_1) + T(2.04939015319192) * y21_p3_1 * r21_z;
  const T d21 = T(1.4153666750345653) * y21_p4_1 * r21_x;
  const T r22_x = T(0.6546536707079772) * m00 + T(0.7559289460184545) * m02;
  const T r22_y = T(0.6546536707079772) * m10 + T(0.7559289460184545) * m12;
  const T r22_z = T(0.6546536707079772) * m20 + T(0.7559289460184545) * m22;
  const T y22_c2 = r22_x * r22_x - r22_y * r22_y;
  const T y22_p3_2 = T(1.4453057213202771) * r22_z;
  const T y22_p4_2 = T(2.29128784747792) * y22_p3_2 * r22_z - T(0.47308734787878);
  const T d22 = T(1.6440468790069378) * y22_c2 * y22_p4_2;
  const T r23_x = T(0.8660254037844386) * m00 + T(0.5) * m02;
  const T r23_y = T(0.8660254037844386) * m10 + T(0.5) * m12;
  const T r23_z = T(0.8660254037844386) * m20 + T(0.5) * m22;
  const T y23_c2 = r23_x * r23_x - r23_y * r23_y;
  const T y23_s2 = T(2.0) * r23_x * r23_y;
  const T y23_c3 = y23_c2 * r23_x - y23_s2 * r23_y;
  const T y23_p4_3 = T(1.7701307697799304) * r23_z;
  const T d23 = T(1.7395333092033773) * y23_c3 * y23_p4_3;
  const T r24_x = T(1.0) * m00;
  const T r24_y = T(1.0) * m10;
  const T y24_c2 = r24_x * r24_x - r24_y * r24_y;
  const T y24_s2 = T(2.0) * r24_x * r24_y;
  const T y24_c3 = y24_c2 * r24_x - y24_s2 * r24_y;
  const T y24_s3 = y24_s2 * r24_x + y24_c2 * r24_y;
  const T y24_c4 = y24_c3 * r24_x - y24_s3 * r24_y;
  const T d24 = T(1.0) * y24_c4;
  d1_out = d1;
  d2_out = d2;
  d3_out = d3;
  d4_out = d4;
  d5_out = d5;
  d6_out = d6;
  d7_out = d7;
  d8_out = d8;
  d9_out = d9;
  d10_out = d10;
  d11_out = d11;
  d12_out = d12;
  d13_out = d13;
  d14_out = d14;
  d15_out = d15;
  d16_out = d16;
  d17_out = d17;
  d18_out = d18;
  d19_out = d19;
  d20_out = d20;
  d21_out = d21;
  d22_out = d22;
  d23_out = d23;
  d24_out = d24;
}

// The per-channel part, written once for every shape: 24 operations. Reads in[0..25) and
// writes out[0..25) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_5_apply(T d1, T d2, T d3, T d4, T d5, T d6, T d7, T d8, T d9, T d10, T d11, T d12, T d13, T d14, T d15, T d16, T d17, T d18, T d19, T d20, T d21, T d22, T d23, T d24, In in, Out out) {
  const T c0 = in[0];
  const T c1 = in[1];
  const T c2 = in[2];
  const T c3 = in[3];
  const T c4 = in[4];
  const T c5 = in[5];
  const T c6 = in[6];
  const T c7 = in[7];
  const T c8 = in[8];
  const T c9 = in[9];
  const T c10 = in[10];
  const T c11 = in[11];
  const T c12 = in[12];
  const T c13 = in[13];
  const T c14 = in[14];
  const T c15 = in[15];
  const T c16 = in[16];
  const T c17 = in[17];
  const T c18 = in[18];
  const T c19 = in[19];
  const T c20 = in[20];
  const T c21 = in[21];
  const T c22 = in[22];
  const T c23 = in[23];
  const T c24 = in[24];
  const T v0 = c1 * d1;
  const T v1 = c2 * d2;
  const T v2 = c3 * d3;
  const T v3 = c4 * d4;
  const T v4 = c5 * d5;
  const T v5 = c6 * d6;
  const T v6 = c7 * d7;
  const T v7 = c8 * d8;
  const T v8 = c9 * d9;
  const T v9 = c10 * d10;
  const T v10 = c11 * d11;
  const T v11 = c12 * d12;
  const T v12 = c13 * d13;
  const T v13 = c14 * d14;
  const T v14 = c15 * d15;
  const T v15 = c16 * d16;
  const T v16 = c17 * d17;
  const T v17 = c18 * d18;
  const T v18 = c19 * d19;
  const T v19 = c20 * d20;
  const T v20 = c21 * d21;
  const T v21 = c22 * d22;
  const T v22 = c23 * d23;
  const T v23 = c24 * d24;
  out[0] = c0;
  out[1] = v0;
  out[2] = v1;
  out[3] = v2;
  out[4] = v3;
  out[5] = v4;
  out[6] = v5;
  out[7] = v6;
  out[8] = v7;
  out[9] = v8;
  out[10] = v9;
  out[11] = v10;
  out[12] = v11;
  out[13] = v12;
  out[14] = v13;
  out[15] = v14;
  out[16] = v15;
  out[17] = v16;
  out[18] = v17;
  out[19] = v18;
  out[20] = v19;
  out[21] = v20;
  out[22] = v21;
  out[23] = v22;
  out[24] = v23;
}

// The Condon-Shortley phase does not change this map: it scales each coefficient, and C d C = d for
// a diagonal d (cs is accepted for a uniform API).
// The single set's factors d in lane vectors (generator/families/rotation/paper_lanes.py), float:
// 63 vector operations, 18 blends, 4 stores, against 376 scalar ones in _setup. scales()
// returns false where there is no lane form (double, or no vector extension): _setup runs.
template <class T>
struct sh_rotate_paper_5_lanes {
  static constexpr bool available = false;
  static CGAPRT_KERNEL_INLINE bool scales(T, T, T, T, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <>
struct sh_rotate_paper_5_lanes<float> {
  static constexpr bool available = true;
  typedef float T;
  typedef LaneVector<T, 8>::type V;
  // d[0..25): the factor of each coefficient (d[0] = 1).
  static CGAPRT_KERNEL_INLINE bool scales(T R_w, T R_x, T R_y, T R_z, T* d) {
    const T inv_n2 = (T(1.0) / (R_w * R_w + R_x * R_x + R_y * R_y + R_z * R_z));
    const T m00 = inv_n2 * (R_w * R_w + R_x * R_x - R_y * R_y - R_z * R_z);
    const T m01 = inv_n2 * (-(T(2.0) * R_w * R_z) + T(2.0) * R_x * R_y);
    const T m02 = inv_n2 * (T(2.0) * R_w * R_y + T(2.0) * R_x * R_z);
    const T m10 = inv_n2 * (T(2.0) * R_w * R_z + T(2.0) * R_x * R_y);
    const T m11 = inv_n2 * (R_w * R_w - R_x * R_x + R_y * R_y - R_z * R_z);
    const T m12 = inv_n2 * (-(T(2.0) * R_w * R_x) + T(2.0) * R_y * R_z);
    const T m20 = inv_n2 * (-(T(2.0) * R_w * R_y) + T(2.0) * R_x * R_z);
    const T m21 = inv_n2 * (T(2.0) * R_w * R_x + T(2.0) * R_y * R_z);
    const T m22 = inv_n2 * (R_w * R_w - R_x * R_x - R_y * R_y + R_z * R_z);
    d[0] = T(1.f);
    // d[1..9): (l, m) = (1,-1) (1,0) (1,1) (2,-2) (2,-1) (2,0) (2,1) (2,2)
    const V px0 = V{0, 0, T(1.f), T(0.70710677f), 0, 0, T(0.70710677f), T(1.f)}, py0 = V{T(1.f), 0, 0, T(0.70710677f), T(0.70710677f), 0, 0, 0}, pz0 = V{0, T(1.f), 0, 0, T(0.70710677f), T(1.f), T(0.70710677f), 0};
    const V rx0 = px0 * m00 + py0 * m01 + pz0 * m02;
    const V ry0 = px0 * m10 + py0 * m11 + pz0 * m12;
    const V rz0 = px0 * m20 + py0 * m21 + pz0 * m22;
    V h0 = V{0, 0, 0, 0, 0, T(1.5f), 0, 0};
    h0 = h0 * rz0 + V{0, T(1.f), 0, 0, T(2.f), 0, T(2.f), 0};
    h0 = h0 * rz0 + V{T(1.f), 0, T(1.f), T(1.f), 0, T(-0.5f), 0, T(1.f)};
    V t0 = (T(1.f) - V{});
    t0 = __builtin_shufflevector(t0, rx0, 0, 1, 10, 3, 4, 5, 14, 7);
    t0 = __builtin_shufflevector(t0, ry0, 8, 1, 2, 3, 12, 5, 6, 7);
    const V c2_0 = rx0 * rx0 - ry0 * ry0;
    const V s2_0 = rx0 * ry0 + ry0 * rx0;
    t0 = __builtin_shufflevector(t0, c2_0, 0, 1, 2, 3, 4, 5, 6, 15);
    t0 = __builtin_shufflevector(t0, s2_0, 0, 1, 2, 11, 4, 5, 6, 7);
    h0 = h0 * t0;
    lanes_store(d + 1, h0);
    // d[9..17): (l, m) = (3,-3) (3,-2) (3,-1) (3,0) (3,1) (3,2) (3,3) (4,-4)
    const V px1 = V{T(0.8660254f), T(0.57735026f), 0, 0, T(0.5163978f), T(0.8164966f), T(1.f), T(0.9238795f)}, py1 = V{T(0.5f), T(0.57735026f), T(0.5163978f), 0, 0, 0, 0, T(0.38268343f)}, pz1 = V{0, T(0.57735026f), T(0.8563488f), T(1.f), T(0.8563488f), T(0.57735026f), 0, 0};
    const V rx1 = px1 * m00 + py1 * m01 + pz1 * m02;
    const V ry1 = px1 * m10 + py1 * m11 + pz1 * m12;
    const V rz1 = px1 * m20 + py1 * m21 + pz1 * m22;
    V h1 = V{0, 0, 0, T(2.5f), 0, 0, 0, 0};
    h1 = h1 * rz1 + V{0, 0, T(3.6309218f), 0, T(3.6309218f), 0, 0, 0};
    h1 = h1 * rz1 + V{0, T(2.598076f), 0, T(-1.5f), 0, T(2.598076f), 0, 0};
    h1 = h1 * rz1 + V{T(1.f), 0, T(-0.72618437f), 0, T(-0.72618437f), 0, T(1.f), T(1.f)};
    V t1 = (T(1.f) - V{});
    t1 = __builtin_shufflevector(t1, rx1, 0, 1, 2, 3, 12, 5, 6, 7);
    t1 = __builtin_shufflevector(t1, ry1, 0, 1, 10, 3, 4, 5, 6, 7);
    const V c2_1 = rx1 * rx1 - ry1 * ry1;
    const V s2_1 = rx1 * ry1 + ry1 * rx1;
    t1 = __builtin_shufflevector(t1, c2_1, 0, 1, 2, 3, 4, 13, 6, 7);
    t1 = __builtin_shufflevector(t1, s2_1, 0, 9, 2, 3, 4, 5, 6, 7);
    const V c3_1 = c2_1 * rx1 - s2_1 * ry1;
    const V s3_1 = c2_1 * ry1 + s2_1 * rx1;
    t1 = __builtin_shufflevector(t1, c3_1, 0, 1, 2, 3, 4, 5, 14, 7);
    t1 = __builtin_shufflevector(t1, s3_1, 8, 1, 2, 3, 4, 5, 6, 7);
    const V s4_1 = c3_1 * ry1 + s3_1 * rx1;
    t1 = __builtin_shufflevector(t1, s4_1, 0, 1, 2, 3, 4, 5, 6, 15);
    h1 = h1 * t1;
    lanes_store(d + 9, h1);
    // d[17..25): (l, m) = (4,-3) (4,-2) (4,-1) (4,0) (4,1) (4,2) (4,3) (4,4)
    const V px2 = V{T(0.75f), T(0.46291006f), 0, 0, T(0.4047877f), T(0.65465367f), T(0.8660254f), T(1.f)}, py2 = V{T(0.4330127f), T(0.46291006f), T(0.4047877f), 0, 0, 0, 0, 0}, pz2 = V{T(0.5f), T(0.75592893f), T(0.9144107f), T(1.f), T(0.9144107f), T(0.75592893f), T(0.5f), 0};
    const V rx2 = px2 * m00 + py2 * m01 + pz2 * m02;
    const V ry2 = px2 * m10 + py2 * m11 + pz2 * m12;
    const V rz2 = px2 * m20 + py2 * m21 + pz2 * m22;
    V h2 = V{0, 0, 0, T(4.375f), 0, 0, 0, 0};
    h2 = h2 * rz2 + V{0, 0, T(6.6286235f), 0, T(6.6286235f), 0, 0, 0};
    h2 = h2 * rz2 + V{0, T(5.4444447f), 0, T(-3.75f), 0, T(5.4444447f), 0, 0};
    h2 = h2 * rz2 + V{T(3.0792015f), 0, T(-2.8408384f), 0, T(-2.8408384f), 0, T(3.0792015f), 0};
    h2 = h2 * rz2 + V{0, T(-0.7777778f), 0, T(0.375f), 0, T(-0.7777778f), 0, T(1.f)};
    V t2 = (T(1.f) - V{});
    t2 = __builtin_shufflevector(t2, rx2, 0, 1, 2, 3, 12, 5, 6, 7);
    t2 = __builtin_shufflevector(t2, ry2, 0, 1, 10, 3, 4, 5, 6, 7);
    const V c2_2 = rx2 * rx2 - ry2 * ry2;
    const V s2_2 = rx2 * ry2 + ry2 * rx2;
    t2 = __builtin_shufflevector(t2, c2_2, 0, 1, 2, 3, 4, 13, 6, 7);
    t2 = __builtin_shufflevector(t2, s2_2, 0, 9, 2, 3, 4, 5, 6, 7);
    const V c3_2 = c2_2 * rx2 - s2_2 * ry2;
    const V s3_2 = c2_2 * ry2 + s2_2 * rx2;
    t2 = __builtin_shufflevector(t2, c3_2, 0, 1, 2, 3, 4, 5, 14, 7);
    t2 = __builtin_shufflevector(t2, s3_2, 8, 1, 2, 3, 4, 5, 6, 7);
    const V c4_2 = c3_2 * rx2 - s3_2 * ry2;
    t2 = __builtin_shufflevector(t2, c4_2, 0, 1, 2, 3, 4, 5, 6, 15);
    h2 = h2 * t2;
    lanes_store(d + 17, h2);
    return true;
  }
};
#endif

// The single set's RGB: the per-channel part once, the three channels in the lanes of one vector
// per coefficient (detail/common.hpp, Rgb), float, from 3 bands (at 2, three scalar passes were
// faster: docs/generator.md). rotate() returns false where there is no such form (double, fewer
// bands, or no vector extension): the per-channel loop runs.
template <class T>
struct sh_rotate_paper_5_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_LANE_VECTORS
template <>
struct sh_rotate_paper_5_rgb<float> {
  static CGAPRT_KERNEL_INLINE bool rotate(float e_d1, float e_d2, float e_d3, float e_d4, float e_d5, float e_d6, float e_d7, float e_d8, float e_d9, float e_d10, float e_d11, float e_d12, float e_d13, float e_d14, float e_d15, float e_d16, float e_d17, float e_d18, float e_d19, float e_d20, float e_d21, float e_d22, float e_d23, float e_d24, const float* in, float* out) {
    sh_rotate_paper_5_apply<Rgb>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, RgbIn<25>{in}, RgbOut<25>{out});
    return true;
  }
};
#endif

// One set, q = [4], in/out [25][channels]. Compiled once in the library (an extern instance, as
// the batched shapes), so its speed does not depend on the caller's flags or surroundings.
template <class T>
void sh_rotate_paper_5_single(const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;

  {
    T d[25];
    if (sh_rotate_paper_5_lanes<T>::scales(q[0], q[1], q[2], q[3], d)) {
      scale_each<25>(d, in, out, channels);
      return;
    }
  }
  T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
  sh_rotate_paper_5_setup<T>(q[0], q[1], q[2], q[3], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
  if (channels == 3 && sh_rotate_paper_5_rgb<T>::rotate(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, in, out)) return;
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][25][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_paper_5_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(25) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_paper_5_single<T>(q + 4 * s, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_q[4][B];
    staging::load_rows(q + 4 * r0, 4, nb, 4, stage_q);
    if (channels == 1 || channels == 3) {  // one channel or RGB: rotor and coefficient work in one loop
      T stage_in[25 * 3][B], stage_out[25 * 3][B];
      // The counts as constants in each call, so that the inlined transposes unroll.
      if (channels == 1) staging::load_rows(in + r0 * 25, 25, nb, 25, stage_in);
      else staging::load_rows(in + r0 * 75, 75, nb, 75, stage_in);
      if (channels == 1) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
          sh_rotate_paper_5_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
          sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
        }
      } else {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
          sh_rotate_paper_5_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
          sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T, 3>{stage_in + 0, j}, Staged<T, 3>{stage_out + 0, j});
          sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T, 3>{stage_in + 1, j}, Staged<T, 3>{stage_out + 1, j});
          sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T, 3>{stage_in + 2, j}, Staged<T, 3>{stage_out + 2, j});
        }
      }
      if (channels == 1) staging::store_rows(stage_out, 25, out + r0 * 25, 25, nb);
      else staging::store_rows(stage_out, 75, out + r0 * 75, 75, nb);
      continue;
    }
    T stage_rotor[24][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
      sh_rotate_paper_5_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
      stage_rotor[0][j] = e_d1;
      stage_rotor[1][j] = e_d2;
      stage_rotor[2][j] = e_d3;
      stage_rotor[3][j] = e_d4;
      stage_rotor[4][j] = e_d5;
      stage_rotor[5][j] = e_d6;
      stage_rotor[6][j] = e_d7;
      stage_rotor[7][j] = e_d8;
      stage_rotor[8][j] = e_d9;
      stage_rotor[9][j] = e_d10;
      stage_rotor[10][j] = e_d11;
      stage_rotor[11][j] = e_d12;
      stage_rotor[12][j] = e_d13;
      stage_rotor[13][j] = e_d14;
      stage_rotor[14][j] = e_d15;
      stage_rotor[15][j] = e_d16;
      stage_rotor[16][j] = e_d17;
      stage_rotor[17][j] = e_d18;
      stage_rotor[18][j] = e_d19;
      stage_rotor[19][j] = e_d20;
      stage_rotor[20][j] = e_d21;
      stage_rotor[21][j] = e_d22;
      stage_rotor[22][j] = e_d23;
      stage_rotor[23][j] = e_d24;
    }
    T stage_in[25 * kMaxStagedChannels][B], stage_out[25 * kMaxStagedChannels][B];
    const int count = 25 * channels;  // whole sets in, whole sets out; column K * channels + ch
    const std::size_t c = std::size_t(channels);
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    for (std::size_t ch = 0; ch < c; ++ch) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1 = stage_rotor[0][j], e_d2 = stage_rotor[1][j], e_d3 = stage_rotor[2][j], e_d4 = stage_rotor[3][j], e_d5 = stage_rotor[4][j], e_d6 = stage_rotor[5][j], e_d7 = stage_rotor[6][j], e_d8 = stage_rotor[7][j], e_d9 = stage_rotor[8][j], e_d10 = stage_rotor[9][j], e_d11 = stage_rotor[10][j], e_d12 = stage_rotor[11][j], e_d13 = stage_rotor[12][j], e_d14 = stage_rotor[13][j], e_d15 = stage_rotor[14][j], e_d16 = stage_rotor[15][j], e_d17 = stage_rotor[16][j], e_d18 = stage_rotor[17][j], e_d19 = stage_rotor[18][j], e_d20 = stage_rotor[19][j], e_d21 = stage_rotor[20][j], e_d22 = stage_rotor[21][j], e_d23 = stage_rotor[22][j], e_d24 = stage_rotor[23][j];
        sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][25][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_paper_5_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(25) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_paper_5_single<T>(q, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  (void)cs;
  T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
  sh_rotate_paper_5_setup<T>(q[0], q[1], q[2], q[3], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
  const std::size_t c = std::size_t(channels);
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_in[25 * kMaxStagedChannels][B], stage_out[25 * kMaxStagedChannels][B];
    const int count = 25 * channels;  // column K * channels + ch; the rotor part is loop-invariant
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j)
        sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
    } else if (channels == 3) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T, 3>{stage_in + ch, j}, Staged<T, 3>{stage_out + ch, j});
      }
    } else {
      for (std::size_t ch = 0; ch < c; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets stored structure-of-arrays (what probe grids and GPU buffers hold): element (set j,
// coefficient k, channel c) at in[(k * channels + c) * ld + j], rotor component i of set j at
// q[i * ld + j] (i = w, x, y, z); ld >= n. No transposes: loads and stores are contiguous. Pad ld
// (e.g. n + 16) when ld * sizeof(T) would be a multiple of 4096: rows 4 KB apart alias in L1 (2x slower).
template <class T>
void sh_rotate_paper_5_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;
  const std::size_t c = std::size_t(channels), cld = c * ld;
  if (channels == 1) {
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
      sh_rotate_paper_5_setup<T>(q[j], q[ld + j], q[2 * ld + j], q[3 * ld + j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
      sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Strided<const T>{in + j, ld}, Strided<T>{out + j, ld});
    }
    return;
  }
  if (channels == 3) {  // RGB: the rotor part once, then the three channels, in one loop
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
      sh_rotate_paper_5_setup<T>(q[j], q[ld + j], q[2 * ld + j], q[3 * ld + j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
      sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Strided<const T>{in + 0 * ld + j, cld}, Strided<T>{out + 0 * ld + j, cld});
      sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Strided<const T>{in + 1 * ld + j, cld}, Strided<T>{out + 1 * ld + j, cld});
      sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Strided<const T>{in + 2 * ld + j, cld}, Strided<T>{out + 2 * ld + j, cld});
    }
    return;
  }
  constexpr std::size_t B = kBlock;
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_rotor[24][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < nb; ++j) {
      const std::size_t s = r0 + j;
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24;
      sh_rotate_paper_5_setup<T>(q[s], q[ld + s], q[2 * ld + s], q[3 * ld + s], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24);
      stage_rotor[0][j] = e_d1;
      stage_rotor[1][j] = e_d2;
      stage_rotor[2][j] = e_d3;
      stage_rotor[3][j] = e_d4;
      stage_rotor[4][j] = e_d5;
      stage_rotor[5][j] = e_d6;
      stage_rotor[6][j] = e_d7;
      stage_rotor[7][j] = e_d8;
      stage_rotor[8][j] = e_d9;
      stage_rotor[9][j] = e_d10;
      stage_rotor[10][j] = e_d11;
      stage_rotor[11][j] = e_d12;
      stage_rotor[12][j] = e_d13;
      stage_rotor[13][j] = e_d14;
      stage_rotor[14][j] = e_d15;
      stage_rotor[15][j] = e_d16;
      stage_rotor[16][j] = e_d17;
      stage_rotor[17][j] = e_d18;
      stage_rotor[18][j] = e_d19;
      stage_rotor[19][j] = e_d20;
      stage_rotor[20][j] = e_d21;
      stage_rotor[21][j] = e_d22;
      stage_rotor[22][j] = e_d23;
      stage_rotor[23][j] = e_d24;
    }
    for (std::size_t ch = 0; ch < c; ++ch) {
      const T* ci = in + ch * ld + r0;
      T* co = out + ch * ld + r0;
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < nb; ++j) {
        T e_d1 = stage_rotor[0][j], e_d2 = stage_rotor[1][j], e_d3 = stage_rotor[2][j], e_d4 = stage_rotor[3][j], e_d5 = stage_rotor[4][j], e_d6 = stage_rotor[5][j], e_d7 = stage_rotor[6][j], e_d8 = stage_rotor[7][j], e_d9 = stage_rotor[8][j], e_d10 = stage_rotor[9][j], e_d11 = stage_rotor[10][j], e_d12 = stage_rotor[11][j], e_d13 = stage_rotor[12][j], e_d14 = stage_rotor[13][j], e_d15 = stage_rotor[14][j], e_d16 = stage_rotor[15][j], e_d17 = stage_rotor[16][j], e_d18 = stage_rotor[17][j], e_d19 = stage_rotor[18][j], e_d20 = stage_rotor[19][j], e_d21 = stage_rotor[20][j], e_d22 = stage_rotor[21][j], e_d23 = stage_rotor[22][j], e_d24 = stage_rotor[23][j];
        sh_rotate_paper_5_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, Strided<const T>{ci + j, cld}, Strided<T>{co + j, cld});
      }
    }
  }
}

}  // namespace detail

// The paper's method for 5 band(s): c'_i = d_i c_i, d_i = Y_i(R p_i) / Y_i(p_i).
// NOT a rotation (README: the paper, checked); shipped to reproduce the paper's Table 2 and to measure against exact.
// The shapes (layouts as documented on detail::sh_rotate_paper_5_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_5(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_5_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_5_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_5_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_5_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_5_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_5_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_5_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_PAPER_5_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_paper_5_single<T>(const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_5_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_5_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_5_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_PAPER_5_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_PAPER_5_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
