"""Quick smoke test of the fuzz targets (tests/fuzz/run.py does the fuzzing): every seed passes
its target, so the corpus and the targets stay in step with the loaders."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from targets import REGRESSIONS, TARGET_OF_SUFFIX, TARGETS, seed_files  # noqa: E402


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_every_seed_passes_its_target(target):
    seeds = seed_files(target)
    assert seeds, f"no seeds for {target} (run tests/fuzz/make_seeds.py)"
    for seed in seeds:
        TARGETS[target](seed.read_bytes())


@pytest.mark.parametrize("found", sorted(p.name for p in REGRESSIONS.iterdir()))
def test_what_the_fuzzer_found_is_refused_cleanly(found):
    # Each made the C++ image readers misbehave once: gigabytes allocated for a 406-byte OpenEXR
    # header, messages that Python could not decode or that spanned lines. Now: one clean line.
    TARGETS[TARGET_OF_SUFFIX[Path(found).suffix]]((REGRESSIONS / found).read_bytes())
