// Texel transfer in the WebGL2 viewer: the objects whose primitive carries CGAPRT_texel_transfer
// (config.texels, checked by the server: render/viewer_texels.py) are shaded per pixel, the
// bilinear lookup of the coefficient texture at the interpolated lightmap UV dotted with the
// light (the generated glsl/texel_transfer.glsl, served from the package), as `cgaprt render
// --texels`.
//
// The texture is the .glb's one accessor of ceil(n^2/4) RGBA layers (an RGB transfer: one per
// channel, config.texels.textures R, G, B, uploaded one after the other), as an RGBA16F
// TEXTURE_2D_ARRAY (float16 words as they are; float32 and the quantised codes as float values,
// the latter dequantised here: value = q * scale + bias), linear, clamp to edge, no mipmaps.
// The coefficients are in the bake's z-up frame: each texel object's light rotor gets sh_rotor
// in front (viewer.js), and the fragment shader reads the rotated light from the rotation pass.
'use strict';

function texelShaders(bands, channels, glsl) {
  const n2 = bands * bands;
  const vs = `#version 300 es
precision highp float;
uniform mat4 u_view_proj;
uniform mat4 u_model;
in vec3 a_position;
in vec2 a_uv;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = u_view_proj * u_model * vec4(a_position, 1.0);
}`;
  const fs = `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2DArray;
#define CGAPRT_TEXEL_BANDS ${bands}
${glsl}
uniform highp sampler2DArray u_texel_transfer;
uniform highp sampler2D u_rotated;  // the rotation pass's output: row 3 o + channel, column i
uniform int u_object;
in vec2 v_uv;
out vec4 f_color;
void main() {
  vec3 light[CGAPRT_TEXEL_LAYERS * 4];
  for (int i = ${n2}; i < CGAPRT_TEXEL_LAYERS * 4; ++i) light[i] = vec3(0.0);
  for (int i = 0; i < ${n2}; ++i)
    light[i] = vec3(texelFetch(u_rotated, ivec2(i, 3 * u_object), 0).r, texelFetch(u_rotated, ivec2(i, 3 * u_object + 1), 0).r,
                    texelFetch(u_rotated, ivec2(i, 3 * u_object + 2), 0).r);
  f_color = vec4(cgaprt_texel_radiance${channels === 3 ? '_rgb' : ''}(u_texel_transfer, v_uv, light), 1.0);
}`;
  return [vs, fs];
}

// Channel c's texture values for texSubImage3D: [data, type] (scale and bias of channel c at
// c * n2 + i).
function texelValues(gl, t, raw, n2, c) {
  if (t.encoding === 'float16') return [raw, gl.HALF_FLOAT];
  if (t.encoding === 'float32') return [raw, gl.FLOAT];
  const out = new Float32Array(raw.length), perLayer = 4 * t.width * t.height;
  for (let e = 0; e < raw.length; ++e) {
    const i = 4 * Math.floor(e / perLayer) + (e % 4);
    out[e] = i < n2 ? raw[e] * t.scale[c * n2 + i] + t.bias[c * n2 + i] : 0;
  }
  return [out, gl.FLOAT];
}

// The pass: draw(viewProj, models, rotTex) draws every texel object into the bound target.
function createTexelPass(gl, config, objects, accessor, glsl, compile) {
  const t = config.texels, n2 = config.bands * config.bands;
  const prog = compile(gl, ...texelShaders(config.bands, t.channels, glsl));
  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D_ARRAY, tex);
  gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA16F, t.width, t.height, t.layers * t.channels);
  t.textures.forEach((index, c) => {
    const [data, type] = texelValues(gl, t, accessor(index).data, n2, c);
    gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, c * t.layers, t.width, t.height, t.layers, gl.RGBA, type, data);
  });
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  const meshes = [];
  objects.forEach((o, index) => {
    if (!t.objects[index]) return;
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    for (const [name, acc] of [['a_position', o.position], ['a_uv', accessor(o.attributes[`TEXCOORD_${t.tex_coord}`])]]) {
      const loc = gl.getAttribLocation(prog.prog, name);
      gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
      gl.bufferData(gl.ARRAY_BUFFER, acc.data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, acc.size, gl.FLOAT, false, 0, 0);
    }
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, o.indices.data, gl.STATIC_DRAW);
    const indexType = o.indices.data instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
    meshes.push({ index, vao, indexType, count: o.indices.data.length });
  });
  gl.bindVertexArray(null);

  function draw(viewProj, models, rotTex) {
    gl.useProgram(prog.prog);
    const u = prog.uniforms;
    gl.uniformMatrix4fv(u.u_view_proj, false, viewProj);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, rotTex);
    gl.uniform1i(u.u_rotated, 1);
    gl.activeTexture(gl.TEXTURE2);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, tex);
    gl.uniform1i(u.u_texel_transfer, 2);
    for (const m of meshes) {
      gl.uniformMatrix4fv(u.u_model, false, models[m.index]);
      gl.uniform1i(u.u_object, m.index);
      gl.bindVertexArray(m.vao);
      gl.drawElements(gl.TRIANGLES, m.count, m.indexType, 0);
    }
  }
  return { draw, drawn: (i) => !!t.objects[i] };
}
