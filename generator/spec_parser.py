"""Stage 1: parse a kernel spec (a subset of CluCalc/GaalopScript) into an AST.

Grammar (precedence from low to high; all binary operators are left-associative):
    spec      := statement*
    statement := 'input' NAME ':' ['unit'] KIND ';'        KIND: scalar | vector | rotor
               | 'constant' NAME '=' expr ';'               a compile-time number
               | ['?'] NAME '=' expr ';'                    '?' marks an output
               | '?' NAME ';'
               | NAME '=' '{' statement* expr '}' [';']     a macro; _P(k) is its k-th argument
    expr      := sum;   sum := product (('+' | '-') product)*
    product   := outer (('*' | '/') outer)*                 geometric product, division by a versor
    outer     := inner ('^' inner)*
    inner     := unary ('.' unary)*                         inner product (Hestenes, as clifford's
    |)
    unary     := ('-' | '~' | '*') unary | call             '~' reverse, prefix '*' dual
    call      := NAME '(' [expr (',' expr)*] ')' | NAME | NUMBER | '(' expr ')'
Comments run from '//' to the end of the line. Errors are SpecError('file:line:col: ...').

Limits (so that a hostile spec is refused quickly instead of hanging or overflowing the stack):
number literals are 0 or within the normal float range (the kernels run in float and GLSL);
expressions (and macro calls) nest at most MAX_NESTING levels (parentheses, prefix operators,
call arguments);
input and output names must be legal C++ and GLSL identifiers (generator/identifiers.py).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import Decimal, DecimalException

from .identifiers import problem


class SpecError(Exception):
    """A syntax or semantic error in a spec; str() is 'file:line:col: what was expected'."""


@dataclass(frozen=True)
class Pos:
    file: str
    line: int
    col: int

    def error(self, message: str) -> SpecError:
        return SpecError(f"{self.file}:{self.line}:{self.col}: {message}")


# --- AST -------------------------------------------------------------------------------------
@dataclass
class Num:
    value: str
    pos: Pos


@dataclass
class Name:
    name: str
    pos: Pos


@dataclass
class Unary:
    op: str
    operand: object
    pos: Pos


@dataclass
class Binary:
    op: str
    left: object
    right: object
    pos: Pos


@dataclass
class Call:
    name: str
    args: list
    pos: Pos


@dataclass
class Input:
    name: str
    kind: str  # scalar | vector | unit vector | rotor
    pos: Pos


@dataclass
class Constant:
    name: str
    expr: object
    pos: Pos


@dataclass
class Assign:
    name: str
    expr: object
    output: bool
    pos: Pos


@dataclass
class MarkOutput:
    name: str
    pos: Pos


@dataclass
class Macro:
    name: str
    body: list
    result: object
    pos: Pos


@dataclass
class Spec:
    file: str
    statements: list = field(default_factory=list)


KINDS = ("scalar", "vector", "rotor")
KEYWORDS = ("input", "constant", "unit")
MAX_NESTING = 100
MAX_LITERAL = 100  # characters
FLOAT_MAX, FLOAT_MIN = Decimal("3.4028234663852886e38"), Decimal("1.1754943508222875e-38")

_TOKEN = re.compile(
    r"(?P<ws>[ \t\r]+)|(?P<nl>\n)|(?P<comment>//[^\n]*)"
    r"|(?P<num>\d+\.\d*(?:[eE][+-]?\d+)?|\d*\.\d+(?:[eE][+-]?\d+)?|\d+(?:[eE][+-]?\d+)?)"
    r"|(?P<name>[A-Za-z_][A-Za-z_0-9]*)|(?P<op>[-+*/^.~?=(),;{}:])"
)


@dataclass
class Token:
    kind: str  # num | name | op | eof
    text: str
    pos: Pos


def tokenize(text: str, file: str) -> list[Token]:
    tokens, line, line_start, i = [], 1, 0, 0
    while i < len(text):
        m = _TOKEN.match(text, i)
        pos = Pos(file, line, i - line_start + 1)
        if not m:
            raise pos.error(f"unexpected character {text[i]!r}")
        kind = m.lastgroup
        if kind == "nl":
            line, line_start = line + 1, m.end()
        elif kind in ("num", "name", "op"):
            tokens.append(Token(kind, m.group(), pos))
        i = m.end()
    tokens.append(Token("eof", "end of file", Pos(file, line, i - line_start + 1)))
    return tokens


class _Parser:
    def __init__(self, tokens: list[Token], file: str):
        self.tokens, self.i, self.file = tokens, 0, file
        self.depth = 0  # current expression nesting

    @property
    def tok(self) -> Token:
        return self.tokens[self.i]

    def peek(self, k: int = 1) -> Token:
        return self.tokens[min(self.i + k, len(self.tokens) - 1)]

    def at(self, text: str) -> bool:
        return self.tok.kind in ("op", "name") and self.tok.text == text

    def expect(self, text: str, what: str | None = None) -> Token:
        if not self.at(text):
            raise self.tok.pos.error(f"expected {what or repr(text)}, found {self._found()}")
        tok = self.tok
        self.i += 1
        return tok

    def expect_name(self, what: str) -> Token:
        if self.tok.kind != "name" or self.tok.text in KEYWORDS:
            raise self.tok.pos.error(f"expected {what}, found {self._found()}")
        tok = self.tok
        self.i += 1
        return tok

    def _found(self) -> str:
        return "end of file" if self.tok.kind == "eof" else repr(self.tok.text)

    # statements ------------------------------------------------------------------------------
    def spec(self) -> Spec:
        spec = Spec(self.file)
        while self.tok.kind != "eof":
            spec.statements.append(self.statement(allow_macro=True))
        return spec

    def statement(self, allow_macro: bool):
        pos = self.tok.pos
        if self.at("input"):
            self.i += 1
            name = self.expect_name("an input name")
            _check_identifier(name, "input")
            name = name.text
            self.expect(":")
            unit = False
            if self.at("unit"):
                unit, self.i = True, self.i + 1
            kind_tok = self.tok
            if kind_tok.kind != "name" or kind_tok.text not in KINDS:
                raise kind_tok.pos.error(
                    "expected an input kind (scalar, vector, unit vector, rotor), found "
                    f"{self._found()}"
                )
            self.i += 1
            if unit and kind_tok.text != "vector":
                raise kind_tok.pos.error(
                    "expected 'vector' after 'unit' (only vectors can be declared unit)"
                )
            self.expect(";", "';' after the input declaration")
            if kind_tok.text != "scalar" and name.endswith("_"):
                raise pos.error(
                    f"input name '{name}' ends with '_', so its components ({name}_x, ...) would "
                    "contain '__' (reserved in C++ and GLSL)"
                )
            return Input(name, ("unit " if unit else "") + kind_tok.text, pos)
        if self.at("constant"):
            self.i += 1
            name = self.expect_name("a constant name").text
            self.expect("=")
            expr = self.expr()
            self.expect(";", "';' after the constant")
            return Constant(name, expr, pos)
        output = False
        if self.at("?"):
            output, self.i = True, self.i + 1
        name_tok = self.expect_name("a statement (input, constant, or NAME = expression)")
        name = name_tok.text
        if output:
            _check_identifier(name_tok, "output")
        if output and self.at(";"):
            self.i += 1
            return MarkOutput(name, pos)
        self.expect("=", "'=' after the name")
        if self.at("{"):
            if output or not allow_macro:
                raise self.tok.pos.error(
                    "expected an expression (macros are only allowed at top level and cannot be "
                    "outputs)"
                )
            return self.macro(name, pos)
        expr = self.expr()
        self.expect(";", "';' at the end of the statement")
        return Assign(name, expr, output, pos)

    def macro(self, name: str, pos: Pos) -> Macro:
        self.expect("{")
        body = []
        # Statements up to the last expression: a statement starts with NAME '=' (or '?').
        while not self.at("}"):
            if self.tok.kind == "eof":
                raise self.tok.pos.error("expected '}' to close the macro")
            if self.at("?") or self.at("input") or self.at("constant"):
                raise self.tok.pos.error(
                    "expected NAME = expression; or the macro's result expression, found "
                    f"{self._found()}"
                    " (inputs, constants and outputs are declared at top level)"
                )
            if self.tok.kind == "name" and self.peek().kind == "op" and self.peek().text == "=":
                body.append(self.statement(allow_macro=False))
                continue
            result = self.expr()
            self.expect("}", "'}' after the macro's result expression")
            if self.at(";"):
                self.i += 1
            return Macro(name, body, result, pos)
        raise self.tok.pos.error("expected the macro's result expression before '}'")

    # expressions -----------------------------------------------------------------------------
    def _binary(self, ops, sub):
        left = sub()
        while self.tok.kind == "op" and self.tok.text in ops:
            op = self.tok
            self.i += 1
            left = Binary(op.text, left, sub(), op.pos)
        return left

    def expr(self):
        self._enter()
        e = self._binary(("+", "-"), self.product)
        self.depth -= 1
        return e

    def _enter(self):
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise self.tok.pos.error(
                f"expressions nest more than {MAX_NESTING} levels deep here "
                "(parentheses, prefix operators and call arguments count)"
            )

    def product(self):
        return self._binary(("*", "/"), self.outer)

    def outer(self):
        return self._binary(("^",), self.inner)

    def inner(self):
        return self._binary((".",), self.unary)

    def unary(self):
        if self.tok.kind == "op" and self.tok.text in ("-", "~", "*"):
            op = self.tok
            self.i += 1
            self._enter()
            node = Unary(op.text, self.unary(), op.pos)
            self.depth -= 1
            return node
        return self.call()

    def call(self):
        tok = self.tok
        if tok.kind == "num":
            self.i += 1
            if len(tok.text) > MAX_LITERAL:
                raise tok.pos.error(
                    f"number literal of {len(tok.text)} characters (at most {MAX_LITERAL})"
                )
            try:  # exact, whatever the exponent; an exponent beyond Decimal's own limits raises
                value = Decimal(tok.text)
                in_range = value.is_zero() or (
                    -39 <= value.adjusted() <= 39 and FLOAT_MIN <= abs(value) <= FLOAT_MAX
                )
            except DecimalException:
                in_range = False
            if not in_range:
                shown = tok.text if len(tok.text) <= 30 else tok.text[:27] + "..."
                raise tok.pos.error(
                    f"number {shown} is out of range: literals are 0 or between 1.2e-38 and 3.4e38 "
                    "in magnitude (the normal float range; the kernels run in float and GLSL)"
                )
            return Num(tok.text, tok.pos)
        if tok.kind == "name" and tok.text not in KEYWORDS:
            self.i += 1
            if self.at("("):
                self.i += 1
                args = []
                if not self.at(")"):
                    args.append(self.expr())
                    while self.at(","):
                        self.i += 1
                        args.append(self.expr())
                self.expect(")", "')' or ',' in the argument list")
                return Call(tok.text, args, tok.pos)
            return Name(tok.text, tok.pos)
        if self.at("("):
            self.i += 1
            e = self.expr()
            self.expect(")", "')'")
            return e
        raise tok.pos.error(f"expected an expression, found {self._found()}")


def _check_identifier(tok: Token, what: str) -> None:
    """Input and output names become C++ and GLSL identifiers."""
    why = problem(tok.text)
    if why:
        shown = tok.text if len(tok.text) <= 40 else tok.text[:37] + "..."
        raise tok.pos.error(
            f"{what} name '{shown}' {why}; inputs and outputs must be legal C++ and GLSL names"
        )


def parse_spec(text: str, file: str) -> Spec:
    """Stage 1 of the pipeline: spec text -> AST (raises SpecError)."""
    return _Parser(tokenize(text, file), file).spec()
