// generated from specs/texel_transfer.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:fbaa57bc4270dd34
// regenerate: cgaprt-gen specs/texel_transfer.cga --out generated
// Per-texel PRT lookup (specs/texel_transfer.cga, generator/families/texel_transfer.py; the Python reference: cgaprt.prt.texels.shade_texels).
// Valid as GLSL 330 core, 450 and 300 es; concatenate freely (guarded). Symbols are prefixed cgaprt_.
//
// Define CGAPRT_TEXEL_BANDS (1..8, default 3) before including. The texture: the (H, W, n^2)
// transfer of a bake-texels .npz as a sampler2DArray of CGAPRT_TEXEL_LAYERS = ceil(n^2 / 4) RGBA
// layers (cgaprt.io.gltf_extensions.texel_layers: layer k holds coefficients 4k .. 4k + 3, zero past
// n^2; rows in file order, row 0 = v 0, no flip), linear filtering without mipmaps, clamp to edge;
// an RGB transfer (H, W, n^2, 3) has the R layers, then the G, then the B. A quantised file's values
// are dequantised (q * scale + bias) before the upload.
// The light: light[i] the RGB of coefficient i of the radiance SH in the bake's frame (z-up, no
// Condon-Shortley phase), rotated by the caller, zero past n^2.
// cgaprt_texel_radiance(tex, uv, light) = sum_i T(uv)[i] light[i];
// cgaprt_texel_radiance_rgb(tex, uv, light): channel c = sum_i T_c(uv)[i] light[i].c.
#ifndef CGAPRT_TEXEL_TRANSFER_GLSL
#define CGAPRT_TEXEL_TRANSFER_GLSL

#ifndef CGAPRT_TEXEL_BANDS
#define CGAPRT_TEXEL_BANDS 3
#endif
#if CGAPRT_TEXEL_BANDS < 1 || CGAPRT_TEXEL_BANDS > 8
#error CGAPRT_TEXEL_BANDS must be 1 to 8
#endif
#define CGAPRT_TEXEL_LAYERS ((CGAPRT_TEXEL_BANDS * CGAPRT_TEXEL_BANDS + 3) / 4)

// One layer's term (specs/texel_transfer.cga): t0 .. t3 the texel's coefficients 4k .. 4k + 3,
// l0 .. l3 the light's.
vec3 cgaprt_texel_layer(float t0, float t1, float t2, float t3, vec3 l0, vec3 l1, vec3 l2, vec3 l3) {
  return l0 * t0 + l1 * t1 + l2 * t2 + l3 * t3;
}

vec3 cgaprt_texel_radiance(highp sampler2DArray tex, vec2 uv, vec3 light[CGAPRT_TEXEL_LAYERS * 4]) {
  vec3 rgb = vec3(0.0);
  for (int k = 0; k < CGAPRT_TEXEL_LAYERS; ++k) {
    vec4 t = texture(tex, vec3(uv, float(k)));
    rgb += cgaprt_texel_layer(t.x, t.y, t.z, t.w, light[4 * k], light[4 * k + 1], light[4 * k + 2],
                              light[4 * k + 3]);
  }
  return rgb;
}

vec3 cgaprt_texel_radiance_rgb(highp sampler2DArray tex, vec2 uv, vec3 light[CGAPRT_TEXEL_LAYERS * 4]) {
  vec3 rgb = vec3(0.0);
  for (int k = 0; k < CGAPRT_TEXEL_LAYERS; ++k) {
    vec3 l0 = light[4 * k], l1 = light[4 * k + 1], l2 = light[4 * k + 2], l3 = light[4 * k + 3];
    vec4 r = texture(tex, vec3(uv, float(k)));
    vec4 g = texture(tex, vec3(uv, float(k + CGAPRT_TEXEL_LAYERS)));
    vec4 b = texture(tex, vec3(uv, float(k + 2 * CGAPRT_TEXEL_LAYERS)));
    rgb += vec3(cgaprt_texel_layer(r.x, r.y, r.z, r.w, l0, l1, l2, l3).r,
                cgaprt_texel_layer(g.x, g.y, g.z, g.w, l0, l1, l2, l3).g,
                cgaprt_texel_layer(b.x, b.y, b.z, b.w, l0, l1, l2, l3).b);
  }
  return rgb;
}

#endif  // CGAPRT_TEXEL_TRANSFER_GLSL
