// generated from specs/sh_rotate_paper.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:2ebe41c9741038c0
// regenerate: cgaprt-gen specs/sh_rotate_paper.cga --out generated
// The paper's per-coefficient scaling 'rotation' (specs/sh_rotate_paper.cga) — not a rotation.
// 7 band(s), every shape. Convention: real orthonormal SH, index l(l+1)+m, z-up. The rotor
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

// The rotor part: 1024 operations; its 48 results are what the per-channel part needs.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_7_setup(T R_w, T R_x, T R_y, T R_z, T& d1_out, T& d2_out, T& d3_out, T& d4_out, T& d5_out, T& d6_out, T& d7_out, T& d8_out, T& d9_out, T& d10_out, T& d11_out, T& d12_out, T& d13_out, T& d14_out, T& d15_out, T& d16_out, T& d17_out, T& d18_out, T& d19_out, T& d20_out, T& d21_out, T& d22_out, T& d23_out, T& d24_out, T& d25_out, T& d26_out, T& d27_out, T& d28_out, T& d29_out, T& d30_out, T& d31_out, T& d32_out, T& d33_out, T& d34_out, T& d35_out, T& d36_out, T& d37_out, T& d38_out, T& d39_out, T& d40_out, T& d41_out, T& d42_out, T& d43_out, T& d44_out, T& d45_out, T& d46_out, T& d47_out, T& d48_out) {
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
  const T r25_x = T(0.9510565162951535) * m00 + T(0.30901699437494745) * m01;
  const T r25_y = T(0.9510565162951535) * m10 + T(0.30901699437494745) * m11;
  const T y25_c2 = r25_x * r25_x - r25_y * r25_y;
  const T y25_s2 = T(2.0) * r25_x * r25_y;
  const T y25_c3 = y25_c2 * r25_x - y25_s2 * r25_y;
  const T y25_s3 = y25_s2 * r25_x + y25_c2 * r25_y;
  const T y25_c4 = y25_c3 * r25_x - y25_s3 * r25_y;
  const T y25_s4 = y25_s3 * r25_x + y25_c3 * r25_y;
  const T y25_s5 = y25_s4 * r25_x + y25_c4 * r25_y;
  const T d25 = T(1.0) * y25_s5;
  const T r26_x = T(0.8263429750863857) * m00 + T(0.34228246745251356) * m01 + T(0.4472135954999579) * m02;
  const T r26_y = T(0.8263429750863857) * m10 + T(0.34228246745251356) * m11 + T(0.4472135954999579) * m12;
  const T r26_z = T(0.8263429750863857) * m20 + T(0.34228246745251356) * m21 + T(0.4472135954999579) * m22;
  const T y26_c2 = r26_x * r26_x - r26_y * r26_y;
  const T y26_s2 = T(2.0) * r26_x * r26_y;
  const T y26_c3 = y26_c2 * r26_x - y26_s2 * r26_y;
  const T y26_s3 = y26_s2 * r26_x + y26_c2 * r26_y;
  const T y26_s4 = y26_s3 * r26_x + y26_c3 * r26_y;
  const T y26_p5_4 = T(2.075662314881041) * r26_z;
  const T d26 = T(1.6832488549774816) * y26_p5_4 * y26_s4;
  const T r27_x = T(0.6324555320336759) * m00 + T(0.3651483716701107) * m01 + T(0.6831300510639732) * m02;
  const T r27_y = T(0.6324555320336759) * m10 + T(0.3651483716701107) * m11 + T(0.6831300510639732) * m12;
  const T r27_z = T(0.6324555320336759) * m20 + T(0.3651483716701107) * m21 + T(0.6831300510639732) * m22;
  const T y27_c2 = r27_x * r27_x - r27_y * r27_y;
  const T y27_s2 = T(2.0) * r27_x * r27_y;
  const T y27_s3 = y27_s2 * r27_x + y27_c2 * r27_y;
  const T y27_p4_3 = T(1.7701307697799304) * r27_z;
  const T y27_p5_3 = T(2.48746859276655) * y27_p4_3 * r27_z - T(0.4892382994352504);
  const T d27 = T(1.6399533029642634) * y27_p5_3 * y27_s3;
  const T r28_x = T(0.3837283894042834) * m00 + T(0.3837283894042834) * m01 + T(0.83994347805694) * m02;
  const T r28_y = T(0.3837283894042834) * m10 + T(0.3837283894042834) * m11 + T(0.83994347805694) * m12;
  const T r28_z = T(0.3837283894042834) * m20 + T(0.3837283894042834) * m21 + T(0.83994347805694) * m22;
  const T y28_s2 = T(2.0) * r28_x * r28_y;
  const T y28_p3_2 = T(1.4453057213202771) * r28_z;
  const T y28_p4_2 = T(2.29128784747792) * y28_p3_2 * r28_z - T(0.47308734787878);
  const T y28_p5_2 = -(T(0.9476070829586857) * y28_p3_2) + T(2.1712405933672376) * y28_p4_2 * r28_z;
  const T d28 = T(1.5107110141679767) * y28_p5_2 * y28_s2;
  const T r29_y = T(0.33241728928818015) * m11 + T(0.9431324115850851) * m12;
  const T r29_z = T(0.33241728928818015) * m21 + T(0.9431324115850851) * m22;
  const T y29_p2_1 = T(1.0925484305920792) * r29_z;
  const T y29_p3_1 = T(2.091650066335189) * y29_p2_1 * r29_z - T(0.4570457994644657);
  const T y29_p4_1 = -(T(0.9797958971132712) * y29_p2_1) + T(2.04939015319192) * y29_p3_1 * r29_z;
  const T y29_p5_1 = -(T(0.9910312089651149) * y29_p3_1) + T(2.03100960115899) * y29_p4_1 * r29_z;
  const T d29 = T(1.2865269045435557) * y29_p5_1 * r29_y;
  const T r30_z = m22;
  const T y30_p1_0 = T(0.4886025119029199) * r30_z;
  const T y30_p2_0 = T(1.9364916731037085) * y30_p1_0 * r30_z - T(0.31539156525252);
  const T y30_p3_0 = -(T(1.0183501544346312) * y30_p1_0) + T(1.9720265943665387) * y30_p2_0 * r30_z;
  const T y30_p4_0 = -(T(1.0062305898749053) * y30_p2_0) + T(1.984313483298443) * y30_p3_0 * r30_z;
  const T y30_p5_0 = -(T(1.002853072844814) * y30_p3_0) + T(1.98997487421324) * y30_p4_0 * r30_z;
  const T d30 = T(1.0688298875771143) * y30_p5_0;
  const T r31_x = T(0.33241728928818015) * m00 + T(0.9431324115850851) * m02;
  const T r31_z = T(0.33241728928818015) * m20 + T(0.9431324115850851) * m22;
  const T y31_p2_1 = T(1.0925484305920792) * r31_z;
  const T y31_p3_1 = T(2.091650066335189) * y31_p2_1 * r31_z - T(0.4570457994644657);
  const T y31_p4_1 = -(T(0.9797958971132712) * y31_p2_1) + T(2.04939015319192) * y31_p3_1 * r31_z;
  const T y31_p5_1 = -(T(0.9910312089651149) * y31_p3_1) + T(2.03100960115899) * y31_p4_1 * r31_z;
  const T d31 = T(1.2865269045435557) * y31_p5_1 * r31_x;
  const T r32_x = T(0.5426738925631218) * m00 + T(0.83994347805694) * m02;
  const T r32_y = T(0.5426738925631218) * m10 + T(0.83994347805694) * m12;
  const T r32_z = T(0.5426738925631218) * m20 + T(0.83994347805694) * m22;
  const T y32_c2 = r32_x * r32_x - r32_y * r32_y;
  const T y32_p3_2 = T(1.4453057213202771) * r32_z;
  const T y32_p4_2 = T(2.29128784747792) * y32_p3_2 * r32_z - T(0.47308734787878);
  const T y32_p5_2 = -(T(0.9476070829586857) * y32_p3_2) + T(2.1712405933672376) * y32_p4_2 * r32_z;
  const T d32 = T(1.5107110141679767) * y32_c2 * y32_p5_2;
  const T r33_x = T(0.7302967433402214) * m00 + T(0.6831300510639732) * m02;
  const T r33_y = T(0.7302967433402214) * m10 + T(0.6831300510639732) * m12;
  const T r33_z = T(0.7302967433402214) * m20 + T(0.6831300510639732) * m22;
  const T y33_c2 = r33_x * r33_x - r33_y * r33_y;
  const T y33_s2 = T(2.0) * r33_x * r33_y;
  const T y33_c3 = y33_c2 * r33_x - y33_s2 * r33_y;
  const T y33_p4_3 = T(1.7701307697799304) * r33_z;
  const T y33_p5_3 = T(2.48746859276655) * y33_p4_3 * r33_z - T(0.4892382994352504);
  const T d33 = T(1.6399533029642634) * y33_c3 * y33_p5_3;
  const T r34_x = T(0.8944271909999159) * m00 + T(0.4472135954999579) * m02;
  const T r34_y = T(0.8944271909999159) * m10 + T(0.4472135954999579) * m12;
  const T r34_z = T(0.8944271909999159) * m20 + T(0.4472135954999579) * m22;
  const T y34_c2 = r34_x * r34_x - r34_y * r34_y;
  const T y34_s2 = T(2.0) * r34_x * r34_y;
  const T y34_c3 = y34_c2 * r34_x - y34_s2 * r34_y;
  const T y34_s3 = y34_s2 * r34_x + y34_c2 * r34_y;
  const T y34_c4 = y34_c3 * r34_x - y34_s3 * r34_y;
  const T y34_p5_4 = T(2.075662314881041) * r34_z;
  const T d34 = T(1.6832488549774816) * y34_c4 * y34_p5_4;
  const T r35_x = T(1.0) * m00;
  const T r35_y = T(1.0) * m10;
  const T y35_c2 = r35_x * r35_x - r35_y * r35_y;
  const T y35_s2 = T(2.0) * r35_x * r35_y;
  const T y35_c3 = y35_c2 * r35_x - y35_s2 * r35_y;
  const T y35_s3 = y35_s2 * r35_x + y35_c2 * r35_y;
  const T y35_c4 = y35_c3 * r35_x - y35_s3 * r35_y;
  const T y35_s4 = y35_s3 * r35_x + y35_c3 * r35_y;
  const T y35_c5 = y35_c4 * r35_x - y35_s4 * r35_y;
  const T d35 = T(1.0) * y35_c5;
  const T r36_x = T(0.9659258262890683) * m00 + T(0.25881904510252074) * m01;
  const T r36_y = T(0.9659258262890683) * m10 + T(0.25881904510252074) * m11;
  const T y36_c2 = r36_x * r36_x - r36_y * r36_y;
  const T y36_s2 = T(2.0) * r36_x * r36_y;
  const T y36_c3 = y36_c2 * r36_x - y36_s2 * r36_y;
  const T y36_s3 = y36_s2 * r36_x + y36_c2 * r36_y;
  const T y36_c4 = y36_c3 * r36_x - y36_s3 * r36_y;
  const T y36_s4 = y36_s3 * r36_x + y36_c3 * r36_y;
  const T y36_c5 = y36_c4 * r36_x - y36_s4 * r36_y;
  const T y36_s5 = y36_s4 * r36_x + y36_c4 * r36_y;
  const T y36_s6 = y36_s5 * r36_x + y36_c5 * r36_y;
  const T d36 = T(1.0) * y36_s6;
  const T r37_x = T(0.8681918457285587) * m00 + T(0.28209263078600955) * m01 + T(0.408248290463863) * m02;
  const T r37_y = T(0.8681918457285587) * m10 + T(0.28209263078600955) * m11 + T(0.408248290463863) * m12;
  const T r37_z = T(0.8681918457285587) * m20 + T(0.28209263078600955) * m21 + T(0.408248290463863) * m22;
  const T y37_c2 = r37_x * r37_x - r37_y * r37_y;
  const T y37_s2 = T(2.0) * r37_x * r37_y;
  const T y37_c3 = y37_c2 * r37_x - y37_s2 * r37_y;
  const T y37_s3 = y37_s2 * r37_x + y37_c2 * r37_y;
  const T y37_c4 = y37_c3 * r37_x - y37_s3 * r37_y;
  const T y37_s4 = y37_s3 * r37_x + y37_c3 * r37_y;
  const T y37_s5 = y37_s4 * r37_x + y37_c4 * r37_y;
  const T y37_p6_5 = T(2.366619162231752) * r37_z;
  const T d37 = T(1.6326773343100567) * y37_p6_5 * y37_s5;
  const T r38_x = T(0.7192392405924781) * m00 + T(0.29791864804433) * m01 + T(0.6276459144608478) * m02;
  const T r38_y = T(0.7192392405924781) * m10 + T(0.29791864804433) * m11 + T(0.6276459144608478) * m12;
  const T r38_z = T(0.7192392405924781) * m20 + T(0.29791864804433) * m21 + T(0.6276459144608478) * m22;
  const T y38_c2 = r38_x * r38_x - r38_y * r38_y;
  const T y38_s2 = T(2.0) * r38_x * r38_y;
  const T y38_c3 = y38_c2 * r38_x - y38_s2 * r38_y;
  const T y38_s3 = y38_s2 * r38_x + y38_c2 * r38_y;
  const T y38_s4 = y38_s3 * r38_x + y38_c3 * r38_y;
  const T y38_p5_4 = T(2.075662314881041) * r38_z;
  const T y38_p6_4 = T(2.6739483914241875) * y38_p5_4 * r38_z - T(0.5045649007287242);
  const T d38 = T(1.6187213950482855) * y38_p6_4 * y38_s4;
  const T r39_x = T(0.5429606353335613) * m00 + T(0.31347846896920184) * m01 + T(0.7790539121080777) * m02;
  const T r39_y = T(0.5429606353335613) * m10 + T(0.31347846896920184) * m11 + T(0.7790539121080777) * m12;
  const T r39_z = T(0.5429606353335613) * m20 + T(0.31347846896920184) * m21 + T(0.7790539121080777) * m22;
  const T y39_c2 = r39_x * r39_x - r39_y * r39_y;
  const T y39_s2 = T(2.0) * r39_x * r39_y;
  const T y39_s3 = y39_s2 * r39_x + y39_c2 * r39_y;
  const T y39_p4_3 = T(1.7701307697799304) * r39_z;
  const T y39_p5_3 = T(2.48746859276655) * y39_p4_3 * r39_z - T(0.4892382994352504);
  const T y39_p6_3 = -(T(0.9251848886516145) * y39_p4_3) + T(2.3013683530231086) * y39_p5_3 * r39_z;
  const T d39 = T(1.5380369379078627) * y39_p6_3 * y39_s3;
  const T r40_x = T(0.32696325643811847) * m00 + T(0.32696325643811847) * m01 + T(0.8866735915086016) * m02;
  const T r40_y = T(0.32696325643811847) * m10 + T(0.32696325643811847) * m11 + T(0.8866735915086016) * m12;
  const T r40_z = T(0.32696325643811847) * m20 + T(0.32696325643811847) * m21 + T(0.8866735915086016) * m22;
  const T y40_s2 = T(2.0) * r40_x * r40_y;
  const T y40_p3_2 = T(1.4453057213202771) * r40_z;
  const T y40_p4_2 = T(2.29128784747792) * y40_p3_2 * r40_z - T(0.47308734787878);
  const T y40_p5_2 = -(T(0.9476070829586857) * y40_p3_2) + T(2.1712405933672376) * y40_p4_2 * r40_z;
  const T y40_p6_2 = -(T(0.9736101204623269) * y40_p4_2) + T(2.1139418156609704) * y40_p5_2 * r40_z;
  const T d40 = T(1.4014089513116004) * y40_p6_2 * y40_s2;
  const T r41_y = T(0.28185527663091825) * m11 + T(0.9594569313081794) * m12;
  const T r41_z = T(0.28185527663091825) * m21 + T(0.9594569313081794) * m22;
  const T y41_p2_1 = T(1.0925484305920792) * r41_z;
  const T y41_p3_1 = T(2.091650066335189) * y41_p2_1 * r41_z - T(0.4570457994644657);
  const T y41_p4_1 = -(T(0.9797958971132712) * y41_p2_1) + T(2.04939015319192) * y41_p3_1 * r41_z;
  const T y41_p5_1 = -(T(0.9910312089651149) * y41_p3_1) + T(2.03100960115899) * y41_p4_1 * r41_z;
  const T y41_p6_1 = -(T(0.9952267030562386) * y41_p4_1) + T(2.0213149892370277) * y41_p5_1 * r41_z;
  const T d41 = T(1.1867054783556705) * y41_p6_1 * r41_y;
  const T r42_z = m22;
  const T y42_p1_0 = T(0.4886025119029199) * r42_z;
  const T y42_p2_0 = T(1.9364916731037085) * y42_p1_0 * r42_z - T(0.31539156525252);
  const T y42_p3_0 = -(T(1.0183501544346312) * y42_p1_0) + T(1.9720265943665387) * y42_p2_0 * r42_z;
  const T y42_p4_0 = -(T(1.0062305898749053) * y42_p2_0) + T(1.984313483298443) * y42_p3_0 * r42_z;
  const T y42_p5_0 = -(T(1.002853072844814) * y42_p3_0) + T(1.98997487421324) * y42_p4_0 * r42_z;
  const T y42_p6_0 = -(T(1.0015420209622192) * y42_p4_0) + T(1.9930434571835662) * y42_p5_0 * r42_z;
  const T d42 = T(0.9831804988974527) * y42_p6_0;
  const T r43_x = T(0.28185527663091825) * m00 + T(0.9594569313081794) * m02;
  const T r43_z = T(0.28185527663091825) * m20 + T(0.9594569313081794) * m22;
  const T y43_p2_1 = T(1.0925484305920792) * r43_z;
  const T y43_p3_1 = T(2.091650066335189) * y43_p2_1 * r43_z - T(0.4570457994644657);
  const T y43_p4_1 = -(T(0.9797958971132712) * y43_p2_1) + T(2.04939015319192) * y43_p3_1 * r43_z;
  const T y43_p5_1 = -(T(0.9910312089651149) * y43_p3_1) + T(2.03100960115899) * y43_p4_1 * r43_z;
  const T y43_p6_1 = -(T(0.9952267030562386) * y43_p4_1) + T(2.0213149892370277) * y43_p5_1 * r43_z;
  const T d43 = T(1.1867054783556705) * y43_p6_1 * r43_x;
  const T r44_x = T(0.4623958716524593) * m00 + T(0.8866735915086016) * m02;
  const T r44_y = T(0.4623958716524593) * m10 + T(0.8866735915086016) * m12;
  const T r44_z = T(0.4623958716524593) * m20 + T(0.8866735915086016) * m22;
  const T y44_c2 = r44_x * r44_x - r44_y * r44_y;
  const T y44_p3_2 = T(1.4453057213202771) * r44_z;
  const T y44_p4_2 = T(2.29128784747792) * y44_p3_2 * r44_z - T(0.47308734787878);
  const T y44_p5_2 = -(T(0.9476070829586857) * y44_p3_2) + T(2.1712405933672376) * y44_p4_2 * r44_z;
  const T y44_p6_2 = -(T(0.9736101204623269) * y44_p4_2) + T(2.1139418156609704) * y44_p5_2 * r44_z;
  const T d44 = T(1.4014089513116004) * y44_c2 * y44_p6_2;
  const T r45_x = T(0.6269569379384037) * m00 + T(0.7790539121080777) * m02;
  const T r45_y = T(0.6269569379384037) * m10 + T(0.7790539121080777) * m12;
  const T r45_z = T(0.6269569379384037) * m20 + T(0.7790539121080777) * m22;
  const T y45_c2 = r45_x * r45_x - r45_y * r45_y;
  const T y45_s2 = T(2.0) * r45_x * r45_y;
  const T y45_c3 = y45_c2 * r45_x - y45_s2 * r45_y;
  const T y45_p4_3 = T(1.7701307697799304) * r45_z;
  const T y45_p5_3 = T(2.48746859276655) * y45_p4_3 * r45_z - T(0.4892382994352504);
  const T y45_p6_3 = -(T(0.9251848886516145) * y45_p4_3) + T(2.3013683530231086) * y45_p5_3 * r45_z;
  const T d45 = T(1.5380369379078627) * y45_c3 * y45_p6_3;
  const T r46_x = T(0.778498944161523) * m00 + T(0.6276459144608478) * m02;
  const T r46_y = T(0.778498944161523) * m10 + T(0.6276459144608478) * m12;
  const T r46_z = T(0.778498944161523) * m20 + T(0.6276459144608478) * m22;
  const T y46_c2 = r46_x * r46_x - r46_y * r46_y;
  const T y46_s2 = T(2.0) * r46_x * r46_y;
  const T y46_c3 = y46_c2 * r46_x - y46_s2 * r46_y;
  const T y46_s3 = y46_s2 * r46_x + y46_c2 * r46_y;
  const T y46_c4 = y46_c3 * r46_x - y46_s3 * r46_y;
  const T y46_p5_4 = T(2.075662314881041) * r46_z;
  const T y46_p6_4 = T(2.6739483914241875) * y46_p5_4 * r46_z - T(0.5045649007287242);
  const T d46 = T(1.6187213950482855) * y46_c4 * y46_p6_4;
  const T r47_x = T(0.9128709291752769) * m00 + T(0.408248290463863) * m02;
  const T r47_y = T(0.9128709291752769) * m10 + T(0.408248290463863) * m12;
  const T r47_z = T(0.9128709291752769) * m20 + T(0.408248290463863) * m22;
  const T y47_c2 = r47_x * r47_x - r47_y * r47_y;
  const T y47_s2 = T(2.0) * r47_x * r47_y;
  const T y47_c3 = y47_c2 * r47_x - y47_s2 * r47_y;
  const T y47_s3 = y47_s2 * r47_x + y47_c2 * r47_y;
  const T y47_c4 = y47_c3 * r47_x - y47_s3 * r47_y;
  const T y47_s4 = y47_s3 * r47_x + y47_c3 * r47_y;
  const T y47_c5 = y47_c4 * r47_x - y47_s4 * r47_y;
  const T y47_p6_5 = T(2.366619162231752) * r47_z;
  const T d47 = T(1.6326773343100567) * y47_c5 * y47_p6_5;
  const T r48_x = T(1.0) * m00;
  const T r48_y = T(1.0) * m10;
  const T y48_c2 = r48_x * r48_x - r48_y * r48_y;
  const T y48_s2 = T(2.0) * r48_x * r48_y;
  const T y48_c3 = y48_c2 * r48_x - y48_s2 * r48_y;
  const T y48_s3 = y48_s2 * r48_x + y48_c2 * r48_y;
  const T y48_c4 = y48_c3 * r48_x - y48_s3 * r48_y;
  const T y48_s4 = y48_s3 * r48_x + y48_c3 * r48_y;
  const T y48_c5 = y48_c4 * r48_x - y48_s4 * r48_y;
  const T y48_s5 = y48_s4 * r48_x + y48_c4 * r48_y;
  const T y48_c6 = y48_c5 * r48_x - y48_s5 * r48_y;
  const T d48 = T(1.0) * y48_c6;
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
  d25_out = d25;
  d26_out = d26;
  d27_out = d27;
  d28_out = d28;
  d29_out = d29;
  d30_out = d30;
  d31_out = d31;
  d32_out = d32;
  d33_out = d33;
  d34_out = d34;
  d35_out = d35;
  d36_out = d36;
  d37_out = d37;
  d38_out = d38;
  d39_out = d39;
  d40_out = d40;
  d41_out = d41;
  d42_out = d42;
  d43_out = d43;
  d44_out = d44;
  d45_out = d45;
  d46_out = d46;
  d47_out = d47;
  d48_out = d48;
}

