// generated from specs/sh_rotate.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:bc19a37e0bd069de
// regenerate: cgaprt-gen specs/sh_rotate.cga --out generated
// Exact SH rotation from a rotor (specs/sh_rotate.cga, generator/families/rotation/exact.py).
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

// The rotor part: 130 operations; its 33 results are what the per-channel part needs.
template <class T, class Root = StdRoot>
CGAPRT_KERNEL_INLINE void sh_rotate_5_setup(T R_w, T R_x, T R_y, T R_z, T& d1_01_out, T& d1_02_out, T& d1_10_out, T& d1_11_out, T& d1_12_out, T& d1_20_out, T& d1_21_out, T& d1_22_out, T& cb_out, T& sb_out, T& sa_out, T& cg_out, T& sg_out, T& bc2_out, T& bs2_out, T& bc3_out, T& bs3_out, T& bc4_out, T& bs4_out, T& gc2_out, T& gs2_out, T& gc3_out, T& gs3_out, T& gc4_out, T& gs4_out, T& d1_00_out, T& ca_out, T& ac2_out, T& as2_out, T& ac3_out, T& as3_out, T& ac4_out, T& as4_out, Root root = Root()) {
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
  const T gc2 = cg * cg - sg * sg;
  const T gs2 = T(2.0) * cg * sg;
  const T gc3 = cg * gc2 - gs2 * sg;
  const T gs3 = cg * gs2 + gc2 * sg;
  const T gc4 = gc2 * gc2 - gs2 * gs2;
  const T gs4 = T(2.0) * gc2 * gs2;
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
  gc2_out = gc2;
  gs2_out = gs2;
  gc3_out = gc3;
  gs3_out = gs3;
  gc4_out = gc4;
  gs4_out = gs4;
  d1_00_out = d1_00;
  ca_out = ca;
  ac2_out = ac2;
  as2_out = as2;
  ac3_out = ac3;
  as3_out = as3;
  ac4_out = ac4;
  as4_out = as4;
}

// The rotor part where it runs once (single set, one rotor for many sets): 132 operations with
// a shorter dependent chain (the square root and two divisions side by side); same results.
template <class T>
CGAPRT_KERNEL_INLINE void sh_rotate_5_setup_once(T R_w, T R_x, T R_y, T R_z, T& d1_01_out, T& d1_02_out, T& d1_10_out, T& d1_11_out, T& d1_12_out, T& d1_20_out, T& d1_21_out, T& d1_22_out, T& cb_out, T& sb_out, T& sa_out, T& cg_out, T& sg_out, T& bc2_out, T& bs2_out, T& bc3_out, T& bs3_out, T& bc4_out, T& bs4_out, T& gc2_out, T& gs2_out, T& gc3_out, T& gs3_out, T& gc4_out, T& gs4_out, T& d1_00_out, T& ca_out, T& ac2_out, T& as2_out, T& ac3_out, T& as3_out, T& ac4_out, T& as4_out) {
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
  const T gc2 = cg * cg - sg * sg;
  const T gs2 = T(2.0) * cg * sg;
  const T gc3 = cg * gc2 - gs2 * sg;
  const T gs3 = cg * gs2 + gc2 * sg;
  const T gc4 = gc2 * gc2 - gs2 * gs2;
  const T gs4 = T(2.0) * gc2 * gs2;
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
  gc2_out = gc2;
  gs2_out = gs2;
  gc3_out = gc3;
  gs3_out = gs3;
  gc4_out = gc4;
  gs4_out = gs4;
  d1_00_out = d1_00;
  ca_out = ca;
  ac2_out = ac2;
  as2_out = as2;
  ac3_out = ac3;
  as3_out = as3;
  ac4_out = ac4;
  as4_out = as4;
}

// The per-channel part, written once for every shape: 291 operations. Reads in[0..25) and
// writes out[0..25) through accessors (detail/common.hpp), all reads before any write.
template <class T, class In, class Out>
CGAPRT_KERNEL_INLINE void sh_rotate_5_apply(T d1_01, T d1_02, T d1_10, T d1_11, T d1_12, T d1_20, T d1_21, T d1_22, T cb, T sb, T sa, T cg, T sg, T bc2, T bs2, T bc3, T bs3, T bc4, T bs4, T gc2, T gs2, T gc3, T gs3, T gc4, T gs4, T d1_00, T ca, T ac2, T as2, T ac3, T as3, T ac4, T as4, In in, Out out) {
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
}

