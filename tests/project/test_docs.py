"""The README is a short front door and docs/ holds the rest: the README stays short, every relative
link and #anchor in the README and docs/*.md resolves (and so does every repository path and
`tests/x.py::test` they cite), the two set-up commands stay as they are, and every cgaprt /
cgaprt-gen command line shown uses a real subcommand and real options. The README's own examples
are run: its cheap commands and Python blocks in a temporary folder (those that read $CGAPRT_DATA
when the data folder exists), its C++ block through the compiler, its GLSL calls against the
generated snippets."""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from pathlib import Path

import pytest
from conftest import REPO, SHARED_DATA
from skip_policy import NO_DATA_REASON

README = REPO / "README.md"
DOCS = sorted((REPO / "docs").glob("*.md"))
PAGES = [README, *DOCS]
MAX_README_LINES = 200
SETUP_COMMANDS = (
    "sh scripts/install-debian.sh && .venv/bin/cgaprt demo -o cgaprt-demo",
    ".venv/bin/python -m pytest -q",
)
# Every command the README shows runs in a test. Here: the cgaprt ones (with data, or skipped
# without it) and `cgaprt-gen SPEC...`, in a copy of specs/. `cgaprt-gen --check` is what CHECK_TEST
# runs on the clone itself (a minute: not twice). docs/ pages are only checked against --help.
RUN_SUBCOMMANDS = {
    "demo",
    "project",
    "bake",
    "render",
    "rotate",
    "convert",
    "export",
    "visualize",
    "reproduce",
}
CHECK_TEST = REPO / "tests" / "generator" / "test_generator_cli.py"
DATA_VARIABLE = "$CGAPRT_DATA"

FENCE = re.compile(r"^```(\S*)\s*$")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
INLINE_CODE = re.compile(r"`+[^`]*`+")


# --------------------------------------------------------------------------- markdown helpers


def _blocks(path: Path) -> list[tuple[str, str]]:
    """The fenced code blocks of a markdown file, as (language, text), in order."""
    blocks, lang, body = [], None, []
    for line in path.read_text(encoding="utf-8").splitlines():
        m = FENCE.match(line.strip())
        if lang is None and m:
            lang, body = m.group(1), []
        elif lang is not None and line.strip() == "```":
            blocks.append((lang, "\n".join(body)))
            lang = None
        elif lang is not None:
            body.append(line)
    return blocks


def _prose_lines(path: Path):
    """(line number, line) outside fenced code blocks."""
    in_code = False
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if line.strip().startswith("```"):
            in_code = not in_code
            continue
        if not in_code:
            yield n, line


