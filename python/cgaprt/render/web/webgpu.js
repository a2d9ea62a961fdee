// cgaprt viewer, WebGPU renderer (?gpu=webgpu): the WebGL2 renderer's three passes (viewer.js) with
// the generated WGSL snippets. Same frames, rotors and display transform; what differs:
// - the light rotation is a compute pass, one invocation per (object, channel) writing all n^2
//   coefficients to a storage buffer (WebGL2: one fragment per coefficient);
// - the transfer vectors are a storage buffer read by vertex index (WebGPU allows 8 vertex
//   buffers, too few for the 16 four-coefficient attributes of 8 bands);
// - the multisampled radiance target is RGBA16F (WebGPU cannot multisample RGBA32F);
// - clip-space depth is [0, w], not [-w, w]: the vertex shader maps config.json's OpenGL matrix.
// Same frames as viewer.js: glTF world (y-up), rotors (w, x, y, z), g(s) = f(R^-1 s).

const PRT = (s, bands) => {
  const n2 = bands * bands;
  return `${s.sh_eval}
struct Object { view_proj: mat4x4f, model: mat4x4f, index: u32 }
@group(0) @binding(0) var<uniform> obj: Object;
@group(0) @binding(1) var<storage, read> rotated: array<f32>;   // rotation pass: [(3 o + ch) n^2 + i]
@group(0) @binding(2) var<storage, read> transfer: array<f32>;  // this object's: [vertex n^2 + i]
struct Varying { @builtin(position) pos: vec4f, @location(0) radiance: vec3f }
@vertex fn vs(@location(0) position: vec3f, @builtin(vertex_index) v: u32) -> Varying {
  var t: array<f32, ${n2}>;
  var light: array<vec3f, ${n2}>;
  let base = 3u * ${n2}u * obj.index;
  for (var i = 0u; i < ${n2}u; i++) {
    t[i] = transfer[${n2}u * v + i];
    light[i] = vec3f(rotated[base + i], rotated[base + ${n2}u + i], rotated[base + ${2 * n2}u + i]);
  }
  let p = obj.view_proj * obj.model * vec4f(position, 1.0);
  return Varying(vec4f(p.xy, 0.5 * (p.z + p.w), p.w), cgaprt_prt_shade${bands}(t, light));
}
@fragment fn fs(@location(0) radiance: vec3f) -> @location(0) vec4f { return vec4f(radiance, 1.0); }`;
};

const ROTATE = (s, bands) => {
  const n2 = bands * bands;
  return `${s.rotate}
${s.rotate_paper}
struct Params { method: u32, rows: u32 }  // method 0: exact, 1: the paper's; rows: 3 * objects
@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> rotors: array<vec4f>;  // per object (w, x, y, z)
@group(0) @binding(2) var<storage, read> light: array<vec4f>;   // rgb, unrotated
@group(0) @binding(3) var<storage, read_write> rotated: array<f32>;
@compute @workgroup_size(64) fn main(@builtin(global_invocation_id) gid: vec3u) {
  let row = gid.x;
  if (row >= params.rows) { return; }
  var c: array<f32, ${n2}>;
  for (var k = 0u; k < ${n2}u; k++) { c[k] = light[k][row % 3u]; }
  var r: array<f32, ${n2}>;
  if (params.method == 0u) { r = cgaprt_sh_rotate${bands}(rotors[row / 3u], c); }
  else { r = cgaprt_sh_rotate_paper${bands}(rotors[row / 3u], c); }
  for (var i = 0u; i < ${n2}u; i++) { rotated[${n2}u * row + i] = r[i]; }
}`;
};

