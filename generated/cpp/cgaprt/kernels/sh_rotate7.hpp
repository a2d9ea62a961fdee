// generated from specs/sh_rotate.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:bc19a37e0bd069de
// regenerate: cgaprt-gen specs/sh_rotate.cga --out generated
// Exact SH rotation from a rotor (specs/sh_rotate.cga, generator/families/rotation/exact.py).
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

// The rotor part: 163 operations; its 45 results are what the per-channel part needs.
template <class T, class Root = StdRoot>
CGAPRT_KERNEL_INLINE void sh_rotate_7_setup(T R_w, T R_x, T R_y, T R_z, T& d1_01_out, T& d1_02_out, T& d1_10_out, T& d1_11_out, T& d1_12_out, T& d1_20_out, T& d1_21_out, T& d1_22_out, T& cb_out, T& sb_out, T& sa_out, T& cg_out, T& sg_out, T& bc2_out, T& bs2_out, T& bc3_out, T& bs3_out, T& bc4_out, T& bs4_out, T& bc5_out, T& bs5_out, T& bc6_out, T& bs6_out, T& gc2_out, T& gs2_out, T& gc3_out, T& gs3_out, T& gc4_out, T& gs4_out, T& gc5_out, T& gs5_out, T& gc6_out, T& gs6_out, T& d1_00_out, T& ca_out, T& ac2_out, T& as2_out, T& ac3_out, T& as3_out, T& ac4_out, T& as4_out, T& ac5_out, T& as5_out, T& ac6_out, T& as6_out, Root root = Root()) {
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
}

// The rotor part where it runs once (single set, one rotor for many sets): 165 operations with
// a shorter dependent chain (the square root and two divisions side by side); same results.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_7_setup_once(T R_w, T R_x, T R_y, T R_z, T& d1_01_out, T& d1_02_out, T& d1_10_out, T& d1_11_out, T& d1_12_out, T& d1_20_out, T& d1_21_out, T& d1_22_out, T& cb_out, T& sb_out, T& sa_out, T& cg_out, T& sg_out, T& bc2_out, T& bs2_out, T& bc3_out, T& bs3_out, T& bc4_out, T& bs4_out, T& bc5_out, T& bs5_out, T& bc6_out, T& bs6_out, T& gc2_out, T& gs2_out, T& gc3_out, T& gs3_out, T& gc4_out, T& gs4_out, T& gc5_out, T& gs5_out, T& gc6_out, T& gs6_out, T& d1_00_out, T& ca_out, T& ac2_out, T& as2_out, T& ac3_out, T& as3_out, T& ac4_out, T& as4_out, T& ac5_out, T& as5_out, T& ac6_out, T& as6_out) {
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
}

// The per-channel part, written once for every shape: 737 operations. Reads in[0..49) and
// writes out[0..49) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_7_apply(T d1_01, T d1_02, T d1_10, T d1_11, T d1_12, T d1_20, T d1_21, T d1_22, T cb, T sb, T sa, T cg, T sg, T bc2, T bs2, T bc3, T bs3, T bc4, T bs4, T bc5, T bs5, T bc6, T bs6, T gc2, T gs2, T gc3, T gs3, T gc4, T gs4, T gc5, T gs5, T gc6, T gs6, T d1_00, T ca, T ac2, T as2, T ac3, T as3, T ac4, T as4, T ac5, T as5, T ac6, T as6, In in, Out out) {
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
}

