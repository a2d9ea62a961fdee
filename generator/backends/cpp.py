"""C++ backend: IR -> template context for header-only kernels in namespace cgaprt::kernels,
templated on the scalar type T (float or double); no dependencies beyond <cmath>/<algorithm>."""

from __future__ import annotations

import sympy as sp

from ..exact import shortest_float32, to_double, to_float32
from ..ir import IRKernel
from .printer import Printer


def literal(value) -> str:
    """The correctly rounded double of the exact value, as the shortest decimal that reads back as
    it
    (Python's repr); T(...) converts it for T = float."""
    return f"T({to_double(value)!r})"


def float_literal(value) -> str:
    """A constant of code that is float only (the lane forms): the correctly rounded float of the
    exact
    value, as the shortest decimal with an f suffix (read straight into a float, with no rounding to
    double first), and 0 for zero (the lane vectors are mostly zeros; the size budget of
    tests/generator/test_generator_cli.py)."""
    f = to_float32(value)
    if f == 0:
        return "0"
    text = shortest_float32(f)
    return f"T({text}{'f' if '.' in text or 'e' in text else '.f'})"


def splat(x: str) -> str:
    """x in every lane of a V. Written x - 0, which is x exactly (x + 0 is not, for x = -0), so the
    compiler emits one broadcast (from memory where x is loaded) and no addition (faster:
    docs/generator.md, "One set per call")."""
    return f"({x} - V{{}})"


def lane_vector(values) -> str:
    """A lane vector V{...} of C++ expressions, one a lane (the lane forms' V = W-lane vector
    type)."""
    return "V{" + ", ".join(values) + "}"


# Items (rotors, directions) per structure-of-arrays block of the batched kernels: 8 (one 256-bit
# float
# vector) beat 16 by 10-20% for rotation here (bench/bench_rotate.cpp), the staging transposes being
# the cost.
BATCH_LANES = 8


class CppPrinter(Printer):
    """Selects as detail::pick(c, a, b) (cpp_common.hpp.j2), not c ? a : b: both arms are then
    computed before the choice, a plain select. Under -ftrapping-math (the compilers' default, as an
    engine builds) gcc does not speculate an arm's arithmetic out of a ?:, so the batched rotor
    part's loop kept its control flow and stayed scalar (3-4x slower header-only;
    docs/generator-experiments.md, "The caller's flags")."""

    def expr(self, e, parent_prec: int = 0) -> str:
        if isinstance(e, sp.Piecewise) and len(e.args) == 2 and e.args[1][1] == True:  # noqa: E712
            (a, cond), (b, _) = e.args
            return f"detail::pick({self.cond(cond)}, {self.expr(a)}, {self.expr(b)})"
        return super().expr(e, parent_prec)


PRINTER = CppPrinter(
    literal, {"sqrt": "std::sqrt", "abs": "std::abs", "max": "std::max", "min": "std::min"}
)


def kernel_context(k: IRKernel) -> dict:
    params = []
    for inp in k.inputs:
        params += [f"T {c.name}" for c in inp.components]
    params += [f"T& {name}" for name, _ in k.outputs]
    return {
        "name": k.name,
        "doc": k.doc,
        "params": params,
        "temps": [(t.name, PRINTER(e)) for t, e in k.temps],
        "outputs": [(name, PRINTER(e)) for name, e in k.outputs],
        "flops": k.flops(),
    }
