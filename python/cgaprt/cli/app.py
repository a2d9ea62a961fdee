"""main: the `cgaprt` command's entry point (pyproject's `cgaprt = "cgaprt.cli:main"`): every
command goes through build_parser, and a failure becomes one line on stderr (exit status 1; usage
errors 2; CGAPRT_DEBUG=1 for the traceback). The kernel generator is its own command, cgaprt-gen."""

from __future__ import annotations

import os
import sys
from typing import Sequence

from .errors import one_line
from .parser import build_parser

_NUMBER_LIST_OPTIONS = ("--rotor", "--axis-angle", "--euler-xyz", "--view")


def _glue_negative_values(argv: list[str]) -> list[str]:
    """`--rotor -0.54,0,0.83,0` -> `--rotor=-0.54,0,0.83,0`: argparse would take a value that
    starts with '-' for an option (the paper's rotors often start with a minus sign)."""
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if (
            a in _NUMBER_LIST_OPTIONS
            and i + 1 < len(argv)
            and argv[i + 1].startswith("-")
            and argv[i + 1][1:2] in "0123456789."
        ):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    argv = argv[:1] + _glue_negative_values(argv[1:])
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    prog = f"cgaprt {args.command}"
    try:
        args.func(args)
    except KeyboardInterrupt:
        sys.stderr.write(f"{prog}: interrupted\n")
        return 130
    except Exception as exc:  # one clear line instead of a traceback (CGAPRT_DEBUG=1 to see it)
        if os.environ.get("CGAPRT_DEBUG"):
            raise
        sys.stderr.write(f"{prog}: error: {one_line(exc)}\n")
        return 1
    return 0
