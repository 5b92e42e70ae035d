"""The import graph of `src/pymodelica_lite`: stages import only earlier stages, and no
package has an import cycle inside it (function-local imports included).

Imports under `if TYPE_CHECKING:` are left out: they never run, they only name types for
annotations. Run this file as a script to print the graph (`python
tests/unit/test_import_graph.py`).
"""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx
import pytest

SRC = Path(__file__).resolve().parents[2] / "src" / "pymodelica_lite"
ROOT = "pymodelica_lite"

# what each stage may import (besides itself); the modules at the top of the package
# (diagnostics, resources, version, errors) are the base every stage may use
BASE = {"diagnostics", "resources", "version", "errors", "atomic"}
ALLOWED = {
    "base": set(),
    "syntax": {"base"},
    "flat": {"base"},
    "frontend": {"base", "syntax", "flat"},
    "structure": {"base", "flat"},
    "backend": {"base", "flat", "structure", "animate"},
    "animate": {"base", "flat"},
    "compare": {"base"},
    "report": {"base", "flat", "backend"},
    "model_cache": {"base"},
    "api": {"base", "syntax", "flat", "frontend", "structure", "backend", "compare",
            "model_cache"},
    "cli": {"base", "syntax", "flat", "frontend", "structure", "backend", "compare", "api",
            "report", "animate", "sweep_cli"},
    "sweep_expr": {"base"},
    "sweep_study": {"base", "sweep_expr"},
    "sweep_results": {"base", "backend"},
    "sweep": {"base", "flat", "backend", "api", "sweep_expr", "sweep_study", "sweep_results"},
    "sweep_plot": {"base", "backend"},
    "sweep_cli": {"base", "cli", "sweep", "sweep_study", "sweep_plot"},
    "init": {"base", "api", "cli", "animate", "sweep"},
}


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC).with_suffix("")
        parts = [ROOT, *rel.parts]
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imports(tree: ast.AST, module: str, is_package: bool, modules) -> list[tuple[str, int, bool]]:
    """(imported module, line, function-local) for every run-time import in `tree`."""
    out = []
    package = module if is_package else module.rsplit(".", 1)[0]

    def visit(node: ast.AST, local: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child.test):
                for sub in child.orelse:
                    visit(sub, local)
                continue
            inner = local or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef,
                                                ast.Lambda))
            if isinstance(child, ast.Import):
                out.extend((a.name, child.lineno, local) for a in child.names
                           if a.name.split(".")[0] == ROOT)
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = package.split(".")
                    base = base[:len(base) - child.level + 1]
                    target = ".".join(base + ([child.module] if child.module else []))
                else:
                    target = child.module or ""
                if target.split(".")[0] != ROOT:
                    continue
                for a in child.names:
                    sub = f"{target}.{a.name}"
                    out.append((sub if sub in modules else target, child.lineno, local))
            visit(child, inner)

    visit(tree, False)
    return out


def _stage(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1:
        return "init"
    head = parts[1]
    if head in BASE:
        return "base"
    if head == "__main__":
        return "cli"
    return head


def import_graph() -> tuple[nx.DiGraph, list[tuple[str, str, int]]]:
    """The graph of run-time imports between modules, and the function-local ones."""
    modules = _modules()
    graph = nx.DiGraph()
    local_imports = []
    for name, path in modules.items():
        graph.add_node(name)
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        for target, line, local in _imports(tree, name, path.name == "__init__.py", modules):
            if target == name:
                continue
            graph.add_edge(name, target, line=line)
            if local:
                local_imports.append((name, target, line))
    return graph, local_imports


def _package(module: str) -> str:
    return module.rsplit(".", 1)[0]


def test_stages_import_only_earlier_stages():
    graph, _ = import_graph()
    bad = []
    for a, b, data in graph.edges(data=True):
        sa, sb = _stage(a), _stage(b)
        if sa != sb and sb not in ALLOWED[sa]:
            bad.append(f"{a} (line {data['line']}) imports {b}: stage '{sa}' may not import '{sb}'")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("package", ["syntax", "flat", "frontend", "structure", "backend"])
def test_no_import_cycle_inside_a_package(package):
    graph, _ = import_graph()
    inside = graph.subgraph(n for n in graph if _package(n) == f"{ROOT}.{package}")
    cycles = [c for c in nx.simple_cycles(inside)]
    assert not cycles, "import cycles: " + "; ".join(" -> ".join(c + [c[0]]) for c in cycles)


def test_the_checker_sees_function_local_and_relative_imports(tmp_path):
    src = ("from __future__ import annotations\nfrom typing import TYPE_CHECKING\n"
           "from . import lower\nfrom ..flat import ir\nif TYPE_CHECKING:\n"
           "    from .instance import X\n"
           "def f():\n    from .calls import g\n")
    modules = {f"{ROOT}.frontend.lower", f"{ROOT}.frontend.calls", f"{ROOT}.flat.ir"}
    found = _imports(ast.parse(src), f"{ROOT}.frontend.arrays", False, modules)
    assert found == [(f"{ROOT}.frontend.lower", 3, False), (f"{ROOT}.flat.ir", 4, False),
                     (f"{ROOT}.frontend.calls", 8, True)]


if __name__ == "__main__":
    g, local = import_graph()
    for pkg in ("frontend", "backend", "structure"):
        sub = g.subgraph(n for n in g if _package(n) == f"{ROOT}.{pkg}")
        order = list(reversed(list(nx.topological_sort(sub)))) if nx.is_directed_acyclic_graph(
            sub) else ["(cyclic)"]
        print(f"{pkg}: " + " -> ".join(n.rsplit(".", 1)[-1] for n in order))
    print(f"function-local imports: {len(local)}")
    for a, b, line in local:
        print(f"  {a}:{line} -> {b}")
