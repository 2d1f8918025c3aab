"""Things people name where they mention them ("My parrot Kiwi talks", "I have a goat called
Bella"), and clauses joined by a comma alone: what new users say, and what a question about it
later asks ("What does my parrot like?")."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
from leolani_cli.language.understanding import Context, analyse


def _talking(name: str = "Ilse") -> Controller:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("t1", None, time=datetime(2018, 6, 4, 9)))
    controller.handle(Utterance(f"My name is {name}.", track="t1"))
    return controller


def _said(controller: Controller, text: str) -> list[str]:
    return [a.text for a in controller.handle(Utterance(text, track="t1")) if isinstance(a, Say)]


def _triples(text: str) -> list[tuple[str, str, str]]:
    return [(t.subject.label, t.predicate, t.object.label) for t in analyse(text, Context(speaker="ilse")).triples]


@pytest.mark.parametrize("text, triples", [
    ("I have a goat called Bella.", [("ilse", "have", "goat"), ("ilse's goat", "name", "bella")]),
    ("Kofi owns a red boat named Wave.", [("kofi", "own", "red boat"), ("kofi's red boat", "name", "wave")]),
    ("My parrot Kiwi talks a lot.", [("kiwi", "talk", ""), ("ilse's parrot", "name", "kiwi")]),
    ("I feed my horse Storm every morning.", [("ilse", "feed", "storm"), ("ilse's horse", "name", "storm")]),
])
def test_a_thing_named_where_it_is_mentioned_is_the_thing_so_called(text: str, triples: list) -> None:
    assert _triples(text) == triples


@pytest.mark.parametrize("text", ["I have two goats called Bella and Nora.", "My goat food is cheap.",
                                  "I have a sister called Nora."])
def test_no_thing_is_named_by_a_plural_a_common_word_or_a_relative(text: str) -> None:
    assert not any(p == "name" and s.endswith("goat") for s, p, _ in _triples(text))


def test_a_question_about_the_thing_by_its_description_is_answered_about_the_one_so_called() -> None:
    controller = _talking()
    _said(controller, "My parrot Kiwi likes grapes.")
    assert _said(controller, "What does my parrot like?") == ["Kiwi likes grapes, Ilse said."]
    assert _said(controller, "Does my parrot like grapes?") == ["Yes, Kiwi likes grapes, Ilse said."]
    assert _said(controller, "What is my parrot's name?") == ["Your parrot's name is Kiwi, you said."]
    _said(controller, "I have a goat called Bella.")
    _said(controller, "Bella eats hay.")
    assert _said(controller, "What does my goat eat?") == ["Bella eats hay, Ilse said."]
    assert _said(controller, "Do I have a goat?") == ["Yes, you have a goat, you said."]


def test_a_relative_known_by_name_only_is_the_one_so_called() -> None:
    controller = _talking()
    _said(controller, "My brother is called Jonas.")
    _said(controller, "Jonas lives in Ghent.")
    assert _said(controller, "Where does my brother live?") == ["Jonas lives in Ghent, Ilse said."]


def test_clauses_joined_by_a_comma_are_each_remembered() -> None:
    controller = _talking()
    _said(controller, "I work as a pilot, my brother is a dentist.")
    assert _said(controller, "What is my job?") == ["You work as a pilot, you said."]
    assert _said(controller, "What does my brother do?") == ["Your brother is a dentist, you said."]


def test_what_she_does_not_know_of_what_someone_has_is_said_of_that_one_thing() -> None:
    controller = _talking()
    assert _said(controller, "What does my hamster eat?") == ["I don't know what your hamster eats."]
    assert _said(controller, "Where does my sister live?") == ["I don't know where your sister lives."]
    assert _said(controller, "What does Pieter's dog like?") == ["I don't know what Pieter's dog likes."]


def test_who_one_lives_or_plays_with_is_remembered_and_asked_for() -> None:
    controller = _talking()
    _said(controller, "I live in Lyon with my husband and two kids.")
    assert _said(controller, "Where do I live?") == ["You live in Lyon, you said."]
    assert _said(controller, "Who do I live with?") == ["You live with your husband, you said.",
                                                         "You live with two kids, you said."]
    _said(controller, "We have a boat.")
    assert _said(controller, "Do I have a boat?") == ["Yes, you have a boat, you said."]
    _said(controller, "I play chess with my father.")
    assert _said(controller, "Who do I play chess with?") == ["You play with your father, you said."]


def test_a_relative_named_by_their_name_is_that_relative() -> None:
    controller = _talking()
    _said(controller, "My husband's name is Bram.")
    assert _said(controller, "Who is Bram?") == ["Bram is your husband, you said."]
    assert _said(controller, "Tell me about Bram.") == ["Bram is your husband, you said."]
    assert _said(controller, "What is my husband's name?") == ["Your husband's name is Bram, you said."]


def test_a_number_of_things_is_said_in_the_plural() -> None:
    controller = _talking()
    _said(controller, "I have three goats.")
    assert "You told me that you have three goats." in _said(controller, "What do you know about me?")


def test_a_relative_of_two_words_is_said_as_one() -> None:
    controller = _talking()
    assert _said(controller, "My best friend is called Omar.") == ["You told me that your best friend's name is Omar."]
    assert _said(controller, "Who is my best friend?") == ["Your best friend is Omar, you said."]


def test_one_of_a_count_is_said_in_the_singular() -> None:
    controller = _talking("Kim")
    _said(controller, "I am from Seoul.")
    assert _said(controller, "How many people from Seoul do you know?") == ["I know of one person: Kim."]


@pytest.mark.parametrize("text, triples", [
    ("I have two sisters, Ana and Eva.", [("ilse", "have", "two sister"), ("ilse", "sister", "ana"), ("ilse", "sister", "eva")]),
    ("I have a son, Pim.", [("ilse", "have", "son"), ("ilse", "son", "pim")]),
    ("I have two goats, Bella and Nora.", [("ilse", "have", "two goat"), ("ilse", "have", "bella"), ("ilse", "have", "nora")]),
])
def test_the_names_after_relatives_someone_has_are_those_relatives(text: str, triples: list) -> None:
    assert _triples(text) == triples


def test_a_question_about_relatives_is_answered_about_each_of_them() -> None:
    controller = _talking()
    _said(controller, "I have two sisters, Ana and Eva.")
    assert _said(controller, "Who are my sisters?") == ["Your sisters are Ana and Eva, you said."]
    assert _said(controller, "How many sisters do I have?") == ["You have two sisters, you said."]
    _said(controller, "Ana lives in Graz and Eva lives in Linz.")
    assert sorted(_said(controller, "Where do my sisters live?")) == ["Ana lives in Graz, Ilse said.",
                                                                        "Eva lives in Linz, Ilse said."]
    assert _said(controller, "Is Ana my sister?") == ["Yes, Ana is your sister, you said."]


@pytest.mark.parametrize("text, triples", [
    ("My husband is Italian.", [("ilse's husband", "be", "italian")]),
    ("My sister is tall.", [("ilse's sister", "be", "tall")]),
    ("My sister is Pua.", [("ilse", "sister", "pua")]),
])
def test_a_relative_said_to_be_an_adjective_is_described_not_named(text: str, triples: list) -> None:
    assert _triples(text) == triples


def test_he_or_she_after_a_relative_is_that_relative() -> None:
    controller = _talking()
    _said(controller, "My husband is Italian.")
    assert _said(controller, "He works at a bakery.") == ["You told me that your husband works at a bakery."]
    assert _said(controller, "Where does my husband work?") == ["Your husband works at a bakery, you said."]
    _said(controller, "My mother lives in Ghent.")
    assert _said(controller, "She loves tulips.") == ["You told me that your mother loves tulips."]


def test_do_you_remember_my_name_is_answered_with_it() -> None:
    controller = _talking("Greta")
    assert _said(controller, "Do you remember my name?") == ["Your name is Greta."]


@pytest.mark.parametrize("text, reply", [
    ("I am sad today.", ["I am sorry that you are sad.", "I am sorry to hear that you are sad."]),
    ("I am really happy!", ["I am glad that you are happy."]),
    ("I am furious.", ["I am sorry that you are furious.", "I am sorry to hear that you are furious."]),
])
def test_she_is_sorry_or_glad_when_someone_says_how_they_feel(text: str, reply: list) -> None:
    controller = _talking()
    said = _said(controller, text)
    assert len(said) == 1 and said[0] in reply


def test_she_says_nothing_of_a_feeling_denied_or_someone_elses() -> None:
    controller = _talking()
    assert _said(controller, "I am not happy.") == []
    assert "sorry" not in " ".join(_said(controller, "My sister is sad."))


def test_someone_known_by_name_and_by_description_is_one_person() -> None:
    controller = _talking("Chidi")
    _said(controller, "I have a daughter called Amara.")
    _said(controller, "She is five years old.")
    assert _said(controller, "How old is Amara?") == ["Your daughter is 5 years old, you said."]  # an age as people say it (session 9)
    _said(controller, "Amara likes drawing.")
    assert _said(controller, "What does my daughter like?") == ["Amara likes drawing, Chidi said."]


def test_relatives_keep_their_number() -> None:
    controller = _talking("Chidi")
    assert _said(controller, "My parents live in Lagos.") == ["You told me that your parents live in Lagos."]
    assert _said(controller, "Where do my parents live?") == ["Your parents live in Lagos, you said."]