// The Condon-Shortley variant C D(R) C, C = diag((-1)^m), is itself a rotation: C = D(Z) for Z the
// half turn about z, so C D(R) C = D(Z R Z), the rotor (w, -x, -y, z). One body serves both
// conventions; cs only negates two rotor components (a sign flip, no multiply in the latency chain).
// The float single set, one channel, re-evaluated at 16 fixed points (generator/families/
// rotation/points.py): 138 vector operations, 65 broadcasts, 4 stores. rotate() returns false
// where there is no such form (double, or no vector extension): the zyz path runs.
template <class T>
struct sh_rotate_5_points {
  static constexpr bool available = false;
  static CGAPRT_KERNEL_INLINE bool rotate(const T*, bool, const T*, T*) { return false; }
};
#if CGAPRT_WIDE_LANES
template <>
struct sh_rotate_5_points<float> {
  static constexpr bool available = true;
  typedef float T;
  typedef LaneVector<T, 8>::type V;
  // q = (w, x, y, z), cs negating x and y; in may equal out: every read comes before the stores.
  static CGAPRT_KERNEL_INLINE bool rotate(const T* q, bool cs, const T* in, T* out) {
    const T c0 = in[0];
    const V R_w = (q[0] - V{}), R_x = cs ? -(q[1] - V{}) : (q[1] - V{}), R_y = cs ? -(q[2] - V{}) : (q[2] - V{}), R_z = (q[3] - V{});
    const V n2 = R_w * R_w + R_x * R_x + R_y * R_y + R_z * R_z, inv = T(1) / n2;
    const V r2 = n2 * n2, r4 = r2 * r2;
    const V m00 = R_w * R_w + R_x * R_x - R_y * R_y - R_z * R_z, m01 = -(T(2.0) * R_w * R_z) + T(2.0) * R_x * R_y, m02 = T(2.0) * R_w * R_y + T(2.0) * R_x * R_z;
    const V m10 = T(2.0) * R_w * R_z + T(2.0) * R_x * R_y, m11 = R_w * R_w - R_x * R_x + R_y * R_y - R_z * R_z, m12 = -(T(2.0) * R_w * R_x) + T(2.0) * R_y * R_z;
    const V m20 = -(T(2.0) * R_w * R_y) + T(2.0) * R_x * R_z, m21 = T(2.0) * R_w * R_x + T(2.0) * R_y * R_z, m22 = R_w * R_w - R_x * R_x - R_y * R_y + R_z * R_z;
    const V inv2 = inv * inv;
    const V inv3 = inv2 * inv;
    const V inv4 = inv3 * inv;
    const V ex0 = V{T(-0.7611922f), T(0.20381616f), T(0.9168736f), T(-0.4898262f), T(0.53747284f), T(0.16076021f), T(-0.73465526f), T(-0.9981787f)}, ey0 = V{T(-0.6480062f), T(-0.97651196f), T(-0.046122026f), T(-0.20856927f), T(-0.35954365f), T(0.759386f), T(0.57669204f), T(0.0510809f)}, ez0 = V{T(0.025969021f), T(-0.069881454f), T(-0.39650422f), T(-0.8465041f), T(0.7627918f), T(0.6304673f), T(0.3573625f), T(0.032093473f)};
    const V qx0 = ex0 * m00 + ey0 * m10 + ez0 * m20, qy0 = ex0 * m01 + ey0 * m11 + ez0 * m21, qz0 = ex0 * m02 + ey0 * m12 + ez0 * m22;
    const V c2_0 = qx0 * qx0 - qy0 * qy0, s2_0 = qy0 * qx0 + qx0 * qy0;
    const V c3_0 = qx0 * c2_0 - qy0 * s2_0, s3_0 = qy0 * c2_0 + qx0 * s2_0;
    const V c4_0 = c2_0 * c2_0 - s2_0 * s2_0, s4_0 = s2_0 * c2_0 + c2_0 * s2_0;
    const V qzz0 = qz0 * qz0;
    const V g1_0 = inv * (T(0.48860252f) * qz0 * (in[2] - V{}) + T(0.48860252f) * (qx0 * (in[3] - V{}) + qy0 * (in[1] - V{})));
    const V g2_0 = inv2 * (((T(0.9461747f) * qzz0 + T(-0.31539157f) * r2) * (in[6] - V{}) + T(1.0925485f) * qz0 * (qx0 * (in[7] - V{}) + qy0 * (in[5] - V{}))) + T(0.54627424f) * (c2_0 * (in[8] - V{}) + s2_0 * (in[4] - V{})));
    const V g3_0 = inv3 * (((T(1.8658817f) * qzz0 + T(-1.119529f) * r2) * qz0 * (in[12] - V{}) + (T(2.285229f) * qzz0 + T(-0.4570458f) * r2) * (qx0 * (in[13] - V{}) + qy0 * (in[11] - V{}))) + (T(1.4453057f) * qz0 * (c2_0 * (in[14] - V{}) + s2_0 * (in[10] - V{})) + T(0.5900436f) * (c3_0 * (in[15] - V{}) + s3_0 * (in[9] - V{}))));
    const V g4_0 = inv4 * (((((T(3.7024941f) * qzz0 + T(-3.1735663f) * r2) * qzz0 + T(0.31735665f) * r4) * (in[20] - V{}) + (T(4.683326f) * qzz0 + T(-2.0071397f) * r2) * qz0 * (qx0 * (in[21] - V{}) + qy0 * (in[19] - V{}))) + (T(3.3116114f) * qzz0 + T(-0.47308734f) * r2) * (c2_0 * (in[22] - V{}) + s2_0 * (in[18] - V{}))) + (T(1.7701308f) * qz0 * (c3_0 * (in[23] - V{}) + s3_0 * (in[17] - V{})) + T(0.6258357f) * (c4_0 * (in[24] - V{}) + s4_0 * (in[16] - V{}))));
    const V ex1 = V{T(-0.87218994f), T(0.5186108f), T(-0.43192253f), T(-0.12846607f), T(0.72829527f), T(0.20200433f), T(0.045313872f), T(-0.8856048f)}, ey1 = V{T(0.48147106f), T(-0.8530404f), T(0.7450505f), T(-0.99089015f), T(-0.38644227f), T(0.6817103f), T(-0.44190726f), T(0.39050996f)}, ez1 = V{T(0.08643088f), T(0.058008164f), T(-0.5082742f), T(0.040412925f), T(-0.5659049f), T(0.7031823f), T(0.8959155f), T(-0.25140828f)};
    const V qx1 = ex1 * m00 + ey1 * m10 + ez1 * m20, qy1 = ex1 * m01 + ey1 * m11 + ez1 * m21, qz1 = ex1 * m02 + ey1 * m12 + ez1 * m22;
    const V c2_1 = qx1 * qx1 - qy1 * qy1, s2_1 = qy1 * qx1 + qx1 * qy1;
    const V c3_1 = qx1 * c2_1 - qy1 * s2_1, s3_1 = qy1 * c2_1 + qx1 * s2_1;
    const V c4_1 = c2_1 * c2_1 - s2_1 * s2_1, s4_1 = s2_1 * c2_1 + c2_1 * s2_1;
    const V qzz1 = qz1 * qz1;
    const V g4_1 = inv4 * (((((T(3.7024941f) * qzz1 + T(-3.1735663f) * r2) * qzz1 + T(0.31735665f) * r4) * (in[20] - V{}) + (T(4.683326f) * qzz1 + T(-2.0071397f) * r2) * qz1 * (qx1 * (in[21] - V{}) + qy1 * (in[19] - V{}))) + (T(3.3116114f) * qzz1 + T(-0.47308734f) * r2) * (c2_1 * (in[22] - V{}) + s2_1 * (in[18] - V{}))) + (T(1.7701308f) * qz1 * (c3_1 * (in[23] - V{}) + s3_1 * (in[17] - V{})) + T(0.6258357f) * (c4_1 * (in[24] - V{}) + s4_1 * (in[16] - V{}))));
    const V g1_0lo = __builtin_shufflevector(g1_0, g1_0, 0, 1, 2, 3, 0, 1, 2, 3);
    const V b1_0 = __builtin_shufflevector(g1_0lo, g1_0lo, 0, 0, 0, 0, 4, 4, 4, 4);
    const V b1_1 = __builtin_shufflevector(g1_0lo, g1_0lo, 1, 1, 1, 1, 5, 5, 5, 5);
    const V b1_2 = __builtin_shufflevector(g1_0lo, g1_0lo, 2, 2, 2, 2, 6, 6, 6, 6);
    const V g2_0lo = __builtin_shufflevector(g2_0, g2_0, 0, 1, 2, 3, 0, 1, 2, 3);
    const V b2_0 = __builtin_shufflevector(g2_0lo, g2_0lo, 0, 0, 0, 0, 4, 4, 4, 4);
    const V b2_1 = __builtin_shufflevector(g2_0lo, g2_0lo, 1, 1, 1, 1, 5, 5, 5, 5);
    const V b2_2 = __builtin_shufflevector(g2_0lo, g2_0lo, 2, 2, 2, 2, 6, 6, 6, 6);
    const V b2_3 = __builtin_shufflevector(g2_0lo, g2_0lo, 3, 3, 3, 3, 7, 7, 7, 7);
    const V g2_0hi = __builtin_shufflevector(g2_0, g2_0, 4, 5, 6, 7, 4, 5, 6, 7);
    const V b2_4 = __builtin_shufflevector(g2_0hi, g2_0hi, 0, 0, 0, 0, 4, 4, 4, 4);
    const V g3_0lo = __builtin_shufflevector(g3_0, g3_0, 0, 1, 2, 3, 0, 1, 2, 3);
    const V b3_0 = __builtin_shufflevector(g3_0lo, g3_0lo, 0, 0, 0, 0, 4, 4, 4, 4);
    const V b3_1 = __builtin_shufflevector(g3_0lo, g3_0lo, 1, 1, 1, 1, 5, 5, 5, 5);
    const V b3_2 = __builtin_shufflevector(g3_0lo, g3_0lo, 2, 2, 2, 2, 6, 6, 6, 6);
    const V b3_3 = __builtin_shufflevector(g3_0lo, g3_0lo, 3, 3, 3, 3, 7, 7, 7, 7);
    const V g3_0hi = __builtin_shufflevector(g3_0, g3_0, 4, 5, 6, 7, 4, 5, 6, 7);
    const V b3_4 = __builtin_shufflevector(g3_0hi, g3_0hi, 0, 0, 0, 0, 4, 4, 4, 4);
    const V b3_5 = __builtin_shufflevector(g3_0hi, g3_0hi, 1, 1, 1, 1, 5, 5, 5, 5);
    const V b3_6 = __builtin_shufflevector(g3_0hi, g3_0hi, 2, 2, 2, 2, 6, 6, 6, 6);
    const V g4_0lo = __builtin_shufflevector(g4_0, g4_0, 0, 1, 2, 3, 0, 1, 2, 3);
    const V b4_0 = __builtin_shufflevector(g4_0lo, g4_0lo, 0, 0, 0, 0, 4, 4, 4, 4);
    const V b4_1 = __builtin_shufflevector(g4_0lo, g4_0lo, 1, 1, 1, 1, 5, 5, 5, 5);
    const V b4_2 = __builtin_shufflevector(g4_0lo, g4_0lo, 2, 2, 2, 2, 6, 6, 6, 6);
    const V b4_3 = __builtin_shufflevector(g4_0lo, g4_0lo, 3, 3, 3, 3, 7, 7, 7, 7);
    const V g4_0hi = __builtin_shufflevector(g4_0, g4_0, 4, 5, 6, 7, 4, 5, 6, 7);
    const V b4_4 = __builtin_shufflevector(g4_0hi, g4_0hi, 0, 0, 0, 0, 4, 4, 4, 4);
    const V b4_5 = __builtin_shufflevector(g4_0hi, g4_0hi, 1, 1, 1, 1, 5, 5, 5, 5);
    const V b4_6 = __builtin_shufflevector(g4_0hi, g4_0hi, 2, 2, 2, 2, 6, 6, 6, 6);
    const V b4_7 = __builtin_shufflevector(g4_0hi, g4_0hi, 3, 3, 3, 3, 7, 7, 7, 7);
    const V g4_1lo = __builtin_shufflevector(g4_1, g4_1, 0, 1, 2, 3, 0, 1, 2, 3);
    const V b4_8 = __builtin_shufflevector(g4_1lo, g4_1lo, 0, 0, 0, 0, 4, 4, 4, 4);
    const V o0 = (((V{T(-0.12232134f), T(-6.473078f), T(-2.8054516f), 0, 0, 0, 0, 0} * b1_0 + V{T(-2.0312402f), T(4.597579f), T(1.8860556f), 0, 0, 0, 0, 0} * b1_1) + (V{T(0.3499823f), T(-6.395993f), T(-0.5161487f), 0, 0, 0, 0, 0} * b1_2 + V{0, 0, 0, T(0.9733993f), T(-0.28980428f), T(-1.4464515f), T(0.9455414f), T(0.40450034f)} * b2_0)) + ((V{0, 0, 0, T(-1.3590496f), T(1.4950966f), T(-2.4443011f), T(1.5872738f), T(0.28483248f)} * b2_1 + V{0, 0, 0, T(-1.4067765f), T(1.3440843f), T(-1.9867654f), T(0.8845025f), T(2.0267634f)} * b2_2) + (V{0, 0, 0, T(-0.45678452f), T(2.4697576f), T(-0.76398194f), T(1.6443955f), T(0.9941296f)} * b2_3 + V{0, 0, 0, T(-0.78574526f), T(-1.2680132f), T(-1.1437305f), T(1.4544947f), T(0.8211749f)} * b2_4)));
    const V o1 = ((((V{T(-1.0323887f), T(-0.9501299f), T(1.5156716f), T(-0.028596215f), T(-0.4459651f), T(0.79475003f), T(0.7083707f), 0} * b3_0 + V{T(0.053186968f), T(-1.5237008f), T(1.536369f), T(1.1379918f), T(-0.32505837f), T(-0.0005341445f), T(-0.7347374f), 0} * b3_1) + (V{T(0.32150102f), T(-0.5206249f), T(0.08797282f), T(1.1579868f), T(0.15830594f), T(-0.9882852f), T(0.45825654f), 0} * b3_2 + V{T(-0.80242866f), T(-1.4300213f), T(0.5345431f), T(0.056324262f), T(-1.216152f), T(-0.023359386f), T(-0.2809957f), 0} * b3_3)) + ((V{T(-0.3938011f), T(-1.4741672f), T(-0.15806493f), T(0.96375716f), T(0.7574738f), T(-0.5877099f), T(-1.0747286f), 0} * b3_4 + V{T(0.11802392f), T(0.34666646f), T(-0.07662637f), T(-0.8377904f), T(0.6858341f), T(-1.2514415f), T(-0.6066326f), 0} * b3_5) + (V{T(0.8548904f), T(-0.13465789f), T(0.08871969f), T(-1.1660119f), T(0.25577676f), T(-0.09290213f), T(0.9416535f), 0} * b3_6 + V{0, 0, 0, 0, 0, 0, 0, T(0.94801354f)} * b4_0))) + (((V{0, 0, 0, 0, 0, 0, 0, T(0.71585035f)} * b4_1 + V{0, 0, 0, 0, 0, 0, 0, T(0.065215014f)} * b4_2) + (V{0, 0, 0, 0, 0, 0, 0, T(0.21926151f)} * b4_3 + V{0, 0, 0, 0, 0, 0, 0, T(-0.8792774f)} * b4_4)) + ((V{0, 0, 0, 0, 0, 0, 0, T(0.9156032f)} * b4_5 + V{0, 0, 0, 0, 0, 0, 0, T(0.6914737f)} * b4_6) + (V{0, 0, 0, 0, 0, 0, 0, T(-0.04233693f)} * b4_7 + V{0, 0, 0, 0, 0, 0, 0, T(-1.2869647f)} * b4_8))));
    const V o2 = ((((V{T(-0.30350232f), T(-0.15339187f), T(0.24664192f), T(0.6843211f), T(0.6041522f), T(-0.6612827f), T(-0.46303135f), T(-0.7477319f)} * b4_0 + V{T(-0.5657311f), T(0.6421862f), T(-1.3390641f), T(0.63301915f), T(0.1375775f), T(0.32403374f), T(-0.118193544f), T(-0.00406621f)} * b4_1) + V{T(0.7783657f), T(-0.16079222f), T(-0.21299787f), T(0.11191012f), T(-0.038278017f), T(0.30390218f), T(-1.7477306f), T(0.03222547f)} * b4_2) + (V{T(-0.46637824f), T(0.34422228f), T(1.2546484f), T(-0.15207016f), T(1.1402054f), T(-0.1465545f), T(0.79218435f), T(-0.04886893f)} * b4_3 + V{T(-0.9459602f), T(-0.64567274f), T(-0.18258555f), T(0.014623783f), T(0.5216711f), T(0.5091189f), T(0.72014827f), T(0.27297717f)} * b4_4)) + ((V{T(-0.822691f), T(0.8103752f), T(-0.60691434f), T(-0.49931762f), T(0.54172355f), T(-0.97554445f), T(-0.12034446f), T(-0.4211209f)} * b4_5 + V{T(0.80803037f), T(0.10103296f), T(-1.4308455f), T(-0.5278528f), T(0.49840713f), T(-0.66199917f), T(0.43208995f), T(-0.1304387f)} * b4_6) + (V{T(-0.10093634f), T(-0.4961487f), T(0.38240388f), T(0.34755245f), T(0.7262464f), T(-0.93945396f), T(1.1249421f), T(0.80020916f)} * b4_7 + V{T(-0.65209246f), T(0.44486454f), T(-0.17241596f), T(1.0065811f), T(-0.16349515f), T(0.66937655f), T(-0.40094778f), T(-0.31917405f)} * b4_8)));
    out[0] = c0;
    lanes_store(out + 1, o0);
    lanes_store(out + 9, o1);
    lanes_store(out + 17, o2);
    return true;
  }
};
#endif

