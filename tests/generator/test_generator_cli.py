"""cgaprt-gen: spec errors (file:line:col, exit 2, no files), --check, generation."""

import subprocess
import sys
from pathlib import Path

import pytest
from cgaprt.generator.cli import main
from cgaprt.generator.spec_eval import expand_spec
from cgaprt.generator.spec_parser import SpecError, parse_spec

REPO = Path(__file__).resolve().parents[2]

GOOD = """input s : unit vector;
input R : rotor;
?v = R * s * ~R;
"""


def _expand(text):
    return expand_spec(parse_spec(text, "k.cga"))


@pytest.mark.parametrize(
    "text,message",
    [
        ("input s : vector\n?a = s;", "k.cga:2:1: expected ';' after the input declaration"),
        (
            "input s : matrix;",
            "k.cga:1:11: expected an input kind (scalar, vector, unit vector, rotor), found "
            "'matrix'",
        ),
        ("input s : unit rotor;", "k.cga:1:16: expected 'vector' after 'unit'"),
        ("?a = (1 + ;", "k.cga:1:11: expected an expression, found ';'"),
        ("a = 1 $ 2;", "k.cga:1:7: unexpected character '$'"),
        ("?a = b + 1;", "k.cga:1:6: undefined name 'b'"),
        ("?a = foo(1);", "k.cga:1:6: undefined function 'foo'"),
        (
            "input R : rotor;\n?a = up(R);",
            "k.cga:2:9: expected a Euclidean vector argument for up(), got rotor input 'R'",
        ),
        (
            "input s : vector;\n?a = sqrt(s);",
            "k.cga:2:11: expected a scalar argument for sqrt(), got vector input 's'",
        ),
        ("input s : vector;\na = 1;", "k.cga:1:1: expected at least one output"),
        ("input s : vector;\ninput s : scalar;\n?a = s;", "k.cga:2:1: 's' is already defined"),
        ("?a = up(e1, e2);", "k.cga:1:6: expected 1 argument(s) for up(), got 2"),
        ("?a = _P(1);", "k.cga:1:6: _P(k) is only allowed inside a macro"),
        (
            "m = { _P(1) * 2\n?a = m(1);",
            "k.cga:2:1: expected '}' after the macro's result expression",
        ),
    ],
)
def test_spec_errors_are_one_file_line_col_line(text, message):
    with pytest.raises(SpecError) as err:
        _expand(text)
    assert str(err.value).startswith(message), str(err.value)
    assert "\n" not in str(err.value)


def test_language_features_expand():
    out = _expand(
        "// comment\ninput x : scalar;\nconstant c = 1/2;\n"
        "f = { t = _P(1) * c; t + _P(2) }\n?y = f(x, 3) ^ e1;\n?z = *~(e1 ^ e2) . e3;\n"
    ).outputs
    assert set(out) == {"y", "z"}
    assert str(out["y"].terms[1]) == "x/2 + 3"


def test_cli_malformed_spec_exits_2_and_writes_nothing(tmp_path, capsys):
    spec = tmp_path / "bad.cga"
    spec.write_text("input s : vector;\n?a = s ^ ;\n")
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert (
        err.endswith("bad.cga:2:10: expected an expression, found ';'")
        and len(err.splitlines()) == 1
    )
    assert not out.exists()


def test_cli_missing_spec_and_bad_options(tmp_path, capsys):
    assert main([str(tmp_path / "nope.cga"), "--out", str(tmp_path)]) == 2
    assert "no such spec file" in capsys.readouterr().err
    assert main(["x.cga", "--out", str(tmp_path), "--lang", "rust"]) == 2
    assert "unknown backend" in capsys.readouterr().err


def test_cli_generates_plain_kernel_files(tmp_path):
    spec = tmp_path / "rot.cga"
    spec.write_text(GOOD)
    assert main([str(spec), "--out", str(tmp_path / "g"), "--lang", "cpp"]) == 0
    header = (tmp_path / "g" / "cpp" / "cgaprt" / "kernels" / "rot.hpp").read_text()
    assert "do not edit" in header and "inputs-hash: sha256:" in header
    assert (
        "inline void rot(T s_x, T s_y, T s_z, T R_w, T R_x, T R_y, T R_z, T& v_e1, T& v_e2, T& "
        "v_e3)" in header
    )
    assert not (tmp_path / "g" / "glsl").exists()


