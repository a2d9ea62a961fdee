"""PRT bake against independent references: Funk-Hecke (analytic), brute-force rays through embreex
with SH from scipy, and invariants of interreflection (albedo, bounces, energy bound)."""

from __future__ import annotations

import math

import cgaprt
import numpy as np
import pytest
import trimesh
from cgaprt.core.conventions import cs_phase_signs, lm_of_index
from ray_reference import brute_force_shadowed
from sh_reference import real_sh_scipy


# --------------------------------------------------------------------------------------------------
# independent references
def real_sh(dirs: np.ndarray, bands: int) -> np.ndarray:
    """Real orthonormal SH without the Condon-Shortley phase, from scipy (sh_reference.py)."""
    return real_sh_scipy(dirs, bands, cs_phase=False)


def test_reference_sh_is_the_documented_convention():
    d = np.array([[0.6, 0.0, 0.8], [0.0, 0.6, 0.8], [0.0, 0.0, 1.0]])
    y = real_sh(d, 2)
    c = math.sqrt(3 / (4 * math.pi))
    np.testing.assert_allclose(y[:, 1:], c * d[:, [1, 2, 0]], atol=1e-14)  # (y, z, x), no CS phase


def cosine_lobe_A(l: int) -> float:
    """A_l of the clamped cosine (Ramamoorthi-Hanrahan): pi, 2pi/3, then 0 for odd l, closed form
    even."""
    if l == 0:
        return math.pi
    if l == 1:
        return 2 * math.pi / 3
    if l % 2:
        return 0.0
    return (
        2
        * math.pi
        * (-1) ** (l // 2 - 1)
        / ((l + 2) * (l - 1))
        * math.factorial(l)
        / (2**l * math.factorial(l // 2) ** 2)
    )


def analytic_unshadowed(normals: np.ndarray, bands: int) -> np.ndarray:
    """Funk-Hecke: T_i(N) = (A_l / pi) Y_i(N) for an unoccluded vertex with albedo 1."""
    a = np.array([cosine_lobe_A(lm_of_index(i)[0]) for i in range(bands * bands)])
    return real_sh(normals, bands) * a / math.pi


# --------------------------------------------------------------------------------------------------
# test scenes
def unit_sphere(subdivisions=3):
    s = trimesh.creation.icosphere(subdivisions=subdivisions)
    v = np.asarray(s.vertices)
    return v, np.asarray(s.faces), v / np.linalg.norm(v, axis=1, keepdims=True)


def grid(n, origin, e1, e2):
    """(n+1)^2-vertex grid spanning origin + [0,1] e1 + [0,1] e2, normals along e1 x e2."""
    u, v = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1), indexing="ij")
    verts = (
        np.asarray(origin) + u.reshape(-1, 1) * np.asarray(e1) + v.reshape(-1, 1) * np.asarray(e2)
    )
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = (
        idx[:-1, :-1].ravel(),
        idx[1:, :-1].ravel(),
        idx[1:, 1:].ravel(),
        idx[:-1, 1:].ravel(),
    )
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    nrm = np.cross(e1, e2) / np.linalg.norm(np.cross(e1, e2))
    return verts, faces, np.repeat(nrm[None], len(verts), axis=0)


def combine(*parts):
    vs, fs, ns, off = [], [], [], 0
    for v, f, n in parts:
        vs.append(v)
        fs.append(f + off)
        ns.append(n)
        off += len(v)
    return np.concatenate(vs), np.concatenate(fs), np.concatenate(ns)


def sphere_over_plane():
    sv, sf, sn = unit_sphere(2)
    sphere = (sv * 0.5 + [0.0, 0.0, 0.8], sf, sn)
    plane = grid(12, [-1.5, -1.5, 0.0], [3.0, 0.0, 0.0], [0.0, 3.0, 0.0])
    return combine(plane, sphere), len(plane[0])


def uniform_light(bands):
    L = np.zeros((bands * bands, 3))
    L[0] = math.sqrt(4 * math.pi)  # projection of radiance 1 onto Y_00 = 1/sqrt(4 pi)
    return L


# --------------------------------------------------------------------------------------------------
# unshadowed: Funk-Hecke
def mc_sigma(normals, bands, samples, seed):
    """Per-(vertex, coefficient) standard error of the i.i.d. Monte-Carlo estimator (an upper bound
    for
    the stratified one)."""
    dirs, w = cgaprt.sphere_samples(samples, "montecarlo", seed)
    Y = real_sh(dirs, bands)
    cos = np.maximum(normals @ dirs.T, 0.0)  # (V, S)
    g = 4 * cos[:, :, None] * Y[None]  # 4 pi / pi * integrand
    return g.std(axis=1) / math.sqrt(samples)


@pytest.mark.parametrize("bands", [1, 3, 5])
def test_unshadowed_sphere_matches_funk_hecke(bands):
    v, f, n = unit_sphere(3)
    T = cgaprt.bake(v, f, n, bands=bands, mode="unshadowed", samples=1024, seed=3, progress=False)
    assert T.shape == (len(v), bands * bands) and T.dtype == np.float32
    exact = analytic_unshadowed(n, bands)
    err = np.abs(T - exact)
    sigma = mc_sigma(n, bands, 1024, 3)
    assert np.all(err <= 4 * sigma + 1e-6), f"max err/sigma {np.max(err / (sigma + 1e-12)):.2f}"
    # diffuse shading with a random light: A_l/pi times the light's coefficients at the normal
    rng = np.random.default_rng(1)
    L = rng.normal(size=(bands * bands, 3))
    rgb = cgaprt.shade(T, L)
    np.testing.assert_allclose(rgb, exact @ L, atol=0.05 * np.abs(L).max())


def test_unshadowed_error_falls_like_inverse_sqrt_n():
    v, f, n = unit_sphere(3)
    exact = analytic_unshadowed(n, 3)
    rms = {}
    for samples in (256, 1024, 4096):
        errs = [
            np.sqrt(
                np.mean(
                    (
                        cgaprt.bake(
                            v,
                            f,
                            n,
                            bands=3,
                            mode="unshadowed",
                            samples=samples,
                            seed=s,
                            progress=False,
                        )
                        - exact
                    )
                    ** 2
                )
            )
            for s in range(4)
        ]
        rms[samples] = float(np.mean(errs))
    slope = np.polyfit(np.log([256, 1024, 4096]), np.log([rms[256], rms[1024], rms[4096]]), 1)[0]
    # i.i.d. Monte Carlo falls like N^-0.5. The stratified set does better on this integrand
    # (measured
    # slope about -0.95: the clamped cosine is smooth except on one great circle); require at least
    # the 1/sqrt(N) rate, and a slope no steeper than quadrature-like -1.3 (that would be
    # suspicious).
    assert -1.3 < slope < -0.4, f"error slope {slope:.2f} (rms {rms})"
    assert rms[4096] < rms[1024] < rms[256]


def test_unoccluded_vertex_shades_to_albedo_under_uniform_light():
    v, f, n = unit_sphere(2)
    for albedo in (1.0, 0.35):
        T = cgaprt.bake(v, f, n, mode="shadowed", albedo=albedo, samples=1024, progress=False)
        rgb = cgaprt.shade(T, uniform_light(3))
        # (1/pi) sum_j w_j max(N.s_j, 0) is the MC estimate of 1: stratified error well below 1 %
        np.testing.assert_allclose(rgb, albedo, rtol=0.01)


def test_cs_phase_flag_negates_odd_m():
    v, f, n = unit_sphere(1)
    a = cgaprt.bake(v, f, n, bands=4, mode="unshadowed", samples=256, progress=False)
    b = cgaprt.bake(
        v,
        f,
        n,
        bands=4,
        mode="unshadowed",
        samples=256,
        progress=False,
        cs_phase=True,
        return_info=True,
    )
    assert b.info["cs_phase"] is True
    np.testing.assert_allclose(b.coeffs, a * cs_phase_signs(4), atol=1e-6)
    rng = np.random.default_rng(0)
    L = rng.normal(size=(16, 3))  # a light without the phase, shaded against the CS-phase transfer
    np.testing.assert_allclose(cgaprt.shade(b, L, cs_phase=False), cgaprt.shade(a, L), atol=1e-5)


# --------------------------------------------------------------------------------------------------
# shadowed: brute force
def test_shadowed_sphere_over_plane_matches_brute_force():
    (v, f, n), n_plane = sphere_over_plane()
    samples, seed = 256, 7
    tr = cgaprt.bake(
        v,
        f,
        n,
        bands=3,
        mode="shadowed",
        samples=samples,
        seed=seed,
        progress=False,
        return_info=True,
    )
    ref = brute_force_shadowed(v, n, v, f, samples, seed, tr.info["ray_offset"], 3)
    assert np.max(np.abs(tr.coeffs - ref)) < 1e-5
    # the scene really shadows: plane vertices under the sphere lose most of their sky
    unshadowed = cgaprt.bake(
        v, f, n, bands=3, mode="unshadowed", samples=samples, seed=seed, progress=False
    )
    loss = unshadowed[:n_plane, 0] - tr.coeffs[:n_plane, 0]
    assert loss.max() > 0.1 and (loss > 1e-3).sum() > 20
    assert tr.info["occlusion_rays"] > 0


def test_vertex_inside_closed_box_gets_zero():
    box = trimesh.creation.box(extents=(2, 2, 2))
    inner = (
        np.array([[-0.2, -0.2, 0.0], [0.2, -0.2, 0.0], [0.0, 0.3, 0.0]]),
        np.array([[0, 1, 2]]),
        None,
    )
    v = np.concatenate([box.vertices, inner[0]])
    f = np.concatenate([box.faces, inner[1] + len(box.vertices)])
    for mode in ("shadowed", "interreflected"):
        tr = cgaprt.bake(
            v,
            f,
            bands=3,
            mode=mode,
            samples=512,
            bounces=2,
            albedo=0.9,
            progress=False,
            return_info=True,
        )
        assert np.all(tr.coeffs[-3:] == 0.0), mode
        # the box's own corners see the sky
        assert np.all(tr.coeffs[:8, 0] > 0.05)
    assert tr.info["normals"] == "computed"


# --------------------------------------------------------------------------------------------------
# interreflection
def test_interreflected_with_black_occluder_equals_shadowed():
    (v, f, n), n_plane = sphere_over_plane()
    albedo = np.zeros(len(v), dtype=np.float32)
    albedo[:n_plane] = 0.8  # the plane reflects, the sphere is black
    kw = dict(bands=3, samples=256, seed=2, albedo=albedo, progress=False)
    shadowed = cgaprt.bake(v, f, n, mode="shadowed", **kw)
    inter = cgaprt.bake(v, f, n, mode="interreflected", bounces=3, **kw)
    np.testing.assert_array_equal(inter, shadowed)
    # a grey sphere reflects light onto the plane
    albedo[n_plane:] = 0.5
    inter = cgaprt.bake(v, f, n, mode="interreflected", bounces=1, **kw)
    shadowed = cgaprt.bake(v, f, n, mode="shadowed", **kw)
    assert np.max(inter[:n_plane, 0] - shadowed[:n_plane, 0]) > 1e-3
    # bounces=0 is exactly shadowed; a global albedo of 0 gives zero transfer
    zero = cgaprt.bake(v, f, n, mode="interreflected", bounces=0, **kw)
    np.testing.assert_array_equal(zero, shadowed)
    kw["albedo"] = 0.0
    assert not np.any(cgaprt.bake(v, f, n, mode="interreflected", **kw))


def open_box(n=8):
    """Five inward-facing walls of the unit cube (the top is open to the sky)."""
    walls = [
        grid(n, [0, 0, 0], [1, 0, 0], [0, 1, 0]),  # floor, normal +z
        grid(n, [0, 0, 0], [0, 0, 1], [1, 0, 0]),  # y = 0 wall, normal +y
        grid(n, [0, 1, 0], [1, 0, 0], [0, 0, 1]),  # y = 1 wall, normal -y
        grid(n, [0, 0, 0], [0, 1, 0], [0, 0, 1]),  # x = 0 wall, normal +x
        grid(n, [1, 0, 0], [0, 0, 1], [0, 1, 0]),  # x = 1 wall, normal -x
    ]
    return combine(*walls)


@pytest.mark.parametrize("albedo", [0.5, 0.9])
def test_interreflection_grows_with_bounces_and_stays_bounded(albedo):
    v, f, n = open_box()
    for k, axis in enumerate(["z", "y", "y", "x", "x"]):  # the walls face into the box
        wall = n[k * 81 : (k + 1) * 81]
        centre = v[k * 81 : (k + 1) * 81].mean(axis=0)
        assert np.all(wall @ ([0.5, 0.5, 0.5] - centre) > 0), axis
    L = uniform_light(3)
    shades = [
        cgaprt.shade(
            cgaprt.bake(
                v,
                f,
                n,
                mode="interreflected",
                bounces=b,
                albedo=albedo,
                samples=256,
                seed=1,
                progress=False,
            ),
            L,
        )[:, 0]
        for b in range(5)
    ]
    means = np.array([s.mean() for s in shades])
    assert np.all(np.diff(means) > 0), means
    for a, b in zip(shades, shades[1:]):
        assert np.all(b >= a - 1e-6)
    increments = np.diff(means)
    assert np.all(increments[1:] < increments[:-1])  # geometric decay for albedo < 1
    # each bounce multiplies by at most albedo (x the estimator's ~1 % cosine-integral error)
    assert np.all(increments[1:] <= albedo * increments[:-1] * 1.02)
    assert shades[-1].max() <= albedo / (1 - albedo) * 1.02


# --------------------------------------------------------------------------------------------------
# determinism, progress, cancellation
def test_deterministic_for_seed_and_threads():
    (v, f, n), _ = sphere_over_plane()
    kw = dict(mode="interreflected", bounces=1, samples=128, seed=5, progress=False, albedo=0.5)
    a = cgaprt.bake(v, f, n, threads=1, **kw)
    b = cgaprt.bake(v, f, n, threads=2, **kw)
    c = cgaprt.bake(v, f, n, threads=2, **kw)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(b, c)
    kw["seed"] = 6
    assert np.max(np.abs(cgaprt.bake(v, f, n, **kw) - a)) > 1e-4


@pytest.mark.parametrize("query", ["single", "packet4", "packet8", "packet16", "stream"])
def test_ray_queries_agree(query):
    (v, f, n), _ = sphere_over_plane()
    kw = dict(mode="interreflected", bounces=1, samples=128, seed=5, progress=False, albedo=0.5)
    np.testing.assert_array_equal(
        cgaprt.bake(v, f, n, ray_query=query, **kw), cgaprt.bake(v, f, n, ray_query="stream", **kw)
    )


def test_progress_callback_and_bar(capsys, monkeypatch):
    from cgaprt.prt import progress

    v, f, n = unit_sphere(3)
    calls = []
    cgaprt.bake(
        v,
        f,
        n,
        mode="interreflected",
        bounces=1,
        samples=64,
        progress=lambda d, t: calls.append((d, t)),
        progress_interval=1,
    )
    assert calls and calls[-1] == (2 * len(v), 2 * len(v))
    assert all(b[0] > a[0] for a, b in zip(calls, calls[1:]))
    cgaprt.bake(v, f, n, mode="shadowed", samples=64, progress=True)
    err = (
        capsys.readouterr().err
    )  # stderr is not a terminal here: no bar, so no \r or ESC [A in logs
    assert err == ""
    monkeypatch.setattr(progress, "writes_to_terminal", lambda: True)
    cgaprt.bake(v, f, n, mode="shadowed", samples=64, progress=True)
    assert "cgaprt bake (shadowed)" in capsys.readouterr().err


def test_cancelled_bake_raises_and_leaves_no_file(tmp_path):
    v, f, n = unit_sphere(4)
    out = tmp_path / "t.npz"
    with pytest.raises(cgaprt.BakeCancelled):
        cgaprt.bake(
            v,
            f,
            n,
            mode="shadowed",
            samples=4096,
            progress=lambda d, t: False,
            progress_interval=1,
            output=out,
        )
    assert not out.exists() and list(tmp_path.iterdir()) == []

    class Boom(Exception):
        pass

    def boom(d, t):
        raise Boom("from the callback")

    with pytest.raises(Boom):
        cgaprt.bake(
            v, f, n, mode="shadowed", samples=4096, progress=boom, progress_interval=1, output=out
        )
    assert list(tmp_path.iterdir()) == []
    # a completed bake writes the file, loadable against the mesh
    tr = cgaprt.bake(
        v, f, n, mode="shadowed", samples=64, progress=False, output=out, return_info=True
    )
    loaded = cgaprt.load_transfer(out, mesh=(v, f))
    np.testing.assert_array_equal(loaded.coeffs, tr.coeffs)


# --------------------------------------------------------------------------------------------------
# input errors and mesh handling
@pytest.mark.parametrize(
    "vertices, faces, message",
    [
        (np.zeros((0, 3)), np.zeros((0, 3), int), "vertices: the mesh has no vertices"),
        (np.eye(3), np.zeros((0, 3), int), "faces: the mesh has no faces"),
        (
            np.array([[0, 0, 0], [1, 0, 0], [np.nan, 1, 0]]),
            [[0, 1, 2]],
            "vertices: vertex 2 has a non-finite",
        ),
        (np.eye(3), [[0, 1, 3]], "faces: face 0 has index 3, outside [0, 3)"),
        (np.eye(3), [[0, -1, 2]], "faces: face 0 has index -1"),
        (np.eye(3), [[0.0, 1.0, 2.0]], "faces: expected an integer array"),
        (np.eye(3)[:, :2], [[0, 1, 2]], "vertices: expected shape (V, 3)"),
        (np.eye(3), [[0, 0, 1]], "faces: all 1 faces are degenerate"),
    ],
)
def test_bad_meshes_give_clear_errors(vertices, faces, message):
    with pytest.raises(ValueError) as err:
        cgaprt.bake(vertices, faces, mode="shadowed", samples=16, progress=False)
    assert message in str(err.value)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(mode="glossy"), "mode: 'glossy'"),
        (dict(bands=0), "bands must be in [1, "),
        (dict(bands=99), "bands must be in [1, "),
        (dict(samples=0), "samples must be in [1, 1048576], got 0"),
        (dict(bounces=-1), "bounces must be in [0, 1024], got -1"),
        (dict(albedo=-0.5), "albedo: must be finite"),
        (dict(albedo=float("nan")), "albedo: must be finite"),
        (dict(albedo=np.ones(2)), "albedo: expected a number or shape (3,)"),
        (dict(albedo=np.array([1.0, -1.0, 1.0])), "albedo: vertex 1 has albedo"),
        (dict(ray_offset=-1.0), "ray_offset: must be finite"),
        (dict(normals=np.ones((2, 3))), "normals: expected shape (3, 3)"),
        (dict(normals=np.full((3, 3), np.inf)), "normals: normal 0 has a non-finite"),
        (dict(ray_query="warp"), "ray_query: 'warp'"),
        (dict(progress="yes"), "progress: expected True"),
    ],
)
def test_bad_options_give_clear_errors(kwargs, message):
    kw = dict(mode="shadowed", samples=16, progress=False)
    kw.update(kwargs)
    with pytest.raises(ValueError) as err:
        cgaprt.bake(np.eye(3), [[0, 1, 2]], **kw)
    assert message in str(err.value)


