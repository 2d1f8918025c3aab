"""A live session written as a transcript (`shared/TRANSCRIPTS.md`), so that `leolani replay` replays it.

A live track has no name until the dialogue learns one; the transcript's NAME is who really
speaks, so every line is written with the name the track ends up with (``LearnName``, or the
identity the face recogniser gave), and a face never named is ``Person_1``, ``Person_2``...
The file is rewritten after every event, so a session that is cut short keeps what it had.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

from leolani_cli.dialogue.port import Action, Event, FaceAppears, FaceLeaves, LearnName, ObjectSeen, Utterance, said

_NOT_IN_NAME = re.compile(r"[^\w]+")


def _token(name: str) -> str:
    """A person's name as a transcript NAME: words joined by ``_``."""
    return _NOT_IN_NAME.sub("_", name.strip()).strip("_")


def _number(value: float) -> str:
    return f"{round(value, 3):g}"


@dataclass(frozen=True)
class _Entry:
    kind: str            # "arrives", "leaves", "sees", "says"
    track: str | None    # the face a person line or an arrival belongs to
    text: str
    confidence: float
    replies: tuple[str, ...]


class SessionTranscript:
    """The transcript of one live session.

    Args:
        path: the file written (its directory is made).
        title: the first comment line.
        start: the session's start: the transcript's ``@date``.
    """

    def __init__(self, path: Path, title: str, start: datetime) -> None:
        self.path = path
        self.title = " ".join(title.split())
        self.start = start.replace(microsecond=0)
        self._entries: list[_Entry] = []
        self._names: dict[str, str] = {}      # track -> the name it is known by
        self._known: list[str] = []            # names recognised on arrival before the session taught them
        self._taught: set[str] = set()
        self._in_view: list[str] = []
        self._objects: dict[str, int] = {}
        self._voices = 0

    def record(self, event: Event, actions: list[Action]) -> None:
        """One event and what she did about it; the file is written again."""
        replies = tuple(said(actions))
        for action in actions:
            if isinstance(action, LearnName):
                self._names[action.track] = action.name
                self._taught.add(action.name)
        if isinstance(event, FaceAppears):
            if event.identity and event.track not in self._names:
                self._names[event.track] = event.identity
                if event.identity not in self._taught and event.identity not in self._known:
                    self._known.append(event.identity)  # a friend of the brain before this session
            if event.track not in self._in_view:
                self._in_view.append(event.track)
            self._entries.append(_Entry("arrives", event.track, "", 1.0, replies))
        elif isinstance(event, FaceLeaves):
            if event.track in self._in_view:
                self._in_view.remove(event.track)
            self._entries.append(_Entry("leaves", event.track, "", 1.0, replies))
        elif isinstance(event, ObjectSeen):
            number = self._objects.setdefault(event.object_id or f"seen-{len(self._objects)}", len(self._objects) + 1)
            self._entries.append(_Entry("sees", None, f"{event.label} {_number(event.confidence)} #{number}",
                                        event.confidence, replies))
        elif isinstance(event, Utterance):
            self._entries.append(_Entry("says", self._speaker(event), " ".join(event.text.split()),
                                        event.confidence, replies))
        self.write()

    def _speaker(self, utterance: Utterance) -> str:
        """The track the words belong to, as the controller takes them: the one face in view."""
        if utterance.track is not None:
            return utterance.track
        if utterance.speaker is not None:
            return f"speaker:{utterance.speaker}"
        if self._in_view:
            # One face: hers. Several: the controller asks who spoke; the first in view is written.
            return self._in_view[0]
        self._voices += 1  # nobody in view: someone met by voice only
        return f"voice-{self._voices}"

    def _name(self, track: str, strangers: dict[str, str]) -> str:
        if track.startswith("speaker:"):
            return _token(track.partition(":")[2])
        if track in self._names:
            return _token(self._names[track])
        return strangers.setdefault(track, f"Person_{len(strangers) + 1}")

    def text(self) -> str:
        """The transcript as it stands."""
        strangers: dict[str, str] = {}
        lines = [f"# {self.title}", f"@date {self.start.isoformat(timespec='minutes')}"]
        lines += [f"@friend {_token(name)}" for name in self._known]
        for entry in self._entries:
            if entry.kind == "sees":
                lines.append(f"[sees {entry.text}]")
            elif entry.kind == "says":
                name = self._name(entry.track, strangers)
                heard = f" ({_number(entry.confidence)})" if entry.confidence < 1.0 else ""
                lines.append(f"{name}{heard}: {entry.text}")
            else:
                lines.append(f"[{self._name(entry.track, strangers)} {entry.kind}]")
            lines += [f"L: {' '.join(reply.split())}" for reply in entry.replies]
        return "\n".join(lines) + "\n"

    def write(self) -> None:
        """Writes the file whole (through a temporary file, so a reader never sees half of it)."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        partial = self.path.with_name(self.path.name + ".partial")
        partial.write_text(self.text(), encoding="utf-8")
        os.replace(partial, self.path)
