"""The generated GLSL, executed on Mesa llvmpipe, equals the generated C++ (float32)."""

import cgaprt
import numpy as np
import pytest
from cgaprt.generator import PACKAGE
from gl_compute import gl_context, run_compute
from sh_reference import random_directions

GLSL = PACKAGE / "glsl"

pytestmark = pytest.mark.gl


@pytest.fixture(scope="module")
def ctx():
    c = gl_context()
    yield c
    c.release()


@pytest.mark.parametrize("cs", [False, True])
def test_sh_eval_glsl_equals_cpp(ctx, cs):
    snippet = (GLSL / "sh_eval.glsl").read_text()
    d = random_directions(10_000, seed=3).astype(np.float32)
    for bands in range(1, cgaprt.MAX_BANDS + 1):
        k = bands * bands
        fn = f"cgaprt_sh{bands}{'_cs' if cs else ''}"
        body = (
            f"float sh[{k}]; {fn}(vec3(inp[3u*i], inp[3u*i+1u], inp[3u*i+2u]), sh); "
            f"for (int j = 0; j < {k}; ++j) outp[i*{k}u + uint(j)] = sh[j];"
        )
        got = run_compute(ctx, snippet, body, d, len(d), k)
        want = cgaprt.sh_eval(d, bands, cs_phase=cs)
        np.testing.assert_allclose(got, want, atol=1e-5, rtol=0, err_msg=fn)


def test_band1_glsl_equals_cpp(ctx):
    snippet = (GLSL / "sh_band1.glsl").read_text()
    d = random_directions(10_000, seed=4)
    body = (
        "float a, b, c; cgaprt_sh_band1(vec3(inp[3u*i], inp[3u*i+1u], inp[3u*i+2u]), a, b, c); "
        "outp[3u*i] = a; outp[3u*i+1u] = b; outp[3u*i+2u] = c;"
    )
    got = run_compute(ctx, snippet, body, d, len(d), 3)
    np.testing.assert_allclose(got, cgaprt._core.sh_band1_f64(d), atol=1e-5, rtol=0)


@pytest.mark.parametrize("method", ["exact", "paper"])
@pytest.mark.parametrize("cs", [False, True])
def test_sh_rotate_glsl_equals_cpp(ctx, method, cs):
    """cgaprt_sh_rotateN[_cs] / cgaprt_sh_rotate_paperN[_cs] on llvmpipe == cgaprt.rotate
    (float32)."""
    family = "sh_rotate" if method == "exact" else "sh_rotate_paper"
    snippet = (GLSL / f"{family}.glsl").read_text()
    rng = np.random.default_rng(11)
    sets = 2_000
    q = rng.normal(size=(sets, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    for bands in range(1, cgaprt.MAX_BANDS + 1):
        k = bands * bands
        c = rng.normal(size=(sets, k))
        fn = f"cgaprt_{family}{bands}{'_cs' if cs else ''}"
        stride = 4 + k
        body = (
            f"uint b = {stride}u*i; vec4 q = vec4(inp[b], inp[b+1u], inp[b+2u], inp[b+3u]); "
            f"float c[{k}]; for (int j = 0; j < {k}; ++j) c[j] = inp[b+4u+uint(j)]; "
            f"float r[{k}]; {fn}(q, c, r); "
            f"for (int j = 0; j < {k}; ++j) outp[i*{k}u + uint(j)] = r[j];"
        )
        inputs = np.concatenate([q, c], axis=1).astype(np.float32)
        got = run_compute(ctx, snippet, body, inputs, sets, k)
        want = cgaprt.rotate(c, q, method=method, cs_phase=cs)
        # exact: an orthogonal map of O(1) inputs, 1e-5 absolute; the paper's scaling can amplify a
        # coefficient by Y_i(R p_i)/Y_i(p_i), so its float rounding is relative to the output's size
        tol = 1e-5 if method == "exact" else 1e-5 * max(1.0, np.abs(want).max() / 4)
        np.testing.assert_allclose(got, want, atol=tol, rtol=0, err_msg=fn)
