"""`SpokenChat`: what `leolani chat --mic/--audio/--speak/--speak-to` builds, wired as the chat wires it."""

from __future__ import annotations

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import LearnName, Source, said
from leolani_cli.dialogue.transcript_source import transcript_source
from leolani_cli.senses.errors import DeviceError, RecogniserError
from leolani_cli.senses.hearing.microphone import sounddevice_module
from leolani_cli.senses.spoken import SpokenChat
from leolani_cli.senses.voice.sinks import WavReplies

from tests.speech.conftest import DATA, MEXICO, SELENE, YES


def test_an_unknown_recogniser_is_told_before_anything_loads():
    with pytest.raises(RecogniserError, match="unknown speech recogniser 'siri'"):
        SpokenChat(asr="siri")


def test_the_chat_from_audio_files_meets_selene_and_writes_every_reply(tmp_path, whisper):
    brain = open_brain("memory:")
    clock = TranscriptClock(datetime(2018, 5, 12, 10))
    spoken = SpokenChat(speak_to=tmp_path / "replies", recogniser=whisper, expected_names=brain.friends())
    assert [type(s) for s in spoken.sinks][0] is WavReplies
    assert whisper.hints == ()  # a new brain: no friends, no names to expect
    # As the chat does: the keyboard's transcript source, whose loop has the face store as a sink.
    source = transcript_source(Controller(brain, clock), clock, Source.KEYBOARD, sinks=spoken.sinks)
    problems = []
    actions = [source.loop.step(u)
               for u in spoken.audio_events([SELENE, DATA / "silence.wav", YES, MEXICO], clock.now, problems.append)]
    replies = [said(a) for a in actions]
    assert replies[0][-1] == "I hope I am correct and your name is: Selene."
    assert replies[1] == ["Nice to meet you Selene. Now I have a new friend.", "Where are you from?"]
    assert replies[2] == ["Now I know 1 person from Mexico."]
    assert len(problems) == 1 and "no speech heard" in str(problems[0])
    (learned,) = [a for a in actions[1] if isinstance(a, LearnName)]
    assert learned.name == "Selene"
    assert source.faces.identify(learned.track) == "Selene"  # the face store learned the voice's name
    assert whisper.hints == ("Selene",)  # and the recogniser expects it from now on
    written = sorted((tmp_path / "replies").glob("reply-*.wav"))
    assert len(written) == sum(len(r) for r in replies)
    brain.close()


def test_without_a_microphone_the_missing_device_is_named_before_a_model_loads():
    sd = sounddevice_module()
    spoken = SpokenChat(asr="whisper")
    if any(d.get("max_input_channels", 0) > 0 for d in sd.query_devices()):
        assert spoken.microphone_events() is not None
    else:
        with pytest.raises(DeviceError, match="no microphone: cannot open the default input device"):
            spoken.microphone_events()
    assert spoken._recogniser is None


def test_speak_without_a_loudspeaker_points_to_speak_to():
    sd = sounddevice_module()
    if any(d.get("max_output_channels", 0) > 0 for d in sd.query_devices()):
        assert SpokenChat(asr=None, speak=True).sinks
    else:
        with pytest.raises(DeviceError, match="no loudspeaker.*--speak-to DIR writes the replies as WAV files"):
            SpokenChat(asr=None, speak=True)


def test_listening_without_a_recogniser_is_a_clear_error():
    with pytest.raises(RecogniserError, match="no speech recogniser was chosen"):
        list(SpokenChat(asr=None).audio_events([MEXICO]))
