"""Audio as the recognisers take it: 16 kHz mono samples, read from WAV files of any rate and layout."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from leolani_cli.senses.errors import AudioError
from leolani_cli.senses.extras import need

# WebRTC VAD and both recognisers work on 16 kHz mono: everything is brought to this rate on reading.
RATE = 16000
# A sample this close to full scale was most likely cut off by the recorder.
FULL_SCALE = 0.999
# More than this share of samples at full scale: the recording is clipped beyond recognition.
CLIPPED_SHARE = 0.01


@dataclass(frozen=True)
class Audio:
    """Mono samples in [-1, 1] at 16 kHz.

    Args:
        samples: float32 samples.
        name: where the audio came from (a file name, ``microphone``), for messages.
    """

    samples: np.ndarray
    name: str = "audio"

    @property
    def seconds(self) -> float:
        """How long the audio lasts."""
        return len(self.samples) / RATE

    def pcm16(self) -> bytes:
        """The samples as 16-bit little-endian PCM (what WebRTC VAD and Vosk read)."""
        return to_pcm16(self.samples)

    def slice(self, start: float, end: float) -> "Audio":
        """The part between two times, in seconds."""
        return Audio(self.samples[int(start * RATE):int(end * RATE)], self.name)


def to_pcm16(samples: np.ndarray) -> bytes:
    """Float samples in [-1, 1] as 16-bit little-endian PCM."""
    return (np.clip(samples, -1.0, 1.0) * 32767).astype("<i2").tobytes()


def from_pcm16(data: bytes, name: str = "audio") -> Audio:
    """16 kHz mono 16-bit PCM bytes as audio."""
    return Audio(np.frombuffer(data, dtype="<i2").astype(np.float32) / 32768.0, name)


def to_mono_16k(samples: np.ndarray, rate: int, name: str = "audio") -> Audio:
    """Any rate, mono or with channels in columns, as 16 kHz mono audio.

    Raises:
        AudioError: no samples, or a rate that is not positive.
    """
    if rate <= 0:
        raise AudioError(f"{name} has a sample rate of {rate} Hz")
    samples = np.asarray(samples, dtype=np.float32)
    if samples.ndim == 2:
        # The channels of one microphone or of a stereo recording carry the same voice: average them.
        samples = samples.mean(axis=1, dtype=np.float32)
    if samples.size == 0:
        raise AudioError(f"{name} holds no audio samples")
    if rate != RATE:
        soxr = need("soxr", "speech", "resampling audio")

        samples = soxr.resample(samples, rate, RATE).astype(np.float32)
    return Audio(np.ascontiguousarray(samples), name)


def clipped_share(samples: np.ndarray) -> float:
    """The share of samples at full scale (0 to 1)."""
    return float(np.mean(np.abs(samples) >= FULL_SCALE)) if samples.size else 0.0


def read_wav(path: Path | str) -> Audio:
    """Reads a WAV file of any sample rate, sample format and channel count as 16 kHz mono.

    Raises:
        AudioError: the file is missing, empty, not a WAV file, holds no samples, or is clipped.
    """
    path = Path(path)
    name = str(path)
    if not path.is_file():
        raise AudioError(f"no such audio file: {name}")
    with path.open("rb") as f:
        head = f.read(12)
    if not head:
        raise AudioError(f"{name} is empty")
    if len(head) < 12 or head[:4] not in (b"RIFF", b"RF64") or head[8:12] != b"WAVE":
        raise AudioError(f"{name} is not a WAV file (it has no RIFF/WAVE header)")
    soundfile = need("soundfile", "speech", "reading and writing audio")

    try:
        samples, rate = soundfile.read(str(path), dtype="float32", always_2d=True)
    except (RuntimeError, soundfile.LibsndfileError) as exc:
        raise AudioError(f"{name} is not a readable WAV file: {_first_line(exc)}") from None
    share = clipped_share(samples)
    if share > CLIPPED_SHARE:
        raise AudioError(f"{name} is clipped: {share:.0%} of its samples are at full scale "
                         "(record it again with a lower input level)")
    return to_mono_16k(samples, rate, name)


def write_wav(audio: Audio, path: Path | str) -> None:
    """Writes audio as a 16 kHz mono 16-bit WAV file."""
    soundfile = need("soundfile", "speech", "reading and writing audio")

    soundfile.write(str(path), audio.samples, RATE, subtype="PCM_16")


def _first_line(exc: Exception) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__