// The single set's RGB: the per-channel part once, the three channels in the lanes of one vector
// per coefficient (detail/common.hpp, Rgb), float, from 3 bands (at 2, three scalar passes were
// faster: docs/generator.md). rotate() returns false where there is no such form (double, fewer
// bands, or no vector extension): the per-channel loop runs.
template <class T>
struct sh_rotate_5_rgb {
  static CGAPRT_KERNEL_INLINE bool rotate(T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, T, const T*, T*) { return false; }
};
#if CGAPRT_LANE_VECTORS
template <>
struct sh_rotate_5_rgb<float> {
  static CGAPRT_KERNEL_INLINE bool rotate(float e_d1_01, float e_d1_02, float e_d1_10, float e_d1_11, float e_d1_12, float e_d1_20, float e_d1_21, float e_d1_22, float e_cb, float e_sb, float e_sa, float e_cg, float e_sg, float e_bc2, float e_bs2, float e_bc3, float e_bs3, float e_bc4, float e_bs4, float e_gc2, float e_gs2, float e_gc3, float e_gs3, float e_gc4, float e_gs4, float e_d1_00, float e_ca, float e_ac2, float e_as2, float e_ac3, float e_as3, float e_ac4, float e_as4, const float* in, float* out) {
    sh_rotate_5_apply<Rgb>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, RgbIn<25>{in}, RgbOut<25>{out});
    return true;
  }
};
#endif

