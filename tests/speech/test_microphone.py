"""The microphone: the stream callback driven from a WAV at real-time pace, the gate, the missing device."""

from __future__ import annotations

import time

import numpy as np
import pytest

from leolani_cli.dialogue.port import Source
from leolani_cli.senses.errors import DeviceError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.microphone import (
    BLOCK_FRAMES, Microphone, WavStream, input_device_name, sounddevice_module, sounddevice_stream, wav_stream,
)

from tests.speech.conftest import MEXICO, SELENE, joined, words


def test_what_the_microphone_hears_at_real_time_pace_becomes_utterances_without_a_speaker(whisper):
    audio = joined(0.3, SELENE, 1.0, MEXICO, 0.3)
    microphone = Microphone(whisper, stream=wav_stream(audio, pace=1.0))
    started = time.monotonic()
    heard = list(microphone.events())
    assert time.monotonic() - started >= audio.seconds - 0.05  # real time: no faster than the audio lasts
    assert [words(u.text) for u in heard] == [["my", "name", "is", "selene"], ["i", "am", "from", "mexico"]]
    for utterance in heard:
        assert (utterance.track, utterance.speaker, utterance.source) == (None, None, Source.SPEECH_RECOGNISER)
    assert heard[0].confidence < 0.6 < heard[1].confidence


def test_while_she_speaks_the_microphone_hears_silence(whisper):
    audio = joined(0.3, SELENE, 1.0, MEXICO, 0.3)
    gate = SpeakingGate(tail=0.0)
    microphone = Microphone(whisper, gate=gate, stream=wav_stream(audio, pace=0))
    speaking = gate.speaking()
    speaking.__enter__()  # she speaks over Selene's first sentence
    first_blocks = int((0.3 + 1.24 + 0.5) * 16000 / BLOCK_FRAMES)
    blocks = 0

    def stream(**settings):
        def callback(indata, frames, time_info, status):
            nonlocal blocks
            blocks += 1
            if blocks == first_blocks:
                speaking.__exit__(None, None, None)
            microphone.callback(indata, frames, time_info, status)

        return WavStream(audio, 0, **{**settings, "callback": callback})

    microphone._stream = stream
    heard = list(microphone.events())
    assert [words(u.text) for u in heard] == [["i", "am", "from", "mexico"]]
    assert microphone.dropped_blocks == first_blocks - 1


def test_the_gate_stays_shut_for_the_echo_after_she_stops():
    now = [0.0]
    gate = SpeakingGate(tail=0.3, clock=lambda: now[0])
    assert not gate.is_shut()
    with gate.speaking():
        assert gate.is_shut()
    now[0] = 0.2
    assert gate.is_shut()
    now[0] = 0.31
    assert not gate.is_shut()


def test_the_callback_queues_the_block_as_16_bit_pcm():
    microphone = Microphone(recogniser=None)
    block = (np.arange(BLOCK_FRAMES, dtype=np.int16) - 240).reshape(-1, 1)
    microphone.callback(block, BLOCK_FRAMES, None, None)
    assert microphone._chunks.get_nowait() == block.reshape(-1).astype("<i2").tobytes()


def test_a_microphone_that_is_not_there_is_named():
    with pytest.raises(DeviceError, match="no microphone: cannot open input device 'no-such-microphone'"):
        sounddevice_stream("no-such-microphone")


def test_the_default_microphone_is_opened_or_its_absence_is_named(whisper):
    sd = sounddevice_module()
    inputs = [d for d in sd.query_devices() if d.get("max_input_channels", 0) > 0]
    microphone = Microphone(whisper)
    if inputs:
        # A machine with a sound card: sounddevice's real stream drives the same callback.
        assert input_device_name()
        with sd.InputStream(samplerate=16000, channels=1, dtype="int16", blocksize=BLOCK_FRAMES,
                            callback=microphone.callback):
            time.sleep(0.3)
        assert not microphone._chunks.empty()
    else:
        with pytest.raises(DeviceError, match="no microphone: cannot open the default input device.*no audio input"):
            next(microphone.events())
