"""`leolani listen FILE.wav [--asr NAME[:MODEL]] [--json]`: what is said in an audio file."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from leolani_cli.errors import InputError
from leolani_cli.speech_options import AsrOption

def listen(file: Path, asr: str = "whisper", expected: list[str] | None = None) -> dict:
    """Recognises the speech in one WAV file; returns its transcript, confidences and timings.

    Raises:
        InputError: the file cannot be heard, or the recogniser cannot be had.
    """
    from leolani_cli.senses.errors import SenseError
    from leolani_cli.senses.hearing.listening import listen_to_file

    try:
        return listen_to_file(file, asr, expected or ()).as_dict()
    except SenseError as exc:
        raise InputError(str(exc)) from None


def register(app: typer.Typer) -> None:
    @app.command("listen")
    def listen_command(
        file: Annotated[Path, typer.Argument(help="A WAV file (any rate, mono or stereo) with someone speaking.",
                                             metavar="FILE.wav")],
        asr: AsrOption = "whisper",
        expected: Annotated[Optional[list[str]], typer.Option(
            "--expect", metavar="NAME", help="A name to expect (give --expect for each): Whisper spells it so "
                                             "when it hears it, as the chat does with the friends she knows.")] = None,
        as_json: Annotated[bool, typer.Option("--json", help="The confidence (per word too), speech times and "
                                                             "timings as JSON.")] = False,
    ) -> None:
        """What is said in a WAV file: the transcript alone on standard output."""
        heard = listen(file, asr, expected)
        if as_json:
            import json

            typer.echo(json.dumps(heard, ensure_ascii=False, indent=2))
        else:
            typer.echo(heard["text"])
