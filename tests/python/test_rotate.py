"""cgaprt.rotate: the exact kernel against the Ivanic baseline and SH re-projection (scipy's SH),
the batched paths against single calls, the paper's method against its Table 2, shapes, dtypes
and errors."""

import cgaprt
import numpy as np
import pytest
from cgaprt import Rotor
from cgaprt.core.conventions import cs_phase_signs
from rotation_reference import reproject_rotated

RNG = np.random.default_rng(99)


def random_rotor():
    return Rotor(*RNG.normal(size=4))


@pytest.mark.parametrize("bands", range(1, 9))
@pytest.mark.parametrize("cs_phase", [False, True])
def test_exact_equals_ivanic_and_reprojection(bands, cs_phase):
    for _ in range(4):
        r = random_rotor()
        c = RNG.normal(size=(bands * bands, 3))
        exact = cgaprt.rotate(c, r, method="exact", cs_phase=cs_phase)
        np.testing.assert_allclose(
            exact, cgaprt.rotate(c, r, method="ivanic", cs_phase=cs_phase), atol=1e-12
        )
        np.testing.assert_allclose(exact, reproject_rotated(c, r.matrix(), cs_phase), atol=1e-12)


def test_exact_near_gimbal_lock_and_half_turns():
    # Rotors with |A||B| -> 0 in the ZYZ form (rotations about z, and half turns about horizontal
    # axes).
    bands = 8
    c = RNG.normal(size=bands * bands)
    for r in [
        Rotor.from_axis_angle([0, 0, 1], 0.3),
        Rotor.from_axis_angle([1, 0, 0], np.pi),
        Rotor.from_axis_angle([1, 1, 0], np.pi),
        Rotor(1, 0, 0, 1e-9),
        Rotor(1e-9, 1, 0, 0),
        Rotor.identity(),
    ]:
        np.testing.assert_allclose(
            cgaprt.rotate(c, r), cgaprt.rotate(c, r, method="ivanic"), atol=1e-12
        )


def test_rotates_the_function():
    # g(s) = f(R^-1 s): a lobe along +z (Y_1^0), rotated +90 deg about +y, points along +x (Y_1^1).
    c = np.array([0.0, 0.0, 1.0, 0.0])
    out = cgaprt.rotate(c, Rotor.from_axis_angle([0, 1, 0], np.pi / 2))
    np.testing.assert_allclose(out, [0, 0, 0, 1], atol=1e-15)
    # The rotated function's maximum follows the rotor: evaluate at R d.
    bands = 4
    d = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    c = cgaprt.sh_eval(d[None, :], bands)[0]  # a "delta" towards d (band-limited)
    r = random_rotor()
    g = cgaprt.rotate(c, r)
    np.testing.assert_allclose(g, cgaprt.sh_eval(r.apply(d)[None, :], bands)[0], atol=1e-13)


@pytest.mark.parametrize("method", ["exact", "paper", "ivanic"])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_batched_paths_equal_single_calls(method, dtype):
    bands, n = 5, 37  # > 2 tiles of 16 sets plus a tail in the packed-matrix path
    coeffs = RNG.normal(size=(n, bands * bands, 3)).astype(dtype)
    rotors = RNG.normal(size=(n, 4))
    tol = 1e-5 if dtype == np.float32 else 1e-14
    # (a) one rotor per set
    a = cgaprt.rotate(coeffs, rotors, method=method)
    assert a.dtype == dtype and a.shape == coeffs.shape
    for i in range(n):
        np.testing.assert_allclose(
            a[i], cgaprt.rotate(coeffs[i], rotors[i], method=method), atol=tol
        )
    # (b) one rotor for every set (the packed matrix path)
    b = cgaprt.rotate(coeffs, rotors[0], method=method)
    for i in range(n):
        np.testing.assert_allclose(
            b[i], cgaprt.rotate(coeffs[i], rotors[0], method=method), atol=tol
        )
    # scalar batches (N, n^2) and per-channel consistency
    s = cgaprt.rotate(coeffs[:, :, 1], rotors, method=method)
    np.testing.assert_allclose(s, a[:, :, 1], atol=tol)
    # dense matrix view agrees
    d = cgaprt.sh_rotation_matrix(rotors[0], bands, method=method)
    np.testing.assert_allclose(
        b[0].astype(np.float64), d @ coeffs[0].astype(np.float64), atol=10 * tol
    )


