// generated from specs/probe_relight.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:f34b5ce2a9a4300a
// regenerate: cgaprt-gen specs/probe_relight.cga --out generated
// Probe-volume relight, radiance = M L (specs/probe_relight.cga, docs/probes.md).
// cgaprt_probe_relightN(m, width, i, light), K = N*N: sum_j M[p][k][j] light[j] for i = (p K + k) K,
// the texel p K + k of the relit texture (probe p, coefficient k). M: a float texture `width` wide,
// entry e at (e % width, e / width). Valid as GLSL 330 core, 450 and 300 es; guarded.
#ifndef CGAPRT_PROBE_RELIGHT_GLSL
#define CGAPRT_PROBE_RELIGHT_GLSL
float cgaprt_probe_m(highp sampler2D m, int width, int e) {
  return texelFetch(m, ivec2(e % width, e / width), 0).r;
}
vec3 cgaprt_probe_relight1(highp sampler2D m, int width, int i, vec3 light[1]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 1; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
vec3 cgaprt_probe_relight2(highp sampler2D m, int width, int i, vec3 light[4]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 4; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
vec3 cgaprt_probe_relight3(highp sampler2D m, int width, int i, vec3 light[9]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 9; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
vec3 cgaprt_probe_relight4(highp sampler2D m, int width, int i, vec3 light[16]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 16; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
vec3 cgaprt_probe_relight5(highp sampler2D m, int width, int i, vec3 light[25]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 25; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
vec3 cgaprt_probe_relight6(highp sampler2D m, int width, int i, vec3 light[36]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 36; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
vec3 cgaprt_probe_relight7(highp sampler2D m, int width, int i, vec3 light[49]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 49; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
vec3 cgaprt_probe_relight8(highp sampler2D m, int width, int i, vec3 light[64]) {
  vec3 s = cgaprt_probe_m(m, width, i) * light[0];
  for (int j = 1; j < 64; ++j) s += cgaprt_probe_m(m, width, i + j) * light[j];
  return s;
}
#endif
