// cgaprt viewer, probe volumes (WebGL2): objects moving through a CGAPRT_probe_volume, lit per pixel
// by the generated glsl/probe_irradiance.glsl (its CGAPRT_PROBE_TEXTURES path),
// and the probes themselves drawn as small spheres shaded by their own irradiance.
//
// Frames: the scene and the objects are in glTF world (y-up); the probes' SH and depth maps are in
// the bake's z-up frame (config.probes.sh_from_gltf, F), so the shaders take points and normals
// there as F d, and the light is rotated there by the extra rotor sh_rotor * q (the rotation pass
// of viewer.js does it with the scene's other rotors).
//
// Relight: a float pass, one fragment per (probe p, coefficient k), writes sum_j M[p][k][j] (R L)_j
// into the radiance texture, M read from the .glb's transfer accessor as it is; it runs when the
// light's rotor or the rotation method changes.
'use strict';

const PROBE_TEX_WIDTH = 1024;  // CGAPRT_PROBE_TEXTURE_WIDTH: element i at texel (i % W, i / W)

// Unit sphere (latitude-longitude) and unit cube (flat faces) as triangle lists.
function probeSphereMesh(rings, segments) {
  const pos = [];
  for (let r = 0; r <= rings; ++r) {
    for (let s = 0; s <= segments; ++s) {
      const th = (Math.PI * r) / rings, ph = (2 * Math.PI * s) / segments;
      pos.push(Math.sin(th) * Math.cos(ph), Math.cos(th), Math.sin(th) * Math.sin(ph));
    }
  }
  const idx = [];
  for (let r = 0; r < rings; ++r) {
    for (let s = 0; s < segments; ++s) {
      const a = r * (segments + 1) + s, b = a + segments + 1;
      idx.push(a, a + 1, b, a + 1, b + 1, b);
    }
  }
  return { position: new Float32Array(pos), normal: new Float32Array(pos), index: new Uint16Array(idx) };
}

function probeBoxMesh() {
  const pos = [], nrm = [], idx = [];
  for (let axis = 0; axis < 3; ++axis) {
    for (const sign of [1, -1]) {
      const u = (axis + 1) % 3, v = (axis + 2) % 3, k = pos.length / 3;
      for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
        const p = [0, 0, 0], n = [0, 0, 0];
        p[axis] = sign; p[u] = a * sign; p[v] = b;
        n[axis] = sign;
        pos.push(...p); nrm.push(...n);
      }
      idx.push(k, k + 1, k + 2, k, k + 2, k + 3);
    }
  }
  return { position: new Float32Array(pos), normal: new Float32Array(nrm), index: new Uint16Array(idx) };
}

function probeShaderHead(snippets, bands) {
  return `#version 300 es
precision highp float;
precision highp int;
#define CGAPRT_PROBE_TEXTURES 1
#define CGAPRT_PROBE_TEXTURE_WIDTH ${PROBE_TEX_WIDTH}
#define CGAPRT_PROBE_BANDS ${bands}
${snippets.probe_irradiance}
uniform mat3 u_sh_from_gltf;  // F: glTF world -> the bake's frame (GLSL mat3 is column-major)
uniform float u_albedo;
`;
}

// The moving objects: per-pixel cgaprt_probe_irradiance at the fragment's point and normal.
const PROBE_OBJECT_VERT = `#version 300 es
uniform mat4 u_view_proj;
uniform vec3 u_centre;
uniform float u_scale;
in vec3 a_position;
in vec3 a_normal;
out vec3 v_world;
out vec3 v_normal;
void main() {
  v_world = u_centre + u_scale * a_position;
  v_normal = a_normal;
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}`;

function probeObjectFrag(snippets, bands) {
  return `${probeShaderHead(snippets, bands)}
uniform vec3 u_centre;
uniform int u_sphere;  // 1: the normal is the exact sphere's, from the centre
in vec3 v_world;
in vec3 v_normal;
out vec4 f_color;
void main() {
  vec3 n = u_sphere == 1 ? v_world - u_centre : v_normal;
  vec3 e = cgaprt_probe_irradiance(u_sh_from_gltf * v_world, u_sh_from_gltf * n, true);
  f_color = vec4(u_albedo / 3.14159265358979 * e, 1.0);
}`;
}

