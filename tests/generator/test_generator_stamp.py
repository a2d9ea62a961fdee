"""The inputs hash in every generated file's stamp covers what changes the output, not comments:
editing a comment or docstring in the generator, or a {# #} comment in a template, restamps nothing
(generator/pipeline.py: python_fingerprint, template_fingerprint)."""

import shutil

import pytest
from cgaprt.generator import pipeline

TEMPLATE = "cpp_sh_eval.hpp.j2"


@pytest.fixture
def copies(tmp_path, monkeypatch):
    """The generator's sources and templates copied to tmp_path, and the hash reading those."""
    gen, templates = tmp_path / "generator", tmp_path / "templates"
    shutil.copytree(pipeline.GENERATOR_DIR, gen, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(pipeline.TEMPLATE_DIR, templates)
    monkeypatch.setattr(pipeline, "GENERATOR_DIR", gen)
    monkeypatch.setattr(pipeline, "TEMPLATE_DIR", templates)
    return gen, templates


def _hash():
    env = pipeline._environment()
    return pipeline._inputs_hash(env, "spec text", [TEMPLATE], pipeline.Options())


def _edit(path, old, new):
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, 1))


def test_comments_docstrings_and_layout_do_not_restamp(copies):
    gen, templates = copies
    before = _hash()
    for path in sorted(gen.rglob("*.py")):
        text = path.read_text()
        path.write_text(
            "# a new comment\n\n"
            + text.replace("\n\n\ndef ", "\n\n\n# why\ndef ")
            + "\n# trailing\n"
        )
    _edit(gen / "pipeline.py", '"""The compiler facade', '"""The compiler\'s facade (reworded)')
    _edit(
        gen / "exact.py",
        "\n",
        "\n\n",
    )
    _edit(templates / TEMPLATE, "\n", "\n{# a template comment #}\n")
    assert _hash() == before


@pytest.mark.parametrize("where", ["code", "indentation", "template"])
def test_what_changes_the_output_restamps(copies, where):
    gen, templates = copies
    before = _hash()
    if where == "code":
        _edit(gen / "exact.py", "\nDIGITS = 50", "\nDIGITS = 51")
    elif where == "indentation":  # a statement moved out of its block
        path = gen / "pipeline.py"
        _edit(path, "            line = []\n", "        line = []\n")
    else:
        _edit(templates / TEMPLATE, "\n", "\n// printed into the output\n")
    assert _hash() != before
