"""The generated WGSL and HLSL, executed through wgpu-py on Mesa lavapipe (Vulkan on the CPU),
equal the generated C++ (through the Python bindings) in float32, at 1..MAX_BANDS bands and in both
SH conventions. WGSL runs as WGSL (naga validates it when the module is created); HLSL is compiled
to SPIR-V by glslang's HLSL front end and runs as that SPIR-V (tests/support/wgpu_compute.py)."""

import cgaprt
import numpy as np
import pytest
from cgaprt.generator import PACKAGE
from sh_reference import random_directions
from wgpu_compute import (
    dispatch,
    hlsl_compute_source,
    hlsl_to_spirv,
    wgpu_device,
    wgsl_compute_source,
    wgsl_module,
)

LANGS = ("wgsl", "hlsl")


# Loads Mesa's lavapipe (Vulkan): tests/conftest.py runs these after every OpenGL test.
pytestmark = pytest.mark.vulkan


@pytest.fixture(scope="module")
def device():
    return wgpu_device()


@pytest.fixture(scope="module")
def run(device, tmp_path_factory):
    """run(lang, snippet, body, inputs, n_items, n_out): the compute shader's output."""

    def go(lang, snippet, body, inputs, n_items, n_out):
        if lang == "wgsl":
            module = wgsl_module(device, wgsl_compute_source(snippet, body, n_items))
        else:
            tmp = tmp_path_factory.mktemp("hlsl")
            spirv = hlsl_to_spirv(hlsl_compute_source(snippet, body, n_items), tmp)
            module = device.create_shader_module(code=spirv)
        return dispatch(device, module, inputs, n_items, n_out)

    return go


def snippet(lang: str, stem: str) -> str:
    return (PACKAGE / lang / f"{stem}.{lang}").read_text()


def _load_dir(lang: str) -> str:
    if lang == "wgsl":
        return "vec3<f32>(inp[3u*i], inp[3u*i+1u], inp[3u*i+2u])"
    return "float3(inp[3u*i], inp[3u*i+1u], inp[3u*i+2u])"


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("cs", [False, True])
def test_sh_eval_equals_cpp(run, lang, cs):
    text = snippet(lang, "sh_eval")
    d = random_directions(10_000, seed=3).astype(np.float32)
    for bands in range(1, cgaprt.MAX_BANDS + 1):
        k = bands * bands
        fn = f"cgaprt_sh{bands}{'_cs' if cs else ''}"
        if lang == "wgsl":
            body = (
                f"var sh = {fn}({_load_dir(lang)}); "
                f"for (var j = 0u; j < {k}u; j++) {{ outp[i*{k}u + j] = sh[j]; }}"
            )
        else:
            body = (
                f"float sh[{k}]; {fn}({_load_dir(lang)}, sh); "
                f"for (int j = 0; j < {k}; ++j) outp[i*{k}u + uint(j)] = sh[j];"
            )
        got = run(lang, text, body, d, len(d), k)
        want = cgaprt.sh_eval(d, bands, cs_phase=cs)
        np.testing.assert_allclose(got, want, atol=1e-5, rtol=0, err_msg=f"{lang} {fn}")


@pytest.mark.parametrize("lang", LANGS)
def test_band1_equals_cpp(run, lang):
    d = random_directions(10_000, seed=4)
    if lang == "wgsl":
        body = (
            f"var a: f32; var b: f32; var c: f32; cgaprt_sh_band1({_load_dir(lang)}, &a, &b, &c); "
            "outp[3u*i] = a; outp[3u*i+1u] = b; outp[3u*i+2u] = c;"
        )
    else:
        body = (
            f"float a, b, c; cgaprt_sh_band1({_load_dir(lang)}, a, b, c); "
            "outp[3u*i] = a; outp[3u*i+1u] = b; outp[3u*i+2u] = c;"
        )
    got = run(lang, snippet(lang, "sh_band1"), body, d, len(d), 3)
    np.testing.assert_allclose(got, cgaprt._core.sh_band1_f64(d), atol=1e-5, rtol=0)


@pytest.mark.parametrize("lang", LANGS)
def test_prt_shade_equals_cpp(run, lang):
    """cgaprt_prt_shadeN(t, light) == cgaprt.shade (float32 transfer and light)."""
    rng = np.random.default_rng(5)
    n = 1_000
    for bands in range(1, cgaprt.MAX_BANDS + 1):
        k = bands * bands
        t = rng.normal(size=(n, k)).astype(np.float32)
        light = rng.normal(size=(k, 3)).astype(np.float32)
        inputs = np.concatenate([light.ravel(), t.ravel()])
        fn = f"cgaprt_prt_shade{bands}"
        if lang == "wgsl":
            body = (
                f"var t: array<f32, {k}>; var l: array<vec3<f32>, {k}>; "
                f"for (var j = 0u; j < {k}u; j++) {{ t[j] = inp[{3 * k}u + i*{k}u + j]; "
                "l[j] = vec3<f32>(inp[3u*j], inp[3u*j+1u], inp[3u*j+2u]); } "
                f"let rgb = {fn}(t, l); outp[3u*i] = rgb.x; outp[3u*i+1u] = rgb.y; "
                "outp[3u*i+2u] = rgb.z;"
            )
        else:
            body = (
                f"float t[{k}]; float3 l[{k}]; for (uint j = 0u; j < {k}u; ++j) {{ "
                f"t[j] = inp[{3 * k}u + i*{k}u + j]; "
                "l[j] = float3(inp[3u*j], inp[3u*j+1u], inp[3u*j+2u]); } "
                f"float3 rgb = {fn}(t, l); outp[3u*i] = rgb.x; outp[3u*i+1u] = rgb.y; "
                "outp[3u*i+2u] = rgb.z;"
            )
        got = run(lang, snippet(lang, "sh_eval"), body, inputs, n, 3)
        want = cgaprt.shade(t, light)
        tol = 1e-6 * np.abs(t).sum(axis=1, keepdims=True) * np.abs(light).max()
        assert np.all(np.abs(got - want) <= tol), f"{lang} {fn}"


