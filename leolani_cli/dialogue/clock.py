"""Clocks the controller reads the time from: the wall clock, or a transcript's @date clock."""

from __future__ import annotations

from datetime import datetime, timedelta
from typing import Protocol


class Clock(Protocol):
    def now(self) -> datetime: ...


class SettableClock(Clock, Protocol):
    """A clock a transcript drives: ``@date`` sets it, and it advances one second per line."""

    def set(self, time: datetime) -> None: ...

    def tick(self, seconds: int = 1) -> None: ...


class WallClock:
    """The real time, to the second."""

    def now(self) -> datetime:
        return datetime.now().replace(microsecond=0)


class TranscriptClock:
    """The @date clock: set by a directive, it advances one second per transcript line.

    Args:
        start: the time before any @date (a fixed date keeps replays reproducible).
    """

    def __init__(self, start: datetime = datetime(2018, 5, 12)) -> None:
        self._time = start

    def now(self) -> datetime:
        return self._time

    def set(self, time: datetime) -> None:
        self._time = time

    def tick(self, seconds: int = 1) -> None:
        self._time += timedelta(seconds=seconds)


class SessionClock:
    """The wall clock, until a typed ``@date`` sets a transcript clock that then ticks per line."""

    def __init__(self, wall: Clock) -> None:
        self.wall = wall
        self.transcript: TranscriptClock | None = None

    def now(self) -> datetime:
        return self.transcript.now() if self.transcript else self.wall.now()

    def set(self, time: datetime) -> None:
        if self.transcript is None:
            self.transcript = TranscriptClock(time)
        self.transcript.set(time)

    def tick(self, seconds: int = 1) -> None:
        if self.transcript:
            self.transcript.tick(seconds)