def test_large_batches_use_threads_deterministically():
    bands, n = 3, 5000
    coeffs = RNG.normal(size=(n, bands * bands))
    rotors = RNG.normal(size=(n, 4))
    one = cgaprt.rotate(coeffs, rotors, threads=1)
    np.testing.assert_array_equal(cgaprt.rotate(coeffs, rotors, threads=2), one)
    np.testing.assert_allclose(
        one[1234], cgaprt.rotate(coeffs[1234], rotors[1234], method="ivanic"), atol=1e-13
    )
    b = cgaprt.rotate(coeffs, rotors[0], threads=2)
    np.testing.assert_array_equal(b, cgaprt.rotate(coeffs, rotors[0], threads=1))


def test_float32_is_kept_and_accurate():
    bands = 8
    c64 = RNG.normal(size=(bands * bands, 3))
    r = random_rotor()
    out32 = cgaprt.rotate(c64.astype(np.float32), r)
    assert out32.dtype == np.float32
    np.testing.assert_allclose(out32, cgaprt.rotate(c64, r), atol=2e-5)
    assert cgaprt.rotate(c64, r).dtype == np.float64
    assert cgaprt.rotate(np.arange(9), r).dtype == np.float64  # integers become float64


def test_rotor_forms_and_normalisation_agree():
    c = RNG.normal(size=16)
    r = random_rotor()
    ref = cgaprt.rotate(c, r)
    np.testing.assert_allclose(cgaprt.rotate(c, r.as_array()), ref, atol=1e-14)
    np.testing.assert_allclose(
        cgaprt.rotate(c, 3.5 * r.as_array()), ref, atol=1e-14
    )  # non-unit: normalised
    np.testing.assert_allclose(
        cgaprt.rotate(c, -r.as_array()), ref, atol=1e-14
    )  # -R is the same rotation
    np.testing.assert_allclose(
        cgaprt.rotate(c, r.as_array()[None, :]), ref, atol=1e-14
    )  # (1, 4) for one set


def test_cs_phase_is_the_conjugated_rotation():
    bands = 6
    c = RNG.normal(size=bands * bands)
    r = random_rotor()
    s = cs_phase_signs(bands)
    np.testing.assert_allclose(
        cgaprt.rotate(s * c, r, cs_phase=True), s * cgaprt.rotate(c, r), atol=1e-13
    )


def test_paper_method_reproduces_table_2():
    # The paper's Table 2: coefficients of its equation-29 light (Condon-Shortley phase convention),
    # "rotated" 190 deg about +y by its Section 3.3 method. That method is NOT a rotation: it scales
    # each coefficient by Y_i(R p_i) / Y_i(p_i) and never mixes coefficients within a band (see
    # README.md ("The paper, checked")); reproducing the printed numbers shows the implementation is
    # faithful.
    table_in = np.array(
        [0.39809, -0.21072, 0.28598, 0.28165, -0.31430, -0.00145, 0.13110, 0.00041, 0.09321]
    )
    table_out = np.array(
        [0.39809, -0.21072, -0.28164, -0.27737, 0.309526, 0.001428, 0.12517, 0.00038, 0.09039]
    )
    r = Rotor.from_axis_angle([0, 1, 0], np.radians(190))
    out = cgaprt.rotate(table_in, r, method="paper", cs_phase=True)
    np.testing.assert_allclose(out, table_out, atol=2e-5)
    # ... and the exact rotation of the same input (README: the paper, checked) is quite different:
    exact = cgaprt.rotate(table_in, r, method="exact", cs_phase=True)
    np.testing.assert_allclose(
        exact,
        [0.39809, -0.21072, -0.33054, -0.22771, 0.30927, 0.05601, 0.12773, -0.02251, 0.09516],
        atol=2e-5,
    )
    # The paper's map is diagonal (never mixes coefficients), so it is not a representation.
    d = cgaprt.sh_rotation_matrix(r, 3, method="paper", cs_phase=True)
    np.testing.assert_array_equal(d, np.diag(np.diag(d)))
    r2 = random_rotor()
    d12 = cgaprt.sh_rotation_matrix(r * r2, 3, method="paper")
    assert (
        np.max(
            np.abs(
                d12
                - cgaprt.sh_rotation_matrix(r, 3, method="paper")
                @ cgaprt.sh_rotation_matrix(r2, 3, method="paper")
            )
        )
        > 1e-2
    )