// The probes: one instance per probe at its baked position, shaded by its own irradiance E_p(n).
function probeDotVert(snippets, bands) {
  return `${probeShaderHead(snippets, bands)}
uniform mat4 u_view_proj;
uniform float u_scale;
in vec3 a_position;
out vec3 v_normal;
flat out int v_probe;
void main() {
  int p = gl_InstanceID, nz = u_probe_resolution.z, ny = u_probe_resolution.y;
  vec3 idx = vec3(float(p / (ny * nz)), float((p / nz) % ny), float(p % nz));
  vec3 bake = u_probe_origin + (idx + 0.5) * u_probe_spacing + cgaprt_probe_info_of(p).xyz;
  vec3 world = transpose(u_sh_from_gltf) * bake;
  v_normal = a_position;
  v_probe = p;
  gl_Position = u_view_proj * vec4(world + u_scale * a_position, 1.0);
}`;
}

function probeDotFrag(snippets, bands) {
  return `${probeShaderHead(snippets, bands)}
in vec3 v_normal;
flat in int v_probe;
out vec4 f_color;
void main() {
  float basis[CGAPRT_PROBE_COEFFS];
  CGAPRT_PROBE_BASIS(normalize(u_sh_from_gltf * v_normal), basis);
  vec3 e = cgaprt_probe_irradiance_of(v_probe, basis);
  f_color = vec4(u_albedo / 3.14159265358979 * e, 1.0);
}`;
}

function relightFrag(bands) {
  const n2 = bands * bands;
  return `#version 300 es
precision highp float;
precision highp int;
uniform highp sampler2D u_m;        // M, element (p n^2 + k) n^2 + j
uniform highp sampler2D u_rotated;  // the rotation pass's output
uniform int u_row;                  // its first row of the probes' light (3 rows: r, g, b)
uniform int u_count;                // probes x n^2
out vec4 f_value;
ivec2 at(int i) { return ivec2(i % ${PROBE_TEX_WIDTH}, i / ${PROBE_TEX_WIDTH}); }
void main() {
  int i = int(gl_FragCoord.y) * ${PROBE_TEX_WIDTH} + int(gl_FragCoord.x);
  if (i >= u_count) { f_value = vec4(0.0); return; }
  vec3 s = vec3(0.0);
  for (int j = 0; j < ${n2}; ++j) {
    vec3 l = vec3(texelFetch(u_rotated, ivec2(j, u_row), 0).r, texelFetch(u_rotated, ivec2(j, u_row + 1), 0).r,
                  texelFetch(u_rotated, ivec2(j, u_row + 2), 0).r);
    s += texelFetch(u_m, at(i * ${n2} + j), 0).r * l;
  }
  f_value = vec4(s, 1.0);
}`;
}

