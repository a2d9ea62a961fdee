"""Expression printing shared by the backends: sympy IR expressions -> C-family source text.

Literals are printed by the backend's `literal`, which receives the exact (or 50-digit) sympy number
and prints its correctly rounded double or float (exact.py; C++: T(0.5) so nothing silently computes
in double — docs/generator.md, pitfall 1; GLSL: always with a decimal point — pitfall 7).
Integer powers become multiplications; constant sub-products are folded to one literal.
"""

from __future__ import annotations

import math

import sympy as sp

# kernels run in float (GLSL, T = float): larger constants cannot be emitted
FLOAT_MAX = 3.4028234663852886e38


def constant(e) -> float:
    """An approximate value of the exact constant e, for its sign and range (ValueError outside the
    float range); what is printed is rounded from e itself (the backends' `literal`)."""
    try:
        value = float(sp.N(e, 30))
    except (TypeError, ValueError):
        raise ValueError(f"the constant {e} is not a finite real number") from None
    if not math.isfinite(value) or abs(value) > FLOAT_MAX:
        raise ValueError(
            f"the constant {sp.N(e, 3)} is outside the float range (magnitude at most 3.4e38)"
        )
    return value


class Printer:
    def __init__(self, literal, functions: dict[str, str]):
        self.literal = literal  # float -> str
        self.functions = functions  # sqrt/abs/max/min -> target name

    def __call__(self, e) -> str:
        return self.expr(e)

    def number(self, e) -> str:
        if constant(e) < 0:
            return "-" + self.literal(-e)
        return self.literal(e)

    def expr(self, e, parent_prec: int = 0) -> str:
        if not e.free_symbols:
            text = self.number(e)
            return f"({text})" if text.startswith("-") and parent_prec > 0 else text
        if e.is_Symbol:
            return e.name
        if e.is_Add:
            const, rest = e.as_independent(*e.free_symbols, as_Add=True)
            terms = sorted(sp.Add.make_args(rest), key=sp.default_sort_key)
            parts = []
            for i, t in enumerate(terms):
                coeff, body = t.as_coeff_Mul()
                if coeff < 0:  # a leading -(a * b) keeps its parentheses: -a * b would be (-a) * b
                    parts.append(("-", self.expr(-t, 3 if i == 0 else 2)))
                else:
                    parts.append(("+", self.expr(t, 2)))
            if const != 0:
                negative = constant(const) < 0
                parts.append(
                    ("-" if negative else "+", self.literal(-const if negative else const))
                )
            text = parts[0][1] if parts[0][0] == "+" else "-" + parts[0][1]
            for sign, p in parts[1:]:
                text += f" {sign} {p}"
            return f"({text})" if parent_prec > 1 else text
        if e.is_Mul:
            const, rest = e.as_independent(*e.free_symbols, as_Add=False)
            num, den = [], []
            for f in sp.Mul.make_args(rest):
                if f.is_Pow and f.exp.is_number and f.exp < 0:
                    den.append(sp.Pow(f.base, -f.exp))
                else:
                    num.append(f)
            neg = const.is_number and const < 0
            const = -const if neg else const
            factors = ([] if const == 1 else [self.number(const)]) + [self.expr(f, 3) for f in num]
            text = " * ".join(factors) if factors else self.literal(1.0)
            if den:
                d = " * ".join(self.expr(f, 3) for f in den)
                text = f"{text} / ({d})" if len(den) > 1 else f"{text} / {d}"
            text = ("-" + text) if neg else text
            # a product needs no parentheses as a term of a sum (parent_prec 2): only inside another
            # product, where they fix the order of evaluation
            return f"({text})" if parent_prec > 2 or (neg and parent_prec > 0) else text
        if e.is_Pow:
            base, exp = e.base, e.exp
            if exp == sp.Rational(1, 2):
                return f"{self.functions['sqrt']}({self.expr(base)})"
            if exp == -sp.Rational(1, 2):
                return f"{self.literal(1.0)} / {self.functions['sqrt']}({self.expr(base)})"
            if exp.is_Integer and exp > 0:
                text = " * ".join([self.expr(base, 3)] * int(exp))
                return f"({text})" if parent_prec > 2 else text
            if exp.is_Integer and exp < 0:
                return f"({self.literal(1.0)} / {self.expr(sp.Pow(base, -exp), 3)})"
            if (
                exp.is_Rational and exp.q & (exp.q - 1) == 0
            ):  # x^(p/2^k): nested sqrt (sqrt(sqrt(x)))
                return self.expr(
                    sp.Pow(
                        sp.Pow(base, exp * 2, evaluate=False), sp.Rational(1, 2), evaluate=False
                    ),
                    parent_prec,
                )
            raise ValueError(f"cannot print power {e}")
        if isinstance(e, sp.Abs):
            return f"{self.functions['abs']}({self.expr(e.args[0])})"
        if isinstance(e, (sp.Max, sp.Min)):
            fn = self.functions["max" if isinstance(e, sp.Max) else "min"]
            args = list(e.args)
            text = self.expr(args[0])
            for a in args[1:]:
                text = f"{fn}({text}, {self.expr(a)})"
            return text
        if isinstance(e, sp.Piecewise) and len(e.args) == 2 and e.args[1][1] == True:  # noqa: E712
            (a, cond), (b, _) = e.args
            return f"({self.cond(cond)} ? {self.expr(a)} : {self.expr(b)})"
        raise ValueError(f"backend cannot print {type(e).__name__}: {e}")

    def cond(self, c) -> str:
        ops = {
            sp.StrictGreaterThan: ">",
            sp.GreaterThan: ">=",
            sp.StrictLessThan: "<",
            sp.LessThan: "<=",
        }
        for cls, op in ops.items():
            if isinstance(c, cls):
                return f"{self.expr(c.lhs)} {op} {self.expr(c.rhs)}"
        raise ValueError(f"backend cannot print condition {c}")
