"""Stage 2: expand a parsed spec symbolically — every output becomes a multivector whose blade
coefficients are sympy expressions in the inputs' components.

The interpreter is written over an `alg` object (constructors and scalar functions), so the same
spec also runs on the numeric reference (cgaprt/reference.py), which the tests use to check
this stage.

Expansion is bounded so that a hostile spec is refused in seconds: macros may not recurse, and
the work (see MAX_WORK; a product's is counted before it is computed) is bounded, so
expansion stops within about 10 s.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from . import cga
from .multivector import Multivector
from .spec_parser import (
    MAX_NESTING,
    Assign,
    Binary,
    Call,
    Constant,
    Input,
    Macro,
    MarkOutput,
    Name,
    Num,
    Pos,
    Spec,
    Unary,
)

# Component names of each input kind, in the order the generated code takes them.
INPUT_COMPONENTS = {
    "scalar": ("",),
    "vector": ("x", "y", "z"),
    "unit vector": ("x", "y", "z"),
    "rotor": ("w", "x", "y", "z"),  # R = w - x e23 - y e31 - z e12 (README: the paper, checked)
}
BASIS_WORDS = ("e1", "e2", "e3", "ep", "em", "e0", "einf")
# A unit of work is a few microseconds of sympy (docs/generator-experiments.md, "Smaller choices"):
# an operation costs 6,
# an expression node of a result 1, a product 10 per pair of terms it multiplies or 1 per 25
# pairs of nodes of its factors, whichever is more (a division also the square of the divisor's
# nodes), each node of a builtin's argument 10 (sqrt factors it). specs/sh_eval.cga, the largest
# committed spec, needs about 920,000 units.
MAX_WORK = 1_500_000
OPERATION_WORK = 6
PRODUCT_PAIR_WORK = 10
NODE_PAIRS = 25
BUILTIN_NODE_WORK = 10


class SymbolicAlgebra:
    """The `alg` of cga.py for sympy multivectors."""

    half = sp.Rational(1, 2)
    e0 = Multivector.basis("e0")
    einf = Multivector.basis("einf")
    pi = sp.pi

    basis = staticmethod(Multivector.basis)
    scalar_mv = staticmethod(Multivector.scalar)

    @staticmethod
    def number(text: str):
        return sp.Rational(text)  # exact: "0.5" -> 1/2

    @staticmethod
    def input(name: str, kind: str):
        comps = INPUT_COMPONENTS[kind]
        syms = [sp.Symbol(f"{name}_{c}" if c else name, real=True) for c in comps]
        if kind == "scalar":
            mv = Multivector.scalar(syms[0])
        elif kind == "rotor":
            mv = cga.rotor_from_components(SymbolicAlgebra, *syms)
        else:
            mv = Multivector.vector(syms)
        return mv, syms

    @staticmethod
    def euclidean_part(X):
        return Multivector({b: c for b, c in X.terms.items() if b in (1, 2, 4)})

    @staticmethod
    def sum(mvs):
        """mvs[0] + mvs[1] + ... with one expansion per blade (a chain of + is not quadratic)."""
        coeffs: dict = {}
        for mv in mvs:
            for b, c in mv.terms.items():
                coeffs.setdefault(b, []).append(c)
        return Multivector({b: sp.expand(sp.Add(*cs)) for b, cs in coeffs.items()})

    @staticmethod
    def terms(mv) -> int:
        """Terms of a multivector's coefficients (kept expanded): a product multiplies them
        pairwise."""
        return sum(len(sp.Add.make_args(c)) for c in mv.terms.values())

    @staticmethod
    def size(mv, cap: int = MAX_WORK) -> int:
        """Expression nodes of a multivector's coefficients (counted up to `cap`)."""
        n = 0
        for c in mv.terms.values():
            for _ in sp.preorder_traversal(c):
                n += 1
                if n >= cap:
                    return n
        return n

    @staticmethod
    def reciprocal(s):
        return 1 / s

    @staticmethod
    def sqrt_clamped(s):
        # sqrt(max(s, 0)) (equation 16's clamp). sympy turns sqrt(u^2) into |u| for real u, and
        # the clamp is dropped where the argument is provably non-negative.
        s = sp.factor(s)
        if s.is_nonnegative:
            return sp.sqrt(s)
        return sp.sqrt(sp.Max(s, 0))

    @staticmethod
    def sqrt(s):
        return SymbolicAlgebra.sqrt_clamped(s)

    @staticmethod
    def abs(s):
        return sp.Abs(s)

    cos = staticmethod(sp.cos)
    sin = staticmethod(sp.sin)


@dataclass
class InputDecl:
    name: str
    kind: str
    symbols: list


@dataclass
class Expanded:
    """Result of stage 2: inputs in declaration order and outputs in marking order."""

    file: str
    inputs: list[InputDecl] = field(default_factory=list)
    outputs: dict = field(default_factory=dict)  # name -> multivector
    positions: dict = field(default_factory=dict)  # output name -> Pos of the statement marking it

    def unit_vectors(self) -> list[list]:
        return [d.symbols for d in self.inputs if d.kind == "unit vector"]