// The per-channel part, written once for every shape: 48 operations. Reads in[0..49) and
// writes out[0..49) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_paper_7_apply(T d1, T d2, T d3, T d4, T d5, T d6, T d7, T d8, T d9, T d10, T d11, T d12, T d13, T d14, T d15, T d16, T d17, T d18, T d19, T d20, T d21, T d22, T d23, T d24, T d25, T d26, T d27, T d28, T d29, T d30, T d31, T d32, T d33, T d34, T d35, T d36, T d37, T d38, T d39, T d40, T d41, T d42, T d43, T d44, T d45, T d46, T d47, T d48, In in, Out out) {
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
  const T c25 = in[25];
  const T c26 = in[26];
  const T c27 = in[27];
  const T c28 = in[28];
  const T c29 = in[29];
  const T c30 = in[30];
  const T c31 = in[31];
  const T c32 = in[32];
  const T c33 = in[33];
  const T c34 = in[34];
  const T c35 = in[35];
  const T c36 = in[36];
  const T c37 = in[37];
  const T c38 = in[38];
  const T c39 = in[39];
  const T c40 = in[40];
  const T c41 = in[41];
  const T c42 = in[42];
  const T c43 = in[43];
  const T c44 = in[44];
  const T c45 = in[45];
  const T c46 = in[46];
  const T c47 = in[47];
  const T c48 = in[48];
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
  const T v24 = c25 * d25;
  const T v25 = c26 * d26;
  const T v26 = c27 * d27;
  const T v27 = c28 * d28;
  const T v28 = c29 * d29;
  const T v29 = c30 * d30;
  const T v30 = c31 * d31;
  const T v31 = c32 * d32;
  const T v32 = c33 * d33;
  const T v33 = c34 * d34;
  const T v34 = c35 * d35;
  const T v35 = c36 * d36;
  const T v36 = c37 * d37;
  const T v37 = c38 * d38;
  const T v38 = c39 * d39;
  const T v39 = c40 * d40;
  const T v40 = c41 * d41;
  const T v41 = c42 * d42;
  const T v42 = c43 * d43;
  const T v43 = c44 * d44;
  const T v44 = c45 * d45;
  const T v45 = c46 * d46;
  const T v46 = c47 * d47;
  const T v47 = c48 * d48;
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
  out[25] = v24;
  out[26] = v25;
  out[27] = v26;
  out[28] = v27;
  out[29] = v28;
  out[30] = v29;
  out[31] = v30;
  out[32] = v31;
  out[33] = v32;
  out[34] = v33;
  out[35] = v34;
  out[36] = v35;
  out[37] = v36;
  out[38] = v37;
  out[39] = v38;
  out[40] = v39;
  out[41] = v40;
  out[42] = v41;
  out[43] = v42;
  out[44] = v43;
  out[45] = v44;
  out[46] = v45;
  out[47] = v46;
  out[48] = v47;
}

