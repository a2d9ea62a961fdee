"""The generated C++ probe sampler (cgaprt/kernels/probe_irradiance.hpp, through
cgaprt.render.probe_sampler.probe_irradiance_cpp): its irradiance basis is A_l Y_lm (the runtime's
cosine_lobe times sh_eval) for 1..8 bands, and the sampler equals the Python reference at random
points of a baked room with a box (one probe offset out of it), in float64 to rounding and in
float32 as an engine runs it. The thin-wall leak check through it is in test_probes.py."""

import numpy as np
import pytest
from cgaprt import _core, sh_eval
from cgaprt.core.irradiance import cosine_lobe
from cgaprt.prt.probes import relight
from cgaprt.render.probe_sampler import probe_irradiance, probe_irradiance_cpp
from probe_scenes import room_with_a_box
from sh_reference import random_directions


@pytest.mark.parametrize("bands", range(1, 9))
def test_irradiance_basis_is_the_cosine_lobe_times_sh(bands):
    n = random_directions(500, seed=bands)
    want = sh_eval(n, bands) * np.repeat(cosine_lobe(bands), 2 * np.arange(bands) + 1)
    got = _core._probe_irradiance_sh(np.ascontiguousarray(n, np.float64), bands)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-14)
    got32 = _core._probe_irradiance_sh(np.ascontiguousarray(n, np.float32), bands)
    np.testing.assert_allclose(got32, want, rtol=0, atol=2e-6)


def test_bad_band_count_is_refused():
    with pytest.raises(ValueError, match="bands=9"):
        _core._probe_irradiance_sh(np.zeros((1, 3)), 9)


@pytest.fixture(scope="module")
def room():
    grid, light = room_with_a_box()
    rng = np.random.default_rng(11)
    points = rng.uniform(-0.1, 1.1, (3000, 3))  # outside the grid too: the clamped cells
    points[:500, 2] = 0.0  # on the floor, looking up
    normals = rng.normal(size=(3000, 3))
    normals[:500] = [0, 0, 1]
    return grid, relight(grid, light), points, normals


@pytest.mark.parametrize("rule", ["weighted", "trilinear"])
def test_cpp_sampler_equals_the_python_reference(room, rule):
    grid, rad, points, normals = room
    want = probe_irradiance(grid, points, normals, radiance=rad, rule=rule)
    scale = np.abs(want).max()
    got = probe_irradiance_cpp(grid, points, normals, radiance=rad, rule=rule, dtype=np.float64)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * scale)
    got32 = probe_irradiance_cpp(grid, points, normals, radiance=rad, rule=rule)
    assert got32.dtype == np.float32
    np.testing.assert_allclose(got32, want, rtol=0, atol=1e-4 * scale)
    if rule == "weighted":  # the weights matter at these points
        plain = probe_irradiance(grid, points, normals, radiance=rad, rule="trilinear")
        assert np.abs(want - plain).max() > 0.05 * scale


def test_cpp_sampler_parameters_and_bad_arrays(room):
    grid, rad, points, normals = room
    p, n = points[:200], normals[:200]
    want = probe_irradiance(grid, p, n, radiance=rad, normal_bias=0.5, side_floor=0.1)
    got = probe_irradiance_cpp(
        grid, p, n, radiance=rad, normal_bias=0.5, side_floor=0.1, dtype=np.float64
    )
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * np.abs(want).max())
    with pytest.raises(ValueError, match="radiance: expected"):
        probe_irradiance_cpp(grid, points, normals, radiance=rad[:, :, :, :4])
    with pytest.raises(ValueError, match="normals must have the shape of points"):
        probe_irradiance_cpp(grid, points, normals[:10], radiance=rad)
