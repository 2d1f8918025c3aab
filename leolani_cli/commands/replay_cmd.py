"""`leolani replay FILE... [--update] [--brain LOCATION]`: golden transcripts replayed and compared."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from leolani_cli.errors import InputError
from leolani_cli.options import ReplayBrainOption


def replay(files: list[Path], update: bool = False, brain_location: str | None = None) -> list[tuple[str, bool, list[str], bool]]:
    """Replays each transcript; returns (path, passed, diff lines, rewritten) for each.

    Args:
        files: the transcripts, replayed in this order.
        update: rewrite the robot lines of a failing transcript from what she says now.
        brain_location: replay every transcript onto this brain, one after the other, and keep
            what they told her; None replays each on a fresh memory brain.

    Raises:
        InputError: a transcript cannot be read, has a malformed line, or a pattern that takes too
            long to match.
        BrainError: the brain cannot be opened or written.
    """
    from leolani_cli.dialogue.replay import run_transcript, updated_text
    from leolani_cli.dialogue.transcript import TranscriptError, read_transcript

    # Every transcript is read before the brain is opened: a malformed one changes no brain.
    transcripts = []
    for path in files:
        try:
            transcripts.append((path, read_transcript(path)))
        except TranscriptError as exc:
            raise InputError(str(exc)) from None
    brain = None
    if brain_location is not None:
        from brain_store import open_brain

        brain = open_brain(brain_location)
    results = []
    try:
        for path, transcript in transcripts:
            try:
                result = run_transcript(transcript, brain)
            except TranscriptError as exc:  # an L~ pattern that took too long to match
                raise InputError(str(exc)) from None
            rewritten = False
            if update and not result.passed:
                path.write_text(updated_text(transcript, result), encoding="utf-8")
                rewritten = True
            results.append((str(path), result.passed, result.diff(), rewritten))
    finally:
        if brain is not None:
            brain.close()
    return results


def register(app: typer.Typer) -> None:
    @app.command("replay")
    def replay_command(
        files: Annotated[list[Path], typer.Argument(help="Transcript files (see TRANSCRIPTS.md).")],
        update: Annotated[bool, typer.Option("--update", help="Rewrite the robot lines from what she says now.")] = False,
        brain: ReplayBrainOption = None,
    ) -> None:
        """Replay transcripts (on fresh brains unless --brain) and compare what Leolani says; exit 1 if any fails."""
        failed = 0
        for path, passed, diff, rewritten in replay(files, update, brain):
            if passed:
                typer.echo(f"PASS {path}")
            elif rewritten:
                typer.echo(f"UPDATED {path}")
            else:
                failed += 1
                typer.echo(f"FAIL {path}")
                for line in diff:
                    typer.echo(line)
        if failed:
            raise typer.Exit(1)
