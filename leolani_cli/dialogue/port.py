"""The controller's one input port and its outputs: events that sensors report, actions it asks for.

An *event* carries what a real sensor knows: which kind of source reported it, the device, the
time, and a confidence. A face is a *track*: the recogniser follows one face across frames and
may or may not know whose it is (``identity``). An utterance may come without a known speaker;
then it belongs to whoever is in view. The controller turns events into *actions*: something to
say, a name learned for a track (which the face store acts on), where to look, a gesture. Every
source (keyboard, transcript, camera, microphone, robot) feeds the same `Loop` (see `loop.py`),
and every device that can carry out an action is an `ActionSink`.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime
from typing import Protocol


class Source(str, enum.Enum):
    """The kind of thing that reported an event."""

    KEYBOARD = "keyboard"
    TRANSCRIPT = "transcript"
    FACE_RECOGNISER = "face recogniser"
    OBJECT_RECOGNISER = "object recogniser"
    SPEECH_RECOGNISER = "speech recogniser"
    ROBOT = "robot"


# The devices a transcript's lines stand for: the brain records observations under these names.
FACE_DEVICE = "face-recognizer"
CAMERA_DEVICE = "front-camera"


@dataclass(frozen=True)
class Box:
    """Where in the picture a face or object is, in pixels."""

    left: int
    top: int
    width: int
    height: int


@dataclass(frozen=True)
class FaceAppears:
    """A face comes into view: a track, whose identity the recogniser may know (None: unknown)."""

    track: str
    identity: str | None = None
    source: Source = Source.FACE_RECOGNISER
    device: str = FACE_DEVICE
    time: datetime | None = None
    confidence: float = 1.0
    box: Box | None = None


@dataclass(frozen=True)
class FaceLeaves:
    """The face of a track leaves the view."""

    track: str
    source: Source = Source.FACE_RECOGNISER
    device: str = FACE_DEVICE
    time: datetime | None = None
    confidence: float = 1.0


@dataclass(frozen=True)
class ObjectSeen:
    """The object recogniser reports a label; ``object_id`` is the tracked physical thing, if known."""

    label: str
    object_id: str | None = None
    source: Source = Source.OBJECT_RECOGNISER
    device: str = CAMERA_DEVICE
    time: datetime | None = None
    confidence: float = 1.0
    box: Box | None = None


@dataclass(frozen=True)
class HeardWord:
    """One word as a speech recogniser heard it, with its confidence in that word (0 to 1).

    ``start`` and ``end`` are its times in seconds from the start of the utterance, where the
    recogniser gives them.
    """

    text: str
    confidence: float = 1.0
    start: float | None = None
    end: float | None = None


@dataclass(frozen=True)
class Utterance:
    """Someone said something.

    Args:
        text: what was said (or heard: ``confidence`` is the recogniser's confidence in the text).
        track: the face the words are attributed to; a track not yet in view comes into view.
        speaker: who spoke, when the source knows it without a face (``leolani query --as``).
            With neither, the words belong to whoever is in view.
        words: the words as a speech recogniser heard them, each with its own confidence (empty
            for typed text, or a recogniser that gives none): a name is as certain as its own
            words, not as the weakest word of the sentence.
    """

    text: str
    track: str | None = None
    speaker: str | None = None
    source: Source = Source.KEYBOARD
    time: datetime | None = None
    confidence: float = 1.0
    words: tuple[HeardWord, ...] = ()


Event = FaceAppears | FaceLeaves | ObjectSeen | Utterance


@dataclass(frozen=True)
class Say:
    """Say this text."""

    text: str


@dataclass(frozen=True)
class LearnName:
    """The dialogue learned whose face a track is: the face store enrols the track under ``name``."""

    track: str
    name: str


@dataclass(frozen=True)
class LookAt:
    """Turn towards the face of a track."""

    track: str


@dataclass(frozen=True)
class Gesture:
    """Make a gesture (a name from the robot's animation library, e.g. ``hello``)."""

    name: str


Action = Say | LearnName | LookAt | Gesture


class SensorError(Exception):
    """A sensor could not report: its device, file or model is missing or unreadable (one line)."""


class Camera(Protocol):
    """Something that looks at a picture and reports what it sees as events, and enrols the faces
    the dialogue names (`LearnName`): a sink as well as a source."""

    def look(self, picture: str) -> list[Event]: ...

    def act(self, action: Action) -> None: ...


class ActionSink(Protocol):
    """Anything that carries out actions: a terminal, a speaker, a face store, a robot's motors.

    A sink ignores the actions it cannot carry out (a terminal does not gesture).
    """

    def act(self, action: Action) -> None: ...


class EventSource(Protocol):
    """Anything that reports events: a keyboard, a transcript, a camera, a microphone, a robot."""

    def events(self) -> Iterable[Event]: ...


def said(actions: Iterable[Action]) -> list[str]:
    """The texts of the `Say` actions, in order."""
    return [a.text for a in actions if isinstance(a, Say)]