// The Condon-Shortley variant C D(R) C, C = diag((-1)^m), is itself a rotation: C = D(Z) for Z the
// half turn about z, so C D(R) C = D(Z R Z), the rotor (w, -x, -y, z). One body serves both
// conventions; cs only negates two rotor components (a sign flip, no multiply in the latency chain).
// The single set, one channel, in lane vectors: SIMD within the set (generator/families/
// rotation/lanes.py: bands >= 1 as Z Y90^T Z Y90 Z, no shuffle across 128-bit halves in the
// constant stages), for float (in double, 4 lanes, it was slower than the scalar form; RGB stays
// scalar too, see there). Per set: 24 scalar operations and 127 vector multiply-adds, 94 lane
// shuffles, 9 loads and 7 stores of 8 lanes (the cos/sin(m t) vectors t included), against the
// 737 scalar operations of _apply. `available` is false where there is no lane form (double,
// or no vector extension): the scalar path runs.
template <class T>
struct sh_rotate_7_lanes {
  static constexpr bool available = false;
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <>
struct sh_rotate_7_lanes<float> {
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
    const V b1_2 = __builtin_shufflevector(w1, w1, 2, 3, 2, 2, 2, 1, 2, 2);
    const V b2_9 = __builtin_shufflevector(w8, w8, 5, 6, 7, 5, 5, 4, 3, 5);
    const V b3_16 = __builtin_shufflevector(w15, w15, 4, 5, 6, 7, 4, 3, 2, 1);
    const V b4_23 = __builtin_shufflevector(w22, w22, 3, 5, 7, 3, 4, 6, 3, 3);
    const V b4_25 = __builtin_shufflevector(w24, w24, 7, 5, 3, 7, 6, 4, 7, 7);
    const V b5_39 = __builtin_shufflevector(w38, w38, 2, 4, 6, 2, 3, 5, 7, 2);
    const V b5_41 = __builtin_shufflevector(w40, w40, 7, 5, 3, 7, 6, 4, 2, 7);
    const V b6_55 = __builtin_shufflevector(w54, w54, 1, 3, 5, 7, 2, 4, 6, 1);
    const V b6_57 = __builtin_shufflevector(w56, w56, 7, 5, 3, 1, 6, 4, 2, 7);
    const V b1_3 = b1_2 * t[2] + __builtin_shufflevector(b1_2, b1_2, 4, 5, 6, 7, 0, 1, 2, 3) * t[3];
    const V b2_10 = b2_9 * t[2] + __builtin_shufflevector(b2_9, b2_9, 4, 5, 6, 7, 0, 1, 2, 3) * t[3];
    const V b3_17 = b3_16 * t[2] + __builtin_shufflevector(b3_16, b3_16, 4, 5, 6, 7, 0, 1, 2, 3) * t[3];
    const V b4_26 = b4_23 * t[0] - b4_25 * t[1];
    const V b4_27 = b4_25 * t[0] + b4_23 * t[1];
    const V b5_42 = b5_39 * t[0] - b5_41 * t[1];
    const V b5_43 = b5_41 * t[0] + b5_39 * t[1];
    const V b6_58 = b6_55 * t[0] - b6_57 * t[1];
    const V b6_59 = b6_57 * t[0] + b6_55 * t[1];
    const V b1_4 = V{T(-1.f), T(1.f), T(0), T(0), T(0), T(1.f), T(0), T(0)} * __builtin_shufflevector(b1_3, b1_3, 1, 0, 2, 3, 4, 5, 6, 7);
    const V b2_11 = (V{T(-0.5f), T(-1.f), T(0.5f), T(0), T(0), T(-1.f), T(1.f), T(0)} * __builtin_shufflevector(b2_10, b2_10, 0, 1, 2, 3, 4, 6, 5, 7) + V{T(0.8660254f), T(0), T(0.8660254f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b2_10, b2_10, 2, 1, 0, 3, 4, 5, 6, 7));
    const V b3_18 = (V{T(0.61237246f), T(-0.61237246f), T(-0.7905694f), T(0.7905694f), T(0), T(-0.25f), T(-1.f), T(0.25f)} * __builtin_shufflevector(b3_17, b3_17, 1, 0, 1, 0, 4, 5, 6, 7) + V{T(-0.7905694f), T(0.7905694f), T(-0.61237246f), T(0.61237246f), T(0), T(0.96824586f), T(0), T(0.96824586f)} * __builtin_shufflevector(b3_17, b3_17, 3, 2, 3, 2, 4, 7, 6, 5));
    const V b4_28 = ((V{T(0.375f), T(0.5f), T(0.125f), T(0), T(0.75f), T(-0.75f), T(0), T(0)} * b4_26 + V{T(-0.559017f), T(-0.559017f), T(0.73951f), T(0), T(-0.6614378f), T(-0.6614378f), T(0), T(0)} * __builtin_shufflevector(b4_26, b4_26, 1, 0, 0, 3, 5, 4, 6, 7)) + V{T(0.73951f), T(0.6614378f), T(0.6614378f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b4_26, b4_26, 2, 2, 1, 3, 4, 5, 6, 7));
    const V b4_29 = __builtin_shufflevector(b4_27, b4_27, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_44 = __builtin_shufflevector(b5_42, b5_42, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_46 = ((V{T(0), T(0.5f), T(-0.5f), T(0), T(0.125f), T(0.8125f), T(0.0625f), T(0)} * b5_43 + V{T(0), T(-0.8660254f), T(-0.8660254f), T(0), T(-0.40504628f), T(-0.40504628f), T(0.90571105f), T(0)} * __builtin_shufflevector(b5_43, b5_43, 0, 2, 1, 3, 5, 4, 4, 7)) + V{T(0), T(0), T(0), T(0), T(0.90571105f), T(0.41926274f), T(0.41926274f), T(0)} * __builtin_shufflevector(b5_43, b5_43, 0, 1, 2, 3, 6, 6, 5, 7));
    const V b6_60 = ((V{T(-0.3125f), T(-0.53125f), T(0.8125f), T(0.03125f), T(-0.625f), T(-0.0625f), T(-0.3125f), T(0)} * b6_58 + V{T(0.45285553f), T(0.45285553f), T(-0.49607837f), T(0.67169327f), T(0.59292704f), T(0.59292704f), T(-0.5077524f), T(0)} * __builtin_shufflevector(b6_58, b6_58, 1, 0, 0, 0, 5, 4, 4, 7)) + (V{T(-0.49607837f), T(0.1711633f), T(0.1711633f), T(0.69526863f), T(-0.5077524f), T(-0.80282706f), T(-0.80282706f), T(0)} * __builtin_shufflevector(b6_58, b6_58, 2, 2, 1, 1, 6, 6, 5, 7) + V{T(0.67169327f), T(0.69526863f), T(0.2538762f), T(0.2538762f), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b6_58, b6_58, 3, 3, 3, 2, 4, 5, 6, 7)));
    const V b6_61 = __builtin_shufflevector(b6_59, b6_59, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b1_5 = b1_4 * t[6] + __builtin_shufflevector(b1_4, b1_4, 4, 5, 6, 7, 0, 1, 2, 3) * t[7];
    const V b2_12 = b2_11 * t[6] + __builtin_shufflevector(b2_11, b2_11, 4, 5, 6, 7, 0, 1, 2, 3) * t[7];
    const V b3_19 = b3_18 * t[6] + __builtin_shufflevector(b3_18, b3_18, 4, 5, 6, 7, 0, 1, 2, 3) * t[7];
    const V b4_30 = (V{T(0), T(0.9354144f), T(0.9354144f), T(0), T(0.35355338f), T(-0.9354144f), T(0), T(0)} * __builtin_shufflevector(b4_29, b4_29, 0, 1, 0, 3, 5, 5, 6, 7) + V{T(0), T(-0.35355338f), T(0.35355338f), T(0), T(-0.9354144f), T(-0.35355338f), T(0), T(0)} * __builtin_shufflevector(b4_29, b4_29, 0, 0, 1, 3, 6, 6, 6, 7));
    const V b5_45 = ((V{T(-0.48412293f), T(-0.30618623f), T(-0.19764236f), T(0), T(0.48412293f), T(0.30618623f), T(0.19764236f), T(0)} * b5_44 + V{T(0.5229125f), T(0.6614378f), T(-0.572822f), T(0), T(-0.6614378f), T(-0.5229125f), T(0.70156074f), T(0)} * __builtin_shufflevector(b5_44, b5_44, 1, 0, 0, 3, 5, 4, 4, 7)) + V{T(-0.70156074f), T(-0.6846532f), T(-0.79549515f), T(0), T(0.572822f), T(0.79549515f), T(0.6846532f), T(0)} * __builtin_shufflevector(b5_44, b5_44, 2, 2, 1, 3, 6, 6, 5, 7));
    const V b6_62 = ((V{T(0), T(-0.5625f), T(0.586302f), T(0.87945294f), T(-0.19764236f), T(0.5625f), T(-0.586302f), T(0)} * __builtin_shufflevector(b6_61, b6_61, 0, 1, 2, 0, 5, 5, 6, 7) + V{T(0), T(0.19764236f), T(-0.4330127f), T(0.4635124f), T(0.4330127f), T(-0.6846532f), T(-0.80282706f), T(0)} * __builtin_shufflevector(b6_61, b6_61, 0, 0, 0, 1, 6, 6, 5, 7)) + V{T(0), T(0.80282706f), T(0.6846532f), T(0.10825317f), T(-0.87945294f), T(-0.4635124f), T(-0.10825317f), T(0)} * __builtin_shufflevector(b6_61, b6_61, 0, 2, 1, 2, 7, 7, 7, 7));
    const V b1_6 = V{T(1.f), T(-1.f), T(0), T(0), T(0), T(1.f), T(0), T(0)} * __builtin_shufflevector(b1_5, b1_5, 1, 0, 2, 3, 4, 5, 6, 7);
    const V b2_13 = (V{T(-0.5f), T(-1.f), T(0.5f), T(0), T(0), T(1.f), T(-1.f), T(0)} * __builtin_shufflevector(b2_12, b2_12, 0, 1, 2, 3, 4, 6, 5, 7) + V{T(0.8660254f), T(0), T(0.8660254f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b2_12, b2_12, 2, 1, 0, 3, 4, 5, 6, 7));
    const V b3_20 = (V{T(-0.61237246f), T(0.61237246f), T(0.7905694f), T(-0.7905694f), T(0), T(-0.25f), T(-1.f), T(0.25f)} * __builtin_shufflevector(b3_19, b3_19, 1, 0, 1, 0, 4, 5, 6, 7) + V{T(0.7905694f), T(-0.7905694f), T(0.61237246f), T(-0.61237246f), T(0), T(0.96824586f), T(0), T(0.96824586f)} * __builtin_shufflevector(b3_19, b3_19, 3, 2, 3, 2, 4, 7, 6, 5));
    const V b4_31 = b4_28 * t[4] - b4_30 * t[5];
    const V b4_32 = b4_30 * t[4] + b4_28 * t[5];
    const V b5_47 = b5_45 * t[4] - b5_46 * t[5];
    const V b5_48 = b5_46 * t[4] + b5_45 * t[5];
    const V b6_63 = b6_60 * t[4] - b6_62 * t[5];
    const V b6_64 = b6_62 * t[4] + b6_60 * t[5];
    const V b1_7 = b1_6 * t[10] + __builtin_shufflevector(b1_6, b1_6, 4, 5, 6, 7, 0, 1, 2, 3) * t[11];
    const V b2_14 = b2_13 * t[10] + __builtin_shufflevector(b2_13, b2_13, 4, 5, 6, 7, 0, 1, 2, 3) * t[11];
    const V b3_21 = b3_20 * t[10] + __builtin_shufflevector(b3_20, b3_20, 4, 5, 6, 7, 0, 1, 2, 3) * t[11];
    const V b4_33 = ((V{T(0.375f), T(0.5f), T(0.125f), T(0), T(0.75f), T(-0.75f), T(0), T(0)} * b4_31 + V{T(-0.559017f), T(-0.559017f), T(0.73951f), T(0), T(-0.6614378f), T(-0.6614378f), T(0), T(0)} * __builtin_shufflevector(b4_31, b4_31, 1, 0, 0, 3, 5, 4, 6, 7)) + V{T(0.73951f), T(0.6614378f), T(0.6614378f), T(0), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b4_31, b4_31, 2, 2, 1, 3, 4, 5, 6, 7));
    const V b4_34 = __builtin_shufflevector(b4_32, b4_32, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_49 = __builtin_shufflevector(b5_47, b5_47, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b5_51 = ((V{T(0), T(0.5f), T(-0.5f), T(0), T(0.125f), T(0.8125f), T(0.0625f), T(0)} * b5_48 + V{T(0), T(-0.8660254f), T(-0.8660254f), T(0), T(-0.40504628f), T(-0.40504628f), T(0.90571105f), T(0)} * __builtin_shufflevector(b5_48, b5_48, 0, 2, 1, 3, 5, 4, 4, 7)) + V{T(0), T(0), T(0), T(0), T(0.90571105f), T(0.41926274f), T(0.41926274f), T(0)} * __builtin_shufflevector(b5_48, b5_48, 0, 1, 2, 3, 6, 6, 5, 7));
    const V b6_65 = ((V{T(-0.3125f), T(-0.53125f), T(0.8125f), T(0.03125f), T(-0.625f), T(-0.0625f), T(-0.3125f), T(0)} * b6_63 + V{T(0.45285553f), T(0.45285553f), T(-0.49607837f), T(0.67169327f), T(0.59292704f), T(0.59292704f), T(-0.5077524f), T(0)} * __builtin_shufflevector(b6_63, b6_63, 1, 0, 0, 0, 5, 4, 4, 7)) + (V{T(-0.49607837f), T(0.1711633f), T(0.1711633f), T(0.69526863f), T(-0.5077524f), T(-0.80282706f), T(-0.80282706f), T(0)} * __builtin_shufflevector(b6_63, b6_63, 2, 2, 1, 1, 6, 6, 5, 7) + V{T(0.67169327f), T(0.69526863f), T(0.2538762f), T(0.2538762f), T(0), T(0), T(0), T(0)} * __builtin_shufflevector(b6_63, b6_63, 3, 3, 3, 2, 4, 5, 6, 7)));
    const V b6_66 = __builtin_shufflevector(b6_64, b6_64, 4, 5, 6, 7, 0, 1, 2, 3);
    const V b4_35 = (V{T(0), T(-0.9354144f), T(-0.9354144f), T(0), T(-0.35355338f), T(0.9354144f), T(0), T(0)} * __builtin_shufflevector(b4_34, b4_34, 0, 1, 0, 3, 5, 5, 6, 7) + V{T(0), T(0.35355338f), T(-0.35355338f), T(0), T(0.9354144f), T(0.35355338f), T(0), T(0)} * __builtin_shufflevector(b4_34, b4_34, 0, 0, 1, 3, 6, 6, 6, 7));
    const V b5_50 = ((V{T(0.48412293f), T(0.30618623f), T(0.19764236f), T(0), T(-0.48412293f), T(-0.30618623f), T(-0.19764236f), T(0)} * b5_49 + V{T(-0.5229125f), T(-0.6614378f), T(0.572822f), T(0), T(0.6614378f), T(0.5229125f), T(-0.70156074f), T(0)} * __builtin_shufflevector(b5_49, b5_49, 1, 0, 0, 3, 5, 4, 4, 7)) + V{T(0.70156074f), T(0.6846532f), T(0.79549515f), T(0), T(-0.572822f), T(-0.79549515f), T(-0.6846532f), T(0)} * __builtin_shufflevector(b5_49, b5_49, 2, 2, 1, 3, 6, 6, 5, 7));
    const V b6_67 = ((V{T(0), T(0.5625f), T(-0.586302f), T(-0.87945294f), T(0.19764236f), T(-0.5625f), T(0.586302f), T(0)} * __builtin_shufflevector(b6_66, b6_66, 0, 1, 2, 0, 5, 5, 6, 7) + V{T(0), T(-0.19764236f), T(0.4330127f), T(-0.4635124f), T(-0.4330127f), T(0.6846532f), T(0.80282706f), T(0)} * __builtin_shufflevector(b6_66, b6_66, 0, 0, 0, 1, 6, 6, 5, 7)) + V{T(0), T(-0.80282706f), T(-0.6846532f), T(-0.10825317f), T(0.87945294f), T(0.4635124f), T(0.10825317f), T(0)} * __builtin_shufflevector(b6_66, b6_66, 0, 2, 1, 2, 7, 7, 7, 7));
    const V b4_36 = b4_33 * t[8] - b4_35 * t[9];
    const V b4_37 = b4_35 * t[8] + b4_33 * t[9];
    const V b5_52 = b5_50 * t[8] - b5_51 * t[9];
    const V b5_53 = b5_51 * t[8] + b5_50 * t[9];
    const V b6_68 = b6_65 * t[8] - b6_67 * t[9];
    const V b6_69 = b6_67 * t[8] + b6_65 * t[9];
    const V o70 = __builtin_shufflevector(b1_7, b2_14, 5, 5, 0, 1, 14, 13, 8, 9);
    lanes_store(dst + 0, o70);
    const V o71 = __builtin_shufflevector(b2_14, b3_21, 2, 15, 14, 13, 8, 9, 10, 11);
    lanes_store(dst + 8, o71);
    const V o72 = __builtin_shufflevector(b4_37, b4_36, 2, 5, 1, 4, 8, 12, 9, 13);
    lanes_store(dst + 16, o72);
    const V o73 = __builtin_shufflevector(b4_36, b5_53, 2, 14, 10, 13, 9, 12, 0, 0);
    const V o74 = __builtin_shufflevector(o73, b5_52, 0, 1, 2, 3, 4, 5, 8, 12);
    lanes_store(dst + 24, o74);
    const V o75 = __builtin_shufflevector(b5_52, b6_69, 1, 5, 2, 6, 11, 14, 10, 13);
    lanes_store(dst + 32, o75);
    const V o76 = __builtin_shufflevector(b6_69, b6_68, 1, 4, 8, 12, 9, 13, 10, 14);
    lanes_store(dst + 40, o76);
    const V o77 = __builtin_shufflevector(b6_69, b6_68, 4, 8, 12, 9, 13, 10, 14, 11);
    lanes_store(dst + 41, o77);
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
struct sh_rotate_7_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_LANE_VECTORS
template <>
struct sh_rotate_7_rgb<float> {
  static CGAPRT_KERNEL_INLINE bool rotate(float e_d1_01, float e_d1_02, float e_d1_10, float e_d1_11, float e_d1_12, float e_d1_20, float e_d1_21, float e_d1_22, float e_cb, float e_sb, float e_sa, float e_cg, float e_sg, float e_bc2, float e_bs2, float e_bc3, float e_bs3, float e_bc4, float e_bs4, float e_bc5, float e_bs5, float e_bc6, float e_bs6, float e_gc2, float e_gs2, float e_gc3, float e_gs3, float e_gc4, float e_gs4, float e_gc5, float e_gs5, float e_gc6, float e_gs6, float e_d1_00, float e_ca, float e_ac2, float e_as2, float e_ac3, float e_as3, float e_ac4, float e_as4, float e_ac5, float e_as5, float e_ac6, float e_as6, const float* in, float* out) {
    sh_rotate_7_apply<Rgb>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, RgbIn<49>{in}, RgbOut<49>{out});
    return true;
  }
};
#endif

// One set, q = [4], in/out [49][channels]. Compiled once in the library (an extern instance, as
// the batched shapes), so its speed does not depend on the caller's flags or surroundings.
template <class T>
void sh_rotate_7_single(const T* q, const T* in, T* out, int channels, bool cs) {

  // Its own rotor part, so that only the angles are computed: with the whole rotor part ahead of the
  // branch (every channel path's exports), the compiled instance ran slower (docs/generator-experiments.md).
  if (channels == 1 && sh_rotate_7_lanes<T>::available) {
    T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
    sh_rotate_7_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6);
    sh_rotate_7_lanes<T>::rotate(e_ca, e_sa, e_cb, e_sb, e_cg, e_sg, in, out);
    return;
  }
  T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
  sh_rotate_7_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6);
  // The exact rotation: one channel and RGB with their strides as constants, so the compiler
  // vectorises within the set; the paper's diagonal map got slower that way, so it keeps the
  // run-time stride (docs/generator-experiments.md, "Smaller choices").
  if (channels == 1) {
    sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{in, 1}, Strided<T>{out, 1});
    return;
  }
  if (channels == 3) {
    if (sh_rotate_7_rgb<T>::rotate(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, in, out)) return;
    for (std::size_t ch = 0; ch < 3; ++ch)
      sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{in + ch, 3}, Strided<T>{out + ch, 3});
    return;
  }
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][49][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_7_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(49) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_7_single<T>(q + 4 * s, in + s * stride, out + s * stride, channels, cs);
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
      T roots[B];
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;  // unused: only the root's argument is kept
        sh_rotate_7_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, RecordRoot<T>{&roots[j]});
      }
      roots_of(roots);
      if (channels == 1) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
          sh_rotate_7_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, GivenRoot<T>{roots[j]});
          sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
        }
      } else {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
          sh_rotate_7_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, GivenRoot<T>{roots[j]});
          sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T, 3>{stage_in + 0, j}, Staged<T, 3>{stage_out + 0, j});
          sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T, 3>{stage_in + 1, j}, Staged<T, 3>{stage_out + 1, j});
          sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T, 3>{stage_in + 2, j}, Staged<T, 3>{stage_out + 2, j});
        }
      }
      if (channels == 1) staging::store_rows(stage_out, 49, out + r0 * 49, 49, nb);
      else staging::store_rows(stage_out, 147, out + r0 * 147, 147, nb);
      continue;
    }
    T stage_rotor[45][B];
    T roots[B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;  // unused: only the root's argument is kept
      sh_rotate_7_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, RecordRoot<T>{&roots[j]});
    }
    roots_of(roots);
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
      sh_rotate_7_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, GivenRoot<T>{roots[j]});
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
      stage_rotor[23][j] = e_gc2;
      stage_rotor[24][j] = e_gs2;
      stage_rotor[25][j] = e_gc3;
      stage_rotor[26][j] = e_gs3;
      stage_rotor[27][j] = e_gc4;
      stage_rotor[28][j] = e_gs4;
      stage_rotor[29][j] = e_gc5;
      stage_rotor[30][j] = e_gs5;
      stage_rotor[31][j] = e_gc6;
      stage_rotor[32][j] = e_gs6;
      stage_rotor[33][j] = e_d1_00;
      stage_rotor[34][j] = e_ca;
      stage_rotor[35][j] = e_ac2;
      stage_rotor[36][j] = e_as2;
      stage_rotor[37][j] = e_ac3;
      stage_rotor[38][j] = e_as3;
      stage_rotor[39][j] = e_ac4;
      stage_rotor[40][j] = e_as4;
      stage_rotor[41][j] = e_ac5;
      stage_rotor[42][j] = e_as5;
      stage_rotor[43][j] = e_ac6;
      stage_rotor[44][j] = e_as6;
    }
    T stage_in[49 * kMaxStagedChannels][B], stage_out[49 * kMaxStagedChannels][B];
    const int count = 49 * channels;  // whole sets in, whole sets out; column K * channels + ch
    const std::size_t c = std::size_t(channels);
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    for (std::size_t ch = 0; ch < c; ++ch) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01 = stage_rotor[0][j], e_d1_02 = stage_rotor[1][j], e_d1_10 = stage_rotor[2][j], e_d1_11 = stage_rotor[3][j], e_d1_12 = stage_rotor[4][j], e_d1_20 = stage_rotor[5][j], e_d1_21 = stage_rotor[6][j], e_d1_22 = stage_rotor[7][j], e_cb = stage_rotor[8][j], e_sb = stage_rotor[9][j], e_sa = stage_rotor[10][j], e_cg = stage_rotor[11][j], e_sg = stage_rotor[12][j], e_bc2 = stage_rotor[13][j], e_bs2 = stage_rotor[14][j], e_bc3 = stage_rotor[15][j], e_bs3 = stage_rotor[16][j], e_bc4 = stage_rotor[17][j], e_bs4 = stage_rotor[18][j], e_bc5 = stage_rotor[19][j], e_bs5 = stage_rotor[20][j], e_bc6 = stage_rotor[21][j], e_bs6 = stage_rotor[22][j], e_gc2 = stage_rotor[23][j], e_gs2 = stage_rotor[24][j], e_gc3 = stage_rotor[25][j], e_gs3 = stage_rotor[26][j], e_gc4 = stage_rotor[27][j], e_gs4 = stage_rotor[28][j], e_gc5 = stage_rotor[29][j], e_gs5 = stage_rotor[30][j], e_gc6 = stage_rotor[31][j], e_gs6 = stage_rotor[32][j], e_d1_00 = stage_rotor[33][j], e_ca = stage_rotor[34][j], e_ac2 = stage_rotor[35][j], e_as2 = stage_rotor[36][j], e_ac3 = stage_rotor[37][j], e_as3 = stage_rotor[38][j], e_ac4 = stage_rotor[39][j], e_as4 = stage_rotor[40][j], e_ac5 = stage_rotor[41][j], e_as5 = stage_rotor[42][j], e_ac6 = stage_rotor[43][j], e_as6 = stage_rotor[44][j];
        sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][49][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_7_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(49) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_7_single<T>(q, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
  sh_rotate_7_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6);
  const std::size_t c = std::size_t(channels);
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_in[49 * kMaxStagedChannels][B], stage_out[49 * kMaxStagedChannels][B];
    const int count = 49 * channels;  // column K * channels + ch; the rotor part is loop-invariant
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j)
        sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
    } else if (channels == 3) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T, 3>{stage_in + ch, j}, Staged<T, 3>{stage_out + ch, j});
      }
    } else {
      for (std::size_t ch = 0; ch < c; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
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
void sh_rotate_7_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  // Every loop runs exactly B sets, so the band body is compiled once per loop, not once per
  // remainder version (docs/generator.md, pitfall 9): whole blocks straight from the caller's
  // arrays, a last partial block copied into B-wide arrays first (its last set repeated).
  constexpr std::size_t B = sizeof(T) == 8 ? 4 * kBlock : kBlock;
  const std::size_t c = std::size_t(channels), rows = std::size_t(49) * c;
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
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;  // unused: only the root's argument is kept
      sh_rotate_7_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, RecordRoot<T>{&roots[j]});
    }
    roots_of(roots);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
        sh_rotate_7_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, GivenRoot<T>{roots[j]});
        sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{ib + j, bld}, Strided<T>{ob + j, bld});
      }
    } else if (channels == 3) {  // RGB: the rotor part once, then the three channels, in one loop
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
        sh_rotate_7_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, GivenRoot<T>{roots[j]});
        sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{ib + 0 * bld + j, cld}, Strided<T>{ob + 0 * bld + j, cld});
        sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{ib + 1 * bld + j, cld}, Strided<T>{ob + 1 * bld + j, cld});
        sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{ib + 2 * bld + j, cld}, Strided<T>{ob + 2 * bld + j, cld});
      }
    } else {
      T stage_rotor[45][B];
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6;
        sh_rotate_7_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, GivenRoot<T>{roots[j]});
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
        stage_rotor[23][j] = e_gc2;
        stage_rotor[24][j] = e_gs2;
        stage_rotor[25][j] = e_gc3;
        stage_rotor[26][j] = e_gs3;
        stage_rotor[27][j] = e_gc4;
        stage_rotor[28][j] = e_gs4;
        stage_rotor[29][j] = e_gc5;
        stage_rotor[30][j] = e_gs5;
        stage_rotor[31][j] = e_gc6;
        stage_rotor[32][j] = e_gs6;
        stage_rotor[33][j] = e_d1_00;
        stage_rotor[34][j] = e_ca;
        stage_rotor[35][j] = e_ac2;
        stage_rotor[36][j] = e_as2;
        stage_rotor[37][j] = e_ac3;
        stage_rotor[38][j] = e_as3;
        stage_rotor[39][j] = e_ac4;
        stage_rotor[40][j] = e_as4;
        stage_rotor[41][j] = e_ac5;
        stage_rotor[42][j] = e_as5;
        stage_rotor[43][j] = e_ac6;
        stage_rotor[44][j] = e_as6;
      }
      for (std::size_t ch = 0; ch < c; ++ch) {
        const T* ci = ib + ch * bld;
        T* co = ob + ch * bld;
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01 = stage_rotor[0][j], e_d1_02 = stage_rotor[1][j], e_d1_10 = stage_rotor[2][j], e_d1_11 = stage_rotor[3][j], e_d1_12 = stage_rotor[4][j], e_d1_20 = stage_rotor[5][j], e_d1_21 = stage_rotor[6][j], e_d1_22 = stage_rotor[7][j], e_cb = stage_rotor[8][j], e_sb = stage_rotor[9][j], e_sa = stage_rotor[10][j], e_cg = stage_rotor[11][j], e_sg = stage_rotor[12][j], e_bc2 = stage_rotor[13][j], e_bs2 = stage_rotor[14][j], e_bc3 = stage_rotor[15][j], e_bs3 = stage_rotor[16][j], e_bc4 = stage_rotor[17][j], e_bs4 = stage_rotor[18][j], e_bc5 = stage_rotor[19][j], e_bs5 = stage_rotor[20][j], e_bc6 = stage_rotor[21][j], e_bs6 = stage_rotor[22][j], e_gc2 = stage_rotor[23][j], e_gs2 = stage_rotor[24][j], e_gc3 = stage_rotor[25][j], e_gs3 = stage_rotor[26][j], e_gc4 = stage_rotor[27][j], e_gs4 = stage_rotor[28][j], e_gc5 = stage_rotor[29][j], e_gs5 = stage_rotor[30][j], e_gc6 = stage_rotor[31][j], e_gs6 = stage_rotor[32][j], e_d1_00 = stage_rotor[33][j], e_ca = stage_rotor[34][j], e_ac2 = stage_rotor[35][j], e_as2 = stage_rotor[36][j], e_ac3 = stage_rotor[37][j], e_as3 = stage_rotor[38][j], e_ac4 = stage_rotor[39][j], e_as4 = stage_rotor[40][j], e_ac5 = stage_rotor[41][j], e_as5 = stage_rotor[42][j], e_ac6 = stage_rotor[43][j], e_as6 = stage_rotor[44][j];
          sh_rotate_7_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_bc5, e_bs5, e_bc6, e_bs6, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_gc5, e_gs5, e_gc6, e_gs6, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, e_ac5, e_as5, e_ac6, e_as6, Strided<const T>{ci + j, cld}, Strided<T>{co + j, cld});
        }
      }
    }
    if (nb < B)
      for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t j = 0; j < nb; ++j) out[r * ld + r0 + j] = ob[r * B + j];
  }
}

}  // namespace detail

// Exact rotation of 7 band(s) (49 coefficients) by the rotor q = (w, x, y, z):
// rotates the function, g(s) = f(R^-1 s). q need not be unit (normalised by |q|^2).
// Band 1: the rotor sandwich; bands l >= 2: zyz factorisation from the rotor.
// The shapes (layouts as documented on detail::sh_rotate_7_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_7(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_7_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_7_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_7_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_7_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_7_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_7_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_7_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_7_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_7_single<T>(const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_7_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_7_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_7_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_7_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_7_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
