// generated from specs/probe_irradiance.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:516e341339736d9f
// regenerate: cgaprt-gen specs/probe_irradiance.cga --out generated
// The GLSL snippet probe_irradiance.glsl as C++ strings, for engines that compile shaders at run time. The
// text is split at line ends into 1 piece(s) of at most 16000 characters (compilers need
// not accept longer literals; MSVC does not): pass probe_irradiance_pieces to
// glShaderSource(shader, probe_irradiance_piece_count, probe_irradiance_pieces, nullptr) after your #version
// piece, or take the joined text from probe_irradiance().
#pragma once
#include <cstddef>
#include <string>

namespace cgaprt {
namespace glsl {

constexpr const char* probe_irradiance_pieces[] = {
    R"cgaprt_glsl(// generated from specs/probe_irradiance.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:516e341339736d9f
// regenerate: cgaprt-gen specs/probe_irradiance.cga --out generated
// The probe-volume sampler (specs/probe_irradiance.cga, generator/families/probe_irradiance.py; the rule: cgaprt.render.probe_sampler).
// Valid as GLSL 330 core, 450 and 300 es; concatenate freely (guarded). Symbols are prefixed cgaprt_.
//
// cgaprt_probe_irradiance_shN(n, e): the irradiance basis of N bands at the unit normal n,
// e[l(l+1)+m] = A_l Y_lm(n) (z-up, no Condon-Shortley phase): E(n) = sum_k e[k] L_k.
// cgaprt_probe_irradiance(x, n, weighted): irradiance (no albedo, no 1/pi) at the point x with normal
// n from the 8 probes around it, each weighted by trilinear weight x validity x normal side x
// Chebyshev visibility (weighted = false: plain trilinear); the rule of
// cgaprt.render.probe_sampler.probe_irradiance, its buffers from cgaprt.render.probe_sampler.glsl_buffers.
//
// Defines before including: CGAPRT_PROBE_BANDS (1..8, default 3); CGAPRT_PROBE_TEXTURES to read the
// three arrays from float textures (the default where storage buffers are missing: GLSL ES and
// GLSL < 4.30), element i at texel (i % W, i / W), W = CGAPRT_PROBE_TEXTURE_WIDTH (default 1024):
// u_probe_radiance_tex (RGB), u_probe_info_tex (RGBA), u_probe_depth_tex (RG); otherwise std430
// storage buffers at bindings CGAPRT_PROBE_BINDING (default 2), +1, +2.
// Arrays, probe p = (ix * ny + iy) * nz + iz (the .npz's C order):
//   radiance: relit radiance SH (cgaprt.prt.probes.relight), RGB of element p * n^2 + k;
//   info:     per probe offset.xyz (baked position - grid position), w = 1 usable (valid or offset), 0 not;
//   depth:    per probe and octahedral texel v * D + u: mean distance, variance.
// Uniforms: u_probe_origin, u_probe_spacing, u_probe_resolution (the grid; probe i at
// origin + (i + 0.5) * spacing), u_probe_depth_resolution (D), u_probe_normal_bias (in cells of the
// smallest spacing; reference 0.25) and u_probe_side_floor (reference 0.2).
#ifndef CGAPRT_PROBE_IRRADIANCE_GLSL
#define CGAPRT_PROBE_IRRADIANCE_GLSL

// The irradiance basis: E(n) = sum_k e[k] L_k for radiance SH L; A_0 = pi, A_1 = 2pi/3, A_l = 0 for
// odd l > 1 (so 4, 6 and 8 bands are 3, 5 and 7 with zeros after).
void cgaprt_probe_irradiance_sh1(vec3 n, out float e[1]) {
  e[0] = 0.88622695;
}
void cgaprt_probe_irradiance_sh2(vec3 n, out float e[4]) {
  float x = n.x;
  float y = n.y;
  float z = n.z;
  float p1_0 = 0.48860252 * z;
  e[0] = 0.88622695;
  e[1] = 1.0233268 * y;
  e[2] = 2.0943952 * p1_0;
  e[3] = 1.0233268 * x;
}
void cgaprt_probe_irradiance_sh3(vec3 n, out float e[9]) {
  float x = n.x;
  float y = n.y;
  float z = n.z;
  float c2 = x * x - y * y;
  float s2 = 2.0 * x * y;
  float p1_0 = 0.48860252 * z;
  float p2_0 = 1.9364917 * p1_0 * z - 0.31539157;
  float p2_1 = 1.0925485 * z;
  e[0] = 0.88622695;
  e[1] = 1.0233268 * y;
  e[2] = 2.0943952 * p1_0;
  e[3] = 1.0233268 * x;
  e[4] = 0.42904276 * s2;
  e[5] = 0.7853982 * p2_1 * y;
  e[6] = 0.7853982 * p2_0;
  e[7] = 0.7853982 * p2_1 * x;
  e[8] = 0.42904276 * c2;
}
void cgaprt_probe_irradiance_sh4(vec3 n, out float e[16]) {
  float a[9];
  cgaprt_probe_irradiance_sh3(n, a);
  for (int i = 0; i < 9; ++i) e[i] = a[i];
  for (int i = 9; i < 16; ++i) e[i] = 0.0;
}
void cgaprt_probe_irradiance_sh5(vec3 n, out float e[25]) {
  float x = n.x;
  float y = n.y;
  float z = n.z;
  float c2 = x * x - y * y;
  float s2 = 2.0 * x * y;
  float c3 = c2 * x - s2 * y;
  float s3 = c2 * y + s2 * x;
  float c4 = c3 * x - s3 * y;
  float s4 = c3 * y + s3 * x;
  float p1_0 = 0.48860252 * z;
  float p2_0 = 1.9364917 * p1_0 * z - 0.31539157;
  float p3_0 = -(1.0183501 * p1_0) + 1.9720266 * p2_0 * z;
  float p4_0 = -(1.0062306 * p2_0) + 1.9843135 * p3_0 * z;
  float p2_1 = 1.0925485 * z;
  float p3_1 = 2.09165 * p2_1 * z - 0.4570458;
  float p4_1 = -(0.9797959 * p2_1) + 2.04939 * p3_1 * z;
  float p3_2 = 1.4453057 * z;
  float p4_2 = 2.291288 * p3_2 * z - 0.47308734;
  float p4_3 = 1.7701308 * z;
  e[0] = 0.88622695;
  e[1] = 1.0233268 * y;
  e[2] = 2.0943952 * p1_0;
  e[3] = 1.0233268 * x;
  e[4] = 0.42904276 * s2;
  e[5] = 0.7853982 * p2_1 * y;
  e[6] = 0.7853982 * p2_0;
  e[7] = 0.7853982 * p2_1 * x;
  e[8] = 0.42904276 * c2;
  e[9] = 0.0;
  e[10] = 0.0;
  e[11] = 0.0;
  e[12] = 0.0;
  e[13] = 0.0;
  e[14] = 0.0;
  e[15] = 0.0;
  e[16] = -0.081921704 * s4;
  e[17] = -0.1308997 * p4_3 * s3;
  e[18] = -0.1308997 * p4_2 * s2;
  e[19] = -0.1308997 * p4_1 * y;
  e[20] = -0.1308997 * p4_0;
  e[21] = -0.1308997 * p4_1 * x;
  e[22] = -0.1308997 * c2 * p4_2;
  e[23] = -0.1308997 * c3 * p4_3;
  e[24] = -0.081921704 * c4;
}
void cgaprt_probe_irradiance_sh6(vec3 n, out float e[36]) {
  float a[25];
  cgaprt_probe_irradiance_sh5(n, a);
  for (int i = 0; i < 25; ++i) e[i] = a[i];
  for (int i = 25; i < 36; ++i) e[i] = 0.0;
}
void cgaprt_probe_irradiance_sh7(vec3 n, out float e[49]) {
  float x = n.x;
  float y = n.y;
  float z = n.z;
  float c2 = x * x - y * y;
  float s2 = 2.0 * x * y;
  float c3 = c2 * x - s2 * y;
  float s3 = c2 * y + s2 * x;
  float c4 = c3 * x - s3 * y;
  float s4 = c3 * y + s3 * x;
  float c5 = c4 * x - s4 * y;
  float s5 = c4 * y + s4 * x;
  float c6 = c5 * x - s5 * y;
  float s6 = c5 * y + s5 * x;
  float p1_0 = 0.48860252 * z;
  float p2_0 = 1.9364917 * p1_0 * z - 0.31539157;
  float p3_0 = -(1.0183501 * p1_0) + 1.9720266 * p2_0 * z;
  float p4_0 = -(1.0062306 * p2_0) + 1.9843135 * p3_0 * z;
  float p5_0 = -(1.002853 * p3_0) + 1.9899749 * p4_0 * z;
  float p6_0 = -(1.001542 * p4_0) + 1.9930434 * p5_0 * z;
  float p2_1 = 1.0925485 * z;
  float p3_1 = 2.09165 * p2_1 * z - 0.4570458;
  float p4_1 = -(0.9797959 * p2_1) + 2.04939 * p3_1 * z;
  float p5_1 = -(0.9910312 * p3_1) + 2.0310097 * p4_1 * z;
  float p6_1 = -(0.9952267 * p4_1) + 2.021315 * p5_1 * z;
  float p3_2 = 1.4453057 * z;
  float p4_2 = 2.291288 * p3_2 * z - 0.47308734;
  float p5_2 = -(0.9476071 * p3_2) + 2.1712406 * p4_2 * z;
  float p6_2 = -(0.9736101 * p4_2) + 2.113942 * p5_2 * z;
  float p4_3 = 1.7701308 * z;
  float p5_3 = 2.4874685 * p4_3 * z - 0.4892383;
  float p6_3 = -(0.9251849 * p4_3) + 2.3013682 * p5_3 * z;
  float p5_4 = 2.0756624 * z;
  float p6_4 = 2.6739483 * p5_4 * z - 0.5045649;
  float p6_5 = 2.366619 * z;
  e[0] = 0.88622695;
  e[1] = 1.0233268 * y;
  e[2] = 2.0943952 * p1_0;
  e[3] = 1.0233268 * x;
  e[4] = 0.42904276 * s2;
  e[5] = 0.7853982 * p2_1 * y;
  e[6] = 0.7853982 * p2_0;
  e[7] = 0.7853982 * p2_1 * x;
  e[8] = 0.42904276 * c2;
  e[9] = 0.0;
  e[10] = 0.0;
  e[11] = 0.0;
  e[12] = 0.0;
  e[13] = 0.0;
  e[14] = 0.0;
  e[15] = 0.0;
  e[16] = -0.081921704 * s4;
  e[17] = -0.1308997 * p4_3 * s3;
  e[18] = -0.1308997 * p4_2 * s2;
  e[19] = -0.1308997 * p4_1 * y;
  e[20] = -0.1308997 * p4_0;
  e[21] = -0.1308997 * p4_1 * x;
  e[22] = -0.1308997 * c2 * p4_2;
  e[23] = -0.1308997 * c3 * p4_3;
  e[24] = -0.081921704 * c4;
  e[25] = 0.0;
  e[26] = 0.0;
  e[27] = 0.0;
  e[28] = 0.0;
  e[29] = 0.0;
  e[30] = 0.0;
  e[31] = 0.0;
  e[32] = 0.0;
  e[33] = 0.0;
  e[34] = 0.0;
  e[35] = 0.0;
  e[36] = 0.033535723 * s6;
  e[37] = 0.049087387 * p6_5 * s5;
  e[38] = 0.049087387 * p6_4 * s4;
  e[39] = 0.049087387 * p6_3 * s3;
  e[40] = 0.049087387 * p6_2 * s2;
  e[41] = 0.049087387 * p6_1 * y;
  e[42] = 0.049087387 * p6_0;
  e[43] = 0.049087387 * p6_1 * x;
  e[44] = 0.049087387 * c2 * p6_2;
  e[45] = 0.049087387 * c3 * p6_3;
  e[46] = 0.049087387 * c4 * p6_4;
  e[47] = 0.049087387 * c5 * p6_5;
  e[48] = 0.033535723 * c6;
}
void cgaprt_probe_irradiance_sh8(vec3 n, out float e[64]) {
  float a[49];
  cgaprt_probe_irradiance_sh7(n, a);
  for (int i = 0; i < 49; ++i) e[i] = a[i];
  for (int i = 49; i < 64; ++i) e[i] = 0.0;
}

#ifndef CGAPRT_PROBE_BANDS
#define CGAPRT_PROBE_BANDS 3
#endif
#if CGAPRT_PROBE_BANDS == 1
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh1
#elif CGAPRT_PROBE_BANDS == 2
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh2
#elif CGAPRT_PROBE_BANDS == 3
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh3
#elif CGAPRT_PROBE_BANDS == 4
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh4
#elif CGAPRT_PROBE_BANDS == 5
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh5
#elif CGAPRT_PROBE_BANDS == 6
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh6
#elif CGAPRT_PROBE_BANDS == 7
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh7
#elif CGAPRT_PROBE_BANDS == 8
#define CGAPRT_PROBE_BASIS cgaprt_probe_irradiance_sh8
#else
#error "CGAPRT_PROBE_BANDS must be 1..8"
#endif
#define CGAPRT_PROBE_COEFFS (CGAPRT_PROBE_BANDS * CGAPRT_PROBE_BANDS)

#if !defined(CGAPRT_PROBE_TEXTURES) && (defined(GL_ES) || __VERSION__ < 430)
#define CGAPRT_PROBE_TEXTURES 1
#endif
#ifdef CGAPRT_PROBE_TEXTURES
#ifndef CGAPRT_PROBE_TEXTURE_WIDTH
#define CGAPRT_PROBE_TEXTURE_WIDTH 1024
#endif
uniform highp sampler2D u_probe_radiance_tex;
uniform highp sampler2D u_probe_info_tex;
uniform highp sampler2D u_probe_depth_tex;
ivec2 cgaprt_probe_texel(int i) {
  return ivec2(i % CGAPRT_PROBE_TEXTURE_WIDTH, i / CGAPRT_PROBE_TEXTURE_WIDTH);
}
vec3 cgaprt_probe_radiance_of(int i) { return texelFetch(u_probe_radiance_tex, cgaprt_probe_texel(i), 0).rgb; }
vec4 cgaprt_probe_info_of(int p) { return texelFetch(u_probe_info_tex, cgaprt_probe_texel(p), 0); }
vec2 cgaprt_probe_depth_of(int i) { return texelFetch(u_probe_depth_tex, cgaprt_probe_texel(i), 0).rg; }
#else
#ifndef CGAPRT_PROBE_BINDING
#define CGAPRT_PROBE_BINDING 2
#endif
layout(std430, binding = CGAPRT_PROBE_BINDING) readonly buffer CgaprtProbeRadiance {
  float cgaprt_probe_radiance[];
};
layout(std430, binding = CGAPRT_PROBE_BINDING + 1) readonly buffer CgaprtProbeInfo {
  vec4 cgaprt_probe_info[];
};
layout(std430, binding = CGAPRT_PROBE_BINDING + 2) readonly buffer CgaprtProbeDepth {
  vec2 cgaprt_probe_depth[];
};
vec3 cgaprt_probe_radiance_of(int i) {
  return vec3(cgaprt_probe_radiance[3 * i], cgaprt_probe_radiance[3 * i + 1], cgaprt_probe_radiance[3 * i + 2]);
}
vec4 cgaprt_probe_info_of(int p) { return cgaprt_probe_info[p]; }
vec2 cgaprt_probe_depth_of(int i) { return cgaprt_probe_depth[i]; }
#endif

uniform vec3 u_probe_origin;
uniform vec3 u_probe_spacing;
uniform ivec3 u_probe_resolution;
uniform int u_probe_depth_resolution;
uniform float u_probe_normal_bias;
uniform float u_probe_side_floor;

// Probe p's irradiance for the basis e of a normal (cgaprt_probe_irradiance_shN): sum_k e[k] L_pk.
vec3 cgaprt_probe_irradiance_of(int p, float e[CGAPRT_PROBE_COEFFS]) {
  vec3 s = vec3(0.0);
  for (int k = 0; k < CGAPRT_PROBE_COEFFS; ++k) s += e[k] * cgaprt_probe_radiance_of(p * CGAPRT_PROBE_COEFFS + k);
  return s;
}

// The texel v * res + u of the unit direction d on the z-up octahedral map of res x res texels
// (cgaprt.prt.probes.octahedral_texel: the lower half folded).
int cgaprt_probe_octahedral_texel(vec3 d, int res) {
  vec3 p = d / (abs(d.x) + abs(d.y) + abs(d.z));
  float fx = p.x;
  float fy = p.y;
  if (p.z < 0.0) {
    fx = (1.0 - abs(p.y)) * (p.x >= 0.0 ? 1.0 : -1.0);
    fy = (1.0 - abs(p.x)) * (p.y >= 0.0 ? 1.0 : -1.0);
  }
  int u = clamp(int((fx + 1.0) * 0.5 * float(res)), 0, res - 1);
  int v = clamp(int((fy + 1.0) * 0.5 * float(res)), 0, res - 1);
  return v * res + u;
}

vec3 cgaprt_probe_irradiance(vec3 x, vec3 n, bool weighted) {
  n = normalize(n);
  float e[CGAPRT_PROBE_COEFFS];
  CGAPRT_PROBE_BASIS(n, e);
  ivec3 res = u_probe_resolution;
  float cell = min(u_probe_spacing.x, min(u_probe_spacing.y, u_probe_spacing.z));
  vec3 xb = x + u_probe_normal_bias * cell * n;  // off the surface: its own probes do not shadow it
  vec3 g = (xb - u_probe_origin) / u_probe_spacing - 0.5;
  ivec3 i0 = clamp(ivec3(floor(g)), ivec3(0), max(res - 2, ivec3(0)));
  vec3 f = clamp(g - vec3(i0), 0.0, 1.0);
  int dres = u_probe_depth_resolution;
  vec3 sum_w = vec3(0.0);
  vec3 sum_usable = vec3(0.0);
  vec3 sum_tri = vec3(0.0);
  float w_total = 0.0;
  float usable_total = 0.0;
  for (int c = 0; c < 8; ++c) {
    ivec3 o = ivec3((c >> 2) & 1, (c >> 1) & 1, c & 1);
    ivec3 idx = min(i0 + o, res - 1);
    vec3 t3 = mix(1.0 - f, f, vec3(o));
    float tri = t3.x * t3.y * t3.z;
    int p = (idx.x * res.y + idx.y) * res.z + idx.z;
    vec3 ep = cgaprt_probe_irradiance_of(p, e);
    sum_tri += tri * ep;
    if (!weighted) continue;
    vec4 info = cgaprt_probe_info_of(p);
    vec3 to_probe = u_probe_origin + (vec3(idx) + 0.5) * u_probe_spacing + info.xyz - xb;
    float r = length(to_probe);
    bool far = r > 1.0e-12;
    vec3 dir = far ? to_probe / r : vec3(0.0);
    float side = max(0.0, dot(dir, n)) + u_probe_side_floor;
    side *= side;
    // Chebyshev's bound from the depth moments seen from the probe towards xb
    int texel = cgaprt_probe_octahedral_texel(far ? -dir : vec3(0.0, 0.0, 1.0), dres);
    vec2 moments = cgaprt_probe_depth_of(p * dres * dres + texel);
    float var = max(moments.y, 1.0e-08);
    float d = max(r - moments.x, 0.0);
    float cheb = var / (var + d * d);
    float w = side * (r <= moments.x ? 1.0 : cheb * cheb * cheb);
    if (w < 0.2) w = 25.0 * w * w * w;  // DDGI's crushing of small weights
    w *= tri * info.w;
    sum_w += w * ep;
    w_total += w;
    sum_usable += tri * info.w * ep;
    usable_total += tri * info.w;
  }
  if (!weighted) return sum_tri;
  if (w_total > 0.0) return sum_w / w_total;
  if (usable_total > 0.0) return sum_usable / usable_total;
  return sum_tri;
}

#endif  // CGAPRT_PROBE_IRRADIANCE_GLSL
)cgaprt_glsl",
};
constexpr std::size_t probe_irradiance_piece_count = 1;

inline const std::string& probe_irradiance() {
  static const std::string text = [] {
    std::string s;
    for (const char* piece : probe_irradiance_pieces) s += piece;
    return s;
  }();
  return text;
}

}  // namespace glsl
}  // namespace cgaprt
