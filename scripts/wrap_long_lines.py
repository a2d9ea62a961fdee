#!/usr/bin/env python3
"""Wrap Python lines longer than the limit that the formatter leaves alone.

    python scripts/wrap_long_lines.py [--limit 100] FILE...

- a full-line comment is split at word boundaries into comment lines of the same indent;
- a trailing comment moves above its line first (not a noqa, type: or pragma directive);
- a docstring line is split into lines of the docstring's indent;
- a line inside brackets that is one string literal becomes two adjacent literals.
Anything else that is too long is listed on stderr for a hand edit. Files are rewritten in
place; run `ruff format` afterwards.
"""

from __future__ import annotations

import argparse
import io
import sys
import textwrap
import tokenize
from pathlib import Path

TRIPLE = ('"' * 3, "'" * 3)
DIRECTIVES = ("noqa", "type:", "pragma", "fmt:")


def _tokens(source: str):
    return tokenize.generate_tokens(io.StringIO(source).readline)


def docstring_lines(source: str) -> set[int]:
    """1-based numbers of the lines inside docstrings (statements that are a bare string)."""
    lines, line_tokens = set(), []
    for tok in _tokens(source):
        if tok.type in (tokenize.NEWLINE, tokenize.ENDMARKER):
            if len(line_tokens) == 1 and line_tokens[0].type == tokenize.STRING:
                lines.update(range(line_tokens[0].start[0], line_tokens[0].end[0] + 1))
            line_tokens = []
        elif tok.type not in (tokenize.COMMENT, tokenize.NL, tokenize.INDENT, tokenize.DEDENT):
            line_tokens.append(tok)
    return lines


def string_lines(source: str) -> dict:
    """Lines inside brackets that hold one single-line string literal (and maybe a comma)."""
    depth, per_line = 0, {}
    for tok in _tokens(source):
        if tok.type in (tokenize.NL, tokenize.NEWLINE, tokenize.COMMENT):
            continue
        per_line.setdefault(tok.start[0], []).append((tok, depth))
        if tok.type == tokenize.OP and tok.string in "([{":
            depth += 1
        elif tok.type == tokenize.OP and tok.string in ")]}":
            depth -= 1
    found = {}
    for number, toks in per_line.items():
        if len(toks) >= 3 and toks[0][0].type == tokenize.NAME and toks[1][0].string == "=":
            toks = toks[2:]  # a keyword argument: name=STRING
        first, depth_at = toks[0]
        one = len(toks) == 1 or (len(toks) == 2 and toks[1][0].string in ",)")
        if (
            one
            and first.type == tokenize.STRING
            and depth_at > 0
            and first.start[0] == first.end[0]
        ):
            found[number] = first
    return found


def split_string(text: str, room: int):
    """The literal `text` as two literals, the first at most `room` characters; None if no place."""
    quote_at = min(i for i in (text.find('"'), text.find("'")) if i >= 0)
    prefix, quote = text[:quote_at], text[quote_at]
    if text[quote_at : quote_at + 3] in TRIPLE:
        return None
    body = text[quote_at + 1 : -1]
    is_f = "f" in prefix.lower()
    depth, best = 0, None
    for i, ch in enumerate(body):
        if is_f and ch == "{":
            depth += 1
        elif is_f and ch == "}":
            depth -= 1
        elif ch == " " and depth == 0 and len(prefix) + i + 3 <= room:
            best = i + 1  # the space stays on the first part
    if best is None or not body[best:].strip():  # never an empty or blank piece
        return None

    def literal(part):
        p = prefix if not is_f or "{" in part else prefix.replace("f", "").replace("F", "")
        return f"{p}{quote}{part}{quote}"

    return literal(body[:best]), literal(body[best:])


def _wrap_text(prefix: str, text: str, limit: int) -> list[str]:
    width = max(limit - len(prefix), 20)
    parts = textwrap.wrap(text, width, break_long_words=False, break_on_hyphens=False)
    return [prefix + part for part in parts]


def wrap(source: str, limit: int, name: str) -> str:
    in_doc, strings = docstring_lines(source), string_lines(source)
    longest = {}  # per line, its longest single-line string literal not concatenated to another
    code = [t for t in _tokens(source) if t.type not in (tokenize.NL, tokenize.COMMENT)]
    for i, tok in enumerate(code):
        alone = all(0 <= j < len(code) and code[j].type != tokenize.STRING for j in (i - 1, i + 1))
        if tok.type == tokenize.STRING and tok.start[0] == tok.end[0] and alone:
            if len(tok.string) > len(getattr(longest.get(tok.start[0]), "string", "")):
                longest[tok.start[0]] = tok
    comments = {t.start[0]: t.start[1] for t in _tokens(source) if t.type == tokenize.COMMENT}
    out = []
    for number, line in enumerate(source.splitlines(), 1):
        if len(line) <= limit:
            out.append(line)
            continue
        stripped = line.lstrip()
        indent = line[: len(line) - len(stripped)]
        column = comments.get(number)
        parts = None
        if number in strings:
            parts = split_string(strings[number].string, limit - strings[number].start[1])
        if column is not None and column == len(indent) and set(stripped) <= set("#-= "):
            out.append(line[:limit])  # a ruler: shortened
        elif column is not None and column == len(indent):  # a full-line comment
            out += _wrap_text(indent + "# ", stripped.lstrip("#").strip(), limit)
        elif (
            column is not None
            and column > len(indent)
            and len(line[:column].rstrip()) <= limit
            and not line[column:].lstrip("# ").startswith(DIRECTIVES)  # they bind to their line
        ):
            text = line[column:].lstrip("#").strip()  # a trailing comment goes above its line
            out += _wrap_text(indent + "# ", text, limit) + [line[:column].rstrip()]
        elif number in in_doc:
            out += _wrap_text(indent, stripped, limit)
        elif parts:
            start = strings[number].start[1]
            head, rest = line[:start], line[start + len(strings[number].string) :]
            out += [head + parts[0], " " * start + parts[1] + rest]
        elif number in longest and (
            halves := split_string(longest[number].string, limit // 2 + 10)
        ):
            tok = longest[number]  # any other literal: two halves in parentheses, for the formatter
            a, b = tok.start[1], tok.start[1] + len(tok.string)
            out.append(f"{line[:a]}({halves[0]} {halves[1]}){line[b:]}")
        else:
            print(f"{name}:{number}: {len(line)} characters, left for a hand edit", file=sys.stderr)
            out.append(line)
    return "\n".join(out) + ("\n" if source.endswith("\n") else "")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--limit", type=int, default=100)
    ap.add_argument("files", nargs="+", type=Path)
    args = ap.parse_args(argv)
    for path in args.files:
        text = path.read_text()
        new = wrap(text, args.limit, str(path))
        if new != text:
            path.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
