"""The generated probe sampler's GLSL (glsl/probe_irradiance.glsl, its storage-buffer path), run on
Mesa llvmpipe, equals the Python reference cgaprt.render.probe_sampler.probe_irradiance (float32
against float64), weighted and plain trilinear, at points all over a room with a box (one probe
offset out of the box)."""

import numpy as np
import pytest
from cgaprt.prt.probes import relight
from cgaprt.render.probe_sampler import glsl_buffers, probe_irradiance, probe_sampler_glsl
from gl_compute import gl_context
from probe_scenes import room_with_a_box

pytestmark = pytest.mark.gl


def run(ctx, buffers, points, normals):
    src = f"""#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer In {{ float inp[]; }};
layout(std430, binding = 1) writeonly buffer Out {{ float outp[]; }};
{probe_sampler_glsl()}
void main() {{
  uint i = gl_GlobalInvocationID.x;
  if (i >= {len(points)}u) return;
  vec3 x = vec3(inp[6u*i], inp[6u*i+1u], inp[6u*i+2u]);
  vec3 n = vec3(inp[6u*i+3u], inp[6u*i+4u], inp[6u*i+5u]);
  vec3 a = cgaprt_probe_irradiance(x, n, true), b = cgaprt_probe_irradiance(x, n, false);
  for (int c = 0; c < 3; ++c) {{ outp[6u*i + uint(c)] = a[c]; outp[6u*i + 3u + uint(c)] = b[c]; }}
}}
"""
    shader = ctx.compute_shader(src)
    for name in ("u_probe_origin", "u_probe_spacing", "u_probe_resolution"):
        shader[name].value = tuple(buffers[name].tolist())
    shader["u_probe_depth_resolution"].value = int(buffers["u_probe_depth_resolution"])
    shader["u_probe_normal_bias"].value = 0.25
    shader["u_probe_side_floor"].value = 0.2
    data = np.concatenate([points, normals], axis=1).astype(np.float32)
    bufs = [ctx.buffer(data.tobytes()), ctx.buffer(reserve=len(points) * 24)]
    bufs += [ctx.buffer(buffers[k].tobytes()) for k in ("radiance", "info", "depth")]
    for binding, b in enumerate(bufs):
        b.bind_to_storage_buffer(binding)
    shader.run(group_x=(len(points) + 63) // 64)
    ctx.finish()
    out = np.frombuffer(bufs[1].read(), dtype=np.float32).reshape(len(points), 6)
    for b in bufs:
        b.release()
    return out[:, :3], out[:, 3:]


def test_glsl_sampler_equals_the_python_reference():
    ctx = gl_context()
    grid, light = room_with_a_box()
    rad = relight(grid, light)
    rng = np.random.default_rng(5)
    points = rng.uniform(0.02, 0.98, (2000, 3))
    points[:500, 2] = 0.0  # on the floor, looking up
    normals = rng.normal(size=(2000, 3))
    normals[:500] = [0, 0, 1]
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    got_w, got_t = run(ctx, glsl_buffers(grid, rad), points, normals)
    want_w = probe_irradiance(grid, points, normals, radiance=rad)
    want_t = probe_irradiance(grid, points, normals, radiance=rad, rule="trilinear")
    scale = np.abs(want_t).max()
    assert np.abs(want_w - want_t).max() > 0.05 * scale  # the weights matter at these points
    np.testing.assert_allclose(got_t, want_t, rtol=0, atol=1e-5 * scale)
    np.testing.assert_allclose(got_w, want_w, rtol=0, atol=1e-4 * scale)
    ctx.release()
