"""docs/shaders.md's blocks run as written: the three.js TSL function (its WGSL, through wgpu-py,
and three.js's own WGSL function parser), the HLSL include (glslang -> SPIR-V -> wgpu-py) and the
raw WebGPU compute dispatch (JavaScript in headless Chromium; Python through wgpu-py), each
against the C++ kernels (Python bindings)."""

import json
import re
import shutil
import subprocess

import cgaprt
import numpy as np
import pytest
from cgaprt.generator import PACKAGE
from chromium import CHROMIUM, WEBGPU_FLAGS, sync_playwright
from conftest import REPO
from node_tools import WEB, requires_node
from sh_reference import random_directions
from wgpu_compute import (
    dispatch,
    hlsl_compute_source,
    hlsl_to_spirv,
    wgpu_device,
    wgsl_compute_source,
    wgsl_module,
)

DOC = REPO / "docs" / "shaders.md"
FENCE = re.compile(r"^```(\w+)\n(.*?)^```$", re.S | re.M)


def blocks(lang: str) -> list[str]:
    return [text for tag, text in FENCE.findall(DOC.read_text()) if tag == lang]


def tsl_wgsl() -> str:
    """The WGSL function the TSL block hands to wgslFn."""
    (js,) = [b for b in blocks("js") if "wgslFn(" in b]
    return re.search(r"wgslFn\(/\* wgsl \*/ `(.*?)`", js, re.S).group(1)


# Loads Mesa's lavapipe (Vulkan): tests/conftest.py runs these after every OpenGL test.
pytestmark = pytest.mark.vulkan


@pytest.fixture(scope="module")
def device():
    return wgpu_device()


def light_and_dirs(seed):
    rng = np.random.default_rng(seed)
    return rng.normal(size=(9, 3)).astype(np.float32), random_directions(2_000, seed=seed)


def test_tsl_function_equals_cpp(device):
    light, n = light_and_dirs(7)
    # inp: the three channels' coefficients (channel k's j-th at 9k + j, a column-major mat3x3f
    # as Matrix3.fromArray builds it), then the directions
    mats = ", ".join(
        f"mat3x3f({', '.join(f'inp[{9 * k + j}u]' for j in range(9))})" for k in range(3)
    )
    body = (
        f"let rgb = cgaprt_light3(vec3f(inp[27u+3u*i], inp[28u+3u*i], inp[29u+3u*i]), {mats}); "
        "outp[3u*i] = rgb.x; outp[3u*i+1u] = rgb.y; outp[3u*i+2u] = rgb.z;"
    )
    inputs = np.concatenate([light.T.ravel(), n.ravel()]).astype(np.float32)
    snippet = (PACKAGE / "wgsl" / "sh_eval.wgsl").read_text() + tsl_wgsl()
    module = wgsl_module(device, wgsl_compute_source(snippet, body, len(n)))
    got = dispatch(device, module, inputs, len(n), 3)
    z_up = np.stack([n[:, 0], -n[:, 2], n[:, 1]], axis=1)
    want = cgaprt.sh_eval(z_up, 3) @ light.astype(np.float64)
    np.testing.assert_allclose(got, want, atol=1e-5, rtol=0)


@requires_node
def test_tsl_reads_the_function_signature():
    """three.js's WGSL function parser (what wgslFn uses) reads the block's inputs and output, and
    three/tsl exports the names the block imports."""
    script = """
import * as T from 'three/webgpu';
import * as TSL from 'three/tsl';
const src = process.argv[1];
const f = new T.WGSLNodeBuilder({}, {}).parser.parseFunction(src);
const names = ['normalWorld', 'uniform', 'wgsl', 'wgslFn'].filter((k) => !(k in TSL));
console.log(JSON.stringify({ name: f.name, type: f.type,
  inputs: f.inputs.map((i) => [i.name, i.type]), missing: names }));
"""
    r = subprocess.run(
        ["node", "--input-type=module", "-e", script, tsl_wgsl()],
        cwd=WEB,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    assert got == {
        "name": "cgaprt_light3",
        "type": "vec3",
        "inputs": [["n", "vec3"], ["red", "mat3"], ["green", "mat3"], ["blue", "mat3"]],
        "missing": [],
    }


def test_hlsl_include_equals_cpp(device, tmp_path):
    """The HLSL block, its #include resolved from a copy of the installed cgaprt/hlsl/ as
    cgaprt/, compiled by glslang and run as SPIR-V."""
    (block,) = blocks("hlsl")
    shutil.copytree(PACKAGE / "hlsl", tmp_path / "inc" / "cgaprt")
    light, n = light_and_dirs(8)
    body = (
        "float3 light[9]; for (uint j = 0u; j < 9u; ++j) "
        "light[j] = float3(inp[3u*j], inp[3u*j+1u], inp[3u*j+2u]); "
        "float3 rgb = CgaprtLight3(float3(inp[27u+3u*i], inp[28u+3u*i], inp[29u+3u*i]), light); "
        "outp[3u*i] = rgb.x; outp[3u*i+1u] = rgb.y; outp[3u*i+2u] = rgb.z;"
    )
    source = hlsl_compute_source(block, body, len(n))
    spirv = hlsl_to_spirv(source, tmp_path, include_dirs=[tmp_path / "inc"])
    module = device.create_shader_module(code=spirv)
    inputs = np.concatenate([light.ravel(), n.ravel()]).astype(np.float32)
    got = dispatch(device, module, inputs, len(n), 3)
    want = cgaprt.shade(cgaprt.sh_eval(n, 3).astype(np.float32), light)
    np.testing.assert_allclose(got, want, atol=1e-5, rtol=0)


def test_webgpu_js_dispatch_in_chromium(tmp_path):
    """The JavaScript block in headless Chromium's WebGPU (SwiftShader) == cgaprt.sh_eval."""
    if CHROMIUM is None:
        pytest.skip("Debian's chromium is not installed (apt-packages.txt)")
    if sync_playwright is None:
        pytest.skip("the playwright package is not installed (scripts/install-debian.sh)")
    (js,) = [b for b in blocks("js") if "async function cgaprtShEval3" in b]
    text = (PACKAGE / "wgsl" / "sh_eval.wgsl").read_text()
    d = random_directions(1_000, seed=9).astype(np.float32)
    page_file = tmp_path / "page.html"  # a file: page is a secure context (navigator.gpu)
    page_file.write_text("<!doctype html><title>cgaprt</title>")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=WEBGPU_FLAGS, headless=True)
        try:
            page = browser.new_page()
            page.goto(page_file.as_uri())
            if not page.evaluate("!!navigator.gpu"):
                pytest.skip("headless Chromium exposes no WebGPU (navigator.gpu)")
            got = page.evaluate(
                "async ([text, dirs]) => {\n"
                + js
                + "\nreturn Array.from(await cgaprtShEval3(text, new Float32Array(dirs)));\n}",
                [text, d.ravel().tolist()],
            )
        finally:
            browser.close()
    got = np.asarray(got, dtype=np.float32).reshape(-1, 9)
    np.testing.assert_allclose(got, cgaprt.sh_eval(d, 3), atol=1e-5, rtol=0)


def test_webgpu_compute_dispatch_runs(device):
    """The Python block, run as written (it asserts its own result against cgaprt.sh_eval)."""
    (block,) = blocks("python")
    exec(compile(block, str(DOC), "exec"), {})