def github_anchor(heading: str) -> str:
    """GitHub's anchor of a heading: lowercase, punctuation dropped except hyphens (and
    underscores),
    spaces to hyphens."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link in a heading keeps its text
    return re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")


@lru_cache(maxsize=None)
def _anchors(path: Path) -> frozenset[str]:
    seen: dict[str, int] = {}
    out = set()
    for _, line in _prose_lines(path):
        m = HEADING.match(line)
        if not m:
            continue
        base = github_anchor(m.group(2))
        count = seen.get(base, 0)
        seen[base] = count + 1
        out.add(base if count == 0 else f"{base}-{count}")
    return frozenset(out)


def _links(path: Path):
    for n, line in _prose_lines(path):
        for m in LINK.finditer(INLINE_CODE.sub("", line)):
            yield n, m.group(1)


def test_github_anchor_rules():
    assert (
        github_anchor("One set per call: SIMD within the set")
        == "one-set-per-call-simd-within-the-set"
    )
    assert github_anchor("Using `cgaprt-gen`") == "using-cgaprt-gen"
    assert (
        github_anchor('Why the paper\'s "rotation" is not a rotation')
        == "why-the-papers-rotation-is-not-a-rotation"
    )
    assert github_anchor("C++: header-only kernels") == "c-header-only-kernels"


# --------------------------------------------------------------------------- (a) (b) (c)


def test_readme_is_at_most_200_lines():
    n = len(README.read_text(encoding="utf-8").splitlines())
    assert n <= MAX_README_LINES, (
        f"README.md has {n} lines; move detail into docs/ (at most {MAX_README_LINES})"
    )


def test_every_relative_link_and_anchor_resolves():
    bad = []
    for page in PAGES:
        for n, target in _links(page):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I):  # http:, https:, mailto:
                continue
            where = f"{page.relative_to(REPO)}:{n}: {target}"
            path_part, _, anchor = target.partition("#")
            dest = (page.parent / path_part).resolve() if path_part else page
            if REPO not in dest.parents and dest != REPO:
                bad.append(f"{where}: outside the repository")
            elif not dest.exists():
                bad.append(f"{where}: no such file")
            elif anchor:
                if dest.suffix != ".md":
                    bad.append(f"{where}: an anchor into a file that is not markdown")
                elif anchor not in _anchors(dest):
                    bad.append(f"{where}: no heading with that anchor in {dest.relative_to(REPO)}")
    assert not bad, "\n".join(bad)


def test_readme_links_every_docs_page():
    linked = {
        (README.parent / t.partition("#")[0]).resolve()
        for _, t in _links(README)
        if t.partition("#")[0]
    }
    missing = [p.name for p in DOCS if p.resolve() not in linked]
    assert not missing, f"README.md links no docs page named {missing}"


REPO_FOLDERS = (
    "tests",
    "bench",
    "scripts",
    "specs",
    "generated",
    "templates",
    "docs",
    "generator",
    "python",
    "runtime",
    "cmake",
    "web",
)


def test_repository_paths_and_cited_tests_exist():
    """A `tests/x.py::name` citation names a test that exists; a `folder/...` path in backticks (a
    top-level folder of the repository) exists, or its glob matches."""
    bad = []
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        for path, test in re.findall(r"`(tests/[\w/]+\.py)::(\w+)`", text):
            source = REPO / path
            if not source.exists() or f"def {test}(" not in source.read_text(encoding="utf-8"):
                bad.append(f"{page.relative_to(REPO)} cites {path}::{test}, which does not exist")
        for code in re.findall(r"`([^`\n]+)`", text):
            first = code.split()[0] if code.split() else ""
            if not first.startswith(tuple(f"{folder}/" for folder in REPO_FOLDERS)):
                continue
            path = re.sub(r"<[^>]*>", "*", first.split("::")[0].rstrip(":,;"))
            if not (list(REPO.glob(path)) if "*" in path else (REPO / path).exists()):
                bad.append(f"{page.relative_to(REPO)}: `{code}`: no such path")
    assert not bad, "\n".join(bad)


def test_quick_start_keeps_the_two_set_up_commands_first():
    sh = [text.strip() for lang, text in _blocks(README) if lang == "sh"]
    assert tuple(sh[:2]) == SETUP_COMMANDS


# --------------------------------------------------------------------------- (d) command lines


def _command_lines(text: str) -> list[list[str]]:
    """The commands of a shell block, as token lists (continuations joined, comments dropped,
    split at && ; | ||)."""
    out = []
    for line in text.replace("\\\n", " ").splitlines():
        tokens = shlex.split(line, comments=True)
        command: list[str] = []
        for tok in tokens + [";"]:
            if tok in ("&&", ";", "|", "||"):
                if command:
                    out.append(command)
                command = []
            else:
                command.append(tok)
    return out


def _cgaprt_command(tokens: list[str]) -> tuple[str, list[str]] | None:
    """("cgaprt" | "cgaprt-gen", arguments) when the command runs one of them, else None."""
    while tokens and re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", tokens[0]):  # VAR=value prefixes
        tokens = tokens[1:]
    if not tokens:
        return None
    prog = tokens[0]
    name = prog.removeprefix(".venv/bin/")
    if name in ("cgaprt", "cgaprt-gen") and (prog == name or prog.startswith(".venv/bin/")):
        return name, tokens[1:]
    return None


def _shown_commands(pages) -> list[tuple[Path, str, list[str]]]:
    out = []
    for page in pages:
        for lang, text in _blocks(page):
            if lang in ("sh", "bash", "shell", "console"):
                for tokens in _command_lines(text):
                    found = _cgaprt_command(tokens)
                    if found:
                        out.append((page, *found))
    return out


def _subcommand(name: str, args: list[str]) -> str | None:
    if name == "cgaprt-gen":
        return None
    return args[0] if args and not args[0].startswith("-") else None


@lru_cache(maxsize=None)
def _help(name: str, sub: str | None) -> tuple[int, str]:
    module = "cgaprt.generator" if name == "cgaprt-gen" else "cgaprt.cli"
    cmd = [sys.executable, "-m", module, *([sub] if sub else []), "--help"]
    r = subprocess.run(
        cmd, capture_output=True, text=True, env={**os.environ, "COLUMNS": "200"}, cwd=REPO
    )
    return r.returncode, r.stdout


def _options(args: list[str]) -> list[str]:
    return [a.split("=", 1)[0] for a in args if re.match(r"^--?[A-Za-z]", a)]


def test_readme_and_docs_commands_use_real_subcommands_and_options():
    commands = _shown_commands(PAGES)
    assert any(p == README for p, _, _ in commands), "the README shows no cgaprt command"
    keys = {(name, _subcommand(name, args)) for _, name, args in commands}
    with ThreadPoolExecutor(max_workers=4) as pool:  # fill the cache in parallel: one process each
        list(pool.map(lambda key: _help(*key), keys))
    bad = []
    for page, name, args in commands:
        sub = _subcommand(name, args)
        shown = f"{page.relative_to(REPO)}: {name} {' '.join(args)}"
        rc, text = _help(name, sub)
        usage = f"usage: {name} {sub}" if sub else f"usage: {name}"
        if rc != 0 or not text.startswith(usage):
            bad.append(f"{shown}: no such subcommand ({name} {sub or ''} --help exited {rc})")
            continue
        for opt in _options(args):
            if not re.search(rf"(?<![\w-]){re.escape(opt)}(?![\w-])", text):
                bad.append(f"{shown}: {opt} is not an option of `{name} {sub or ''}`")
        if name == "cgaprt-gen":
            bad += [
                f"{shown}: no spec {a}"
                for a in args
                if a.endswith(".cga") and not (REPO / a).exists()
            ]
    assert not bad, "\n".join(bad)


# --------------------------------------------------------------------------- running the README


def _readme_runs(needs_data: bool) -> list[list[str]]:
    """README commands to run, as argv for this interpreter, in the README's order."""
    out = []
    for _, name, args in _shown_commands([README]):
        if name == "cgaprt-gen":
            if args != ["--check"] and not needs_data:
                out.append([sys.executable, "-m", "cgaprt.generator", *args])
            continue
        if _subcommand(name, args) not in RUN_SUBCOMMANDS or "--scheduler" in args:
            continue
        if any(DATA_VARIABLE in a for a in args) == needs_data:
            out.append(
                [
                    sys.executable,
                    "-m",
                    "cgaprt.cli",
                    *(a.replace(DATA_VARIABLE, str(SHARED_DATA)) for a in args),
                ]
            )
    return out


