// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// The paper's band-1 CGA-SH values (specs/sh_eval.cga).
// WGSL (WebGPU, naga, Tint). WGSL has no preprocessor: include each file once; the files concatenate
// freely. Symbols are prefixed cgaprt_; outputs are written through ptr<function, f32> parameters.

// Band-1 CGA-SH values (the paper's Section 3.1, specs/sh_eval.cga): y1m1, y10, y11 =
// Y_1^-1, Y_1^0, Y_1^1 at the unit direction s; no Condon-Shortley phase; z-up.
fn cgaprt_sh_band1(s: vec3<f32>, y1m1: ptr<function, f32>, y10: ptr<function, f32>, y11: ptr<function, f32>) {
  let s_x = s[0];
  let s_y = s[1];
  let s_z = s[2];
  let t0 = 0.48860252f;
  *y1m1 = t0 * s_y;
  *y10 = t0 * s_z;
  *y11 = t0 * s_x;
}
