"""Opposite feelings from different sources are a conflict, voiced as the paper's appendix voices
one ("I am surprised. Paul likes skiing, says Lena. Paul hates skiing, says Paul."), and a
question about the feeling answers with both."""

from __future__ import annotations

from datetime import datetime

from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, FaceLeaves, Say, Utterance


def _said(controller: Controller, text: str, who: str) -> list[str]:
    return [a.text for a in controller.handle(Utterance(text, track=who)) if isinstance(a, Say)]


def test_an_opposite_feeling_told_by_another_is_a_conflict_and_a_question_hears_both():
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Oona", "Oona", time=datetime(2018, 6, 4, 9)))
    _said(controller, "Teemu loves sauna.", "Oona")
    controller.handle(FaceLeaves("Oona", time=datetime(2018, 6, 4, 9, 5)))
    controller.handle(FaceAppears("Teemu", "Teemu", time=datetime(2018, 6, 4, 9, 10)))
    assert _said(controller, "I detest sauna.", "Teemu") == [
        "I am surprised.", "Teemu loves sauna, says Oona.", "Teemu detests sauna, says Teemu."]
    assert _said(controller, "Do I love sauna?", "Teemu") == [
        "I am surprised.", "You love sauna, Oona said.", "You detest sauna, you said."]


def test_the_same_feeling_from_another_is_no_conflict():
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("Oona", "Oona", time=datetime(2018, 6, 4, 9)))
    _said(controller, "Teemu loves sauna.", "Oona")
    assert "I am surprised." not in _said(controller, "Aino loves sauna.", "Oona")
