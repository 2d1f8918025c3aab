"""The speaking gate: while Leolani speaks, her microphone does not listen (no self-transcription)."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

# The room echoes her voice for a moment after the loudspeaker stops; keep the microphone shut as long.
ECHO_TAIL_SECONDS = 0.3


class SpeakingGate:
    """Set by the voice while it speaks; the microphone drops what it hears while the gate is shut.

    Args:
        tail: how long after speaking the gate stays shut, in seconds.
        clock: a monotonic clock in seconds (replaced in tests).
    """

    def __init__(self, tail: float = ECHO_TAIL_SECONDS, clock: Callable[[], float] = time.monotonic) -> None:
        self.tail = tail
        self._clock = clock
        self._lock = threading.Lock()
        self._speakers = 0
        self._open_at = 0.0

    @contextmanager
    def speaking(self) -> Iterator[None]:
        """Shuts the gate for the duration of the block (and the echo tail after it)."""
        with self._lock:
            self._speakers += 1
        try:
            yield
        finally:
            with self._lock:
                self._speakers -= 1
                self._open_at = self._clock() + self.tail

    def is_shut(self) -> bool:
        """True while she speaks or her echo may still be heard."""
        with self._lock:
            return self._speakers > 0 or self._clock() < self._open_at