def _readme_python(needs_data: bool) -> list[str]:
    return [
        text
        for lang, text in _blocks(README)
        if lang == "python" and ("CGAPRT_DATA" in text) == needs_data
    ]


def _run_all(commands: list[list[str]], scripts: list[str], cwd: Path) -> None:
    env = {**os.environ, "CGAPRT_DATA": str(SHARED_DATA)}
    for argv in commands:
        r = subprocess.run(argv, capture_output=True, text=True, cwd=cwd, env=env)
        assert r.returncode == 0, f"{' '.join(argv[2:])} exited {r.returncode}:\n{r.stderr[-2000:]}"
        for flag in ("-o", "--output"):
            if flag in argv:
                out = cwd / argv[argv.index(flag) + 1]
                assert out.exists(), f"{' '.join(argv[2:])} did not write {out.name}"
    for code in scripts:
        r = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, cwd=cwd, env=env
        )
        assert r.returncode == 0, f"README Python block failed:\n{code}\n{r.stderr[-2000:]}"


def test_readme_examples_without_data_run(tmp_path):
    commands, scripts = _readme_runs(needs_data=False), _readme_python(needs_data=False)
    assert any("demo" in argv for argv in commands), (
        "the README's quick start no longer runs the demo"
    )
    assert scripts, "the README has no Python example that runs without data"
    shutil.copytree(REPO / "specs", tmp_path / "specs")  # cgaprt-gen's spec paths are the clone's
    _run_all(commands, scripts, tmp_path)
    assert (tmp_path / "cgaprt-demo" / "scene.glb").exists()
    gen = [argv for argv in commands if argv[2] == "cgaprt.generator"]
    assert gen, "the README no longer shows cgaprt-gen"
    for argv in gen:
        out = tmp_path / argv[argv.index("--out") + 1] / "cpp" / "cgaprt" / "kernels"
        bands = int(argv[argv.index("--bands") + 1])
        assert (out / f"sh_eval{bands}.hpp").exists(), f"{argv[3:]} wrote no sh_eval{bands}.hpp"


