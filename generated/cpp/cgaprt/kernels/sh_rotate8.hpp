// generated from specs/sh_rotate.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:bc19a37e0bd069de
// regenerate: cgaprt-gen specs/sh_rotate.cga --out generated
// Exact SH rotation from a rotor (specs/sh_rotate.cga, generator/families/rotation/exact.py).
// 8 band(s), every shape. Convention: real orthonormal SH, index l(l+1)+m, z-up. The rotor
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

// The rotor part: 181 operations; its 51 results are what the per-channel part needs.
template <class T, class Root = StdRoot>
CGAPRT_KERNEL_INLINE void sh_rotate_8_setup(T R_w, T R_x, T R_y, T R_z, T& d1_01_out, T& d1_02_out, T& d1_10_out, T& d1_11_out, T& d1_12_out, T& d1_20_out, T& d1_21_out, T& d1_22_out, T& cb_out, T& sb_out, T& sa_out, T& cg_out, T& sg_out, T& bc2_out, T& bs2_out, T& bc3_out, T& bs3_out, T& bc4_out, T& bs4_out, T& bc5_out, T& bs5_out, T& bc6_out, T& bs6_out, T& bc7_out, T& bs7_out, T& gc2_out, T& gs2_out, T& gc3_out, T& gs3_out, T& gc4_out, T& gs4_out, T& gc5_out, T& gs5_out, T& gc6_out, T& gs6_out, T& gc7_out, T& gs7_out, T& d1_00_out, T& ca_out, T& ac2_out, T& as2_out, T& ac3_out, T& as3_out, T& ac4_out, T& as4_out, T& ac5_out, T& as5_out, T& ac6_out, T& as6_out, T& ac7_out, T& as7_out, Root root = Root()) {
  const T k0 = R_w * R_w;
  const T k1 = R_z * R_z;
  const T k2 = k0 + k1;
  const T k3 = R_x * R_x;
  const T k4 = R_y * R_y;
  const T k5 = k3 + k4;
  const T k6 = -k3;
  const T k7 = k0 - k1;
  const T k9 = T(2.0) * R_w;
  const T k10 = R_x * k9;
  const T k11 = R_z * k9;
  const T k12 = T(2.0) * R_y;
  const T k13 = -k4;
  const T k14 = R_y * k9;
  const T k15 = k11 - T(2.0) * R_x * R_y;
  const T n2 = k2 + k5;
  const T a2 = k2;
  const T b2 = k5;
  const T ab2 = a2 * b2;
  const T sqrt_ab = root(std::max(ab2, T(1e-30) * (n2 * n2)));
  const T inv_n2_ab = T(1.0) / (n2 * sqrt_ab);
  const T inv_n2 = inv_n2_ab * sqrt_ab;
  const T inv_ab = inv_n2_ab * n2;
  const T d1_01 = inv_n2 * (-k10 + T(2.0) * R_y * R_z);
  const T d1_02 = inv_n2 * (k11 + R_x * k12);
  const T d1_10 = inv_n2 * (k10 + R_z * k12);
  const T d1_11 = inv_n2 * (k13 + k2 + k6);
  const T d1_12 = inv_n2 * (-k14 + T(2.0) * R_x * R_z);
  const T d1_20 = -inv_n2 * k15;
  const T d1_21 = inv_n2 * (k14 + T(2.0) * R_x * R_z);
  const T d1_22 = inv_n2 * (k13 + k3 + k7);
  const T locked = detail::pick(ab2 <= T(1e-30) * (n2 * n2), T(1.0), T(0.0));
  const T cb = inv_n2 * (a2 - b2);
  const T sb = T(2.0) * ab2 * inv_ab * inv_n2;
  const T fa_im = inv_n2 * k15;
  const T sa = detail::pick(locked > T(0.5), fa_im, inv_ab * (-(R_w * R_x) + R_y * R_z));
  const T cg = detail::pick(locked > T(0.5), T(1.0), inv_ab * (R_w * R_y - R_x * R_z));
  const T sg = detail::pick(locked > T(0.5), T(0.0), inv_ab * (R_w * R_x + R_y * R_z));
  const T bc2 = cb * cb - sb * sb;
  const T bs2 = T(2.0) * cb * sb;
  const T bc3 = bc2 * cb - bs2 * sb;
  const T bs3 = bc2 * sb + bs2 * cb;
  const T bc4 = bc2 * bc2 - bs2 * bs2;
  const T bs4 = T(2.0) * bc2 * bs2;
  const T bc5 = bc2 * bc3 - bs2 * bs3;
  const T bs5 = bc2 * bs3 + bc3 * bs2;
  const T bc6 = bc3 * bc3 - bs3 * bs3;
  const T bs6 = T(2.0) * bc3 * bs3;
  const T bc7 = bc3 * bc4 - bs3 * bs4;
  const T bs7 = bc3 * bs4 + bc4 * bs3;
  const T gc2 = cg * cg - sg * sg;
  const T gs2 = T(2.0) * cg * sg;
  const T gc3 = cg * gc2 - gs2 * sg;
  const T gs3 = cg * gs2 + gc2 * sg;
  const T gc4 = gc2 * gc2 - gs2 * gs2;
  const T gs4 = T(2.0) * gc2 * gs2;
  const T gc5 = gc2 * gc3 - gs2 * gs3;
  const T gs5 = gc2 * gs3 + gc3 * gs2;
  const T gc6 = gc3 * gc3 - gs3 * gs3;
  const T gs6 = T(2.0) * gc3 * gs3;
  const T gc7 = gc3 * gc4 - gs3 * gs4;
  const T gs7 = gc3 * gs4 + gc4 * gs3;
  const T k8 = inv_n2 * (k4 + k6 + k7);
  const T d1_00 = k8;
  const T fa_re = k8;
  const T ca = detail::pick(locked > T(0.5), fa_re, inv_ab * (R_w * R_y + R_x * R_z));
  const T ac2 = ca * ca - sa * sa;
  const T as2 = T(2.0) * ca * sa;
  const T ac3 = ac2 * ca - as2 * sa;
  const T as3 = ac2 * sa + as2 * ca;
  const T ac4 = ac2 * ac2 - as2 * as2;
  const T as4 = T(2.0) * ac2 * as2;
  const T ac5 = ac2 * ac3 - as2 * as3;
  const T as5 = ac2 * as3 + ac3 * as2;
  const T ac6 = ac3 * ac3 - as3 * as3;
  const T as6 = T(2.0) * ac3 * as3;
  const T ac7 = ac3 * ac4 - as3 * as4;
  const T as7 = ac3 * as4 + ac4 * as3;
  d1_01_out = d1_01;
  d1_02_out = d1_02;
  d1_10_out = d1_10;
  d1_11_out = d1_11;
  d1_12_out = d1_12;
  d1_20_out = d1_20;
  d1_21_out = d1_21;
  d1_22_out = d1_22;
  cb_out = cb;
  sb_out = sb;
  sa_out = sa;
  cg_out = cg;
  sg_out = sg;
  bc2_out = bc2;
  bs2_out = bs2;
  bc3_out = bc3;
  bs3_out = bs3;
  bc4_out = bc4;
  bs4_out = bs4;
  bc5_out = bc5;
  bs5_out = bs5;
  bc6_out = bc6;
  bs6_out = bs6;
  bc7_out = bc7;
  bs7_out = bs7;
  gc2_out = gc2;
  gs2_out = gs2;
  gc3_out = gc3;
  gs3_out = gs3;
  gc4_out = gc4;
  gs4_out = gs4;
  gc5_out = gc5;
  gs5_out = gs5;
  gc6_out = gc6;
  gs6_out = gs6;
  gc7_out = gc7;
  gs7_out = gs7;
  d1_00_out = d1_00;
  ca_out = ca;
  ac2_out = ac2;
  as2_out = as2;
  ac3_out = ac3;
  as3_out = as3;
  ac4_out = ac4;
  as4_out = as4;
  ac5_out = ac5;
  as5_out = as5;
  ac6_out = ac6;
  as6_out = as6;
  ac7_out = ac7;
  as7_out = as7;
}

// The rotor part where it runs once (single set, one rotor for many sets): 183 operations with
// a shorter dependent chain (the square root and two divisions side by side); same results.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_8_setup_once(T R_w, T R_x, T R_y, T R_z, T& d1_01_out, T& d1_02_out, T& d1_10_out, T& d1_11_out, T& d1_12_out, T& d1_20_out, T& d1_21_out, T& d1_22_out, T& cb_out, T& sb_out, T& sa_out, T& cg_out, T& sg_out, T& bc2_out, T& bs2_out, T& bc3_out, T& bs3_out, T& bc4_out, T& bs4_out, T& bc5_out, T& bs5_out, T& bc6_out, T& bs6_out, T& bc7_out, T& bs7_out, T& gc2_out, T& gs2_out, T& gc3_out, T& gs3_out, T& gc4_out, T& gs4_out, T& gc5_out, T& gs5_out, T& gc6_out, T& gs6_out, T& gc7_out, T& gs7_out, T& d1_00_out, T& ca_out, T& ac2_out, T& as2_out, T& ac3_out, T& as3_out, T& ac4_out, T& as4_out, T& ac5_out, T& as5_out, T& ac6_out, T& as6_out, T& ac7_out, T& as7_out) {
  const T k0 = R_w * R_w;
  const T k1 = R_z * R_z;
  const T k2 = k0 + k1;
  const T k3 = R_x * R_x;
  const T k4 = R_y * R_y;
  const T k5 = k3 + k4;
  const T k6 = -k3;
  const T k7 = k0 - k1;
  const T k9 = T(2.0) * R_w;
  const T k10 = R_x * k9;
  const T k11 = R_z * k9;
  const T k12 = T(2.0) * R_y;
  const T k13 = -k4;
  const T k14 = R_y * k9;
  const T k15 = k11 - T(2.0) * R_x * R_y;
  const T n2 = k2 + k5;
  const T a2 = k2;
  const T b2 = k5;
  const T ab2 = a2 * b2;
  const T sqrt_ab = std::sqrt(std::max(ab2, T(1e-30) * (n2 * n2)));
  const T inv_n2 = (T(1.0) / n2);
  const T d1_01 = inv_n2 * (-k10 + T(2.0) * R_y * R_z);
  const T d1_02 = inv_n2 * (k11 + R_x * k12);
  const T d1_10 = inv_n2 * (k10 + R_z * k12);
  const T d1_11 = inv_n2 * (k13 + k2 + k6);
  const T d1_12 = inv_n2 * (-k14 + T(2.0) * R_x * R_z);
  const T d1_20 = -inv_n2 * k15;
  const T d1_21 = inv_n2 * (k14 + T(2.0) * R_x * R_z);
  const T d1_22 = inv_n2 * (k13 + k3 + k7);
  const T locked = detail::pick(ab2 <= T(1e-30) * (n2 * n2), T(1.0), T(0.0));
  const T cb = inv_n2 * (a2 - b2);
  const T fa_im = inv_n2 * k15;
  const T inv_pm = (T(1.0) / std::max(ab2, T(1e-30) * (n2 * n2)));
  const T inv_ab = inv_pm * sqrt_ab;
  const T sb = T(2.0) * ab2 * inv_ab * inv_n2;
  const T sa = detail::pick(locked > T(0.5), fa_im, inv_ab * (-(R_w * R_x) + R_y * R_z));
  const T cg = detail::pick(locked > T(0.5), T(1.0), inv_ab * (R_w * R_y - R_x * R_z));
  const T sg = detail::pick(locked > T(0.5), T(0.0), inv_ab * (R_w * R_x + R_y * R_z));
  const T bc2 = cb * cb - sb * sb;
  const T bs2 = T(2.0) * cb * sb;
  const T bc3 = bc2 * cb - bs2 * sb;
  const T bs3 = bc2 * sb + bs2 * cb;
  const T bc4 = bc2 * bc2 - bs2 * bs2;
  const T bs4 = T(2.0) * bc2 * bs2;
  const T bc5 = bc2 * bc3 - bs2 * bs3;
  const T bs5 = bc2 * bs3 + bc3 * bs2;
  const T bc6 = bc3 * bc3 - bs3 * bs3;
  const T bs6 = T(2.0) * bc3 * bs3;
  const T bc7 = bc3 * bc4 - bs3 * bs4;
  const T bs7 = bc3 * bs4 + bc4 * bs3;
  const T gc2 = cg * cg - sg * sg;
  const T gs2 = T(2.0) * cg * sg;
  const T gc3 = cg * gc2 - gs2 * sg;
  const T gs3 = cg * gs2 + gc2 * sg;
  const T gc4 = gc2 * gc2 - gs2 * gs2;
  const T gs4 = T(2.0) * gc2 * gs2;
  const T gc5 = gc2 * gc3 - gs2 * gs3;
  const T gs5 = gc2 * gs3 + gc3 * gs2;
  const T gc6 = gc3 * gc3 - gs3 * gs3;
  const T gs6 = T(2.0) * gc3 * gs3;
  const T gc7 = gc3 * gc4 - gs3 * gs4;
  const T gs7 = gc3 * gs4 + gc4 * gs3;
  const T k8 = inv_n2 * (k4 + k6 + k7);
  const T d1_00 = k8;
  const T fa_re = k8;
  const T ca = detail::pick(locked > T(0.5), fa_re, inv_ab * (R_w * R_y + R_x * R_z));
  const T ac2 = ca * ca - sa * sa;
  const T as2 = T(2.0) * ca * sa;
  const T ac3 = ac2 * ca - as2 * sa;
  const T as3 = ac2 * sa + as2 * ca;
  const T ac4 = ac2 * ac2 - as2 * as2;
  const T as4 = T(2.0) * ac2 * as2;
  const T ac5 = ac2 * ac3 - as2 * as3;
  const T as5 = ac2 * as3 + ac3 * as2;
  const T ac6 = ac3 * ac3 - as3 * as3;
  const T as6 = T(2.0) * ac3 * as3;
  const T ac7 = ac3 * ac4 - as3 * as4;
  const T as7 = ac3 * as4 + ac4 * as3;
  d1_01_out = d1_01;
  d1_02_out = d1_02;
  d1_10_out = d1_10;
  d1_11_out = d1_11;
  d1_12_out = d1_12;
  d1_20_out = d1_20;
  d1_21_out = d1_21;
  d1_22_out = d1_22;
  cb_out = cb;
  sb_out = sb;
  sa_out = sa;
  cg_out = cg;
  sg_out = sg;
  bc2_out = bc2;
  bs2_out = bs2;
  bc3_out = bc3;
  bs3_out = bs3;
  bc4_out = bc4;
  bs4_out = bs4;
  bc5_out = bc5;
  bs5_out = bs5;
  bc6_out = bc6;
  bs6_out = bs6;
  bc7_out = bc7;
  bs7_out = bs7;
  gc2_out = gc2;
  gs2_out = gs2;
  gc3_out = gc3;
  gs3_out = gs3;
  gc4_out = gc4;
  gs4_out = gs4;
  gc5_out = gc5;
  gs5_out = gs5;
  gc6_out = gc6;
  gs6_out = gs6;
  gc7_out = gc7;
  gs7_out = gs7;
  d1_00_out = d1_00;
  ca_out = ca;
  ac2_out = ac2;
  as2_out = as2;
  ac3_out = ac3;
  as3_out = as3;
  ac4_out = ac4;
  as4_out = as4;
  ac5_out = ac5;
  as5_out = as5;
  ac6_out = ac6;
  as6_out = as6;
  ac7_out = ac7;
  as7_out = as7;
}

