"""The OpenGL 4.5 program of render_texels: per-pixel texel transfer through texel_transfer.glsl
(the same lookup the viewer's WebGL2 page compiles); the texture's layers are
cgaprt.io.gltf_extensions.texel_layers."""

from __future__ import annotations

from importlib import resources

__all__ = ["glsl_source", "program"]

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
uniform vec3 u_texel_light[CGAPRT_TEXEL_LAYERS * 4];  // coefficient i's RGB; zero past n^2
in vec2 v_uv;
out vec4 f_color;
void main() { f_color = vec4(cgaprt_texel_radiance(v_uv, u_texel_light), 1.0); }
"""


def glsl_source() -> str:
    """Text of texel_transfer.glsl as installed beside this module."""
    here = resources.files(__package__)
    return here.joinpath("texel_transfer.glsl").read_text(encoding="utf-8")


def program(n2: int, channels: int = 1) -> tuple[str, str]:
    """(vertex, fragment) source for n2 coefficients per texel and 1 or 3 channels."""
    head = f"#version 450 core\n#define CGAPRT_TEXEL_COEFFS {n2}\n"
    frag = head + f"#define CGAPRT_TEXEL_CHANNELS {channels}\n" + glsl_source() + _FRAG_MAIN
    return _VERT, frag
