"""Atomic file output: every file cgaprt writes goes to a temporary file in the destination's
directory first and is renamed over the destination only when complete, so a failed command
never leaves a partial or half-written output behind."""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from pathlib import Path
from typing import Callable, Iterator


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path next to `path` (same suffix, so writers that key on the extension,
    like numpy's savez or Pillow, behave); rename it onto `path` if the block succeeds, delete it
    otherwise."""
    dest = Path(path)
    parent = dest.parent if str(dest.parent) else Path(".")
    if not parent.is_dir():
        raise FileNotFoundError(
            f"output directory {str(parent)!r} does not exist (for {str(dest)!r})"
        )
    fd, tmp = tempfile.mkstemp(prefix=f".{dest.name}.", suffix=".tmp" + dest.suffix, dir=parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        with open(tmp_path, "rb") as fh:  # on disk before the rename, so a crash leaves old or new
            os.fsync(fh.fileno())
        os.chmod(tmp_path, 0o666 & ~_umask())  # mkstemp makes 0600; outputs get the usual mode
        os.replace(tmp_path, dest)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp_path.unlink()
        raise


def write_text(path: str | os.PathLike, text: str) -> None:
    """Write `text` (UTF-8) to `path` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_with(path: str | os.PathLike, writer: Callable[[Path], None]) -> None:
    """Call writer(tmp_path) and move the result onto `path` atomically."""
    with atomic_path(path) as tmp:
        writer(tmp)


@contextlib.contextmanager
def staged_directory(out_dir: str | os.PathLike) -> Iterator[Path]:
    """For commands that write several files into `out_dir`: yield a fresh staging directory
    next to it; on success move every staged file into `out_dir` (created if needed, existing
    files of the same name replaced), on failure remove the staging directory so that nothing
    is written."""
    dest = Path(out_dir)
    parent = dest.parent if str(dest.parent) else Path(".")
    if not parent.is_dir():
        raise FileNotFoundError(
            f"parent directory {str(parent)!r} of output {str(dest)!r} does not exist"
        )
    if dest.exists() and not dest.is_dir():
        raise FileExistsError(f"output {str(dest)!r} exists and is not a directory")
    stage = Path(tempfile.mkdtemp(prefix=f".{dest.name}.staging.", dir=parent))
    try:
        yield stage
        dest.mkdir(exist_ok=True)
        for item in sorted(stage.rglob("*")):
            if item.is_file():
                target = dest / item.relative_to(stage)
                target.parent.mkdir(parents=True, exist_ok=True)
                os.replace(item, target)
    finally:
        shutil.rmtree(stage, ignore_errors=True)
