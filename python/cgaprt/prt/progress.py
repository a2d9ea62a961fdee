"""Progress bars for the CLI and the bake: tqdm on a terminal only. On a pipe or a log file tqdm
would write carriage returns and, for nested bars (the demo's steps around the bake's vertices),
cursor-up codes (ESC [A) that litter the log, so there the bar is off."""

from __future__ import annotations

import sys

from tqdm import tqdm


def writes_to_terminal() -> bool:
    isatty = getattr(sys.stderr, "isatty", None)
    return bool(isatty and isatty())


def progress_bar(enabled: bool = True, **tqdm_options):
    """A tqdm bar on stderr, disabled unless `enabled` and stderr is a terminal."""
    return tqdm(disable=not (enabled and writes_to_terminal()), **tqdm_options)
