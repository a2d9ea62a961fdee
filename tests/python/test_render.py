"""The offscreen renderer: pixels against CPU references (per-vertex colours, transfer . light,
the sRGB curve), automatic framing, and the errors."""

from __future__ import annotations

import cli_reference as ref
import numpy as np
import pytest
from cgaprt.apps import assets
from cgaprt.render import renderer as render
from cli_fixtures import requires_gl


@pytest.mark.gl
@requires_gl
def test_constant_colour_fills_the_mesh_exactly():
    m = assets.unit_sphere()
    colour = np.array([0.25, 0.5, 2.0])
    img = render.render_colors(
        m.vertices, m.faces, np.tile(colour, (len(m.vertices), 1)), size=(96, 64)
    )
    inside = img[..., 3] == 1.0
    assert (
        inside.mean() > 0.2 and (img[..., 3] == 0).mean() > 0.2
    )  # the sphere and background are both there
    np.testing.assert_allclose(img[inside][:, :3], np.tile(colour, (inside.sum(), 1)), rtol=1e-6)
    assert np.all(img[img[..., 3] == 0][:, :3] == 0)


@pytest.mark.gl
@requires_gl
def test_prt_shader_equals_cpu_dot_product():
    # The SSBO path (transfer . light in the vertex shader) against the attribute path given the
    # CPU's transfer @ light: same rasterisation, so the images must agree to float rounding.
    rng = np.random.default_rng(1)
    m = assets.unit_sphere(40, 21)
    for bands in (1, 3, 5):
        t = rng.random((len(m.vertices), bands * bands)).astype(np.float32)
        light = rng.normal(size=(bands * bands, 3))
        a = render.render_prt(m.vertices, m.faces, t, light, size=(80, 60))
        b = render.render_colors(m.vertices, m.faces, t.astype(np.float64) @ light, size=(80, 60))
        np.testing.assert_allclose(a, b, atol=2e-5 * np.abs(t @ light).max())
        assert np.abs(a[..., :3]).max() > 0.1


@pytest.mark.gl
@requires_gl
def test_brighter_on_the_side_the_light_comes_from():
    # Unshadowed transfer of a sphere (reference bake) lit by a disc around +x: seen from -y,
    # the +x half of the image is brighter than the -x half.
    m = assets.unit_sphere(48, 25)
    t = ref.bake(m.vertices, m.faces, m.normals, bands=3, mode="unshadowed", samples=1024)
    light = ref.project(lambda d: (d[:, 0] > 0.8).astype(float), 3)
    img = render.render_prt(
        m.vertices, m.faces, t, light, size=(120, 120), azimuth_deg=-90.0, elevation_deg=0.0
    )
    lum = render.luminance(img[..., :3]) * img[..., 3]
    right, left = lum[:, 60:].sum(), lum[:, :60].sum()
    assert right > 3 * left > 0


@pytest.mark.gl
@requires_gl
def test_framing_keeps_every_vertex_in_view():
    v = np.random.default_rng(2).normal(size=(500, 3)) * [3.0, 0.5, 1.0] + [10, -4, 2]
    for size in ((200, 100), (100, 200)):
        cam = render.frame_mesh(v, size, azimuth_deg=30, elevation_deg=40)
        clip = np.c_[v, np.ones(len(v))] @ cam.mvp().T
        ndc = clip[:, :3] / clip[:, 3:4]
        assert np.all(clip[:, 3] > 0) and np.abs(ndc).max() <= 1.0
        assert np.abs(ndc[:, :2]).max() > 0.8  # and it is not tiny


def test_srgb_and_tonemapping():
    x = np.array([0.0, 0.002, 0.5, 1.0, 3.0])
    expected = [0.0, 12.92 * 0.002, 1.055 * 0.5 ** (1 / 2.4) - 0.055, 1.0, 1.0]
    np.testing.assert_allclose(render.srgb_oetf(x), expected, rtol=1e-12)
    img = np.zeros((1, 3, 4), np.float32)
    img[0, :, :3] = [[0.5] * 3, [1.0] * 3, [-1.0] * 3]
    img[..., 3] = 1
    out = render.to_display(img, exposure=1.0, tonemap="reinhard")
    assert out[0, 0, 0] == round(255 * float(render.srgb_oetf(np.array(0.5 / 1.5))))
    assert out[0, 1, 0] == round(255 * float(render.srgb_oetf(np.array(0.5)))) and out[0, 2, 0] == 0
    assert render.to_display(img, exposure=2.0)[0, 0, 0] == 255
    with pytest.raises(ValueError, match="tonemap"):
        render.to_display(img, tonemap="filmic")
    with pytest.raises(ValueError, match="exposure"):
        render.to_display(img, exposure=-1.0)


def test_auto_exposure_maps_the_99th_percentile():
    img = np.zeros((10, 10, 4), np.float32)
    img[..., :3] = np.linspace(0, 2, 100).reshape(10, 10, 1)
    img[..., 3] = 1
    np.testing.assert_allclose(
        render.auto_exposure(img), 0.8 / np.percentile(np.linspace(0, 2, 100), 99), rtol=1e-6
    )


@pytest.mark.gl
@requires_gl
def test_bad_geometry_is_rejected():
    m = assets.unit_sphere(8, 5)
    bad = m.faces.copy()
    bad[0, 0] = len(m.vertices)
    with pytest.raises(ValueError, match="face indices"):
        render.render_colors(m.vertices, bad, np.ones_like(m.vertices))
    with pytest.raises(ValueError, match="transfer"):
        render.render_prt(m.vertices, m.faces, np.ones((3, 9)), np.ones((9, 3)))
    with pytest.raises(ValueError, match="light"):
        render.render_prt(m.vertices, m.faces, np.ones((len(m.vertices), 9)), np.ones((4, 3)))
    with pytest.raises(ValueError, match="size"):
        render.render_colors(m.vertices, m.faces, np.ones_like(m.vertices), size=(0, 10))


def test_no_gl_context_gives_a_clear_error(monkeypatch):
    import moderngl

    def fail(**kw):
        raise Exception("eglGetDisplay failed")

    monkeypatch.setattr(render, "_CONTEXT", None)
    monkeypatch.setattr(moderngl, "create_standalone_context", fail)
    with pytest.raises(render.GLUnavailableError, match="OpenGL 4.5.*EGL.*libegl1"):
        render.gl_context()


def test_png_written_atomically(tmp_path):
    img = np.zeros((4, 5, 3), np.uint8)
    img[1, 2] = (10, 20, 30)
    render.save_png(tmp_path / "a.png", img)
    from PIL import Image

    np.testing.assert_array_equal(np.asarray(Image.open(tmp_path / "a.png")), img)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.png"]
    with pytest.raises(FileNotFoundError):
        render.save_png(tmp_path / "missing" / "b.png", img)
    with pytest.raises(ValueError):
        render.save_png(tmp_path / "c.png", img.astype(np.float32))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.png"]
