// generated from specs/probe_irradiance.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:516e341339736d9f
// regenerate: cgaprt-gen specs/probe_irradiance.cga --out generated
// The probe-volume sampler (specs/probe_irradiance.cga, generator/families/probe_irradiance.py; the rule: cgaprt.render.probe_sampler).
// probe_irradiance_shN(x, y, z, out): the irradiance basis of N = 1..8 bands at the unit normal,
// out[l(l+1)+m] = A_l Y_lm(n) (z-up, no Condon-Shortley phase); probe_irradiance_sh(bands, ...)
// dispatches at run time. probe_irradiance(grid, x, n, weighted, rgb): irradiance (no albedo, no 1/pi)
// at one point from the 8 probes around it, weighted by trilinear weight x validity x normal side x
// Chebyshev visibility (the rule of cgaprt.render.probe_sampler.probe_irradiance; the GLSL snippet
// probe_irradiance.glsl is the same rule on the same arrays). Valid C++14.
#pragma once
#include <algorithm>
#include <cmath>

#include "cgaprt/kernels/detail/common.hpp"

namespace cgaprt {
namespace kernels {

// The irradiance basis: E(n) = sum_k out[k] L_k for radiance SH L; A_0 = pi, A_1 = 2pi/3, A_l = 0 for
// odd l > 1 (so 4, 6 and 8 bands are 3, 5 and 7 with zeros after). Straight-line code.
template <class T>
inline void probe_irradiance_sh1(T x, T y, T z, T* out) {
  (void)x; (void)y; (void)z;
  out[0] = T(0.886226925452758);
}
template <class T>
inline void probe_irradiance_sh2(T x, T y, T z, T* out) {
  const T p1_0 = T(0.4886025119029199) * z;
  out[0] = T(0.886226925452758);
  out[1] = T(1.0233267079464885) * y;
  out[2] = T(2.0943951023931957) * p1_0;
  out[3] = T(1.0233267079464885) * x;
}
template <class T>
inline void probe_irradiance_sh3(T x, T y, T z, T* out) {
  const T c2 = x * x - y * y;
  const T s2 = T(2.0) * x * y;
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = T(1.9364916731037085) * p1_0 * z - T(0.31539156525252);
  const T p2_1 = T(1.0925484305920792) * z;
  out[0] = T(0.886226925452758);
  out[1] = T(1.0233267079464885) * y;
  out[2] = T(2.0943951023931957) * p1_0;
  out[3] = T(1.0233267079464885) * x;
  out[4] = T(0.4290427654048917) * s2;
  out[5] = T(0.7853981633974483) * p2_1 * y;
  out[6] = T(0.7853981633974483) * p2_0;
  out[7] = T(0.7853981633974483) * p2_1 * x;
  out[8] = T(0.4290427654048917) * c2;
}
template <class T>
inline void probe_irradiance_sh4(T x, T y, T z, T* out) {
  probe_irradiance_sh3(x, y, z, out);
  std::fill(out + 9, out + 16, T(0));
}
template <class T>
inline void probe_irradiance_sh5(T x, T y, T z, T* out) {
  const T c2 = x * x - y * y;
  const T s2 = T(2.0) * x * y;
  const T c3 = c2 * x - s2 * y;
  const T s3 = c2 * y + s2 * x;
  const T c4 = c3 * x - s3 * y;
  const T s4 = c3 * y + s3 * x;
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = T(1.9364916731037085) * p1_0 * z - T(0.31539156525252);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + T(1.9720265943665387) * p2_0 * z;
  const T p4_0 = -(T(1.0062305898749053) * p2_0) + T(1.984313483298443) * p3_0 * z;
  const T p2_1 = T(1.0925484305920792) * z;
  const T p3_1 = T(2.091650066335189) * p2_1 * z - T(0.4570457994644657);
  const T p4_1 = -(T(0.9797958971132712) * p2_1) + T(2.04939015319192) * p3_1 * z;
  const T p3_2 = T(1.4453057213202771) * z;
  const T p4_2 = T(2.29128784747792) * p3_2 * z - T(0.47308734787878);
  const T p4_3 = T(1.7701307697799304) * z;
  out[0] = T(0.886226925452758);
  out[1] = T(1.0233267079464885) * y;
  out[2] = T(2.0943951023931957) * p1_0;
  out[3] = T(1.0233267079464885) * x;
  out[4] = T(0.4290427654048917) * s2;
  out[5] = T(0.7853981633974483) * p2_1 * y;
  out[6] = T(0.7853981633974483) * p2_0;
  out[7] = T(0.7853981633974483) * p2_1 * x;
  out[8] = T(0.4290427654048917) * c2;
  out[9] = T(0.0);
  out[10] = T(0.0);
  out[11] = T(0.0);
  out[12] = T(0.0);
  out[13] = T(0.0);
  out[14] = T(0.0);
  out[15] = T(0.0);
  out[16] = -T(0.08192170620171238) * s4;
  out[17] = -T(0.13089969389957473) * p4_3 * s3;
  out[18] = -T(0.13089969389957473) * p4_2 * s2;
  out[19] = -T(0.13089969389957473) * p4_1 * y;
  out[20] = -T(0.13089969389957473) * p4_0;
  out[21] = -T(0.13089969389957473) * p4_1 * x;
  out[22] = -T(0.13089969389957473) * c2 * p4_2;
  out[23] = -T(0.13089969389957473) * c3 * p4_3;
  out[24] = -T(0.08192170620171238) * c4;
}
template <class T>
inline void probe_irradiance_sh6(T x, T y, T z, T* out) {
  probe_irradiance_sh5(x, y, z, out);
  std::fill(out + 25, out + 36, T(0));
}
template <class T>
inline void probe_irradiance_sh7(T x, T y, T z, T* out) {
  const T c2 = x * x - y * y;
  const T s2 = T(2.0) * x * y;
  const T c3 = c2 * x - s2 * y;
  const T s3 = c2 * y + s2 * x;
  const T c4 = c3 * x - s3 * y;
  const T s4 = c3 * y + s3 * x;
  const T c5 = c4 * x - s4 * y;
  const T s5 = c4 * y + s4 * x;
  const T c6 = c5 * x - s5 * y;
  const T s6 = c5 * y + s5 * x;
  const T p1_0 = T(0.4886025119029199) * z;
  const T p2_0 = T(1.9364916731037085) * p1_0 * z - T(0.31539156525252);
  const T p3_0 = -(T(1.0183501544346312) * p1_0) + T(1.9720265943665387) * p2_0 * z;
  const T p4_0 = -(T(1.0062305898749053) * p2_0) + T(1.984313483298443) * p3_0 * z;
  const T p5_0 = -(T(1.002853072844814) * p3_0) + T(1.98997487421324) * p4_0 * z;
  const T p6_0 = -(T(1.0015420209622192) * p4_0) + T(1.9930434571835662) * p5_0 * z;
  const T p2_1 = T(1.0925484305920792) * z;
  const T p3_1 = T(2.091650066335189) * p2_1 * z - T(0.4570457994644657);
  const T p4_1 = -(T(0.9797958971132712) * p2_1) + T(2.04939015319192) * p3_1 * z;
  const T p5_1 = -(T(0.9910312089651149) * p3_1) + T(2.03100960115899) * p4_1 * z;
  const T p6_1 = -(T(0.9952267030562386) * p4_1) + T(2.0213149892370277) * p5_1 * z;
  const T p3_2 = T(1.4453057213202771) * z;
  const T p4_2 = T(2.29128784747792) * p3_2 * z - T(0.47308734787878);
  const T p5_2 = -(T(0.9476070829586857) * p3_2) + T(2.1712405933672376) * p4_2 * z;
  const T p6_2 = -(T(0.9736101204623269) * p4_2) + T(2.1139418156609704) * p5_2 * z;
  const T p4_3 = T(1.7701307697799304) * z;
  const T p5_3 = T(2.48746859276655) * p4_3 * z - T(0.4892382994352504);
  const T p6_3 = -(T(0.9251848886516145) * p4_3) + T(2.3013683530231086) * p5_3 * z;
  const T p5_4 = T(2.075662314881041) * z;
  const T p6_4 = T(2.6739483914241875) * p5_4 * z - T(0.5045649007287242);
  const T p6_5 = T(2.366619162231752) * z;
  out[0] = T(0.886226925452758);
  out[1] = T(1.0233267079464885) * y;
  out[2] = T(2.0943951023931957) * p1_0;
  out[3] = T(1.0233267079464885) * x;
  out[4] = T(0.4290427654048917) * s2;
  out[5] = T(0.7853981633974483) * p2_1 * y;
  out[6] = T(0.7853981633974483) * p2_0;
  out[7] = T(0.7853981633974483) * p2_1 * x;
  out[8] = T(0.4290427654048917) * c2;
  out[9] = T(0.0);
  out[10] = T(0.0);
  out[11] = T(0.0);
  out[12] = T(0.0);
  out[13] = T(0.0);
  out[14] = T(0.0);
  out[15] = T(0.0);
  out[16] = -T(0.08192170620171238) * s4;
  out[17] = -T(0.13089969389957473) * p4_3 * s3;
  out[18] = -T(0.13089969389957473) * p4_2 * s2;
  out[19] = -T(0.13089969389957473) * p4_1 * y;
  out[20] = -T(0.13089969389957473) * p4_0;
  out[21] = -T(0.13089969389957473) * p4_1 * x;
  out[22] = -T(0.13089969389957473) * c2 * p4_2;
  out[23] = -T(0.13089969389957473) * c3 * p4_3;
  out[24] = -T(0.08192170620171238) * c4;
  out[25] = T(0.0);
  out[26] = T(0.0);
  out[27] = T(0.0);
  out[28] = T(0.0);
  out[29] = T(0.0);
  out[30] = T(0.0);
  out[31] = T(0.0);
  out[32] = T(0.0);
  out[33] = T(0.0);
  out[34] = T(0.0);
  out[35] = T(0.0);
  out[36] = T(0.03353572134250366) * s6;
  out[37] = T(0.04908738521234052) * p6_5 * s5;
  out[38] = T(0.04908738521234052) * p6_4 * s4;
  out[39] = T(0.04908738521234052) * p6_3 * s3;
  out[40] = T(0.04908738521234052) * p6_2 * s2;
  out[41] = T(0.04908738521234052) * p6_1 * y;
  out[42] = T(0.04908738521234052) * p6_0;
  out[43] = T(0.04908738521234052) * p6_1 * x;
  out[44] = T(0.04908738521234052) * c2 * p6_2;
  out[45] = T(0.04908738521234052) * c3 * p6_3;
  out[46] = T(0.04908738521234052) * c4 * p6_4;
  out[47] = T(0.04908738521234052) * c5 * p6_5;
  out[48] = T(0.03353572134250366) * c6;
}
template <class T>
inline void probe_irradiance_sh8(T x, T y, T z, T* out) {
  probe_irradiance_sh7(x, y, z, out);
  std::fill(out + 49, out + 64, T(0));
}

// Band counts of probe_irradiance_sh (regenerate with --bands N for more).
constexpr int probe_max_bands = 8;

// The irradiance basis of `bands` bands (1..probe_max_bands, else std::invalid_argument).
template <class T>
inline void probe_irradiance_sh(int bands, T x, T y, T z, T* out) {
  switch (bands) {
    case 1: return probe_irradiance_sh1(x, y, z, out);
    case 2: return probe_irradiance_sh2(x, y, z, out);
    case 3: return probe_irradiance_sh3(x, y, z, out);
    case 4: return probe_irradiance_sh4(x, y, z, out);
    case 5: return probe_irradiance_sh5(x, y, z, out);
    case 6: return probe_irradiance_sh6(x, y, z, out);
    case 7: return probe_irradiance_sh7(x, y, z, out);
    case 8: return probe_irradiance_sh8(x, y, z, out);
    default: detail::throw_bands(bands, probe_max_bands);
  }
}

// A probe grid as the sampler reads it: the three arrays of the GLSL snippet's buffers
// (cgaprt.render.probe_sampler.glsl_buffers), borrowed, probe p = (ix * ny + iy) * nz + iz:
//   radiance: relit radiance SH, RGB, radiance[(p * bands^2 + k) * 3 + channel];
//   info:     4 per probe, info[4 p + 0..2] the offset (baked position - grid position), info[4 p + 3]
//             1 for a usable probe (valid or offset), 0 otherwise;
//   depth:    2 per probe and octahedral texel v * D + u (z-up map, D = depth_resolution):
//             depth[2 (p D^2 + texel)] the mean distance, + 1 its variance.
// Probe i sits at origin + (i + 0.5) * spacing (plus its offset); z-up frame.
template <class T>
struct ProbeGridView {
  const T* radiance;
  const T* info;
  const T* depth;
  T origin[3];
  T spacing[3];
  int resolution[3];
  int depth_resolution;
  int bands;
  T normal_bias;  // the point is moved normal_bias * min(spacing) along n first; reference 0.25
  T side_floor;   // the normal-side weight is (max(0, dir . n) + side_floor)^2; reference 0.2
};

// The texel v * res + u of the unit direction (dx, dy, dz) on the z-up octahedral map of res x res
// texels (cgaprt.prt.probes.octahedral_texel: the lower half folded).
template <class T>
inline int probe_octahedral_texel(T dx, T dy, T dz, int res) {
  const T l1 = std::abs(dx) + std::abs(dy) + std::abs(dz);
  const T px = dx / l1, py = dy / l1;
  T fx = px, fy = py;
  if (dz / l1 < T(0)) {
    fx = (T(1) - std::abs(py)) * (px >= T(0) ? T(1) : T(-1));
    fy = (T(1) - std::abs(px)) * (py >= T(0) ? T(1) : T(-1));
  }
  const int u = std::min(std::max(static_cast<int>((fx + T(1)) * T(0.5) * T(res)), 0), res - 1);
  const int v = std::min(std::max(static_cast<int>((fy + T(1)) * T(0.5) * T(res)), 0), res - 1);
  return v * res + u;
}

namespace detail {
// floor(g) clamped to [0, hi] without converting an out-of-range (or NaN) float to int.
template <class T>
inline int probe_cell(T g, int hi) {
  const T f = std::floor(g);
  return f >= T(hi) ? hi : (f > T(0) ? static_cast<int>(f) : 0);
}
}  // namespace detail

// Irradiance RGB (no albedo, no 1/pi) at the point x with normal n (normalised here; not zero):
// weighted = true the 8 corner probes weighted by trilinear x usable x crush(side x visibility), with
// plain trilinear over the usable probes and then over all 8 where every weight is 0; weighted =
// false plain trilinear. bands outside 1..probe_max_bands: std::invalid_argument.
template <class T>
inline void probe_irradiance(const ProbeGridView<T>& grid, const T* x, const T* n, bool weighted, T* rgb) {
  if (grid.bands < 1 || grid.bands > probe_max_bands) detail::throw_bands(grid.bands, probe_max_bands);
  const int nc = grid.bands * grid.bands;
  const T len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const T nn[3] = {n[0] / len, n[1] / len, n[2] / len};
  T e[probe_max_bands * probe_max_bands];
  probe_irradiance_sh(grid.bands, nn[0], nn[1], nn[2], e);
  const int* res = grid.resolution;
  const T cell = std::min(grid.spacing[0], std::min(grid.spacing[1], grid.spacing[2]));
  T xb[3], f[3];
  int i0[3];
  for (int a = 0; a < 3; ++a) {
    xb[a] = x[a] + grid.normal_bias * cell * nn[a];  // off the surface: its own probes do not shadow it
    const T g = (xb[a] - grid.origin[a]) / grid.spacing[a] - T(0.5);
    i0[a] = detail::probe_cell(g, std::max(res[a] - 2, 0));
    f[a] = std::min(std::max(g - T(i0[a]), T(0)), T(1));
  }
  const int dres = grid.depth_resolution;
  T sum_w[3] = {T(0), T(0), T(0)}, sum_usable[3] = {T(0), T(0), T(0)}, sum_tri[3] = {T(0), T(0), T(0)};
  T w_total = T(0), usable_total = T(0);
  for (int c = 0; c < 8; ++c) {
    const int o[3] = {(c >> 2) & 1, (c >> 1) & 1, c & 1};
    int idx[3];
    T tri = T(1);
    for (int a = 0; a < 3; ++a) {
      idx[a] = std::min(i0[a] + o[a], res[a] - 1);
      tri *= o[a] ? f[a] : T(1) - f[a];
    }
    const long p = (static_cast<long>(idx[0]) * res[1] + idx[1]) * res[2] + idx[2];
    T ep[3] = {T(0), T(0), T(0)};
    const T* rad = grid.radiance + p * nc * 3;
    for (int k = 0; k < nc; ++k)
      for (int ch = 0; ch < 3; ++ch) ep[ch] += e[k] * rad[3 * k + ch];
    for (int ch = 0; ch < 3; ++ch) sum_tri[ch] += tri * ep[ch];
    if (!weighted) continue;
    const T* info = grid.info + 4 * p;
    T to_probe[3];
    for (int a = 0; a < 3; ++a)
      to_probe[a] = grid.origin[a] + (T(idx[a]) + T(0.5)) * grid.spacing[a] + info[a] - xb[a];
    const T r = std::sqrt(to_probe[0] * to_probe[0] + to_probe[1] * to_probe[1] + to_probe[2] * to_probe[2]);
    const bool far = r > T(1e-12);
    T side = grid.side_floor;
    if (far) side += std::max(T(0), (to_probe[0] * nn[0] + to_probe[1] * nn[1] + to_probe[2] * nn[2]) / r);
    side *= side;
    // Chebyshev's bound from the depth moments seen from the probe towards xb
    const int texel = far ? probe_octahedral_texel(-to_probe[0] / r, -to_probe[1] / r, -to_probe[2] / r, dres)
                          : probe_octahedral_texel(T(0), T(0), T(1), dres);
    const T* moments = grid.depth + 2 * (p * dres * dres + texel);
    const T var = std::max(moments[1], T(1e-08));
    const T d = std::max(r - moments[0], T(0));
    const T cheb = var / (var + d * d);
    T w = side * (r <= moments[0] ? T(1) : cheb * cheb * cheb);
    if (w < T(0.2)) w = T(25.0) * w * w * w;  // DDGI's crushing of small weights
    w *= tri * info[3];
    for (int ch = 0; ch < 3; ++ch) {
      sum_w[ch] += w * ep[ch];
      sum_usable[ch] += tri * info[3] * ep[ch];
    }
    w_total += w;
    usable_total += tri * info[3];
  }
  for (int ch = 0; ch < 3; ++ch) {
    if (!weighted)
      rgb[ch] = sum_tri[ch];
    else if (w_total > T(0))
      rgb[ch] = sum_w[ch] / w_total;
    else if (usable_total > T(0))
      rgb[ch] = sum_usable[ch] / usable_total;
    else
      rgb[ch] = sum_tri[ch];
  }
}

}  // namespace kernels
}  // namespace cgaprt
