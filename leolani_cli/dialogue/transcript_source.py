"""A transcript as an event source: its input lines become the port's events, its directives set up the world.

Chat and replay both feed transcript lines through `TranscriptSource.feed`, so a transcript
replayed and the same lines piped into ``leolani chat`` give the same replies. A transcript's
NAME is the face track of that person (and the person who really speaks); `NamedFaces` plays the
face recogniser that knows the faces enrolled so far.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from leolani_cli.dialogue.clock import SettableClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.faces import NamedFaces
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import (
    CAMERA_DEVICE, FACE_DEVICE, Action, ActionSink, FaceAppears, FaceLeaves, ObjectSeen, Source, Utterance,
)
from leolani_cli.dialogue.transcript_lines import (
    Arrives, Friend, Leaves, Line, Says, Seed, Seen, Sees, SetDate, Told,
)


class TranscriptSource:
    """Carries transcript lines into a loop.

    Args:
        loop: the loop whose controller hears the events (the faces must be one of its sinks).
        clock: the clock that ``@date`` sets.
        faces: the face recogniser the transcript stands for.
        source: what the lines come from (a transcript file, or the keyboard).
    """

    def __init__(self, loop: Loop, clock: SettableClock, faces: NamedFaces, source: Source = Source.TRANSCRIPT) -> None:
        self.loop = loop
        self.clock = clock
        self.faces = faces
        self.source = source
        # Who is in front of the camera, as the transcript tells it (the world, not her beliefs), by
        # NAME as written: a NAME is a face track, and tracks are told apart exactly.
        self.present: set[str] = set()
        controller = loop.controller
        self._inputs: dict[type, Callable] = {Arrives: self._arrives, Leaves: self._leaves, Sees: self._sees,
                                              Says: self._says}
        self._directives: dict[type, Callable] = {
            SetDate: lambda d: self.clock.set(d.time),
            Friend: lambda d: self._enrol(d.name, controller.befriend),
            Told: lambda d: self._enrol(d.name, lambda name: controller.told_before(name, d.text)),
            Seen: lambda d: controller.seen_before(d.label, d.confidence, d.object_id),
            Seed: lambda d: controller.speech.reseed(d.value),
        }

    def is_input(self, line: Line) -> bool:
        return type(line) in self._inputs

    def feed(self, line: Line) -> list[Action]:
        """One line: an input's actions; a directive applied (no actions); other lines ignored."""
        if type(line) in self._inputs:
            return self._inputs[type(line)](line)
        if type(line) in self._directives:
            self._directives[type(line)](line)
        return []

    def _enrol(self, name: str, then: Callable[[str], None]) -> None:
        self.faces.enrol(name, name)
        then(name)

    def _appears(self, name: str) -> list[Action]:
        self.present.add(name)
        return self.loop.step(FaceAppears(name, self.faces.identify(name), self.source, FACE_DEVICE, self.clock.now()))

    def _arrives(self, line: Arrives) -> list[Action]:
        return self._appears(line.name)

    def _leaves(self, line: Leaves) -> list[Action]:
        self.present.discard(line.name)
        return self.loop.step(FaceLeaves(line.name, self.source, FACE_DEVICE, self.clock.now()))

    def _sees(self, line: Sees) -> list[Action]:
        return self.loop.step(ObjectSeen(line.label, line.object_id, self.source, CAMERA_DEVICE, self.clock.now(),
                                         line.confidence))

    def _says(self, line: Says) -> list[Action]:
        # TRANSCRIPTS.md: a person line from someone not in view implies [NAME arrives] first.
        arrival = [] if line.name in self.present else self._appears(line.name)
        return arrival + self.loop.step(Utterance(line.text, line.name, None, self.source, self.clock.now(),
                                                  line.confidence))

    def say_unattributed(self, text: str) -> list[Action]:
        """Words typed with no speaker named: they belong to whoever is in view."""
        return self.loop.step(Utterance(text, None, None, self.source, self.clock.now()))


def transcript_source(controller: Controller, clock: SettableClock, source: Source = Source.TRANSCRIPT,
                      sinks: Sequence[ActionSink] = ()) -> TranscriptSource:
    """A loop over the controller with the transcript's face recogniser (knowing the brain's friends)
    as its first sink, and the source that feeds it."""
    faces = NamedFaces(friend=controller.people.known_name)  # the brain's friends, looked up per face
    return TranscriptSource(Loop(controller, [faces, *sinks]), clock, faces, source)
