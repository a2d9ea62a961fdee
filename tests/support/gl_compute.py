"""Run GLSL for real on the machine's OpenGL 4.5 (Mesa llvmpipe without a GPU) via moderngl +
EGL."""

import numpy as np
import pytest


def gl_context():
    moderngl = pytest.importorskip("moderngl")
    try:
        return moderngl.create_standalone_context(backend="egl", require=450)
    except Exception as exc:  # no EGL / no GL 4.5 on this machine
        pytest.skip(f"no OpenGL 4.5 context through EGL: {exc}")


def run_compute(
    ctx, snippet: str, body: str, inputs: np.ndarray, n_items: int, n_out: int
) -> np.ndarray:
    """Run `body` (GLSL statements using uint i, float inp[], float outp[]) once per item."""
    src = f"""#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer In {{ float inp[]; }};
layout(std430, binding = 1) writeonly buffer Out {{ float outp[]; }};
{snippet}
void main() {{
  uint i = gl_GlobalInvocationID.x;
  if (i >= {n_items}u) return;
  {body}
}}
"""
    shader = ctx.compute_shader(src)
    buf_in = ctx.buffer(np.ascontiguousarray(inputs, dtype=np.float32).tobytes())
    buf_out = ctx.buffer(reserve=n_items * n_out * 4)
    buf_in.bind_to_storage_buffer(0)
    buf_out.bind_to_storage_buffer(1)
    shader.run(group_x=(n_items + 63) // 64)
    ctx.finish()
    return np.frombuffer(buf_out.read(), dtype=np.float32).reshape(n_items, n_out)
