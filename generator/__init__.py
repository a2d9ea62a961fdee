"""cgaprt-gen: a Gaalop-style compiler from CGA kernel specs to straight-line C++ and GLSL.

Stages (one function each, see pipeline.py): parse -> expand -> simplify -> CSE -> IR -> backend ->
templates.
"""

from pathlib import Path

# VERSION sits beside generator/: at the repository root, and in site-packages/cgaprt when
# installed.
__version__ = (Path(__file__).resolve().parent.parent / "VERSION").read_text().strip()
