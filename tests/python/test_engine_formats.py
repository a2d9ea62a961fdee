"""SH light in engine conventions (cgaprt/io/engine_formats.py), checked by three.js's own code
under node
and by the independent scipy SH reference."""

import json

import cgaprt
import node_tools
import numpy as np
import pytest
from cgaprt.io.coefficients import Coefficients, write_coefficients
from cgaprt.io.engine_formats import (
    FORMATS,
    Y_UP_MATRIX,
    Y_UP_ROTOR,
    detect_format,
    from_format,
    from_y_up,
    to_format,
    to_y_up,
)
from conftest import cli_process
from sh_reference import random_directions, real_sh_scipy

# three.js's SphericalHarmonics3.getAt uses these 6-digit constants for Y_0 .. Y_8 (no CS phase).
THREE_GETAT = np.array(
    [0.282095, 0.488603, 0.488603, 0.488603, 1.092548, 1.092548, 0.315392, 1.092548, 0.546274]
)
EXACT = np.array(
    [0.5 / np.sqrt(np.pi)]
    + [np.sqrt(3 / (4 * np.pi))] * 3
    + [np.sqrt(15 / (4 * np.pi))] * 2
    + [np.sqrt(5 / (16 * np.pi)), np.sqrt(15 / (4 * np.pi)), np.sqrt(15 / (16 * np.pi))]
)


def _light(seed, bands=3):
    return Coefficients(np.random.default_rng(seed).normal(size=(bands * bands, 3)))


def test_frame_change_is_the_y_up_map():
    assert np.allclose(cgaprt.Rotor.from_array(Y_UP_ROTOR).matrix(), Y_UP_MATRIX, atol=1e-15)
    c = np.random.default_rng(0).normal(size=(25, 3))
    d = random_directions(400, seed=1)
    assert np.allclose(
        real_sh_scipy(d @ Y_UP_MATRIX.T, 5) @ to_y_up(c), real_sh_scipy(d, 5) @ c, atol=1e-12
    )
    assert np.allclose(from_y_up(to_y_up(c)), c, atol=1e-13)


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("bands", [1, 2, 3])
def test_round_trip(fmt, bands):
    c = _light(bands, bands)
    doc = json.loads(json.dumps(to_format(c, fmt)))
    assert detect_format(doc) == fmt
    back = from_format(doc, fmt)
    n = bands * bands
    assert np.allclose(back.coeffs[:n], c.coeffs, rtol=0, atol=1e-12)
    assert np.all(back.coeffs[n:] == pytest.approx(0, abs=1e-15))


def test_cs_phase_input_is_converted():
    c = _light(3)
    with_cs = Coefficients(c.in_convention(cs_phase=True), cs_phase=True)
    assert np.allclose(
        to_format(with_cs, "threejs")["object"]["sh"],
        to_format(c, "threejs")["object"]["sh"],
        atol=1e-14,
    )


def test_four_bands_refused_for_three_band_formats():
    for fmt in ("threejs", "webxr"):
        with pytest.raises(ValueError, match="holds 3 bands.*4 bands"):
            to_format(_light(0, 4), fmt)


@pytest.mark.parametrize(
    "doc, match",
    [
        ({"sphericalHarmonicsCoefficients": [0.0] * 26}, "27 numbers"),
        ({"object": {"type": "LightProbe", "sh": [0.0] * 26 + [float("nan")]}}, "NaN"),
        ({"object": {"type": "Mesh"}}, "not a recognised"),
        ([1, 2, 3], "not a recognised"),
    ],
)
def test_bad_documents(doc, match):
    with pytest.raises(ValueError, match=match):
        from_format(doc, detect_format(doc))


@node_tools.requires_node
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_three_js_evaluates_the_same_light(seed):
    """three's LightProbe (through ObjectLoader) and a WebXR-style fromArray, at 1,000 random
    directions, against cgaprt's evaluation at the same physical directions."""
    c = _light(seed)
    d = random_directions(1000, seed=seed)
    r = node_tools.three(
        {
            "light_probe": to_format(c, "threejs"),
            "webxr": to_format(c, "webxr")["sphericalHarmonicsCoefficients"],
            "dirs": (d @ Y_UP_MATRIX.T).tolist(),
        }
    )
    radiance = cgaprt.sh_eval(d, 3) @ c.coeffs
    irradiance = cgaprt.irradiance_at(d, c.coeffs)
    at, irr, xr = (np.array(r[k]) for k in ("probe_at", "probe_irradiance_at", "webxr_at"))
    # three's basis constants have 6 significant digits (0.315392 for 0.31539157): that, not the
    # convention, limits agreement to ~1.5e-6 of the light's scale ...
    scale = np.abs(radiance).max()
    assert np.abs(at - radiance).max() <= 2e-6 * scale
    assert np.abs(irr - irradiance).max() <= 2e-6 * np.abs(irradiance).max()
    assert np.abs(xr - radiance).max() <= 2e-6 * scale
    # ... and with three's own constants the numbers agree to float64 rounding.
    y_three = cgaprt.sh_eval(d @ Y_UP_MATRIX.T, 3) * (THREE_GETAT / EXACT)
    three_light = np.array(to_format(c, "threejs")["object"]["sh"]).reshape(9, 3)
    assert np.abs(at - y_three @ three_light).max() <= 1e-12 * scale


def test_cli_convert_round_trip(tmp_path):
    c = _light(7)
    write_coefficients(tmp_path / "c.json", c)
    assert (
        cli_process(
            "convert", tmp_path / "c.json", "--to", "threejs", "-o", tmp_path / "probe.json"
        ).returncode
        == 0
    )
    assert (
        cli_process(
            "convert", tmp_path / "probe.json", "--to", "webxr", "-o", tmp_path / "xr.json"
        ).returncode
        == 0
    )
    r = cli_process("convert", tmp_path / "xr.json", "--to", "cgaprt", "-o", tmp_path / "back.json")
    assert r.returncode == 0, r.stderr
    back = cgaprt.read_coefficients(tmp_path / "back.json")
    assert np.allclose(
        back.coeffs, c.coeffs, atol=1e-6
    )  # the JSON keeps float64; WebXR arrays are floats


def test_cli_convert_refuses_four_bands(tmp_path):
    write_coefficients(tmp_path / "c4.json", _light(0, 4))
    r = cli_process("convert", tmp_path / "c4.json", "--to", "webxr", "-o", tmp_path / "xr.json")
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and "holds 3 bands" in r.stderr
    assert not (tmp_path / "xr.json").exists()
