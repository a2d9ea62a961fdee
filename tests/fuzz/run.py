"""Bounded fuzzing of every target (CI and local runs):

    python tests/fuzz/run.py [--seconds N] [--runs R] [--seed S] [--memory-mb M] [--jobs J] [TARGET
    ...]

Each target runs in its own child process (fuzz_one.py, atheris/libFuzzer) for N seconds (default
30) from the seed corpus, with the address space limited to M MiB (RLIMIT_AS, default 1536; the
interpreter and its libraries take about 460 MiB before the first input) and a peak RSS bound of
M - 512 MiB (libFuzzer -rss_limit_mb), and at most 10 s per input (-timeout). A crash (an exception
other than the target's documented refusals), a hang or memory over the bound fails the run; the
reproducer is kept under the work directory printed. Prints runs per target; exit 1 on any failure.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from targets import SEEDS, TARGETS  # noqa: E402

PER_INPUT_TIMEOUT = 10  # s


def _limit_memory(mb: int):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (mb << 20, mb << 20))

    return apply


def run_target(
    name: str,
    seconds: int,
    memory_mb: int,
    work: Path,
    runs: int | None = None,
    seed: int | None = None,
) -> tuple[bool, str]:
    corpus = work / name / "corpus"  # grows during the run; the committed seeds stay as they are
    artifacts = work / name / "artifacts"
    artifacts.mkdir(parents=True)
    if (SEEDS / name).is_dir():
        shutil.copytree(SEEDS / name, corpus)
    else:
        corpus.mkdir()
    cmd = [
        sys.executable,
        str(HERE / "fuzz_one.py"),
        name,
        str(corpus),
        f"-max_total_time={seconds}",
        f"-timeout={PER_INPUT_TIMEOUT}",
        f"-rss_limit_mb={memory_mb - 512}",
        f"-artifact_prefix={artifacts}/",
        "-print_final_stats=1",
    ]
    if runs is not None:  # with a fixed seed, the same inputs on every run (CI: no flaky findings)
        cmd.append(f"-runs={runs}")
    if seed is not None:
        cmd.append(f"-seed={seed}")
    log = work / name / "log.txt"
    with open(log, "w") as fh:
        # A fixed hash seed: set and dict orders (sympy's included) steer coverage, hence the
        # mutations.
        env = dict(os.environ, PYTHONHASHSEED="0")
        proc = subprocess.run(
            cmd,
            stdout=fh,
            stderr=subprocess.STDOUT,
            preexec_fn=_limit_memory(memory_mb),
            timeout=seconds + 120,
            env=env,
        )
    text = log.read_text(errors="replace")
    runs = re.findall(r"stat::number_of_executed_units:\s*(\d+)", text) or re.findall(
        r"Done (\d+) runs", text
    )
    found = sorted(p.name for p in artifacts.iterdir())
    ok = proc.returncode == 0 and not found
    summary = f"{runs[-1] if runs else '?'} runs"
    if not ok:
        reason = next(
            (
                line
                for line in text.splitlines()
                if "==ERROR" in line or "Failure" in line or "ERROR: libFuzzer" in line
            ),
            f"exit {proc.returncode}",
        )
        summary += (
            f"; FAILED: {reason.strip()[:300]}; reproducer(s) "
            f"{', '.join(found) or '(none)'} in {artifacts}; log {log}"
        )
    return ok, summary


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("targets", nargs="*", help=f"default: all ({', '.join(TARGETS)})")
    p.add_argument("--seconds", type=int, default=30, help="fuzzing time per target (default 30)")
    p.add_argument(
        "--memory-mb", type=int, default=1536, help="address-space bound per target (default 1536)"
    )
    p.add_argument(
        "--runs",
        type=int,
        default=None,
        help="stop each target after this many inputs (--seconds still bounds it)",
    )
    p.add_argument(
        "--seed", type=int, default=None, help="libFuzzer's random seed (default: from the clock)"
    )
    p.add_argument(
        "--jobs", type=int, default=1, help="targets fuzzed at the same time (default 1)"
    )
    p.add_argument(
        "--work",
        type=Path,
        help="keep corpora, logs and reproducers here (default: a temporary folder)",
    )
    args = p.parse_args(argv)
    unknown = [t for t in args.targets if t not in TARGETS]
    if unknown or args.seconds < 1 or args.memory_mb < 1024 or args.jobs < 1:
        p.error(
            f"unknown target(s) {unknown}"
            if unknown
            else "--seconds >= 1, --memory-mb >= 1024, --jobs >= 1"
        )
    work = args.work or Path(tempfile.mkdtemp(prefix="cgaprt-fuzz-run-"))
    failed = []

    def one(name):
        t0 = time.monotonic()
        ok, summary = run_target(name, args.seconds, args.memory_mb, work, args.runs, args.seed)
        print(f"fuzz {name}: {summary} ({time.monotonic() - t0:.0f} s)", flush=True)
        return name, ok

    # Targets are independent single-threaded processes: --jobs of them run at once.
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for name, ok in pool.map(one, args.targets or list(TARGETS)):
            if not ok:
                failed.append(name)
    print(
        f"fuzz: {len(failed)} of {len(args.targets or TARGETS)} target(s) failed"
        + (f": {', '.join(failed)}" if failed else "")
    )
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
