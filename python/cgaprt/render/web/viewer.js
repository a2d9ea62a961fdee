// cgaprt viewer: PRT-lit meshes of a cgaprt glTF export, drawn with WebGL2 and the generated GLSL ES
// 3.00 snippets, or (?gpu=webgpu, webgpu.js) with WebGPU and the generated WGSL; both are served
// from the installed package, not retyped here. This file holds what the two share (the scene, the
// rotors, the UI, the test hooks) and the WebGL2 renderer; probes.js adds the probe volume's moving
// objects to the WebGL2 renderer, texels.js per-pixel shading of objects with texel transfer.
//
// Frames: everything is in the glTF world frame (y-up): the transfer attributes, the light and
// every rotor. Rotors are (w, x, y, z) quaternions; rotating the light by q rotates the function,
// g(s) = f(R^-1 s). An object turned by its rotor q_o is shaded with the light rotated by q_o^-1 q
// (its baked transfer is in its rest frame): one rotation per object and frame, on the GPU.
//
// Pipeline (the same as `cgaprt render`, cgaprt/render.py): linear radiance into a 4x multisampled
// float target, resolved, then display = sRGB(tonemap(exposure * radiance)) composited over the
// background by coverage.
'use strict';

const q = {  // quaternions (w, x, y, z), Hamilton product: R(mul(a, b)) = R(a) R(b)
  mul: (a, b) => [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                  a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                  a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                  a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]],
  inv: (a) => [a[0], -a[1], -a[2], -a[3]],
  norm: (a) => { const n = Math.hypot(...a) || 1; return a.map((v) => v / n); },
  axisAngle: (ax, ang) => { const n = Math.hypot(...ax) || 1, s = Math.sin(ang / 2) / n; return [Math.cos(ang / 2), ax[0] * s, ax[1] * s, ax[2] * s]; },
  matrix: (a) => {  // 3x3 row-major
    const [w, x, y, z] = a;
    return [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)];
  },
};

// --- the GLB written by `cgaprt export` (cgaprt/gltf.py) -----------------------------------------
function parseGlb(buf) {
  const dv = new DataView(buf);
  if (buf.byteLength < 20 || dv.getUint32(0, true) !== 0x46546C67 || dv.getUint32(4, true) !== 2) throw new Error('not a glTF 2.0 binary (.glb)');
  let off = 12, json = null, bin = null;
  while (off + 8 <= buf.byteLength) {
    const len = dv.getUint32(off, true), type = dv.getUint32(off + 4, true);
    if (type === 0x4E4F534A) json = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, off + 8, len)));
    if (type === 0x004E4942) bin = buf.slice(off + 8, off + 8 + len);
    off += 8 + len;
  }
  if (!json || !bin) throw new Error('GLB without JSON or BIN chunk');
  const width = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
  const types = { 5126: Float32Array, 5125: Uint32Array, 5123: Uint16Array, 5121: Uint8Array };
  const accessor = (i) => {
    const a = json.accessors[i], v = json.bufferViews[a.bufferView];
    const T = types[a.componentType];
    return { size: width[a.type], data: new T(bin, (v.byteOffset || 0) + (a.byteOffset || 0), a.count * width[a.type]) };
  };
  const scene = json.scenes[json.scene || 0];
  const objects = scene.nodes.map((n) => {
    const node = json.nodes[n], mesh = json.meshes[node.mesh], prim = mesh.primitives[0];
    const info = mesh.extras && mesh.extras.cgaprt;
    if (!info) throw new Error(`mesh ${mesh.name}: no cgaprt transfer (export it with cgaprt export)`);
    return { name: mesh.name, info, matrix: node.matrix || [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
             attributes: prim.attributes, position: accessor(prim.attributes.POSITION), indices: accessor(prim.indices),
             transfer: info.attributes.map((name) => accessor(prim.attributes[name])) };
  });
  return { objects, accessor };
}

