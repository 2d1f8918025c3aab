"""`leolani query "QUESTION" [--as NAME] [--json] [--brain LOCATION]`: one question, answered with sources."""

from __future__ import annotations

from typing import Annotated

import typer

from leolani_cli.commands.query_run import DEFAULT_SPEAKER, printed, query
from leolani_cli.options import BrainOption

__all__ = ["query", "register"]  # `query` itself lives in query_run, which a plain command line runs without Typer


def register(app: typer.Typer) -> None:
    @app.command("query")
    def query_command(
        question: Annotated[str, typer.Argument(help="The question, e.g. \"who likes rabbits\".")],
        speaker: Annotated[str, typer.Option("--as", metavar="NAME", help="Who is asking.")] = DEFAULT_SPEAKER,
        as_json: Annotated[bool, typer.Option("--json", help="The structured results and the answer as JSON.")] = False,
        brain: BrainOption = None,
    ) -> None:
        """Ask Leolani one question; she answers from her brain, with her sources."""
        result = query(question, speaker, brain)
        for line in printed(result, as_json):
            typer.echo(line)