@pytest.mark.parametrize(
    "coeffs,rotor,match",
    [
        (np.zeros(9), np.zeros(4), "zero rotor"),
        (np.zeros(9), [np.nan, 0, 0, 1], "finite"),
        (np.zeros(9), np.ones(3), "rotor"),
        (np.zeros(9), np.ones((2, 4)), "rotor"),  # 2 rotors for 1 set
        (np.zeros((5, 9)), np.ones((4, 4)), "rotor"),  # 4 rotors for 5 sets
        (np.zeros((5, 9)), np.ones((5, 4, 1)), "rotor"),
        (np.zeros(10), np.ones(4), "coeffs"),  # not a square
        (np.zeros((9, 2)), np.ones(4), "coeffs"),
        (np.zeros((2, 9, 4)), np.ones(4), "coeffs"),
        (np.zeros((1, 2, 9, 3)), np.ones(4), "coeffs"),
        (np.full(9, np.nan), np.ones(4), "coeffs"),
        (np.zeros(9, dtype=complex), np.ones(4), "coeffs"),
        (np.zeros(81 * 4), np.ones(4), "bands"),  # 18 bands: beyond the exact kernel
    ],
)
def test_errors_name_the_argument(coeffs, rotor, match):
    with pytest.raises(ValueError, match=match):
        cgaprt.rotate(coeffs, rotor)


def test_bad_method_and_threads():
    with pytest.raises(ValueError, match="method"):
        cgaprt.rotate(np.zeros(9), np.ones(4), method="fast")
    with pytest.raises(ValueError, match="threads"):
        cgaprt.rotate(np.zeros(9), np.ones(4), threads=-1)


def test_per_set_rotor_checks_in_cpp_match_the_rotor_rules():
    """The C++ pass that replaced the numpy normalisation: any non-zero length works (tiny and huge
    rotors are scaled, in either dtype), and bad rotors or coefficients anywhere in a large batch
    (other chunks, other threads) give the same messages as cgaprt.core.rotor, indices included."""
    rng = np.random.default_rng(7)
    n = 5000
    c = rng.normal(size=(n, 16))
    q = rng.normal(size=(n, 4))
    unit = q / np.linalg.norm(q, axis=1, keepdims=True)
    want = cgaprt.rotate(c, unit)
    scale = np.where(np.arange(n) % 3 == 0, 1e-150, np.where(np.arange(n) % 3 == 1, 1e150, 7.0))[
        :, None
    ]
    np.testing.assert_allclose(cgaprt.rotate(c, q * scale), want, atol=1e-12)
    c32 = c.astype(np.float32)
    for q32 in (
        (q * 1e-20).astype(np.float32),
        (q * 1e18).astype(np.float32),
        unit,
    ):  # float32 or float64 rotors
        np.testing.assert_allclose(cgaprt.rotate(c32, q32, threads=2), want, atol=2e-5)
    bad = unit.copy()
    bad[[3, 4100]] = 0
    with pytest.raises(
        ValueError,
        match=r"^rotor: a zero rotor is not a rotation \(zero rotor at index \[3, 4100\]\)$",
    ):
        cgaprt.rotate(c, bad, threads=2)
    bad[4999, 2] = np.inf
    with pytest.raises(ValueError, match=r"non-finite rotor at index \[4999\]"):
        cgaprt.rotate(c32, bad, threads=2)
    late = c.copy()
    late[4321, 5] = np.nan
    with pytest.raises(ValueError, match=r"^coeffs must be finite \(found NaN or inf\)$"):
        cgaprt.rotate(late, unit, threads=2)
    with pytest.raises(ValueError, match="coeffs must be finite"):
        cgaprt.rotate(late, unit[0], method="ivanic")


