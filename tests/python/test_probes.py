"""Probe volumes (cgaprt.prt.probes, cgaprt.render.probe_sampler): incident irradiance at probes
against the independent path tracer (tests/support/path_tracer.py), relighting with a rotated light,
the leak test of two rooms sharing a thin wall, and the command's argument errors."""

import cgaprt
import numpy as np
import pytest
from cgaprt.prt.probes import (
    OFFSET,
    ProbeTracer,
    bake_probes,
    load_probes,
    radiance_irradiance,
    relight,
    save_probes,
)
from cgaprt.render.probe_sampler import probe_irradiance, probe_irradiance_cpp
from path_tracer import trace
from probe_scenes import rooms

pytest.importorskip("embreex")

K1 = np.sqrt(3 / (4 * np.pi))
ALBEDO = 0.5
BOUNCES = 2
ROTOR = cgaprt.Rotor.from_axis_angle((1.0, 0.5, 0.0), 50, degrees=True)


def sky(w):
    """Brighter above and towards +x (band <= 1: 3-band SH holds it exactly)."""
    return 1.0 + 0.6 * w[:, 2] + 0.3 * w[:, 0]


def sky_rotated(w):
    return sky(ROTOR.inverse().apply(w))  # g(s) = f(R^-1 s), what cgaprt.rotate represents


SKY = np.zeros((9, 3))
SKY[0] = np.sqrt(4 * np.pi)
SKY[2] = 0.6 / K1
SKY[3] = 0.3 / K1


def bound(se):
    """The Monte Carlo bound of tests/python/test_interreflection.py (irradiance / pi)."""
    return 4 * np.sqrt(se**2 + 0.003**2) + 0.005


@pytest.fixture(scope="module")
def room():
    """A room [0, 1]^3 with 0.1-thick slab walls, a ceiling hole and a box on the floor; 64 probes,
    one inside the box half a cell from its faces, moved out by virtual offset (allowed 0.75
    cells)."""
    v, f, n = rooms([(0.0, 1.0)], 0, objects=[([0.5, 0.2, 0], [0.8, 0.5, 0.3])])
    grid = bake_probes(
        v, f, n, bounds=([0, 0, 0], [1, 1, 1]), resolution=(4, 4, 4), samples=2048,
        surface_samples=4096, bounces=BOUNCES, albedo=ALBEDO, max_offset=0.75,
    )  # fmt: skip
    return v, f, n, grid


def reference(scene, light, points, normals, paths):
    """Irradiance / pi at points from the path tracer: its exit radiance for albedo rho is
    rho / pi * E, and a probe's surface transfer with B bounces makes B + 1 hits in all."""
    v, f, n, _ = scene
    ref, se, back = trace(v, f, n, points, normals, light, ALBEDO, BOUNCES + 1, paths, seed=1)
    assert back <= 10  # a ray slipping through an edge now and then
    return ref.sum(axis=1) / ALBEDO, se[:, -1] / ALBEDO


def test_probe_irradiance_matches_the_path_tracer(room):
    """Irradiance / pi at all 64 probes (normal up) and 32 more (probe, normal) pairs."""
    grid = room[3]
    assert grid.info["states"]["offset"] == 1 and grid.info["states"]["valid"] == 63
    pos = grid.positions().reshape(-1, 3)
    normals = np.array([[0, 0, 1.0], [1, 0, 0], [0, -1, 0]])
    points = np.concatenate([pos, pos[::4], pos[1::4]])
    nrm = np.concatenate([np.tile(normals[0], (64, 1)), np.tile(normals[1], (16, 1)),
                          np.tile(normals[2], (16, 1))])  # fmt: skip
    expected, se = reference(room, sky, points, nrm, paths=5000)
    rad = relight(grid, SKY).reshape(64, 9, 3)
    got = radiance_irradiance(np.concatenate([rad, rad[::4], rad[1::4]]), nrm)[:, 0] / np.pi
    err = np.abs(got - expected)
    ratio = (err / bound(se)).max()
    print(f"probes vs path tracer: max |err| {err.max():.4f}, max |err|/bound {ratio:.3f}")
    assert np.all(err <= bound(se)), (err / bound(se)).max()


def test_rotated_light_through_the_matrices(room):
    """M (R L) against the path tracer under the rotated sky, and against gathering the rotated
    light ray by ray on the same rays (float rounding apart)."""
    v, f, n, grid = room
    rotated = cgaprt.rotate(SKY, ROTOR)
    pos = grid.positions().reshape(-1, 3)[::4]
    nrm = np.tile([0, 0, 1.0], (len(pos), 1))
    expected, se = reference(room, sky_rotated, pos, nrm, paths=8000)
    rad = relight(grid, rotated).reshape(-1, 9, 3)[::4]
    got = radiance_irradiance(rad, nrm)[:, 0] / np.pi
    ratio = (np.abs(got - expected) / bound(se)).max()
    print(f"rotated light vs path tracer: max |err|/bound {ratio:.3f}")
    assert ratio <= 1

    from cgaprt.io.mesh import as_mesh_arrays
    from cgaprt.io.mesh_checks import prepare

    va, fa, na = as_mesh_arrays(v, f, n)
    surface = cgaprt.bake(va, fa, na, mode="interreflected", bounces=BOUNCES, albedo=ALBEDO,
                          samples=512, progress=False)  # fmt: skip
    tracer = ProbeTracer(prepare(va, fa, na)[1], surface, samples=256, seed=3)
    m = tracer.gather(pos)[0]
    direct = tracer.gather(pos, light=rotated)[0]
    np.testing.assert_allclose(relight(m, rotated), direct, rtol=1e-4, atol=1e-5)


