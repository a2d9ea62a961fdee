"""cgaprt-gen: a Gaalop-style compiler from CGA kernel specs to straight-line C++ and GLSL.

Stages (one function each, see pipeline.py): parse -> expand -> simplify -> CSE -> IR -> backend ->
templates.
"""

from importlib import resources

if __name__ != "cgaprt.generator":  # e.g. `python -m generator` at the clone's root
    raise ImportError(
        "the kernel generator imports as cgaprt.generator only: run `cgaprt-gen` (installed) or "
        "`python scripts/cgaprt-gen` (from a clone)"
    )

# The generator's one name is cgaprt.generator: installed in site-packages/cgaprt, or staged from a
# clone by scripts/cgaprt-gen. Either way VERSION, templates/ and specs/ are resources of cgaprt.
PACKAGE = resources.files("cgaprt")
__version__ = PACKAGE.joinpath("VERSION").read_text().strip()
