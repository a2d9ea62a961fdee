"""Runs one fuzz target under atheris (libFuzzer): `python tests/fuzz/fuzz_one.py TARGET [libFuzzer
args]`.
cgaprt's Python (loaders, spec compiler) is coverage-instrumented; the C++ readers are driven
through the extension without coverage feedback. tests/fuzz/run.py is the bounded runner."""

import importlib
import sys
from pathlib import Path

import atheris

sys.path.insert(0, str(Path(__file__).resolve().parent))

# What only one target needs is imported (and instrumented) for that target alone: the command
# line package behind bake_many costs every other target about 5 s of start-up.
ONLY_FOR = {"jobs": "cgaprt.cli.bake_many", "viewer": "cgaprt.render.viewer"}

with atheris.instrument_imports(include=["cgaprt"]):
    if len(sys.argv) > 1 and sys.argv[1] in ONLY_FOR:
        importlib.import_module(ONLY_FOR[sys.argv[1]])
    import cgaprt.generator.pipeline  # noqa: F401
    import cgaprt.io.coefficients  # noqa: F401
    import cgaprt.io.envmap  # noqa: F401  (imported here so that they are instrumented)
    import cgaprt.io.gltf  # noqa: F401
    import cgaprt.io.mesh  # noqa: F401
    import cgaprt.io.transfer  # noqa: F401

from targets import TARGETS  # noqa: E402


def main() -> None:
    if len(sys.argv) < 2 or sys.argv[1] not in TARGETS:
        sys.exit(f"usage: fuzz_one.py TARGET [libFuzzer args]; targets: {', '.join(TARGETS)}")
    target = TARGETS[sys.argv[1]]
    atheris.Setup([sys.argv[0]] + sys.argv[2:], target)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
