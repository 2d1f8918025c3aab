"""`leolani dump`: who said what with which perspective, as tables, RDF, or a picture."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from leolani_cli.errors import InputError
from leolani_cli.options import BrainOption

if TYPE_CHECKING:
    from brain_store import Brain

FORMATS = ("table", "trig", "nquads", "jsonld")


def draw(brain: Brain, path: Path) -> None:
    """Draws entities, claims and their sources: ``.html`` with vis-network, ``.svg`` with Graphviz's dot.

    Raises:
        InputError: the file type is not .svg or .html, or the drawing tool is missing.
    """
    from leolani_cli.dialogue.brain_view import dot_text, graph_edges

    suffix = path.suffix.lower()
    if suffix not in (".svg", ".html"):
        raise InputError(f"cannot draw {path.name}: use a .svg or .html file")
    nodes, edges = graph_edges(brain)
    if suffix == ".svg":
        import shutil
        import subprocess

        dot = shutil.which("dot")
        if dot is None:
            raise InputError("drawing .svg needs Graphviz's dot: apt-get install graphviz (or use .html)")
        done = subprocess.run([dot, "-Tsvg", "-o", str(path)], input=dot_text(nodes, edges), text=True,
                              capture_output=True)
        if done.returncode:
            raise InputError(f"dot failed: {done.stderr.strip().splitlines()[-1] if done.stderr.strip() else done.returncode}")
        return
    from leolani_cli.graph_html import network_page

    try:
        path.write_text(network_page(nodes, edges), encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot write {path}: {exc.strerror or exc}") from exc


def register(app: typer.Typer) -> None:
    @app.command("dump")
    def dump(
        people: Annotated[bool, typer.Option("--people", help="The people she knows.")] = False,
        claims: Annotated[bool, typer.Option("--claims", help="Every claim with its sources.")] = False,
        perspectives: Annotated[bool, typer.Option("--perspectives", help="Every mention with its perspective.")] = False,
        observations: Annotated[bool, typer.Option("--observations", help="What her camera and face recogniser saw.")] = False,
        fmt: Annotated[str, typer.Option("--format", metavar="FORMAT", help="table, trig, nquads or jsonld.")] = "table",
        graph: Annotated[Path | None, typer.Option("--graph", metavar="FILE", help="Draw the brain to FILE.svg or FILE.html.")] = None,
        brain: BrainOption = None,
    ) -> None:
        """Show what Leolani knows: who said what, with which perspective (people and claims by default)."""
        from brain_store import open_brain

        from leolani_cli.dialogue.brain_view import TABLES
        from leolani_cli.render import print_table

        if fmt not in FORMATS:
            raise InputError(f"unknown format {fmt!r}: use table, trig, nquads or jsonld")
        with open_brain(brain) as b:
            if graph is not None:
                draw(b, graph)
                typer.echo(f"drew {graph}")
                return
            if fmt != "table":
                sys.stdout.buffer.write(b.export(fmt))
                return
            chosen = [name for name, on in (("people", people), ("claims", claims), ("perspectives", perspectives),
                                            ("observations", observations)) if on] or ["people", "claims"]
            for name in chosen:
                table = TABLES[name](b)
                print_table(table.title, table.columns, table.rows, title_when_piped=len(chosen) > 1)
