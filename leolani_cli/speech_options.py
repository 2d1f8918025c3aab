"""Options of the speech commands (`leolani listen`, and `leolani chat --mic/--audio/--speak/--speak-to`)."""

from pathlib import Path
from typing import Annotated, Optional

import typer

AsrOption = Annotated[
    str,
    typer.Option("--asr", metavar="NAME[:MODEL]",
                 help="The speech recogniser: whisper (the packaged tiny.en, or whisper:DIR) or vosk:DIR "
                      "(a Vosk model directory, or vosk:LANG for a packaged model such as vosk:ko)."),
]
MicOption = Annotated[bool, typer.Option("--mic", help="Talk through the microphone (the REPL shows what was heard).")]
AudioOption = Annotated[
    Optional[list[Path]],
    typer.Option("--audio", metavar="FILE.wav", help="A conversation from audio files, one turn per file "
                                                     "(give --audio for each)."),
]
SpeakOption = Annotated[bool, typer.Option("--speak", help="Say the replies aloud (with the --voice: espeak-ng or pyttsx3).")]
SpeakToOption = Annotated[
    Optional[Path],
    typer.Option("--speak-to", metavar="DIR", help="Write each reply as a WAV file in DIR (reply-0001.wav, ...)."),
]
VoiceOption = Annotated[
    str,
    typer.Option("--voice", metavar="NAME[:VOICE]", help="The speech synthesiser and its voice: espeak-ng[:VOICE] or pyttsx3[:VOICE], "
                      "e.g. espeak-ng:en-us, pyttsx3:en-gb-x-rp."),
]
