"""The generated probe relight (specs/probe_relight.cga) through cgaprt.prt.probes.relight: the
C++ kernel against an independent float64 evaluation (numpy einsum) at every band count, its
argument handling, and the GLSL pass (cgaprt.render.probe_relight_gl, Mesa llvmpipe) against the
C++ output."""

import numpy as np
import pytest
from cgaprt.prt.probes import relight
from cgaprt.render.probe_relight_gl import ProbeRelightPass
from gl_compute import gl_context

RNG = np.random.default_rng(11)


def reference(m, light):
    """radiance[..., k, c] = sum_j M[..., k, j] L[j, c] in float64 (light (K,) as one channel)."""
    lit = np.asarray(light, np.float64).reshape(m.shape[-1], -1)
    return np.einsum("...kj,jc->...kc", np.asarray(m, np.float64), lit)


def bound(m, light):
    """Float32 rounding of a K-term sum: K ulps of sum_j |M_kj| |L_j| (a loose, sound bound)."""
    lit = np.abs(np.asarray(light, np.float64)).reshape(m.shape[-1], -1)
    k = m.shape[-1]
    return (
        k
        * np.finfo(np.float32).eps
        * np.einsum("...kj,jc->...kc", np.abs(m, dtype=np.float64), lit)
    )


@pytest.mark.parametrize("bands", range(1, 9))
def test_cpp_equals_float64_at_every_band_count(bands):
    k = bands * bands
    m = RNG.standard_normal((3, 2, 5, k, k)).astype(np.float32)  # 30 probes: no multiple of 4 or 8
    light = RNG.standard_normal((k, 3))
    got = relight(m, light)
    assert got.shape == (3, 2, 5, k, 3) and got.dtype == np.float32
    err = np.abs(got - reference(m, light.astype(np.float32)))
    assert np.all(err <= bound(m, light) + 1e-30)
    assert err.max() > 0 or bands == 1  # float32 arithmetic, compared with float64


def test_one_and_two_threads_agree_bitwise_and_out_is_written():
    m = RNG.standard_normal((20, 20, 21, 9, 9)).astype(np.float32)  # 8400 probes: two threads
    light = RNG.standard_normal((9, 3))
    out = np.full(m.shape[:-1] + (3,), np.nan, np.float32)
    assert relight(m, light, out=out, threads=1) is out
    assert np.array_equal(out, relight(m, light, threads=2))
    assert np.abs(out - reference(m, light.astype(np.float32))).max() < 1e-4


def test_scalar_light_and_float64_transfer():
    m = RNG.standard_normal((4, 16, 16))
    light = RNG.standard_normal(16)
    got = relight(m, light)
    assert got.shape == (4, 16, 1)
    want = reference(m.astype(np.float32), light.astype(np.float32))
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-5)


@pytest.mark.parametrize(
    "m, light, out, message",
    [
        (np.zeros((2, 9, 4), np.float32), np.zeros((9, 3)), None, "transfer: expected shape"),
        (np.zeros((2, 10, 10), np.float32), np.zeros((10, 3)), None, "K = 10 is not bands"),
        (np.zeros((2, 81, 81), np.float32), np.zeros((81, 3)), None, "bands in 1..8"),
        (np.zeros((2, 9, 9), np.float32), np.zeros((4, 3)), None, "light: expected shape"),
        (np.zeros((2, 9, 9), np.float32), np.zeros((9, 3)), np.zeros((2, 9, 3)), "out: expected"),
    ],
)
def test_bad_arguments_name_the_argument(m, light, out, message):
    with pytest.raises(ValueError, match=message):
        relight(m, light, out=out)


@pytest.fixture(scope="module")
def ctx():
    context = gl_context()
    yield context
    context.release()


@pytest.mark.gl
@pytest.mark.parametrize("bands, n, width", [(1, 3, 7), (3, 6, 2048), (5, 3, 100), (8, 2, 333)])
def test_glsl_pass_equals_cpp(ctx, bands, n, width):
    k = bands * bands
    m = RNG.standard_normal((n, n + 1, n, k, k)).astype(np.float32)
    light = RNG.standard_normal((k, 3)).astype(np.float32)
    gl = ProbeRelightPass(ctx, m, width=width)
    try:
        gl.run(light)
        got = gl.read()
        padding = np.frombuffer(gl.fbo.read(components=4, dtype="f4"), np.float32).reshape(-1, 4)
    finally:
        gl.release()
    want = relight(m, light)
    np.testing.assert_allclose(got, want, rtol=0, atol=2 * bound(m, light).max())
    texels = m.size // k
    assert np.all(padding[:texels, 3] == 1) and np.all(padding[texels:] == 0)
