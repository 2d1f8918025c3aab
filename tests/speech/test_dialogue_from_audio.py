"""Meeting a new person (the paper's first appendix dialogue) from audio, through a real Controller and Loop.

Selene's lines are WAV files; the recogniser hears "Selene" with low confidence, so Leolani
confirms the name before she learns it, as in the paper.
"""

from __future__ import annotations

from datetime import datetime

import numpy as np
import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import FaceAppears, LearnName, Say, Source, said
from leolani_cli.senses.errors import AudioError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.listening import audio_turns
from leolani_cli.senses.hearing.audio import Audio
from leolani_cli.senses.hearing.microphone import BLOCK_FRAMES, Microphone, wav_stream
from leolani_cli.senses.voice.sinks import Loudspeaker, WavReplies
from leolani_cli.senses.voice.synthesis import open_synthesiser

from tests.speech.conftest import DATA, MEXICO, SELENE, YES, joined, words

HELLO = ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]
MEETING = [
    ["I hope I am correct and your name is: Selene."],
    ["Nice to meet you Selene. Now I have a new friend.", "Where are you from?"],
    ["Now I know 1 person from Mexico."],
]


@pytest.fixture
def brain():
    b = open_brain("memory:")
    yield b
    b.close()


@pytest.fixture
def clock():
    return TranscriptClock(datetime(2018, 5, 12, 10))


def test_an_unknown_face_is_met_from_audio_turns_and_the_low_confidence_name_confirmed(brain, clock, whisper):
    loop = Loop(Controller(brain, clock))
    assert said(loop.step(FaceAppears("t1"))) == HELLO
    replies, learned = [], []
    for utterance in audio_turns([SELENE, YES, MEXICO], whisper, now=clock.now):
        assert utterance.source is Source.SPEECH_RECOGNISER and utterance.track is None
        actions = loop.step(utterance)
        replies.append(said(actions))
        learned += [a for a in actions if isinstance(a, LearnName)]
    assert replies == MEETING
    assert learned == [LearnName("t1", "Selene")]
    assert brain.is_friend("Selene")


def test_with_nobody_in_view_the_voice_is_met_as_someone_new(brain, clock, whisper):
    loop = Loop(Controller(brain, clock))
    turns = audio_turns([SELENE, YES, MEXICO], whisper, now=clock.now)
    first = said(loop.step(next(turns)))
    assert first == HELLO + MEETING[0]
    assert [said(loop.step(u)) for u in turns] == MEETING[1:]
    assert brain.is_friend("Selene")


def test_a_file_that_cannot_be_heard_is_reported_and_the_turns_go_on(brain, clock, whisper, tmp_path):
    (tmp_path / "empty.wav").write_bytes(b"")
    problems = []
    turns = list(audio_turns([tmp_path / "empty.wav", DATA / "silence.wav", MEXICO], whisper,
                             on_error=problems.append))
    assert [str(p) for p in problems] == [f"{tmp_path / 'empty.wav'} is empty",
                                          f"no speech heard in {DATA / 'silence.wav'} (it is silent or holds only noise)"]
    assert [words(t.text) for t in turns] == [["i", "am", "from", "mexico"]]
    with pytest.raises(AudioError, match="is empty"):
        list(audio_turns([tmp_path / "empty.wav"], whisper))


def test_the_meeting_from_the_microphone_with_spoken_replies_written_as_wav(brain, clock, whisper, tmp_path):
    # The whole way round: a microphone stream at real-time pace in, the loop, replies out as WAV files.
    loop = Loop(Controller(brain, clock), [WavReplies(tmp_path, open_synthesiser("espeak-ng"))])
    loop.step(FaceAppears("t1"))
    microphone = Microphone(whisper, now=clock.now, stream=wav_stream(joined(0.3, SELENE, 1.5, YES, 1.5, MEXICO, 0.5)))
    replies = [said(actions) for _, actions in loop.run(microphone.events())]
    assert replies == MEETING
    assert len(list(tmp_path.glob("reply-*.wav"))) == len(HELLO) + sum(len(r) for r in MEETING)


def _into(microphone: Microphone, audio) -> None:
    """The room's sound reaching the microphone: its stream callback, block by block."""
    pcm = (np.clip(audio.samples, -1, 1) * 32767).astype("int16")
    for offset in range(0, len(pcm), BLOCK_FRAMES):
        block = pcm[offset:offset + BLOCK_FRAMES]
        microphone.callback(block.reshape(-1, 1), len(block), None, None)


@pytest.mark.parametrize("shared_gate", [True, False])
def test_her_spoken_reply_does_not_reach_her_own_microphone(whisper, shared_gate):
    # The loudspeaker plays into the room the microphone hears. With the gate it shuts shared with
    # the microphone her words are dropped; with a gate of its own (the control) she hears herself.
    gate = SpeakingGate(tail=0.0)
    microphone = Microphone(whisper, gate=gate)
    speaker = Loudspeaker(open_synthesiser("espeak-ng:en-us"), gate if shared_gate else SpeakingGate(tail=0.0),
                          play=lambda audio: _into(microphone, audio))
    speaker.act(Say("What is your name?"))
    _into(microphone, joined(1.0, SELENE, 1.0))
    microphone._stream = wav_stream(Audio(np.zeros(0, np.float32)))  # the stream has played out: it ends
    # Only the first words are compared: tiny.en spells the name by where the cut falls (Selene, Zelene).
    heard = [words(u.text)[:3] for u in microphone.events()]
    if shared_gate:
        assert heard == [["my", "name", "is"]]
        assert microphone.dropped_blocks > 0
    else:
        assert heard == [["what", "is", "your"], ["my", "name", "is"]]
