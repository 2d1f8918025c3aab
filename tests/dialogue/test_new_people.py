"""How people new to her talk: a name given bare as the answer to "What is your name?", and a
relative named where it is mentioned ("My girlfriend Eva lives in Berlin")."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
from leolani_cli.language.understanding import Context, analyse


def _met(track: str = "t1") -> Controller:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears(track, None, time=datetime(2018, 6, 4, 9)))
    return controller


def _said(controller: Controller, text: str, track: str = "t1") -> list[str]:
    return [a.text for a in controller.handle(Utterance(text, track=track)) if isinstance(a, Say)]


@pytest.mark.parametrize("reply, name", [("Oskar.", "Oskar"), ("Um, Thandiwe.", "Thandiwe"), ("Mei Ling", "Mei Ling")])
def test_a_name_given_bare_when_she_asks_for_it_is_taken(reply: str, name: str) -> None:
    controller = _met()
    assert _said(controller, reply)[0] == f"Nice to meet you {name}. Now I have a new friend."


def test_a_bare_name_written_in_lower_case_is_made_sure_of_first() -> None:
    controller = _met()
    assert _said(controller, "oskar") == ["I hope I am correct and your name is: Oskar."]
    assert _said(controller, "Yes.")[0] == "Nice to meet you Oskar. Now I have a new friend."


def test_what_is_no_name_is_still_asked_for() -> None:
    controller = _met()
    assert _said(controller, "I like it here.") == ["I would like to know who you are first. What is your name?"]


@pytest.mark.parametrize("text, triples", [
    ("My girlfriend Eva lives in Berlin.", [("eva", "live-in", "berlin"), ("nadia", "girlfriend", "eva")]),
    ("I visited my aunt Zofia.", [("nadia", "visit", "zofia"), ("nadia", "aunt", "zofia")]),
    ("Tomas's wife Ilse is a pilot.", [("ilse", "be", "pilot"), ("tomas", "wife", "ilse")]),
    ("My brother plays the oboe.", [("nadia's brother", "play", "oboe")]),  # no name: the brother
])
def test_a_relative_named_where_mentioned_is_that_person_and_the_relation_is_stated(text: str, triples: list) -> None:
    analysis = analyse(text, Context(speaker="nadia"))
    assert [(t.subject.label, t.predicate, t.object.label) for t in analysis.triples] == triples


def test_a_question_about_a_named_relative_is_about_the_person() -> None:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Nadia", "Nadia", time=datetime(2018, 6, 4, 9)))
    _said(controller, "My aunt Zofia lives in Gdansk.", track="Nadia")
    assert _said(controller, "Where does my aunt live?", track="Nadia") == ["Zofia lives in Gdansk, Nadia said."]


def test_a_place_said_in_common_words_is_no_name_and_a_place_name_stays_one() -> None:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Nadia", "Nadia", time=datetime(2018, 6, 4, 9)))
    _said(controller, "I study chemistry at the college.", track="Nadia")
    _said(controller, "My uncle works at the library.", track="Nadia")
    _said(controller, "I am from Chile.", track="Nadia")
    # what one studies and where are two claims (session 9): "the college" is still no name
    assert _said(controller, "What do I study?", track="Nadia") == ["You study chemistry, you said."]
    assert _said(controller, "Where do I study?", track="Nadia") == ["You study at the college, you said."]
    assert _said(controller, "Where does my uncle work?", track="Nadia") == ["Your uncle works at the library, you said."]
    assert _said(controller, "Where am I from?", track="Nadia") == ["You are from Chile, you said."]


def test_who_she_knows_is_her_friends_and_no_one_from_a_place_is_said_so() -> None:
    controller = _met()
    _said(controller, "Oskar.")
    assert _said(controller, "Who do you know?") == ["You are my only friend."]
    assert _said(controller, "Do you know anyone from Tromso?") == ["I do not know anyone from Tromso."]


def test_having_seen_nothing_she_says_so_without_a_kind() -> None:
    controller = _met()
    _said(controller, "Oskar.")
    assert _said(controller, "What can you see?") == ["I have not seen anything yet."]
