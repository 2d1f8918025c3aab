"""`leolani dump`: who said what with which perspective, as tables, RDF, or a picture."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer


def draw(brain, path: Path) -> None:
    """Draws entities, claims and their sources: ``.html`` with pyvis, ``.svg`` with Graphviz's dot.

    Raises:
        InputError: the file type is not .svg or .html, or the drawing tool is missing.
    """
    from leolani_cli.app import InputError
    from leolani_cli.dialogue.brain_view import dot_text, graph_edges

    nodes, edges = graph_edges(brain)
    suffix = path.suffix.lower()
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
    elif suffix == ".html":
        try:
            from pyvis.network import Network
        except ImportError:
            raise InputError("drawing .html needs pyvis: pip install 'leolani[graph]'") from None
        colours = {"entity": "#97c2fc", "claim": "#fbe39a", "source": "#f4a6a6"}
        net = Network(directed=True, height="800px", width="100%", cdn_resources="remote")
        for node, kind in nodes.items():
            net.add_node(node, label=node, color=colours[kind], shape="box" if kind == "claim" else "dot")
        for e in edges:
            net.add_edge(e.source, e.target, label=e.label, dashes=e.kind == "said")
        path.write_text(net.generate_html(), encoding="utf-8")
    else:
        raise InputError(f"cannot draw {path.name}: use a .svg or .html file")


def register(app: typer.Typer) -> None:
    @app.command("dump")
    def dump(
        people: Annotated[bool, typer.Option("--people", help="The people she knows.")] = False,
        claims: Annotated[bool, typer.Option("--claims", help="Every claim with its sources.")] = False,
        perspectives: Annotated[bool, typer.Option("--perspectives", help="Every mention with its perspective.")] = False,
        observations: Annotated[bool, typer.Option("--observations", help="What the camera saw.")] = False,
        fmt: Annotated[str, typer.Option("--format", help="table, trig, nquads or jsonld.")] = "table",
        graph: Annotated[Path | None, typer.Option("--graph", help="Draw the brain to FILE.svg or FILE.html.")] = None,
        brain: Annotated[str | None, typer.Option("--brain", help="Brain directory, memory:, or SPARQL URL.")] = None,
    ) -> None:
        """Show what Leolani knows: who said what, with which perspective."""
        from brain_store import open_brain

        from leolani_cli.app import InputError
        from leolani_cli.dialogue import brain_view

        if fmt not in ("table", "trig", "nquads", "jsonld"):
            raise InputError(f"unknown format {fmt!r}: use table, trig, nquads or jsonld")
        b = open_brain(brain)
        try:
            if graph is not None:
                draw(b, graph)
                typer.echo(f"drew {graph}")
                return
            if fmt != "table":
                sys.stdout.buffer.write(b.export(fmt))
                return
            chosen = [name for name, on in (("people", people), ("claims", claims), ("perspectives", perspectives),
                                            ("observations", observations)) if on] or ["people", "claims"]
            from rich.console import Console
            from rich.table import Table

            console = Console()
            for name in chosen:
                rows = {"people": brain_view.people_rows, "claims": brain_view.claim_rows, "perspectives": brain_view.perspective_rows, "observations": brain_view.observation_rows}[name](b)
                if console.is_terminal:
                    table = Table(title=name)
                    for column in (rows[0] if rows else {"(none)": ""}):
                        table.add_column(column)
                    for row in rows:
                        table.add_row(*(str(v) for v in row.values()))
                    console.print(table)
                else:
                    typer.echo(f"# {name}")
                    for row in rows:
                        typer.echo("\t".join(str(v) for v in row.values()))
        finally:
            b.close()
