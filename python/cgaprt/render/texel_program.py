"""The OpenGL 4.5 program of render_texels: per-pixel texel transfer through the generated lookup
(glsl/texel_transfer.glsl, from specs/texel_transfer.cga; the viewer's WebGL2 page compiles the
same functions); the texture's layers are cgaprt.io.gltf_extensions.texel_layers."""

from __future__ import annotations

import math

from .shaders import generated_snippet

__all__ = ["program"]

_VERT = """#version 450 core
uniform mat4 u_mvp;
in vec3 in_position;
in vec2 in_uv;
out vec2 v_uv;
void main() {
    v_uv = in_uv;
    gl_Position = u_mvp * vec4(in_position, 1.0);
}
"""

_FRAG_MAIN = """
uniform highp sampler2DArray u_texel_transfer;
uniform vec3 u_texel_light[CGAPRT_TEXEL_LAYERS * 4];  // coefficient i's RGB; zero past n^2
in vec2 v_uv;
out vec4 f_color;
void main() {{
    f_color = vec4({function}(u_texel_transfer, v_uv, u_texel_light), 1.0);
}}
"""


def program(n2: int, channels: int = 1) -> tuple[str, str]:
    """(vertex, fragment) source for n2 coefficients per texel and 1 or 3 channels (the light
    uniform holds ceil(n2 / 4) * 4 RGB entries, zero past n2)."""
    head = f"#version 450 core\n#define CGAPRT_TEXEL_BANDS {math.isqrt(n2)}\n"
    function = "cgaprt_texel_radiance_rgb" if channels == 3 else "cgaprt_texel_radiance"
    return _VERT, head + generated_snippet("texel_transfer.glsl") + _FRAG_MAIN.format(
        function=function
    )
