"""Reading WAV files as 16 kHz mono: other rates and stereo resampled, bad files told in one line."""

from __future__ import annotations

import numpy as np
import pytest
import soundfile

from leolani_cli.senses.errors import AudioError
from leolani_cli.senses.hearing.audio import RATE, Audio, clipped_share, from_pcm16, read_wav, to_mono_16k, write_wav

from tests.speech.conftest import DATA, MEXICO


def test_a_16k_mono_file_is_read_as_it_is():
    audio = read_wav(MEXICO)
    info = soundfile.info(str(MEXICO))
    assert len(audio.samples) == info.frames
    assert audio.samples.dtype == np.float32 and audio.samples.ndim == 1
    assert audio.seconds == pytest.approx(info.frames / RATE)


@pytest.mark.parametrize("name", ["i-am-from-mexico-8k.wav", "i-am-from-mexico-22k-stereo.wav"])
def test_other_rates_and_stereo_are_resampled_to_16k_mono_of_the_same_length(name):
    audio = read_wav(DATA / name)
    original = read_wav(MEXICO)
    assert audio.samples.ndim == 1
    assert audio.seconds == pytest.approx(original.seconds, abs=0.02)


def test_resampling_keeps_a_tone_at_its_pitch():
    rate = 44100
    t = np.arange(rate) / rate
    stereo = np.stack([np.sin(2 * np.pi * 440 * t)] * 2, axis=1) * 0.5
    audio = to_mono_16k(stereo, rate)
    spectrum = np.abs(np.fft.rfft(audio.samples))
    peak_hz = np.argmax(spectrum) * RATE / len(audio.samples)
    assert len(audio.samples) == RATE
    assert peak_hz == pytest.approx(440, abs=2)


def test_pcm16_round_trips_within_one_step():
    audio = Audio(np.linspace(-0.9, 0.9, 1000, dtype=np.float32))
    back = from_pcm16(audio.pcm16())
    assert np.max(np.abs(back.samples - audio.samples)) < 2 / 32768


def test_a_written_wav_is_16k_mono_16_bit(tmp_path):
    path = tmp_path / "out.wav"
    write_wav(read_wav(MEXICO), path)
    info = soundfile.info(str(path))
    assert (info.samplerate, info.channels, info.subtype) == (16000, 1, "PCM_16")


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(AudioError, match="no such audio file: .*nothere.wav"):
        read_wav(tmp_path / "nothere.wav")


def test_an_empty_file_is_said_to_be_empty(tmp_path):
    path = tmp_path / "empty.wav"
    path.write_bytes(b"")
    with pytest.raises(AudioError, match="empty.wav is empty"):
        read_wav(path)


def test_a_text_file_is_not_a_wav_file(tmp_path):
    path = tmp_path / "notes.wav"
    path.write_text("My name is Selene.\n")
    with pytest.raises(AudioError, match="notes.wav is not a WAV file"):
        read_wav(path)


def test_a_wav_header_without_a_format_is_not_readable(tmp_path):
    path = tmp_path / "cut.wav"
    path.write_bytes(MEXICO.read_bytes()[:16])
    with pytest.raises(AudioError, match="cut.wav is not a readable WAV file"):
        read_wav(path)


def test_a_clipped_recording_is_refused_with_its_share_at_full_scale():
    with pytest.raises(AudioError, match=r"clipped.wav is clipped: \d+% of its samples are at full scale"):
        read_wav(DATA / "clipped.wav")
    assert clipped_share(read_wav(MEXICO).samples) == 0.0


def test_a_file_of_no_samples_is_refused(tmp_path):
    path = tmp_path / "none.wav"
    soundfile.write(str(path), np.zeros(0, np.int16), RATE)
    with pytest.raises(AudioError, match="holds no audio samples"):
        read_wav(path)
