"""Her own facts are in the brain and answered from it like any other claim (issue 9, point 2)."""

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.identity import load_self, self_facts
from leolani_cli.dialogue.port import FaceAppears, Utterance, said
from grammars import language_dir


@pytest.fixture
def brain():
    b = open_brain("memory:")
    yield b
    b.close()


def _talk(controller: Controller, *lines: str, speaker: str = "Lenka") -> list[list[str]]:
    controller.handle(FaceAppears("t1", speaker))
    return [said(controller.handle(Utterance(line, track="t1"))) for line in lines]


def _controller(brain) -> Controller:
    return Controller(brain, TranscriptClock(datetime(2018, 5, 12, 10)))


def test_a_new_brain_holds_her_facts_and_she_answers_from_it(brain):
    controller = _controller(brain)
    [answer] = brain.answer("leolani", "be-from", None)
    assert [m.source_kind for m in answer.mentions] == ["self"]
    replies = _talk(controller, "Where are you from?", "Are you a robot?", "Who made you?", "Are you a penguin?")
    assert replies[0] == ["I am from Amsterdam."]
    assert replies[1] == ["Yes, I am a robot."]
    assert "made me" in replies[2][0] and "said" not in replies[2][0]
    assert replies[3] == ["No, I am not a penguin, I am a robot."]


def test_the_answer_follows_the_data_file_through_the_brain(brain, tmp_path):
    copy = tmp_path / "self.toml"
    copy.write_text((language_dir("en") / "self.toml").read_text().replace("Amsterdam", "Utrecht"))
    helper = open_brain("memory:")
    entity = _controller(helper).voice.entity
    brain.know_self(self_facts(load_self("leolani", copy), entity))
    helper.close()
    assert _talk(_controller(brain), "Where are you from?") == [["I am from Utrecht."]]


def test_seeded_once_a_second_session_adds_nothing(tmp_path):
    location = str(tmp_path / "brain")
    with open_brain(location) as b:
        _controller(b)
        quads = b.backend.count()
    with open_brain(location) as b:
        _controller(b)
        assert b.backend.count() == quads
        assert len(b.answer("leolani", "be-from", None)) == 1


def test_her_facts_are_not_something_she_was_told(brain):
    controller = _controller(brain)
    replies = _talk(controller, "How many things do you know?", "Who have you talked to?")
    # the one thing she was told (by her face recogniser): that she sees Lenka; her own facts,
    # although in the brain, are not counted
    assert replies[0] == ["I know 1 thing."]
    assert len([a for a in brain.answer("leolani", None, None) if a.mentions[0].source_kind == "self"]) == 4  # be, be-from, like, enjoy
    assert "Lenka" in replies[1][0] or "you" in replies[1][0]


def test_a_person_contradicting_her_own_fact_is_a_conflict_voiced_like_any_other(brain):
    controller = _controller(brain)
    told, asked = _talk(controller, "You are from Paris.", "Where are you from?")
    assert told == ["I am surprised.", "I am from Amsterdam.", "I am from Paris, says Lenka."]
    assert sorted(asked) == ["I am from Amsterdam.", "I am from Paris, you said."] or \
        sorted(asked) == ["I am from Amsterdam.", "I am from Paris, Lenka said."]
