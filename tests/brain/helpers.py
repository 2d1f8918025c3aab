"""Small builders for brain tests."""

from __future__ import annotations

from datetime import datetime, timedelta

from brain_store import Entity, Perspective, Statement, Triple

T0 = datetime(2018, 5, 12, 10, 0, 0)


def at(seconds: int) -> datetime:
    return T0 + timedelta(seconds=seconds)


def say(brain, source: str, s: str, p: str, o: str, *, chat: int = 1, turn: int = 1, second: int = 0,
        text: str | None = None, perspective: Perspective | None = None, s_types=(), o_types=()):
    """Captures ``s p o`` as said by ``source`` and returns the thoughts."""
    statement = Statement(
        Triple(Entity(s, tuple(s_types)), p, Entity(o, tuple(o_types))),
        source=source,
        chat=chat,
        turn=turn,
        time=at(second),
        utterance=text if text is not None else f"{s} {p} {o}",
        perspective=perspective or Perspective(),
    )
    return brain.capture_statement(statement)


def rows_read(brain) -> list[int]:
    """From now on, the number of rows each of the brain's SELECTs returns, in order (the real
    backend still answers: this only counts)."""
    read: list[int] = []
    select = brain.backend.select

    def counted(query, bindings=None):
        rows = select(query, bindings)
        read.append(len(rows))
        return rows

    brain.backend.select = counted
    return read
