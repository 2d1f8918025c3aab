"""Speech recognisers behind one interface, chosen by name: ``--asr NAME[:MODEL]``.

Every recogniser, the default too, lives in `recognisers/` and is registered here by the module
that holds it, imported only when it is chosen: their libraries are large, and importing Vosk
before NAOqi's ``qi`` in one process aborts it, so nothing imports Vosk unless Vosk is asked for.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Protocol

from leolani_cli.senses.errors import RecogniserError
from leolani_cli.senses.hearing.audio import Audio

DEFAULT_RECOGNISER = "whisper"

# name -> "module:class"; the class is built with the MODEL part of the spec (None when not given).
RECOGNISERS: dict[str, str] = {
    "whisper": "leolani_cli.senses.hearing.recognisers.whisper:WhisperRecogniser",
    "vosk": "leolani_cli.senses.hearing.recognisers.vosk:VoskRecogniser",
}


@dataclass(frozen=True)
class Word:
    """One recognised word with the recogniser's confidence in it (0 to 1) and its times in seconds."""

    text: str
    confidence: float
    start: float
    end: float


@dataclass(frozen=True)
class Transcript:
    """What a recogniser heard in one utterance.

    Args:
        text: the words, as the recogniser writes them.
        confidence: the recogniser's confidence in the text as a whole (0 to 1); see `text_confidence`.
        words: the words with their own confidence, where the recogniser gives them.
        recogniser: which recogniser and model heard it (``whisper:tiny.en``).
    """

    text: str
    confidence: float
    words: tuple[Word, ...] = field(default=())
    recogniser: str = ""


class Recogniser(Protocol):
    """A speech recogniser: one utterance of 16 kHz mono audio in, its transcript out."""

    name: str

    def transcribe(self, audio: Audio) -> Transcript:
        """What was said in the audio (an empty text when no words were recognised).

        Raises:
            RecogniserError: the recogniser failed on this audio.
        """
        ...


def expect(recogniser: Recogniser, words: Iterable[str]) -> bool:
    """Tells a recogniser words to expect (the names she knows), where it takes any.

    Returns:
        True when the recogniser took them; False when it has no way to (Vosk's models have a
        fixed vocabulary).
    """
    method = getattr(recogniser, "expect", None)
    if method is None:
        return False
    method(list(words))
    return True


def text_confidence(word_confidences: list[float], fallback: float) -> float:
    """The confidence in a text: that of its least certain word.

    A sentence is only as right as its weakest word, and the word a recogniser is least sure of is
    most often a name, the word the dialogue must not get wrong ("I hope I am correct and your name
    is: Selene."). Without words, the recogniser's own score for the text is used.
    """
    return round(min(word_confidences), 3) if word_confidences else round(fallback, 3)


def parse_spec(spec: str) -> tuple[str, str | None]:
    """``NAME[:MODEL]`` as the name and the model (None when not given).

    Raises:
        RecogniserError: an empty or unknown name.
    """
    name, _, model = spec.strip().partition(":")
    name = name.strip().lower()
    if name not in RECOGNISERS:
        known = ", ".join(sorted(RECOGNISERS))
        raise RecogniserError(f"unknown speech recogniser {spec.strip()!r}: choose one of {known} (NAME[:MODEL])")
    return name, (model.strip() or None)


def open_recogniser(spec: str = DEFAULT_RECOGNISER) -> Recogniser:
    """The recogniser a spec names, with its model loaded.

    Args:
        spec: ``NAME[:MODEL]``, e.g. ``whisper``, ``whisper:/models/small.en``, ``vosk:/models/vosk-en``.

    Raises:
        RecogniserError: the name is unknown, its package is not installed, or its model is missing.
    """
    name, model = parse_spec(spec)
    module_name, _, class_name = RECOGNISERS[name].partition(":")
    module = importlib.import_module(module_name)
    return getattr(module, class_name)(model)


def require(package: str, module: str, recogniser: str):
    """Imports a recogniser's library, or says which package to install.

    Raises:
        RecogniserError: the library is not installed.
    """
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise RecogniserError(f"the {recogniser} recogniser needs the {package} package, which is not installed "
                              f"(pip install 'leolani[speech]'): {exc}") from None
