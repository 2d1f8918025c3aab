"""The microphone as an event source: sounddevice's input stream, cut into utterances and recognised.

The stream's callback (`Microphone.callback`) is all that the sound card drives; `wav_stream`
drives the same callback from a WAV file at real-time pace, so the capture code is tested, and can
be demonstrated, on a machine without a sound card. While Leolani speaks (the `SpeakingGate` is
shut) the callback hears silence, so she never transcribes her own voice.
"""

from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable, Iterator
from datetime import datetime

import numpy as np

from leolani_cli.dialogue.port import Utterance
from leolani_cli.senses.errors import DeviceError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.audio import RATE, Audio
from leolani_cli.senses.hearing.listening import heard_utterance
from leolani_cli.senses.hearing.recognition import Recogniser
from leolani_cli.senses.hearing.vad import FRAME_MS, UtteranceCutter

BLOCK_FRAMES = RATE * FRAME_MS // 1000  # one VAD frame per callback: the cutter never waits on a partial frame
_END = object()


def sounddevice_module():
    """sounddevice, or a clear error when PortAudio (Debian's libportaudio2) or the package is missing.

    Raises:
        DeviceError: sounddevice or PortAudio is not installed.
    """
    try:
        import sounddevice
    except ImportError:
        raise DeviceError("the microphone needs the sounddevice package (pip install 'leolani[speech]')") from None
    except OSError as exc:
        raise DeviceError(f"sounddevice cannot load PortAudio (apt-get install libportaudio2): {exc}") from None
    return sounddevice


def input_device_name(device: int | str | None = None) -> str:
    """The name of the input device that would be opened.

    Raises:
        DeviceError: there is no such input device (or no sound card at all).
    """
    sd = sounddevice_module()
    wanted = "the default input device" if device is None else f"input device {device!r}"
    try:
        info = sd.query_devices(device, kind="input")
    except (ValueError, sd.PortAudioError) as exc:
        found = [d["name"] for d in sd.query_devices() if d.get("max_input_channels", 0) > 0]
        have = f"inputs found: {', '.join(found)}" if found else "PortAudio finds no audio input device on this machine"
        raise DeviceError(f"no microphone: cannot open {wanted} ({' '.join(str(exc).split())}); {have}") from None
    return str(info["name"])


def sounddevice_stream(device: int | str | None = None) -> Callable[..., object]:
    """A factory of sounddevice's real input streams on a device (checked to exist first).

    Raises:
        DeviceError: no such input device.
    """
    sd = sounddevice_module()
    input_device_name(device)

    def open_stream(**settings):
        return sd.InputStream(device=device, **settings)

    return open_stream


class WavStream:
    """An input stream that plays a WAV file into the stream callback, block by block, at real-time pace.

    It has what the microphone uses of `sounddevice.InputStream`: the same settings, the callback
    with ``(indata, frames, time, status)``, ``finished_callback``, and the context manager.

    Args:
        audio: what the "microphone" hears.
        pace: 1.0 is real time; 0 plays as fast as it can.
        settings: the stream settings the microphone asks for (samplerate, channels, dtype,
            blocksize, callback, finished_callback).
    """

    def __init__(self, audio: Audio, pace: float = 1.0, **settings) -> None:
        if settings.get("samplerate", RATE) != RATE or settings.get("channels", 1) != 1:
            raise DeviceError("a WAV stream plays 16 kHz mono only")
        self.audio = audio
        self.pace = pace
        self.blocksize = settings.get("blocksize") or BLOCK_FRAMES
        self.callback = settings["callback"]
        self.finished_callback = settings.get("finished_callback")
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()

    def _play(self) -> None:
        samples = (np.clip(self.audio.samples, -1.0, 1.0) * 32767).astype(np.int16)
        started = time.monotonic()
        for index, offset in enumerate(range(0, len(samples), self.blocksize)):
            if self._stop.is_set():
                break
            block = samples[offset:offset + self.blocksize]
            if len(block) < self.blocksize:
                block = np.pad(block, (0, self.blocksize - len(block)))
            self.callback(block.reshape(-1, 1), len(block), None, None)
            # Pace by the clock, not by sleeping a block each time, so slow callbacks do not drift.
            due = started + (index + 1) * self.blocksize / RATE * self.pace
            time.sleep(max(0.0, due - time.monotonic()))
        if self.finished_callback:
            self.finished_callback()

    def start(self) -> None:
        self._thread = threading.Thread(target=self._play, name="wav-stream", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join()

    def close(self) -> None:
        self.stop()

    def __enter__(self) -> "WavStream":
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def wav_stream(audio: Audio, pace: float = 1.0) -> Callable[..., WavStream]:
    """A stream factory for `Microphone` that plays a WAV file instead of a sound card."""
    return lambda **settings: WavStream(audio, pace, **settings)


class Microphone:
    """An event source: what the microphone hears, one `Utterance` per stretch of speech.

    Args:
        recogniser: the speech recogniser.
        gate: shut while Leolani speaks (the voice sinks share it); what is heard then is dropped.
        now: the time of each utterance (the session's clock); None leaves it to the controller.
        stream: a factory of input streams (`sounddevice_stream()` for the sound card; `wav_stream`).
        aggressiveness: WebRTC VAD's mode, 0 to 3.
    """

    def __init__(self, recogniser: Recogniser, gate: SpeakingGate | None = None,
                 now: Callable[[], datetime] | None = None, stream: Callable[..., object] | None = None,
                 aggressiveness: int = 2) -> None:
        self.recogniser = recogniser
        self.gate = gate or SpeakingGate()
        self.now = now
        self._stream = stream
        self._aggressiveness = aggressiveness
        self._chunks: queue.Queue = queue.Queue()
        self.dropped_blocks = 0

    def callback(self, indata, frames: int, time_info, status) -> None:
        """The input stream's callback: one block of 16-bit mono samples.

        Runs on the audio thread, so it only copies the block into a queue.
        """
        if self.gate.is_shut():
            # Her own voice: the cutter hears a pause instead, so her words never become an utterance.
            self.dropped_blocks += 1
            self._chunks.put(bytes(frames * 2))
            return
        self._chunks.put(np.asarray(indata, dtype="<i2").reshape(-1).tobytes())

    def _finished(self) -> None:
        self._chunks.put(_END)

    def events(self) -> Iterator[Utterance]:
        """Listens until the stream ends (or the consumer stops), yielding what is heard.

        Raises:
            DeviceError: no microphone can be opened.
            RecogniserError: the recogniser failed.
        """
        factory = self._stream or sounddevice_stream()
        cutter = UtteranceCutter(self._aggressiveness, name="microphone")
        stream = factory(samplerate=RATE, channels=1, dtype="int16", blocksize=BLOCK_FRAMES,
                         callback=self.callback, finished_callback=self._finished)
        with stream:
            while True:
                chunk = self._chunks.get()
                if chunk is _END:
                    break
                for speech in cutter.feed(chunk):
                    utterance = self._recognise(speech.audio)
                    if utterance is not None:
                        yield utterance
        for speech in cutter.flush():
            utterance = self._recognise(speech.audio)
            if utterance is not None:
                yield utterance

    def _recognise(self, audio: Audio) -> Utterance | None:
        transcript = self.recogniser.transcribe(audio)
        if not transcript.text:
            return None  # a cough or a door: speech to the VAD, no words to the recogniser
        return heard_utterance(transcript, self.now() if self.now else None)
