"""Voice activity detection with WebRTC's VAD: sound is cut into utterances where the voice pauses.

`UtteranceCutter` takes audio in chunks of any size as they arrive (from the microphone's stream
callback or from a file) and hands back each stretch of speech once the speaker has paused; files
go through the same cutter (`speech_segments`).
"""

from __future__ import annotations

import collections
from dataclasses import dataclass

from leolani_cli.senses.extras import need
from leolani_cli.senses.hearing.audio import RATE, Audio, from_pcm16

FRAME_MS = 30  # WebRTC VAD judges frames of 10, 20 or 30 ms; 30 ms is the steadiest.
FRAME_BYTES = RATE * FRAME_MS // 1000 * 2
# A pause this long ends an utterance; the same span before speech is kept, so no onset is lost.
PADDING_MS = 450
# Frames of the closing pause kept at the end of an utterance.
TAIL_FRAMES = 4
# Shorter stretches of "speech" are clicks and breaths, not words.
MIN_SPEECH_MS = 150
# The share of voiced (or unvoiced) frames in the padding window that starts (or ends) an utterance.
TRIGGER_SHARE = 0.8


@dataclass(frozen=True)
class Speech:
    """One stretch of speech: where it starts and ends in the stream, in seconds, and its audio."""

    start: float
    end: float
    audio: Audio


class UtteranceCutter:
    """Cuts a stream of 16 kHz mono 16-bit PCM into utterances.

    Args:
        aggressiveness: WebRTC VAD's mode, 0 (keeps most) to 3 (drops most non-speech).
        padding_ms: the pause that ends an utterance.
        name: the stream's name, given to the audio of its utterances.
    """

    def __init__(self, aggressiveness: int = 2, padding_ms: int = PADDING_MS, name: str = "audio") -> None:
        webrtcvad = need("webrtcvad", "speech", "voice activity detection")
        self._vad = webrtcvad.Vad(aggressiveness)
        self._window: collections.deque[tuple[bytes, bool]] = collections.deque(maxlen=padding_ms // FRAME_MS)
        self._pending = b""
        self._frames = 0  # frames seen so far: the stream's clock
        self._voiced: list[tuple[bytes, bool]] = []
        self._start_frame = 0
        self._triggered = False
        self.name = name

    @property
    def in_speech(self) -> bool:
        """True while an utterance has started and not yet ended."""
        return self._triggered

    def feed(self, pcm: bytes) -> list[Speech]:
        """Takes the next chunk of the stream; returns the utterances it completed."""
        self._pending += pcm
        done: list[Speech] = []
        while len(self._pending) >= FRAME_BYTES:
            frame, self._pending = self._pending[:FRAME_BYTES], self._pending[FRAME_BYTES:]
            speech = self._frame(frame)
            if speech is not None:
                done.append(speech)
        return done

    def flush(self) -> list[Speech]:
        """The stream has ended: the utterance under way, if any, ends with it."""
        self._pending = b""
        speech = self._close() if self._triggered else None
        return [] if speech is None else [speech]

    def _frame(self, frame: bytes) -> Speech | None:
        voiced = self._vad.is_speech(frame, RATE)
        self._frames += 1
        window = self._window
        window.append((frame, voiced))
        if not self._triggered:
            if len(window) == window.maxlen and sum(v for _, v in window) >= TRIGGER_SHARE * window.maxlen:
                self._triggered = True
                self._start_frame = self._frames - len(window)
                self._voiced = list(window)
                window.clear()
            return None
        self._voiced.append((frame, voiced))
        if len(window) == window.maxlen and sum(not v for _, v in window) >= TRIGGER_SHARE * window.maxlen:
            return self._close()
        return None

    def _close(self) -> Speech | None:
        self._triggered = False
        self._window.clear()
        frames, self._voiced = self._voiced, []
        # The pause that ended the utterance is not part of it (a short tail is, for the last phone).
        last_voiced = max((i for i, (_, v) in enumerate(frames) if v), default=-1)
        frames = [f for f, _ in frames[:last_voiced + 1 + TAIL_FRAMES]]
        start = self._start_frame * FRAME_MS / 1000
        if last_voiced < 0 or len(frames) * FRAME_MS < MIN_SPEECH_MS:
            return None
        return Speech(start, start + len(frames) * FRAME_MS / 1000, from_pcm16(b"".join(frames), self.name))


def speech_segments(audio: Audio, aggressiveness: int = 2) -> list[Speech]:
    """The utterances in a piece of audio, in order (none in silence or noise)."""
    cutter = UtteranceCutter(aggressiveness, name=audio.name)
    # Silence after the end lets an utterance that runs to the last sample end as a pause would.
    found = cutter.feed(audio.pcm16()) + cutter.feed(bytes(FRAME_BYTES * (PADDING_MS // FRAME_MS)))
    return found + cutter.flush()