// One set, q = [4], in/out [25][channels]. Compiled once in the library (an extern instance, as
// the batched shapes), so its speed does not depend on the caller's flags or surroundings.
template <class T>
void sh_rotate_5_single(const T* q, const T* in, T* out, int channels, bool cs) {

  if (channels == 1 && sh_rotate_5_points<T>::rotate(q, cs, in, out)) return;
  T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
  sh_rotate_5_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4);
  // The exact rotation: one channel and RGB with their strides as constants, so the compiler
  // vectorises within the set; the paper's diagonal map got slower that way, so it keeps the
  // run-time stride (docs/generator-experiments.md, "Smaller choices").
  if (channels == 1) {
    sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{in, 1}, Strided<T>{out, 1});
    return;
  }
  if (channels == 3) {
    if (sh_rotate_5_rgb<T>::rotate(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, in, out)) return;
    for (std::size_t ch = 0; ch < 3; ++ch)
      sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{in + ch, 3}, Strided<T>{out + ch, 3});
    return;
  }
  const std::size_t c = std::size_t(channels);
  for (std::size_t ch = 0; ch < c; ++ch)
    sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{in + ch, c}, Strided<T>{out + ch, c});
}

// Many sets, one rotor each (q is [n][4], in/out [n][25][channels]): blocks of 8 rotors
// transposed to structure-of-arrays form (staging::load_rows) so the compiler vectorises across
// rotors. One channel and RGB: rotor and coefficient work in one loop; 2 or 4 channels: the rotor
// part once per block, staged, then each channel; more: set by set.
template <class T>
void sh_rotate_5_many(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(25) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_5_single<T>(q + 4 * s, in + s * stride, out + s * stride, channels, cs);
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
      T roots[B];
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;  // unused: only the root's argument is kept
        sh_rotate_5_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, RecordRoot<T>{&roots[j]});
      }
      roots_of(roots);
      if (channels == 1) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
          sh_rotate_5_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, GivenRoot<T>{roots[j]});
          sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
        }
      } else {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
          sh_rotate_5_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, GivenRoot<T>{roots[j]});
          sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T, 3>{stage_in + 0, j}, Staged<T, 3>{stage_out + 0, j});
          sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T, 3>{stage_in + 1, j}, Staged<T, 3>{stage_out + 1, j});
          sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T, 3>{stage_in + 2, j}, Staged<T, 3>{stage_out + 2, j});
        }
      }
      if (channels == 1) staging::store_rows(stage_out, 25, out + r0 * 25, 25, nb);
      else staging::store_rows(stage_out, 75, out + r0 * 75, 75, nb);
      continue;
    }
    T stage_rotor[33][B];
    T roots[B];
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;  // unused: only the root's argument is kept
      sh_rotate_5_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, RecordRoot<T>{&roots[j]});
    }
    roots_of(roots);
    CGAPRT_IVDEP
    for (std::size_t j = 0; j < B; ++j) {
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
      sh_rotate_5_setup<T>(stage_q[0][j], sx * stage_q[1][j], sx * stage_q[2][j], stage_q[3][j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, GivenRoot<T>{roots[j]});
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
      stage_rotor[19][j] = e_gc2;
      stage_rotor[20][j] = e_gs2;
      stage_rotor[21][j] = e_gc3;
      stage_rotor[22][j] = e_gs3;
      stage_rotor[23][j] = e_gc4;
      stage_rotor[24][j] = e_gs4;
      stage_rotor[25][j] = e_d1_00;
      stage_rotor[26][j] = e_ca;
      stage_rotor[27][j] = e_ac2;
      stage_rotor[28][j] = e_as2;
      stage_rotor[29][j] = e_ac3;
      stage_rotor[30][j] = e_as3;
      stage_rotor[31][j] = e_ac4;
      stage_rotor[32][j] = e_as4;
    }
    T stage_in[25 * kMaxStagedChannels][B], stage_out[25 * kMaxStagedChannels][B];
    const int count = 25 * channels;  // whole sets in, whole sets out; column K * channels + ch
    const std::size_t c = std::size_t(channels);
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    for (std::size_t ch = 0; ch < c; ++ch) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01 = stage_rotor[0][j], e_d1_02 = stage_rotor[1][j], e_d1_10 = stage_rotor[2][j], e_d1_11 = stage_rotor[3][j], e_d1_12 = stage_rotor[4][j], e_d1_20 = stage_rotor[5][j], e_d1_21 = stage_rotor[6][j], e_d1_22 = stage_rotor[7][j], e_cb = stage_rotor[8][j], e_sb = stage_rotor[9][j], e_sa = stage_rotor[10][j], e_cg = stage_rotor[11][j], e_sg = stage_rotor[12][j], e_bc2 = stage_rotor[13][j], e_bs2 = stage_rotor[14][j], e_bc3 = stage_rotor[15][j], e_bs3 = stage_rotor[16][j], e_bc4 = stage_rotor[17][j], e_bs4 = stage_rotor[18][j], e_gc2 = stage_rotor[19][j], e_gs2 = stage_rotor[20][j], e_gc3 = stage_rotor[21][j], e_gs3 = stage_rotor[22][j], e_gc4 = stage_rotor[23][j], e_gs4 = stage_rotor[24][j], e_d1_00 = stage_rotor[25][j], e_ca = stage_rotor[26][j], e_ac2 = stage_rotor[27][j], e_as2 = stage_rotor[28][j], e_ac3 = stage_rotor[29][j], e_as3 = stage_rotor[30][j], e_ac4 = stage_rotor[31][j], e_as4 = stage_rotor[32][j];
        sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
      }
    }
    staging::store_rows(stage_out, count, out + r0 * stride, stride, nb);
  }
}

