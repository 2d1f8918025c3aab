"""A chat session: lines typed by people (transcript lines, plain text, slash commands) in, replies out.

The session knows nothing of terminals: `leolani chat` reads lines from a prompt or a pipe and
prints what `feed` returns.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime

from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.events import INPUTS, Comment, Expect, SetDate
from leolani_cli.dialogue.transcript import TranscriptError, looks_like_transcript_line, parse_line
from leolani_cli.dialogue.events import Says

SLASH_COMMANDS = {
    "/help": "show this help",
    "/as NAME": "speak as NAME from now on",
    "/why": "what Leolani intends and why, and where her last answer came from",
    "/brain": "where the brain is and what it holds",
    "/quit": "leave (Ctrl-D and Ctrl-C too)",
}


class SessionClock:
    """The wall clock, until a typed @date sets a transcript clock that then ticks per line."""

    def __init__(self, wall) -> None:
        self.wall = wall
        self.transcript: TranscriptClock | None = None

    def now(self) -> datetime:
        return self.transcript.now() if self.transcript else self.wall.now()

    def line(self) -> None:
        if self.transcript:
            self.transcript.tick()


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
        speaker: who plain text is said by, until ``/as``.
        source: the name used in error messages (``<stdin>``).
    """

    def __init__(self, controller, clock: SessionClock, speaker: str | None = None, source: str = "<input>") -> None:
        self.controller = controller
        self.clock = clock
        self.speaker = speaker
        self.source = source
        self.line_number = 0

    def feed(self, text: str) -> Reply:
        """Handles one typed line."""
        self.line_number += 1
        self.clock.line()
        text = text.strip()
        if not text:
            return Reply()
        if text.startswith("/"):
            return self._command(text)
        try:
            item = parse_line(text, self.source, self.line_number)
        except TranscriptError as exc:
            if looks_like_transcript_line(text) or self.speaker is None:
                if self.speaker is None and not looks_like_transcript_line(text):
                    return Reply(error=f"{self.source}:{self.line_number}: who is speaking? Use /as NAME or NAME: text")
                return Reply(error=str(exc))
            item = Says(self.speaker, text, 1.0, self.line_number)
        if item is None or isinstance(item, (Comment, Expect)):
            return Reply()
        if isinstance(item, SetDate):
            if self.clock.transcript is None:
                self.clock.transcript = TranscriptClock(item.time)
            self.clock.transcript.set(item.time)
            return Reply()
        if isinstance(item, INPUTS):
            if isinstance(item, Says) and self.speaker is None:
                self.speaker = item.name
            return Reply(lines=self.controller.handle(item))
        self.controller.apply(item)
        return Reply()

    def _command(self, text: str) -> Reply:
        command, _, argument = text.partition(" ")
        argument = argument.strip()
        if command == "/help":
            return Reply(info=[f"{name:10} {what}" for name, what in SLASH_COMMANDS.items()]
                         + ["Anything else is said by the current speaker; transcript lines work as typed."])
        if command == "/as":
            if not argument or not all(w.isalpha() for w in argument.replace("_", " ").split()):
                return Reply(error="/as needs a name (letters only), e.g. /as Bram")
            self.speaker = argument.replace("_", " ")
            return Reply(info=[f"You are now {self.speaker}."])
        if command == "/why":
            return Reply(why=self.why())
        if command == "/brain":
            stats = self.controller.brain.stats()
            return Reply(info=[f"brain: {stats.location} ({stats.backend})",
                               f"{stats.claims} claims, {stats.mentions} mentions, {stats.people} people, "
                               f"{stats.friends} friends, {stats.chats} chats, {stats.observations} observations"])
        if command in ("/quit", "/exit"):
            return Reply(quit=True)
        return Reply(error=f"unknown command {command}: try /help")

    def why(self) -> dict:
        """The active intention with its desire and reason, and the provenance of the last answer."""
        active = self.controller.active
        claims = []
        for answer in self.controller.beliefs.last_answer:
            claims.append({
                "claim": f"{answer.subject} {answer.predicate} {answer.object}",
                "mentions": [
                    {
                        "source": m.source,
                        "kind": m.source_kind,
                        "time": m.time.isoformat(sep=" ") if m.time else None,
                        "polarity": m.perspective.polarity.value,
                        "certainty": m.perspective.certainty.value,
                        "sentiment": m.perspective.sentiment.value,
                        "emotion": m.perspective.emotion.value if m.perspective.emotion else None,
                        "utterance": m.utterance,
                    }
                    for m in answer.mentions
                ],
            })
        return {
            "intention": active.intention.value,
            "desire": active.desire.value if active.desire else None,
            "reason": active.reason,
            "claims": claims,
        }
