"""Clocks the controller reads the time from: the wall clock, or a transcript's @date clock."""

from __future__ import annotations

from datetime import datetime, timedelta
from typing import Protocol


class Clock(Protocol):
    def now(self) -> datetime: ...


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
