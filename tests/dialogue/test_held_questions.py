"""A wh-question about what someone thinks or said ("Where does Anna think Bram lives?"): answered
from that person's own mention, with their perspective, whatever others said; as "Does Anna think
that …?" is."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
from leolani_cli.language.understanding import Context, analyse


def _said(controller: Controller, text: str) -> list[str]:
    return [a.text for a in controller.handle(Utterance(text, track="t1")) if isinstance(a, Say)]


@pytest.fixture
def controller() -> Controller:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("t1", None, time=datetime(2018, 6, 4, 9)))
    for line in ["My name is Joris.", "Femke thinks that Karel works in Gouda.", "Karel works in Delft."]:
        _said(controller, line)
    return controller


@pytest.mark.parametrize("text, holder, triple", [
    ("Where does Femke think Karel works?", "femke", ("karel", "work", "?")),
    ("Where does Femke believe that Karel works?", "femke", ("karel", "work", "?")),
    ("Who does Femke think works in Gouda?", "femke", ("?", "work-in", "gouda")),
    ("Where did Femke say Karel worked?", "femke", ("karel", "work", "?")),
    ("Where do you think Karel works?", None, ("karel", "work", "?")),  # hers: what she knows
])
def test_the_question_in_a_clause_after_think_or_say_is_asked_of_the_thinker(text, holder, triple) -> None:
    analysis = analyse(text, Context(speaker="joris"))
    assert analysis.holder == holder
    assert [(t.subject.text, t.predicate, t.object.text) for t in analysis.triples] == [triple]


def test_what_someone_thinks_is_answered_from_their_own_mention(controller) -> None:
    femke = ["Femke thinks that Karel works in Gouda, but she is not sure."]
    assert _said(controller, "Where does Femke think Karel works?") == femke
    assert _said(controller, "Who does Femke think works in Gouda?") == femke
    assert _said(controller, "Where do I think Karel works?") == ["Karel works in Delft, you said."]
    assert _said(controller, "Where does Ans think Karel works?") == ["Ans did not tell me where Karel works."]


def test_a_passive_relation_is_said_with_its_be_and_an_asked_element_inside_an_object_is_not_said() -> None:
    controller = Controller(open_brain("memory:"), WallClock())
    controller.handle(FaceAppears("t1", None, time=datetime(2018, 6, 4, 9)))
    _said(controller, "My name is Joris.")
    _said(controller, "Femke is married to Karel.")
    assert _said(controller, "Who is Femke married to?") == ["Femke is married to Karel, Joris said."]
    assert _said(controller, "What do I cook dinner for?") == ["I don't know what you cook dinner for."]
