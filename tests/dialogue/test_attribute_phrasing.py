"""An attribute named by a noun of its owner ("my favourite colour is green", "my hobby is
chess") is said as one: "Your favourite colour is green", its value as its source said it."""

from __future__ import annotations

from brain_store import open_brain
from leolani_cli.dialogue.ask import ask
from leolani_cli.dialogue.clock import WallClock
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
