"""The voice: espeak-ng says the replies, to WAV files (heard back by the recogniser) or the loudspeaker."""

from __future__ import annotations

import shutil

import pytest
import soundfile

from leolani_cli.dialogue.port import LookAt, Say
from leolani_cli.senses.errors import DeviceError, VoiceError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.listening import listen_to_file
from leolani_cli.senses.hearing.microphone import sounddevice_module
from leolani_cli.senses.voice.sinks import Loudspeaker, WavReplies
from leolani_cli.senses.voice.synthesis import EspeakNg, open_synthesiser

from tests.speech.conftest import words


@pytest.fixture(scope="module")
def espeak():
    return open_synthesiser("espeak-ng:en-us")


def test_each_reply_is_the_next_wav_file_and_says_the_text(tmp_path, espeak, whisper):
    sink = WavReplies(tmp_path / "replies", espeak)
    sink.act(Say("Where are you from?"))
    sink.act(LookAt("t1"))  # not for a voice: ignored
    sink.act(Say("Nice to meet you."))
    assert [p.name for p in sink.written] == ["reply-0001.wav", "reply-0002.wav"]
    info = soundfile.info(str(sink.written[0]))
    assert (info.samplerate, info.channels) == (16000, 1)
    assert words(listen_to_file(sink.written[0], whisper).transcript.text) == ["where", "are", "you", "from"]


def test_a_second_conversation_does_not_overwrite_the_first(tmp_path, espeak):
    WavReplies(tmp_path, espeak).act(Say("Hello."))
    again = WavReplies(tmp_path, espeak)
    again.act(Say("Hello again."))
    assert [p.name for p in again.written] == ["reply-0002.wav"]


def test_speak_to_a_file_is_refused(tmp_path, espeak):
    (tmp_path / "taken").write_text("x")
    with pytest.raises(VoiceError, match="--speak-to needs a directory, and .*taken is a file"):
        WavReplies(tmp_path / "taken", espeak)


def test_a_text_that_looks_like_an_option_is_spoken_not_obeyed(espeak):
    assert espeak.synthesise("--help me").seconds > 0.3


def test_an_unknown_voice_is_one_clear_error():
    with pytest.raises(VoiceError, match="espeak-ng cannot say that with voice 'xx-nowhere'"):
        EspeakNg("xx-nowhere").synthesise("hello")
    with pytest.raises(VoiceError, match="unknown speech synthesiser 'festival'"):
        open_synthesiser("festival")


def test_without_espeak_ng_the_package_to_install_is_named(monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    with pytest.raises(VoiceError, match=r"espeak-ng is not installed \(apt-get install espeak-ng\)"):
        EspeakNg()


def test_the_loudspeaker_shuts_the_microphone_gate_while_it_plays(espeak):
    gate = SpeakingGate(tail=0.0)
    played = []
    speaker = Loudspeaker(espeak, gate, play=lambda audio: played.append((audio.seconds, gate.is_shut())))
    speaker.act(Say("I am from Mexico."))
    assert played and played[0][0] > 0.5 and played[0][1] is True
    assert not gate.is_shut()


def test_the_default_loudspeaker_is_found_or_its_absence_is_named(espeak):
    sd = sounddevice_module()
    outputs = [d for d in sd.query_devices() if d.get("max_output_channels", 0) > 0]
    if outputs:
        assert Loudspeaker(espeak).gate is not None
    else:
        with pytest.raises(DeviceError, match="no loudspeaker: cannot open the default output device.*--speak-to DIR"):
            Loudspeaker(espeak)


# --- pyttsx3, the second voice (on Linux it drives the espeak-ng library in process) ----------


@pytest.fixture(scope="module")
def pyttsx3_voice():
    return open_synthesiser("pyttsx3:en-gb-x-rp")


def test_pyttsx3_replies_are_wav_files_that_say_the_text(tmp_path, pyttsx3_voice, whisper):
    sink = WavReplies(tmp_path, pyttsx3_voice)
    sink.act(Say("Where are you from?"))
    sink.act(Say("Nice to meet you."))
    assert [p.name for p in sink.written] == ["reply-0001.wav", "reply-0002.wav"]
    info = soundfile.info(str(sink.written[0]))
    assert (info.samplerate, info.channels) == (16000, 1)
    assert words(listen_to_file(sink.written[0], whisper).transcript.text) == ["where", "are", "you", "from"]
    assert words(listen_to_file(sink.written[1], whisper).transcript.text) == ["nice", "to", "meet", "you"]


def test_two_pyttsx3_voices_in_one_process_keep_their_own_voice(pyttsx3_voice):
    # pyttsx3 has one engine per process: each voice sets its own again before it speaks.
    # espeak-ng's timing varies by a few samples between calls; the accents differ by far more.
    american = open_synthesiser("pyttsx3:en-us")
    rp, us, rp_again, us_again = (v.synthesise("Tomato and water, I say.").seconds
                                  for v in (pyttsx3_voice, american, pyttsx3_voice, american))
    assert abs(rp - rp_again) < 0.01 and abs(us - us_again) < 0.01
    assert abs(rp - us) > 0.05


def test_the_pyttsx3_loudspeaker_shuts_the_microphone_gate_while_it_plays(pyttsx3_voice):
    gate = SpeakingGate(tail=0.0)
    played = []
    speaker = Loudspeaker(pyttsx3_voice, gate, play=lambda audio: played.append((audio.seconds, gate.is_shut())))
    speaker.act(Say("I am from Mexico."))
    assert played and played[0][0] > 0.5 and played[0][1] is True
    assert not gate.is_shut()


def test_an_unknown_pyttsx3_voice_is_one_clear_error_naming_the_english_ones():
    with pytest.raises(VoiceError, match=r"pyttsx3 has no voice 'xx-nowhere' \(English ones: .*en-us"):
        open_synthesiser("pyttsx3:xx-nowhere")