@pytest.mark.parametrize("method", ["exact", "paper"])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("channels", [1, 3, 5])
def test_per_set_rotors_of_any_length_and_bad_ones_in_every_kernel_path(method, dtype, channels):
    """Per-set rotors of any finite non-zero length rotate as their unit rotors (tiny and huge ones
    are rescaled before the kernels see them), and a zero or non-finite rotor is reported by index:
    every band count, both families and dtypes, and more channels than the kernels stage (those
    go set by set), since each is its own code path."""
    from cgaprt import _core  # cgaprt.rotate takes 1 or 3 channels; the kernels any number

    def rotate(c, q):
        return _core.rotate_sets(c, q, method, False, 0)

    rng = np.random.default_rng(11)
    n = 40
    tiny, huge = (1e-17, 1e17) if dtype == np.float32 else (1e-150, 1e150)
    for bands in range(1, 9):
        c = rng.normal(size=(n, bands * bands, channels)).astype(dtype)
        q = rng.normal(size=(n, 4))
        unit = q / np.linalg.norm(q, axis=1, keepdims=True)
        want = rotate(c.astype(np.float64), unit)
        scale = np.where(np.arange(n) % 3 == 0, tiny, np.where(np.arange(n) % 3 == 1, huge, 3.0))[
            :, None
        ]
        scaled = (q * scale).astype(dtype)
        got = rotate(c, scaled)
        np.testing.assert_allclose(
            got, want, atol=5e-5 if dtype == np.float32 else 1e-12, err_msg=f"bands {bands}"
        )
        inplace = c.copy()  # in place the rotors are checked before the kernel, else after it
        _core.rotate_sets(inplace, scaled, method, False, 0, inplace)
        np.testing.assert_array_equal(inplace, got, err_msg=f"bands {bands}, in place")
        for value, message in (
            (0.0, r"zero rotor at index \[13\]"),
            (np.nan, r"non-finite rotor at index \[13\]"),
            (np.inf, r"non-finite rotor at index \[13\]"),
        ):
            bad = unit.astype(dtype)
            bad[13] = value if value == 0 else [1, value, 0, 0]
            with pytest.raises(ValueError, match=message):
                rotate(c, bad)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_a_rotor_needing_rescale_in_one_chunk_of_many(dtype):
    """Sets go to the kernels in chunks (512 sets); a chunk with one tiny rotor is redone from
    rescaled rotors, and the chunks around it are unaffected, on one thread and on two."""
    rng = np.random.default_rng(12)
    c = rng.normal(size=(2000, 16)).astype(dtype)
    q = rng.normal(size=(2000, 4))
    want = cgaprt.rotate(c.astype(np.float64), q)
    q[1300] *= 1e-20 if dtype == np.float32 else 1e-160
    for threads in (1, 2):
        got = cgaprt.rotate(c, q.astype(dtype), threads=threads)
        np.testing.assert_allclose(got, want, atol=5e-5 if dtype == np.float32 else 1e-12)


def test_out_reuses_the_callers_array_and_may_be_in_place():
    rng = np.random.default_rng(8)
    c = rng.normal(size=(600, 9, 3)).astype(np.float32)
    q = rng.normal(size=(600, 4))
    want = cgaprt.rotate(c, q)
    out = np.empty_like(c)
    assert cgaprt.rotate(c, q, out=out) is out
    np.testing.assert_array_equal(out, want)
    inplace = c.copy()
    cgaprt.rotate(inplace, q, out=inplace)
    np.testing.assert_array_equal(inplace, want)
    np.testing.assert_array_equal(cgaprt.rotate(c, q[0], out=out), cgaprt.rotate(c, q[0]))
    for bad in (
        np.empty((600, 9, 3)),
        np.empty((600, 9, 2), np.float32),
        np.empty((600, 3, 9), np.float32).transpose(0, 2, 1),
    ):
        with pytest.raises(ValueError, match="out must be a writeable C-contiguous array of shape"):
            cgaprt.rotate(c, q, out=bad)


@pytest.mark.parametrize("method", ["exact", "paper"])
def test_a_non_finite_coefficient_anywhere_is_refused(method):
    """The C++ pass checks each chunk's output for exact and paper (tests the premise: a NaN or inf
    in any input coefficient reaches the output), the input for ivanic and in-place calls."""
    rotors = [
        cgaprt.Rotor.identity(),
        cgaprt.Rotor.from_axis_angle([0, 0, 1], 0.7),
        cgaprt.Rotor.from_axis_angle([1, 1, 0], np.pi),
        cgaprt.Rotor(0.3, -0.5, 0.2, 0.8),
    ]
    for bands in range(1, 9):
        for i in range(bands * bands):
            for bad in (np.nan, np.inf, -np.inf):
                c = np.zeros((3, bands * bands), np.float32)
                c[1, i] = bad
                for r in rotors:
                    with pytest.raises(ValueError, match="coeffs must be finite"):
                        cgaprt.rotate(c, r, method=method)
                    with pytest.raises(ValueError, match="coeffs must be finite"):
                        cgaprt.rotate(c, np.tile(r.as_array(), (3, 1)), method=method)
    c = np.ones((3, 9))
    c[2, 4] = np.nan
    with pytest.raises(ValueError, match="coeffs must be finite"):
        cgaprt.rotate(c, cgaprt.Rotor.identity(), out=c)
    big = np.full(
        (2, 9), 3e38, np.float32
    )  # finite input whose rotation overflows float32: not an error
    cgaprt.rotate(big, cgaprt.Rotor.from_axis_angle([1, 0, 0], 1.0))