class _Interpreter:
    def __init__(self, alg, input_values=None):
        self.alg = alg
        self.input_values = input_values  # numeric runs: name -> multivector supplied by the caller
        self.env: dict = {}
        self.kinds: dict = {}  # name -> declared input kind, for kind checks in errors
        self.macros: dict = {}
        self.args_stack: list = []
        self.expanding: list = []  # names of the macros being expanded (to refuse recursion)
        self.work = 0
        self.size = getattr(alg, "size", None)  # symbolic runs only

    def run(self, spec: Spec) -> Expanded:
        result = Expanded(spec.file)
        for st in spec.statements:
            if isinstance(st, Input):
                self._check_new(st.name, st.pos)
                if self.input_values is not None:
                    if st.name not in self.input_values:
                        raise st.pos.error(f"no value supplied for input '{st.name}'")
                    mv, syms = self.input_values[st.name], []
                else:
                    mv, syms = self.alg.input(st.name, st.kind)
                self.env[st.name] = mv
                self.kinds[st.name] = st.kind
                result.inputs.append(InputDecl(st.name, st.kind, syms))
            elif isinstance(st, Constant):
                self._check_new(st.name, st.pos)
                value = self.eval(st.expr)
                if not value.is_scalar() or (
                    hasattr(value.scalar_part(), "free_symbols")
                    and value.scalar_part().free_symbols
                ):
                    raise st.pos.error(
                        f"expected a number for constant '{st.name}' (it may not depend on inputs)"
                    )
                self.env[st.name] = value
            elif isinstance(st, Macro):
                self._check_new(st.name, st.pos)
                self.macros[st.name] = st
            elif isinstance(st, Assign):
                self._check_assignable(st)
                self.env[st.name] = self.eval(st.expr)
                if st.output:
                    result.outputs[st.name], result.positions[st.name] = self.env[st.name], st.pos
            elif isinstance(st, MarkOutput):
                if st.name not in self.env:
                    raise st.pos.error(f"undefined name '{st.name}' marked as output")
                result.outputs[st.name], result.positions[st.name] = self.env[st.name], st.pos
        if not result.outputs:
            raise Pos(spec.file, 1, 1).error("expected at least one output ('?name = ...')")
        return result

    def _check_new(self, name: str, pos: Pos):
        if (
            name in self.env
            or name in self.macros
            or name in BASIS_WORDS
            or name in BUILTINS
            or name == "pi"
        ):
            raise pos.error(f"'{name}' is already defined")

    def _check_assignable(self, st: Assign):
        if st.name in self.kinds or st.name in self.macros:
            raise st.pos.error(f"cannot assign to '{st.name}': it is an input or a macro")
        if st.name in BASIS_WORDS or st.name in BUILTINS or st.name in ("pi", "_P"):
            raise st.pos.error(f"cannot assign to '{st.name}': it is a built-in name")

    def _spend(self, pos: Pos, units: int):
        self.work += units
        if self.work > MAX_WORK:
            raise pos.error(
                f"the spec needs more than {MAX_WORK:,} units of work to expand (about 10 s: "
                "operations, "
                "polynomial terms, term pairs of products; macros expand at every call): simplify "
                "it"
            )

    # expressions -----------------------------------------------------------------------------
    def eval(self, node):
        if isinstance(node, Binary):  # a left-associative chain, walked without recursion
            chain = []
            while isinstance(node, Binary):
                chain.append(node)
                node = node.left
            terms = [
                self.eval(node)
            ]  # a run of + and - is summed at once (one sympy Add per blade)
            for b in reversed(chain):
                right = self.eval(b.right)
                if b.op in "+-":
                    self._spend(b.pos, OPERATION_WORK + (self.size(right) if self.size else 0))
                    terms.append(right if b.op == "+" else -right)
                else:
                    terms = [self._binary(b, self._sum(terms), right)]
            return self._sum(terms)
        value = self._eval(node)
        self._spend(node.pos, OPERATION_WORK + (self.size(value) if self.size else 0))
        return value

    def _sum(self, terms):
        if len(terms) == 1:
            return terms[0]
        if hasattr(self.alg, "sum"):
            return self.alg.sum(terms)
        total = terms[0]
        for t in terms[1:]:
            total = total + t
        return total

    def _product_work(self, a, b) -> int:
        # expand multiplies the terms pairwise, and its time grows with the nodes of both factors
        return max(
            PRODUCT_PAIR_WORK * self.alg.terms(a) * self.alg.terms(b),
            self.size(a) * self.size(b) // NODE_PAIRS,
        )

    def _binary(self, node: Binary, a, b):
        """A product (geometric, outer, inner or division); its cost is counted before it is
        computed."""
        if (
            self.size
        ):  # division forms b ~b and divides by it: rational functions, where expand can explode
            self._spend(
                node.pos, self._product_work(a, b) + (self.size(b) ** 2 if node.op == "/" else 0)
            )
        self._spend(node.pos, OPERATION_WORK)
        if node.op == "*":
            return a * b
        if node.op == "^":
            return a ^ b
        if node.op == ".":
            return a | b
        try:  # "/"
            return a * b.inverse()
        except (ValueError, ZeroDivisionError) as exc:
            raise node.pos.error(
                f"cannot divide: the right operand has no versor inverse ({exc})"
            ) from None

    def _eval(self, node):
        alg = self.alg
        if isinstance(node, Num):
            return alg.scalar_mv(alg.number(node.value))
        if isinstance(node, Name):
            if node.name in self.env:
                return self.env[node.name]
            if node.name in BASIS_WORDS:
                return alg.basis(node.name)
            if node.name == "pi":
                return alg.scalar_mv(alg.pi)
            raise node.pos.error(f"undefined name '{node.name}'")
        if isinstance(node, Unary):
            v = self.eval(node.operand)
            return {"-": lambda: -v, "~": lambda: ~v, "*": lambda: v.dual()}[node.op]()
        if isinstance(node, Call):
            return self.call(node)
        raise TypeError(f"unknown AST node {node!r}")

    def call(self, node: Call):
        if node.name == "_P":
            if not self.args_stack:
                raise node.pos.error("_P(k) is only allowed inside a macro")
            if (
                len(node.args) != 1
                or not isinstance(node.args[0], Num)
                or not node.args[0].value.isdigit()
            ):
                raise node.pos.error("expected _P(k) with an integer k >= 1")
            k, args = int(node.args[0].value), self.args_stack[-1]
            if not 1 <= k <= len(args):
                raise node.pos.error(
                    f"_P({k}) but the macro was called with {len(args)} argument(s)"
                )
            return args[k - 1]
        if node.name in self.macros:
            if node.name in self.expanding:
                cycle = " -> ".join(self.expanding[self.expanding.index(node.name) :] + [node.name])
                raise node.pos.error(
                    f"macro '{node.name}' calls itself ({cycle}): macros are expanded inline "
                    "and cannot recurse"
                )
            if len(self.expanding) >= MAX_NESTING:
                raise node.pos.error(
                    f"macro calls nest more than {MAX_NESTING} deep here ({self.expanding[0]} -> "
                    "... -> "
                    f"{node.name})"
                )
            macro = self.macros[node.name]
            args = [self.eval(a) for a in node.args]
            saved = dict(self.env)
            self.args_stack.append(args)
            self.expanding.append(node.name)
            try:
                for st in macro.body:
                    self._check_assignable(st)
                    self.env[st.name] = self.eval(st.expr)
                return self.eval(macro.result)
            finally:
                self.expanding.pop()
                self.args_stack.pop()
                self.env = saved
        if node.name not in BUILTINS:
            raise node.pos.error(f"undefined function '{node.name}'")
        arity, fn = BUILTINS[node.name]
        if len(node.args) != arity:
            raise node.pos.error(
                f"expected {arity} argument(s) for {node.name}(), got {len(node.args)}"
            )
        args = [self.eval(a) for a in node.args]
        for a, arg_node in zip(args, node.args):
            self._check_arg(node, a, arg_node)
            if self.size:
                self._spend(node.pos, BUILTIN_NODE_WORK * self.size(a))
        return fn(self.alg, *args)

    def _check_arg(self, node: Call, value, arg_node):
        need = BUILTIN_ARG_KIND[node.name]
        if need == "scalar" and not value.is_scalar():
            raise arg_node_pos(arg_node).error(
                f"expected a scalar argument for {node.name}(), {_describe(arg_node, self.kinds)}"
            )
        if need == "euclidean vector" and any(b not in (1, 2, 4) for b in value.terms):
            raise arg_node_pos(arg_node).error(
                f"expected a Euclidean vector argument for {node.name}(), "
                f"{_describe(arg_node, self.kinds)}"
            )


def arg_node_pos(node) -> Pos:
    return node.pos


def _describe(node, kinds) -> str:
    if isinstance(node, Name) and node.name in kinds:
        return f"got {kinds[node.name]} input '{node.name}'"
    return "got a multivector of another kind"


def _scalar_fn(f):
    return lambda alg, v: alg.scalar_mv(f(alg, v.scalar_part()))


BUILTINS = {
    "up": (1, lambda alg, x: cga.up(alg, x)),
    "down": (1, lambda alg, X: cga.down(alg, X)),
    "sqrt": (1, _scalar_fn(lambda alg, s: alg.sqrt_clamped(s))),
    "abs": (1, _scalar_fn(lambda alg, s: alg.abs(s))),
}
BUILTIN_ARG_KIND = {"up": "euclidean vector", "down": "any", "sqrt": "scalar", "abs": "scalar"}


def expand_spec(spec: Spec, alg=SymbolicAlgebra, input_values=None) -> Expanded:
    """Stage 2: AST -> outputs as (symbolic, or with `input_values` numeric) multivectors."""
    return _Interpreter(alg, input_values).run(spec)
