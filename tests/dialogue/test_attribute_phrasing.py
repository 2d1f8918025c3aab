"""An attribute named by a noun of its owner ("my favourite colour is green", "my hobby is
chess") is said as one: "Your favourite colour is green", its value as its source said it."""

from __future__ import annotations

from datetime import datetime

from brain_store import open_brain
from leolani_cli.dialogue.ask import ask
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
from tests.brain.helpers import say


def test_an_attribute_of_the_listener_or_of_another_is_said_with_its_owner_and_is():
    brain = open_brain("memory:")
    say(brain, "Noa", "Noa", "favourite-season", "autumn", second=1, text="My favourite season is autumn.")
    say(brain, "Noa", "Ilan", "favourite-dish", "shakshuka", second=2, text="Ilan's favourite dish is shakshuka.")
    say(brain, "Noa", "Noa", "hobby", "pottery", second=3, text="My hobby is pottery.")

    def lines(question: str) -> list[str]:
        return ask(brain, question, "Noa", WallClock()).lines

    assert lines("What is my favourite season?") == ["Your favourite season is autumn, you said."]
    assert lines("What is Ilan's favourite dish?") == ["Ilan's favourite dish is shakshuka, Noa said."]
    assert lines("Is my favourite season autumn?") == ["Yes, your favourite season is autumn, you said."]
    assert lines("What is my hobby?") == ["Your hobby is pottery, you said."]


def test_the_attribute_of_an_owned_thing_or_person_is_said_through_its_owner():
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Noa", "Noa", time=datetime(2018, 6, 4, 9)))
    said = [a.text for a in controller.handle(Utterance("My husband is called Ilan.", "Noa")) if isinstance(a, Say)]
    assert "your husband's name is Ilan" in " ".join(said)
    said = [a.text for a in controller.handle(Utterance("What is the name of my husband?", "Noa")) if isinstance(a, Say)]
    assert said and said[0].startswith("Your husband's name is Ilan")


def test_a_reaction_says_the_object_with_the_article_it_was_said_with():
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Noa", "Noa", time=datetime(2018, 6, 4, 9)))
    said = [a.text for a in controller.handle(Utterance("I think Ilan works at a bakery.", "Noa")) if isinstance(a, Say)]
    assert said == ["You think that Ilan works at a bakery, but you are not sure."]


def test_the_relative_she_asks_the_name_of_is_a_common_noun_in_a_list_too():
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Noa", "Noa", time=datetime(2018, 6, 4, 9)))
    for told, relative in (("I have three cousins and an uncle.", "uncle"), ("I have two brothers and a sister.", "sister")):
        said = [a.text for a in controller.handle(Utterance(told, "Noa")) if isinstance(a, Say)]
        assert said == [f"What is your {relative}'s name?"]


def test_several_values_of_one_attribute_from_one_source_are_one_line_and_no_change_of_mind():
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Noa", "Noa", time=datetime(2018, 6, 4, 9)))
    told = [a.text for a in controller.handle(Utterance("My daughters are called Yael and Maya.", "Noa")) if isinstance(a, Say)]
    assert not any("now?" in line for line in told)  # one sentence, not a change of mind
    said = [a.text for a in controller.handle(Utterance("What are my daughters' names?", "Noa")) if isinstance(a, Say)]
    assert said == ["Your daughters' names are Yael and Maya, you said."]
