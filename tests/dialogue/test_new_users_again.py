"""Conversations as new users have them, again (session 9, second pass): groups that "they" and
"their" stand for, a relative and its name as one, counted and named relatives together, numbers
in words, when and how a thing is done, who bears a name."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Utterance, said


@pytest.fixture
def talk():
    brain = open_brain("memory:")
    controller = Controller(brain, TranscriptClock(datetime(2019, 3, 4, 10)))
    controller.handle(FaceAppears("t1", "Noa"))

    def say(*lines: str) -> list[list[str]]:
        return [said(controller.handle(Utterance(line, track="t1"))) for line in lines]

    yield say
    brain.close()


# --- numbers in words, any size ----------------------------------------------------------------

@pytest.mark.parametrize("line, told, asked", [
    ("Brannock is sixty.", "Brannock is 60 years old.", "Brannock is 60 years old, Noa said."),
    ("Brannock is eighty-four years old.", "Brannock is 84 years old.", "Brannock is 84 years old, Noa said."),
])
def test_an_age_in_words_above_twelve_is_an_age(talk, line, told, asked):
    [said_back, how_old] = talk(line, "How old is Brannock?")
    assert said_back == [f"You told me that {told}"]
    assert how_old == [asked]


# --- who bears a name ---------------------------------------------------------------------------

@pytest.mark.parametrize("question", ["Who is called Pipkin?", "Who is named Pipkin?"])
def test_who_bears_a_name_is_asked_of_the_name(talk, question):
    [_, asked] = talk("My parrot is called Pipkin.", question)
    assert asked == ["Your parrot's name is Pipkin, you said."]


def test_a_name_nobody_bears_is_said_unknown_as_a_name(talk):
    [asked] = talk("Who is called Pipkin?")
    assert asked == ["I don't know who is called Pipkin."]


def test_what_a_relative_is_called_still_asks_its_name(talk):
    [_, asked] = talk("My parrot is called Pipkin.", "What is my parrot called?")
    assert asked == ["Your parrot's name is Pipkin, you said."]
