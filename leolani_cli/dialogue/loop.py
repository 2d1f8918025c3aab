"""The run loop: events from any source into the controller, its actions out to every sink.

Chat, replay and ``leolani query`` run it with a keyboard or a transcript as the source; a camera,
a microphone or a robot are further sources of the same loop, and a terminal, a speaker, a face
store or a robot's motors are its sinks.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence

from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import Action, ActionSink, Event


class Loop:
    """Feeds events to one controller and hands each action to every sink.

    Args:
        controller: the dialogue controller.
        sinks: what carries out the actions, in order (each ignores what it cannot do).
    """

    def __init__(self, controller: Controller, sinks: Sequence[ActionSink] = ()) -> None:
        self.controller = controller
        self.sinks = list(sinks)

    def step(self, event: Event) -> list[Action]:
        """One event through the controller; returns its actions after every sink has had them."""
        actions = self.controller.handle(event)
        for action in actions:
            for sink in self.sinks:
                sink.act(action)
        return actions

    def run(self, events: Iterable[Event]) -> Iterator[tuple[Event, list[Action]]]:
        """Every event of a source in turn, with the actions it called for."""
        for event in events:
            yield event, self.step(event)
