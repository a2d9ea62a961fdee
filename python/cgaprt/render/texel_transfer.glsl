// Per-texel PRT lookup (cgaprt.prt.texels): exit radiance = sum_i T(uv)[i] * L[i].
//
// Written by hand; it should become a generated family of cgaprt-gen (generator/, templates/)
// later, like sh_eval.glsl. The Python reference it matches is cgaprt.prt.texels.shade_texels.
//
// Upload: the (H, W, n^2) transfer of a bake-texels .npz as a sampler2DArray of
// CGAPRT_TEXEL_LAYERS = ceil(n^2 / 4) RGBA16F layers (layer k holds coefficients 4k .. 4k + 3,
// zero past n^2; an RGB transfer, CGAPRT_TEXEL_CHANNELS 3: the R layers, then the G, then the B), rows in file order (row 0 = v 0, no flip), GL_LINEAR filtering (not mipmapped:
// the gutters are only padding texels wide), GL_CLAMP_TO_EDGE. For a quantised file, upload
// the dequantised values (q * scale + bias) or apply scale and bias here.
//
// Light: the n^2 SH coefficients of the light per colour channel (z-up, no Condon-Shortley
// phase: the convention of the bake), rotated into the mesh's frame by the caller and passed in
// (zero past n^2): a uniform in cgaprt render (render/texel_program.py), fetched from the rotation
// pass's texture in the viewer (render/web/texels.js).

#ifndef CGAPRT_TEXEL_COEFFS
#define CGAPRT_TEXEL_COEFFS 9
#endif
#ifndef CGAPRT_TEXEL_CHANNELS
#define CGAPRT_TEXEL_CHANNELS 1
#endif
#define CGAPRT_TEXEL_LAYERS ((CGAPRT_TEXEL_COEFFS + 3) / 4)

uniform sampler2DArray u_texel_transfer;

vec3 cgaprt_texel_radiance(vec2 uv, vec3 light[CGAPRT_TEXEL_LAYERS * 4]) {
    vec3 rgb = vec3(0.0);
    for (int k = 0; k < CGAPRT_TEXEL_LAYERS; ++k) {
        vec4 t = texture(u_texel_transfer, vec3(uv, float(k)));
#if CGAPRT_TEXEL_CHANNELS == 3
        // RGB transfer: channel c's layers follow the previous channel's
        vec4 g = texture(u_texel_transfer, vec3(uv, float(k + CGAPRT_TEXEL_LAYERS)));
        vec4 b = texture(u_texel_transfer, vec3(uv, float(k + 2 * CGAPRT_TEXEL_LAYERS)));
        mat4x3 l = mat4x3(light[4 * k], light[4 * k + 1], light[4 * k + 2], light[4 * k + 3]);
        rgb += vec3(dot(t, transpose(l)[0]), dot(g, transpose(l)[1]), dot(b, transpose(l)[2]));
#else
        rgb += t.x * light[4 * k + 0] + t.y * light[4 * k + 1] + t.z * light[4 * k + 2]
             + t.w * light[4 * k + 3];
#endif
    }
    return rgb;
}