def rotation_body(lang: str, fn: str, k: int) -> str:
    stride = 4 + k
    if lang == "wgsl":
        return (
            f"let b = {stride}u*i; let q = vec4<f32>(inp[b], inp[b+1u], inp[b+2u], inp[b+3u]); "
            f"var c: array<f32, {k}>; for (var j = 0u; j < {k}u; j++) {{ c[j] = inp[b+4u+j]; }} "
            f"var r = {fn}(q, c); "
            f"for (var j = 0u; j < {k}u; j++) {{ outp[i*{k}u + j] = r[j]; }}"
        )
    return (
        f"uint b = {stride}u*i; float4 q = float4(inp[b], inp[b+1u], inp[b+2u], inp[b+3u]); "
        f"float c[{k}]; for (int j = 0; j < {k}; ++j) c[j] = inp[b+4u+uint(j)]; "
        f"float r[{k}]; {fn}(q, c, r); "
        f"for (int j = 0; j < {k}; ++j) outp[i*{k}u + uint(j)] = r[j];"
    )


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("method", ["exact", "paper"])
@pytest.mark.parametrize("cs", [False, True])
def test_sh_rotate_equals_cpp(run, lang, method, cs):
    """cgaprt_sh_rotateN[_cs] / cgaprt_sh_rotate_paperN[_cs] == cgaprt.rotate (float32): the error
    of each rotated set at most 1e-5 times the norm of its coefficients."""
    family = "sh_rotate" if method == "exact" else "sh_rotate_paper"
    text = snippet(lang, family)
    rng = np.random.default_rng(11)
    sets = 2_000
    q = rng.normal(size=(sets, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    for bands in range(1, cgaprt.MAX_BANDS + 1):
        k = bands * bands
        c = rng.normal(size=(sets, k))
        fn = f"cgaprt_{family}{bands}{'_cs' if cs else ''}"
        inputs = np.concatenate([q, c], axis=1).astype(np.float32)
        got = run(lang, text, rotation_body(lang, fn, k), inputs, sets, k)
        want = cgaprt.rotate(c, q, method=method, cs_phase=cs)
        err = np.abs(got - want).max(axis=1) / np.linalg.norm(c, axis=1)
        assert err.max() <= 1e-5, f"{lang} {fn}: error {err.max():.3g} x |c|"


RESERVED_SPEC = """input line : vector;
input self : scalar;
?point = self * line;
?float2 = line . line;
"""


def test_lang_wgsl_hlsl_writes_only_those_and_reserved_names_compile(device, tmp_path, capsys):
    """--lang wgsl,hlsl writes wgsl/ and hlsl/ only; spec names that are WGSL or HLSL reserved
    words (line, self, point, float2: legal in C++ and GLSL) are printed prefixed, and the
    results compile (naga; glslang) and run."""
    from cgaprt.generator.cli import main

    spec = tmp_path / "reserved.cga"
    spec.write_text(RESERVED_SPEC)
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out), "--lang", "wgsl,hlsl"]) == 0
    files = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    assert files == ["hlsl/reserved.hlsl", "wgsl/reserved.wgsl"]
    assert main([str(spec), "--out", str(out), "--lang", "wgsl,metal"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "metal" in err and "wgsl, hlsl" in err
    inputs = np.array([[1.0, 2.0, 3.0, 0.5]], dtype=np.float32)
    wgsl_body = (
        "var a: f32; var b: f32; var c: f32; var d: f32; "
        "cgaprt_reserved(vec3<f32>(inp[0], inp[1], inp[2]), inp[3], &a, &b, &c, &d); "
        "outp[0] = a; outp[1] = b; outp[2] = c; outp[3] = d;"
    )
    hlsl_body = (
        "float a, b, c, d; cgaprt_reserved(float3(inp[0], inp[1], inp[2]), inp[3], a, b, c, d); "
        "outp[0] = a; outp[1] = b; outp[2] = c; outp[3] = d;"
    )
    text = (out / "wgsl" / "reserved.wgsl").read_text()
    got_wgsl = dispatch(
        device, wgsl_module(device, wgsl_compute_source(text, wgsl_body, 1)), inputs, 1, 4
    )
    text = (out / "hlsl" / "reserved.hlsl").read_text()
    spirv = hlsl_to_spirv(hlsl_compute_source(text, hlsl_body, 1), tmp_path)
    got_hlsl = dispatch(device, device.create_shader_module(code=spirv), inputs, 1, 4)
    for got in (got_wgsl, got_hlsl):
        np.testing.assert_allclose(got, [[0.5, 1.0, 1.5, 14.0]], rtol=1e-6)


def test_shader_folders_stay_lean():
    """generated/wgsl/ and generated/hlsl/ are budgeted as generated/glsl/ is, apart from the
    C++ (test_generator_cli.py's 1.2 MB counts .hpp and .glsl: what a C++/GL engine includes; a
    WebGPU or Direct3D engine takes one shader folder instead of the GLSL): each folder at most
    250 kB, no file over 100 kB (8 bands of the paper's rotation is the largest)."""
    from conftest import REPO

    for lang in LANGS:
        files = list((REPO / "generated" / lang).glob(f"*.{lang}"))
        assert len(files) == 4, lang
        assert sum(p.stat().st_size for p in files) <= 250_000, lang
        assert max(p.stat().st_size for p in files) <= 100_000, lang
