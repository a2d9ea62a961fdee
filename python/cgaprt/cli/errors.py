"""The command line's error formatting, shared by every command: one line, `cgaprt <sub>: error:
...`."""

from __future__ import annotations

import argparse
import sys


class UsageErrorParser(argparse.ArgumentParser):
    """argparse with one-line usage errors: `cgaprt <sub>: error: ...`, exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        sys.stderr.write(f"{self.prog}: error: {message} (see '{self.prog} --help')\n")
        raise SystemExit(2)


def one_line(exc: BaseException) -> str:
    """The message of `exc` as one line (an OSError names its file; KeyError and MemoryError
    explained)."""
    if isinstance(exc, OSError) and exc.filename and exc.strerror:
        msg = f"{exc.strerror}: {exc.filename!r}"
    else:
        msg = str(exc) or type(exc).__name__
        if isinstance(exc, KeyError):
            msg = f"missing entry {msg}"
        elif isinstance(exc, MemoryError):
            msg = "out of memory (is the input absurdly large?)"
    return " ".join(msg.split())
