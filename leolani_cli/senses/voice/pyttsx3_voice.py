"""pyttsx3, the offline text-to-speech library, as a second voice: ``--voice pyttsx3[:VOICE]``.

On Linux pyttsx3 drives the espeak-ng library (``libespeak-ng.so.1``, Debian's ``libespeak-ng1``)
through its ``espeak`` driver, in process rather than as a program; on macOS and Windows it drives
the system's voices. Each reply is written to a temporary WAV file (pyttsx3 hands out no samples)
and read back as `Audio`, so it plays on the loudspeaker through the same gate, or is written as a
reply file, as espeak-ng's is.
"""

from __future__ import annotations

import contextlib
import io
import sys
import tempfile
import threading
from pathlib import Path

from leolani_cli.senses.errors import VoiceError
from leolani_cli.senses.extras import need
from leolani_cli.senses.hearing.audio import Audio, read_wav

# The rate of espeak-ng's voice here too, so both voices speak alike; pyttsx3's own default is 200.
WORDS_PER_MINUTE = 160
# pyttsx3's engine is one per process and not thread-safe: one reply is made at a time.
_ENGINE_LOCK = threading.Lock()


def _driver() -> str | None:
    """pyttsx3's driver for this system: espeak on Linux, the system's own elsewhere (None)."""
    return "espeak" if sys.platform.startswith("linux") else None


class Pyttsx3:
    """The pyttsx3 engine.

    Args:
        voice: a voice of the engine (an espeak-ng voice name such as ``en-us`` on Linux); None: its default.
        words_per_minute: the speaking rate.

    Raises:
        VoiceError: pyttsx3 is not installed, its speech library cannot be loaded, or the voice is unknown.
    """

    def __init__(self, voice: str | None = None, words_per_minute: int = WORDS_PER_MINUTE) -> None:
        pyttsx3 = need("pyttsx3", "speech", "the pyttsx3 voice")
        try:
            # pyttsx3 prints while it loads and speaks; standard output carries only the chat.
            with contextlib.redirect_stdout(io.StringIO()):
                self._engine = pyttsx3.init(_driver())
        except (OSError, RuntimeError, ImportError) as exc:
            raise VoiceError(f"pyttsx3 cannot start its speech engine (on Linux it needs libespeak-ng1: "
                             f"apt-get install libespeak-ng1): {' '.join(str(exc).split())}") from None
        self.voice = None if voice is None else self._voice_id(voice)
        self.words_per_minute = words_per_minute
        self.name = f"pyttsx3:{voice or 'default'}"
        self._configure()

    def _voice_id(self, wanted: str) -> str:
        """The engine's id of a voice named by its id, the last part of it (``en-us``) or its name.

        Raises:
            VoiceError: the engine has no such voice (the espeak driver would quietly keep its own).
        """
        key = wanted.strip().casefold()
        voices = self._engine.getProperty("voices") or []
        for voice in voices:
            if key in {str(voice.id).casefold(), str(voice.id).rsplit("/", 1)[-1].casefold(),
                       str(voice.name).casefold()}:
                return str(voice.id)
        english = sorted(str(v.id).rsplit("/", 1)[-1] for v in voices if str(v.id).rsplit("/", 1)[-1].startswith("en"))
        raise VoiceError(f"pyttsx3 has no voice {wanted!r}" + (f" (English ones: {', '.join(english)})" if english else ""))

    def _configure(self) -> None:
        try:
            self._engine.setProperty("rate", self.words_per_minute)
            if self.voice is not None:
                self._engine.setProperty("voice", self.voice)
        except (ValueError, KeyError) as exc:
            raise VoiceError(f"pyttsx3 cannot use voice {self.voice!r}: {' '.join(str(exc).split())}") from None

    def synthesise(self, text: str) -> Audio:
        """pyttsx3's speech for the text.

        Raises:
            VoiceError: the engine wrote no speech.
        """
        with tempfile.TemporaryDirectory(prefix="leolani-pyttsx3-") as tmp, _ENGINE_LOCK:
            path = Path(tmp) / "reply.wav"
            # Another Pyttsx3 in this process shares the engine: its voice and rate are set again.
            # pyttsx3's espeak driver now and then ends the run before it wrote the file: once more.
            for _ in range(3):
                self._configure()
                with contextlib.redirect_stdout(io.StringIO()):
                    self._engine.save_to_file(text, str(path))
                    self._engine.runAndWait()
                if path.is_file() and path.stat().st_size > 44:
                    break
            if not path.is_file() or path.stat().st_size <= 44:
                raise VoiceError(f"pyttsx3 wrote no speech for {text[:40]!r} with voice {self.voice or 'default'!r}")
            audio = read_wav(path)
        return Audio(audio.samples, "pyttsx3")
