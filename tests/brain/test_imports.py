"""brain_store's modules import each other without circles, at the top, and know no leolani_cli."""

from __future__ import annotations

import ast
from pathlib import Path

import brain_store

ROOT = Path(brain_store.__file__).parent


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(tree: ast.AST, module: str, top_only: bool) -> set[str]:
    """The project modules a module imports (``from brain_store import grasp`` is brain_store.grasp)."""
    nodes = tree.body if top_only else ast.walk(tree)
    found = set()
    for node in nodes:
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
            found |= {f"{node.module}.{alias.name}" for alias in node.names}
    return {name for name in found if name.split(".")[0] in ("brain_store", "leolani_cli") and name != module}


def _graph() -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """What each module imports at its top, and what it imports anywhere (in functions too)."""
    trees = {_module_name(p): ast.parse(p.read_text(), str(p)) for p in ROOT.rglob("*.py")}
    return ({m: _imports(t, m, True) for m, t in trees.items()}, {m: _imports(t, m, False) for m, t in trees.items()})


def test_brain_store_has_no_import_circles():
    top, _ = _graph()
    # A package imports its own modules to re-export them; those edges are not circles.
    edges = {m: {i for i in deps if i in top and not (m in ("brain_store", "brain_store.backends") and i.startswith(m + "."))}
             for m, deps in top.items()}
    circles = []

    def visit(module: str, path: list[str]) -> None:
        for dep in sorted(edges.get(module, ())):
            if dep in path:
                circles.append(path[path.index(dep):] + [dep])
            elif dep not in done:
                visit(dep, path + [dep])
        done.add(module)

    done: set[str] = set()
    for module in sorted(edges):
        visit(module, [module])
    assert circles == []


def test_brain_store_imports_its_own_modules_only_at_the_top():
    top, every = _graph()
    hidden = {m: sorted(i for i in deps - top[m] if i.startswith("brain_store")) for m, deps in every.items()}
    assert {m: deps for m, deps in hidden.items() if deps} == {}


def test_brain_store_knows_nothing_of_the_cli():
    _, every = _graph()
    assert {m: sorted(d) for m, d in every.items() if any(i.startswith("leolani_cli") for i in d)} == {}