// The CGAPRT_probe_volume arrays the page draws with (config.probes.accessors, checked by the server).
function probeVolume(config, accessor) {
  if (!config.probes) return null;
  const a = config.probes.accessors;
  return { transfer: accessor(a.transfer).data, state: accessor(a.state).data, offset: accessor(a.offset).data,
           depth: accessor(a.depth).data };
}

// --- shaders ---------------------------------------------------------------------------------------
// The rotation pass: one fragment per (coefficient i, object o, channel ch) of an n^2 x 3*objects
// float target; each runs the generated rotation on that object's rotor and keeps r[i]. That is
// the batched "one rotor per set" case: the light is rotated once per object and frame, not per vertex.
function rotationFragmentShader(snippets, bands, objects) {
  const n2 = bands * bands;
  return `#version 300 es
precision highp float;
precision highp int;
${snippets.rotate}
${snippets.rotate_paper}
uniform vec4 u_rotors[${objects}];  // per object: the light's rotor in its frame (w, x, y, z)
uniform int u_method;               // 0: exact rotation, 1: the paper's method
uniform vec3 u_light[${n2}];
out vec4 f_value;
void main() {
  int i = int(gl_FragCoord.x), row = int(gl_FragCoord.y), o = row / 3, ch = row - 3 * o;
  float c[${n2}], r[${n2}];
  for (int k = 0; k < ${n2}; ++k) c[k] = u_light[k][ch];
  if (u_method == 0) cgaprt_sh_rotate${bands}(u_rotors[o], c, r); else cgaprt_sh_rotate_paper${bands}(u_rotors[o], c, r);
  f_value = vec4(r[i], 0.0, 0.0, 1.0);
}`;
}

// The PRT pass: T . L per vertex (cgaprt_prt_shadeN) with the object's rotated light.
function prtVertexShader(snippets, bands, groups) {
  const n2 = bands * bands;
  const attrs = groups.map((g, k) => `in ${g === 1 ? 'float' : 'vec' + g} a_t${k};`).join('\n');
  const unpack = groups.map((g, k) => (g === 1 ? [`t[${4 * k}] = a_t${k};`]
    : Array.from({ length: g }, (_, c) => `t[${4 * k + c}] = a_t${k}[${c}];`)).join(' ')).join('\n  ');
  return `#version 300 es
precision highp float;
precision highp int;
${snippets.sh_eval}
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform int u_object;
uniform highp sampler2D u_rotated;  // the rotation pass's output
in vec3 a_position;
${attrs}
out vec3 v_radiance;
void main() {
  float t[${n2}];
  ${unpack}
  vec3 light[${n2}];
  for (int i = 0; i < ${n2}; ++i)
    light[i] = vec3(texelFetch(u_rotated, ivec2(i, 3 * u_object), 0).r, texelFetch(u_rotated, ivec2(i, 3 * u_object + 1), 0).r,
                    texelFetch(u_rotated, ivec2(i, 3 * u_object + 2), 0).r);
  v_radiance = cgaprt_prt_shade${bands}(t, light);
  gl_Position = u_view_proj * u_model * vec4(a_position, 1.0);
}`;
}

const PRT_FRAG = `#version 300 es
precision highp float;
in vec3 v_radiance;
out vec4 f_color;
void main() { f_color = vec4(v_radiance, 1.0); }`;

const QUAD_VERT = `#version 300 es
out vec2 v_ndc;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  v_ndc = p;
  gl_Position = vec4(p, 0.0, 1.0);
}`;

