// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// The GLSL snippet sh_band1.glsl as C++ strings, for engines that compile shaders at run time. The
// text is split at line ends into 1 piece(s) of at most 16000 characters (compilers need
// not accept longer literals; MSVC does not): pass sh_band1_pieces to
// glShaderSource(shader, sh_band1_piece_count, sh_band1_pieces, nullptr) after your #version
// piece, or take the joined text from sh_band1().
#pragma once
#include <cstddef>
#include <string>

namespace cgaprt {
namespace glsl {

constexpr const char* sh_band1_pieces[] = {
    R"cgaprt_glsl(// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// The paper's band-1 CGA-SH values (specs/sh_eval.cga).
// Valid as GLSL 330 core, 450 and 300 es; concatenate freely (guarded). Symbols are prefixed cgaprt_.
#ifndef CGAPRT_SH_BAND1_GLSL
#define CGAPRT_SH_BAND1_GLSL

// Band-1 CGA-SH values (the paper's Section 3.1, specs/sh_eval.cga): y1m1, y10, y11 =
// Y_1^-1, Y_1^0, Y_1^1 at the unit direction s; no Condon-Shortley phase; z-up.
void cgaprt_sh_band1(vec3 s, out float y1m1, out float y10, out float y11) {
  float s_x = s[0];
  float s_y = s[1];
  float s_z = s[2];
  float t0 = 0.48860252;
  y1m1 = t0 * s_y;
  y10 = t0 * s_z;
  y11 = t0 * s_x;
}

#endif  // CGAPRT_SH_BAND1_GLSL
)cgaprt_glsl",
};
constexpr std::size_t sh_band1_piece_count = 1;

inline const std::string& sh_band1() {
  static const std::string text = [] {
    std::string s;
    for (const char* piece : sh_band1_pieces) s += piece;
    return s;
  }();
  return text;
}

}  // namespace glsl
}  // namespace cgaprt