// Many sets, ONE rotor for all (path (b): a scene's probes, SH-coloured splats; q is [4], in/out
// [n][25][channels]): the rotor part runs once, then only the per-channel part, vectorised across
// blocks of 8 sets (staged as in _many).
template <class T>
void sh_rotate_5_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels, bool cs) {
  constexpr std::size_t B = kBlock;
  constexpr int kMaxStagedChannels = 4;  // RGB(A) sets are staged whole; more go set by set
  const std::size_t stride = std::size_t(25) * std::size_t(channels);
  if (channels > kMaxStagedChannels) {
    for (std::size_t s = 0; s < n; ++s) sh_rotate_5_single<T>(q, in + s * stride, out + s * stride, channels, cs);
    return;
  }
  T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
  sh_rotate_5_setup_once<T>(q[0], cs ? -q[1] : q[1], cs ? -q[2] : q[2], q[3], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4);
  const std::size_t c = std::size_t(channels);
  for (std::size_t r0 = 0; r0 < n; r0 += B) {
    const std::size_t nb = std::min(B, n - r0);
    T stage_in[25 * kMaxStagedChannels][B], stage_out[25 * kMaxStagedChannels][B];
    const int count = 25 * channels;  // column K * channels + ch; the rotor part is loop-invariant
    staging::load_rows(in + r0 * stride, stride, nb, count, stage_in);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j)
        sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T, 1>{stage_in, j}, Staged<T, 1>{stage_out, j});
    } else if (channels == 3) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T, 3>{stage_in + ch, j}, Staged<T, 3>{stage_out + ch, j});
      }
    } else {
      for (std::size_t ch = 0; ch < c; ++ch) {
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j)
          sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Staged<const T>{stage_in + ch, j, c}, Staged<T>{stage_out + ch, j, c});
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
void sh_rotate_5_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels, bool cs) {
  const T sx = cs ? T(-1) : T(1);
  // Every loop runs exactly B sets, so the band body is compiled once per loop, not once per
  // remainder version (docs/generator.md, pitfall 9): whole blocks straight from the caller's
  // arrays, a last partial block copied into B-wide arrays first (its last set repeated).
  constexpr std::size_t B = sizeof(T) == 8 ? 4 * kBlock : kBlock;
  const std::size_t c = std::size_t(channels), rows = std::size_t(25) * c;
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
      T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;  // unused: only the root's argument is kept
      sh_rotate_5_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, RecordRoot<T>{&roots[j]});
    }
    roots_of(roots);
    if (channels == 1) {
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
        sh_rotate_5_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, GivenRoot<T>{roots[j]});
        sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{ib + j, bld}, Strided<T>{ob + j, bld});
      }
    } else if (channels == 3) {  // RGB: the rotor part once, then the three channels, in one loop
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
        sh_rotate_5_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, GivenRoot<T>{roots[j]});
        sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{ib + 0 * bld + j, cld}, Strided<T>{ob + 0 * bld + j, cld});
        sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{ib + 1 * bld + j, cld}, Strided<T>{ob + 1 * bld + j, cld});
        sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{ib + 2 * bld + j, cld}, Strided<T>{ob + 2 * bld + j, cld});
      }
    } else {
      T stage_rotor[33][B];
      CGAPRT_IVDEP
      for (std::size_t j = 0; j < B; ++j) {
        T e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4;
        sh_rotate_5_setup<T>(qb[j], sx * qb[bld + j], sx * qb[2 * bld + j], qb[3 * bld + j], e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, GivenRoot<T>{roots[j]});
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
        stage_rotor[19][j] = e_gc2;
        stage_rotor[20][j] = e_gs2;
        stage_rotor[21][j] = e_gc3;
        stage_rotor[22][j] = e_gs3;
        stage_rotor[23][j] = e_gc4;
        stage_rotor[24][j] = e_gs4;
        stage_rotor[25][j] = e_d1_00;
        stage_rotor[26][j] = e_ca;
        stage_rotor[27][j] = e_ac2;
        stage_rotor[28][j] = e_as2;
        stage_rotor[29][j] = e_ac3;
        stage_rotor[30][j] = e_as3;
        stage_rotor[31][j] = e_ac4;
        stage_rotor[32][j] = e_as4;
      }
      for (std::size_t ch = 0; ch < c; ++ch) {
        const T* ci = ib + ch * bld;
        T* co = ob + ch * bld;
        CGAPRT_IVDEP
        for (std::size_t j = 0; j < B; ++j) {
          T e_d1_01 = stage_rotor[0][j], e_d1_02 = stage_rotor[1][j], e_d1_10 = stage_rotor[2][j], e_d1_11 = stage_rotor[3][j], e_d1_12 = stage_rotor[4][j], e_d1_20 = stage_rotor[5][j], e_d1_21 = stage_rotor[6][j], e_d1_22 = stage_rotor[7][j], e_cb = stage_rotor[8][j], e_sb = stage_rotor[9][j], e_sa = stage_rotor[10][j], e_cg = stage_rotor[11][j], e_sg = stage_rotor[12][j], e_bc2 = stage_rotor[13][j], e_bs2 = stage_rotor[14][j], e_bc3 = stage_rotor[15][j], e_bs3 = stage_rotor[16][j], e_bc4 = stage_rotor[17][j], e_bs4 = stage_rotor[18][j], e_gc2 = stage_rotor[19][j], e_gs2 = stage_rotor[20][j], e_gc3 = stage_rotor[21][j], e_gs3 = stage_rotor[22][j], e_gc4 = stage_rotor[23][j], e_gs4 = stage_rotor[24][j], e_d1_00 = stage_rotor[25][j], e_ca = stage_rotor[26][j], e_ac2 = stage_rotor[27][j], e_as2 = stage_rotor[28][j], e_ac3 = stage_rotor[29][j], e_as3 = stage_rotor[30][j], e_ac4 = stage_rotor[31][j], e_as4 = stage_rotor[32][j];
          sh_rotate_5_apply<T>(e_d1_01, e_d1_02, e_d1_10, e_d1_11, e_d1_12, e_d1_20, e_d1_21, e_d1_22, e_cb, e_sb, e_sa, e_cg, e_sg, e_bc2, e_bs2, e_bc3, e_bs3, e_bc4, e_bs4, e_gc2, e_gs2, e_gc3, e_gs3, e_gc4, e_gs4, e_d1_00, e_ca, e_ac2, e_as2, e_ac3, e_as3, e_ac4, e_as4, Strided<const T>{ci + j, cld}, Strided<T>{co + j, cld});
        }
      }
    }
    if (nb < B)
      for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t j = 0; j < nb; ++j) out[r * ld + r0 + j] = ob[r * B + j];
  }
}

}  // namespace detail

