"""A new person who says their name and more in one turn ("Hello, my name is Tariq and I am from
Amman"): met, and the rest heard, not "I would like to know who you are first" for ever after."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
from leolani_cli.language.understanding import Context, analyse, introduction_within


@pytest.mark.parametrize("text, within", [
    ("Hello, my name is Tariq and I am from Amman.", ("Tariq", "I am from Amman.")),
    ("Hi, I am Kim, I live in Busan and I like tea.", ("Kim", "I live in Busan. I like tea.")),
    ("I like tea and my name is Bo.", ("Bo", "I like tea.")),
    ("Hi! I am Sofia.", ("Sofia", "")),
    ("My name is Tariq.", None),
    ("I live in Busan and I like tea.", None),
])
def test_the_name_in_a_turn_that_says_more_is_found(text: str, within) -> None:
    assert introduction_within(text, Context()) == within


def _said(controller: Controller, text: str) -> list[str]:
    return [a.text for a in controller.handle(Utterance(text, track="t1")) if isinstance(a, Say)]


def test_met_and_told_in_one_turn() -> None:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("t1", None, time=datetime(2018, 6, 4, 9)))
    said = _said(controller, "Hello, my name is Tariq and I am from Amman.")
    assert said[0] == "Nice to meet you Tariq. Now I have a new friend."
    assert "Where are you from?" not in said  # she was just told
    assert _said(controller, "Where am I from?") == ["You are from Amman, you said."]


def test_where_one_works_in_a_role_is_a_claim_of_its_own() -> None:
    analysis = analyse("I work as a nurse at the city hospital.", Context(speaker="tariq"))
    assert [(t.subject.text, t.predicate, t.object.text) for t in analysis.triples] == [
        ("tariq", "work-as", "nurse"), ("tariq", "work-at", "the-city-hospital")]


def test_who_someone_is_says_whose_relative_they_are_and_what_they_are() -> None:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("t1", None, time=datetime(2018, 6, 4, 9)))
    _said(controller, "My name is Tariq.")
    _said(controller, "My wife Lina is a pharmacist.")
    assert _said(controller, "Who is Lina?") == ["Lina is your wife, you said.", "Lina is a pharmacist, Tariq said."]
