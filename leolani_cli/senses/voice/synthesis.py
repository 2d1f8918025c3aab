"""Speech synthesisers behind one interface, chosen by name: ``espeak-ng[:VOICE]`` or ``pyttsx3[:VOICE]``.

espeak-ng is Debian's ``espeak-ng`` program, run as a subprocess: it writes WAV to its standard
output, which is read back as `Audio`, so a reply can be played on any sound card or written to a
file alike.
"""

from __future__ import annotations

import importlib
import io
import shutil
import subprocess
from typing import Protocol

from leolani_cli.senses.errors import VoiceError
from leolani_cli.senses.extras import need
from leolani_cli.senses.hearing.audio import Audio, to_mono_16k

DEFAULT_SYNTHESISER = "espeak-ng"

SYNTHESISERS: dict[str, str] = {
    "espeak-ng": "leolani_cli.senses.voice.synthesis:EspeakNg",
    # pyttsx3 drives the espeak-ng library in process on Linux, the system's voices elsewhere.
    "pyttsx3": "leolani_cli.senses.voice.pyttsx3_voice:Pyttsx3",
}


class Synthesiser(Protocol):
    """Text in, speech out."""

    name: str

    def synthesise(self, text: str) -> Audio:
        """The text spoken, as 16 kHz mono audio.

        Raises:
            VoiceError: the text cannot be spoken.
        """
        ...


class EspeakNg:
    """espeak-ng, the Debian program.

    Args:
        voice: an espeak-ng voice (``espeak-ng --voices=en`` lists them); None: English.
        words_per_minute: the speaking rate.
        program: the program's path (found on PATH by default).

    Raises:
        VoiceError: espeak-ng is not installed.
    """

    def __init__(self, voice: str | None = None, words_per_minute: int = 160, program: str | None = None) -> None:
        found = program or shutil.which("espeak-ng")
        if found is None:
            raise VoiceError("espeak-ng is not installed (apt-get install espeak-ng)")
        self.program = found
        self.voice = voice or "en"
        self.words_per_minute = words_per_minute
        self.name = f"espeak-ng:{self.voice}"

    def synthesise(self, text: str) -> Audio:
        """espeak-ng's WAV for the text (given on standard input, so no text is read as an option)."""
        soundfile = need("soundfile", "speech", "reading synthesised speech")

        try:
            done = subprocess.run([self.program, "-v", self.voice, "-s", str(self.words_per_minute), "--stdout"],
                                  input=text.encode("utf-8"), capture_output=True, timeout=60, check=False)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise VoiceError(f"espeak-ng failed: {exc}") from None
        if done.returncode != 0 or not done.stdout:
            message = " ".join(done.stderr.decode("utf-8", "replace").split()) or f"exit code {done.returncode}"
            raise VoiceError(f"espeak-ng cannot say that with voice {self.voice!r}: {message}")
        samples, rate = soundfile.read(io.BytesIO(done.stdout), dtype="float32", always_2d=True)
        return to_mono_16k(samples, rate, "espeak-ng")


def open_synthesiser(spec: str = DEFAULT_SYNTHESISER) -> Synthesiser:
    """The synthesiser a spec names: ``NAME[:VOICE]``.

    Raises:
        VoiceError: an unknown name, or the synthesiser is not installed.
    """
    name, _, voice = spec.strip().partition(":")
    if name not in SYNTHESISERS:
        raise VoiceError(f"unknown speech synthesiser {name!r}: choose one of {', '.join(sorted(SYNTHESISERS))}")
    module_name, _, class_name = SYNTHESISERS[name].partition(":")
    return getattr(importlib.import_module(module_name), class_name)(voice or None)
