"""GLSL 4.50 programs of the renderer (the one place shader text lives).

Memory layout shared with renderer.py (std430 storage buffers, tightly packed float arrays):
  binding 0  cgaprt_transfer[V * n2]  row-major (V, n^2) float32: T_v[i] at v * n2 + i
  binding 1  cgaprt_light[n2 * 3]     row-major (n^2, 3) float32: L_i = (r, g, b) at 3 i
gl_VertexID is the fetched index in indexed draws, so it addresses the vertex's transfer row.
"""

from __future__ import annotations

from importlib import resources

from ..core.conventions import bands_from_count

# The PRT vertex shader: the generated snippet (generated/glsl/sh_eval.glsl, from specs/sh_eval.cga)
# provides cgaprt_prt_shadeN(t, light) = sum_i t[i] * light[i]; only the buffer fetch is written
# here.
_PRT_VERT = """
#version 450 core
layout(std430, binding = 0) readonly buffer cgaprt_transfer_buf {{ float cgaprt_transfer[]; }};
layout(std430, binding = 1) readonly buffer cgaprt_light_buf {{ float cgaprt_light[]; }};
uniform mat4 u_mvp;
in vec3 in_position;
out vec3 v_radiance;
{snippet}
void main() {{
    float t[{n2}];
    vec3 light[{n2}];
    int base = gl_VertexID * {n2};
    for (int i = 0; i < {n2}; ++i) {{
        t[i] = cgaprt_transfer[base + i];
        light[i] = vec3(cgaprt_light[3 * i], cgaprt_light[3 * i + 1], cgaprt_light[3 * i + 2]);
    }}
    v_radiance = cgaprt_prt_shade{bands}(t, light);
    gl_Position = u_mvp * vec4(in_position, 1.0);
}}
"""

_COLOR_VERT = """
#version 450 core
uniform mat4 u_mvp;
in vec3 in_position;
in vec3 in_color;
out vec3 v_radiance;
void main() {
    v_radiance = in_color;
    gl_Position = u_mvp * vec4(in_position, 1.0);
}
"""

_FRAG = """
#version 450 core
in vec3 v_radiance;
out vec4 f_color;
void main() { f_color = vec4(v_radiance, 1.0); }
"""


def generated_snippet(name: str) -> str:
    """Text of an installed generated GLSL file (cgaprt/glsl/<name>)."""
    return resources.files("cgaprt").joinpath("glsl", name).read_text(encoding="utf-8")


def prt_program(n2: int) -> tuple[str, str]:
    """(vertex, fragment) source of the PRT program for n2 = bands^2 coefficients."""
    bands = bands_from_count(n2, "transfer vector")
    return _PRT_VERT.format(snippet=generated_snippet("sh_eval.glsl"), n2=n2, bands=bands), _FRAG


def color_program() -> tuple[str, str]:
    """(vertex, fragment) source of the per-vertex colour program."""
    return _COLOR_VERT, _FRAG
