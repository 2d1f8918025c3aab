"""What was so once ("I lived in Rome", "I used to live in Paris") beside what is so now ("I live
in Berlin"): no change of mind, no conflict, and a question in the present or the past is answered
in its tense."""

from __future__ import annotations

from datetime import datetime

from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance


def _said(controller: Controller, text: str) -> list[str]:
    return [a.text for a in controller.handle(Utterance(text, track="t1")) if isinstance(a, Say)]


def _talking() -> Controller:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("t1", None, time=datetime(2018, 6, 4, 9)))
    _said(controller, "My name is Aurelio.")
    return controller


def test_what_was_so_once_is_no_change_of_mind_and_is_asked_in_its_tense() -> None:
    controller = _talking()
    assert _said(controller, "I live in Turin.") == []
    assert _said(controller, "I lived in Lyon.") == []
    assert _said(controller, "I used to live in Porto.") == []
    assert _said(controller, "Where do I live?") == ["You live in Turin, you said."]
    assert sorted(_said(controller, "Where did I live?")) == ["You lived in Lyon, you said.",
                                                              "You lived in Porto, you said."]


def test_a_second_value_in_the_same_tense_is_still_a_change_of_mind() -> None:
    controller = _talking()
    _said(controller, "I live in Turin.")
    assert _said(controller, "I live in Milan.") == [
        "You told me before that you live in Turin. Is it true that you live in Milan now?"]
    other = _talking()
    _said(other, "I was born in Quito.")
    assert any("Quito" in line and "Cuenca" in line for line in _said(other, "I was born in Cuenca."))