// Exact rotation of 5 band(s) (25 coefficients) by the rotor q = (w, x, y, z):
// rotates the function, g(s) = f(R^-1 s). q need not be unit (normalised by |q|^2).
// Band 1: the rotor sandwich; bands l >= 2: zyz factorisation from the rotor.
// The shapes (layouts as documented on detail::sh_rotate_5_single, _many, _one_rotor, _soa above). CsPhase:
// coefficients with the Condon-Shortley phase (odd m negated) in and out.
template <class T, bool CsPhase = false>
inline void sh_rotate_5(const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_5_single<T>(q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_5_many(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_5_many<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_5_one_rotor(std::size_t n, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_5_one_rotor<T>(n, q, in, out, channels, CsPhase);
}
template <class T, bool CsPhase = false>
inline void sh_rotate_5_soa(std::size_t n, std::size_t ld, const T* q, const T* in, T* out, int channels) {
  detail::sh_rotate_5_soa<T>(n, ld, q, in, out, channels, CsPhase);
}

// Explicit instantiations of the batched shapes (and, above 4 bands, the single set) for one scalar type. CMake's cgaprt::rotation compiles
// them, one translation unit per family, band count and type; a translation unit that defines
// CGAPRT_EXTERN_KERNELS before including links them from there instead of compiling them itself.
#define CGAPRT_SH_ROTATE_5_INSTANCES(EXTERN, T) \
  EXTERN template void detail::sh_rotate_5_single<T>(const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_5_many<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_5_one_rotor<T>(std::size_t, const T*, const T*, T*, int, bool); \
  EXTERN template void detail::sh_rotate_5_soa<T>(std::size_t, std::size_t, const T*, const T*, T*, int, bool);
#if defined(CGAPRT_EXTERN_KERNELS)
CGAPRT_SH_ROTATE_5_INSTANCES(extern, float)
CGAPRT_SH_ROTATE_5_INSTANCES(extern, double)
#endif

}  // namespace kernels
}  // namespace cgaprt
