"""The lines of the transcript language (see ``shared/TRANSCRIPTS.md``), as plain values.

Perception lines and person lines are *inputs*, which `transcript_source.py` turns into the port's
events; ``Expect`` lines are what the robot must say; directives set up the world or the replay
mode.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime


@dataclass(frozen=True)
class Arrives:
    """A face comes into view."""

    name: str
    line: int = 0


@dataclass(frozen=True)
class Leaves:
    """A face leaves the view."""

    name: str
    line: int = 0


@dataclass(frozen=True)
class Sees:
    """The object recogniser reports a label, with a confidence and optionally an object identity."""

    label: str
    confidence: float = 1.0
    object_id: str | None = None
    line: int = 0


@dataclass(frozen=True)
class Says:
    """A person says something; ``confidence`` is the speech recogniser's confidence in the text."""

    name: str
    text: str
    confidence: float = 1.0
    line: int = 0


@dataclass(frozen=True)
class Expect:
    """What the robot must say next: literal text, or a regular expression when ``pattern``."""

    text: str
    pattern: bool = False
    line: int = 0


@dataclass(frozen=True)
class Comment:
    text: str
    line: int = 0


@dataclass(frozen=True)
class SetDate:
    """``@date``: the clock is set; it then advances one second per line."""

    time: datetime
    line: int = 0


@dataclass(frozen=True)
class Friend:
    """``@friend NAME``: a friend whose face the robot knows."""

    name: str
    line: int = 0


@dataclass(frozen=True)
class Told:
    """``@told NAME: utterance``: said in an earlier chat; stored, the reply not checked."""

    name: str
    text: str
    line: int = 0


@dataclass(frozen=True)
class Seen:
    """``@seen LABEL [CONF] [#ID]``: an earlier observation already in the brain."""

    label: str
    confidence: float = 1.0
    object_id: str | None = None
    line: int = 0


@dataclass(frozen=True)
class Seed:
    """``@seed N``: the seed for choosing among alternative phrasings."""

    value: int
    line: int = 0


@dataclass(frozen=True)
class Lenient:
    """``@lenient``: from here on the robot may say lines the transcript does not list."""

    line: int = 0


Input = Arrives | Leaves | Sees | Says
Directive = SetDate | Friend | Told | Seen | Seed | Lenient
Line = Input | Directive | Expect | Comment
