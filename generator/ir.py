"""The language-neutral straight-line IR: inputs, temporaries, outputs.

Every right-hand side is a sympy expression over input components and earlier temporaries;
numbers stay exact (Rational, sqrt(3)/sqrt(pi), ...) until a backend prints them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp


@dataclass
class IRInput:
    name: str  # e.g. "s"
    kind: str  # scalar | vector | unit vector | rotor
    components: list[sp.Symbol]


@dataclass
class IRKernel:
    name: str  # language-neutral name, e.g. "sh_band1"; backends add prefixes
    doc: list[str]
    inputs: list[IRInput]
    temps: list[tuple[sp.Symbol, sp.Expr]] = field(default_factory=list)
    outputs: list[tuple[str, sp.Expr]] = field(default_factory=list)

    def flops(self) -> int:
        """Operation count of the straight-line code (adds, muls, divs, calls), for reports."""
        return sum(count_ops(e) for _, e in self.temps + self.outputs)


@dataclass
class Artifact:
    """One file a family wants written: path relative to --out, template name, context.
    `umbrella`: the family's top-level header, included by cgaprt/cgaprt.hpp."""

    path: str
    template: str
    context: dict
    umbrella: bool = False


def count_ops(e) -> int:
    """Arithmetic operations of an IR expression as the backends emit it: + - * / between terms,
    sqrt, max/min, selects; constant sub-expressions count as one literal (the printers fold them),
    a coefficient of -1 as a subtraction, x^n as n - 1 multiplications."""
    if not e.free_symbols or e.is_Symbol:
        return 0
    if e.is_Add:
        const, rest = e.as_independent(*e.free_symbols, as_Add=True)
        terms = sp.Add.make_args(rest)
        return (
            len(terms)
            - 1
            + (const != 0)
            + sum(count_ops(-t if t.as_coeff_Mul()[0] < 0 else t) for t in terms)
        )
    if e.is_Mul:
        const, rest = e.as_independent(*e.free_symbols, as_Add=False)
        factors = sp.Mul.make_args(rest)
        num = [f for f in factors if not (f.is_Pow and f.exp.is_number and f.exp < 0)]
        den = [sp.Pow(f.base, -f.exp) for f in factors if f not in num]
        scaled = const.is_number and abs(const) != 1
        n = max(len(num) + scaled, 1) - 1 + len(den)
        return n + sum(count_ops(f) for f in num + den)
    if e.is_Pow:
        if e.exp == sp.Rational(1, 2):
            return 1 + count_ops(e.base)
        if e.exp == -sp.Rational(1, 2):
            return 2 + count_ops(e.base)
        if e.exp.is_Integer:
            return abs(int(e.exp)) - 1 + int(bool(e.exp < 0)) + count_ops(e.base)
    if isinstance(e, (sp.Max, sp.Min)):
        return len(e.args) - 1 + sum(count_ops(a) for a in e.args)
    if isinstance(e, sp.Piecewise):
        (a, cond), (b, _) = e.args
        return 1 + count_ops(a) + count_ops(b) + count_ops(cond.lhs) + count_ops(cond.rhs)
    return 1 + sum(count_ops(a) for a in e.args)


def _collect_linear(expr, symbols):
    """Factor the inputs that appear linearly out of sums before CSE (docs/generator.md:
    halves the multiplications of R v ~R)."""
    return sp.collect(sp.expand(expr), symbols) if symbols else expr


def cse_kernel(
    name: str,
    doc: list[str],
    inputs: list[IRInput],
    outputs: list[tuple[str, sp.Expr]],
    collect_symbols=(),
) -> IRKernel:
    """Stage 4: common-subexpression elimination into straight-line IR."""
    exprs = [_collect_linear(e, list(collect_symbols)) for _, e in outputs]
    taken = (
        {n for n, _ in outputs}
        | {i.name for i in inputs}
        | {c.name for i in inputs for c in i.components}
    )
    prefix = "t"  # temporaries t0, t1, ...; tt0, ... if the spec already uses such a name
    while any(n.startswith(prefix) and n[len(prefix) :].isdigit() for n in taken):
        prefix += "t"
    temps, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(prefix), order="none")
    return IRKernel(name, doc, inputs, list(temps), [(n, e) for (n, _), e in zip(outputs, reduced)])


def output_components(name: str, mv) -> list[tuple[str, sp.Expr]]:
    """Flatten a multivector output: a scalar keeps its name, other blades get name_<blade>."""
    from . import algebra

    if set(mv.terms) <= {0}:
        return [(name, mv.scalar_part())]
    return [(f"{name}_{algebra.blade_name(b)}", c) for b, c in sorted(mv.terms.items())]