def test_save_and_load(room, tmp_path):
    grid = room[3]
    path = save_probes(tmp_path / "p.npz", grid)
    back = load_probes(path)
    assert back.resolution == grid.resolution and np.array_equal(back.transfer, grid.transfer)
    assert np.array_equal(back.state, grid.state) and (back.state == OFFSET).sum() == 1
    np.testing.assert_allclose(back.positions(), grid.positions())


def test_no_leak_through_a_thin_wall():
    """Two rooms sharing a wall a tenth of a cell thick; the lit one has a ceiling hole, the other
    is closed (exactly dark). On the dark room's floor within one cell of the wall, the weighted
    sampler gives at most 2% of the lit room's mean floor irradiance (plain trilinear beside), in
    Python and through the generated C++ sampler (float32)."""
    nx = 8
    cell = 2.0 / (nx - 0.1)
    wall = 0.1 * cell
    v, f, n = rooms([(0.0, 1.0), (1.0 + wall, 2.0 + wall)], 0, h=0.125)
    grid = bake_probes(
        v, f, n, bounds=([0, 0, 0], [2 + wall, 1, 1]), resolution=(nx, 4, 4), samples=512,
        surface_samples=512, bounces=1, albedo=ALBEDO,
    )  # fmt: skip
    assert np.isclose(grid.spacing[0], cell)
    rad = relight(grid, SKY)
    y = np.linspace(0.05, 0.95, 10)
    lit_x = np.linspace(0.05, 0.95, 10)
    lx, ly = np.meshgrid(lit_x, y, indexing="ij")
    lit = np.stack([lx.ravel(), ly.ravel(), np.zeros(lx.size)], 1)
    dx, dy = np.meshgrid(np.linspace(1 + wall + 0.005, 1 + wall + cell, 8), y, indexing="ij")
    dark = np.stack([dx.ravel(), dy.ravel(), np.zeros(dx.size)], 1)
    up = np.tile([0, 0, 1.0], (len(lit), 1))
    mean_lit = probe_irradiance(grid, lit, up, radiance=rad)[:, 0].mean()
    up = np.tile([0, 0, 1.0], (len(dark), 1))
    weighted = probe_irradiance(grid, dark, up, radiance=rad)[:, 0]
    plain = probe_irradiance(grid, dark, up, radiance=rad, rule="trilinear")[:, 0]
    ratio, plain_ratio = weighted.max() / mean_lit, plain.max() / mean_lit
    cpp_ratio = probe_irradiance_cpp(grid, dark, up, radiance=rad)[:, 0].max() / mean_lit
    print(f"leak: weighted {ratio:.4f} (C++ {cpp_ratio:.4f}), plain trilinear {plain_ratio:.4f}")
    assert mean_lit > 0.3
    assert ratio <= 0.02, (ratio, plain_ratio)
    assert cpp_ratio <= 0.02, cpp_ratio
    assert plain_ratio > 0.1  # the test would not see a leak otherwise


def test_offset_and_dilation_inside_a_solid():
    """Probes inside a solid cube [0, 1]^3, a quarter of its size deep: with offsets of at most
    half a cell they cannot leave it and are dilated from their valid neighbours (the mean of
    those neighbours' M); with a whole cell allowed they move out, just past the nearest face."""
    from cgaprt.prt.probes import DILATED, VALID
    from probe_scenes import voxel_mesh

    v, f, n = voxel_mesh([0, 1], [0, 1], [0, 1], np.ones((1, 1, 1), bool))
    kw = dict(bounds=([-0.5] * 3, [1.5] * 3), resolution=(4, 4, 4), samples=256,
              surface_samples=256, bounces=1, albedo=0.5, depth_resolution=4)  # fmt: skip
    inner = (slice(1, 3),) * 3
    grid = bake_probes(v, f, n, max_offset=0.5, **kw)
    assert np.all(grid.state[inner] == DILATED) and np.all(grid.backface[inner] > 0.9)
    assert np.count_nonzero(grid.state == VALID) == 64 - 8
    filled = grid.state[0:3, 0:3, 0:3] == VALID  # probe (1, 1, 1)'s valid neighbours
    want = grid.transfer[0:3, 0:3, 0:3][filled].mean(axis=0)
    np.testing.assert_allclose(grid.transfer[1, 1, 1], want, rtol=1e-5, atol=1e-7)
    moved = bake_probes(v, f, n, max_offset=1.0, **kw)
    assert np.all(moved.state[inner] == OFFSET) and np.all(moved.backface[inner] <= 0.1)
    p = moved.positions()[inner].reshape(-1, 3)
    outside = np.max(np.maximum(-p, p - 1), axis=1)  # distance past the nearest face
    assert np.all((outside > 0) & (outside < 0.05)), outside
