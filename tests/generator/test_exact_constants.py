"""Issue N: the generator's constants are exact and correctly rounded, and generation is a pure
function of its inputs (no CPU, BLAS, thread count or hash seed in the bytes)."""

import functools
import os
import re
import subprocess
import sys
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from cgaprt.generator import exact
from cgaprt.generator.cli import main
from cgaprt.generator.families.rotation import paper, points
from cgaprt.generator.families.rotation.exact import quarter_turn_blocks
from sh_reference import real_sh_scipy

REPO = Path(__file__).resolve().parents[2]

# A numeric literal: digits with a decimal point and/or an exponent, an optional f suffix. Integers
# (indices, T(2), shifts) are exact in every type and not checked.
LITERAL = re.compile(
    r"(?<![\w.])((?:\d+\.\d*|\.\d+)(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+)(f?)(?![\w.])"
)


def _ulp(value: float, bits: int) -> mpmath.mpf:
    exponent = mpmath.floor(mpmath.log(abs(mpmath.mpf(value)), 2)) if value else -1074
    return mpmath.mpf(2) ** (exponent - bits + 1)


def _literals(path: Path):
    """(text, significand bits) of every literal outside comments: float in GLSL and in C++ with an
    f
    suffix, double otherwise (T(...) literals are the double the C++ reads)."""
    glsl = path.suffix == ".glsl" or path.name.endswith("_glsl.hpp")
    for line in path.read_text().splitlines():
        code = line.split("//", 1)[0]
        for text, suffix in LITERAL.findall(code):
            yield text, exact.FLOAT_BITS if glsl or suffix else exact.DOUBLE_BITS


@pytest.fixture(scope="module")
def generated_with_ledger(tmp_path_factory):
    out = tmp_path_factory.mktemp("gen")
    with exact.ledger() as ledger:
        assert (
            main(
                [
                    *map(str, sorted((REPO / "specs").glob("*.cga"))),
                    "--out",
                    str(out),
                    "--bands",
                    "8",
                ]
            )
            == 0
        )
    return out, ledger


def test_every_rounded_constant_is_within_half_an_ulp(generated_with_ledger):
    _, ledger = generated_with_ledger
    assert len(ledger) > 10_000
    mpmath.mp.dps = exact.DIGITS
    worst = 0
    for value, bits, rounded in set(ledger):  # about 1,100 distinct of 17,000
        reference = mpmath.mpf(sp.N(sp.sympify(value), exact.DIGITS))
        if rounded == 0:
            assert reference == 0, value
            continue
        err = abs(mpmath.mpf(rounded) - reference) / _ulp(rounded, bits)
        assert err <= 0.5, (value, bits, rounded, err)
        worst = max(worst, err)
    assert worst > 0.4  # the check sees real rounding, not only exact binary values


def test_every_literal_in_the_generated_code_was_rounded_by_the_ledger(generated_with_ledger):
    """Each literal of every generated file reads back (correctly rounded, as compilers read) as a
    value the generator rounded from an exact constant: nothing printed bypasses exact.py."""
    out, ledger = generated_with_ledger
    known = {
        bits: {abs(r) for _, b, r in ledger if b == bits}
        for bits in (exact.FLOAT_BITS, exact.DOUBLE_BITS)
    }
    checked = 0
    for path in sorted(p for p in out.rglob("*") if p.suffix in (".hpp", ".glsl")):
        for text, bits in _literals(path):
            with mpmath.workprec(bits):
                value = float(+mpmath.mpf(text))
            assert value in known[bits], (
                f"{path.relative_to(out)}: literal {text} was not rounded by exact.py"
            )
            checked += 1
    assert checked > 10_000


def quadrature_matrix(bands: int, turn: np.ndarray) -> np.ndarray:
    """D_ij = integral of Y_i(s) Y_j(M^T s) ds (scipy's SH), exact for band < bands by
    Gauss-Legendre
    in cos theta x uniform phi."""
    x, w = np.polynomial.legendre.leggauss(bands + 2)
    nphi = 2 * bands + 2
    phi = (np.arange(nphi) + 0.5) * 2 * np.pi / nphi
    ct, wt, ph = np.repeat(x, nphi), np.repeat(w, nphi) * 2 * np.pi / nphi, np.tile(phi, len(x))
    st = np.sqrt(1 - ct * ct)
    s = np.stack([st * np.cos(ph), st * np.sin(ph), ct], axis=1)
    return (real_sh_scipy(s, bands) * wt[:, None]).T @ real_sh_scipy(s @ turn, bands)