// The Condon-Shortley phase does not change this map: it scales each coefficient, and C d C = d for
// a diagonal d (cs is accepted for a uniform API).
// The single set's factors d in lane vectors (generator/families/rotation/paper_lanes.py), float:
// 157 vector operations, 46 blends, 7 stores, against 1024 scalar ones in _setup. scales()
// returns false where there is no lane form (double, or no vector extension): _setup runs.
template <class T>
struct sh_rotate_paper_7_lanes {
  static constexpr bool available = false;
  static CGAPRT_KERNEL_INLINE bool scales(T, T, T, T, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <>
struct sh_rotate_paper_7_lanes<float> {
  static constexpr bool available = true;
  typedef float T;
  typedef LaneVector<T, 8>::type V;
  // d[0..49): the factor of each coefficient (d[0] = 1).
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
    const V rz20 = rz0 * rz0;
    V h0 = V{0, 0, 0, 0, 0, T(1.5f), 0, 0};
    h0 = h0 * rz20 + V{T(1.f), T(1.f), T(1.f), T(1.f), T(2.f), T(-0.5f), T(2.f), T(1.f)};
    h0 = h0 * __builtin_shufflevector((T(1.f) - V{}), rz0, 0, 9, 2, 3, 12, 5, 14, 7);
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
    const V rz21 = rz1 * rz1;
    V h1 = V{0, 0, T(3.6309218f), T(2.5f), T(3.6309218f), 0, 0, 0};
    h1 = h1 * rz21 + V{T(1.f), T(2.598076f), T(-0.72618437f), T(-1.5f), T(-0.72618437f), T(2.598076f), T(1.f), T(1.f)};
    h1 = h1 * __builtin_shufflevector((T(1.f) - V{}), rz1, 0, 9, 2, 11, 4, 13, 6, 7);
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
    const V rz22 = rz2 * rz2;
    V h2 = V{0, 0, 0, T(4.375f), 0, 0, 0, 0};
    h2 = h2 * rz22 + V{0, T(5.4444447f), T(6.6286235f), T(-3.75f), T(6.6286235f), T(5.4444447f), 0, 0};
    h2 = h2 * rz22 + V{T(3.0792015f), T(-0.7777778f), T(-2.8408384f), T(0.375f), T(-2.8408384f), T(-0.7777778f), T(3.0792015f), T(1.f)};
    h2 = h2 * __builtin_shufflevector((T(1.f) - V{}), rz2, 8, 1, 10, 3, 12, 5, 14, 7);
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
    // d[25..33): (l, m) = (5,-5) (5,-4) (5,-3) (5,-2) (5,-1) (5,0) (5,1) (5,2)
    const V px3 = V{T(0.95105654f), T(0.826343f), T(0.6324555f), T(0.38372838f), 0, 0, T(0.33241728f), T(0.5426739f)}, py3 = V{T(0.309017f), T(0.34228247f), T(0.36514837f), T(0.38372838f), T(0.33241728f), 0, 0, 0}, pz3 = V{0, T(0.4472136f), T(0.68313f), T(0.83994347f), T(0.9431324f), T(1.f), T(0.9431324f), T(0.83994347f)};
    const V rx3 = px3 * m00 + py3 * m01 + pz3 * m02;
    const V ry3 = px3 * m10 + py3 * m11 + pz3 * m12;
    const V rz3 = px3 * m20 + py3 * m21 + pz3 * m22;
    const V rz23 = rz3 * rz3;
    V h3 = V{0, 0, 0, 0, T(12.237289f), T(7.875f), T(12.237289f), 0};
    h3 = h3 * rz23 + V{0, 0, T(7.2209516f), T(10.8624735f), T(-8.158193f), T(-8.75f), T(-8.158193f), T(10.8624735f)};
    h3 = h3 * rz23 + V{T(1.f), T(3.4938562f), T(-0.802328f), T(-3.6208243f), T(0.582728f), T(1.875f), T(0.582728f), T(-3.6208243f)};
    h3 = h3 * __builtin_shufflevector((T(1.f) - V{}), rz3, 0, 9, 2, 11, 4, 13, 6, 15);
    V t3 = (T(1.f) - V{});
    t3 = __builtin_shufflevector(t3, rx3, 0, 1, 2, 3, 4, 5, 14, 7);
    t3 = __builtin_shufflevector(t3, ry3, 0, 1, 2, 3, 12, 5, 6, 7);
    const V c2_3 = rx3 * rx3 - ry3 * ry3;
    const V s2_3 = rx3 * ry3 + ry3 * rx3;
    t3 = __builtin_shufflevector(t3, c2_3, 0, 1, 2, 3, 4, 5, 6, 15);
    t3 = __builtin_shufflevector(t3, s2_3, 0, 1, 2, 11, 4, 5, 6, 7);
    const V c3_3 = c2_3 * rx3 - s2_3 * ry3;
    const V s3_3 = c2_3 * ry3 + s2_3 * rx3;
    t3 = __builtin_shufflevector(t3, s3_3, 0, 1, 10, 3, 4, 5, 6, 7);
    const V c4_3 = c3_3 * rx3 - s3_3 * ry3;
    const V s4_3 = c3_3 * ry3 + s3_3 * rx3;
    t3 = __builtin_shufflevector(t3, s4_3, 0, 9, 2, 3, 4, 5, 6, 7);
    const V s5_3 = c4_3 * ry3 + s4_3 * rx3;
    t3 = __builtin_shufflevector(t3, s5_3, 8, 1, 2, 3, 4, 5, 6, 7);
    h3 = h3 * t3;
    lanes_store(d + 25, h3);
    // d[33..41): (l, m) = (5,3) (5,4) (5,5) (6,-6) (6,-5) (6,-4) (6,-3) (6,-2)
    const V px4 = V{T(0.73029673f), T(0.8944272f), T(1.f), T(0.9659258f), T(0.86819184f), T(0.71923923f), T(0.54296064f), T(0.32696325f)}, py4 = V{0, 0, 0, T(0.25881904f), T(0.28209263f), T(0.29791865f), T(0.31347847f), T(0.32696325f)}, pz4 = V{T(0.68313f), T(0.4472136f), 0, 0, T(0.4082483f), T(0.6276459f), T(0.7790539f), T(0.88667357f)};
    const V rx4 = px4 * m00 + py4 * m01 + pz4 * m02;
    const V ry4 = px4 * m10 + py4 * m11 + pz4 * m12;
    const V rz4 = px4 * m20 + py4 * m21 + pz4 * m22;
    const V rz24 = rz4 * rz4;
    V h4 = V{0, 0, 0, 0, 0, 0, 0, T(21.301258f)};
    h4 = h4 * rz24 + V{T(7.2209516f), 0, 0, 0, 0, T(8.98425f), T(15.585325f), T(-11.618868f)};
    h4 = h4 * rz24 + V{T(-0.802328f), T(3.4938562f), T(1.f), T(1.f), T(3.8639255f), T(-0.81675f), T(-4.250543f), T(0.6454927f)};
    h4 = h4 * __builtin_shufflevector((T(1.f) - V{}), rz4, 0, 9, 2, 3, 12, 5, 14, 7);
    V t4 = (T(1.f) - V{});
    const V c2_4 = rx4 * rx4 - ry4 * ry4;
    const V s2_4 = rx4 * ry4 + ry4 * rx4;
    t4 = __builtin_shufflevector(t4, s2_4, 0, 1, 2, 3, 4, 5, 6, 15);
    const V c3_4 = c2_4 * rx4 - s2_4 * ry4;
    const V s3_4 = c2_4 * ry4 + s2_4 * rx4;
    t4 = __builtin_shufflevector(t4, c3_4, 8, 1, 2, 3, 4, 5, 6, 7);
    t4 = __builtin_shufflevector(t4, s3_4, 0, 1, 2, 3, 4, 5, 14, 7);
    const V c4_4 = c3_4 * rx4 - s3_4 * ry4;
    const V s4_4 = c3_4 * ry4 + s3_4 * rx4;
    t4 = __builtin_shufflevector(t4, c4_4, 0, 9, 2, 3, 4, 5, 6, 7);
    t4 = __builtin_shufflevector(t4, s4_4, 0, 1, 2, 3, 4, 13, 6, 7);
    const V c5_4 = c4_4 * rx4 - s4_4 * ry4;
    const V s5_4 = c4_4 * ry4 + s4_4 * rx4;
    t4 = __builtin_shufflevector(t4, c5_4, 0, 1, 10, 3, 4, 5, 6, 7);
    t4 = __builtin_shufflevector(t4, s5_4, 0, 1, 2, 3, 12, 5, 6, 7);
    const V s6_4 = c5_4 * ry4 + s5_4 * rx4;
    t4 = __builtin_shufflevector(t4, s6_4, 0, 1, 2, 11, 4, 5, 6, 7);
    h4 = h4 * t4;
    lanes_store(d + 33, h4);
    // d[41..49): (l, m) = (6,-1) (6,0) (6,1) (6,2) (6,3) (6,4) (6,5) (6,6)
    const V px5 = V{0, 0, T(0.2818553f), T(0.46239588f), T(0.62695694f), T(0.77849895f), T(0.91287094f), T(1.f)}, py5 = V{T(0.2818553f), 0, 0, 0, 0, 0, 0, 0}, pz5 = V{T(0.9594569f), T(1.f), T(0.9594569f), T(0.88667357f), T(0.7790539f), T(0.6276459f), T(0.4082483f), 0};
    const V rx5 = px5 * m00 + py5 * m01 + pz5 * m02;
    const V ry5 = px5 * m10 + py5 * m11 + pz5 * m12;
    const V rz5 = px5 * m20 + py5 * m21 + pz5 * m22;
    const V rz25 = rz5 * rz5;
    V h5 = V{0, T(14.4375f), 0, 0, 0, 0, 0, 0};
    h5 = h5 * rz25 + V{T(22.816198f), T(-19.6875f), T(22.816198f), T(21.301258f), 0, 0, 0, 0};
    h5 = h5 * rz25 + V{T(-20.741999f), T(6.5625f), T(-20.741999f), T(-11.618868f), T(15.585325f), T(8.98425f), 0, 0};
    h5 = h5 * rz25 + V{T(3.4569998f), T(-0.3125f), T(3.4569998f), T(0.6454927f), T(-4.250543f), T(-0.81675f), T(3.8639255f), T(1.f)};
    h5 = h5 * __builtin_shufflevector((T(1.f) - V{}), rz5, 8, 1, 10, 3, 12, 5, 14, 7);
    V t5 = (T(1.f) - V{});
    t5 = __builtin_shufflevector(t5, rx5, 0, 1, 10, 3, 4, 5, 6, 7);
    t5 = __builtin_shufflevector(t5, ry5, 8, 1, 2, 3, 4, 5, 6, 7);
    const V c2_5 = rx5 * rx5 - ry5 * ry5;
    const V s2_5 = rx5 * ry5 + ry5 * rx5;
    t5 = __builtin_shufflevector(t5, c2_5, 0, 1, 2, 11, 4, 5, 6, 7);
    const V c3_5 = c2_5 * rx5 - s2_5 * ry5;
    const V s3_5 = c2_5 * ry5 + s2_5 * rx5;
    t5 = __builtin_shufflevector(t5, c3_5, 0, 1, 2, 3, 12, 5, 6, 7);
    const V c4_5 = c3_5 * rx5 - s3_5 * ry5;
    const V s4_5 = c3_5 * ry5 + s3_5 * rx5;
    t5 = __builtin_shufflevector(t5, c4_5, 0, 1, 2, 3, 4, 13, 6, 7);
    const V c5_5 = c4_5 * rx5 - s4_5 * ry5;
    const V s5_5 = c4_5 * ry5 + s4_5 * rx5;
    t5 = __builtin_shufflevector(t5, c5_5, 0, 1, 2, 3, 4, 5, 14, 7);
    const V c6_5 = c5_5 * rx5 - s5_5 * ry5;
    t5 = __builtin_shufflevector(t5, c6_5, 0, 1, 2, 3, 4, 5, 6, 15);
    h5 = h5 * t5;
    lanes_store(d + 41, h5);
    return true;
  }
};
#endif

// The single set's RGB: the per-channel part once, the three channels in the lanes of one vector
// per coefficient (detail/common.hpp, Rgb), float, from 3 bands (at 2, three scalar passes were
// faster: docs/generator.md). rotate() returns false where there is no such form (double, fewer
// bands, or no vector extension): the per-channel loop runs.
template <class T>
struct sh_rotate_paper_7_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_LANE_VECTORS
template <>
struct sh_rotate_paper_7_rgb<float> {
  static CGAPRT_KERNEL_INLINE bool rotate(float e_d1, float e_d2, float e_d3, float e_d4, float e_d5, float e_d6, float e_d7, float e_d8, float e_d9, float e_d10, float e_d11, float e_d12, float e_d13, float e_d14, float e_d15, float e_d16, float e_d17, float e_d18, float e_d19, float e_d20, float e_d21, float e_d22, float e_d23, float e_d24, float e_d25, float e_d26, float e_d27, float e_d28, float e_d29, float e_d30, float e_d31, float e_d32, float e_d33, float e_d34, float e_d35, float e_d36, float e_d37, float e_d38, float e_d39, float e_d40, float e_d41, float e_d42, float e_d43, float e_d44, float e_d45, float e_d46, float e_d47, float e_d48, const float* in, float* out) {
    sh_rotate_paper_7_apply<Rgb>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, RgbIn<49>{in}, RgbOut<49>{out});
    return true;
  }
};
#endif