// The probe passes of the WebGL2 renderer. volume: the .glb's probe arrays (viewer.js, probeVolume).
function createProbePasses(gl, config, volume, snippets, compile, quadVert) {
  const pc = config.probes, bands = config.bands, n2 = bands * bands;
  const [nx, ny, nz] = pc.resolution, count = nx * ny * nz, d = pc.depth_resolution;
  const F = pc.sh_from_gltf;  // rows
  const rows = (n) => Math.ceil(n / PROBE_TEX_WIDTH);
  const texture = (internal, format, type, n, comps, data) => {
    const t = gl.createTexture(), h = rows(n);
    const full = new data.constructor(PROBE_TEX_WIDTH * h * comps);
    full.set(data);
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texStorage2D(gl.TEXTURE_2D, 1, internal, PROBE_TEX_WIDTH, h);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, PROBE_TEX_WIDTH, h, format, type, full);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    return t;
  };
  const mTex = texture(gl.R32F, gl.RED, gl.FLOAT, count * n2 * n2, 1, volume.transfer);
  const info = new Float32Array(4 * count);  // offset in the bake frame, usable (valid or offset)
  for (let p = 0; p < count; ++p) {
    const o = volume.offset.subarray(3 * p, 3 * p + 3);
    for (let a = 0; a < 3; ++a) info[4 * p + a] = F[a][0] * o[0] + F[a][1] * o[1] + F[a][2] * o[2];
    info[4 * p + 3] = volume.state[p] <= 1 ? 1 : 0;
  }
  const infoTex = texture(gl.RGBA32F, gl.RGBA, gl.FLOAT, count, 4, info);
  const depthTex = texture(gl.RG16F, gl.RG, gl.HALF_FLOAT, count * d * d, 2, volume.depth);
  const radTex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, radTex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, PROBE_TEX_WIDTH, rows(count * n2));
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  const radFbo = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, radFbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, radTex, 0);

  const relight = compile(gl, quadVert, relightFrag(bands));
  const object = compile(gl, PROBE_OBJECT_VERT, probeObjectFrag(snippets, bands));
  const dot = compile(gl, probeDotVert(snippets, bands), probeDotFrag(snippets, bands));
  const upload = (prog, mesh) => {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    for (const [name, data] of [['a_position', mesh.position], ['a_normal', mesh.normal]]) {
      const loc = gl.getAttribLocation(prog.prog, name);
      if (loc < 0) continue;
      gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
    }
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.index, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    return { vao, count: mesh.index.length };
  };
  const sphere = upload(object, probeSphereMesh(32, 64));
  const box = upload(object, probeBoxMesh());
  const dotMesh = upload(dot, probeSphereMesh(6, 10));
  const fT = new Float32Array([F[0][0], F[1][0], F[2][0], F[0][1], F[1][1], F[2][1], F[0][2], F[1][2], F[2][2]]);

  function bindSampler(prog) {
    const u = prog.uniforms;
    gl.useProgram(prog.prog);
    gl.uniform3fv(u.u_probe_origin, pc.origin);
    gl.uniform3fv(u.u_probe_spacing, pc.spacing);
    gl.uniform3iv(u.u_probe_resolution, pc.resolution);
    gl.uniform1i(u.u_probe_depth_resolution, d);
    gl.uniform1f(u.u_probe_normal_bias, pc.normal_bias);
    gl.uniform1f(u.u_probe_side_floor, pc.side_floor);
    gl.uniformMatrix3fv(u.u_sh_from_gltf, false, fT);
    gl.uniform1f(u.u_albedo, pc.albedo);
    [radTex, infoTex, depthTex].forEach((t, k) => { gl.activeTexture(gl.TEXTURE2 + k); gl.bindTexture(gl.TEXTURE_2D, t); });
    if (u.u_probe_radiance_tex) gl.uniform1i(u.u_probe_radiance_tex, 2);
    if (u.u_probe_info_tex) gl.uniform1i(u.u_probe_info_tex, 3);
    if (u.u_probe_depth_tex) gl.uniform1i(u.u_probe_depth_tex, 4);
  }

  return {
    // M (R L) into the radiance texture; rotTex row `row`..row+2 hold (R L) in the bake frame
    relight(rotTex, row) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, radFbo);
      gl.viewport(0, 0, PROBE_TEX_WIDTH, rows(count * n2));
      gl.disable(gl.DEPTH_TEST);
      gl.useProgram(relight.prog);
      gl.bindVertexArray(null);
      gl.activeTexture(gl.TEXTURE1);
      gl.bindTexture(gl.TEXTURE_2D, rotTex);
      gl.activeTexture(gl.TEXTURE2);
      gl.bindTexture(gl.TEXTURE_2D, mTex);
      gl.uniform1i(relight.uniforms.u_rotated, 1);
      gl.uniform1i(relight.uniforms.u_m, 2);
      gl.uniform1i(relight.uniforms.u_row, row);
      gl.uniform1i(relight.uniforms.u_count, count * n2);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    },
    // into the bound multisampled target, depth test on: the objects, and the probes if asked
    draw(viewProj, movers, showProbes) {
      bindSampler(object);
      gl.uniformMatrix4fv(object.uniforms.u_view_proj, false, viewProj);
      [[sphere, pc.sphere_radius, 1], [box, pc.box_half, 0]].forEach(([mesh, scale, isSphere], i) => {
        gl.uniform3fv(object.uniforms.u_centre, movers[i]);
        gl.uniform1f(object.uniforms.u_scale, scale);
        gl.uniform1i(object.uniforms.u_sphere, isSphere);
        gl.bindVertexArray(mesh.vao);
        gl.drawElements(gl.TRIANGLES, mesh.count, gl.UNSIGNED_SHORT, 0);
      });
      if (showProbes) {
        bindSampler(dot);
        gl.uniformMatrix4fv(dot.uniforms.u_view_proj, false, viewProj);
        gl.uniform1f(dot.uniforms.u_scale, 0.15 * Math.min(...pc.spacing));
        gl.bindVertexArray(dotMesh.vao);
        gl.drawElementsInstanced(gl.TRIANGLES, dotMesh.count, gl.UNSIGNED_SHORT, 0, count);
      }
      gl.bindVertexArray(null);
    },
    count,
  };
}

// The objects' centres at time t (s) on config.probes' ellipse, the box half a loop behind.
function probeMovers(pc, t) {
  const c = pc.path_centre, [ax, az] = pc.path_axes;
  return [0, Math.PI].map((phase) => {
    const a = (2 * Math.PI * t) / pc.path_period + phase;
    return [c[0] + ax * Math.cos(a), c[1], c[2] + az * Math.sin(a)];
  });
}
