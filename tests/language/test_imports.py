"""The language layer's modules import each other in layers: no circle, none hidden inside a function."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "leolani_cli" / "language"
MODULES = {f"leolani_cli.language.{p.stem}": p for p in PACKAGE.glob("*.py") if p.stem != "__init__"}
MODULES["leolani_cli.dialogue.language"] = ROOT / "leolani_cli" / "dialogue" / "language.py"


def _imported(node: ast.AST) -> list[str]:
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    if isinstance(node, ast.ImportFrom) and node.module:
        # "from leolani_cli.language import morphology" imports the module morphology
        return [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in MODULES else node.module for a in node.names]
    return []


def _graph(top_level_only: bool) -> dict[str, set[str]]:
    graph = {}
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text())
        nodes = tree.body if top_level_only else list(ast.walk(tree))
        graph[name] = {m for node in nodes for m in _imported(node) if m in MODULES and m != name}
    return graph


def test_language_modules_import_each_other_without_a_circle():
    graph = _graph(top_level_only=False)
    done: set[str] = set()

    def visit(module: str, path: tuple[str, ...]) -> None:
        if module in path:
            pytest.fail("import circle: " + " -> ".join(path[path.index(module):] + (module,)))
        if module in done:
            return
        for imported in sorted(graph[module]):
            visit(imported, path + (module,))
        done.add(module)

    for module in sorted(graph):
        visit(module, ())


def test_clauses_and_questions_share_syntax_and_no_language_module_imports_inside_a_function():
    top, every = _graph(top_level_only=True), _graph(top_level_only=False)
    assert "leolani_cli.language.questions" in top["leolani_cli.language.clauses"]
    assert "leolani_cli.language.syntax" in top["leolani_cli.language.questions"]
    assert "leolani_cli.language.clauses" not in every["leolani_cli.language.questions"]
    assert {m: every[m] - top[m] for m in MODULES if every[m] != top[m]} == {}
