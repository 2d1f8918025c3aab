"""One question without a conversation around it (``leolani query``), through the same loop as a chat."""

from __future__ import annotations

from dataclasses import dataclass

from leolani_cli.dialogue.clock import Clock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import Source, Utterance, said
from leolani_cli.dialogue.why import explain


@dataclass(frozen=True)
class Asked:
    """The answer to one question: its lines, the dialogue act it was understood as, and its sources."""

    lines: list[str]
    act: str
    why: dict


def ask(brain, question: str, speaker: str, clock: Clock) -> Asked:
    """Asks the brain one question as ``speaker``, a person known by name and not in view.

    Only a question reaches the controller (a statement would be stored): for anything else the
    lines are empty.
    """
    controller = Controller(brain, clock)
    act = controller.analyse(question, speaker).act
    if not act.is_question:
        return Asked([], act.value, explain(controller))
    actions = Loop(controller).step(Utterance(question, None, speaker, Source.KEYBOARD, clock.now()))
    return Asked(said(actions), act.value, explain(controller))