const DISPLAY = (s, bands) => {
  const n2 = bands * bands;
  return `${s.sh_eval}
struct Display { inv_view_proj: mat4x4f, env_rotor: vec4f, flat_bg: vec4f, exposure: f32, tonemap: u32, background: u32 }
@group(0) @binding(0) var<uniform> d: Display;
@group(0) @binding(1) var radiance: texture_2d<f32>;
@group(0) @binding(2) var<storage, read> light: array<vec4f>;
struct Quad { @builtin(position) pos: vec4f, @location(0) ndc: vec2f }
@vertex fn vs(@builtin(vertex_index) i: u32) -> Quad {
  let p = vec2f(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
  return Quad(vec4f(p, 0.0, 1.0), p);
}
fn srgb(x: vec3f) -> vec3f {
  let c = clamp(x, vec3f(0.0), vec3f(1.0));
  return select(1.055 * pow(c, vec3f(1.0 / 2.4)) - 0.055, 12.92 * c, c <= vec3f(0.0031308));
}
fn display(radiance: vec3f) -> vec3f {
  var x = max(radiance * d.exposure, vec3f(0.0));
  if (d.tonemap == 1u) { x = x / (1.0 + x); }
  return srgb(x);
}
fn rotate_inverse(q: vec4f, v: vec3f) -> vec3f {  // R(q)^-1 v
  let u = -q.yzw;
  return v + 2.0 * cross(u, cross(u, v) + q.x * v);
}
@fragment fn fs(f: Quad) -> @location(0) vec4f {
  let c = textureLoad(radiance, vec2i(f.pos.xy), 0);
  var bg = d.flat_bg.rgb;
  if (d.background == 1u) {  // the OpenGL matrix's inverse: NDC depth -1 (near) and 1 (far)
    let far = d.inv_view_proj * vec4f(f.ndc, 1.0, 1.0);
    let near = d.inv_view_proj * vec4f(f.ndc, -1.0, 1.0);
    var sh = cgaprt_sh${bands}(rotate_inverse(d.env_rotor, normalize(far.xyz / far.w - near.xyz / near.w)));
    var env = vec3f(0.0);
    for (var i = 0u; i < ${n2}u; i++) { env += sh[i] * light[i].rgb; }
    bg = display(env);
  }
  let a = clamp(c.a, 0.0, 1.0);
  return vec4f(display(c.rgb) * a + bg * (1.0 - a), 1.0);
}`;
};