def test_readme_generator_check_is_the_freshness_test():
    """The README's `cgaprt-gen --check` runs, from the clone's root, in CHECK_TEST."""
    assert ["--check"] in [a for _, n, a in _shown_commands([README]) if n == "cgaprt-gen"]
    source = CHECK_TEST.read_text()
    assert "def test_committed_generated_code_is_fresh" in source
    assert '"-m", "cgaprt.generator", "--check"' in source and "cwd=REPO" in source


def test_readme_examples_with_data_run(tmp_path):
    commands, scripts = _readme_runs(needs_data=True), _readme_python(needs_data=True)
    if not commands and not scripts:
        pytest.fail("the README shows no example with real data")
    paths = [Path(a) for argv in commands for a in argv if a.startswith(str(SHARED_DATA))]
    paths += [SHARED_DATA / p for code in scripts for p in re.findall(r'\{data\}/([^"\']+)', code)]
    if not SHARED_DATA.is_dir() or not all(p.exists() for p in paths):
        pytest.skip(NO_DATA_REASON)
    _run_all(commands, scripts, tmp_path)


def test_readme_cpp_example_compiles(tmp_path):
    blocks = [text for lang, text in _blocks(README) if lang == "cpp"]
    assert blocks, "the README has no C++ example"
    cxx = (
        os.environ.get("CXX")
        or shutil.which("c++")
        or shutil.which("g++")
        or shutil.which("clang++")
    )
    if not cxx:
        pytest.skip("no C++ compiler on PATH (CXX, c++, g++ or clang++)")
    for i, text in enumerate(blocks):
        src = tmp_path / f"readme_{i}.cpp"
        src.write_text(text + "\n")
        r = subprocess.run(
            [
                cxx,
                "-std=c++14",
                "-fsyntax-only",
                "-Wall",
                "-Wextra",
                "-Wpedantic",
                "-Wshadow",
                "-Werror",
                f"-I{REPO / 'generated' / 'cpp'}",
                str(src),
            ],
            capture_output=True,
            text=True,
        )
        assert r.returncode == 0, f"README C++ block {i} does not compile:\n{r.stderr[-3000:]}"


def test_readme_glsl_calls_exist_in_the_generated_snippets():
    blocks = [text for lang, text in _blocks(README) if lang == "glsl"]
    assert blocks, "the README has no GLSL example"
    snippets = "\n".join(
        p.read_text(encoding="utf-8") for p in (REPO / "generated" / "glsl").glob("*.glsl")
    )
    defined = set(re.findall(r"^\w+\s+(cgaprt_\w+)\s*\(", snippets, re.M))
    called = {name for text in blocks for name in re.findall(r"\b(cgaprt_\w+)\s*\(", text)}
    assert called and called <= defined, f"not in generated/glsl: {sorted(called - defined)}"


def test_readme_lists_every_file_the_demo_writes():
    from demo_outputs import DEMO_FILES

    readme = (REPO / "README.md").read_text()
    quick_start = readme.split("## Conventions")[0]
    for name in DEMO_FILES:
        assert f"`{name}`" in quick_start, name


def test_benchmark_tables_are_what_the_results_give():
    """docs/benchmarks.md's tables are rendered from bench/results/ by bench/tables.py."""
    r = subprocess.run(
        [sys.executable, str(REPO / "bench" / "tables.py"), "--check"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
