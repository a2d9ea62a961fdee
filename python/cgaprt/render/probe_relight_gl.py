"""The probe relight on the GPU: a fragment pass of the generated GLSL (cgaprt/glsl/
probe_relight.glsl, from specs/probe_relight.cga) that writes the relit probe texture from M and the
light, on any OpenGL 4.5 context (renderer.gl_context: Mesa llvmpipe without a GPU).

Layout (docs/probes.md, "Relight kernels"): M is an R32F texture ``width`` texels wide, entry
(p K + k) K + j of the float32 array (probes, K, K) at texel (i % width, i / width), K = bands^2;
the relit texture is RGBA32F of the same width, texel p K + k holding (sum_j M[p][k][j] L[j], 1),
and (0, 0, 0, 0) past the last probe. The light (K, 3) is a uniform array; rotate it first
(cgaprt.rotate) for M (R L).
"""

from __future__ import annotations

import numpy as np

from ..core import validate
from .shaders import generated_snippet

_VERT = """#version 330 core
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
"""

_FRAG = """#version 330 core
uniform highp sampler2D u_m;
uniform int u_width;
uniform int u_texels;
uniform vec3 u_light[{k}];
out vec4 f_relit;
{snippet}
void main() {{
  int t = int(gl_FragCoord.y) * u_width + int(gl_FragCoord.x);
  f_relit = t < u_texels ? vec4(cgaprt_probe_relight{bands}(u_m, u_width, t * {k}, u_light), 1.0)
                         : vec4(0.0);
}}
"""


def relight_fragment_shader(bands: int) -> str:
    """The pass's fragment shader at `bands` bands (the installed generated snippet inside)."""
    snippet = generated_snippet("probe_relight.glsl")
    return _FRAG.format(snippet=snippet, bands=bands, k=bands * bands)


class ProbeRelightPass:
    """M uploaded once; run(light) draws the relit texture, read() returns it as (..., K, 3)."""

    def __init__(self, ctx, transfer: np.ndarray, width: int = 2048):
        m = np.ascontiguousarray(transfer, np.float32)
        if m.ndim < 2 or m.shape[-1] != m.shape[-2]:
            raise ValueError(f"transfer: expected shape (..., K, K), got {m.shape}")
        self.k = m.shape[-1]
        self.bands = int(round(np.sqrt(self.k)))
        if self.bands * self.bands != self.k or not 1 <= self.bands <= 8:
            raise ValueError(f"transfer: K = {self.k} is not bands^2 for bands in 1..8")
        self.width = validate.integer("width", width, 1, ctx.info["GL_MAX_TEXTURE_SIZE"])
        self.shape = m.shape[:-1] + (3,)
        self.texels = m.size // self.k
        flat = np.zeros(-(-m.size // self.width) * self.width, np.float32)
        flat[: m.size] = m.ravel()
        self.m_tex = ctx.texture((self.width, flat.size // self.width), 1, flat, dtype="f4")
        rows = -(-self.texels // self.width)
        self.out = ctx.texture((self.width, rows), 4, dtype="f4")
        for tex in (self.m_tex, self.out):
            tex.filter = (ctx.NEAREST, ctx.NEAREST)
        self.fbo = ctx.framebuffer(color_attachments=[self.out])
        self.prog = ctx.program(
            vertex_shader=_VERT, fragment_shader=relight_fragment_shader(self.bands)
        )
        self.prog["u_m"].value = 0
        self.prog["u_width"].value = self.width
        self.prog["u_texels"].value = self.texels
        self.vao = ctx.vertex_array(self.prog, [])
        self.ctx = ctx

    def run(self, light) -> None:
        """Draw the relit texture for the light (K, 3) (queued: ctx.finish() waits for it)."""
        lit = np.asarray(light, np.float32)
        if lit.shape != (self.k, 3):
            raise ValueError(f"light: expected shape ({self.k}, 3), got {lit.shape}")
        self.prog["u_light"].write(np.ascontiguousarray(lit).tobytes())
        self.fbo.use()
        self.fbo.viewport = (0, 0, self.out.width, self.out.height)
        self.m_tex.use(0)
        self.vao.render(self.ctx.TRIANGLES, vertices=3)

    def read(self) -> np.ndarray:
        """The relit texture's RGB as float32 (..., K, 3) (the probes' radiance)."""
        data = np.frombuffer(self.fbo.read(components=4, dtype="f4"), np.float32)
        return data.reshape(-1, 4)[: self.texels, :3].reshape(self.shape).copy()

    def release(self) -> None:
        for obj in (self.vao, self.prog, self.fbo, self.out, self.m_tex):
            obj.release()