function displayFragmentShader(snippets, bands) {
  const n2 = bands * bands;
  return `#version 300 es
precision highp float;
${snippets.sh_eval}
uniform sampler2D u_radiance;
uniform float u_exposure;
uniform int u_tonemap;      // 0: clamp, 1: reinhard (as cgaprt render)
uniform int u_background;   // 0: flat, 1: the environment's SH radiance
uniform vec3 u_flat;
uniform mat4 u_inv_view_proj;
uniform vec4 u_env_rotor;
uniform vec3 u_light[${n2}];
in vec2 v_ndc;
out vec4 f_color;
vec3 srgb(vec3 x) {
  x = clamp(x, 0.0, 1.0);
  return mix(1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, 12.92 * x, vec3(lessThanEqual(x, vec3(0.0031308))));
}
vec3 display(vec3 radiance) {
  vec3 x = max(radiance * u_exposure, 0.0);
  if (u_tonemap == 1) x = x / (1.0 + x);
  return srgb(x);
}
vec3 rotate_inverse(vec4 q, vec3 v) {  // R(q)^-1 v
  vec3 u = -q.yzw;
  return v + 2.0 * cross(u, cross(u, v) + q.x * v);
}
void main() {
  vec4 c = texelFetch(u_radiance, ivec2(gl_FragCoord.xy), 0);
  vec3 bg = u_flat;
  if (u_background == 1) {
    vec4 far = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0), near = u_inv_view_proj * vec4(v_ndc, -1.0, 1.0);
    vec3 d = normalize(far.xyz / far.w - near.xyz / near.w);
    float sh[${n2}];
    cgaprt_sh${bands}(rotate_inverse(u_env_rotor, d), sh);  // the rotated environment: L(R^-1 d)
    vec3 env = vec3(0.0);
    for (int i = 0; i < ${n2}; ++i) env += sh[i] * u_light[i];
    bg = display(env);
  }
  float a = clamp(c.a, 0.0, 1.0);
  f_color = vec4(display(c.rgb) * a + bg * (1.0 - a), 1.0);
}`;
}

function compile(gl, vs, fs) {
  const prog = gl.createProgram();
  for (const [type, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
    const s = gl.createShader(type);
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`shader: ${gl.getShaderInfoLog(s)}`);
    gl.attachShader(prog, s);
  }
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(`program: ${gl.getProgramInfoLog(prog)}`);
  const uniforms = {};
  for (let i = 0; i < gl.getProgramParameter(prog, gl.ACTIVE_UNIFORMS); ++i) {
    const name = gl.getActiveUniform(prog, i).name.replace(/\[0\]$/, '');
    uniforms[name] = gl.getUniformLocation(prog, name);
  }
  return { prog, uniforms };
}