// The per-channel part, written once for every shape: 1061 operations. Reads in[0..64) and
// writes out[0..64) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_8_apply(T d1_01, T d1_02, T d1_10, T d1_11, T d1_12, T d1_20, T d1_21, T d1_22, T cb, T sb, T sa, T cg, T sg, T bc2, T bs2, T bc3, T bs3, T bc4, T bs4, T bc5, T bs5, T bc6, T bs6, T bc7, T bs7, T gc2, T gs2, T gc3, T gs3, T gc4, T gs4, T gc5, T gs5, T gc6, T gs6, T gc7, T gs7, T d1_00, T ca, T ac2, T as2, T ac3, T as3, T ac4, T as4, T ac5, T as5, T ac6, T as6, T ac7, T as7, In in, Out out) {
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
  const T c49 = in[49];
  const T c50 = in[50];
  const T c51 = in[51];
  const T c52 = in[52];
  const T c53 = in[53];
  const T c54 = in[54];
  const T c55 = in[55];
  const T c56 = in[56];
  const T c57 = in[57];
  const T c58 = in[58];
  const T c59 = in[59];
  const T c60 = in[60];
  const T c61 = in[61];
  const T c62 = in[62];
  const T c63 = in[63];
  const T v0 = c1 * d1_00 + c2 * d1_01 + c3 * d1_02;
  const T v1 = c1 * d1_10 + c2 * d1_11 + c3 * d1_12;
  const T v2 = c1 * d1_20 + c2 * d1_21 + c3 * d1_22;
  const T v3 = -(c5 * sg) + c7 * cg;
  const T v4 = c5 * cg + c7 * sg;
  const T v5 = -(c4 * gs2) + c8 * gc2;
  const T v6 = c4 * gc2 + c8 * gs2;
  const T v7 = -(T(0.5) * c6) - T(0.8660254037844386) * v5;
  const T v8 = -(T(0.8660254037844386) * c6) + T(0.5) * v5;
  const T v9 = cb * v6 + sb * v4;
  const T v10 = -(cb * v4) + sb * v6;
  const T v11 = bc2 * v8 + bs2 * v3;
  const T v12 = -(bc2 * v3) + bs2 * v8;
  const T v13 = -(T(0.8660254037844386) * v11) - T(0.5) * v7;
  const T v14 = T(0.5) * v11 - T(0.8660254037844386) * v7;
  const T v15 = -(ca * v12) + sa * v10;
  const T v16 = -(ca * v10) - sa * v12;
  const T v17 = ac2 * v14 - as2 * v9;
  const T v18 = ac2 * v9 + as2 * v14;
  const T v19 = -(c11 * sg) + c13 * cg;
  const T v20 = c11 * cg + c13 * sg;
  const T v21 = -(c10 * gs2) + c14 * gc2;
  const T v22 = c10 * gc2 + c14 * gs2;
  const T v23 = c15 * gc3 - c9 * gs3;
  const T v24 = c15 * gs3 + c9 * gc3;
  const T v25 = T(0.7905694150420949) * c12 - T(0.6123724356957945) * v21;
  const T v26 = T(0.6123724356957945) * c12 + T(0.7905694150420949) * v21;
  const T v27 = -(T(0.6123724356957945) * v20) - T(0.7905694150420949) * v24;
  const T v28 = -(T(0.25) * v19) - T(0.9682458365518543) * v23;
  const T v29 = -(T(0.7905694150420949) * v20) + T(0.6123724356957945) * v24;
  const T v30 = -(T(0.9682458365518543) * v19) + T(0.25) * v23;
  const T v31 = cb * v28 - sb * v26;
  const T v32 = cb * v26 + sb * v28;
  const T v33 = bc2 * v29 + bs2 * v22;
  const T v34 = -(bc2 * v22) + bs2 * v29;
  const T v35 = bc3 * v30 - bs3 * v25;
  const T v36 = bc3 * v25 + bs3 * v30;
  const T v37 = -(T(0.7905694150420949) * v27) + T(0.6123724356957945) * v33;
  const T v38 = -(T(0.6123724356957945) * v27) - T(0.7905694150420949) * v33;
  const T v39 = T(0.6123724356957945) * v32 + T(0.7905694150420949) * v36;
  const T v40 = -(T(0.25) * v31) - T(0.9682458365518543) * v35;
  const T v41 = T(0.7905694150420949) * v32 - T(0.6123724356957945) * v36;
  const T v42 = -(T(0.9682458365518543) * v31) + T(0.25) * v35;
  const T v43 = ca * v40 - sa * v38;
  const T v44 = ca * v38 + sa * v40;
  const T v45 = ac2 * v41 + as2 * v34;
  const T v46 = -(ac2 * v34) + as2 * v41;
  const T v47 = ac3 * v42 - as3 * v37;
  const T v48 = ac3 * v37 + as3 * v42;
  const T v49 = -(c19 * sg) + c21 * cg;
  const T v50 = c19 * cg + c21 * sg;
  const T v51 = -(c18 * gs2) + c22 * gc2;
  const T v52 = c18 * gc2 + c22 * gs2;
  const T v53 = -(c17 * gs3) + c23 * gc3;
  const T v54 = c17 * gc3 + c23 * gs3;
  const T v55 = -(c16 * gs4) + c24 * gc4;
  const T v56 = c16 * gc4 + c24 * gs4;
  const T v57 = T(0.9354143466934853) * v49 - T(0.3535533905932738) * v53;
  const T v58 = T(0.6614378277661477) * v50 - T(0.75) * v54;
  const T v59 = T(0.3535533905932738) * v49 + T(0.9354143466934853) * v53;
  const T v60 = T(0.75) * v50 + T(0.6614378277661477) * v54;
  const T v61 = T(0.375) * c20 + T(0.5590169943749475) * v51 + T(0.739509972887452) * v55;
  const T v62 = -(T(0.3535533905932738) * v52) - T(0.9354143466934853) * v56;
  const T v63 = T(0.5590169943749475) * c20 + T(0.5) * v51 - T(0.6614378277661477) * v55;
  const T v64 = -(T(0.9354143466934853) * v52) + T(0.3535533905932738) * v56;
  const T v65 = T(0.739509972887452) * c20 - T(0.6614378277661477) * v51 + T(0.125) * v55;
  const T v66 = cb * v62 - sb * v60;
  const T v67 = cb * v60 + sb * v62;
  const T v68 = bc2 * v63 - bs2 * v59;
  const T v69 = bc2 * v59 + bs2 * v63;
  const T v70 = bc3 * v64 - bs3 * v58;
  const T v71 = bc3 * v58 + bs3 * v64;
  const T v72 = bc4 * v65 - bs4 * v57;
  const T v73 = bc4 * v57 + bs4 * v65;
  const T v74 = -(T(0.9354143466934853) * v66) + T(0.3535533905932738) * v70;
  const T v75 = T(0.6614378277661477) * v67 - T(0.75) * v71;
  const T v76 = -(T(0.3535533905932738) * v66) - T(0.9354143466934853) * v70;
  const T v77 = T(0.75) * v67 + T(0.6614378277661477) * v71;
  const T v78 = T(0.375) * v61 + T(0.5590169943749475) * v68 + T(0.739509972887452) * v72;
  const T v79 = T(0.3535533905932738) * v69 + T(0.9354143466934853) * v73;
  const T v80 = T(0.5590169943749475) * v61 + T(0.5) * v68 - T(0.6614378277661477) * v72;
  const T v81 = T(0.9354143466934853) * v69 - T(0.3535533905932738) * v73;
  const T v82 = T(0.739509972887452) * v61 - T(0.6614378277661477) * v68 + T(0.125) * v72;
  const T v83 = ca * v79 - sa * v77;
  const T v84 = ca * v77 + sa * v79;
  const T v85 = ac2 * v80 - as2 * v76;
  const T v86 = ac2 * v76 + as2 * v80;
  const T v87 = ac3 * v81 - as3 * v75;
  const T v88 = ac3 * v75 + as3 * v81;
  const T v89 = ac4 * v82 - as4 * v74;
  const T v90 = ac4 * v74 + as4 * v82;
  const T v91 = -(c29 * sg) + c31 * cg;
  const T v92 = c29 * cg + c31 * sg;
  const T v93 = -(c28 * gs2) + c32 * gc2;
  const T v94 = c28 * gc2 + c32 * gs2;
  const T v95 = -(c27 * gs3) + c33 * gc3;
  const T v96 = c27 * gc3 + c33 * gs3;
  const T v97 = -(c26 * gs4) + c34 * gc4;
  const T v98 = c26 * gc4 + c34 * gs4;
  const T v99 = -(c25 * gs5) + c35 * gc5;
  const T v100 = c25 * gc5 + c35 * gs5;
  const T v101 = -(T(0.701560760020114) * c30) + T(0.6846531968814576) * v93 - T(0.19764235376052372) * v97;
  const T v102 = T(0.8660254037844386) * v94 - T(0.5) * v98;
  const T v103 = -(T(0.5229125165837972) * c30) - T(0.30618621784789724) * v93 + T(0.795495128834866) * v97;
  const T v104 = T(0.5) * v94 + T(0.8660254037844386) * v98;
  const T v105 = -(T(0.4841229182759271) * c30) - T(0.6614378277661477) * v93 - T(0.57282196186948) * v97;
  const T v106 = T(0.701560760020114) * v100 + T(0.4841229182759271) * v92 + T(0.5229125165837972) * v96;
  const T v107 = T(0.125) * v91 + T(0.4050462936504913) * v95 + T(0.9057110466368399) * v99;
  const T v108 = -(T(0.6846531968814576) * v100) + T(0.6614378277661477) * v92 + T(0.30618621784789724) * v96;
  const T v109 = T(0.4050462936504913) * v91 + T(0.8125) * v95 - T(0.4192627457812106) * v99;
  const T v110 = T(0.19764235376052372) * v100 + T(0.57282196186948) * v92 - T(0.795495128834866) * v96;
  const T v111 = T(0.9057110466368399) * v91 - T(0.4192627457812106) * v95 + T(0.0625) * v99;
  const T v112 = cb * v107 - sb * v105;
  const T v113 = cb * v105 + sb * v107;
  const T v114 = bc2 * v108 - bs2 * v104;
  const T v115 = bc2 * v104 + bs2 * v108;
  const T v116 = bc3 * v109 - bs3 * v103;
  const T v117 = bc3 * v103 + bs3 * v109;
  const T v118 = bc4 * v110 - bs4 * v102;
  const T v119 = bc4 * v102 + bs4 * v110;
  const T v120 = bc5 * v111 - bs5 * v101;
  const T v121 = bc5 * v101 + bs5 * v111;
  const T v122 = T(0.701560760020114) * v106 - T(0.6846531968814576) * v114 + T(0.19764235376052372) * v118;
  const T v123 = T(0.8660254037844386) * v115 - T(0.5) * v119;
  const T v124 = T(0.5229125165837972) * v106 + T(0.30618621784789724) * v114 - T(0.795495128834866) * v118;
  const T v125 = T(0.5) * v115 + T(0.8660254037844386) * v119;
  const T v126 = T(0.4841229182759271) * v106 + T(0.6614378277661477) * v114 + T(0.57282196186948) * v118;
  const T v127 = -(T(0.4841229182759271) * v113) - T(0.5229125165837972) * v117 - T(0.701560760020114) * v121;
  const T v128 = T(0.125) * v112 + T(0.4050462936504913) * v116 + T(0.9057110466368399) * v120;
  const T v129 = -(T(0.6614378277661477) * v113) - T(0.30618621784789724) * v117 + T(0.6846531968814576) * v121;
  const T v130 = T(0.4050462936504913) * v112 + T(0.8125) * v116 - T(0.4192627457812106) * v120;
  const T v131 = -(T(0.57282196186948) * v113) + T(0.795495128834866) * v117 - T(0.19764235376052372) * v121;
  const T v132 = T(0.9057110466368399) * v112 - T(0.4192627457812106) * v116 + T(0.0625) * v120;
  const T v133 = ca * v128 - sa * v126;
  const T v134 = ca * v126 + sa * v128;
  const T v135 = ac2 * v129 - as2 * v125;
  const T v136 = ac2 * v125 + as2 * v129;
  const T v137 = ac3 * v130 - as3 * v124;
  const T v138 = ac3 * v124 + as3 * v130;
  const T v139 = ac4 * v131 - as4 * v123;
  const T v140 = ac4 * v123 + as4 * v131;
  const T v141 = ac5 * v132 - as5 * v122;
  const T v142 = ac5 * v122 + as5 * v132;
  const T v143 = -(c41 * sg) + c43 * cg;
  const T v144 = c41 * cg + c43 * sg;
  const T v145 = -(c40 * gs2) + c44 * gc2;
  const T v146 = c40 * gc2 + c44 * gs2;
  const T v147 = -(c39 * gs3) + c45 * gc3;
  const T v148 = c39 * gc3 + c45 * gs3;
  const T v149 = -(c38 * gs4) + c46 * gc4;
  const T v150 = c38 * gc4 + c46 * gs4;
  const T v151 = -(c37 * gs5) + c47 * gc5;
  const T v152 = c37 * gc5 + c47 * gs5;
  const T v153 = -(c36 * gs6) + c48 * gc6;
  const T v154 = c36 * gc6 + c48 * gs6;
  const T v155 = -(T(0.879452954966893) * v143) + T(0.46351240544347894) * v147 - T(0.10825317547305482) * v151;
  const T v156 = -(T(0.5077524002897476) * v144) + T(0.8028270361665706) * v148 - T(0.3125) * v152;
  const T v157 = -(T(0.4330127018922193) * v143) - T(0.6846531968814576) * v147 + T(0.5863019699779287) * v151;
  const T v158 = -(T(0.5929270612815711) * v144) - T(0.0625) * v148 + T(0.8028270361665706) * v152;
  const T v159 = -(T(0.19764235376052372) * v143) - T(0.5625) * v147 - T(0.8028270361665706) * v151;
  const T v160 = -(T(0.625) * v144) - T(0.5929270612815711) * v148 - T(0.5077524002897476) * v152;
  const T v161 = -(T(0.3125) * c42) - T(0.45285552331841994) * v145 - T(0.49607837082461076) * v149 - T(0.6716932893813962) * v153;
  const T v162 = T(0.19764235376052372) * v146 + T(0.4330127018922193) * v150 + T(0.879452954966893) * v154;
  const T v163 = -(T(0.45285552331841994) * c42) - T(0.53125) * v145 - T(0.1711632992203644) * v149 + T(0.6952686081652184) * v153;
  const T v164 = T(0.5625) * v146 + T(0.6846531968814576) * v150 - T(0.46351240544347894) * v154;
  const T v165 = -(T(0.49607837082461076) * c42) - T(0.1711632992203644) * v145 + T(0.8125) * v149 - T(0.2538762001448738) * v153;
  const T v166 = T(0.8028270361665706) * v146 - T(0.5863019699779287) * v150 + T(0.10825317547305482) * v154;
  const T v167 = -(T(0.6716932893813962) * c42) + T(0.6952686081652184) * v145 - T(0.2538762001448738) * v149 + T(0.03125) * v153;
  const T v168 = cb * v162 - sb * v160;
  const T v169 = cb * v160 + sb * v162;
  const T v170 = bc2 * v163 - bs2 * v159;
  const T v171 = bc2 * v159 + bs2 * v163;
  const T v172 = bc3 * v164 - bs3 * v158;
  const T v173 = bc3 * v158 + bs3 * v164;
  const T v174 = bc4 * v165 - bs4 * v157;
  const T v175 = bc4 * v157 + bs4 * v165;
  const T v176 = bc5 * v166 - bs5 * v156;
  const T v177 = bc5 * v156 + bs5 * v166;
  const T v178 = bc6 * v167 - bs6 * v155;
  const T v179 = bc6 * v155 + bs6 * v167;
  const T v180 = T(0.879452954966893) * v168 - T(0.46351240544347894) * v172 + T(0.10825317547305482) * v176;
  const T v181 = -(T(0.5077524002897476) * v169) + T(0.8028270361665706) * v173 - T(0.3125) * v177;
  const T v182 = T(0.4330127018922193) * v168 + T(0.6846531968814576) * v172 - T(0.5863019699779287) * v176;
  const T v183 = -(T(0.5929270612815711) * v169) - T(0.0625) * v173 + T(0.8028270361665706) * v177;
  const T v184 = T(0.19764235376052372) * v168 + T(0.5625) * v172 + T(0.8028270361665706) * v176;
  const T v185 = -(T(0.625) * v169) - T(0.5929270612815711) * v173 - T(0.5077524002897476) * v177;
  const T v186 = -(T(0.3125) * v161) - T(0.45285552331841994) * v170 - T(0.49607837082461076) * v174 - T(0.6716932893813962) * v178;
  const T v187 = -(T(0.19764235376052372) * v171) - T(0.4330127018922193) * v175 - T(0.879452954966893) * v179;
  const T v188 = -(T(0.45285552331841994) * v161) - T(0.53125) * v170 - T(0.1711632992203644) * v174 + T(0.6952686081652184) * v178;
  const T v189 = -(T(0.5625) * v171) - T(0.6846531968814576) * v175 + T(0.46351240544347894) * v179;
  const T v190 = -(T(0.49607837082461076) * v161) - T(0.1711632992203644) * v170 + T(0.8125) * v174 - T(0.2538762001448738) * v178;
  const T v191 = -(T(0.8028270361665706) * v171) + T(0.5863019699779287) * v175 - T(0.10825317547305482) * v179;
  const T v192 = -(T(0.6716932893813962) * v161) + T(0.6952686081652184) * v170 - T(0.2538762001448738) * v174 + T(0.03125) * v178;
  const T v193 = ca * v187 - sa * v185;
  const T v194 = ca * v185 + sa * v187;
  const T v195 = ac2 * v188 - as2 * v184;
  const T v196 = ac2 * v184 + as2 * v188;
  const T v197 = ac3 * v189 - as3 * v183;
  const T v198 = ac3 * v183 + as3 * v189;
  const T v199 = ac4 * v190 - as4 * v182;
  const T v200 = ac4 * v182 + as4 * v190;
  const T v201 = ac5 * v191 - as5 * v181;
  const T v202 = ac5 * v181 + as5 * v191;
  const T v203 = ac6 * v192 - as6 * v180;
  const T v204 = ac6 * v180 + as6 * v192;
  const T v205 = -(c55 * sg) + c57 * cg;
  const T v206 = c55 * cg + c57 * sg;
  const T v207 = -(c54 * gs2) + c58 * gc2;
  const T v208 = c54 * gc2 + c58 * gs2;
  const T v209 = -(c53 * gs3) + c59 * gc3;
  const T v210 = c53 * gc3 + c59 * gs3;
  const T v211 = -(c52 * gs4) + c60 * gc4;
  const T v212 = c52 * gc4 + c60 * gs4;
  const T v213 = -(c51 * gs5) + c61 * gc5;
  const T v214 = c51 * gc5 + c61 * gs5;
  const T v215 = -(c50 * gs6) + c62 * gc6;
  const T v216 = c50 * gc6 + c62 * gs6;
  const T v217 = -(c49 * gs7) + c63 * gc7;
  const T v218 = c49 * gc7 + c63 * gs7;
  const T v219 = T(0.6472598492877494) * c56 - T(0.6991205412874092) * v207 + T(0.2981060004427955) * v211 - T(0.05846339666834283) * v215;
  const T v220 = -(T(0.7473912964438374) * v208) + T(0.6373774391990981) * v212 - T(0.1875) * v216;
  const T v221 = T(0.47495887979908324) * c56 + T(0.07328774624724109) * v207 - T(0.78125) * v211 + T(0.3983608994994363) * v215;
  const T v222 = -(T(0.5863019699779287) * v208) - T(0.5) * v212 + T(0.6373774391990981) * v216;
  const T v223 = T(0.42961647140211) * c56 + T(0.4198446513295126) * v207 - T(0.10364452469860624) * v211 - T(0.7927281808728639) * v215;
  const T v224 = -(T(0.3125) * v208) - T(0.5863019699779287) * v212 - T(0.7473912964438374) * v216;
  const T v225 = T(0.41339864235384227) * c56 + T(0.5740991584648074) * v207 + T(0.5385527481129402) * v211 + T(0.4576818286211503) * v215;
  const T v226 = -(T(0.41339864235384227) * v206) - T(0.42961647140211) * v210 - T(0.47495887979908324) * v214 - T(0.6472598492877494) * v218;
  const T v227 = -(T(0.078125) * v205) - T(0.24356964481437338) * v209 - T(0.4487939567607835) * v213 - T(0.8562442974262661) * v217;
  const T v228 = -(T(0.5740991584648074) * v206) - T(0.4198446513295126) * v210 - T(0.07328774624724109) * v214 + T(0.6991205412874092) * v218;
  const T v229 = -(T(0.24356964481437338) * v205) - T(0.609375) * v209 - T(0.5700448858423344) * v213 + T(0.4943528756111367) * v217;
  const T v230 = -(T(0.5385527481129402) * v206) + T(0.10364452469860624) * v210 + T(0.78125) * v214 - T(0.2981060004427955) * v218;
  const T v231 = -(T(0.4487939567607835) * v205) - T(0.5700448858423344) * v209 + T(0.671875) * v213 - T(0.14905300022139775) * v217;
  const T v232 = -(T(0.4576818286211503) * v206) + T(0.7927281808728639) * v210 - T(0.3983608994994363) * v214 + T(0.05846339666834283) * v218;
  const T v233 = -(T(0.8562442974262661) * v205) + T(0.4943528756111367) * v209 - T(0.14905300022139775) * v213 + T(0.015625) * v217;
  const T v234 = cb * v227 - sb * v225;
  const T v235 = cb * v225 + sb * v227;
  const T v236 = bc2 * v228 - bs2 * v224;
  const T v237 = bc2 * v224 + bs2 * v228;
  const T v238 = bc3 * v229 - bs3 * v223;
  const T v239 = bc3 * v223 + bs3 * v229;
  const T v240 = bc4 * v230 - bs4 * v222;
  const T v241 = bc4 * v222 + bs4 * v230;
  const T v242 = bc5 * v231 - bs5 * v221;
  const T v243 = bc5 * v221 + bs5 * v231;
  const T v244 = bc6 * v232 - bs6 * v220;
  const T v245 = bc6 * v220 + bs6 * v232;
  const T v246 = bc7 * v233 - bs7 * v219;
  const T v247 = bc7 * v219 + bs7 * v233;
  const T v248 = -(T(0.6472598492877494) * v226) + T(0.6991205412874092) * v236 - T(0.2981060004427955) * v240 + T(0.05846339666834283) * v244;
  const T v249 = -(T(0.7473912964438374) * v237) + T(0.6373774391990981) * v241 - T(0.1875) * v245;
  const T v250 = -(T(0.47495887979908324) * v226) - T(0.07328774624724109) * v236 + T(0.78125) * v240 - T(0.3983608994994363) * v244;
  const T v251 = -(T(0.5863019699779287) * v237) - T(0.5) * v241 + T(0.6373774391990981) * v245;
  const T v252 = -(T(0.42961647140211) * v226) - T(0.4198446513295126) * v236 + T(0.10364452469860624) * v240 + T(0.7927281808728639) * v244;
  const T v253 = -(T(0.3125) * v237) - T(0.5863019699779287) * v241 - T(0.7473912964438374) * v245;
  const T v254 = -(T(0.41339864235384227) * v226) - T(0.5740991584648074) * v236 - T(0.5385527481129402) * v240 - T(0.4576818286211503) * v244;
  const T v255 = T(0.41339864235384227) * v235 + T(0.42961647140211) * v239 + T(0.47495887979908324) * v243 + T(0.6472598492877494) * v247;
  const T v256 = -(T(0.078125) * v234) - T(0.24356964481437338) * v238 - T(0.4487939567607835) * v242 - T(0.8562442974262661) * v246;
  const T v257 = T(0.5740991584648074) * v235 + T(0.4198446513295126) * v239 + T(0.07328774624724109) * v243 - T(0.6991205412874092) * v247;
  const T v258 = -(T(0.24356964481437338) * v234) - T(0.609375) * v238 - T(0.5700448858423344) * v242 + T(0.4943528756111367) * v246;
  const T v259 = T(0.5385527481129402) * v235 - T(0.10364452469860624) * v239 - T(0.78125) * v243 + T(0.2981060004427955) * v247;
  const T v260 = -(T(0.4487939567607835) * v234) - T(0.5700448858423344) * v238 + T(0.671875) * v242 - T(0.14905300022139775) * v246;
  const T v261 = T(0.4576818286211503) * v235 - T(0.7927281808728639) * v239 + T(0.3983608994994363) * v243 - T(0.05846339666834283) * v247;
  const T v262 = -(T(0.8562442974262661) * v234) + T(0.4943528756111367) * v238 - T(0.14905300022139775) * v242 + T(0.015625) * v246;
  const T v263 = ca * v256 - sa * v254;
  const T v264 = ca * v254 + sa * v256;
  const T v265 = ac2 * v257 - as2 * v253;
  const T v266 = ac2 * v253 + as2 * v257;
  const T v267 = ac3 * v258 - as3 * v252;
  const T v268 = ac3 * v252 + as3 * v258;
  const T v269 = ac4 * v259 - as4 * v251;
  const T v270 = ac4 * v251 + as4 * v259;
  const T v271 = ac5 * v260 - as5 * v250;
  const T v272 = ac5 * v250 + as5 * v260;
  const T v273 = ac6 * v261 - as6 * v249;
  const T v274 = ac6 * v249 + as6 * v261;
  const T v275 = ac7 * v262 - as7 * v248;
  const T v276 = ac7 * v248 + as7 * v262;
  out[0] = c0;
  out[1] = v0;
  out[2] = v1;
  out[3] = v2;
  out[4] = v18;
  out[5] = v16;
  out[6] = v13;
  out[7] = v15;
  out[8] = v17;
  out[9] = v48;
  out[10] = v46;
  out[11] = v44;
  out[12] = v39;
  out[13] = v43;
  out[14] = v45;
  out[15] = v47;
  out[16] = v90;
  out[17] = v88;
  out[18] = v86;
  out[19] = v84;
  out[20] = v78;
  out[21] = v83;
  out[22] = v85;
  out[23] = v87;
  out[24] = v89;
  out[25] = v142;
  out[26] = v140;
  out[27] = v138;
  out[28] = v136;
  out[29] = v134;
  out[30] = v127;
  out[31] = v133;
  out[32] = v135;
  out[33] = v137;
  out[34] = v139;
  out[35] = v141;
  out[36] = v204;
  out[37] = v202;
  out[38] = v200;
  out[39] = v198;
  out[40] = v196;
  out[41] = v194;
  out[42] = v186;
  out[43] = v193;
  out[44] = v195;
  out[45] = v197;
  out[46] = v199;
  out[47] = v201;
  out[48] = v203;
  out[49] = v276;
  out[50] = v274;
  out[51] = v272;
  out[52] = v270;
  out[53] = v268;
  out[54] = v266;
  out[55] = v264;
  out[56] = v255;
  out[57] = v263;
  out[58] = v265;
  out[59] = v267;
  out[60] = v269;
  out[61] = v271;
  out[62] = v273;
  out[63] = v275;
}

