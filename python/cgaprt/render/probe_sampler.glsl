// Probe-volume sampler (cgaprt.prt.probes): irradiance at a surface point from the 8 probes around
// it, weighted by trilinear weight x validity x normal side x Chebyshev visibility. The same rule,
// step by step, as the Python reference cgaprt.render.probe_sampler.probe_irradiance (its module
// docstring states it); tests/python/test_probes_glsl.py runs both on llvmpipe.
//
// Written by hand; it should become a generated family of cgaprt-gen (generator/, templates/)
// later, like sh_eval.glsl.
//
// Needs GLSL 4.30+ (std430 storage buffers) and, included before it, the generated sh_eval.glsl
// (cgaprt_sh<bands>). Defines before including: CGAPRT_PROBE_BANDS (default 3), CGAPRT_PROBE_SH
// (default cgaprt_sh3, the function of that band count), CGAPRT_PROBE_BINDING (first of three
// storage-buffer bindings, default 2).
//
// GLSL ES 3.00 (WebGL2, no storage buffers): define CGAPRT_PROBE_TEXTURES and the same three
// arrays are float textures instead, element i at texel (i % W, i / W), W =
// CGAPRT_PROBE_TEXTURE_WIDTH (default 1024): u_probe_radiance_tex (RGB per probe and coefficient, p * n^2 + k),
// u_probe_info_tex (RGBA per probe), u_probe_depth_tex (RG per probe and depth texel).
//
// Buffers, probe p = (ix * ny + iy) * nz + iz (the .npz's C order):
//   radiance: the relit radiance SH, cgaprt.prt.probes.relight(grid, R L) as float32, index
//             (p * n^2 + k) * 3 + channel;
//   info:     vec4 per probe: offset.xyz (the .npz's `offset`), w = 1 for a VALID or OFFSET probe,
//             0 otherwise;
//   depth:    vec2 per probe and octahedral texel (v * D + u): mean distance, variance (`depth`).
// Uniforms: grid origin, spacing, resolution; the depth map's D; the cosine lobe A_l per band
// (cgaprt.cosine_lobe(bands)); the normal bias (in cells of the smallest spacing; reference 0.25)
// and the side floor (0.2).

#ifndef CGAPRT_PROBE_BANDS
#define CGAPRT_PROBE_BANDS 3
#endif
#ifndef CGAPRT_PROBE_SH
#define CGAPRT_PROBE_SH cgaprt_sh3
#endif
#ifndef CGAPRT_PROBE_BINDING
#define CGAPRT_PROBE_BINDING 2
#endif
#define CGAPRT_PROBE_COEFFS (CGAPRT_PROBE_BANDS * CGAPRT_PROBE_BANDS)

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
vec3 cgaprt_probe_radiance_of(int i) {  // i = p * n^2 + k
    return texelFetch(u_probe_radiance_tex, cgaprt_probe_texel(i), 0).rgb;
}
vec4 cgaprt_probe_info_of(int p) { return texelFetch(u_probe_info_tex, cgaprt_probe_texel(p), 0); }
vec2 cgaprt_probe_depth_of(int i) {
    return texelFetch(u_probe_depth_tex, cgaprt_probe_texel(i), 0).rg;
}
#else
layout(std430, binding = CGAPRT_PROBE_BINDING) readonly buffer CgaprtProbeRadiance {
    float cgaprt_probe_radiance[];
};
layout(std430, binding = CGAPRT_PROBE_BINDING + 1) readonly buffer CgaprtProbeInfo {
    vec4 cgaprt_probe_info[];
};
layout(std430, binding = CGAPRT_PROBE_BINDING + 2) readonly buffer CgaprtProbeDepth {
    vec2 cgaprt_probe_depth[];
};
vec3 cgaprt_probe_radiance_of(int i) {  // i = p * n^2 + k
    return vec3(cgaprt_probe_radiance[3 * i], cgaprt_probe_radiance[3 * i + 1],
                cgaprt_probe_radiance[3 * i + 2]);
}
vec4 cgaprt_probe_info_of(int p) { return cgaprt_probe_info[p]; }
vec2 cgaprt_probe_depth_of(int i) { return cgaprt_probe_depth[i]; }
#endif