// The WebGL2 renderer: draw(frame) renders one frame (see start() for the frame's fields).
function createWebGL2(canvas, config, objects, snippets, volume, accessor) {
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, alpha: false });
  if (!gl) throw new Error('WebGL2 is not available in this browser');
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('float render targets (EXT_color_buffer_float) are not available');
  const [w, h] = config.size;
  const n2 = config.bands * config.bands;

  const groups = objects[0].transfer.map((a) => a.size);
  const prt = compile(gl, prtVertexShader(snippets, config.bands, groups), PRT_FRAG);
  const rotors = objects.length + (volume ? 1 : 0);  // the probes' light has the last rotor
  const rot = compile(gl, QUAD_VERT, rotationFragmentShader(snippets, config.bands, rotors));
  const disp = compile(gl, QUAD_VERT, displayFragmentShader(snippets, config.bands));
  const meshes = objects.map((o) => {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const bind = (name, acc) => {
      const loc = gl.getAttribLocation(prt.prog, name);
      if (loc < 0) return;
      gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
      gl.bufferData(gl.ARRAY_BUFFER, acc.data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, acc.size, gl.FLOAT, false, 0, 0);
    };
    bind('a_position', o.position);
    o.transfer.forEach((acc, k) => bind(`a_t${k}`, acc));
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, o.indices.data, gl.STATIC_DRAW);
    const indexType = o.indices.data instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
    return { vao, indexType, count: o.indices.data.length };
  });
  gl.bindVertexArray(null);

  // 4x multisampled linear radiance, resolved into a float texture for the display pass
  const samples = Math.min(4, gl.getParameter(gl.MAX_SAMPLES));
  const msFbo = gl.createFramebuffer(), color = gl.createRenderbuffer(), depth = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, color);
  gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.RGBA32F, w, h);
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH_COMPONENT24, w, h);
  gl.bindFramebuffer(gl.FRAMEBUFFER, msFbo);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, w, h);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  const resolveFbo = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, resolveFbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  const rotTex = gl.createTexture();  // n^2 x 3*objects rotated light coefficients
  gl.bindTexture(gl.TEXTURE_2D, rotTex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, n2, 3 * rotors);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  const rotFbo = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, rotFbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, rotTex, 0);

  const lightFlat = new Float32Array(config.light.flat());
  const viewProj = new Float32Array(config.view_proj), invViewProj = new Float32Array(config.inv_view_proj);
  // GPU time of the rotation pass, where the browser has timer queries
  const timer = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  let query = null, rotationMs = null;
  const probes = volume ? createProbePasses(gl, config, volume, snippets, compile, QUAD_VERT) : null;
  const texels = config.texels ? createTexelPass(gl, config, objects, accessor, snippets.texel_transfer, compile) : null;
  let relitFor = null;  // the light rotor and method the probe radiance was relit for

  function draw(f) {
    if (timer && query && gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) {
      if (!gl.getParameter(timer.GPU_DISJOINT_EXT)) rotationMs = gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6;
      gl.deleteQuery(query);
      query = null;
    }
    const timing = timer && !query;
    if (timing) { query = gl.createQuery(); gl.beginQuery(timer.TIME_ELAPSED_EXT, query); }
    gl.bindFramebuffer(gl.FRAMEBUFFER, rotFbo);
    gl.viewport(0, 0, n2, 3 * rotors);
    gl.disable(gl.DEPTH_TEST);
    gl.useProgram(rot.prog);
    gl.bindVertexArray(null);
    gl.uniform4fv(rot.uniforms.u_rotors, f.lightRotors);
    gl.uniform1i(rot.uniforms.u_method, f.method);
    gl.uniform3fv(rot.uniforms.u_light, lightFlat);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    if (timing) gl.endQuery(timer.TIME_ELAPSED_EXT);
    const key = `${f.method} ${Array.from(f.lightRotors.subarray(4 * objects.length)).join(' ')}`;
    if (probes && key !== relitFor) { probes.relight(rotTex, 3 * objects.length); relitFor = key; }
    gl.bindFramebuffer(gl.FRAMEBUFFER, msFbo);
    gl.viewport(0, 0, w, h);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.DEPTH, 0, [1.0]);
    gl.enable(gl.DEPTH_TEST);
    gl.useProgram(prt.prog);
    gl.uniformMatrix4fv(prt.uniforms.u_view_proj, false, viewProj);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, rotTex);
    gl.uniform1i(prt.uniforms.u_rotated, 1);
    meshes.forEach((m, i) => {
      if (texels && texels.drawn(i)) return;
      gl.uniformMatrix4fv(prt.uniforms.u_model, false, f.models[i]);
      gl.uniform1i(prt.uniforms.u_object, i);
      gl.bindVertexArray(m.vao);
      gl.drawElements(gl.TRIANGLES, m.count, m.indexType, 0);
    });
    if (texels) texels.draw(viewProj, f.models, rotTex);
    if (probes) probes.draw(viewProj, f.movers, f.showProbes);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, msFbo);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, resolveFbo);
    gl.blitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.disable(gl.DEPTH_TEST);
    gl.useProgram(disp.prog);
    gl.bindVertexArray(null);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    const u = disp.uniforms;
    gl.uniform1i(u.u_radiance, 0);
    gl.uniform1f(u.u_exposure, f.exposure);
    gl.uniform1i(u.u_tonemap, f.tonemap);
    gl.uniform1i(u.u_background, f.background);
    gl.uniform3fv(u.u_flat, config.flat_background);
    gl.uniformMatrix4fv(u.u_inv_view_proj, false, invViewProj);
    gl.uniform4fv(u.u_env_rotor, f.envRotor);
    gl.uniform3fv(u.u_light, lightFlat);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }
  // ms per relight pass, the mean of `runs` passes timed to a pixel read back (a measuring hook)
  function timeRelight(runs) {
    const px = new Float32Array(4), t0 = performance.now();
    for (let r = 0; r < runs; ++r) probes.relight(rotTex, 3 * objects.length);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, px);
    relitFor = null;
    return (performance.now() - t0) / runs;
  }
  return { name: 'webgl2', draw, rotationMs: () => rotationMs, untimed: timer ? 'measuring' : 'n/a (no GPU timer queries in this browser)',
           probes: !!probes, texels: !!texels, timeRelight };
}

