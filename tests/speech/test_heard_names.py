"""A heard name is as certain as its own words: per-word confidences reach the dialogue."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.heard import name_confidence, name_words
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import FaceAppears, HeardWord, LearnName, Source, Utterance, said
from leolani_cli.senses.hearing.listening import audio_turns

from tests.speech.conftest import SELENE

CONFIRM = "I hope I am correct and your name is: {}."


def heard(*pairs: tuple[str, float]) -> tuple[HeardWord, ...]:
    return tuple(HeardWord(text, confidence) for text, confidence in pairs)


def spoken(words: tuple[HeardWord, ...]) -> Utterance:
    # The utterance's confidence is its weakest word's, as the recognisers give it.
    return Utterance(" ".join(w.text for w in words), source=Source.SPEECH_RECOGNISER,
                     confidence=min(w.confidence for w in words), words=words)


def test_the_words_of_a_name_are_found_with_the_punctuation_a_recogniser_writes():
    words = heard(("My", 0.9), ("name", 0.95), ("is", 0.97), ("Anna", 0.4), ("Maria.", 0.8))
    assert [w.text for w in name_words(words, "Anna Maria")] == ["Anna", "Maria."]
    assert [w.text for w in name_words(heard(("I", 0.9), ("am", 0.9), ("Anna-Maria", 0.5)), "Anna Maria")] == \
        ["Anna-Maria"]
    assert name_words(words, "Selene") == ()
    assert name_confidence(spoken(words), "Anna Maria") == 0.4
    # Typed text has no heard words: the utterance's own confidence stands for the name's.
    assert name_confidence(Utterance("My name is Ann.", confidence=0.5), "Ann") == 0.5


@pytest.fixture
def loop():
    brain = open_brain("memory:")
    loop = Loop(Controller(brain, TranscriptClock(datetime(2018, 5, 12, 10))))
    loop.step(FaceAppears("t1"))
    yield loop
    brain.close()


def test_a_sure_name_in_a_sentence_with_an_unsure_word_is_learned_without_asking(loop):
    # "my" was hard to hear, "Ana" was not: the sentence's weakest word is not the name.
    actions = loop.step(spoken(heard(("My", 0.3), ("name", 0.9), ("is", 0.95), ("Ana.", 0.92))))
    assert LearnName("t1", "Ana") in actions
    assert CONFIRM.format("Ana") not in said(actions)


def test_an_unsure_name_is_confirmed_before_it_is_learned(loop):
    actions = loop.step(spoken(heard(("My", 0.95), ("name", 0.96), ("is", 0.97), ("Ana.", 0.35))))
    assert said(actions) == [CONFIRM.format("Ana")]
    assert not [a for a in actions if isinstance(a, LearnName)]
    confirmed = loop.step(spoken(heard(("Yes,", 0.9), ("that", 0.9), ("is", 0.9), ("my", 0.9), ("name.", 0.9))))
    assert LearnName("t1", "Ana") in confirmed


def test_the_words_heard_in_an_audio_file_reach_the_dialogue_with_their_confidences(whisper):
    (utterance,) = audio_turns([SELENE], whisper)
    assert [w.text.strip(".").casefold() for w in utterance.words] == ["my", "name", "is", "selene"]
    assert all(0 < w.confidence <= 1 and w.start is not None and w.end >= w.start for w in utterance.words)
    assert utterance.confidence == min(w.confidence for w in utterance.words)
    assert name_confidence(utterance, "Selene") == utterance.words[-1].confidence
