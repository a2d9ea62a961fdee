"""Hostile numbers (issue S): an axis whose norm overflows is normalised (scaled by its largest
component first), a zero or non-finite axis is refused by name; `convert` (and the coefficient
reader) refuse booleans, out-of-range and non-finite numbers naming the file and the field."""

import json

import numpy as np
import pytest
from cgaprt.core.rotor import Rotor
from cgaprt.io.coefficients import Coefficients, write_coefficients
from conftest import cli_process


@pytest.fixture
def coeffs(tmp_path):
    path = tmp_path / "c.json"
    write_coefficients(path, Coefficients(np.linspace(-1, 1, 27).reshape(9, 3), source="test"))
    return path


def _refused(r, out, *words):
    lines = r.stderr.strip().splitlines()
    assert r.returncode != 0 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert lines[0].startswith("cgaprt "), lines[0]
    for w in words:
        assert w in lines[0], lines[0]
    assert not out.exists()


@pytest.mark.parametrize(
    "axis, expected",
    [("1e308,1e308,1e308", (1, 1, 1)), ("1e-320,0,0", (1, 0, 0)), ("0,-1.7e308,0", (0, -1, 0))],
)
def test_huge_and_tiny_axes_give_the_rotation_about_their_direction(
    coeffs, tmp_path, axis, expected
):
    out = tmp_path / "r.json"
    r = cli_process("rotate", coeffs, "--axis-angle", f"{axis},90", "-o", out)
    assert r.returncode == 0, r.stderr
    q = json.loads(out.read_text())["rotation"][-1]["rotor_wxyz"]
    assert np.allclose(q, Rotor.from_axis_angle(expected, 90, degrees=True).as_array())
    assert not np.allclose(q, [1, 0, 0, 0])
    assert np.allclose(Rotor.from_axis_angle((1e308,) * 3, np.pi).as_array()[1:], 3**-0.5)


@pytest.mark.parametrize(
    "value, words",
    [
        ("0,0,0,90", ["--axis-angle", "axis", "zero"]),
        ("-0.0,0,0,90", ["--axis-angle", "axis", "zero"]),
        ("1e309,0,0,90", ["--axis-angle", "NaN or infinity"]),
        ("nan,0,0,90", ["--axis-angle", "NaN or infinity"]),
        ("1,0,0,inf", ["--axis-angle", "NaN or infinity"]),
    ],
)
def test_zero_and_non_finite_axes_are_refused_by_name(coeffs, tmp_path, value, words):
    out = tmp_path / "r.json"
    _refused(cli_process("rotate", coeffs, "--axis-angle", value, "-o", out), out, *words)


def _threejs(tmp_path, coeffs):
    out = tmp_path / "three.json"
    assert cli_process("convert", coeffs, "--to", "threejs", "-o", out).returncode == 0
    return out


@pytest.mark.parametrize(
    "edit, words",
    [
        (
            lambda t: t.replace('"intensity": 1.0', '"intensity": true'),
            ["object.intensity", "true"],
        ),
        (
            lambda t: t.replace('"intensity": 1.0', '"intensity": ' + "9" * 400),
            ["object.intensity", "out of range"],
        ),
        (
            lambda t: t.replace('"intensity": 1.0', '"intensity": 1e400'),
            ["object.intensity", "out of range"],
        ),
        (lambda t: t.replace('"intensity": 1.0', '"intensity": NaN'), ["not valid JSON", "NaN"]),
        (lambda t: t.replace('"intensity": 1.0', '"intensity": ' + "9" * 5000), ["not valid JSON"]),
        (
            lambda t: t.replace('"sh": [', '"sh": [' + "1" * 400 + ", ", 1),
            ["object.sh[0]", "out of range"],
        ),
    ],
)
def test_convert_refuses_booleans_and_out_of_range_numbers(tmp_path, coeffs, edit, words):
    three = _threejs(tmp_path, coeffs)
    bad = tmp_path / "bad.json"
    bad.write_text(edit(three.read_text()))
    out = tmp_path / "out.json"
    r = cli_process("convert", bad, "--to", "webxr", "-o", out)
    _refused(r, out, "cgaprt convert: error: input ", "bad.json", *words)


def test_convert_names_the_file_of_an_unrecognised_document(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"hello": 1}')
    out = tmp_path / "out.json"
    _refused(cli_process("convert", bad, "--to", "webxr", "-o", out), out, "bad.json")


@pytest.mark.parametrize(
    "edit, words",
    [
        (lambda d: d["coefficients"][2].__setitem__(1, 10**400), ["coefficients[2][1]", "range"]),
        (lambda d: d.__setitem__("version", True), ["version"]),
    ],
)
def test_the_coefficient_reader_refuses_them_too(tmp_path, coeffs, edit, words):
    doc = json.loads(coeffs.read_text())
    edit(doc)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    for sub in (["rotate", bad, "--rotor", "1,0,0,0"], ["convert", bad, "--to", "webxr"]):
        out = tmp_path / "out.json"
        _refused(cli_process(*sub, "-o", out), out, "bad.json", *words)
