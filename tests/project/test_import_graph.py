"""The import graph of the Python package (python/cgaprt/**/*.py, read with ast, nothing imported):
no cycle, no module importing the package root, no import of a cgaprt module hidden in a function,
and the layer order of cgaprt/__init__.py: a module imports only from its own layer and the ones
below.

A module is named as Python names it (cgaprt.cli.args; a package by its __init__.py); relative
imports are resolved. ``from X import n`` is an import of the module X.n when that is a module of
the package, else of X. Modules that are not files of python/cgaprt (the compiled cgaprt._cpu, the
kernel generator installed as cgaprt.generator) are outside the graph.
"""

from __future__ import annotations

import ast
from pathlib import Path

from conftest import REPO

PACKAGE = REPO / "python" / "cgaprt"
ROOT = "cgaprt"
# Third-party packages a function may import when it needs them: optional extras (matplotlib: plots,
# dask / distributed: cluster), or dependencies only some commands need whose import is slow or
# needs more than Python (trimesh, moderngl and its GL context, pillow).
LAZY_THIRD_PARTY = {"matplotlib", "dask", "distributed", "trimesh", "moderngl", "PIL"}
# Compiled modules python/CMakeLists.txt installs at the top of the package (cgaprt/_core.py loads
# the _core_<level> ones by name): leaves, outside the graph.
EXTENSIONS = {"cgaprt._cpu"}


# The layers, lowest first (cgaprt/__init__.py's docstring says what each holds).
LAYERS = (
    ("cgaprt._meta", "cgaprt._core"),
    ("cgaprt.core",),
    ("cgaprt.io",),
    ("cgaprt.prt",),
    ("cgaprt.render",),
    ("cgaprt.apps",),
    ("cgaprt.cli",),
)
MAX_CLI_LINES = 300  # the command line is split into modules no longer than this


def _layer(module: str) -> int:
    for level, prefixes in enumerate(LAYERS):
        if any(module == p or module.startswith(p + ".") for p in prefixes):
            return level
    raise LookupError(f"{module} is in no layer of LAYERS")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def _imports(name: str):
    """(imported name, the cgaprt module it resolves to or None, lineno, in a function?, bare
    `import`?)
    for every import statement of module `name`."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"), str(MODULES[name]))
    out = []

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            inner = in_function or isinstance(
                child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)
            )
            if isinstance(child, ast.Import):
                for alias in child.names:
                    target = alias.name if alias.name in MODULES or alias.name == ROOT else None
                    out.append((alias.name, target, child.lineno, inner, True))
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = name.split(".") if _is_package(name) else name.split(".")[:-1]
                    base = base[: len(base) - (child.level - 1)]
                    module = ".".join(base + ([child.module] if child.module else []))
                else:
                    module = child.module or ""
                for alias in child.names:
                    full = f"{module}.{alias.name}"
                    if full in EXTENSIONS:
                        out.append((full, None, child.lineno, inner, False))
                    elif full in MODULES:
                        out.append((full, full, child.lineno, inner, False))
                    else:
                        out.append(
                            (
                                module,
                                module if module in MODULES else None,
                                child.lineno,
                                inner,
                                False,
                            )
                        )
            visit(child, inner)

    visit(tree, False)
    return out


def _graph(with_functions: bool) -> dict[str, set[str]]:
    graph = {name: set() for name in MODULES}
    for name in MODULES:
        for _, target, _, in_function, _ in _imports(name):
            if target is not None and target != name and (with_functions or not in_function):
                graph[name].add(target)
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def connect(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            connect(v)
    return found


def test_the_scan_sees_the_package():
    assert {
        "cgaprt",
        "cgaprt._meta",
        "cgaprt._core",
        "cgaprt.cli",
        "cgaprt.core.conventions",
    } <= set(MODULES)
    assert "cgaprt._meta" in _graph(False)["cgaprt"]  # the root's re-exports are edges too


def test_no_import_cycle_at_module_level():
    assert _cycles(_graph(with_functions=False)) == []


def test_no_import_cycle_counting_the_imports_inside_functions():
    assert _cycles(_graph(with_functions=True)) == []


def test_no_module_imports_the_package_root():
    """`import cgaprt`, `from cgaprt import X` or `from . import X` (in a top-level module) where X
    is not a module: each reaches the root's re-exports, and with them every other module."""
    bad = []
    for name in MODULES:
        if name == ROOT:
            continue
        for imported, target, line, _, bare in _imports(name):
            if target == ROOT or (bare and imported.split(".")[0] == ROOT):
                bad.append(f"{MODULES[name].relative_to(REPO)}:{line} imports the package root")
    assert bad == []


def test_functions_import_no_cgaprt_module_and_only_lazy_third_party_packages():
    bad = []
    for name in MODULES:
        for imported, target, line, in_function, _ in _imports(name):
            if not in_function:
                continue
            top = imported.split(".")[0]
            where = f"{MODULES[name].relative_to(REPO)}:{line}"
            if target is not None:
                bad.append(f"{where}: imports {imported} inside a function (hides the dependency)")
            elif top == ROOT:  # not a file of python/cgaprt: allowed when optional (the generator)
                if not imported.startswith(f"{ROOT}.generator"):
                    bad.append(f"{where}: imports {imported} inside a function")
            elif top not in LAZY_THIRD_PARTY:
                bad.append(
                    f"{where}: imports {imported} inside a function (not an optional or heavy "
                    "dependency)"
                )
    assert bad == []


def test_the_root_only_re_exports_and_lists_them():
    tree = ast.parse(MODULES[ROOT].read_text(encoding="utf-8"))
    body = [
        n for n in tree.body if not (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant))
    ]
    assert all(isinstance(n, (ast.ImportFrom, ast.Assign)) for n in body)
    assigned = [t.id for n in body if isinstance(n, ast.Assign) for t in n.targets]
    assert assigned == ["__all__"]
    imported = {a.asname or a.name for n in body if isinstance(n, ast.ImportFrom) for a in n.names}
    all_names = next(n.value for n in body if isinstance(n, ast.Assign))
    assert set(ast.literal_eval(all_names)) == imported


def test_every_module_is_in_a_layer():
    stray = []
    for name in MODULES:
        if name == ROOT:
            continue
        try:
            _layer(name)
        except LookupError as exc:
            stray.append(str(exc))
    assert stray == []


def test_modules_import_only_from_their_own_layer_and_below():
    """core < io < prt < render < apps < cli, with _meta and the compiled _core beneath them all."""
    upward = []
    for name, targets in _graph(with_functions=True).items():
        if name == ROOT:  # the root re-exports from every layer
            continue
        for target in sorted(targets):
            if _layer(target) > _layer(name):
                upward.append(
                    f"{name} (layer {_layer(name)}) imports {target} (layer {_layer(target)})"
                )
    assert upward == []


def test_no_command_line_module_is_longer_than_300_lines():
    long = {
        n: len(MODULES[n].read_text(encoding="utf-8").splitlines())
        for n in MODULES
        if n != ROOT and _layer(n) == len(LAYERS) - 1
    }
    assert {n: count for n, count in long.items() if count > MAX_CLI_LINES} == {}