@pytest.mark.parametrize(
    "axis,turn",
    [("x", [[1, 0, 0], [0, 0, -1], [0, 1, 0]]), ("y", [[0, 0, 1], [0, 1, 0], [-1, 0, 0]])],
)
def test_quarter_turn_blocks_are_the_rotation(axis, turn):
    bands = 17
    D = quadrature_matrix(bands, np.array(turn, dtype=float))
    for l, block in enumerate(quarter_turn_blocks(bands, axis)):
        exact_block = np.array(block.evalf(20).tolist(), dtype=float)
        np.testing.assert_allclose(
            exact_block, D[l * l : (l + 1) ** 2, l * l : (l + 1) ** 2], atol=1e-12
        )
    for l, block in enumerate(quarter_turn_blocks(9, axis)):  # orthogonal, exactly
        assert (block * block.T).applyfunc(sp.nsimplify) == sp.eye(2 * l + 1)


def test_point_sets_are_the_best_candidates():
    for bands, index in points.POINT_SET.items():
        assert points.best_candidate(bands) == index


LOBE_BANDS = 9


def _meridian_direction(t, phi: float) -> np.ndarray:
    t = np.atleast_1d(t)
    return np.stack([np.sin(t) * np.cos(phi), np.sin(t) * np.sin(phi), np.cos(t)], axis=1)


@functools.lru_cache(maxsize=None)
def _meridian_grid(phi: float):
    """scipy's SH of LOBE_BANDS bands on a dense grid along the meridian at longitude phi (shared by
    every (l, m) whose lobe lies there)."""
    grid = np.linspace(0.0, np.pi, 20001)
    return grid, real_sh_scipy(_meridian_direction(grid, phi), LOBE_BANDS)


def _numeric_lobe(l: int, m: int) -> np.ndarray:
    """Independent of the exact search: a dense grid of scipy's SH along the meridian, then
    golden-section refinement (the one nearest +z on ties)."""
    phi = 0.0 if m > 0 else np.pi / (2 * abs(m))
    i = l * (l + 1) + m
    grid, values = _meridian_grid(phi)
    v = values[:, i]
    k = int(np.argmax(v > v.max() - 1e-9 * abs(v.max())))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    g = (np.sqrt(5) - 1) / 2
    for _ in range(80):
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
        va, vb = real_sh_scipy(_meridian_direction(np.array([a, b]), phi), l + 1)[:, i]
        hi, lo = (b, lo) if va >= vb else (hi, a)
    return _meridian_direction(0.5 * (lo + hi), phi)[0]


def test_paper_lobes_match_a_numeric_search():
    bands = LOBE_BANDS
    directions, values = paper.lobe_directions(bands)
    for l in range(1, bands):
        for m in range(-l, l + 1):
            if m == 0:
                continue
            i = l * (l + 1) + m
            p = np.array([float(c) for c in directions[i]])
            np.testing.assert_allclose(
                p, _numeric_lobe(l, m), atol=1e-7, err_msg=f"(l, m) = ({l}, {m})"
            )
            assert float(values[i]) == pytest.approx(real_sh_scipy(p[None], bands)[0, i], rel=1e-12)


def test_generation_is_the_same_under_other_blas_kernels_and_hash_seeds():
    """cgaprt-gen --check under OpenBLAS kernels for other CPUs (the ones this CPU can run), one
    BLAS thread and different hash seeds: the committed bytes do not depend on them."""
    # Four kernels (issue N's minimum; each run is a full regeneration, about 30 CPU-seconds):
    # SkylakeX where the CPU runs it, Nehalem otherwise.
    flags = Path("/proc/cpuinfo").read_text()
    cores = ["Prescott", "SkylakeX" if "avx512f" in flags else "Nehalem", "Haswell", "Zen"]
    runs = []
    for seed, core in enumerate(cores):
        env = dict(
            os.environ,
            OPENBLAS_CORETYPE=core,
            OPENBLAS_NUM_THREADS="1",
            OMP_NUM_THREADS="1",
            PYTHONHASHSEED=str(seed * 7919),
        )
        runs.append(
            (
                core,
                seed,
                subprocess.Popen(
                    [sys.executable, "-m", "cgaprt.generator", "--check"],
                    cwd=REPO,
                    env=env,
                    stdout=subprocess.PIPE,
                    stderr=subprocess.STDOUT,
                    text=True,
                ),
            )
        )
    for core, seed, proc in runs:
        output = proc.communicate()[0]
        assert proc.returncode == 0, (
            f"OPENBLAS_CORETYPE={core} PYTHONHASHSEED={seed * 7919}: {output}"
        )