def test_degenerate_faces_are_skipped_and_counted():
    v, f, n = unit_sphere(1)
    v = np.concatenate(
        [v, [[5.0, 5.0, 5.0], [6.0, 6.0, 6.0], [7.0, 7.0, 7.0]]]
    )  # collinear: zero area
    f = np.concatenate([f, [[0, 0, 1], [len(v) - 3, len(v) - 2, len(v) - 1]]])
    tr = cgaprt.bake(v, f, mode="shadowed", samples=64, progress=False, return_info=True)
    assert tr.info["degenerate_faces"] == 2
    assert tr.info["vertices_without_normal"] == 3  # the collinear points belong to no kept face
    assert np.all(tr.coeffs[-3:] == 0) and np.all(tr.coeffs[:-3, 0] > 0.1)


def test_computed_normals_are_area_weighted():
    from cgaprt import _core

    v, f, _ = unit_sphere(2)
    v = v * [1.0, 2.0, 0.5]  # an ellipsoid: area weighting matters
    pm = _core.prepare_mesh(v.astype(np.float32), f, None)
    v32 = v.astype(np.float32).astype(np.float64)
    cross = np.cross(
        v32[f[:, 1]] - v32[f[:, 0]], v32[f[:, 2]] - v32[f[:, 0]]
    )  # 2 x area x unit normal
    acc = np.zeros_like(v32)
    for k in range(3):
        np.add.at(acc, f[:, k], cross)
    ref = acc / np.linalg.norm(acc, axis=1, keepdims=True)
    np.testing.assert_allclose(np.asarray(pm.normals), ref, atol=1e-6)
    assert pm.normals_computed


