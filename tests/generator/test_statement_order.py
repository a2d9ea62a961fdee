"""The generator's statement order (backends/schedule.py): level by level, dependencies kept."""

import pytest
from cgaprt.generator.backends.schedule import by_level


def test_independent_chains_interleave_by_level():
    lines = [
        "const V a1 = x * k;",
        "const V a2 = a1 * a1;",
        "const V a3 = a2 + a1;",
        "const V b1 = y * k;",
        "const V b2 = b1 * b1;",
    ]
    assert by_level(lines) == [
        "const V a1 = x * k;",
        "const V b1 = y * k;",
        "const V a2 = a1 * a1;",
        "const V b2 = b1 * b1;",
        "const V a3 = a2 + a1;",
    ]


def test_a_load_stays_with_its_declaration_and_comes_first():
    lines = [
        "const V a = T(2) - V{};",
        "const V b = a * a;",
        "V w1;",
        "lanes_load(w1, src + 8);",
        "const V c = w1 * b;",
    ]
    out = by_level(lines)
    assert out[:3] == ["const V a = T(2) - V{};", "V w1;", "lanes_load(w1, src + 8);"]
    assert out.index("const V c = w1 * b;") > out.index("const V b = a * a;")


def test_several_names_in_one_statement_and_stability():
    lines = [
        "const T s0 = src[0];",
        "const V p = u * c, n = u * s;",
        "const V q = n - p;",
        "const V r = T(1) - V{};",
    ]
    assert by_level(lines) == [
        "const T s0 = src[0];",
        "const V p = u * c, n = u * s;",
        "const V r = T(1) - V{};",
        "const V q = n - p;",
    ]


def test_a_redefined_name_is_refused():
    with pytest.raises(ValueError, match="redefined"):
        by_level(["V v = a * b;", "const V v = v * v;"])