// --- the viewer -----------------------------------------------------------------------------------
async function start() {
  const text = (url) => fetch(url).then((r) => { if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`); return r.text(); });
  // the generated snippets of one language, from the package's glsl/ or wgsl/
  const snippets = async (lang) => {
    const [rotate, rotate_paper, sh_eval] = await Promise.all(['sh_rotate', 'sh_rotate_paper', 'sh_eval'].map((n) => text(`${lang}/${n}.${lang}`)));
    return { rotate, rotate_paper, sh_eval };
  };
  const [config, glb] = await Promise.all([
    fetch('config.json').then((r) => r.json()),
    fetch('scene.glb').then((r) => r.arrayBuffer()),
  ]);
  const { objects, accessor } = parseGlb(glb);
  const volume = probeVolume(config, accessor);
  const bands = config.bands;
  const canvas = document.getElementById('view');
  canvas.width = config.size[0];
  canvas.height = config.size[1];
  for (const o of objects) {  // the turntable pivots about the object's bounding-box centre (world)
    const p = o.position.data, m = o.matrix, lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < p.length; i += 3) {
      for (let a = 0; a < 3; ++a) {
        const v = m[a] * p[i] + m[4 + a] * p[i + 1] + m[8 + a] * p[i + 2] + m[12 + a];
        lo[a] = Math.min(lo[a], v); hi[a] = Math.max(hi[a], v);
      }
    }
    o.centre = lo.map((v, a) => (v + hi[a]) / 2);
    o.rotor = [1, 0, 0, 0];
  }

  // the page's ?gpu= wins over config.json's (`cgaprt view --gpu`); no WebGPU: WebGL2, said on the page
  const asked = new URLSearchParams(location.search).get('gpu') || config.gpu || 'webgl2';
  if (asked !== 'webgl2' && asked !== 'webgpu') throw new Error(`?gpu= must be webgl2 or webgpu, got "${asked}"`);
  let renderer = null;
  if (asked === 'webgpu') {
    if (!navigator.gpu) {
      document.getElementById('note').textContent = 'WebGPU is not available in this browser (no navigator.gpu): drawing with WebGL2';
    } else {
      const { createWebGPU } = await import('./webgpu.js');
      renderer = await createWebGPU(canvas, config, objects, await snippets('wgsl'));
      if (!renderer) document.getElementById('note').textContent = 'WebGPU gave no adapter in this browser: drawing with WebGL2';
    }
  }
  if (renderer && volume) document.getElementById('note').textContent = 'This scene has a probe volume: its moving objects and probes are drawn with WebGL2 only (?gpu=webgl2)';
  if (renderer && config.texels) document.getElementById('note').textContent = 'This scene has texel transfer: WebGPU shades it per vertex, per pixel with WebGL2 only (?gpu=webgl2)';
  if (!renderer) {
    const glsl = await snippets('glsl');
    if (volume) glsl.probe_irradiance = await text('glsl/probe_irradiance.glsl');
    if (config.texels) glsl.texel_transfer = await text('glsl/texel_transfer.glsl');
    renderer = createWebGL2(canvas, config, objects, glsl, volume, accessor);
  }

  const state = { rotor: [1, 0, 0, 0], method: 0, exposure: config.exposure, tonemap: config.tonemap === 'reinhard' ? 1 : 0,
                  background: config.background === 'env' ? 1 : 0, spin: false, spinSpeed: 0.5,
                  // the probe volume's moving objects: animated along their path, or placed (test hook)
                  animate: true, time: 0, showProbes: new URLSearchParams(location.search).get('probes') === '1' };
  let movers = config.probes ? probeMovers(config.probes, 0) : [];
  const stats = { frames: 0, fps: 0, rotationMs: null };
  let waiters = [];

  function modelMatrix(o) {  // T(c) R(q_o) T(-c) * node matrix, column-major
    const r = q.matrix(o.rotor), c = o.centre, m = o.matrix, out = new Float32Array(16);
    const a = [r[0], r[3], r[6], 0, r[1], r[4], r[7], 0, r[2], r[5], r[8], 0,
               c[0] - (r[0] * c[0] + r[1] * c[1] + r[2] * c[2]), c[1] - (r[3] * c[0] + r[4] * c[1] + r[5] * c[2]),
               c[2] - (r[6] * c[0] + r[7] * c[1] + r[8] * c[2]), 1];
    for (let i = 0; i < 4; ++i) for (let j = 0; j < 4; ++j) {
      let s = 0;
      for (let k = 0; k < 4; ++k) s += a[k * 4 + j] * m[i * 4 + k];
      out[i * 4 + j] = s;
    }
    return out;
  }

  function draw() {
    // per object; a texel object's coefficients are in the bake's z-up frame: its light goes there
    const lightRotors = objects.map((o, i) => {
      const r = q.mul(q.inv(o.rotor), state.rotor);
      return renderer.texels && config.texels.objects[i] ? q.mul(config.texels.sh_rotor, r) : r;
    });
    if (renderer.probes) lightRotors.push(q.mul(config.probes.sh_rotor, state.rotor));  // the light in the bake's frame
    renderer.draw({
      lightRotors: new Float32Array(lightRotors.flat()),
      movers,
      showProbes: state.showProbes,
      models: objects.map(modelMatrix),
      method: state.method,
      exposure: state.exposure,
      tonemap: state.tonemap,
      background: state.background,
      envRotor: new Float32Array(state.rotor),
    });
    stats.rotationMs = renderer.rotationMs();
    stats.frames += 1;
  }

  // interaction: drag = arcball on the light (in view space, mapped to world), turntable, method
  const ui = (id) => document.getElementById(id);
  const viewRot = config.view_rotation;  // 3x3 row-major world -> view
  const arc = (x, y) => {
    const r = canvas.getBoundingClientRect();
    const px = (2 * (x - r.left)) / r.width - 1, py = 1 - (2 * (y - r.top)) / r.height;
    const d = px * px + py * py;
    const v = d < 1 ? [px, py, Math.sqrt(1 - d)] : [px / Math.sqrt(d), py / Math.sqrt(d), 0];
    return [0, 1, 2].map((i) => viewRot[i] * v[0] + viewRot[3 + i] * v[1] + viewRot[6 + i] * v[2]);  // view -> world
  };
  let last = null;
  canvas.addEventListener('pointerdown', (e) => { last = arc(e.clientX, e.clientY); canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener('pointerup', () => { last = null; });
  canvas.addEventListener('pointermove', (e) => {
    if (!last) return;
    const cur = arc(e.clientX, e.clientY);
    const dot = last[0] * cur[0] + last[1] * cur[1] + last[2] * cur[2];
    const axis = [last[1] * cur[2] - last[2] * cur[1], last[2] * cur[0] - last[0] * cur[2], last[0] * cur[1] - last[1] * cur[0]];
    if (Math.hypot(...axis) > 1e-9) state.rotor = q.norm(q.mul(q.axisAngle(axis, Math.acos(Math.min(1, Math.max(-1, dot)))), state.rotor));
    last = cur;
  });
  ui('method').addEventListener('change', (e) => { state.method = e.target.value === 'paper' ? 1 : 0; });
  ui('spin').addEventListener('change', (e) => { state.spin = e.target.checked; });
  ui('exposure').value = Math.log2(state.exposure).toFixed(2);
  ui('exposure').addEventListener('input', (e) => { state.exposure = 2 ** Number(e.target.value); });
  ui('tonemap').value = state.tonemap ? 'reinhard' : 'clamp';
  ui('tonemap').addEventListener('change', (e) => { state.tonemap = e.target.value === 'reinhard' ? 1 : 0; });
  ui('background').value = state.background ? 'env' : 'flat';
  ui('background').addEventListener('change', (e) => { state.background = e.target.value === 'env' ? 1 : 0; });
  if (renderer.probes) {
    ui('probe-controls').hidden = false;
    ui('animate').checked = state.animate;
    ui('animate').addEventListener('change', (e) => { state.animate = e.target.checked; });
    ui('show-probes').checked = state.showProbes;
    ui('show-probes').addEventListener('change', (e) => { state.showProbes = e.target.checked; });
  }

  const api = renderer.name === 'webgpu' ? 'WebGPU' : 'WebGL2';
  let lastT = performance.now(), fpsT = lastT, fpsFrames = 0;
  function frame(now) {
    const dt = (now - lastT) / 1000;
    lastT = now;
    if (renderer.probes && state.animate) { state.time += dt; movers = probeMovers(config.probes, state.time); }
    if (state.spin) objects.forEach((o, i) => { o.rotor = q.norm(q.mul(q.axisAngle([0, 1, 0], state.spinSpeed * dt * (i % 2 ? -1 : 1)), o.rotor)); });
    draw();
    if (++fpsFrames >= 10) { stats.fps = (1000 * fpsFrames) / (now - fpsT); fpsT = now; fpsFrames = 0; }
    ui('rotor').textContent = state.rotor.map((v) => v.toFixed(4)).join(', ');
    const rotMs = stats.rotationMs === null ? renderer.untimed : `${stats.rotationMs.toFixed(3)} ms`;
    ui('stats').textContent = `${api}, ${stats.fps.toFixed(1)} fps; light rotation: ${rotMs} per frame on the GPU ` +
      `(${objects.length} object(s) x 3 channels, ${bands} bands; ${objects.reduce((s, o) => s + o.position.data.length / 3, 0)} vertices)`;
    const ws = waiters;
    waiters = [];
    ws.forEach((f) => f());
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);

  const rotor4 = (w_, x, y, z) => q.norm([w_, x, y, z].map(Number));
  Object.assign(window.cgaprt, {
    gpu: renderer.name,
    objects: objects.length,
    stats,
    setRotor: (w_, x, y, z) => { state.rotor = rotor4(w_, x, y, z); },
    getRotor: () => state.rotor.slice(),
    setMethod: (m) => { if (m !== 'exact' && m !== 'paper') throw new Error(`method must be "exact" or "paper", got ${m}`); state.method = m === 'paper' ? 1 : 0; ui('method').value = m; },
    setObjectRotor: (i, w_, x, y, z) => { if (!objects[i]) throw new Error(`no object ${i}`); objects[i].rotor = rotor4(w_, x, y, z); },
    setSpin: (on) => { state.spin = !!on; ui('spin').checked = !!on; },
    setExposure: (e) => { state.exposure = Number(e); },
    setBackground: (b) => { state.background = b === 'env' ? 1 : 0; ui('background').value = b; },
    nextFrame: () => new Promise((resolve) => waiters.push(resolve)),
    probes: renderer.probes,
    texels: !!renderer.texels,
    placeObject: (i, x, y, z) => {
      if (!movers[i]) throw new Error(`no moving object ${i}`);
      state.animate = false; ui('animate').checked = false;
      movers[i] = [x, y, z].map(Number);
    },
    getMovers: () => movers.map((m) => m.slice()),
    setAnimate: (on) => { state.animate = !!on; ui('animate').checked = !!on; },
    setShowProbes: (on) => { state.showProbes = !!on; ui('show-probes').checked = !!on; },
    timeRelight: (runs) => renderer.timeRelight(Number(runs) || 1),
  });
}

window.cgaprt = {};
window.cgaprt.ready = start().catch((err) => {
  document.getElementById('error').textContent = `cgaprt viewer: ${err.message}`;
  throw err;
});
