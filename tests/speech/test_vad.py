"""WebRTC voice activity detection cuts speech at its pauses, whole or fed in chunks."""

from __future__ import annotations

import numpy as np

from leolani_cli.senses.hearing.audio import RATE, Audio, read_wav
from leolani_cli.senses.hearing.vad import UtteranceCutter, speech_segments

from tests.speech.conftest import DATA, MEXICO, SELENE, joined


def test_one_sentence_is_one_stretch_of_speech_inside_the_file():
    audio = read_wav(SELENE)
    [speech] = speech_segments(audio)
    assert 0 <= speech.start < 0.2
    assert audio.seconds - 0.3 < speech.end <= audio.seconds + 0.03
    assert speech.audio.seconds == speech.end - speech.start


def test_silence_and_faint_noise_hold_no_speech():
    assert speech_segments(read_wav(DATA / "silence.wav")) == []
    noise = np.random.default_rng(7).normal(0, 0.002, 2 * RATE).astype(np.float32)
    assert speech_segments(Audio(noise)) == []


def test_two_sentences_with_a_pause_are_two_utterances_at_their_times():
    first = read_wav(SELENE).seconds
    segments = speech_segments(joined(SELENE, 1.0, MEXICO))
    assert len(segments) == 2
    assert segments[0].end < first + 0.2
    assert abs(segments[1].start - (first + 1.0)) < 0.25


def test_chunks_of_any_size_cut_the_same_as_the_whole():
    audio = joined(0.5, SELENE, 1.0, MEXICO, 0.6)
    cutter = UtteranceCutter()
    pcm = audio.pcm16()
    found = []
    for offset in range(0, len(pcm), 1234):  # odd sizes: frames straddle the chunks
        found += cutter.feed(pcm[offset:offset + 1234])
    found += cutter.flush()
    whole = speech_segments(audio)
    assert [(s.start, s.end) for s in found] == [(s.start, s.end) for s in whole]
    assert len(found) == 2


def test_speech_running_to_the_end_of_the_stream_ends_with_it():
    cutter = UtteranceCutter()
    assert cutter.feed(read_wav(MEXICO).pcm16()) == []
    assert cutter.in_speech
    [speech] = cutter.flush()
    assert speech.end > 1.0 and not cutter.in_speech