// One set, q = [4], in/out [49][channels]. Compiled once in the library (an extern instance, as
// the batched shapes), so its speed does not depend on the caller's flags or surroundings.
template <class T>
void sh_rotate_paper_7_single(const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;

  {
    T d[49];
    if (sh_rotate_paper_7_lanes<T>::scales(q[0], q[1], q[2], q[3], d)) {
      scale_each<49>(d, in, out, channels);
      return;
    }
  }
  T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
  sh_rotate_paper_7_setup<T>(q[0], q[1], q[2], q[3], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
  if (channels == 3 && sh_rotate_paper_7_rgb<T>::rotate(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, in, out)) return;
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][49][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_paper_7_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(49) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_paper_7_single<T>(q + 4 * s, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_q[4][B];
    staging::load_rows(q + 4 * r0, 4, nb, 4, stage_q);
    if (channels == 1 || channels == 3) {  // one channel or RGB: rotor and coefficient work in one loop
      T stage_in[49 * 3][B], stage_out[49 * 3][B];
      // The counts as constants in each call, so that the inlined transposes unroll.
      if (channels == 1) staging::load_rows(in + r0 * 49, 49, nb, 49, stage_in);
      else staging::load_rows(in + r0 * 147, 147, nb, 147, stage_in);
      if (channels == 1) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
          sh_rotate_paper_7_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
          sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
        }
      } else {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
          sh_rotate_paper_7_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
          sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T, 3>{stage_in + 0, j}, Staged<T, 3>{stage_out + 0, j});
          sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T, 3>{stage_in + 1, j}, Staged<T, 3>{stage_out + 1, j});
          sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T, 3>{stage_in + 2, j}, Staged<T, 3>{stage_out + 2, j});
        }
      }
      if (channels == 1) staging::store_rows(stage_out, 49, out + r0 * 49, 49, nb);
      else staging::store_rows(stage_out, 147, out + r0 * 147, 147, nb);
      continue;
    }
    T stage_rotor[48][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
      sh_rotate_paper_7_setup<T>(stage_q[0][j], stage_q[1][j], stage_q[2][j], stage_q[3][j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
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
      stage_rotor[24][j] = e_d25;
      stage_rotor[25][j] = e_d26;
      stage_rotor[26][j] = e_d27;
      stage_rotor[27][j] = e_d28;
      stage_rotor[28][j] = e_d29;
      stage_rotor[29][j] = e_d30;
      stage_rotor[30][j] = e_d31;
      stage_rotor[31][j] = e_d32;
      stage_rotor[32][j] = e_d33;
      stage_rotor[33][j] = e_d34;
      stage_rotor[34][j] = e_d35;
      stage_rotor[35][j] = e_d36;
      stage_rotor[36][j] = e_d37;
      stage_rotor[37][j] = e_d38;
      stage_rotor[38][j] = e_d39;
      stage_rotor[39][j] = e_d40;
      stage_rotor[40][j] = e_d41;
      stage_rotor[41][j] = e_d42;
      stage_rotor[42][j] = e_d43;
      stage_rotor[43][j] = e_d44;
      stage_rotor[44][j] = e_d45;
      stage_rotor[45][j] = e_d46;
      stage_rotor[46][j] = e_d47;
      stage_rotor[47][j] = e_d48;
    }
    T stage_in[49 * kMaxStagedChannels][B], stage_out[49 * kMaxStagedChannels][B];
    const int count = 49 * channels;  // whole sets in, whole sets out; column K * channels + ch
    const std::size_t c = std::size_t(channels);
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    for (std::size_t ch = 0; ch < c; ++ch) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1 = stage_rotor[0][j], e_d2 = stage_rotor[1][j], e_d3 = stage_rotor[2][j], e_d4 = stage_rotor[3][j], e_d5 = stage_rotor[4][j], e_d6 = stage_rotor[5][j], e_d7 = stage_rotor[6][j], e_d8 = stage_rotor[7][j], e_d9 = stage_rotor[8][j], e_d10 = stage_rotor[9][j], e_d11 = stage_rotor[10][j], e_d12 = stage_rotor[11][j], e_d13 = stage_rotor[12][j], e_d14 = stage_rotor[13][j], e_d15 = stage_rotor[14][j], e_d16 = stage_rotor[15][j], e_d17 = stage_rotor[16][j], e_d18 = stage_rotor[17][j], e_d19 = stage_rotor[18][j], e_d20 = stage_rotor[19][j], e_d21 = stage_rotor[20][j], e_d22 = stage_rotor[21][j], e_d23 = stage_rotor[22][j], e_d24 = stage_rotor[23][j], e_d25 = stage_rotor[24][j], e_d26 = stage_rotor[25][j], e_d27 = stage_rotor[26][j], e_d28 = stage_rotor[27][j], e_d29 = stage_rotor[28][j], e_d30 = stage_rotor[29][j], e_d31 = stage_rotor[30][j], e_d32 = stage_rotor[31][j], e_d33 = stage_rotor[32][j], e_d34 = stage_rotor[33][j], e_d35 = stage_rotor[34][j], e_d36 = stage_rotor[35][j], e_d37 = stage_rotor[36][j], e_d38 = stage_rotor[37][j], e_d39 = stage_rotor[38][j], e_d40 = stage_rotor[39][j], e_d41 = stage_rotor[40][j], e_d42 = stage_rotor[41][j], e_d43 = stage_rotor[42][j], e_d44 = stage_rotor[43][j], e_d45 = stage_rotor[44][j], e_d46 = stage_rotor[45][j], e_d47 = stage_rotor[46][j], e_d48 = stage_rotor[47][j];
        sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][49][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_paper_7_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(49) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_paper_7_single<T>(q, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  (void)cs;
  T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
  sh_rotate_paper_7_setup<T>(q[0], q[1], q[2], q[3], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
  const std::size_t c = std::size_t(channels);
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_in[49 * kMaxStagedChannels][B], stage_out[49 * kMaxStagedChannels][B];
    const int count = 49 * channels;  // column K * channels + ch; the rotor part is loop-invariant
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j)
        sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
    } else if (channels == 3) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T, 3>{stage_in + ch, j}, Staged<T, 3>{stage_out + ch, j});
      }
    } else {
      for (std::size_t ch = 0; ch < c; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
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
void sh_rotate_paper_7_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  (void)cs;
  const std::size_t c = std::size_t(channels), cld = c * ld;
  if (channels == 1) {
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
      sh_rotate_paper_7_setup<T>(q[j], q[ld + j], q[2 * ld + j], q[3 * ld + j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
      sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Strided<const T>{in + j, ld}, Strided<T>{out + j, ld});
    }
    return;
  }
  if (channels == 3) {  // RGB: the rotor part once, then the three channels, in one loop
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < n; ++j) {
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
      sh_rotate_paper_7_setup<T>(q[j], q[ld + j], q[2 * ld + j], q[3 * ld + j], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
      sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Strided<const T>{in + 0 * ld + j, cld}, Strided<T>{out + 0 * ld + j, cld});
      sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Strided<const T>{in + 1 * ld + j, cld}, Strided<T>{out + 1 * ld + j, cld});
      sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Strided<const T>{in + 2 * ld + j, cld}, Strided<T>{out + 2 * ld + j, cld});
    }
    return;
  }
  constexpr std::size_t B = kBlock;
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_rotor[48][B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < nb; ++j) {
      const std::size_t s = r0 + j;
      T e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48;
      sh_rotate_paper_7_setup<T>(q[s], q[ld + s], q[2 * ld + s], q[3 * ld + s], e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48);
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
      stage_rotor[24][j] = e_d25;
      stage_rotor[25][j] = e_d26;
      stage_rotor[26][j] = e_d27;
      stage_rotor[27][j] = e_d28;
      stage_rotor[28][j] = e_d29;
      stage_rotor[29][j] = e_d30;
      stage_rotor[30][j] = e_d31;
      stage_rotor[31][j] = e_d32;
      stage_rotor[32][j] = e_d33;
      stage_rotor[33][j] = e_d34;
      stage_rotor[34][j] = e_d35;
      stage_rotor[35][j] = e_d36;
      stage_rotor[36][j] = e_d37;
      stage_rotor[37][j] = e_d38;
      stage_rotor[38][j] = e_d39;
      stage_rotor[39][j] = e_d40;
      stage_rotor[40][j] = e_d41;
      stage_rotor[41][j] = e_d42;
      stage_rotor[42][j] = e_d43;
      stage_rotor[43][j] = e_d44;
      stage_rotor[44][j] = e_d45;
      stage_rotor[45][j] = e_d46;
      stage_rotor[46][j] = e_d47;
      stage_rotor[47][j] = e_d48;
    }
    for (std::size_t ch = 0; ch < c; ++ch) {
      const T* ci = in + ch * ld + r0;
      T* co = out + ch * ld + r0;
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < nb; ++j) {
        T e_d1 = stage_rotor[0][j], e_d2 = stage_rotor[1][j], e_d3 = stage_rotor[2][j], e_d4 = stage_rotor[3][j], e_d5 = stage_rotor[4][j], e_d6 = stage_rotor[5][j], e_d7 = stage_rotor[6][j], e_d8 = stage_rotor[7][j], e_d9 = stage_rotor[8][j], e_d10 = stage_rotor[9][j], e_d11 = stage_rotor[10][j], e_d12 = stage_rotor[11][j], e_d13 = stage_rotor[12][j], e_d14 = stage_rotor[13][j], e_d15 = stage_rotor[14][j], e_d16 = stage_rotor[15][j], e_d17 = stage_rotor[16][j], e_d18 = stage_rotor[17][j], e_d19 = stage_rotor[18][j], e_d20 = stage_rotor[19][j], e_d21 = stage_rotor[20][j], e_d22 = stage_rotor[21][j], e_d23 = stage_rotor[22][j], e_d24 = stage_rotor[23][j], e_d25 = stage_rotor[24][j], e_d26 = stage_rotor[25][j], e_d27 = stage_rotor[26][j], e_d28 = stage_rotor[27][j], e_d29 = stage_rotor[28][j], e_d30 = stage_rotor[29][j], e_d31 = stage_rotor[30][j], e_d32 = stage_rotor[31][j], e_d33 = stage_rotor[32][j], e_d34 = stage_rotor[33][j], e_d35 = stage_rotor[34][j], e_d36 = stage_rotor[35][j], e_d37 = stage_rotor[36][j], e_d38 = stage_rotor[37][j], e_d39 = stage_rotor[38][j], e_d40 = stage_rotor[39][j], e_d41 = stage_rotor[40][j], e_d42 = stage_rotor[41][j], e_d43 = stage_rotor[42][j], e_d44 = stage_rotor[43][j], e_d45 = stage_rotor[44][j], e_d46 = stage_rotor[45][j], e_d47 = stage_rotor[46][j], e_d48 = stage_rotor[47][j];
        sh_rotate_paper_7_apply<T>(e_d1, e_d2, e_d3, e_d4, e_d5, e_d6, e_d7, e_d8, e_d9, e_d10, e_d11, e_d12, e_d13, e_d14, e_d15, e_d16, e_d17, e_d18, e_d19, e_d20, e_d21, e_d22, e_d23, e_d24, e_d25, e_d26, e_d27, e_d28, e_d29, e_d30, e_d31, e_d32, e_d33, e_d34, e_d35, e_d36, e_d37, e_d38, e_d39, e_d40, e_d41, e_d42, e_d43, e_d44, e_d45, e_d46, e_d47, e_d48, Strided<const T>{ci + j, cld}, Strided<T>{co + j, cld});
      }
    }
  }
}

}  // namespace detail

// The paper's method for 7 band(s): c'_i = d_i c_i, d_i = Y_i(R p_i) / Y_i(p_i).
// NOT a rotation (README: the paper, checked); shipped to reproduce the paper's Table 2 and to measure against exact.
// The shapes (layouts as documented on detail::sh_rotate_paper_7_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_7(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_7_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_7_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_7_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_7_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_7_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_paper_7_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_paper_7_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_PAPER_7_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_paper_7_single<T>(const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_7_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_7_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_paper_7_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_PAPER_7_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_PAPER_7_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
