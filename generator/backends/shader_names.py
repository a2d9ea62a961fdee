"""Reserved words of WGSL and HLSL that identifiers.py (the C++ and GLSL rules every spec name
obeys) lets through, e.g. `point`, `line`, `sample`, `self`. The WGSL and HLSL backends print such
a name of a spec with the prefix cgaprt_ (a prefix no spec name may carry, so no two names meet):
the parameters keep their order, so callers see the same functions."""

from __future__ import annotations

import re

# WGSL (W3C WGSL, "Keywords" and "Reserved Words"), and select: the printer's ternary.
WGSL_RESERVED = frozenset(
    """
alias break case const const_assert continue continuing default diagnostic discard else enable
false fn for if let loop override requires return struct switch true var while
NULL Self abstract active alignas alignof as asm asm_fragment async attribute auto await become
binding_array cast catch class co_await co_return co_yield coherent column_major common compile
compile_fragment concept const_cast consteval constexpr constinit crate debugger decltype delete
demote demote_to_helper do dynamic_cast enum explicit export extends extern external fallthrough
filter final finally friend from fxgroup get goto groupshared highp impl implements import inline
instanceof interface layout lowp macro macro_rules match mediump meta mod module move mut mutable
namespace new nil noexcept noinline nointerpolation noperspective null nullptr of operator package
packoffset partition pass patch pixelfragment precise precision premerge priv protected pub public
readonly ref regardless register reinterpret_cast require resource restrict self set shared sizeof
smooth snorm static static_assert static_cast std subroutine super target template this
thread_local throw trait try type typedef typeid typename typeof union unless unorm unsafe unsized
use using varying virtual volatile wgsl where with writeonly yield
select f32 f16 i32 u32 bool array atomic ptr sampler vec2 vec3 vec4 mat2x2 mat3x3 mat4x4
vec2f vec3f vec4f
""".split()
)

# HLSL keywords and reserved words (Microsoft's "Reserved words" and "Keywords" pages) that are
# not C++ or GLSL ones already, and the built-in scalar, vector and matrix types (_HLSL_TYPE).
HLSL_RESERVED = frozenset(
    """
AppendStructuredBuffer BlendState Buffer ByteAddressBuffer cbuffer centroid column_major compile
compile_fragment CompileShader ComputeShader ConsumeStructuredBuffer DepthStencilState
DepthStencilView discard DomainShader dword export fxgroup GeometryShader groupshared half
Hullshader HullShader in inout InputPatch interface line lineadj linear LineStream matrix
nointerpolation noperspective NULL out OutputPatch packoffset pass pixelfragment PixelShader point
PointStream precise RasterizerState RenderTargetView register row_major RWBuffer
RWByteAddressBuffer RWStructuredBuffer RWTexture1D RWTexture1DArray RWTexture2D RWTexture2DArray
RWTexture3D sample sampler SamplerState SamplerComparisonState shared snorm stateblock
stateblock_state string StructuredBuffer tbuffer technique technique10 technique11 texture
Texture1D Texture1DArray Texture2D Texture2DArray Texture2DMS Texture2DMSArray Texture3D
TextureCube TextureCubeArray triangle triangleadj TriangleStream uniform unorm vector
vertexfragment VertexShader globallycoherent nointerpolation sampler1D sampler2D sampler3D
samplerCUBE sampler_state lerp saturate rsqrt mad
""".split()
)
_HLSL_TYPE = re.compile(
    r"(bool|int|uint|dword|half|float|double|min16float|min10float|min16int|min12int|min16uint|"
    r"int16_t|uint16_t|int64_t|uint64_t|float16_t|float64_t)([1-4](x[1-4])?)?\Z"
)


def wgsl_name(name: str) -> str:
    return "cgaprt_" + name if name in WGSL_RESERVED else name


def hlsl_name(name: str) -> str:
    return "cgaprt_" + name if name in HLSL_RESERVED or _HLSL_TYPE.match(name) else name
