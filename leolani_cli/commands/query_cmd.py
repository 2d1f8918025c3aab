"""`leolani query "QUESTION" [--as NAME] [--json] [--brain]`: one question, answered with sources."""

from __future__ import annotations

from typing import Annotated

import typer


def query(question: str, speaker: str = "stranger", brain_location: str | None = None) -> dict:
    """Asks the brain one question; returns the English answer and the claims behind it.

    Raises:
        InputError: the text is empty or not a question the grammar can analyse.
        BrainError: the brain cannot be opened.
    """
    from leolani_cli.app import InputError

    if not question.strip():
        raise InputError("the question is empty")
    if not all(w.isalpha() for w in speaker.replace("_", " ").split()):
        raise InputError(f"--as needs a name of letters only, not {speaker!r}")
    from brain_store import open_brain

    from leolani_cli.dialogue.ask import ask
    from leolani_cli.dialogue.clock import WallClock

    brain = open_brain(brain_location)
    try:
        asked = ask(brain, question, speaker.replace("_", " "), WallClock())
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
        speaker: Annotated[str, typer.Option("--as", help="Who is asking.")] = "stranger",
        as_json: Annotated[bool, typer.Option("--json", help="The structured results and the answer as JSON.")] = False,
        brain: Annotated[str | None, typer.Option("--brain", help="Brain directory, memory:, or SPARQL URL.")] = None,
    ) -> None:
        """Ask Leolani one question; she answers from her brain, with her sources."""
        result = query(question, speaker, brain)
        if as_json:
            import json

            typer.echo(json.dumps(result, ensure_ascii=False, indent=2))
        else:
            for line in result["lines"]:
                typer.echo(line)