// The Condon-Shortley variant C D(R) C, C = diag((-1)^m), is itself a rotation: C = D(Z) for Z the
// half turn about z, so C D(R) C = D(Z R Z), the rotor (w, -x, -y, z). One body serves both
// conventions; cs only negates two rotor components (a sign flip, no multiply in the latency chain).
// The single set, one channel, in lane vectors: SIMD within the set (generator/families/
// rotation/lanes.py: bands >= 1 as Z Y90^T Z Y90 Z, no shuffle across 128-bit halves in the
// constant stages), for float (in double, 4 lanes, it was slower than the scalar form; RGB stays
// scalar too, see there). Per set: 24 scalar operations and 155 vector multiply-adds, 111 lane
// shuffles, 11 loads and 8 stores of 8 lanes (the cos/sin(m t) vectors t included), against the
// 1061 scalar operations of _apply. `available` is false where there is no lane form (double,
// or no vector extension): the scalar path runs.
template <class T>
struct sh_rotate_8_lanes {
  static constexpr bool available = false;
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <>
struct sh_rotate_8_lanes<float> {
  static constexpr bool available = true;
  typedef float T;
  typedef LaneVector<T, 8>::type V;
  // One channel, in -> out (contiguous; they may be the same).
  static CGAPRT_KERNEL_INLINE bool rotate(T ca, T sa, T cb, T sb, T cg, T sg, const T* src, T* dst) {
    V t[12];
    const T gc1 = -sg, gs1 = cg;
    const T gc2 = gc1 * gc1 - gs1 * gs1, gs2 = T(2) * gc1 * gs1;
    const T gc4 = gc2 * gc2 - gs2 * gs2, gs4 = T(2) * gc2 * gs2;
    V gc_v = __builtin_shufflevector((T(1) - V{}), (gc1 - V{}), 0, 1, 2, 3, 12, 13, 14, 15), gs_v = __builtin_shufflevector(V{}, (gs1 - V{}), 0, 1, 2, 3, 12, 13, 14, 15);
    const V gx2 = __builtin_shufflevector((T(1) - V{}), (gc2 - V{}), 0, 9, 2, 11, 4, 13, 6, 15), gy2 = __builtin_shufflevector(V{}, (gs2 - V{}), 0, 9, 2, 11, 4, 13, 6, 15);
    const V gn2 = gc_v * gx2 - gs_v * gy2;
    gs_v = gs_v * gx2 + gc_v * gy2;
    gc_v = gn2;
    const V gx4 = __builtin_shufflevector((T(1) - V{}), (gc4 - V{}), 0, 1, 10, 11, 4, 5, 14, 15), gy4 = __builtin_shufflevector(V{}, (gs4 - V{}), 0, 1, 10, 11, 4, 5, 14, 15);
    const V gn4 = gc_v * gx4 - gs_v * gy4;
    gs_v = gs_v * gx4 + gc_v * gy4;
    gc_v = gn4;
    t[0] = gc_v;
    t[1] = gs_v;
    t[2] = __builtin_shufflevector(gc_v, gc_v, 0, 4, 1, 5, 0, 4, 1, 5);
    t[3] = __builtin_shufflevector(-gs_v, gs_v, 0, 4, 1, 5, 8, 12, 9, 13);
    const T bc1 = cb, bs1 = sb;
    const T bc2 = bc1 * bc1 - bs1 * bs1, bs2 = T(2) * bc1 * bs1;
    const T bc4 = bc2 * bc2 - bs2 * bs2, bs4 = T(2) * bc2 * bs2;
    V bc_v = __builtin_shufflevector((T(1) - V{}), (bc1 - V{}), 0, 1, 2, 3, 12, 13, 14, 15), bs_v = __builtin_shufflevector(V{}, (bs1 - V{}), 0, 1, 2, 3, 12, 13, 14, 15);
    const V bx2 = __builtin_shufflevector((T(1) - V{}), (bc2 - V{}), 0, 9, 2, 11, 4, 13, 6, 15), by2 = __builtin_shufflevector(V{}, (bs2 - V{}), 0, 9, 2, 11, 4, 13, 6, 15);
    const V bn2 = bc_v * bx2 - bs_v * by2;
    bs_v = bs_v * bx2 + bc_v * by2;
    bc_v = bn2;
    const V bx4 = __builtin_shufflevector((T(1) - V{}), (bc4 - V{}), 0, 1, 10, 11, 4, 5, 14, 15), by4 = __builtin_shufflevector(V{}, (bs4 - V{}), 0, 1, 10, 11, 4, 5, 14, 15);
    const V bn4 = bc_v * bx4 - bs_v * by4;
    bs_v = bs_v * bx4 + bc_v * by4;
    bc_v = bn4;
    t[4] = bc_v;
    t[5] = bs_v;
    t[6] = __builtin_shufflevector(bc_v, bc_v, 0, 4, 1, 5, 0, 4, 1, 5);
    t[7] = __builtin_shufflevector(-bs_v, bs_v, 0, 4, 1, 5, 8, 12, 9, 13);
    const T ac1 = sa, as1 = -ca;
    const T ac2 = ac1 * ac1 - as1 * as1, as2 = T(2) * ac1 * as1;
    const T ac4 = ac2 * ac2 - as2 * as2, as4 = T(2) * ac2 * as2;
    V ac_v = __builtin_shufflevector((T(1) - V{}), (ac1 - V{}), 0, 1, 2, 3, 12, 13, 14, 15), as_v = __builtin_shufflevector(V{}, (as1 - V{}), 0, 1, 2, 3, 12, 13, 14, 15);
    const V ax2 = __builtin_shufflevector((T(1) - V{}), (ac2 - V{}), 0, 9, 2, 11, 4, 13, 6, 15), ay2 = __builtin_shufflevector(V{}, (as2 - V{}), 0, 9, 2, 11, 4, 13, 6, 15);
    const V an2 = ac_v * ax2 - as_v * ay2;
    as_v = as_v * ax2 + ac_v * ay2;
    ac_v = an2;
    const V ax4 = __builtin_shufflevector((T(1) - V{}), (ac4 - V{}), 0, 1, 10, 11, 4, 5, 14, 15), ay4 = __builtin_shufflevector(V{}, (as4 - V{}), 0, 1, 10, 11, 4, 5, 14, 15);
    const V an4 = ac_v * ax4 - as_v * ay4;
    as_v = as_v * ax4 + ac_v * ay4;
    ac_v = an4;
    t[8] = ac_v;
    t[9] = as_v;
    t[10] = __builtin_shufflevector(ac_v, ac_v, 0, 4, 1, 5, 0, 4, 1, 5);
    t[11] = __builtin_shufflevector(-as_v, as_v, 0, 4, 1, 5, 8, 12, 9, 13);
    const T s0 = src[0];
    V w1;
    lanes_load(w1, src + 0);
    V w8;
    lanes_load(w8, src + 1);
    V w15;
    lanes_load(w15, src + 8);
    V w22;
    lanes_load(w22, src + 17);
    V w24;
    lanes_load(w24, src + 13);
    V w38;
    lanes_load(w38, src + 28);
    V w40;
    lanes_load(w40, src + 23);
    V w54;
    lanes_load(w54, src + 41);
    V w56;
    lanes_load(w56, src + 35);
    V w70;
    lanes_load(w70, src + 56);
    V w72;
    lanes_load(w72, src + 49);
    const V b1_2 = __builtin_shufflevector(w1, w1, 2, 3, 2, 2, 2, 1, 2, 2);
    const V b2_9 = __builtin_shufflevector(w8, w8, 5, 6, 7, 5, 5, 4, 3, 5);
    const V b3_16 = __builtin_shufflevector(w15, w15, 4, 5, 6, 7, 4, 3, 2, 1);
    const V b4_23 = __builtin_shufflevector(w22, w22, 3, 5, 7, 3, 4, 6, 3, 3);
    const V b4_25 = __builtin_shufflevector(w24, w24, 7, 5, 3, 7, 6, 4, 7, 7);
    const V b5_39 = __builtin_shufflevector(w38, w38, 2, 4, 6, 2, 3, 5, 7, 2);
    const V b5_41 = __builtin_shufflevector(w40, w40, 7, 5, 3, 7, 6, 4, 2, 7);
    const V b6_55 = __builtin_shufflevector(w54, w54, 1, 3, 5, 7, 2, 4, 6, 1);
    const V b6_57 = __builtin_shufflevector(w56, w56, 7, 5, 3, 1, 6, 4, 2, 7);
    const V b7_71 = __builtin_shufflevector(w70, w70, 0, 2, 4, 6, 1, 3, 5, 7);
    const V b7_73 = __builtin_shufflevector(w72, w72, 7, 5, 3, 1, 6, 4, 2, 0);
    const V b1_3 = b1_2 * t[2] + __builtin_shufflevector(b1_2, b1_2, 4, 5, 6, 7, 0, 1, 2, 3) * t[3];
    const V b2_10 = b2_9 * t[2] + __builtin_shufflevector(b2_9, b2_9, 4, 5, 6, 7, 0, 1, 2, 3) * t[3];
    const V b3_17 = b3_16 * t[2] + __builtin_shufflevector(b3_16, b3_16, 4, 5, 6, 7, 0, 1, 2, 3) * t[3];
    const V b4_26 = b4_23 * t[0] - b4_25 * t[1];
    const V b4_27 = b4_25 * t[0] + b4_23 * t[1];
    const V b5_42 = b5_39 * t[0] - b5_41 * t[1];
    const V b5_43 = b5_41 * t[0] + b5_39 * t[1];
    const V b6_58 = b6_55 * t[0] - b6_57 * t[1];
    const V b6_59 = b6_57 * t[0] + b6_55 * t[1];
    const V b7_74 = b7_71 * t[0] - b7_73 * t[1];
    const V b7_75 = b7_73 * t[0] + b7_71 * t[1];
    const V b1_4 = V{T(-1.f), T(1.f), T(0), T(0), T(0), T(1.f), T(0), T(0)} * __builtin_shufflevector(b1_3, b1_3, 1, 0, 2, 3, 4, 5, 6, 7);
    const V b2_11 = (V{T(-0.5f), T(-1.f), T(0.5f), T(0), T(0), T(-1.f), T(1.f), T(0)} * __builtin_shufflevector(b2_10, b2_10, 0, 1, 2, 3, 4, 6, 5, 7) + V{T(0.8660254f), T(0), T(0.8660254f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b2_10, b2_10, 2, 1, 0, 3, 4, 5, 6, 7));
    const V b3_18 = (V{T(0.61237246f), T(-0.61237246f), T(-0.7905694f), T(0.7905694f), T(0), T(-0.25f), T(-1.f), T(0.25f)} * __builtin_shufflevector(b3_17, b3_17, 1, 0, 1, 0, 4, 5, 6, 7) + V{T(-0.7905694f), T(0.7905694f), T(-0.61237246f), T(0.61237246f), T(0), T(0.96824586f), T(0), T(0.96824586f)} * __builtin_shufflevector(b3_17, b3_17, 3, 2, 3, 2, 4, 7, 6, 5));
    const V b4_28 = ((V{T(0.375f), T(0.5f), T(0.125f), T(0), T(0.75f), T(-0.75f), T(0), T(0)} * b4_26 + V{T(-0.559017f), T(-0.559017f), T(0.73951f), T(0), T(-0.6614378f), T(-0.6614378f), T(0), T(0)} * __builtin_shufflevector(b4_26, b4_26, 1, 0, 0, 3, 5, 4, 6, 7)) + V{T(0.73951f), T(0.6614378f), T(0.6614378f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b4_26, b4_26, 2, 2, 1, 3, 4, 5, 6, 7));
    const V b4_29 = __builtin_shufflevector(b4_27, b4_27, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_44 = __builtin_shufflevector(b5_42, b5_42, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_46 = ((V{T(0), T(0.5f), T(-0.5f), T(0), T(0.125f), T(0.8125f), T(0.0625f), T(0)} * b5_43 + V{T(0), T(-0.8660254f), T(-0.8660254f), T(0), T(-0.40504628f), T(-0.40504628f), T(0.90571105f), T(0)} * __builtin_shufflevector(b5_43, b5_43, 0, 2, 1, 3, 5, 4, 4, 7)) + V{T(0), T(0), T(0), T(0), T(0.90571105f), T(0.41926274f), T(0.41926274f), T(0)} * __builtin_shufflevector(b5_43, b5_43, 0, 1, 2, 3, 6, 6, 5, 7));
    const V b6_60 = ((V{T(-0.3125f), T(-0.53125f), T(0.8125f), T(0.03125f), T(-0.625f), T(-0.0625f), T(-0.3125f), T(0)} * b6_58 + V{T(0.45285553f), T(0.45285553f), T(-0.49607837f), T(0.67169327f), T(0.59292704f), T(0.59292704f), T(-0.5077524f), T(0)} * __builtin_shufflevector(b6_58, b6_58, 1, 0, 0, 0, 5, 4, 4, 7)) + (V{T(-0.49607837f), T(0.1711633f), T(0.1711633f), T(0.69526863f), T(-0.5077524f), T(-0.80282706f), T(-0.80282706f), T(0)} * __builtin_shufflevector(b6_58, b6_58, 2, 2, 1, 1, 6, 6, 5, 7) + V{T(0.67169327f), T(0.69526863f), T(0.2538762f), T(0.2538762f), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b6_58, b6_58, 3, 3, 3, 2, 4, 5, 6, 7)));
    const V b6_61 = __builtin_shufflevector(b6_59, b6_59, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b7_76 = __builtin_shufflevector(b7_74, b7_74, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b7_78 = ((V{T(0), T(-0.3125f), T(-0.5f), T(-0.1875f), T(-0.078125f), T(-0.609375f), T(0.671875f), T(0.015625f)} * b7_75 + V{T(0), T(0.586302f), T(0.586302f), T(-0.7473913f), T(0.24356964f), T(0.24356964f), T(-0.44879395f), T(0.8562443f)} * __builtin_shufflevector(b7_75, b7_75, 0, 2, 1, 1, 5, 4, 4, 4)) + (V{T(0), T(-0.7473913f), T(-0.63737744f), T(-0.63737744f), T(-0.44879395f), T(0.5700449f), T(0.5700449f), T(0.49435288f)} * __builtin_shufflevector(b7_75, b7_75, 0, 3, 3, 2, 6, 6, 5, 5) + V{T(0), T(0), T(0), T(0), T(0.8562443f), T(0.49435288f), T(0.149053f), T(0.149053f)} * __builtin_shufflevector(b7_75, b7_75, 0, 1, 2, 3, 7, 7, 7, 6)));
    const V b1_5 = b1_4 * t[6] + __builtin_shufflevector(b1_4, b1_4, 4, 5, 6, 7, 0, 1, 2, 3) * t[7];
    const V b2_12 = b2_11 * t[6] + __builtin_shufflevector(b2_11, b2_11, 4, 5, 6, 7, 0, 1, 2, 3) * t[7];
    const V b3_19 = b3_18 * t[6] + __builtin_shufflevector(b3_18, b3_18, 4, 5, 6, 7, 0, 1, 2, 3) * t[7];
    const V b4_30 = (V{T(0), T(0.9354144f), T(0.9354144f), T(0), T(0.35355338f), T(-0.9354144f), T(0), T(0)} * __builtin_shufflevector(b4_29, b4_29, 0, 1, 0, 3, 5, 5, 6, 7) + V{T(0), T(-0.35355338f), T(0.35355338f), T(0), T(-0.9354144f), T(-0.35355338f), T(0), T(0)} * __builtin_shufflevector(b4_29, b4_29, 0, 0, 1, 3, 6, 6, 6, 7));
    const V b5_45 = ((V{T(-0.48412293f), T(-0.30618623f), T(-0.19764236f), T(0), T(0.48412293f), T(0.30618623f), T(0.19764236f), T(0)} * b5_44 + V{T(0.5229125f), T(0.6614378f), T(-0.572822f), T(0), T(-0.6614378f), T(-0.5229125f), T(0.70156074f), T(0)} * __builtin_shufflevector(b5_44, b5_44, 1, 0, 0, 3, 5, 4, 4, 7)) + V{T(-0.70156074f), T(-0.6846532f), T(-0.79549515f), T(0), T(0.572822f), T(0.79549515f), T(0.6846532f), T(0)} * __builtin_shufflevector(b5_44, b5_44, 2, 2, 1, 3, 6, 6, 5, 7));
    const V b6_62 = ((V{T(0), T(-0.5625f), T(0.586302f), T(0.87945294f), T(-0.19764236f), T(0.5625f), T(-0.586302f), T(0)} * __builtin_shufflevector(b6_61, b6_61, 0, 1, 2, 0, 5, 5, 6, 7) + V{T(0), T(0.19764236f), T(-0.4330127f), T(0.4635124f), T(0.4330127f), T(-0.6846532f), T(-0.80282706f), T(0)} * __builtin_shufflevector(b6_61, b6_61, 0, 0, 0, 1, 6, 6, 5, 7)) + V{T(0), T(0.80282706f), T(0.6846532f), T(0.10825317f), T(-0.87945294f), T(-0.4635124f), T(-0.10825317f), T(0)} * __builtin_shufflevector(b6_61, b6_61, 0, 2, 1, 2, 7, 7, 7, 7));
    const V b7_77 = ((V{T(0.41339865f), T(0.41984466f), T(-0.78125f), T(-0.0584634f), T(-0.41339865f), T(-0.41984466f), T(0.78125f), T(0.0584634f)} * b7_76 + V{T(-0.42961648f), T(-0.5740992f), T(0.53855276f), T(-0.45768183f), T(0.5740992f), T(0.42961648f), T(-0.47495887f), T(0.64725983f)} * __builtin_shufflevector(b7_76, b7_76, 1, 0, 0, 0, 5, 4, 4, 4)) + (V{T(0.47495887f), T(-0.07328775f), T(0.10364453f), T(-0.7927282f), T(-0.53855276f), T(-0.10364453f), T(0.07328775f), T(0.6991205f)} * __builtin_shufflevector(b7_76, b7_76, 2, 2, 1, 1, 6, 6, 5, 5) + V{T(-0.64725983f), T(-0.6991205f), T(-0.298106f), T(-0.3983609f), T(0.45768183f), T(0.7927282f), T(0.3983609f), T(0.298106f)} * __builtin_shufflevector(b7_76, b7_76, 3, 3, 3, 2, 7, 7, 7, 6)));
    const V b1_6 = V{T(1.f), T(-1.f), T(0), T(0), T(0), T(1.f), T(0), T(0)} * __builtin_shufflevector(b1_5, b1_5, 1, 0, 2, 3, 4, 5, 6, 7);
    const V b2_13 = (V{T(-0.5f), T(-1.f), T(0.5f), T(0), T(0), T(1.f), T(-1.f), T(0)} * __builtin_shufflevector(b2_12, b2_12, 0, 1, 2, 3, 4, 6, 5, 7) + V{T(0.8660254f), T(0), T(0.8660254f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b2_12, b2_12, 2, 1, 0, 3, 4, 5, 6, 7));
    const V b3_20 = (V{T(-0.61237246f), T(0.61237246f), T(0.7905694f), T(-0.7905694f), T(0), T(-0.25f), T(-1.f), T(0.25f)} * __builtin_shufflevector(b3_19, b3_19, 1, 0, 1, 0, 4, 5, 6, 7) + V{T(0.7905694f), T(-0.7905694f), T(0.61237246f), T(-0.61237246f), T(0), T(0.96824586f), T(0), T(0.96824586f)} * __builtin_shufflevector(b3_19, b3_19, 3, 2, 3, 2, 4, 7, 6, 5));
    const V b4_31 = b4_28 * t[4] - b4_30 * t[5];
    const V b4_32 = b4_30 * t[4] + b4_28 * t[5];
    const V b5_47 = b5_45 * t[4] - b5_46 * t[5];
    const V b5_48 = b5_46 * t[4] + b5_45 * t[5];
    const V b6_63 = b6_60 * t[4] - b6_62 * t[5];
    const V b6_64 = b6_62 * t[4] + b6_60 * t[5];
    const V b7_79 = b7_77 * t[4] - b7_78 * t[5];
    const V b7_80 = b7_78 * t[4] + b7_77 * t[5];
    const V b1_7 = b1_6 * t[10] + __builtin_shufflevector(b1_6, b1_6, 4, 5, 6, 7, 0, 1, 2, 3) * t[11];
    const V b2_14 = b2_13 * t[10] + __builtin_shufflevector(b2_13, b2_13, 4, 5, 6, 7, 0, 1, 2, 3) * t[11];
    const V b3_21 = b3_20 * t[10] + __builtin_shufflevector(b3_20, b3_20, 4, 5, 6, 7, 0, 1, 2, 3) * t[11];
    const V b4_33 = ((V{T(0.375f), T(0.5f), T(0.125f), T(0), T(0.75f), T(-0.75f), T(0), T(0)} * b4_31 + V{T(-0.559017f), T(-0.559017f), T(0.73951f), T(0), T(-0.6614378f), T(-0.6614378f), T(0), T(0)} * __builtin_shufflevector(b4_31, b4_31, 1, 0, 0, 3, 5, 4, 6, 7)) + V{T(0.73951f), T(0.6614378f), T(0.6614378f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b4_31, b4_31, 2, 2, 1, 3, 4, 5, 6, 7));
    const V b4_34 = __builtin_shufflevector(b4_32, b4_32, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_49 = __builtin_shufflevector(b5_47, b5_47, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_51 = ((V{T(0), T(0.5f), T(-0.5f), T(0), T(0.125f), T(0.8125f), T(0.0625f), T(0)} * b5_48 + V{T(0), T(-0.8660254f), T(-0.8660254f), T(0), T(-0.40504628f), T(-0.40504628f), T(0.90571105f), T(0)} * __builtin_shufflevector(b5_48, b5_48, 0, 2, 1, 3, 5, 4, 4, 7)) + V{T(0), T(0), T(0), T(0), T(0.90571105f), T(0.41926274f), T(0.41926274f), T(0)} * __builtin_shufflevector(b5_48, b5_48, 0, 1, 2, 3, 6, 6, 5, 7));
    const V b6_65 = ((V{T(-0.3125f), T(-0.53125f), T(0.8125f), T(0.03125f), T(-0.625f), T(-0.0625f), T(-0.3125f), T(0)} * b6_63 + V{T(0.45285553f), T(0.45285553f), T(-0.49607837f), T(0.67169327f), T(0.59292704f), T(0.59292704f), T(-0.5077524f), T(0)} * __builtin_shufflevector(b6_63, b6_63, 1, 0, 0, 0, 5, 4, 4, 7)) + (V{T(-0.49607837f), T(0.1711633f), T(0.1711633f), T(0.69526863f), T(-0.5077524f), T(-0.80282706f), T(-0.80282706f), T(0)} * __builtin_shufflevector(b6_63, b6_63, 2, 2, 1, 1, 6, 6, 5, 7) + V{T(0.67169327f), T(0.69526863f), T(0.2538762f), T(0.2538762f), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b6_63, b6_63, 3, 3, 3, 2, 4, 5, 6, 7)));
    const V b6_66 = __builtin_shufflevector(b6_64, b6_64, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b7_81 = __builtin_shufflevector(b7_79, b7_79, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b7_83 = ((V{T(0), T(-0.3125f), T(-0.5f), T(-0.1875f), T(-0.078125f), T(-0.609375f), T(0.671875f), T(0.015625f)} * b7_80 + V{T(0), T(0.586302f), T(0.586302f), T(-0.7473913f), T(0.24356964f), T(0.24356964f), T(-0.44879395f), T(0.8562443f)} * __builtin_shufflevector(b7_80, b7_80, 0, 2, 1, 1, 5, 4, 4, 4)) + (V{T(0), T(-0.7473913f), T(-0.63737744f), T(-0.63737744f), T(-0.44879395f), T(0.5700449f), T(0.5700449f), T(0.49435288f)} * __builtin_shufflevector(b7_80, b7_80, 0, 3, 3, 2, 6, 6, 5, 5) + V{T(0), T(0), T(0), T(0), T(0.8562443f), T(0.49435288f), T(0.149053f), T(0.149053f)} * __builtin_shufflevector(b7_80, b7_80, 0, 1, 2, 3, 7, 7, 7, 6)));
    const V b4_35 = (V{T(0), T(-0.9354144f), T(-0.9354144f), T(0), T(-0.35355338f), T(0.9354144f), T(0), T(0)} * __builtin_shufflevector(b4_34, b4_34, 0, 1, 0, 3, 5, 5, 6, 7) + V{T(0), T(0.35355338f), T(-0.35355338f), T(0), T(0.9354144f), T(0.35355338f), T(0), T(0)} * __builtin_shufflevector(b4_34, b4_34, 0, 0, 1, 3, 6, 6, 6, 7));
    const V b5_50 = ((V{T(0.48412293f), T(0.30618623f), T(0.19764236f), T(0), T(-0.48412293f), T(-0.30618623f), T(-0.19764236f), T(0)} * b5_49 + V{T(-0.5229125f), T(-0.6614378f), T(0.572822f), T(0), T(0.6614378f), T(0.5229125f), T(-0.70156074f), T(0)} * __builtin_shufflevector(b5_49, b5_49, 1, 0, 0, 3, 5, 4, 4, 7)) + V{T(0.70156074f), T(0.6846532f), T(0.79549515f), T(0), T(-0.572822f), T(-0.79549515f), T(-0.6846532f), T(0)} * __builtin_shufflevector(b5_49, b5_49, 2, 2, 1, 3, 6, 6, 5, 7));
    const V b6_67 = ((V{T(0), T(0.5625f), T(-0.586302f), T(-0.87945294f), T(0.19764236f), T(-0.5625f), T(0.586302f), T(0)} * __builtin_shufflevector(b6_66, b6_66, 0, 1, 2, 0, 5, 5, 6, 7) + V{T(0), T(-0.19764236f), T(0.4330127f), T(-0.4635124f), T(-0.4330127f), T(0.6846532f), T(0.80282706f), T(0)} * __builtin_shufflevector(b6_66, b6_66, 0, 0, 0, 1, 6, 6, 5, 7)) + V{T(0), T(-0.80282706f), T(-0.6846532f), T(-0.10825317f), T(0.87945294f), T(0.4635124f), T(0.10825317f), T(0)} * __builtin_shufflevector(b6_66, b6_66, 0, 2, 1, 2, 7, 7, 7, 7));
    const V b7_82 = ((V{T(-0.41339865f), T(-0.41984466f), T(0.78125f), T(0.0584634f), T(0.41339865f), T(0.41984466f), T(-0.78125f), T(-0.0584634f)} * b7_81 + V{T(0.42961648f), T(0.5740992f), T(-0.53855276f), T(0.45768183f), T(-0.5740992f), T(-0.42961648f), T(0.47495887f), T(-0.64725983f)} * __builtin_shufflevector(b7_81, b7_81, 1, 0, 0, 0, 5, 4, 4, 4)) + (V{T(-0.47495887f), T(0.07328775f), T(-0.10364453f), T(0.7927282f), T(0.53855276f), T(0.10364453f), T(-0.07328775f), T(-0.6991205f)} * __builtin_shufflevector(b7_81, b7_81, 2, 2, 1, 1, 6, 6, 5, 5) + V{T(0.64725983f), T(0.6991205f), T(0.298106f), T(0.3983609f), T(-0.45768183f), T(-0.7927282f), T(-0.3983609f), T(-0.298106f)} * __builtin_shufflevector(b7_81, b7_81, 3, 3, 3, 2, 7, 7, 7, 6)));
    const V b4_36 = b4_33 * t[8] - b4_35 * t[9];
    const V b4_37 = b4_35 * t[8] + b4_33 * t[9];
    const V b5_52 = b5_50 * t[8] - b5_51 * t[9];
    const V b5_53 = b5_51 * t[8] + b5_50 * t[9];
    const V b6_68 = b6_65 * t[8] - b6_67 * t[9];
    const V b6_69 = b6_67 * t[8] + b6_65 * t[9];
    const V b7_84 = b7_82 * t[8] - b7_83 * t[9];
    const V b7_85 = b7_83 * t[8] + b7_82 * t[9];
    const V o86 = __builtin_shufflevector(b1_7, b2_14, 5, 5, 0, 1, 14, 13, 8, 9);
    lanes_store(dst + 0, o86);
    const V o87 = __builtin_shufflevector(b2_14, b3_21, 2, 15, 14, 13, 8, 9, 10, 11);
    lanes_store(dst + 8, o87);
    const V o88 = __builtin_shufflevector(b4_37, b4_36, 2, 5, 1, 4, 8, 12, 9, 13);
    lanes_store(dst + 16, o88);
    const V o89 = __builtin_shufflevector(b4_36, b5_53, 2, 14, 10, 13, 9, 12, 0, 0);
    const V o90 = __builtin_shufflevector(o89, b5_52, 0, 1, 2, 3, 4, 5, 8, 12);
    lanes_store(dst + 24, o90);
    const V o91 = __builtin_shufflevector(b5_52, b6_69, 1, 5, 2, 6, 11, 14, 10, 13);
    lanes_store(dst + 32, o91);
    const V o92 = __builtin_shufflevector(b6_69, b6_68, 1, 4, 8, 12, 9, 13, 10, 14);
    lanes_store(dst + 40, o92);
    const V o93 = __builtin_shufflevector(b6_68, b7_85, 3, 15, 11, 14, 10, 13, 9, 12);
    lanes_store(dst + 48, o93);
    lanes_store(dst + 56, __builtin_shufflevector(b7_84, b7_84, 0, 4, 1, 5, 2, 6, 3, 7));
    dst[0] = s0;
    return true;
  }
};
#endif

// The single set's RGB: the per-channel part once, the three channels in the lanes of one vector
// per coefficient (detail/common.hpp, Rgb), float, from 3 bands (at 2, three scalar passes were
// faster: docs/generator.md). rotate() returns false where there is no such form (double, fewer
// bands, or no vector extension): the per-channel loop runs.
template <class T>
struct sh_rotate_8_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <>
struct sh_rotate_8_rgb<float> {
  static CGAPRT_KERNEL_INLINE bool rotate(float e_d1_01, float e_d1_02, float e_d1_10, float e_d1_11, float e_d1_12, float e_d1_20, float e_d1_21, float e_d1_22, float e_cb, float e_sb, float e_sa, float e_cg, float e_sg, float e_bc2, float e_bs2, float e_bc3, float e_bs3, float e_bc4, float e_bs4, float e_bc5, float e_bs5, float e_bc6, float e_bs6, float e_bc7, float e_bs7, float e_gc2, float e_gs2, float e_gc3, float e_gs3, float e_gc4, float e_gs4, float e_gc5, float e_gs5, float e_gc6, float e_gs6, float e_gc7, float e_gs7, float e_d1_00, float e_ca, float e_ac2, float e_as2, float e_ac3, float e_as3, float e_ac4, float e_as4, float e_ac5, float e_as5, float e_ac6, float e_as6, float e_ac7, float e_as7, const float* in, float* out) {
    // Two m of one parity per 8-lane vector, R, G, B in each half (rotation/rgb_lanes.py): 505 vector operations,
    // 219 shuffles, 63 loads and 64 stores per set.
    (void)e_d1_01; (void)e_d1_02; (void)e_d1_10; (void)e_d1_11; (void)e_d1_12; (void)e_d1_20; (void)e_d1_21; (void)e_d1_22; (void)e_d1_00;
    typedef LaneVector<float, 8>::type V;
    typedef float T;
    const RgbIn<64> src{in};
    const RgbOut<64> dst{out};
    const float s0r = in[0], s0g = in[1], s0b = in[2];
    const V r1 = __builtin_shufflevector((T(1) - V{}), (-e_gc2 - V{}), 0,1,2,3,12,13,14,15);
    const V r2 = __builtin_shufflevector((T(0) - V{}), (-e_gs2 - V{}), 0,1,2,3,12,13,14,15);
    const V r3 = __builtin_shufflevector((e_gc4 - V{}), (-e_gc6 - V{}), 0,1,2,3,12,13,14,15);
    const V r4 = __builtin_shufflevector((e_gs4 - V{}), (-e_gs6 - V{}), 0,1,2,3,12,13,14,15);
    const V r5 = __builtin_shufflevector((-e_sg - V{}), (e_gs3 - V{}), 0,1,2,3,12,13,14,15);
    const V r6 = __builtin_shufflevector((e_cg - V{}), (-e_gc3 - V{}), 0,1,2,3,12,13,14,15);
    const V r7 = __builtin_shufflevector((-e_gs5 - V{}), (e_gs7 - V{}), 0,1,2,3,12,13,14,15);
    const V r8 = __builtin_shufflevector((e_gc5 - V{}), (-e_gc7 - V{}), 0,1,2,3,12,13,14,15);
    const V r9 = __builtin_shufflevector((T(1) - V{}), (e_bc2 - V{}), 0,1,2,3,12,13,14,15);
    const V r10 = __builtin_shufflevector((T(0) - V{}), (e_bs2 - V{}), 0,1,2,3,12,13,14,15);
    const V r11 = __builtin_shufflevector((e_bc4 - V{}), (e_bc6 - V{}), 0,1,2,3,12,13,14,15);
    const V r12 = __builtin_shufflevector((e_bs4 - V{}), (e_bs6 - V{}), 0,1,2,3,12,13,14,15);
    const V r13 = __builtin_shufflevector((e_cb - V{}), (e_bc3 - V{}), 0,1,2,3,12,13,14,15);
    const V r14 = __builtin_shufflevector((e_sb - V{}), (e_bs3 - V{}), 0,1,2,3,12,13,14,15);
    const V r15 = __builtin_shufflevector((e_bc5 - V{}), (e_bc7 - V{}), 0,1,2,3,12,13,14,15);
    const V r16 = __builtin_shufflevector((e_bs5 - V{}), (e_bs7 - V{}), 0,1,2,3,12,13,14,15);
    const V r17 = __builtin_shufflevector((T(1) - V{}), (-e_ac2 - V{}), 0,1,2,3,12,13,14,15);
    const V r18 = __builtin_shufflevector((T(0) - V{}), (-e_as2 - V{}), 0,1,2,3,12,13,14,15);
    const V r19 = __builtin_shufflevector((e_ac4 - V{}), (-e_ac6 - V{}), 0,1,2,3,12,13,14,15);
    const V r20 = __builtin_shufflevector((e_as4 - V{}), (-e_as6 - V{}), 0,1,2,3,12,13,14,15);
    const V r21 = __builtin_shufflevector((e_sa - V{}), (-e_as3 - V{}), 0,1,2,3,12,13,14,15);
    const V r22 = __builtin_shufflevector((-e_ca - V{}), (e_ac3 - V{}), 0,1,2,3,12,13,14,15);
    const V r23 = __builtin_shufflevector((e_as5 - V{}), (-e_as7 - V{}), 0,1,2,3,12,13,14,15);
    const V r24 = __builtin_shufflevector((-e_ac5 - V{}), (e_ac7 - V{}), 0,1,2,3,12,13,14,15);
    typedef LaneVector<float, 4>::type V4;
    const V4 z{};
    const V r25 = __builtin_shufflevector(src[2].v, z, 0,1,2,3,4,5,6,7);
    const V r26 = __builtin_shufflevector(src[3].v, z, 0,1,2,3,4,5,6,7);
    const V r27 = __builtin_shufflevector(src[1].v, z, 0,1,2,3,4,5,6,7);
    const V r28 = __builtin_shufflevector(src[6].v, src[8].v, 0,1,2,3,4,5,6,7);
    const V r29 = __builtin_shufflevector(z, src[4].v, 0,1,2,3,4,5,6,7);
    const V r30 = __builtin_shufflevector(src[7].v, z, 0,1,2,3,4,5,6,7);
    const V r31 = __builtin_shufflevector(src[5].v, z, 0,1,2,3,4,5,6,7);
    const V r32 = __builtin_shufflevector(src[12].v, src[14].v, 0,1,2,3,4,5,6,7);
    const V r33 = __builtin_shufflevector(z, src[10].v, 0,1,2,3,4,5,6,7);
    const V r34 = __builtin_shufflevector(src[13].v, src[15].v, 0,1,2,3,4,5,6,7);
    const V r35 = __builtin_shufflevector(src[11].v, src[9].v, 0,1,2,3,4,5,6,7);
    const V r36 = __builtin_shufflevector(src[20].v, src[22].v, 0,1,2,3,4,5,6,7);
    const V r37 = __builtin_shufflevector(z, src[18].v, 0,1,2,3,4,5,6,7);
    const V r38 = __builtin_shufflevector(src[24].v, z, 0,1,2,3,4,5,6,7);
    const V r39 = __builtin_shufflevector(src[16].v, z, 0,1,2,3,4,5,6,7);
    const V r40 = __builtin_shufflevector(src[21].v, src[23].v, 0,1,2,3,4,5,6,7);
    const V r41 = __builtin_shufflevector(src[19].v, src[17].v, 0,1,2,3,4,5,6,7);
    const V r42 = __builtin_shufflevector(src[30].v, src[32].v, 0,1,2,3,4,5,6,7);
    const V r43 = __builtin_shufflevector(z, src[28].v, 0,1,2,3,4,5,6,7);
    const V r44 = __builtin_shufflevector(src[34].v, z, 0,1,2,3,4,5,6,7);
    const V r45 = __builtin_shufflevector(src[26].v, z, 0,1,2,3,4,5,6,7);
    const V r46 = __builtin_shufflevector(src[31].v, src[33].v, 0,1,2,3,4,5,6,7);
    const V r47 = __builtin_shufflevector(src[29].v, src[27].v, 0,1,2,3,4,5,6,7);
    const V r48 = __builtin_shufflevector(src[35].v, z, 0,1,2,3,4,5,6,7);
    const V r49 = __builtin_shufflevector(src[25].v, z, 0,1,2,3,4,5,6,7);
    const V r50 = __builtin_shufflevector(src[42].v, src[44].v, 0,1,2,3,4,5,6,7);
    const V r51 = __builtin_shufflevector(z, src[40].v, 0,1,2,3,4,5,6,7);
    const V r52 = __builtin_shufflevector(src[46].v, src[48].v, 0,1,2,3,4,5,6,7);
    const V r53 = __builtin_shufflevector(src[38].v, src[36].v, 0,1,2,3,4,5,6,7);
    const V r54 = __builtin_shufflevector(src[43].v, src[45].v, 0,1,2,3,4,5,6,7);
    const V r55 = __builtin_shufflevector(src[41].v, src[39].v, 0,1,2,3,4,5,6,7);
    const V r56 = __builtin_shufflevector(src[47].v, z, 0,1,2,3,4,5,6,7);
    const V r57 = __builtin_shufflevector(src[37].v, z, 0,1,2,3,4,5,6,7);
    const V r58 = __builtin_shufflevector(src[56].v, src[58].v, 0,1,2,3,4,5,6,7);
    const V r59 = __builtin_shufflevector(z, src[54].v, 0,1,2,3,4,5,6,7);
    const V r60 = __builtin_shufflevector(src[60].v, src[62].v, 0,1,2,3,4,5,6,7);
    const V r61 = __builtin_shufflevector(src[52].v, src[50].v, 0,1,2,3,4,5,6,7);
    const V r62 = __builtin_shufflevector(src[57].v, src[59].v, 0,1,2,3,4,5,6,7);
    const V r63 = __builtin_shufflevector(src[55].v, src[53].v, 0,1,2,3,4,5,6,7);
    const V r64 = __builtin_shufflevector(src[61].v, src[63].v, 0,1,2,3,4,5,6,7);
    const V r65 = __builtin_shufflevector(src[51].v, src[49].v, 0,1,2,3,4,5,6,7);
    const V r66 = r25 * r1;
    const V r67 = r26 * r5 - r27 * r6;
    const V r68 = r27 * r5 + r26 * r6;
    const V r69 = __builtin_shufflevector(r67,r67,0,1,2,3,0,1,2,3);
    const V r70 = V{-1.f,-1.f,-1.f,-1.f,0,0,0,0} * r69;
    const V r71 = __builtin_shufflevector(r66,r66,0,1,2,3,0,1,2,3);
    const V r72 = V{1.f,1.f,1.f,1.f,0,0,0,0} * r71;
    const V r73 = __builtin_shufflevector(r68,r68,0,1,2,3,0,1,2,3);
    const V r74 = V{1.f,1.f,1.f,1.f,0,0,0,0} * r73;
    const V r75 = r70 * r9;
    const V r76 = r72 * r13 - r74 * r14;
    const V r77 = r74 * r13 + r72 * r14;
    const V r78 = __builtin_shufflevector(r76,r76,0,1,2,3,0,1,2,3);
    const V r79 = V{1.f,1.f,1.f,1.f,0,0,0,0} * r78;
    const V r80 = __builtin_shufflevector(r75,r75,0,1,2,3,0,1,2,3);
    const V r81 = V{-1.f,-1.f,-1.f,-1.f,0,0,0,0} * r80;
    const V r82 = __builtin_shufflevector(r77,r77,0,1,2,3,0,1,2,3);
    const V r83 = V{1.f,1.f,1.f,1.f,0,0,0,0} * r82;
    const V r84 = r79 * r17;
    const V r85 = r81 * r21 - r83 * r22;
    const V r86 = r83 * r21 + r81 * r22;
    const V r87 = r28 * r1 - r29 * r2;
    const V r88 = r29 * r1 + r28 * r2;
    const V r89 = r30 * r5 - r31 * r6;
    const V r90 = r31 * r5 + r30 * r6;
    const V r91 = __builtin_shufflevector(r87,r87,0,1,2,3,0,1,2,3);
    const V r92 = __builtin_shufflevector(r87,r87,4,5,6,7,4,5,6,7);
    const V r93 = (V{-0.5f,-0.5f,-0.5f,-0.5f,0.8660254f,0.8660254f,0.8660254f,0.8660254f} * r91 + V{0.8660254f,0.8660254f,0.8660254f,0.8660254f,0.5f,0.5f,0.5f,0.5f} * r92);
    const V r94 = __builtin_shufflevector(r89,r89,0,1,2,3,0,1,2,3);
    const V r95 = V{-1.f,-1.f,-1.f,-1.f,0,0,0,0} * r94;
    const V r96 = __builtin_shufflevector(r90,r90,0,1,2,3,0,1,2,3);
    const V r97 = V{0,0,0,0,1.f,1.f,1.f,1.f} * r96;
    const V r98 = __builtin_shufflevector(r88,r88,4,5,6,7,4,5,6,7);
    const V r99 = V{-1.f,-1.f,-1.f,-1.f,0,0,0,0} * r98;
    const V r100 = r93 * r9 - r97 * r10;
    const V r101 = r97 * r9 + r93 * r10;
    const V r102 = r95 * r13 - r99 * r14;
    const V r103 = r99 * r13 + r95 * r14;
    const V r104 = __builtin_shufflevector(r100,r100,0,1,2,3,0,1,2,3);
    const V r105 = __builtin_shufflevector(r100,r100,4,5,6,7,4,5,6,7);
    const V r106 = (V{-0.5f,-0.5f,-0.5f,-0.5f,0.8660254f,0.8660254f,0.8660254f,0.8660254f} * r104 + V{0.8660254f,0.8660254f,0.8660254f,0.8660254f,0.5f,0.5f,0.5f,0.5f} * r105);
    const V r107 = __builtin_shufflevector(r102,r102,0,1,2,3,0,1,2,3);
    const V r108 = V{-1.f,-1.f,-1.f,-1.f,0,0,0,0} * r107;
    const V r109 = __builtin_shufflevector(r103,r103,0,1,2,3,0,1,2,3);
    const V r110 = V{0,0,0,0,-1.f,-1.f,-1.f,-1.f} * r109;
    const V r111 = __builtin_shufflevector(r101,r101,4,5,6,7,4,5,6,7);
    const V r112 = V{1.f,1.f,1.f,1.f,0,0,0,0} * r111;
    const V r113 = r106 * r17 - r110 * r18;
    const V r114 = r110 * r17 + r106 * r18;
    const V r115 = r108 * r21 - r112 * r22;
    const V r116 = r112 * r21 + r108 * r22;
    const V r117 = r32 * r1 - r33 * r2;
    const V r118 = r33 * r1 + r32 * r2;
    const V r119 = r34 * r5 - r35 * r6;
    const V r120 = r35 * r5 + r34 * r6;
    const V r121 = __builtin_shufflevector(r119,r119,0,1,2,3,0,1,2,3);
    const V r122 = __builtin_shufflevector(r119,r119,4,5,6,7,4,5,6,7);
    const V r123 = (V{0.61237246f,0.61237246f,0.61237246f,0.61237246f,-0.7905694f,-0.7905694f,-0.7905694f,-0.7905694f} * r121 + V{-0.7905694f,-0.7905694f,-0.7905694f,-0.7905694f,-0.61237246f,-0.61237246f,-0.61237246f,-0.61237246f} * r122);
    const V r124 = __builtin_shufflevector(r117,r117,0,1,2,3,0,1,2,3);
    const V r125 = __builtin_shufflevector(r117,r117,4,5,6,7,4,5,6,7);
    const V r126 = (V{-0.61237246f,-0.61237246f,-0.61237246f,-0.61237246f,0.7905694f,0.7905694f,0.7905694f,0.7905694f} * r124 + V{0.7905694f,0.7905694f,0.7905694f,0.7905694f,0.61237246f,0.61237246f,0.61237246f,0.61237246f} * r125);
    const V r127 = __builtin_shufflevector(r118,r118,4,5,6,7,4,5,6,7);
    const V r128 = V{0,0,0,0,-1.f,-1.f,-1.f,-1.f} * r127;
    const V r129 = __builtin_shufflevector(r120,r120,0,1,2,3,0,1,2,3);
    const V r130 = __builtin_shufflevector(r120,r120,4,5,6,7,4,5,6,7);
    const V r131 = (V{-0.25f,-0.25f,-0.25f,-0.25f,0.96824586f,0.96824586f,0.96824586f,0.96824586f} * r129 + V{0.96824586f,0.96824586f,0.96824586f,0.96824586f,0.25f,0.25f,0.25f,0.25f} * r130);
    const V r132 = r123 * r9 - r128 * r10;
    const V r133 = r128 * r9 + r123 * r10;
    const V r134 = r126 * r13 - r131 * r14;
    const V r135 = r131 * r13 + r126 * r14;
    const V r136 = __builtin_shufflevector(r134,r134,0,1,2,3,0,1,2,3);
    const V r137 = __builtin_shufflevector(r134,r134,4,5,6,7,4,5,6,7);
    const V r138 = (V{-0.61237246f,-0.61237246f,-0.61237246f,-0.61237246f,0.7905694f,0.7905694f,0.7905694f,0.7905694f} * r136 + V{0.7905694f,0.7905694f,0.7905694f,0.7905694f,0.61237246f,0.61237246f,0.61237246f,0.61237246f} * r137);
    const V r139 = __builtin_shufflevector(r132,r132,0,1,2,3,0,1,2,3);
    const V r140 = __builtin_shufflevector(r132,r132,4,5,6,7,4,5,6,7);
    const V r141 = (V{0.61237246f,0.61237246f,0.61237246f,0.61237246f,-0.7905694f,-0.7905694f,-0.7905694f,-0.7905694f} * r139 + V{-0.7905694f,-0.7905694f,-0.7905694f,-0.7905694f,-0.61237246f,-0.61237246f,-0.61237246f,-0.61237246f} * r140);
    const V r142 = __builtin_shufflevector(r133,r133,4,5,6,7,4,5,6,7);
    const V r143 = V{0,0,0,0,-1.f,-1.f,-1.f,-1.f} * r142;
    const V r144 = __builtin_shufflevector(r135,r135,0,1,2,3,0,1,2,3);
    const V r145 = __builtin_shufflevector(r135,r135,4,5,6,7,4,5,6,7);
    const V r146 = (V{-0.25f,-0.25f,-0.25f,-0.25f,0.96824586f,0.96824586f,0.96824586f,0.96824586f} * r144 + V{0.96824586f,0.96824586f,0.96824586f,0.96824586f,0.25f,0.25f,0.25f,0.25f} * r145);
    const V r147 = r138 * r17 - r143 * r18;
    const V r148 = r143 * r17 + r138 * r18;
    const V r149 = r141 * r21 - r146 * r22;
    const V r150 = r146 * r21 + r141 * r22;
    const V r151 = r36 * r1 - r37 * r2;
    const V r152 = r37 * r1 + r36 * r2;
    const V r153 = r38 * r3 - r39 * r4;
    const V r154 = r39 * r3 + r38 * r4;
    const V r155 = r40 * r5 - r41 * r6;
    const V r156 = r41 * r5 + r40 * r6;
    const V r157 = __builtin_shufflevector(r151,r151,0,1,2,3,0,1,2,3);
    const V r158 = __builtin_shufflevector(r151,r151,4,5,6,7,4,5,6,7);
    const V r159 = __builtin_shufflevector(r153,r153,0,1,2,3,0,1,2,3);
    const V r160 = ((V{0.375f,0.375f,0.375f,0.375f,-0.559017f,-0.559017f,-0.559017f,-0.559017f} * r157 + V{-0.559017f,-0.559017f,-0.559017f,-0.559017f,0.5f,0.5f,0.5f,0.5f} * r158) + V{0.73951f,0.73951f,0.73951f,0.73951f,0.6614378f,0.6614378f,0.6614378f,0.6614378f} * r159);
    const V r161 = ((V{0.73951f,0.73951f,0.73951f,0.73951f,0,0,0,0} * r157 + V{0.6614378f,0.6614378f,0.6614378f,0.6614378f,0,0,0,0} * r158) + V{0.125f,0.125f,0.125f,0.125f,0,0,0,0} * r159);
    const V r162 = __builtin_shufflevector(r155,r155,0,1,2,3,0,1,2,3);
    const V r163 = __builtin_shufflevector(r155,r155,4,5,6,7,4,5,6,7);
    const V r164 = (V{0.75f,0.75f,0.75f,0.75f,-0.6614378f,-0.6614378f,-0.6614378f,-0.6614378f} * r162 + V{-0.6614378f,-0.6614378f,-0.6614378f,-0.6614378f,-0.75f,-0.75f,-0.75f,-0.75f} * r163);
    const V r165 = __builtin_shufflevector(r156,r156,0,1,2,3,0,1,2,3);
    const V r166 = __builtin_shufflevector(r156,r156,4,5,6,7,4,5,6,7);
    const V r167 = (V{0,0,0,0,-0.35355338f,-0.35355338f,-0.35355338f,-0.35355338f} * r165 + V{0,0,0,0,0.9354144f,0.9354144f,0.9354144f,0.9354144f} * r166);
    const V r168 = (V{0.9354144f,0.9354144f,0.9354144f,0.9354144f,0,0,0,0} * r165 + V{0.35355338f,0.35355338f,0.35355338f,0.35355338f,0,0,0,0} * r166);
    const V r169 = __builtin_shufflevector(r152,r152,4,5,6,7,4,5,6,7);
    const V r170 = __builtin_shufflevector(r154,r154,0,1,2,3,0,1,2,3);
    const V r171 = (V{0.35355338f,0.35355338f,0.35355338f,0.35355338f,-0.9354144f,-0.9354144f,-0.9354144f,-0.9354144f} * r169 + V{-0.9354144f,-0.9354144f,-0.9354144f,-0.9354144f,-0.35355338f,-0.35355338f,-0.35355338f,-0.35355338f} * r170);
    const V r172 = r160 * r9 - r167 * r10;
    const V r173 = r167 * r9 + r160 * r10;
    const V r174 = r161 * r11 - r168 * r12;
    const V r175 = r168 * r11 + r161 * r12;
    const V r176 = r164 * r13 - r171 * r14;
    const V r177 = r171 * r13 + r164 * r14;
    const V r178 = __builtin_shufflevector(r172,r172,0,1,2,3,0,1,2,3);
    const V r179 = __builtin_shufflevector(r172,r172,4,5,6,7,4,5,6,7);
    const V r180 = __builtin_shufflevector(r174,r174,0,1,2,3,0,1,2,3);
    const V r181 = ((V{0.375f,0.375f,0.375f,0.375f,-0.559017f,-0.559017f,-0.559017f,-0.559017f} * r178 + V{-0.559017f,-0.559017f,-0.559017f,-0.559017f,0.5f,0.5f,0.5f,0.5f} * r179) + V{0.73951f,0.73951f,0.73951f,0.73951f,0.6614378f,0.6614378f,0.6614378f,0.6614378f} * r180);
    const V r182 = ((V{0.73951f,0.73951f,0.73951f,0.73951f,0,0,0,0} * r178 + V{0.6614378f,0.6614378f,0.6614378f,0.6614378f,0,0,0,0} * r179) + V{0.125f,0.125f,0.125f,0.125f,0,0,0,0} * r180);
    const V r183 = __builtin_shufflevector(r176,r176,0,1,2,3,0,1,2,3);
    const V r184 = __builtin_shufflevector(r176,r176,4,5,6,7,4,5,6,7);
    const V r185 = (V{0.75f,0.75f,0.75f,0.75f,-0.6614378f,-0.6614378f,-0.6614378f,-0.6614378f} * r183 + V{-0.6614378f,-0.6614378f,-0.6614378f,-0.6614378f,-0.75f,-0.75f,-0.75f,-0.75f} * r184);
    const V r186 = __builtin_shufflevector(r177,r177,0,1,2,3,0,1,2,3);
    const V r187 = __builtin_shufflevector(r177,r177,4,5,6,7,4,5,6,7);
    const V r188 = (V{0,0,0,0,0.35355338f,0.35355338f,0.35355338f,0.35355338f} * r186 + V{0,0,0,0,-0.9354144f,-0.9354144f,-0.9354144f,-0.9354144f} * r187);
    const V r189 = (V{-0.9354144f,-0.9354144f,-0.9354144f,-0.9354144f,0,0,0,0} * r186 + V{-0.35355338f,-0.35355338f,-0.35355338f,-0.35355338f,0,0,0,0} * r187);
    const V r190 = __builtin_shufflevector(r173,r173,4,5,6,7,4,5,6,7);
    const V r191 = __builtin_shufflevector(r175,r175,0,1,2,3,0,1,2,3);
    const V r192 = (V{-0.35355338f,-0.35355338f,-0.35355338f,-0.35355338f,0.9354144f,0.9354144f,0.9354144f,0.9354144f} * r190 + V{0.9354144f,0.9354144f,0.9354144f,0.9354144f,0.35355338f,0.35355338f,0.35355338f,0.35355338f} * r191);
    const V r193 = r181 * r17 - r188 * r18;
    const V r194 = r188 * r17 + r181 * r18;
    const V r195 = r182 * r19 - r189 * r20;
    const V r196 = r189 * r19 + r182 * r20;
    const V r197 = r185 * r21 - r192 * r22;
    const V r198 = r192 * r21 + r185 * r22;
    const V r199 = r42 * r1 - r43 * r2;
    const V r200 = r43 * r1 + r42 * r2;
    const V r201 = r44 * r3 - r45 * r4;
    const V r202 = r45 * r3 + r44 * r4;
    const V r203 = r46 * r5 - r47 * r6;
    const V r204 = r47 * r5 + r46 * r6;
    const V r205 = r48 * r7 - r49 * r8;
    const V r206 = r49 * r7 + r48 * r8;
    const V r207 = __builtin_shufflevector(r203,r203,0,1,2,3,0,1,2,3);
    const V r208 = __builtin_shufflevector(r203,r203,4,5,6,7,4,5,6,7);
    const V r209 = __builtin_shufflevector(r205,r205,0,1,2,3,0,1,2,3);
    const V r210 = ((V{-0.48412293f,-0.48412293f,-0.48412293f,-0.48412293f,0.6614378f,0.6614378f,0.6614378f,0.6614378f} * r207 + V{0.5229125f,0.5229125f,0.5229125f,0.5229125f,-0.30618623f,-0.30618623f,-0.30618623f,-0.30618623f} * r208) + V{-0.70156074f,-0.70156074f,-0.70156074f,-0.70156074f,-0.6846532f,-0.6846532f,-0.6846532f,-0.6846532f} * r209);
    const V r211 = ((V{-0.572822f,-0.572822f,-0.572822f,-0.572822f,0,0,0,0} * r207 + V{-0.79549515f,-0.79549515f,-0.79549515f,-0.79549515f,0,0,0,0} * r208) + V{-0.19764236f,-0.19764236f,-0.19764236f,-0.19764236f,0,0,0,0} * r209);
    const V r212 = __builtin_shufflevector(r199,r199,0,1,2,3,0,1,2,3);
    const V r213 = __builtin_shufflevector(r199,r199,4,5,6,7,4,5,6,7);
    const V r214 = __builtin_shufflevector(r201,r201,0,1,2,3,0,1,2,3);
    const V r215 = ((V{0.48412293f,0.48412293f,0.48412293f,0.48412293f,-0.5229125f,-0.5229125f,-0.5229125f,-0.5229125f} * r212 + V{-0.6614378f,-0.6614378f,-0.6614378f,-0.6614378f,0.30618623f,0.30618623f,0.30618623f,0.30618623f} * r213) + V{0.572822f,0.572822f,0.572822f,0.572822f,0.79549515f,0.79549515f,0.79549515f,0.79549515f} * r214);
    const V r216 = ((V{0.70156074f,0.70156074f,0.70156074f,0.70156074f,0,0,0,0} * r212 + V{0.6846532f,0.6846532f,0.6846532f,0.6846532f,0,0,0,0} * r213) + V{0.19764236f,0.19764236f,0.19764236f,0.19764236f,0,0,0,0} * r214);
    const V r217 = __builtin_shufflevector(r200,r200,4,5,6,7,4,5,6,7);
    const V r218 = __builtin_shufflevector(r202,r202,0,1,2,3,0,1,2,3);
    const V r219 = (V{0,0,0,0,0.5f,0.5f,0.5f,0.5f} * r217 + V{0,0,0,0,-0.8660254f,-0.8660254f,-0.8660254f,-0.8660254f} * r218);
    const V r220 = (V{-0.8660254f,-0.8660254f,-0.8660254f,-0.8660254f,0,0,0,0} * r217 + V{-0.5f,-0.5f,-0.5f,-0.5f,0,0,0,0} * r218);
    const V r221 = __builtin_shufflevector(r204,r204,0,1,2,3,0,1,2,3);
    const V r222 = __builtin_shufflevector(r204,r204,4,5,6,7,4,5,6,7);
    const V r223 = __builtin_shufflevector(r206,r206,0,1,2,3,0,1,2,3);
    const V r224 = ((V{0.125f,0.125f,0.125f,0.125f,-0.40504628f,-0.40504628f,-0.40504628f,-0.40504628f} * r221 + V{-0.40504628f,-0.40504628f,-0.40504628f,-0.40504628f,0.8125f,0.8125f,0.8125f,0.8125f} * r222) + V{0.90571105f,0.90571105f,0.90571105f,0.90571105f,0.41926274f,0.41926274f,0.41926274f,0.41926274f} * r223);
    const V r225 = ((V{0.90571105f,0.90571105f,0.90571105f,0.90571105f,0,0,0,0} * r221 + V{0.41926274f,0.41926274f,0.41926274f,0.41926274f,0,0,0,0} * r222) + V{0.0625f,0.0625f,0.0625f,0.0625f,0,0,0,0} * r223);
    const V r226 = r210 * r9 - r219 * r10;
    const V r227 = r219 * r9 + r210 * r10;
    const V r228 = r211 * r11 - r220 * r12;
    const V r229 = r220 * r11 + r211 * r12;
    const V r230 = r215 * r13 - r224 * r14;
    const V r231 = r224 * r13 + r215 * r14;
    const V r232 = r216 * r15 - r225 * r16;
    const V r233 = r225 * r15 + r216 * r16;
    const V r234 = __builtin_shufflevector(r230,r230,0,1,2,3,0,1,2,3);
    const V r235 = __builtin_shufflevector(r230,r230,4,5,6,7,4,5,6,7);
    const V r236 = __builtin_shufflevector(r232,r232,0,1,2,3,0,1,2,3);
    const V r237 = ((V{0.48412293f,0.48412293f,0.48412293f,0.48412293f,-0.6614378f,-0.6614378f,-0.6614378f,-0.6614378f} * r234 + V{-0.5229125f,-0.5229125f,-0.5229125f,-0.5229125f,0.30618623f,0.30618623f,0.30618623f,0.30618623f} * r235) + V{0.70156074f,0.70156074f,0.70156074f,0.70156074f,0.6846532f,0.6846532f,0.6846532f,0.6846532f} * r236);
    const V r238 = ((V{0.572822f,0.572822f,0.572822f,0.572822f,0,0,0,0} * r234 + V{0.79549515f,0.79549515f,0.79549515f,0.79549515f,0,0,0,0} * r235) + V{0.19764236f,0.19764236f,0.19764236f,0.19764236f,0,0,0,0} * r236);
    const V r239 = __builtin_shufflevector(r226,r226,0,1,2,3,0,1,2,3);
    const V r240 = __builtin_shufflevector(r226,r226,4,5,6,7,4,5,6,7);
    const V r241 = __builtin_shufflevector(r228,r228,0,1,2,3,0,1,2,3);
    const V r242 = ((V{-0.48412293f,-0.48412293f,-0.48412293f,-0.48412293f,0.5229125f,0.5229125f,0.5229125f,0.5229125f} * r239 + V{0.6614378f,0.6614378f,0.6614378f,0.6614378f,-0.30618623f,-0.30618623f,-0.30618623f,-0.30618623f} * r240) + V{-0.572822f,-0.572822f,-0.572822f,-0.572822f,-0.79549515f,-0.79549515f,-0.79549515f,-0.79549515f} * r241);
    const V r243 = ((V{-0.70156074f,-0.70156074f,-0.70156074f,-0.70156074f,0,0,0,0} * r239 + V{-0.6846532f,-0.6846532f,-0.6846532f,-0.6846532f,0,0,0,0} * r240) + V{-0.19764236f,-0.19764236f,-0.19764236f,-0.19764236f,0,0,0,0} * r241);
    const V r244 = __builtin_shufflevector(r227,r227,4,5,6,7,4,5,6,7);
    const V r245 = __builtin_shufflevector(r229,r229,0,1,2,3,0,1,2,3);
    const V r246 = (V{0,0,0,0,0.5f,0.5f,0.5f,0.5f} * r244 + V{0,0,0,0,-0.8660254f,-0.8660254f,-0.8660254f,-0.8660254f} * r245);
    const V r247 = (V{-0.8660254f,-0.8660254f,-0.8660254f,-0.8660254f,0,0,0,0} * r244 + V{-0.5f,-0.5f,-0.5f,-0.5f,0,0,0,0} * r245);
    const V r248 = __builtin_shufflevector(r231,r231,0,1,2,3,0,1,2,3);
    const V r249 = __builtin_shufflevector(r231,r231,4,5,6,7,4,5,6,7);
    const V r250 = __builtin_shufflevector(r233,r233,0,1,2,3,0,1,2,3);
    const V r251 = ((V{0.125f,0.125f,0.125f,0.125f,-0.40504628f,-0.40504628f,-0.40504628f,-0.40504628f} * r248 + V{-0.40504628f,-0.40504628f,-0.40504628f,-0.40504628f,0.8125f,0.8125f,0.8125f,0.8125f} * r249) + V{0.90571105f,0.90571105f,0.90571105f,0.90571105f,0.41926274f,0.41926274f,0.41926274f,0.41926274f} * r250);
    const V r252 = ((V{0.90571105f,0.90571105f,0.90571105f,0.90571105f,0,0,0,0} * r248 + V{0.41926274f,0.41926274f,0.41926274f,0.41926274f,0,0,0,0} * r249) + V{0.0625f,0.0625f,0.0625f,0.0625f,0,0,0,0} * r250);
    const V r253 = r237 * r17 - r246 * r18;
    const V r254 = r246 * r17 + r237 * r18;
    const V r255 = r238 * r19 - r247 * r20;
    const V r256 = r247 * r19 + r238 * r20;
    const V r257 = r242 * r21 - r251 * r22;
    const V r258 = r251 * r21 + r242 * r22;
    const V r259 = r243 * r23 - r252 * r24;
    const V r260 = r252 * r23 + r243 * r24;
    const V r261 = r50 * r1 - r51 * r2;
    const V r262 = r51 * r1 + r50 * r2;
    const V r263 = r52 * r3 - r53 * r4;
    const V r264 = r53 * r3 + r52 * r4;
    const V r265 = r54 * r5 - r55 * r6;
    const V r266 = r55 * r5 + r54 * r6;
    const V r267 = r56 * r7 - r57 * r8;
    const V r268 = r57 * r7 + r56 * r8;
    const V r269 = __builtin_shufflevector(r261,r261,0,1,2,3,0,1,2,3);
    const V r270 = __builtin_shufflevector(r261,r261,4,5,6,7,4,5,6,7);
    const V r271 = __builtin_shufflevector(r263,r263,0,1,2,3,0,1,2,3);
    const V r272 = __builtin_shufflevector(r263,r263,4,5,6,7,4,5,6,7);
    const V r273 = ((V{-0.3125f,-0.3125f,-0.3125f,-0.3125f,0.45285553f,0.45285553f,0.45285553f,0.45285553f} * r269 + V{0.45285553f,0.45285553f,0.45285553f,0.45285553f,-0.53125f,-0.53125f,-0.53125f,-0.53125f} * r270) + (V{-0.49607837f,-0.49607837f,-0.49607837f,-0.49607837f,0.1711633f,0.1711633f,0.1711633f,0.1711633f} * r271 + V{0.67169327f,0.67169327f,0.67169327f,0.67169327f,0.69526863f,0.69526863f,0.69526863f,0.69526863f} * r272));
    const V r274 = ((V{-0.49607837f,-0.49607837f,-0.49607837f,-0.49607837f,0.67169327f,0.67169327f,0.67169327f,0.67169327f} * r269 + V{0.1711633f,0.1711633f,0.1711633f,0.1711633f,0.69526863f,0.69526863f,0.69526863f,0.69526863f} * r270) + (V{0.8125f,0.8125f,0.8125f,0.8125f,0.2538762f,0.2538762f,0.2538762f,0.2538762f} * r271 + V{0.2538762f,0.2538762f,0.2538762f,0.2538762f,0.03125f,0.03125f,0.03125f,0.03125f} * r272));
    const V r275 = __builtin_shufflevector(r265,r265,0,1,2,3,0,1,2,3);
    const V r276 = __builtin_shufflevector(r265,r265,4,5,6,7,4,5,6,7);
    const V r277 = __builtin_shufflevector(r267,r267,0,1,2,3,0,1,2,3);
    const V r278 = ((V{-0.625f,-0.625f,-0.625f,-0.625f,0.59292704f,0.59292704f,0.59292704f,0.59292704f} * r275 + V{0.59292704f,0.59292704f,0.59292704f,0.59292704f,-0.0625f,-0.0625f,-0.0625f,-0.0625f} * r276) + V{-0.5077524f,-0.5077524f,-0.5077524f,-0.5077524f,-0.80282706f,-0.80282706f,-0.80282706f,-0.80282706f} * r277);
    const V r279 = ((V{-0.5077524f,-0.5077524f,-0.5077524f,-0.5077524f,0,0,0,0} * r275 + V{-0.80282706f,-0.80282706f,-0.80282706f,-0.80282706f,0,0,0,0} * r276) + V{-0.3125f,-0.3125f,-0.3125f,-0.3125f,0,0,0,0} * r277);
    const V r280 = __builtin_shufflevector(r266,r266,0,1,2,3,0,1,2,3);
    const V r281 = __builtin_shufflevector(r266,r266,4,5,6,7,4,5,6,7);
    const V r282 = __builtin_shufflevector(r268,r268,0,1,2,3,0,1,2,3);
    const V r283 = ((V{0,0,0,0,0.19764236f,0.19764236f,0.19764236f,0.19764236f} * r280 + V{0,0,0,0,-0.5625f,-0.5625f,-0.5625f,-0.5625f} * r281) + V{0,0,0,0,0.80282706f,0.80282706f,0.80282706f,0.80282706f} * r282);
    const V r284 = ((V{-0.4330127f,-0.4330127f,-0.4330127f,-0.4330127f,0.87945294f,0.87945294f,0.87945294f,0.87945294f} * r280 + V{0.6846532f,0.6846532f,0.6846532f,0.6846532f,0.4635124f,0.4635124f,0.4635124f,0.4635124f} * r281) + V{0.586302f,0.586302f,0.586302f,0.586302f,0.10825317f,0.10825317f,0.10825317f,0.10825317f} * r282);
    const V r285 = __builtin_shufflevector(r262,r262,4,5,6,7,4,5,6,7);
    const V r286 = __builtin_shufflevector(r264,r264,0,1,2,3,0,1,2,3);
    const V r287 = __builtin_shufflevector(r264,r264,4,5,6,7,4,5,6,7);
    const V r288 = ((V{-0.19764236f,-0.19764236f,-0.19764236f,-0.19764236f,0.5625f,0.5625f,0.5625f,0.5625f} * r285 + V{0.4330127f,0.4330127f,0.4330127f,0.4330127f,-0.6846532f,-0.6846532f,-0.6846532f,-0.6846532f} * r286) + V{-0.87945294f,-0.87945294f,-0.87945294f,-0.87945294f,-0.4635124f,-0.4635124f,-0.4635124f,-0.4635124f} * r287);
    const V r289 = ((V{-0.80282706f,-0.80282706f,-0.80282706f,-0.80282706f,0,0,0,0} * r285 + V{-0.586302f,-0.586302f,-0.586302f,-0.586302f,0,0,0,0} * r286) + V{-0.10825317f,-0.10825317f,-0.10825317f,-0.10825317f,0,0,0,0} * r287);
    const V r290 = r273 * r9 - r283 * r10;
    const V r291 = r283 * r9 + r273 * r10;
    const V r292 = r274 * r11 - r284 * r12;
    const V r293 = r284 * r11 + r274 * r12;
    const V r294 = r278 * r13 - r288 * r14;
    const V r295 = r288 * r13 + r278 * r14;
    const V r296 = r279 * r15 - r289 * r16;
    const V r297 = r289 * r15 + r279 * r16;
    const V r298 = __builtin_shufflevector(r290,r290,0,1,2,3,0,1,2,3);
    const V r299 = __builtin_shufflevector(r290,r290,4,5,6,7,4,5,6,7);
    const V r300 = __builtin_shufflevector(r292,r292,0,1,2,3,0,1,2,3);
    const V r301 = __builtin_shufflevector(r292,r292,4,5,6,7,4,5,6,7);
    const V r302 = ((V{-0.3125f,-0.3125f,-0.3125f,-0.3125f,0.45285553f,0.45285553f,0.45285553f,0.45285553f} * r298 + V{0.45285553f,0.45285553f,0.45285553f,0.45285553f,-0.53125f,-0.53125f,-0.53125f,-0.53125f} * r299) + (V{-0.49607837f,-0.49607837f,-0.49607837f,-0.49607837f,0.1711633f,0.1711633f,0.1711633f,0.1711633f} * r300 + V{0.67169327f,0.67169327f,0.67169327f,0.67169327f,0.69526863f,0.69526863f,0.69526863f,0.69526863f} * r301));
    const V r303 = ((V{-0.49607837f,-0.49607837f,-0.49607837f,-0.49607837f,0.67169327f,0.67169327f,0.67169327f,0.67169327f} * r298 + V{0.1711633f,0.1711633f,0.1711633f,0.1711633f,0.69526863f,0.69526863f,0.69526863f,0.69526863f} * r299) + (V{0.8125f,0.8125f,0.8125f,0.8125f,0.2538762f,0.2538762f,0.2538762f,0.2538762f} * r300 + V{0.2538762f,0.2538762f,0.2538762f,0.2538762f,0.03125f,0.03125f,0.03125f,0.03125f} * r301));
    const V r304 = __builtin_shufflevector(r294,r294,0,1,2,3,0,1,2,3);
    const V r305 = __builtin_shufflevector(r294,r294,4,5,6,7,4,5,6,7);
    const V r306 = __builtin_shufflevector(r296,r296,0,1,2,3,0,1,2,3);
    const V r307 = ((V{-0.625f,-0.625f,-0.625f,-0.625f,0.59292704f,0.59292704f,0.59292704f,0.59292704f} * r304 + V{0.59292704f,0.59292704f,0.59292704f,0.59292704f,-0.0625f,-0.0625f,-0.0625f,-0.0625f} * r305) + V{-0.5077524f,-0.5077524f,-0.5077524f,-0.5077524f,-0.80282706f,-0.80282706f,-0.80282706f,-0.80282706f} * r306);
    const V r308 = ((V{-0.5077524f,-0.5077524f,-0.5077524f,-0.5077524f,0,0,0,0} * r304 + V{-0.80282706f,-0.80282706f,-0.80282706f,-0.80282706f,0,0,0,0} * r305) + V{-0.3125f,-0.3125f,-0.3125f,-0.3125f,0,0,0,0} * r306);
    const V r309 = __builtin_shufflevector(r295,r295,0,1,2,3,0,1,2,3);
    const V r310 = __builtin_shufflevector(r295,r295,4,5,6,7,4,5,6,7);
    const V r311 = __builtin_shufflevector(r297,r297,0,1,2,3,0,1,2,3);
    const V r312 = ((V{0,0,0,0,-0.19764236f,-0.19764236f,-0.19764236f,-0.19764236f} * r309 + V{0,0,0,0,0.5625f,0.5625f,0.5625f,0.5625f} * r310) + V{0,0,0,0,-0.80282706f,-0.80282706f,-0.80282706f,-0.80282706f} * r311);
    const V r313 = ((V{0.4330127f,0.4330127f,0.4330127f,0.4330127f,-0.87945294f,-0.87945294f,-0.87945294f,-0.87945294f} * r309 + V{-0.6846532f,-0.6846532f,-0.6846532f,-0.6846532f,-0.4635124f,-0.4635124f,-0.4635124f,-0.4635124f} * r310) + V{-0.586302f,-0.586302f,-0.586302f,-0.586302f,-0.10825317f,-0.10825317f,-0.10825317f,-0.10825317f} * r311);
    const V r314 = __builtin_shufflevector(r291,r291,4,5,6,7,4,5,6,7);
    const V r315 = __builtin_shufflevector(r293,r293,0,1,2,3,0,1,2,3);
    const V r316 = __builtin_shufflevector(r293,r293,4,5,6,7,4,5,6,7);
    const V r317 = ((V{0.19764236f,0.19764236f,0.19764236f,0.19764236f,-0.5625f,-0.5625f,-0.5625f,-0.5625f} * r314 + V{-0.4330127f,-0.4330127f,-0.4330127f,-0.4330127f,0.6846532f,0.6846532f,0.6846532f,0.6846532f} * r315) + V{0.87945294f,0.87945294f,0.87945294f,0.87945294f,0.4635124f,0.4635124f,0.4635124f,0.4635124f} * r316);
    const V r318 = ((V{0.80282706f,0.80282706f,0.80282706f,0.80282706f,0,0,0,0} * r314 + V{0.586302f,0.586302f,0.586302f,0.586302f,0,0,0,0} * r315) + V{0.10825317f,0.10825317f,0.10825317f,0.10825317f,0,0,0,0} * r316);
    const V r319 = r302 * r17 - r312 * r18;
    const V r320 = r312 * r17 + r302 * r18;
    const V r321 = r303 * r19 - r313 * r20;
    const V r322 = r313 * r19 + r303 * r20;
    const V r323 = r307 * r21 - r317 * r22;
    const V r324 = r317 * r21 + r307 * r22;
    const V r325 = r308 * r23 - r318 * r24;
    const V r326 = r318 * r23 + r308 * r24;
    const V r327 = r58 * r1 - r59 * r2;
    const V r328 = r59 * r1 + r58 * r2;
    const V r329 = r60 * r3 - r61 * r4;
    const V r330 = r61 * r3 + r60 * r4;
    const V r331 = r62 * r5 - r63 * r6;
    const V r332 = r63 * r5 + r62 * r6;
    const V r333 = r64 * r7 - r65 * r8;
    const V r334 = r65 * r7 + r64 * r8;
    const V r335 = __builtin_shufflevector(r331,r331,0,1,2,3,0,1,2,3);
    const V r336 = __builtin_shufflevector(r331,r331,4,5,6,7,4,5,6,7);
    const V r337 = __builtin_shufflevector(r333,r333,0,1,2,3,0,1,2,3);
    const V r338 = __builtin_shufflevector(r333,r333,4,5,6,7,4,5,6,7);
    const V r339 = ((V{0.41339865f,0.41339865f,0.41339865f,0.41339865f,-0.5740992f,-0.5740992f,-0.5740992f,-0.5740992f} * r335 + V{-0.42961648f,-0.42961648f,-0.42961648f,-0.42961648f,0.41984466f,0.41984466f,0.41984466f,0.41984466f} * r336) + (V{0.47495887f,0.47495887f,0.47495887f,0.47495887f,-0.07328775f,-0.07328775f,-0.07328775f,-0.07328775f} * r337 + V{-0.64725983f,-0.64725983f,-0.64725983f,-0.64725983f,-0.6991205f,-0.6991205f,-0.6991205f,-0.6991205f} * r338));
    const V r340 = ((V{0.53855276f,0.53855276f,0.53855276f,0.53855276f,-0.45768183f,-0.45768183f,-0.45768183f,-0.45768183f} * r335 + V{0.10364453f,0.10364453f,0.10364453f,0.10364453f,-0.7927282f,-0.7927282f,-0.7927282f,-0.7927282f} * r336) + (V{-0.78125f,-0.78125f,-0.78125f,-0.78125f,-0.3983609f,-0.3983609f,-0.3983609f,-0.3983609f} * r337 + V{-0.298106f,-0.298106f,-0.298106f,-0.298106f,-0.0584634f,-0.0584634f,-0.0584634f,-0.0584634f} * r338));
    const V r341 = __builtin_shufflevector(r327,r327,0,1,2,3,0,1,2,3);
    const V r342 = __builtin_shufflevector(r327,r327,4,5,6,7,4,5,6,7);
    const V r343 = __builtin_shufflevector(r329,r329,0,1,2,3,0,1,2,3);
    const V r344 = __builtin_shufflevector(r329,r329,4,5,6,7,4,5,6,7);
    const V r345 = ((V{-0.41339865f,-0.41339865f,-0.41339865f,-0.41339865f,0.42961648f,0.42961648f,0.42961648f,0.42961648f} * r341 + V{0.5740992f,0.5740992f,0.5740992f,0.5740992f,-0.41984466f,-0.41984466f,-0.41984466f,-0.41984466f} * r342) + (V{-0.53855276f,-0.53855276f,-0.53855276f,-0.53855276f,-0.10364453f,-0.10364453f,-0.10364453f,-0.10364453f} * r343 + V{0.45768183f,0.45768183f,0.45768183f,0.45768183f,0.7927282f,0.7927282f,0.7927282f,0.7927282f} * r344));
    const V r346 = ((V{-0.47495887f,-0.47495887f,-0.47495887f,-0.47495887f,0.64725983f,0.64725983f,0.64725983f,0.64725983f} * r341 + V{0.07328775f,0.07328775f,0.07328775f,0.07328775f,0.6991205f,0.6991205f,0.6991205f,0.6991205f} * r342) + (V{0.78125f,0.78125f,0.78125f,0.78125f,0.298106f,0.298106f,0.298106f,0.298106f} * r343 + V{0.3983609f,0.3983609f,0.3983609f,0.3983609f,0.0584634f,0.0584634f,0.0584634f,0.0584634f} * r344));
    const V r347 = __builtin_shufflevector(r328,r328,4,5,6,7,4,5,6,7);
    const V r348 = __builtin_shufflevector(r330,r330,0,1,2,3,0,1,2,3);
    const V r349 = __builtin_shufflevector(r330,r330,4,5,6,7,4,5,6,7);
    const V r350 = ((V{0,0,0,0,-0.3125f,-0.3125f,-0.3125f,-0.3125f} * r347 + V{0,0,0,0,0.586302f,0.586302f,0.586302f,0.586302f} * r348) + V{0,0,0,0,-0.7473913f,-0.7473913f,-0.7473913f,-0.7473913f} * r349);
    const V r351 = ((V{0.586302f,0.586302f,0.586302f,0.586302f,-0.7473913f,-0.7473913f,-0.7473913f,-0.7473913f} * r347 + V{-0.5f,-0.5f,-0.5f,-0.5f,-0.63737744f,-0.63737744f,-0.63737744f,-0.63737744f} * r348) + V{-0.63737744f,-0.63737744f,-0.63737744f,-0.63737744f,-0.1875f,-0.1875f,-0.1875f,-0.1875f} * r349);
    const V r352 = __builtin_shufflevector(r332,r332,0,1,2,3,0,1,2,3);
    const V r353 = __builtin_shufflevector(r332,r332,4,5,6,7,4,5,6,7);
    const V r354 = __builtin_shufflevector(r334,r334,0,1,2,3,0,1,2,3);
    const V r355 = __builtin_shufflevector(r334,r334,4,5,6,7,4,5,6,7);
    const V r356 = ((V{-0.078125f,-0.078125f,-0.078125f,-0.078125f,0.24356964f,0.24356964f,0.24356964f,0.24356964f} * r352 + V{0.24356964f,0.24356964f,0.24356964f,0.24356964f,-0.609375f,-0.609375f,-0.609375f,-0.609375f} * r353) + (V{-0.44879395f,-0.44879395f,-0.44879395f,-0.44879395f,0.5700449f,0.5700449f,0.5700449f,0.5700449f} * r354 + V{0.8562443f,0.8562443f,0.8562443f,0.8562443f,0.49435288f,0.49435288f,0.49435288f,0.49435288f} * r355));
    const V r357 = ((V{-0.44879395f,-0.44879395f,-0.44879395f,-0.44879395f,0.8562443f,0.8562443f,0.8562443f,0.8562443f} * r352 + V{0.5700449f,0.5700449f,0.5700449f,0.5700449f,0.49435288f,0.49435288f,0.49435288f,0.49435288f} * r353) + (V{0.671875f,0.671875f,0.671875f,0.671875f,0.149053f,0.149053f,0.149053f,0.149053f} * r354 + V{0.149053f,0.149053f,0.149053f,0.149053f,0.015625f,0.015625f,0.015625f,0.015625f} * r355));
    const V r358 = r339 * r9 - r350 * r10;
    const V r359 = r350 * r9 + r339 * r10;
    const V r360 = r340 * r11 - r351 * r12;
    const V r361 = r351 * r11 + r340 * r12;
    const V r362 = r345 * r13 - r356 * r14;
    const V r363 = r356 * r13 + r345 * r14;
    const V r364 = r346 * r15 - r357 * r16;
    const V r365 = r357 * r15 + r346 * r16;
    const V r366 = __builtin_shufflevector(r362,r362,0,1,2,3,0,1,2,3);
    const V r367 = __builtin_shufflevector(r362,r362,4,5,6,7,4,5,6,7);
    const V r368 = __builtin_shufflevector(r364,r364,0,1,2,3,0,1,2,3);
    const V r369 = __builtin_shufflevector(r364,r364,4,5,6,7,4,5,6,7);
    const V r370 = ((V{-0.41339865f,-0.41339865f,-0.41339865f,-0.41339865f,0.5740992f,0.5740992f,0.5740992f,0.5740992f} * r366 + V{0.42961648f,0.42961648f,0.42961648f,0.42961648f,-0.41984466f,-0.41984466f,-0.41984466f,-0.41984466f} * r367) + (V{-0.47495887f,-0.47495887f,-0.47495887f,-0.47495887f,0.07328775f,0.07328775f,0.07328775f,0.07328775f} * r368 + V{0.64725983f,0.64725983f,0.64725983f,0.64725983f,0.6991205f,0.6991205f,0.6991205f,0.6991205f} * r369));
    const V r371 = ((V{-0.53855276f,-0.53855276f,-0.53855276f,-0.53855276f,0.45768183f,0.45768183f,0.45768183f,0.45768183f} * r366 + V{-0.10364453f,-0.10364453f,-0.10364453f,-0.10364453f,0.7927282f,0.7927282f,0.7927282f,0.7927282f} * r367) + (V{0.78125f,0.78125f,0.78125f,0.78125f,0.3983609f,0.3983609f,0.3983609f,0.3983609f} * r368 + V{0.298106f,0.298106f,0.298106f,0.298106f,0.0584634f,0.0584634f,0.0584634f,0.0584634f} * r369));
    const V r372 = __builtin_shufflevector(r358,r358,0,1,2,3,0,1,2,3);
    const V r373 = __builtin_shufflevector(r358,r358,4,5,6,7,4,5,6,7);
    const V r374 = __builtin_shufflevector(r360,r360,0,1,2,3,0,1,2,3);
    const V r375 = __builtin_shufflevector(r360,r360,4,5,6,7,4,5,6,7);
    const V r376 = ((V{0.41339865f,0.41339865f,0.41339865f,0.41339865f,-0.42961648f,-0.42961648f,-0.42961648f,-0.42961648f} * r372 + V{-0.5740992f,-0.5740992f,-0.5740992f,-0.5740992f,0.41984466f,0.41984466f,0.41984466f,0.41984466f} * r373) + (V{0.53855276f,0.53855276f,0.53855276f,0.53855276f,0.10364453f,0.10364453f,0.10364453f,0.10364453f} * r374 + V{-0.45768183f,-0.45768183f,-0.45768183f,-0.45768183f,-0.7927282f,-0.7927282f,-0.7927282f,-0.7927282f} * r375));
    const V r377 = ((V{0.47495887f,0.47495887f,0.47495887f,0.47495887f,-0.64725983f,-0.64725983f,-0.64725983f,-0.64725983f} * r372 + V{-0.07328775f,-0.07328775f,-0.07328775f,-0.07328775f,-0.6991205f,-0.6991205f,-0.6991205f,-0.6991205f} * r373) + (V{-0.78125f,-0.78125f,-0.78125f,-0.78125f,-0.298106f,-0.298106f,-0.298106f,-0.298106f} * r374 + V{-0.3983609f,-0.3983609f,-0.3983609f,-0.3983609f,-0.0584634f,-0.0584634f,-0.0584634f,-0.0584634f} * r375));
    const V r378 = __builtin_shufflevector(r359,r359,4,5,6,7,4,5,6,7);
    const V r379 = __builtin_shufflevector(r361,r361,0,1,2,3,0,1,2,3);
    const V r380 = __builtin_shufflevector(r361,r361,4,5,6,7,4,5,6,7);
    const V r381 = ((V{0,0,0,0,-0.3125f,-0.3125f,-0.3125f,-0.3125f} * r378 + V{0,0,0,0,0.586302f,0.586302f,0.586302f,0.586302f} * r379) + V{0,0,0,0,-0.7473913f,-0.7473913f,-0.7473913f,-0.7473913f} * r380);
    const V r382 = ((V{0.586302f,0.586302f,0.586302f,0.586302f,-0.7473913f,-0.7473913f,-0.7473913f,-0.7473913f} * r378 + V{-0.5f,-0.5f,-0.5f,-0.5f,-0.63737744f,-0.63737744f,-0.63737744f,-0.63737744f} * r379) + V{-0.63737744f,-0.63737744f,-0.63737744f,-0.63737744f,-0.1875f,-0.1875f,-0.1875f,-0.1875f} * r380);
    const V r383 = __builtin_shufflevector(r363,r363,0,1,2,3,0,1,2,3);
    const V r384 = __builtin_shufflevector(r363,r363,4,5,6,7,4,5,6,7);
    const V r385 = __builtin_shufflevector(r365,r365,0,1,2,3,0,1,2,3);
    const V r386 = __builtin_shufflevector(r365,r365,4,5,6,7,4,5,6,7);
    const V r387 = ((V{-0.078125f,-0.078125f,-0.078125f,-0.078125f,0.24356964f,0.24356964f,0.24356964f,0.24356964f} * r383 + V{0.24356964f,0.24356964f,0.24356964f,0.24356964f,-0.609375f,-0.609375f,-0.609375f,-0.609375f} * r384) + (V{-0.44879395f,-0.44879395f,-0.44879395f,-0.44879395f,0.5700449f,0.5700449f,0.5700449f,0.5700449f} * r385 + V{0.8562443f,0.8562443f,0.8562443f,0.8562443f,0.49435288f,0.49435288f,0.49435288f,0.49435288f} * r386));
    const V r388 = ((V{-0.44879395f,-0.44879395f,-0.44879395f,-0.44879395f,0.8562443f,0.8562443f,0.8562443f,0.8562443f} * r383 + V{0.5700449f,0.5700449f,0.5700449f,0.5700449f,0.49435288f,0.49435288f,0.49435288f,0.49435288f} * r384) + (V{0.671875f,0.671875f,0.671875f,0.671875f,0.149053f,0.149053f,0.149053f,0.149053f} * r385 + V{0.149053f,0.149053f,0.149053f,0.149053f,0.015625f,0.015625f,0.015625f,0.015625f} * r386));
    const V r389 = r370 * r17 - r381 * r18;
    const V r390 = r381 * r17 + r370 * r18;
    const V r391 = r371 * r19 - r382 * r20;
    const V r392 = r382 * r19 + r371 * r20;
    const V r393 = r376 * r21 - r387 * r22;
    const V r394 = r387 * r21 + r376 * r22;
    const V r395 = r377 * r23 - r388 * r24;
    const V r396 = r388 * r23 + r377 * r24;
    dst[1] = Rgb(V4(__builtin_shufflevector(r86,r86,0,1,2,3)));
    dst[2] = Rgb(V4(__builtin_shufflevector(r84,r84,0,1,2,3)));
    dst[3] = Rgb(V4(__builtin_shufflevector(r85,r85,0,1,2,3)));
    dst[4] = Rgb(V4(__builtin_shufflevector(r114,r114,4,5,6,7)));
    dst[5] = Rgb(V4(__builtin_shufflevector(r116,r116,0,1,2,3)));
    dst[6] = Rgb(V4(__builtin_shufflevector(r113,r113,0,1,2,3)));
    dst[7] = Rgb(V4(__builtin_shufflevector(r115,r115,0,1,2,3)));
    dst[8] = Rgb(V4(__builtin_shufflevector(r113,r113,4,5,6,7)));
    dst[9] = Rgb(V4(__builtin_shufflevector(r150,r150,4,5,6,7)));
    dst[10] = Rgb(V4(__builtin_shufflevector(r148,r148,4,5,6,7)));
    dst[11] = Rgb(V4(__builtin_shufflevector(r150,r150,0,1,2,3)));
    dst[12] = Rgb(V4(__builtin_shufflevector(r147,r147,0,1,2,3)));
    dst[13] = Rgb(V4(__builtin_shufflevector(r149,r149,0,1,2,3)));
    dst[14] = Rgb(V4(__builtin_shufflevector(r147,r147,4,5,6,7)));
    dst[15] = Rgb(V4(__builtin_shufflevector(r149,r149,4,5,6,7)));
    dst[16] = Rgb(V4(__builtin_shufflevector(r196,r196,0,1,2,3)));
    dst[17] = Rgb(V4(__builtin_shufflevector(r198,r198,4,5,6,7)));
    dst[18] = Rgb(V4(__builtin_shufflevector(r194,r194,4,5,6,7)));
    dst[19] = Rgb(V4(__builtin_shufflevector(r198,r198,0,1,2,3)));
    dst[20] = Rgb(V4(__builtin_shufflevector(r193,r193,0,1,2,3)));
    dst[21] = Rgb(V4(__builtin_shufflevector(r197,r197,0,1,2,3)));
    dst[22] = Rgb(V4(__builtin_shufflevector(r193,r193,4,5,6,7)));
    dst[23] = Rgb(V4(__builtin_shufflevector(r197,r197,4,5,6,7)));
    dst[24] = Rgb(V4(__builtin_shufflevector(r195,r195,0,1,2,3)));
    dst[25] = Rgb(V4(__builtin_shufflevector(r260,r260,0,1,2,3)));
    dst[26] = Rgb(V4(__builtin_shufflevector(r256,r256,0,1,2,3)));
    dst[27] = Rgb(V4(__builtin_shufflevector(r258,r258,4,5,6,7)));
    dst[28] = Rgb(V4(__builtin_shufflevector(r254,r254,4,5,6,7)));
    dst[29] = Rgb(V4(__builtin_shufflevector(r258,r258,0,1,2,3)));
    dst[30] = Rgb(V4(__builtin_shufflevector(r253,r253,0,1,2,3)));
    dst[31] = Rgb(V4(__builtin_shufflevector(r257,r257,0,1,2,3)));
    dst[32] = Rgb(V4(__builtin_shufflevector(r253,r253,4,5,6,7)));
    dst[33] = Rgb(V4(__builtin_shufflevector(r257,r257,4,5,6,7)));
    dst[34] = Rgb(V4(__builtin_shufflevector(r255,r255,0,1,2,3)));
    dst[35] = Rgb(V4(__builtin_shufflevector(r259,r259,0,1,2,3)));
    dst[36] = Rgb(V4(__builtin_shufflevector(r322,r322,4,5,6,7)));
    dst[37] = Rgb(V4(__builtin_shufflevector(r326,r326,0,1,2,3)));
    dst[38] = Rgb(V4(__builtin_shufflevector(r322,r322,0,1,2,3)));
    dst[39] = Rgb(V4(__builtin_shufflevector(r324,r324,4,5,6,7)));
    dst[40] = Rgb(V4(__builtin_shufflevector(r320,r320,4,5,6,7)));
    dst[41] = Rgb(V4(__builtin_shufflevector(r324,r324,0,1,2,3)));
    dst[42] = Rgb(V4(__builtin_shufflevector(r319,r319,0,1,2,3)));
    dst[43] = Rgb(V4(__builtin_shufflevector(r323,r323,0,1,2,3)));
    dst[44] = Rgb(V4(__builtin_shufflevector(r319,r319,4,5,6,7)));
    dst[45] = Rgb(V4(__builtin_shufflevector(r323,r323,4,5,6,7)));
    dst[46] = Rgb(V4(__builtin_shufflevector(r321,r321,0,1,2,3)));
    dst[47] = Rgb(V4(__builtin_shufflevector(r325,r325,0,1,2,3)));
    dst[48] = Rgb(V4(__builtin_shufflevector(r321,r321,4,5,6,7)));
    dst[49] = Rgb(V4(__builtin_shufflevector(r396,r396,4,5,6,7)));
    dst[50] = Rgb(V4(__builtin_shufflevector(r392,r392,4,5,6,7)));
    dst[51] = Rgb(V4(__builtin_shufflevector(r396,r396,0,1,2,3)));
    dst[52] = Rgb(V4(__builtin_shufflevector(r392,r392,0,1,2,3)));
    dst[53] = Rgb(V4(__builtin_shufflevector(r394,r394,4,5,6,7)));
    dst[54] = Rgb(V4(__builtin_shufflevector(r390,r390,4,5,6,7)));
    dst[55] = Rgb(V4(__builtin_shufflevector(r394,r394,0,1,2,3)));
    dst[56] = Rgb(V4(__builtin_shufflevector(r389,r389,0,1,2,3)));
    dst[57] = Rgb(V4(__builtin_shufflevector(r393,r393,0,1,2,3)));
    dst[58] = Rgb(V4(__builtin_shufflevector(r389,r389,4,5,6,7)));
    dst[59] = Rgb(V4(__builtin_shufflevector(r393,r393,4,5,6,7)));
    dst[60] = Rgb(V4(__builtin_shufflevector(r391,r391,0,1,2,3)));
    dst[61] = Rgb(V4(__builtin_shufflevector(r395,r395,0,1,2,3)));
    dst[62] = Rgb(V4(__builtin_shufflevector(r391,r391,4,5,6,7)));
    dst[63] = Rgb(V4(__builtin_shufflevector(r395,r395,4,5,6,7)));
    out[0] = s0r; out[1] = s0g; out[2] = s0b;
    return true;
  }
};
#endif

// One set, q = [4], in/out [64][channels]. Compiled once in the library (an extern instance, as
// the batched shapes), so its speed does not depend on the caller's flags or surroundings.
template <class T>
void sh_rotate_8_single(const T* q, const T* in, T* out, int channels, bool cs) {

  // Its own rotor part, so that only the angles are computed: with the whole rotor part ahead of the
  // branch (every channel path's exports), the compiled instance ran slower (docs/generator-experiments.md).
  if (channels == 1 && sh_rotate_8_lanes<T>::available) {
    T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
    sh_rotate_8_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7);
    sh_rotate_8_lanes<T>::rotate(e_ca, e_sa, e_cb, e_sb, e_cg, e_sg, in, out);
    return;
  }
  T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
  sh_rotate_8_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7);
  // The exact rotation: one channel and RGB with their strides as constants, so the compiler
  // vectorises within the set; the paper's diagonal map got slower that way, so it keeps the
  // run-time stride (docs/generator-experiments.md, "Smaller choices").
  if (channels == 1) {
    sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{in, 1}, Strided<T>{out, 1});
    return;
  }
  if (channels == 3) {
    if (sh_rotate_8_rgb<T>::rotate(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, in, out)) return;
    for (std::size_t ch = 0; ch < 3; ++ch)
      sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{in + ch, 3}, Strided<T>{out + ch, 3});
    return;
  }
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][64][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_8_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(64) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_8_single<T>(q + 4 * s, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_q[4][B];
    staging::load_rows(q + 4 * r0, 4, nb, 4, stage_q);
    if (channels == 1 || channels == 3) {  // one channel or RGB: rotor and coefficient work in one loop
      T stage_in[64 * 3][B], stage_out[64 * 3][B];
      // The counts as constants in each call, so that the inlined transposes unroll.
      if (channels == 1) staging::load_rows(in + r0 * 64, 64, nb, 64, stage_in);
      else staging::load_rows(in + r0 * 192, 192, nb, 192, stage_in);
      T roots[B];
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;  // unused: only the root's argument is kept
        sh_rotate_8_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, RecordRoot<T>{&roots[j]});
      }
      roots_of(roots);
      if (channels == 1) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
          sh_rotate_8_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, GivenRoot<T>{roots[j]});
          sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
        }
      } else {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
          sh_rotate_8_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, GivenRoot<T>{roots[j]});
          sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T, 3>{stage_in + 0, j}, Staged<T, 3>{stage_out + 0, j});
          sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T, 3>{stage_in + 1, j}, Staged<T, 3>{stage_out + 1, j});
          sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T, 3>{stage_in + 2, j}, Staged<T, 3>{stage_out + 2, j});
        }
      }
      if (channels == 1) staging::store_rows(stage_out, 64, out + r0 * 64, 64, nb);
      else staging::store_rows(stage_out, 192, out + r0 * 192, 192, nb);
      continue;
    }
    T stage_rotor[51][B];
    T roots[B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;  // unused: only the root's argument is kept
      sh_rotate_8_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, RecordRoot<T>{&roots[j]});
    }
    roots_of(roots);
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
      sh_rotate_8_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, GivenRoot<T>{roots[j]});
      stage_rotor[0][j] = e_d1_01;
      stage_rotor[1][j] = e_d1_02;
      stage_rotor[2][j] = e_d1_10;
      stage_rotor[3][j] = e_d1_11;
      stage_rotor[4][j] = e_d1_12;
      stage_rotor[5][j] = e_d1_20;
      stage_rotor[6][j] = e_d1_21;
      stage_rotor[7][j] = e_d1_22;
      stage_rotor[8][j] = e_cb;
      stage_rotor[9][j] = e_sb;
      stage_rotor[10][j] = e_sa;
      stage_rotor[11][j] = e_cg;
      stage_rotor[12][j] = e_sg;
      stage_rotor[13][j] = e_bc2;
      stage_rotor[14][j] = e_bs2;
      stage_rotor[15][j] = e_bc3;
      stage_rotor[16][j] = e_bs3;
      stage_rotor[17][j] = e_bc4;
      stage_rotor[18][j] = e_bs4;
      stage_rotor[19][j] = e_bc5;
      stage_rotor[20][j] = e_bs5;
      stage_rotor[21][j] = e_bc6;
      stage_rotor[22][j] = e_bs6;
      stage_rotor[23][j] = e_bc7;
      stage_rotor[24][j] = e_bs7;
      stage_rotor[25][j] = e_gc2;
      stage_rotor[26][j] = e_gs2;
      stage_rotor[27][j] = e_gc3;
      stage_rotor[28][j] = e_gs3;
      stage_rotor[29][j] = e_gc4;
      stage_rotor[30][j] = e_gs4;
      stage_rotor[31][j] = e_gc5;
      stage_rotor[32][j] = e_gs5;
      stage_rotor[33][j] = e_gc6;
      stage_rotor[34][j] = e_gs6;
      stage_rotor[35][j] = e_gc7;
      stage_rotor[36][j] = e_gs7;
      stage_rotor[37][j] = e_d1_00;
      stage_rotor[38][j] = e_ca;
      stage_rotor[39][j] = e_ac2;
      stage_rotor[40][j] = e_as2;
      stage_rotor[41][j] = e_ac3;
      stage_rotor[42][j] = e_as3;
      stage_rotor[43][j] = e_ac4;
      stage_rotor[44][j] = e_as4;
      stage_rotor[45][j] = e_ac5;
      stage_rotor[46][j] = e_as5;
      stage_rotor[47][j] = e_ac6;
      stage_rotor[48][j] = e_as6;
      stage_rotor[49][j] = e_ac7;
      stage_rotor[50][j] = e_as7;
    }
    T stage_in[64 * kMaxStagedChannels][B], stage_out[64 * kMaxStagedChannels][B];
    const int count = 64 * channels;  // whole sets in, whole sets out; column K * channels + ch
    const std::size_t c = std::size_t(channels);
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    for (std::size_t ch = 0; ch < c; ++ch) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01 = stage_rotor[0][j], e_d1_02 = stage_rotor[1][j], e_d1_10 = stage_rotor[2][j], e_d1_11 = stage_rotor[3][j], e_d1_12 = stage_rotor[4][j], e_d1_20 = stage_rotor[5][j], e_d1_21 = stage_rotor[6][j], e_d1_22 = stage_rotor[7][j], e_cb = stage_rotor[8][j], e_sb = stage_rotor[9][j], e_sa = stage_rotor[10][j], e_cg = stage_rotor[11][j], e_sg = stage_rotor[12][j], e_bc2 = stage_rotor[13][j], e_bs2 = stage_rotor[14][j], e_bc3 = stage_rotor[15][j], e_bs3 = stage_rotor[16][j], e_bc4 = stage_rotor[17][j], e_bs4 = stage_rotor[18][j], e_bc5 = stage_rotor[19][j], e_bs5 = stage_rotor[20][j], e_bc6 = stage_rotor[21][j], e_bs6 = stage_rotor[22][j], e_bc7 = stage_rotor[23][j], e_bs7 = stage_rotor[24][j], e_gc2 = stage_rotor[25][j], e_gs2 = stage_rotor[26][j], e_gc3 = stage_rotor[27][j], e_gs3 = stage_rotor[28][j], e_gc4 = stage_rotor[29][j], e_gs4 = stage_rotor[30][j], e_gc5 = stage_rotor[31][j], e_gs5 = stage_rotor[32][j], e_gc6 = stage_rotor[33][j], e_gs6 = stage_rotor[34][j], e_gc7 = stage_rotor[35][j], e_gs7 = stage_rotor[36][j], e_d1_00 = stage_rotor[37][j], e_ca = stage_rotor[38][j], e_ac2 = stage_rotor[39][j], e_as2 = stage_rotor[40][j], e_ac3 = stage_rotor[41][j], e_as3 = stage_rotor[42][j], e_ac4 = stage_rotor[43][j], e_as4 = stage_rotor[44][j], e_ac5 = stage_rotor[45][j], e_as5 = stage_rotor[46][j], e_ac6 = stage_rotor[47][j], e_as6 = stage_rotor[48][j], e_ac7 = stage_rotor[49][j], e_as7 = stage_rotor[50][j];
        sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][64][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_8_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(64) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_8_single<T>(q, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
  sh_rotate_8_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7);
  const std::size_t c = std::size_t(channels);
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_in[64 * kMaxStagedChannels][B], stage_out[64 * kMaxStagedChannels][B];
    const int count = 64 * channels;  // column K * channels + ch; the rotor part is loop-invariant
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j)
        sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
    } else if (channels == 3) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T, 3>{stage_in + ch, j}, Staged<T, 3>{stage_out + ch, j});
      }
    } else {
      for (std::size_t ch = 0; ch < c; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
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
void sh_rotate_8_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  // Every loop runs exactly B sets, so the band body is compiled once per loop, not once per
  // remainder version (docs/generator.md, pitfall 9): whole blocks straight from the caller's
  // arrays, a last partial block copied into B-wide arrays first (its last set repeated).
  constexpr std::size_t B = sizeof(T) == 8 ? 4 * kBlock : kBlock;
  const std::size_t c = std::size_t(channels), rows = std::size_t(64) * c;
  std::vector<T> part;  // the partial block: rotors [4][B], coefficients in [rows][B], out [rows][B]
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    const T* qb = q + r0;
    const T* ib = in + r0;
    T* ob = out + r0;
    std::size_t bld = ld;
    if (nb < B) {
      part.resize((4 + 2 * rows) * B);
      T* pq = part.data();
      for (std::size_t j = 0; j < B; ++j) {
        const std::size_t s = r0 + std::min(j, nb - 1);
        for (std::size_t r = 0; r < 4; ++r) pq[r * B + j] = q[r * ld + s];
        for (std::size_t r = 0; r < rows; ++r) pq[(4 + r) * B + j] = in[r * ld + s];
      }
      qb = pq;
      ib = pq + 4 * B;
      ob = pq + (4 + rows) * B;
      bld = B;
    }
    const std::size_t cld = c * bld;
    T roots[B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;  // unused: only the root's argument is kept
      sh_rotate_8_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, RecordRoot<T>{&roots[j]});
    }
    roots_of(roots);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
        sh_rotate_8_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, GivenRoot<T>{roots[j]});
        sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{ib + j, bld}, Strided<T>{ob + j, bld});
      }
    } else if (channels == 3) {  // RGB: the rotor part once, then the three channels, in one loop
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
        sh_rotate_8_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, GivenRoot<T>{roots[j]});
        sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{ib + 0 * bld + j, cld}, Strided<T>{ob + 0 * bld + j, cld});
        sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{ib + 1 * bld + j, cld}, Strided<T>{ob + 1 * bld + j, cld});
        sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{ib + 2 * bld + j, cld}, Strided<T>{ob + 2 * bld + j, cld});
      }
    } else {
      T stage_rotor[51][B];
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7;
        sh_rotate_8_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, GivenRoot<T>{roots[j]});
        stage_rotor[0][j] = e_d1_01;
        stage_rotor[1][j] = e_d1_02;
        stage_rotor[2][j] = e_d1_10;
        stage_rotor[3][j] = e_d1_11;
        stage_rotor[4][j] = e_d1_12;
        stage_rotor[5][j] = e_d1_20;
        stage_rotor[6][j] = e_d1_21;
        stage_rotor[7][j] = e_d1_22;
        stage_rotor[8][j] = e_cb;
        stage_rotor[9][j] = e_sb;
        stage_rotor[10][j] = e_sa;
        stage_rotor[11][j] = e_cg;
        stage_rotor[12][j] = e_sg;
        stage_rotor[13][j] = e_bc2;
        stage_rotor[14][j] = e_bs2;
        stage_rotor[15][j] = e_bc3;
        stage_rotor[16][j] = e_bs3;
        stage_rotor[17][j] = e_bc4;
        stage_rotor[18][j] = e_bs4;
        stage_rotor[19][j] = e_bc5;
        stage_rotor[20][j] = e_bs5;
        stage_rotor[21][j] = e_bc6;
        stage_rotor[22][j] = e_bs6;
        stage_rotor[23][j] = e_bc7;
        stage_rotor[24][j] = e_bs7;
        stage_rotor[25][j] = e_gc2;
        stage_rotor[26][j] = e_gs2;
        stage_rotor[27][j] = e_gc3;
        stage_rotor[28][j] = e_gs3;
        stage_rotor[29][j] = e_gc4;
        stage_rotor[30][j] = e_gs4;
        stage_rotor[31][j] = e_gc5;
        stage_rotor[32][j] = e_gs5;
        stage_rotor[33][j] = e_gc6;
        stage_rotor[34][j] = e_gs6;
        stage_rotor[35][j] = e_gc7;
        stage_rotor[36][j] = e_gs7;
        stage_rotor[37][j] = e_d1_00;
        stage_rotor[38][j] = e_ca;
        stage_rotor[39][j] = e_ac2;
        stage_rotor[40][j] = e_as2;
        stage_rotor[41][j] = e_ac3;
        stage_rotor[42][j] = e_as3;
        stage_rotor[43][j] = e_ac4;
        stage_rotor[44][j] = e_as4;
        stage_rotor[45][j] = e_ac5;
        stage_rotor[46][j] = e_as5;
        stage_rotor[47][j] = e_ac6;
        stage_rotor[48][j] = e_as6;
        stage_rotor[49][j] = e_ac7;
        stage_rotor[50][j] = e_as7;
      }
      for (std::size_t ch = 0; ch < c; ++ch) {
        const T* ci = ib + ch * bld;
        T* co = ob + ch * bld;
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01 = stage_rotor[0][j], e_d1_02 = stage_rotor[1][j], e_d1_10 = stage_rotor[2][j], e_d1_11 = stage_rotor[3][j], e_d1_12 = stage_rotor[4][j], e_d1_20 = stage_rotor[5][j], e_d1_21 = stage_rotor[6][j], e_d1_22 = stage_rotor[7][j], e_cb = stage_rotor[8][j], e_sb = stage_rotor[9][j], e_sa = stage_rotor[10][j], e_cg = stage_rotor[11][j], e_sg = stage_rotor[12][j], e_bc2 = stage_rotor[13][j], e_bs2 = stage_rotor[14][j], e_bc3 = stage_rotor[15][j], e_bs3 = stage_rotor[16][j], e_bc4 = stage_rotor[17][j], e_bs4 = stage_rotor[18][j], e_bc5 = stage_rotor[19][j], e_bs5 = stage_rotor[20][j], e_bc6 = stage_rotor[21][j], e_bs6 = stage_rotor[22][j], e_bc7 = stage_rotor[23][j], e_bs7 = stage_rotor[24][j], e_gc2 = stage_rotor[25][j], e_gs2 = stage_rotor[26][j], e_gc3 = stage_rotor[27][j], e_gs3 = stage_rotor[28][j], e_gc4 = stage_rotor[29][j], e_gs4 = stage_rotor[30][j], e_gc5 = stage_rotor[31][j], e_gs5 = stage_rotor[32][j], e_gc6 = stage_rotor[33][j], e_gs6 = stage_rotor[34][j], e_gc7 = stage_rotor[35][j], e_gs7 = stage_rotor[36][j], e_d1_00 = stage_rotor[37][j], e_ca = stage_rotor[38][j], e_ac2 = stage_rotor[39][j], e_as2 = stage_rotor[40][j], e_ac3 = stage_rotor[41][j], e_as3 = stage_rotor[42][j], e_ac4 = stage_rotor[43][j], e_as4 = stage_rotor[44][j], e_ac5 = stage_rotor[45][j], e_as5 = stage_rotor[46][j], e_ac6 = stage_rotor[47][j], e_as6 = stage_rotor[48][j], e_ac7 = stage_rotor[49][j], e_as7 = stage_rotor[50][j];
          sh_rotate_8_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_bc7, e_bs7, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_gc7, e_gs7, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, e_ac7, e_as7, Strided<const T>{ci + j, cld}, Strided<T>{co + j, cld});
        }
      }
    }
    if (nb < B)
      for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t j = 0; j < nb; ++j) out[r * ld + r0 + j] = ob[r * B + j];
  }
}

}  // namespace detail

// Exact rotation of 8 band(s) (64 coefficients) by the rotor q = (w, x, y, z):
// rotates the function, g(s) = f(R^-1 s). q need not be unit (normalised by |q|^2).
// Band 1: the rotor sandwich; bands l >= 2: zyz factorisation from the rotor.
// The shapes (layouts as documented on detail::sh_rotate_8_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_8(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_8_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_8_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_8_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_8_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_8_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_8_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_8_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_8_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_8_single<T>(const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_8_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_8_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_8_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_8_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_8_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
