"""No file of the repository cites a document outside it (the maintainers' briefing files, or a
path beside the clone): a user of cgaprt has only the repository. docs/ holds the project's own
text (docs/paper.md, docs/conventions.md, docs/generator.md)."""

from conftest import REPO

# Spelled in pieces so that this file does not match itself.
OUTSIDE = ("../" + "shared", "shared" + "/paper", "NOTES" + ".md", "CONVENTIONS" + ".md")
FOLDERS = (
    "docs",
    "python",
    "generator",
    "templates",
    "specs",
    "tests",
    "bench",
    "runtime",
    "cmake",
    "scripts",
    "web",
    ".ci",
)
SUFFIXES = {
    ".md",
    ".py",
    ".cpp",
    ".hpp",
    ".h",
    ".j2",
    ".cga",
    ".txt",
    ".sh",
    ".json",
    ".js",
    ".html",
    ".toml",
    ".cmake",
    ".in",
    "",
}


def _files():
    yield from (
        REPO / name
        for name in ("README.md", "pyproject.toml", "CMakeLists.txt", "apt-packages.txt")
    )
    for folder in FOLDERS:
        for p in (REPO / folder).rglob("*"):
            if (
                p.is_file()
                and p.suffix in SUFFIXES
                and "node_modules" not in p.parts
                and "__pycache__" not in p.parts
            ):
                yield p


def test_no_file_cites_a_document_outside_the_repository():
    hits = []
    for p in _files():
        try:
            text = p.read_text(encoding="utf-8")
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if any(word in line for word in OUTSIDE):
                hits.append(f"{p.relative_to(REPO)}:{n}: {line.strip()[:100]}")
    assert not hits, "\n".join(hits)


def test_docs_exist_and_name_the_tests_they_cite():
    import re

    for name in ("paper.md", "conventions.md", "generator.md"):
        text = (REPO / "docs" / name).read_text(encoding="utf-8")
        for path, test in re.findall(r"`(tests/[\w/]+\.py)::(\w+)`", text):
            source = (REPO / path).read_text(encoding="utf-8")
            assert f"def {test}(" in source, (
                f"docs/{name} cites {path}::{test}, which does not exist"
            )