def test_sphere_samples_binding():
    d, w = cgaprt.sphere_samples(100, "montecarlo", 3)
    assert d.shape == (100, 3) and w.shape == (100,)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1, atol=1e-12)
    np.testing.assert_allclose(w.sum(), 4 * math.pi)
    d2, _ = cgaprt.sphere_samples(100, "montecarlo", 3)
    np.testing.assert_array_equal(d, d2)
    assert not np.array_equal(d, cgaprt.sphere_samples(100, "montecarlo", 4)[0])


def test_ctrl_c_cancels_the_bake(tmp_path):
    import os
    import signal
    import threading

    v, f, n = unit_sphere(5)  # 10k vertices x 8k samples: seconds of work, interrupted after 0.3 s
    out = tmp_path / "t.npz"
    # Python maps SIGINT to KeyboardInterrupt only if it was not ignored at start-up, and a shell
    # without job control starts background jobs (`pytest &`) with it ignored: set the mapping here.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            cgaprt.bake(
                v, f, n, mode="interreflected", bounces=3, samples=8192, progress=False, output=out
            )
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    assert list(tmp_path.iterdir()) == []


def test_non_finite_transfer_is_refused_and_not_written(tmp_path):
    """Interreflection with an absurd albedo overflows: an error, and no file (it used to exit
    0)."""
    v, f, n = open_box(4)
    with pytest.raises(ValueError, match="not finite.*nothing written"):
        cgaprt.bake(
            v,
            f,
            n,
            bands=3,
            mode="interreflected",
            bounces=4,
            albedo=1e30,
            samples=64,
            progress=False,
            output=tmp_path / "t.npz",
        )
    assert not list(tmp_path.iterdir())
