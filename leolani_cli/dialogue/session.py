"""A chat session: lines typed by people (transcript lines, plain text, slash commands) in, replies out.

The session knows nothing of terminals: `leolani chat` reads lines from a prompt or a pipe and
prints what `feed` returns. Typed lines go through the same `TranscriptSource` as a replayed
transcript; plain text is said by the current speaker (``/as``, or the last ``NAME:`` line), and
with nobody named it belongs to whoever is in view: the person at the keyboard, met as a new face.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from leolani_cli.dialogue.clock import SessionClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import Camera, SensorError, Source, said
from leolani_cli.dialogue.transcript import TranscriptError, looks_like_transcript_line, parse_line
from leolani_cli.dialogue.transcript_lines import Comment, Expect, Says
from leolani_cli.dialogue.transcript_source import transcript_source
from leolani_cli.dialogue.why import explain
from leolani_cli.language.names import InvalidName, person_name

SLASH_COMMANDS = {
    "/help": "show this help",
    "/as NAME": "speak as NAME from now on",
    "/why": "what Leolani intends and why, and where her last answer came from",
    "/brain": "where the brain is and what it holds",
    "/look IMAGE": "show her a picture: she sees who and what is in it",
    "/quit": "leave (Ctrl-D and Ctrl-C too)",
}


@dataclass
class Reply:
    """What one typed line gives: robot lines, an error, a command's output, or the wish to quit."""

    lines: list[str] = field(default_factory=list)
    error: str | None = None
    info: list[str] = field(default_factory=list)
    why: dict | None = None
    quit: bool = False


class ChatSession:
    """One chat over a controller.

    Args:
        controller: the dialogue controller (with its brain).
        clock: the session's clock (the controller's).
        speaker: who plain text is said by, until ``/as``; None: whoever is in view.
        source: the name used in error messages (``<stdin>``).
        camera: opens the camera that ``/look`` shows pictures to (None: ``/look`` is not available);
            called once, on the first ``/look``.
    """

    def __init__(self, controller: Controller, clock: SessionClock, speaker: str | None = None,
                 source: str = "<input>", camera: Callable[[], Camera] | None = None) -> None:
        self.controller = controller
        self.clock = clock
        self.speaker = speaker
        self.source = source
        self.line_number = 0
        self.transcript = transcript_source(controller, clock, Source.KEYBOARD)
        self._open_camera = camera
        self._camera: Camera | None = None

    def feed(self, text: str) -> Reply:
        """Handles one typed line."""
        self.line_number += 1
        self.clock.tick()
        text = text.strip()
        if not text:
            return Reply()
        if text.startswith("/"):
            return self._command(text)
        try:
            item = parse_line(text, self.source, self.line_number)
        except TranscriptError as exc:
            if looks_like_transcript_line(text):
                return Reply(error=str(exc))
            if self.speaker is None:
                return Reply(lines=said(self.transcript.say_unattributed(text)))
            item = Says(self.speaker, text, 1.0, self.line_number)
        if item is None or isinstance(item, (Comment, Expect)):
            return Reply()
        if isinstance(item, Says) and self.speaker is None:
            self.speaker = item.name
        return Reply(lines=said(self.transcript.feed(item)))

    def _command(self, text: str) -> Reply:
        command, _, argument = text.partition(" ")
        argument = argument.strip()
        if command == "/help":
            width = max(map(len, SLASH_COMMANDS))
            return Reply(info=[f"{name:{width}}  {what}" for name, what in SLASH_COMMANDS.items()]
                         + ["Anything else is said by the current speaker; transcript lines work as typed."])
        if command == "/as":
            try:
                self.speaker = person_name(argument, "/as")
            except InvalidName as exc:
                return Reply(error=str(exc))
            return Reply(info=[f"You are now {self.speaker}."])
        if command == "/why":
            return Reply(why=self.why())
        if command == "/brain":
            stats = self.controller.brain.stats()
            summary = self.controller.speech.brain_summary(stats.claims, stats.mentions, stats.people, stats.friends,
                                                           stats.chats, stats.observations)
            return Reply(info=[f"brain: {stats.location} ({stats.backend})", summary])
        if command == "/look":
            return self._look(argument)
        if command in ("/quit", "/exit"):
            return Reply(quit=True)
        return Reply(error=f"unknown command {command}: try /help")

    def _look(self, picture: str) -> Reply:
        """A picture through the camera: its faces and things as events, her replies to them."""
        if not picture:
            return Reply(error="/look needs a picture, e.g. /look photo.jpg")
        if self._open_camera is None:
            return Reply(error="/look needs a camera: install the vision extra (pip install 'leolani[vision]')")
        loop = self.transcript.loop
        try:
            if self._camera is None:
                self._camera = self._open_camera()
                loop.sinks.append(self._camera)  # it enrols the faces the dialogue learns names for
            events = self._camera.look(picture)
        except SensorError as exc:
            return Reply(error=f"/look: {exc}")
        return Reply(lines=[line for event in events for line in said(loop.step(event))])

    def why(self) -> dict:
        """The active intention with its desire and reason, and the provenance of the last answer."""
        return explain(self.controller)
