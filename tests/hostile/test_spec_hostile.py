"""cgaprt-gen on hostile and careless specs: every malformed spec is refused with one
`file:line:col: ...` line and exit 2 (no traceback, no hang, nothing written); every accepted spec
compiles as C++17 (g++ -fsyntax-only) and as GLSL (glslangValidator, when installed)."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from cgaprt.generator import identifiers
from cgaprt.generator.cli import main

REPO = Path(__file__).resolve().parents[2]
HANG_TIMEOUT = 120  # s; a refusal takes a few seconds (the front end's work budget is about 10 s)

MALFORMED = {  # name: (spec text, expected "line:col: message" start)
    "huge_exponent": ("?y = 1e999999999;", "1:6: number 1e999999999 is out of range"),
    "tiny_exponent": ("?y = 1e-999999999;", "1:6: number 1e-999999999 is out of range"),
    # an exponent beyond Decimal's own limits raised decimal.InvalidOperation (found by the fuzzer)
    "exponent_beyond_decimal": (
        "?y = 4e444444444444444444444444;",
        "1:6: number 4e44444444444444444444444",
    ),
    "float_overflow_literal": ("?y = 1e39;", "1:6: number 1e39 is out of range"),
    "long_literal": (
        "?y = 1." + "0" * 5000 + ";",
        "1:6: number literal of 5002 characters (at most 100)",
    ),
    "folded_constant_overflow": (
        "?y = 1e38 * 1e38;",
        "1:1: cannot emit output 'y': the constant 1.00E+76 is outside the float range",
    ),
    "parentheses_1000": (
        "?y = " + "(" * 1000 + "1" + ")" * 1000 + ";",
        "1:106: expressions nest more than 100 levels",
    ),
    "unary_minus_5000": (
        "input s : scalar;\n?y = " + "-" * 5000 + "s;",
        "2:106: expressions nest more than 100 levels",
    ),
    "recursive_macro": ("f = { f(_P(1)) }\n?y = f(1);", "1:7: macro 'f' calls itself (f -> f)"),
    "mutual_macros": (
        "f = { g(_P(1)) }\ng = { f(_P(1)) }\n?y = f(1);",
        "2:7: macro 'f' calls itself (f -> g -> f)",
    ),
    "macro_chain_1000": (
        "m0 = { 1 }\n"
        + "".join(f"m{i} = {{ m{i - 1}() }}\n" for i in range(1, 1000))
        + "?y = m999();",
        "901:10: macro calls nest more than 100 deep here (m999 -> ... -> m899)",
    ),
    "exponential_macros": (
        "m0 = { _P(1) + e1 }\n"
        + "".join(f"m{i} = {{ m{i - 1}(_P(1)) + m{i - 1}(_P(1)) }}\n" for i in range(1, 40))
        + "?y = m39(1);",
        "1:8: the spec needs more than 1,500,000 units of work to expand",
    ),
    "repeated_squaring": (
        "input s : vector;\na = s*s + s;\nb = a*a;\nc = b*b;\nd = c*c;\ne = d*d;\nf = e*e;\n?y = "
        "f*f;",
        "6:6: the spec needs more than 1,500,000 units of work",
    ),
    "nested_division": (
        "input s : vector;\n?y = 1 / (1 / (1 / (s + e1) + e2) + e3);",
        "2:8: the spec needs more than 1,500,000 units of work",
    ),
    "output_in_macro": (
        "m = { ?x; 1 };\n?y = m();",
        "1:7: expected NAME = expression; or the macro's result expression, found '?'",
    ),
    "input_in_macro": (
        "m = { input x : scalar; 1 }\n?y = m();",
        "1:7: expected NAME = expression;",
    ),
    "input_int": ("input int : scalar;\n?y = int;", "1:7: input name 'int' is a C++ keyword"),
    "input_T": (
        "input T : scalar;\n?y = T;",
        "1:7: input name 'T' is a name the generated code uses",
    ),
    "input_vec3": (
        "input vec3 : scalar;\n?y = vec3;",
        "1:7: input name 'vec3' is a GLSL reserved word",
    ),
    "input_gl": ("input gl_x : scalar;\n?y = gl_x;", "1:7: input name 'gl_x' starts with 'gl_'"),
    "input_double_underscore": (
        "input a__b : scalar;\n?y = a__b;",
        "1:7: input name 'a__b' contains '__'",
    ),
    "input_underscore_capital": (
        "input _Ab : scalar;\n?y = _Ab;",
        "1:7: input name '_Ab' starts with '_' and a capital",
    ),
    "input_components_underscore": (
        "input a_ : vector;\n?y = a_;",
        "1:1: input name 'a_' ends with '_'",
    ),
    "output_return": (
        "input s : scalar;\n?return = s;",
        "2:2: output name 'return' is a C++ keyword",
    ),
    "output_NAN_macro": (
        "input s : scalar;\n?NAN = s;",
        "2:2: output name 'NAN' is a name the generated code uses",
    ),
    "output_sqrt": (
        "input s : scalar;\n?sqrt = s;",
        "2:2: output name 'sqrt' is a name the generated code uses",
    ),
    "output_too_long": ("input s : scalar;\n?" + "a" * 300 + " = s;", "2:2: output name 'aaaa"),
    "output_is_input": (
        "input a : scalar;\n?a;",
        "2:1: output 'a' becomes the identifier 'a', which input 'a' also uses",
    ),
    "output_is_component": (
        "input a : vector;\n?a_x = 1;",
        "2:1: output 'a_x' becomes the identifier 'a_x', which input 'a' also uses",
    ),
    "input_is_component": (
        "input a : vector;\ninput a_x : scalar;\n?y = a_x;",
        "1:1: input 'a_x' and input 'a' both use the identifier 'a_x'",
    ),
    "assign_basis": ("e1 = 2;\n?y = e1;", "1:1: cannot assign to 'e1': it is a built-in name"),
    "input_pi": ("input pi : scalar;\n?y = pi;", "1:1: 'pi' is already defined"),
}


def _run(tmp_path, name, text, extra=()):
    spec = tmp_path / f"{name}.cga"
    spec.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-m", "cgaprt.generator", spec.name, "--out", "out", *extra],
        capture_output=True,
        text=True,
        timeout=HANG_TIMEOUT,
        cwd=tmp_path,
    )
    return proc, spec, out


def _assert_refused(proc, out, where: str):
    assert proc.returncode == 2, (proc.returncode, proc.stderr[-2000:])
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert lines[0].startswith(where), lines[0]
    assert not out.exists()


@pytest.mark.parametrize("name", sorted(MALFORMED))
def test_malformed_spec_is_refused_with_file_line_col(tmp_path, name):
    text, expected = MALFORMED[name]
    proc, spec, out = _run(tmp_path, name, text)
    _assert_refused(proc, out, f"{spec.name}:{expected}")


def test_non_utf8_spec_names_the_file_and_the_byte(tmp_path):
    spec = tmp_path / "latin1.cga"
    spec.write_bytes(b"input s : scalar;\n?y = s; // caf\xe9\n")
    proc = subprocess.run(
        [sys.executable, "-m", "cgaprt.generator", spec.name, "--out", "out"],
        capture_output=True,
        text=True,
        timeout=HANG_TIMEOUT,
        cwd=tmp_path,
    )
    _assert_refused(
        proc, tmp_path / "out", "latin1.cga:2:15: expected UTF-8 text, found the byte 0xe9"
    )


@pytest.mark.parametrize("stem", ["my-kernel", "1digit", "int", "vec3", "gl_kernel"])
def test_spec_file_name_must_be_a_legal_kernel_name(tmp_path, stem):
    proc, spec, out = _run(tmp_path, stem, "input s : scalar;\n?y = s;\n")
    _assert_refused(
        proc, out, f"{stem}.cga:1:1: the file name gives the kernel's name, and '{stem}'"
    )


def test_sh_rotate_with_a_renamed_output_names_what_the_family_expects(tmp_path):
    text = (REPO / "specs" / "sh_rotate.cga").read_text().replace("?col_z", "?col_w")
    proc, spec, out = _run(tmp_path, "sh_rotate", text, ("--bands", "2"))
    _assert_refused(
        proc,
        out,
        "sh_rotate.cga:1:1: the sh_rotate family expects the outputs ?col_x, ?col_y, ?col_z, "
        "each a Euclidean vector; found ?col_x, ?col_y, ?col_w",
    )


def test_sh_rotate_paper_with_a_renamed_output_names_what_the_family_expects(tmp_path):
    text = (REPO / "specs" / "sh_rotate_paper.cga").read_text().replace("?dir", "?direction")
    proc, spec, out = _run(tmp_path, "sh_rotate_paper", text, ("--bands", "2"))
    _assert_refused(
        proc, out, "sh_rotate_paper.cga:1:1: the sh_rotate_paper family expects the outputs ?dir"
    )


def test_keyword_lists_cover_both_languages():
    for word in (
        "int",
        "return",
        "template",
        "class",
        "and",
        "vec3",
        "uniform",
        "precision",
        "sampler2D",
        "input",
    ):
        assert identifiers.problem(word), word
    for word in ("y", "s_x", "col_z", "t0", "Rotor", "a_b"):
        assert identifiers.problem(word) is None, word


# Legal but unusual specs: accepted, and what they generate compiles.
ACCEPTED = {
    "temp_names": (
        "input t0 : scalar;\ninput s : vector;\n?y = (s . s) * (s "
        ". s) * t0;\n?z = (s . s) * (s . s) + t0;"
    ),
    "nested_99": "input s : vector;\n?y = " + "(" * 98 + "s" + ")" * 98 + ";",
    "minus_99": "input s : scalar;\n?y = " + "-" * 98 + "s;",
    "nested_sqrt": "input s : scalar;\n?y = " + "sqrt(" * 40 + "abs(s)" + ")" * 40 + ";",
    "sum_20000": "input s : scalar;\n?y = " + " + ".join(["s"] * 20000) + ";",
    "keyword_like": (
        "input int_ : scalar;\ninput vec : vector;\n?return_x = int_ * vec;\n?vec3_ = int_;"
    ),
    "big_constants": "input s : scalar;\n?y = 3.4e38 * s + 1.2e-38;",
    "crlf": "input s : scalar;\r\n?y = s;\r\n",
    "abs_200": "input s : vector;\n?y = "
    + " + ".join(f"abs(s . e1 + {i})" for i in range(200))
    + ";",
    "squared_4_times": (
        "input s : unit vector;\na = s*s + s;\nb = a*a;\nc = b*b;\nd = c*c;\n?y = d;"
    ),
}


def _glsl_ok(path: Path, tmp_path: Path) -> list:
    failures = []
    for version in ("#version 450\n", "#version 300 es\nprecision highp float;\n"):
        shader = tmp_path / "check.frag"
        shader.write_text(version + path.read_text() + "\nvoid main() {}\n")
        proc = subprocess.run(["glslangValidator", str(shader)], capture_output=True, text=True)
        if proc.returncode:
            failures.append(f"{path.name} ({version.split()[1]}): {proc.stdout[-1000:]}")
    return failures


def test_accepted_unusual_specs_compile_as_cpp_and_glsl(tmp_path):
    specs = []
    for name, text in ACCEPTED.items():
        specs.append(tmp_path / f"{name}.cga")
        specs[-1].write_text(text, encoding="utf-8", newline="")
    out = tmp_path / "out"
    assert main([*map(str, specs), "--out", str(out)]) == 0
    headers = sorted((out / "cpp" / "cgaprt").rglob("*.hpp"))
    tu = tmp_path / "all.cpp"
    tu.write_text(
        "".join(f'#include "{h.relative_to(out / "cpp").as_posix()}"\n' for h in headers)
        + (
            "template void cgaprt::kernels::temp_names<float>(float, "
            "float, float, float, float&, float&);\n"
        )
    )
    proc = subprocess.run(
        [
            "g++",
            "-std=c++17",
            "-fsyntax-only",
            "-Wall",
            "-Wextra",
            "-Wshadow",
            f"-I{out / 'cpp'}",
            str(tu),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0 and not proc.stderr, proc.stderr[-3000:]
    if shutil.which("glslangValidator") is None:
        pytest.skip("glslangValidator not installed: the C++ was checked, the GLSL was not")
    failures = [f for g in sorted((out / "glsl").glob("*.glsl")) for f in _glsl_ok(g, tmp_path)]
    assert not failures, failures


def test_two_specs_with_one_kernel_name_are_refused(tmp_path):
    (tmp_path / "a").mkdir()
    for spec in (tmp_path / "k.cga", tmp_path / "a" / "k.cga"):
        spec.write_text("input s : scalar;\n?y = s;\n")
    proc = subprocess.run(
        [sys.executable, "-m", "cgaprt.generator", "k.cga", "a/k.cga", "--out", "out"],
        capture_output=True,
        text=True,
        timeout=HANG_TIMEOUT,
        cwd=tmp_path,
    )
    _assert_refused(
        proc,
        tmp_path / "out",
        "a/k.cga:1:1: writes cpp/cgaprt/glsl/k_glsl.hpp, which k.cga also writes",
    )


def test_out_that_cannot_be_created_is_one_line(tmp_path):
    (tmp_path / "k.cga").write_text("input s : scalar;\n?y = s;\n")
    (tmp_path / "file").write_text("")
    proc = subprocess.run(
        [sys.executable, "-m", "cgaprt.generator", "k.cga", "--out", "file/out"],
        capture_output=True,
        text=True,
        timeout=HANG_TIMEOUT,
        cwd=tmp_path,
    )
    assert (
        proc.returncode == 2
        and proc.stderr.strip() == "cgaprt-gen: error: file/out/cpp/cgaprt: Not a directory"
    )


def test_deep_nesting_in_a_macro_call_is_a_clean_error_from_the_front_end(tmp_path):
    """Found by the fuzzer: 120 parentheses inside a macro call, through load_and_expand (the front
    end alone, as the fuzz target calls it) under Python's default recursion limit, had escaped as
    a RecursionError; it is the parser's nesting message."""
    from cgaprt.generator.pipeline import load_and_expand
    from cgaprt.generator.spec_parser import SpecError

    spec = tmp_path / "deep.cga"
    spec.write_text(
        "input x : scalar;\nconstant c = 1/2;\nf = { t = _P(1) * c; t + _P(2) }\n"
        "?y = fSSSS" + "(" * 120 + "SSSSS(x, 3) ^ e1;\n?z = *~(e1 ^ e2) . e3;\n"
    )
    with pytest.raises(SpecError, match=r"^deep\.cga:4:\d+: expressions nest more than 100 levels"):
        load_and_expand(spec, "deep.cga")
