// generated from specs/probe_relight.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:15b8a8853b2528b9
// regenerate: cgaprt-gen specs/probe_relight.cga --out generated
// Probe-volume relight, radiance = M L (specs/probe_relight.cga, docs/probes.md).
// cgaprt_probe_relightN(m, width, i, light), K = N*N: sum_j M[p][k][j] light[j] for i = (p K + k) K,
// the texel p K + k of the relit texture (probe p, coefficient k). M: a float texture `width` wide,
// entry e at (e % width, e / width); one division per call, rows wrap by a compare. Valid as GLSL
// 330 core, 450 and 300 es; guarded.
#ifndef CGAPRT_PROBE_RELIGHT_GLSL
#define CGAPRT_PROBE_RELIGHT_GLSL
vec3 cgaprt_probe_relight1(highp sampler2D m, int width, int i, vec3 light[1]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 1; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
vec3 cgaprt_probe_relight2(highp sampler2D m, int width, int i, vec3 light[4]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 4; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
vec3 cgaprt_probe_relight3(highp sampler2D m, int width, int i, vec3 light[9]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 9; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
vec3 cgaprt_probe_relight4(highp sampler2D m, int width, int i, vec3 light[16]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 16; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
vec3 cgaprt_probe_relight5(highp sampler2D m, int width, int i, vec3 light[25]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 25; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
vec3 cgaprt_probe_relight6(highp sampler2D m, int width, int i, vec3 light[36]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 36; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
vec3 cgaprt_probe_relight7(highp sampler2D m, int width, int i, vec3 light[49]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 49; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
vec3 cgaprt_probe_relight8(highp sampler2D m, int width, int i, vec3 light[64]) {
  ivec2 e = ivec2(i % width, i / width);
  vec3 s = vec3(0);
  for (int j = 0; j < 64; ++j, ++e.x) {
    if (e.x == width) e = ivec2(0, e.y + 1);
    s += texelFetch(m, e, 0).r * light[j];
  }
  return s;
}
#endif
