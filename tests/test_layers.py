"""The import graph shows the layers with no circles: the brain knows nothing of language, the
language nothing of the dialogue, the dialogue nothing of the commands.

Every import counts, those inside functions too (an import inside a function hides a circle, it
does not remove it).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("brain_store", "leolani_cli")
# A module may import modules of its own layer or below, never above.
LAYERS = [
    ("brain_store", 0),
    ("leolani_cli.language", 1),
    ("leolani_cli.lexicon", 1),  # WordNet's kinds of things, read by the language and the senses
    ("leolani_cli.dialogue", 2),
    ("leolani_cli.senses.robot", 3),  # robot adapters (pepper, local, scene) and the robot loop
    ("leolani_cli.senses", 3),  # event sources and action sinks around the dialogue's port
    ("leolani_cli.app", 4),
    ("leolani_cli", 3),  # the commands and what they share (options, rendering, errors)
]


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for package in PACKAGES for p in (ROOT / package).rglob("*.py")}


def imports(name: str, path: Path, known: set[str]) -> set[str]:
    """The project modules a module imports, anywhere in it."""
    found: set[str] = set()
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            targets = [base] + [f"{base}.{a.name}" for a in node.names]
        for target in targets:
            while target and target not in known:
                target = target.rpartition(".")[0]
            if target and target != name:
                found.add(target)
    return found


def layer(name: str) -> int:
    for prefix, rank in LAYERS:
        if name == prefix or name.startswith(prefix + "."):
            return rank
    raise AssertionError(f"{name} is in no layer")


GRAPH = {name: imports(name, path, set(modules())) for name, path in modules().items()}


def _is_package_init(name: str) -> bool:
    return modules()[name].name == "__init__.py"


def test_no_module_imports_a_layer_above_its_own():
    upward = sorted(f"{a} -> {b}" for a, targets in GRAPH.items() for b in targets if layer(b) > layer(a))
    assert upward == []


def test_the_import_graph_has_no_circles():
    # A package's __init__ re-exporting its modules is not a circle with them.
    graph = {a: {b for b in targets if not _is_package_init(b)} for a, targets in GRAPH.items()}
    circles, state = [], {}

    def visit(node: str, trail: list[str]) -> None:
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                circles.append(" -> ".join(trail[trail.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt, trail + [nxt])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    assert circles == []


@pytest.mark.parametrize("layer_name", ["brain_store", "leolani_cli.language"])
def test_the_lower_layers_know_nothing_of_terminals(layer_name):
    offenders = []
    for name, path in modules().items():
        if layer(name) == layer(layer_name):
            source = path.read_text(encoding="utf-8")
            tree = ast.parse(source)
            for node in ast.walk(tree):
                if isinstance(node, (ast.Import, ast.ImportFrom)):
                    mods = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
                    offenders += [f"{name}: {m}" for m in mods if m.split(".")[0] in ("rich", "prompt_toolkit", "typer")]
    assert offenders == []