def test_generate_more_bands_for_users(tmp_path):
    assert (
        main(
            [
                str(REPO / "specs" / "sh_eval.cga"),
                "--out",
                str(tmp_path),
                "--bands",
                "12",
                "--lang",
                "cpp",
            ]
        )
        == 0
    )
    kernels = tmp_path / "cpp" / "cgaprt" / "kernels"
    assert "constexpr int max_bands = 12;" in (kernels / "sh_eval.hpp").read_text()
    assert '#include "cgaprt/kernels/sh_eval12.hpp"' in (kernels / "sh_eval.hpp").read_text()
    header = (kernels / "sh_eval12.hpp").read_text()
    assert (
        "sh_eval_12" in header
        and f"regenerate: cgaprt-gen {REPO / 'specs' / 'sh_eval.cga'} --out {tmp_path} --bands 12"
        in header
    )
    assert (kernels / "detail" / "common.hpp").is_file() and (
        tmp_path / "cpp" / "cgaprt" / "cgaprt.hpp"
    ).is_file()


def test_lang_glsl_writes_only_glsl(tmp_path):
    assert (
        main(
            [
                str(REPO / "specs" / "sh_rotate.cga"),
                "--out",
                str(tmp_path),
                "--bands",
                "3",
                "--lang",
                "glsl",
            ]
        )
        == 0
    )
    assert sorted(
        p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*") if p.is_file()
    ) == ["glsl/sh_rotate.glsl"]


def test_glsl_literals_are_the_same_floats():
    """GLSL constants are printed short (backends/glsl.literal): each must read back, through double
    as shader compilers parse, as the float of the full value, and keep GLSL's decimal point."""
    import numpy as np
    from cgaprt.generator.backends.glsl import literal

    rng = np.random.default_rng(5)
    values = np.concatenate(
        [
            rng.normal(size=20000),
            rng.normal(size=2000) * 10.0 ** rng.integers(-30, 30, 2000),
            [0.0, 1.0, -2.0, 1e-30, 0.5, 1e7, 9.999e-5],
        ]
    )
    for v in values:
        text = literal(float(v))
        assert np.float32(float(text)) == np.float32(v), (v, text)
        assert "." in text.split("e")[0], text


def test_generated_sizes_stay_lean():
    """Engines include these headers in every build: the committed set stays small, one band
    count's header a few tens of kilobytes (issue H's budget: 1.2 MB for the SH families; the
    probe sampler, probe relight and texel lookup families added 50 KB, 1..8 bands each; the
    batched evaluation's direct form 16 KB)."""
    files = [
        p for p in (REPO / "generated").rglob("*") if p.is_file() and p.suffix in (".hpp", ".glsl")
    ]
    assert sum(p.stat().st_size for p in files) <= 1_275_000
    assert max(p.stat().st_size for p in files) <= 300_000
    assert (
        REPO / "generated" / "cpp" / "cgaprt" / "kernels" / "sh_rotate3.hpp"
    ).stat().st_size <= 60_000


def test_committed_generated_code_is_fresh():
    r = subprocess.run(
        [sys.executable, "-m", "cgaprt.generator", "--check"],
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr


def test_check_reports_stale_files(tmp_path, monkeypatch, capsys):
    """--check on a copy with one spec (the full set is test_committed_generated_code_is_fresh):
    fresh after --regenerate, then a hand edit and a deleted file are each named."""
    import shutil

    (tmp_path / "specs").mkdir()
    shutil.copy(REPO / "specs" / "sh_eval.cga", tmp_path / "specs")
    monkeypatch.chdir(tmp_path)
    assert main(["--regenerate"]) == 0
    assert main(["--check"]) == 0
    victim = tmp_path / "generated" / "glsl" / "sh_eval.glsl"
    victim.write_text(victim.read_text() + "// hand edit\n")
    (tmp_path / "generated" / "cpp" / "cgaprt" / "kernels" / "sh_eval2.hpp").unlink()
    capsys.readouterr()
    assert main(["--check"]) == 1
    err = capsys.readouterr().err
    assert "generated/glsl/sh_eval.glsl differs" in err
    assert "generated/cpp/cgaprt/kernels/sh_eval2.hpp missing" in err
