"""`leolani replay FILE... [--update]`: golden transcripts replayed on fresh brains."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def replay(files: list[Path], update: bool = False) -> list[tuple[str, bool, list[str], bool]]:
    """Replays each transcript; returns (path, passed, diff lines, rewritten) for each.

    Raises:
        InputError: a transcript cannot be read or has a malformed line.
    """
    from leolani_cli.app import InputError
    from leolani_cli.dialogue.replay import run_transcript, updated_text
    from leolani_cli.dialogue.transcript import TranscriptError, read_transcript

    results = []
    for path in files:
        try:
            transcript = read_transcript(path)
        except TranscriptError as exc:
            raise InputError(str(exc)) from None
        result = run_transcript(transcript)
        rewritten = False
        if update and not result.passed:
            path.write_text(updated_text(transcript, result), encoding="utf-8")
            rewritten = True
        results.append((str(path), result.passed, result.diff(), rewritten))
    return results


def register(app: typer.Typer) -> None:
    @app.command("replay")
    def replay_command(
        files: Annotated[list[Path], typer.Argument(help="Transcript files (see TRANSCRIPTS.md).")],
        update: Annotated[bool, typer.Option("--update", help="Rewrite the robot lines from what she says now.")] = False,
    ) -> None:
        """Replay transcripts on fresh brains and compare what Leolani says; exit 1 if any fails."""
        failed = 0
        for path, passed, diff, rewritten in replay(files, update):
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