uniform vec3 u_probe_origin;
uniform vec3 u_probe_spacing;
uniform ivec3 u_probe_resolution;
uniform int u_probe_depth_resolution;
uniform float u_probe_lobe[CGAPRT_PROBE_BANDS];
uniform float u_probe_normal_bias;
uniform float u_probe_side_floor;

// The texel of unit direction d on the z-up octahedral map (cgaprt.prt.probes.octahedral_texel).
int cgaprt_probe_octahedral_texel(vec3 d, int res) {
    vec3 p = d / (abs(d.x) + abs(d.y) + abs(d.z));
    float fx = p.x, fy = p.y;
    if (p.z < 0.0) {
        fx = (1.0 - abs(p.y)) * (p.x >= 0.0 ? 1.0 : -1.0);
        fy = (1.0 - abs(p.x)) * (p.y >= 0.0 ? 1.0 : -1.0);
    }
    int u = clamp(int((fx + 1.0) * 0.5 * float(res)), 0, res - 1);
    int v = clamp(int((fy + 1.0) * 0.5 * float(res)), 0, res - 1);
    return v * res + u;
}

// Irradiance (no albedo, no 1/pi) at point x with normal n; weighted = false: plain trilinear.
vec3 cgaprt_probe_irradiance(vec3 x, vec3 n, bool weighted) {
    n = normalize(n);
    float sh[CGAPRT_PROBE_COEFFS];
    CGAPRT_PROBE_SH(n, sh);
    for (int l = 0; l < CGAPRT_PROBE_BANDS; ++l)
        for (int m = -l; m <= l; ++m) sh[l * (l + 1) + m] *= u_probe_lobe[l];
    ivec3 res = u_probe_resolution;
    float cell = min(u_probe_spacing.x, min(u_probe_spacing.y, u_probe_spacing.z));
    vec3 xb = x + u_probe_normal_bias * cell * n;
    vec3 g = (xb - u_probe_origin) / u_probe_spacing - 0.5;
    ivec3 i0 = clamp(ivec3(floor(g)), ivec3(0), max(res - 2, ivec3(0)));
    vec3 f = clamp(g - vec3(i0), 0.0, 1.0);
    int dres = u_probe_depth_resolution;
    vec3 sum_w = vec3(0.0), sum_usable = vec3(0.0), sum_tri = vec3(0.0);
    float w_total = 0.0, usable_total = 0.0;
    for (int c = 0; c < 8; ++c) {
        ivec3 o = ivec3((c >> 2) & 1, (c >> 1) & 1, c & 1);
        ivec3 idx = min(i0 + o, res - 1);
        vec3 t3 = mix(1.0 - f, f, vec3(o));
        float tri = t3.x * t3.y * t3.z;
        int p = (idx.x * res.y + idx.y) * res.z + idx.z;
        vec3 e = vec3(0.0);
        for (int k = 0; k < CGAPRT_PROBE_COEFFS; ++k)
            e += sh[k] * cgaprt_probe_radiance_of(p * CGAPRT_PROBE_COEFFS + k);
        sum_tri += tri * e;
        if (!weighted) continue;
        vec4 info = cgaprt_probe_info_of(p);
        vec3 probe = u_probe_origin + (vec3(idx) + 0.5) * u_probe_spacing + info.xyz;
        vec3 to_probe = probe - xb;
        float r = length(to_probe);
        vec3 dir = r > 1e-12 ? to_probe / r : vec3(0.0);
        float side = max(0.0, dot(dir, n)) + u_probe_side_floor;
        side *= side;
        int texel = cgaprt_probe_octahedral_texel(r > 1e-12 ? -dir : vec3(0.0, 0.0, 1.0), dres);
        vec2 moments = cgaprt_probe_depth_of(p * dres * dres + texel);
        float var = max(moments.y, 1e-8);
        float d = max(r - moments.x, 0.0);
        float cheb = var / (var + d * d);
        float vis = r <= moments.x ? 1.0 : cheb * cheb * cheb;
        float w = side * vis;
        if (w < 0.2) w = w * w * w / 0.04;
        w *= tri * info.w;
        sum_w += w * e;
        w_total += w;
        sum_usable += tri * info.w * e;
        usable_total += tri * info.w;
    }
    if (!weighted) return sum_tri;
    if (w_total > 0.0) return sum_w / w_total;
    if (usable_total > 0.0) return sum_usable / usable_total;
    return sum_tri;
}
