"""`leolani query "QUESTION" [--as NAME] [--json] [--brain LOCATION]`: one question, answered with sources."""

from __future__ import annotations

from typing import Annotated

import typer

from leolani_cli.errors import InputError
from leolani_cli.language.names import person_name
from leolani_cli.options import BrainOption
from leolani_cli.render import terminal_safe


def query(question: str, speaker: str = "stranger", brain_location: str | None = None) -> dict:
    """Asks the brain one question; returns the English answer and the claims behind it.

    Raises:
        InputError: the text is empty or not a question the grammar can analyse, or the speaker
            is not a name.
        BrainError: the brain cannot be opened.
    """
    if not question.strip():
        raise InputError("the question is empty")
    speaker = person_name(speaker, "--as")
    from brain_store import open_brain

    from leolani_cli.dialogue.ask import ask
    from leolani_cli.dialogue.clock import WallClock

    brain = open_brain(brain_location)
    try:
        asked = ask(brain, question, speaker, WallClock())
        if not asked.lines:
            raise InputError(f"cannot answer {question.strip()!r}: it is not a question I understand")
    finally:
        brain.close()
    return {"question": question, "speaker": speaker, "act": asked.act, "answer": " ".join(asked.lines),
            "lines": asked.lines, "claims": asked.why["claims"]}


def register(app: typer.Typer) -> None:
    @app.command("query")
    def query_command(
        question: Annotated[str, typer.Argument(help="The question, e.g. \"who likes rabbits\".")],
        speaker: Annotated[str, typer.Option("--as", metavar="NAME", help="Who is asking.")] = "stranger",
        as_json: Annotated[bool, typer.Option("--json", help="The structured results and the answer as JSON.")] = False,
        brain: BrainOption = None,
    ) -> None:
        """Ask Leolani one question; she answers from her brain, with her sources."""
        result = query(question, speaker, brain)
        if as_json:
            import json

            # JSON escapes control characters itself (ESC is \u001b), so the data stays as stored.
            typer.echo(json.dumps(result, ensure_ascii=False, indent=2))
        else:
            for line in result["lines"]:
                typer.echo(terminal_safe(line))
