"""The package's structure: an acyclic import graph, documented public API, fast imports.

The import graph counts every ``import`` in ``src/symgait`` (module level and
inside functions, except ``if TYPE_CHECKING:`` blocks): a function-level
import is still a dependency.  The public API of each package is its
``__all__``; every name in it needs a numpydoc docstring with Parameters,
Returns (Yields for generators, Attributes for data classes) and Examples.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "symgait"

#: Packages whose ``__all__`` is the public API (the docs' API page lists the same).
PUBLIC = [
    "symgait.errors",
    "symgait.results",
    "symgait.io",
    "symgait.codegen",
    "symgait.verify.coverage",
    "symgait.standing",
    "symgait.walking",
    "symgait.floquet",
    "symgait.lyapunov",
    "symgait.walkers",
    "symgait.gait",
]

#: Packages not yet brought into the documented shape (issue 12); emptied as they are.
NOT_YET: set[str] = set()

#: Import cycles that exist today (issue 12 removes them); the test fails on any other.
KNOWN_CYCLES: set[frozenset[str]] = set()

#: Private names imported across modules today (issue 12 removes them).
KNOWN_PRIVATE: set[str] = set()


def _module_name(path: Path) -> str:
    rel = path.relative_to(SRC.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _all_modules() -> dict[str, Path]:
    return {_module_name(p): p for p in SRC.rglob("*.py")}


def _imports(path: Path, name: str, modules: dict[str, Path]) -> set[str]:
    tree = ast.parse(path.read_text())
    is_pkg = path.name == "__init__.py"
    out: set[str] = set()
    skip: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for sub in ast.walk(node):
                skip.add(id(sub))
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("symgait"):
                    out.add(_nearest(a.name, modules))
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                pkg = name if is_pkg else name.rsplit(".", 1)[0]
                for _ in range(node.level - 1):
                    pkg = pkg.rsplit(".", 1)[0]
                base = f"{pkg}.{base}" if base else pkg
            if not base.startswith("symgait"):
                continue
            for a in node.names:
                full = f"{base}.{a.name}"
                out.add(full if full in modules else _nearest(base, modules))
    out.discard(name)
    return out


def _nearest(dotted: str, modules: dict[str, Path]) -> str:
    while dotted not in modules and "." in dotted:
        dotted = dotted.rsplit(".", 1)[0]
    return dotted


def import_graph() -> dict[str, set[str]]:
    """Module -> the symgait modules it imports."""
    modules = _all_modules()
    return {n: _imports(p, n, modules) for n, p in modules.items()}


def _cycles(graph: dict[str, set[str]]) -> list[frozenset[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[frozenset[str]] = []
    counter = [0]
    sys.setrecursionlimit(10000)

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(frozenset(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_import_graph_is_acyclic():
    cycles = [c for c in _cycles(import_graph()) if c not in KNOWN_CYCLES]
    assert not cycles, "import cycles: " + "; ".join(" <-> ".join(sorted(c)) for c in cycles)


def test_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [frozenset("abc")]


def test_no_private_names_imported_across_modules():
    bad = []
    modules = _all_modules()
    for name, path in modules.items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("symgait"):
                for a in node.names:
                    if a.name.startswith("_") and not a.name.startswith("__"):
                        bad.append(f"{name}: from {node.module} import {a.name}")
    bad = [b for b in bad if b not in KNOWN_PRIVATE]
    assert not bad, "\n".join(bad)


def _sections(doc: str) -> set[str]:
    lines = [ln.strip() for ln in doc.splitlines()]
    return {lines[i] for i in range(len(lines) - 1)
            if lines[i] and set(lines[i + 1]) == {"-"} and len(lines[i + 1]) >= 3}


def _needs(obj: object) -> set[str]:
    if inspect.isclass(obj):
        return {"Examples"}
    need = {"Returns", "Examples"}
    try:
        params = [p for p in inspect.signature(obj).parameters if p not in ("self", "cls")]
    except (TypeError, ValueError):
        params = []
    if params:
        need.add("Parameters")
    return need


def public_api() -> list[tuple[str, str, object]]:
    """(package, name, object) for every name in the ``__all__`` of the public packages."""
    out = []
    for pkg in PUBLIC:
        mod = importlib.import_module(pkg)
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name)
            if callable(obj) and not isinstance(obj, type(sys)):
                out.append((pkg, name, obj))
    return out


@pytest.mark.parametrize("pkg", PUBLIC)
def test_public_package_has_all(pkg):
    if pkg in NOT_YET:
        pytest.skip("issue 12: not yet in the documented shape")
    mod = importlib.import_module(pkg)
    assert getattr(mod, "__all__", None), f"{pkg} has no __all__"


def test_public_api_documents_parameters_returns_examples():
    missing = []
    for pkg, name, obj in public_api():
        if pkg in NOT_YET:
            continue
        doc = inspect.getdoc(obj) or ""
        have = _sections(doc)
        if "Yields" in have:
            have.add("Returns")
        if inspect.isclass(obj) and ("Attributes" in have or "Parameters" in have):
            have.add("Parameters")
        need = _needs(obj)
        if inspect.isclass(obj):
            need.add("Parameters" if "Attributes" not in have else "Attributes")
        lack = need - have
        if lack or ">>>" not in doc:
            missing.append(f"{pkg}.{name}: missing {sorted(lack) or ['a runnable example']}")
    assert not missing, "\n".join(missing)


@pytest.mark.parametrize("pkg", ["symgait", "symgait.standing", "symgait.walking",
                                 "symgait.floquet", "symgait.lyapunov", "symgait.walkers",
                                 "symgait.gait"])
def test_import_is_light(pkg):
    code = (f"import sys, {pkg}; heavy = [m for m in ('sympy', 'casadi') if m in sys.modules]; "
            "print(','.join(heavy))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "", f"import {pkg} imports {out}"


#: Functions over 80 lines today (issue 12 splits them); emptied as they are. A function may stay
#: long with a reason: a comment ``# long: <why>`` on its ``def`` line.
KNOWN_LONG: set[str] = set()


def test_no_function_over_80_lines_without_a_reason():
    long = []
    for name, path in _all_modules().items():
        text = path.read_text()
        lines = text.splitlines()
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                size = node.end_lineno - node.lineno + 1
                head = " ".join(lines[node.lineno - 1: node.body[0].lineno])
                if size > 80 and "# long:" not in head and f"{name}.{node.name}" not in KNOWN_LONG:
                    long.append(f"{name}.{node.name}: {size} lines")
    assert not long, "\n".join(long)
