"""Which names may appear in generated code: the one place for the C++ and GLSL reserved words.

A spec's input and output names (and the names derived from them: s_x, v_e12) and a plain spec's
file name (its kernel's name) become identifiers in C++ and GLSL, so each must be legal in both:
an identifier, not a keyword or reserved word of either language, not a macro of the headers the
kernels include, and none of the reserved patterns (a double underscore, a leading underscore
followed by a capital, the gl_ prefix of GLSL; cgaprt_/CGAPRT_ are the generated code's own).
"""

from __future__ import annotations

import re

CPP_KEYWORDS = frozenset(
    """
alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t
char32_t
class compl concept const consteval constexpr constinit const_cast continue co_await co_return
co_yield decltype default delete do double dynamic_cast else enum explicit export extern false float
for friend goto if inline int long mutable namespace new noexcept not not_eq nullptr operator or
or_eq private protected public register reinterpret_cast requires return short signed sizeof static
static_assert static_cast struct switch template this thread_local throw true try typedef typeid
typename union unsigned using virtual void volatile wchar_t while xor xor_eq final override import
module
""".split()
)

# Reserved words of GLSL 4.60 and GLSL ES 3.00 (keywords, type names, words reserved for the
# future).
GLSL_KEYWORDS = frozenset(
    """
attribute const uniform varying buffer shared coherent volatile restrict readonly writeonly
atomic_uint
layout centroid flat smooth noperspective patch sample invariant precise break continue do for while
switch case default if else subroutine in out inout int void bool true false float double discard
return lowp mediump highp precision struct common partition active asm class union enum typedef
template this resource goto inline noinline public static extern external interface long short half
fixed unsigned superp input output filter sizeof cast namespace using sampler3DRect
vec2 vec3 vec4 dvec2 dvec3 dvec4 bvec2 bvec3 bvec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 uint
hvec2 hvec3 hvec4 fvec2 fvec3 fvec4
mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4
dmat2 dmat3 dmat4 dmat2x2 dmat2x3 dmat2x4 dmat3x2 dmat3x3 dmat3x4 dmat4x2 dmat4x3 dmat4x4
sampler1D sampler2D sampler3D samplerCube sampler1DShadow sampler2DShadow samplerCubeShadow
sampler1DArray sampler2DArray sampler1DArrayShadow sampler2DArrayShadow samplerCubeArray
samplerCubeArrayShadow sampler2DRect sampler2DRectShadow samplerBuffer sampler2DMS sampler2DMSArray
isampler1D isampler2D isampler3D isamplerCube isampler1DArray isampler2DArray isamplerCubeArray
isampler2DRect isamplerBuffer isampler2DMS isampler2DMSArray usampler1D usampler2D usampler3D
usamplerCube usampler1DArray usampler2DArray usamplerCubeArray usampler2DRect usamplerBuffer
usampler2DMS usampler2DMSArray image1D image2D image3D imageCube image1DArray image2DArray
imageCubeArray image2DRect imageBuffer image2DMS image2DMSArray iimage1D iimage2D iimage3D
iimageCube iimage1DArray iimage2DArray iimageCubeArray iimage2DRect iimageBuffer iimage2DMS
iimage2DMSArray uimage1D uimage2D uimage3D uimageCube uimage1DArray uimage2DArray uimageCubeArray
uimage2DRect uimageBuffer uimage2DMS uimage2DMSArray samplerExternalOES sampler texture1D
""".split()
)

# Macros of <cmath>, <cerrno> and <algorithm> (glibc; g++ defaults to GNU mode), the template
# parameter of every C++ kernel, the namespace the rotation kernels share, and the functions the
# printers call (a GLSL variable of that name hides the function).
GENERATED_CODE_NAMES = frozenset(
    """
T detail std sqrt abs max min
NAN INFINITY HUGE_VAL HUGE_VALF HUGE_VALL FP_NAN FP_INFINITE FP_ZERO FP_SUBNORMAL FP_NORMAL
FP_FAST_FMA FP_FAST_FMAF FP_FAST_FMAL FP_ILOGB0 FP_ILOGBNAN MATH_ERRNO MATH_ERREXCEPT
math_errhandling
errno EDOM ERANGE EILSEQ assert linux unix i386
M_E M_LOG2E M_LOG10E M_LN2 M_LN10 M_PI M_PI_2 M_PI_4 M_1_PI M_2_PI M_2_SQRTPI M_SQRT2 M_SQRT1_2
""".split()
)

MAX_LENGTH = 200  # GLSL ES 3.00 allows 1024 characters; derived names add a few
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def problem(name: str) -> str | None:
    """Why `name` cannot be a generated identifier, or None when it can."""
    if not _IDENTIFIER.match(name):
        return "is not an identifier (letters, digits and '_', not starting with a digit)"
    if len(name) > MAX_LENGTH:
        return f"is {len(name)} characters long (at most {MAX_LENGTH})"
    if name in CPP_KEYWORDS:
        return "is a C++ keyword"
    if name in GLSL_KEYWORDS:
        return "is a GLSL reserved word"
    if name in GENERATED_CODE_NAMES:
        return (
            "is a name the generated code uses"
            " (a macro of its headers, T, std, detail, sqrt, abs, max, min)"
        )
    if "__" in name:
        return "contains '__' (reserved in C++ and GLSL)"
    if re.match(r"_[A-Z]", name):
        return "starts with '_' and a capital (reserved in C++)"
    if name.startswith("gl_"):
        return "starts with 'gl_' (reserved in GLSL)"
    if name.lower().startswith("cgaprt_"):
        return "starts with 'cgaprt_' (reserved for the generated code)"
    return None
