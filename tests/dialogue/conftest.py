"""Fixtures of the dialogue tests."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Utterance, said


@pytest.fixture
def talk():
    """A conversation with Noa, who has just been seen, on a fresh brain: ``talk(*lines)`` says
    each line in turn and gives what she said back to each."""
    brain = open_brain("memory:")
    controller = Controller(brain, TranscriptClock(datetime(2019, 3, 4, 10)))
    controller.handle(FaceAppears("t1", "Noa"))

    def say(*lines: str) -> list[list[str]]:
        return [said(controller.handle(Utterance(line, track="t1"))) for line in lines]

    yield say
    brain.close()
