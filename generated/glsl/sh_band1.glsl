// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// The paper's band-1 CGA-SH values (specs/sh_eval.cga).
// Valid as GLSL 330 core, 450 and 300 es; concatenate freely (guarded). Symbols are prefixed cgaprt_.
#ifndef CGAPRT_SH_BAND1_GLSL
#define CGAPRT_SH_BAND1_GLSL

// Band-1 CGA-SH values (the paper's Section 3.1, specs/sh_eval.cga): y1m1, y10, y11 =
// Y_1^-1, Y_1^0, Y_1^1 at the unit direction s; no Condon-Shortley phase; z-up.
void cgaprt_sh_band1(vec3 s, out float y1m1, out float y10, out float y11) {
  float s_x = s[0];
  float s_y = s[1];
  float s_z = s[2];
  float t0 = 0.48860252;
  y1m1 = t0 * s_y;
  y10 = t0 * s_z;
  y11 = t0 * s_x;
}

#endif  // CGAPRT_SH_BAND1_GLSL