// A renderer like viewer.js's createWebGL2, or null when the browser gives no WebGPU adapter
// (checked before the canvas gets a context, so that WebGL2 can still take it).
export async function createWebGPU(canvas, config, objects, snippets) {
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) return null;
  const device = await adapter.requestDevice();
  device.addEventListener('uncapturederror', (e) => {
    document.getElementById('error').textContent = `cgaprt viewer (WebGPU): ${e.error.message}`;
  });
  const bands = config.bands, n2 = bands * bands, [w, h] = config.size;
  const format = navigator.gpu.getPreferredCanvasFormat();
  const context = canvas.getContext('webgpu');
  context.configure({ device, format, alphaMode: 'opaque' });
  const U = GPUBufferUsage;

  const shader = async (code) => {
    const module = device.createShaderModule({ code });
    const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
    if (errors.length) throw new Error(`WGSL: ${errors[0].lineNum}:${errors[0].linePos}: ${errors[0].message}`);
    return module;
  };
  const buffer = (data, usage) => {  // a buffer holding data (padded to 4 bytes)
    const b = device.createBuffer({ size: Math.ceil(data.byteLength / 4) * 4, usage, mappedAtCreation: true });
    new data.constructor(b.getMappedRange(), 0, data.length).set(data);
    b.unmap();
    return b;
  };
  const entries = (...resources) => resources.map((resource, binding) => ({ binding, resource }));

  const light = buffer(new Float32Array(config.light.flatMap((rgb) => [...rgb, 0])), U.STORAGE);
  const rotors = device.createBuffer({ size: 16 * objects.length, usage: U.STORAGE | U.COPY_DST });
  const params = device.createBuffer({ size: 16, usage: U.UNIFORM | U.COPY_DST });
  const rotated = device.createBuffer({ size: 4 * 3 * n2 * objects.length, usage: U.STORAGE });
  const rotate = device.createComputePipeline({ layout: 'auto', compute: { module: await shader(ROTATE(snippets, bands)), entryPoint: 'main' } });
  const rotateGroup = device.createBindGroup({
    layout: rotate.getBindGroupLayout(0),
    entries: entries({ buffer: params }, { buffer: rotors }, { buffer: light }, { buffer: rotated }),
  });

  const samples = 4;
  const prtModule = await shader(PRT(snippets, bands));
  const prt = device.createRenderPipeline({
    layout: 'auto',
    vertex: { module: prtModule, entryPoint: 'vs', buffers: [{ arrayStride: 12, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x3' }] }] },
    fragment: { module: prtModule, entryPoint: 'fs', targets: [{ format: 'rgba16float' }] },
    primitive: { topology: 'triangle-list' },
    depthStencil: { format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'less' },
    multisample: { count: samples },
  });
  const viewProj = new Float32Array(config.view_proj);
  const meshes = objects.map((o, index) => {
    const count = o.position.data.length / 3, t = new Float32Array(count * n2);
    o.transfer.forEach((acc, k) => {  // attribute _PRT_Tk holds coefficients 4k .. 4k + size - 1
      for (let v = 0; v < count; ++v) for (let c = 0; c < acc.size; ++c) t[n2 * v + 4 * k + c] = acc.data[acc.size * v + c];
    });
    const uniforms = device.createBuffer({ size: 144, usage: U.UNIFORM | U.COPY_DST });
    device.queue.writeBuffer(uniforms, 0, viewProj);
    device.queue.writeBuffer(uniforms, 128, new Uint32Array([index]));
    return {
      uniforms,
      position: buffer(o.position.data, U.VERTEX),
      indices: buffer(o.indices.data, U.INDEX),
      indexFormat: o.indices.data instanceof Uint32Array ? 'uint32' : 'uint16',
      count: o.indices.data.length,
      group: device.createBindGroup({
        layout: prt.getBindGroupLayout(0),
        entries: entries({ buffer: uniforms }, { buffer: rotated }, { buffer: buffer(t, U.STORAGE) }),
      }),
    };
  });
  const target = (fmt, usage, count) => device.createTexture({ size: [w, h], format: fmt, usage, sampleCount: count }).createView();
  const msColor = target('rgba16float', GPUTextureUsage.RENDER_ATTACHMENT, samples);
  const msDepth = target('depth24plus', GPUTextureUsage.RENDER_ATTACHMENT, samples);
  const resolved = target('rgba16float', GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING, 1);

  const dispModule = await shader(DISPLAY(snippets, bands));
  const disp = device.createRenderPipeline({
    layout: 'auto',
    vertex: { module: dispModule, entryPoint: 'vs' },
    fragment: { module: dispModule, entryPoint: 'fs', targets: [{ format }] },
    primitive: { topology: 'triangle-list' },
  });
  const dispUniforms = device.createBuffer({ size: 112, usage: U.UNIFORM | U.COPY_DST });
  device.queue.writeBuffer(dispUniforms, 0, new Float32Array(config.inv_view_proj));
  device.queue.writeBuffer(dispUniforms, 80, new Float32Array(config.flat_background));
  const dispGroup = device.createBindGroup({
    layout: disp.getBindGroupLayout(0),
    entries: entries({ buffer: dispUniforms }, resolved, { buffer: light }),
  });

  function draw(f) {
    device.queue.writeBuffer(rotors, 0, f.lightRotors);
    device.queue.writeBuffer(params, 0, new Uint32Array([f.method, 3 * objects.length]));
    meshes.forEach((m, i) => device.queue.writeBuffer(m.uniforms, 64, f.models[i]));
    device.queue.writeBuffer(dispUniforms, 64, f.envRotor);
    const tail = new ArrayBuffer(12);
    new Float32Array(tail, 0, 1)[0] = f.exposure;
    new Uint32Array(tail, 4, 2).set([f.tonemap, f.background]);
    device.queue.writeBuffer(dispUniforms, 96, tail);

    const enc = device.createCommandEncoder();
    const cp = enc.beginComputePass();
    cp.setPipeline(rotate);
    cp.setBindGroup(0, rotateGroup);
    cp.dispatchWorkgroups(Math.ceil((3 * objects.length) / 64));
    cp.end();
    const rp = enc.beginRenderPass({
      colorAttachments: [{ view: msColor, resolveTarget: resolved, clearValue: [0, 0, 0, 0], loadOp: 'clear', storeOp: 'discard' }],
      depthStencilAttachment: { view: msDepth, depthClearValue: 1.0, depthLoadOp: 'clear', depthStoreOp: 'discard' },
    });
    rp.setPipeline(prt);
    for (const m of meshes) {
      rp.setBindGroup(0, m.group);
      rp.setVertexBuffer(0, m.position);
      rp.setIndexBuffer(m.indices, m.indexFormat);
      rp.drawIndexed(m.count);
    }
    rp.end();
    const dp = enc.beginRenderPass({
      colorAttachments: [{ view: context.getCurrentTexture().createView(), clearValue: [0, 0, 0, 1], loadOp: 'clear', storeOp: 'store' }],
    });
    dp.setPipeline(disp);
    dp.setBindGroup(0, dispGroup);
    dp.draw(3);
    dp.end();
    device.queue.submit([enc.finish()]);
  }
  return { name: 'webgpu', draw, rotationMs: () => null, untimed: 'n/a (not timed in the WebGPU path)' };
}
