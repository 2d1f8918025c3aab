"""Listening to audio files: one file is one turn, its speech found by VAD and recognised as a whole.

`listen_to_file` gives the transcript of a file with its timings (``leolani listen``);
`audio_turns` makes the port's `Utterance` events of a list of files (``leolani chat --audio``).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

from leolani_cli.dialogue.port import HeardWord, Source, Utterance
from leolani_cli.senses.errors import AudioError, RecogniserError, SenseError
from leolani_cli.senses.hearing.audio import Audio, read_wav
from leolani_cli.senses.hearing.recognition import Recogniser, Transcript, expect, open_recogniser, parse_spec
from leolani_cli.senses.hearing.vad import Speech, speech_segments


@dataclass(frozen=True)
class Heard:
    """A file listened to: what was said, where the speech was, and how long each step took.

    Args:
        file: the file's name.
        transcript: the recogniser's transcript of the speech in the file.
        speech: the stretches of speech that voice activity detection found.
        seconds: how long the audio lasts.
        timings: seconds spent reading, detecting speech and recognising it.
    """

    file: str
    transcript: Transcript
    speech: tuple[Speech, ...]
    seconds: float
    timings: dict[str, float]

    def as_dict(self) -> dict:
        """The plain data of ``leolani listen --json``."""
        t = self.transcript
        return {
            "file": self.file,
            "text": t.text,
            "confidence": t.confidence,
            "recogniser": t.recogniser,
            "words": [{"word": w.text, "confidence": w.confidence, "start": w.start, "end": w.end} for w in t.words],
            "speech": [{"start": round(s.start, 2), "end": round(s.end, 2)} for s in self.speech],
            "audio_seconds": round(self.seconds, 3),
            "timings": {k: round(v, 3) for k, v in self.timings.items()},
            "real_time_factor": round(self.timings["recognise"] / self.seconds, 3) if self.seconds else None,
        }


def speech_of(audio: Audio) -> tuple[Audio, tuple[Speech, ...]]:
    """The audio from the start of its first stretch of speech to the end of its last, and the stretches.

    Raises:
        AudioError: there is no speech in it (silence or noise).
    """
    segments = tuple(speech_segments(audio))
    if not segments:
        raise AudioError(f"no speech heard in {audio.name} (it is silent or holds only noise)")
    return audio.slice(segments[0].start, segments[-1].end), segments


def listen_to_file(path: Path | str, recogniser: Recogniser | str, expected: Iterable[str] = ()) -> Heard:
    """Reads a WAV file, finds its speech and recognises it.

    Args:
        path: the WAV file.
        recogniser: an open recogniser, or a ``NAME[:MODEL]`` spec: then the model is loaded only
            once the file is known to hold speech (loading takes seconds; a bad file is told at once).
        expected: names to expect (``leolani listen --expect NAME``), for a recogniser that takes them.

    Raises:
        AudioError: the file is missing, empty, not WAV, clipped, or holds no speech.
        RecogniserError: the recogniser is unknown, not installed, its model is missing, or it failed.
    """
    timings: dict[str, float] = {}
    if isinstance(recogniser, str):
        parse_spec(recogniser)
    started = time.perf_counter()
    audio = read_wav(path)
    timings["read"] = time.perf_counter() - started
    started = time.perf_counter()
    speech, segments = speech_of(audio)
    timings["detect_speech"] = time.perf_counter() - started
    if isinstance(recogniser, str):
        started = time.perf_counter()
        recogniser = open_recogniser(recogniser)
        timings["load_model"] = time.perf_counter() - started
    expected = list(expected)
    if expected and not expect(recogniser, expected):
        raise RecogniserError(f"{recogniser.name} cannot be told names to expect (--expect needs whisper)")
    started = time.perf_counter()
    transcript = recogniser.transcribe(speech)
    timings["recognise"] = time.perf_counter() - started
    if not transcript.text:
        raise AudioError(f"no words recognised in {audio.name} by {recogniser.name}")
    return Heard(str(path), transcript, segments, audio.seconds, timings)


def heard_utterance(transcript: Transcript, time: datetime | None = None) -> Utterance:
    """The port's event for a transcript: a microphone does not know who spoke, so no track or speaker.

    The words go with it, each with its own confidence, so that the dialogue can tell how sure
    the recogniser is of a name rather than of the sentence's weakest word.
    """
    words = tuple(HeardWord(w.text, w.confidence, w.start, w.end) for w in transcript.words)
    return Utterance(transcript.text, None, None, Source.SPEECH_RECOGNISER, time, transcript.confidence, words)


def audio_turns(files: Iterable[Path | str], recogniser: Recogniser, now: Callable[[], datetime] | None = None,
                on_error: Callable[[SenseError], None] | None = None) -> Iterator[Utterance]:
    """One utterance per audio file, in order: a conversation from files (``leolani chat --audio``).

    Args:
        files: the WAV files, one turn each.
        recogniser: the recogniser (`open_recogniser`).
        now: the time of each utterance (the session's clock); None leaves it to the controller.
        on_error: told of a file that cannot be heard, after which the turns go on; None: the error is raised.

    Raises:
        SenseError: a file cannot be heard and there is no ``on_error``.
    """
    for path in files:
        try:
            heard = listen_to_file(path, recogniser)
        except SenseError as exc:
            if on_error is None:
                raise
            on_error(exc)
            continue
        yield heard_utterance(heard.transcript, now() if now else None)
