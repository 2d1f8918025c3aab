"""Fixtures of the speech tests: the WAV files in data/, and the real recognisers loaded once."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from leolani_cli.senses.hearing.audio import RATE, Audio, read_wav

DATA = Path(__file__).parent / "data"
SELENE = DATA / "my-name-is-selene.wav"
YES = DATA / "yes-that-is-my-name.wav"
MEXICO = DATA / "i-am-from-mexico.wav"


@pytest.fixture(scope="session")
def whisper_model():
    from leolani_cli.senses.hearing.recognition import open_recogniser

    return open_recogniser("whisper")


@pytest.fixture
def whisper(whisper_model):
    """The default recogniser, loaded once, expecting no names: what one test tells it, the next does not hear."""
    whisper_model.hints = ()
    yield whisper_model
    whisper_model.hints = ()


@pytest.fixture(scope="session")
def vosk_ko():
    from leolani_cli.senses.hearing.recognition import open_recogniser

    return open_recogniser("vosk:ko")


def joined(*parts: Path | float) -> Audio:
    """Audio files and pauses (seconds of silence) one after another, as one recording."""
    pieces = [read_wav(p).samples if isinstance(p, Path) else np.zeros(int(p * RATE), np.float32) for p in parts]
    return Audio(np.concatenate(pieces), "joined")


def _contractions() -> dict[str, str]:
    import tomllib

    with (Path(__file__).parents[2] / "grammars" / "en" / "lexicon.toml").open("rb") as f:
        return tomllib.load(f)["contractions"]


CONTRACTIONS = _contractions()


def words(text: str) -> list[str]:
    """A transcript's words as she reads them: without case or punctuation, the grammar's
    contractions expanded ("I'm from Mexico" is "i am from mexico", as Whisper may write either)."""
    kept = "".join(c for c in text.casefold().replace("\u2019", "'") if c.isalnum() or c.isspace() or c == "'")
    return [part for word in kept.split() for part in CONTRACTIONS.get(word, word).replace("'", "").split()]
