"""The recognisers: one contract over every registered one, chosen by name, and clear errors."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from leolani_cli.senses.errors import RecogniserError
from leolani_cli.senses.hearing.audio import RATE, read_wav
from leolani_cli.senses.hearing.listening import speech_of
from leolani_cli.senses.hearing.recognition import RECOGNISERS, Transcript, open_recogniser, parse_spec, text_confidence

from tests.speech.conftest import DATA, MEXICO, SELENE, YES, joined, words


@pytest.fixture(params=sorted(RECOGNISERS))
def recogniser(request):
    # Every registered recogniser keeps the same promises; vosk over the Korean model a package ships.
    return request.getfixturevalue({"whisper": "whisper", "vosk": "vosk_ko"}[request.param])


def test_every_recogniser_gives_words_with_confidences_inside_the_utterance(recogniser):
    audio, _ = speech_of(read_wav(MEXICO))
    transcript = recogniser.transcribe(audio)
    assert isinstance(transcript, Transcript) and transcript.text
    assert transcript.recogniser == recogniser.name
    assert transcript.words
    for word in transcript.words:
        assert 0.0 <= word.confidence <= 1.0
        assert 0.0 <= word.start <= word.end <= audio.seconds + 0.05
    assert transcript.confidence == min(w.confidence for w in transcript.words)


@pytest.mark.parametrize("path, expected", [(SELENE, "my name is selene"), (YES, "yes that is my name"),
                                            (MEXICO, "i am from mexico")])
def test_whisper_hears_the_appendix_sentences_exactly(whisper, path, expected):
    audio, _ = speech_of(read_wav(path))
    assert words(whisper.transcribe(audio).text) == expected.split()


@pytest.mark.parametrize("name", ["i-am-from-mexico-8k.wav", "i-am-from-mexico-22k-stereo.wav"])
def test_whisper_hears_resampled_audio_as_well(whisper, name):
    audio, _ = speech_of(read_wav(DATA / name))
    assert words(whisper.transcribe(audio).text) == ["i", "am", "from", "mexico"]


def test_a_name_is_the_word_whisper_is_least_sure_of(whisper):
    transcript = whisper.transcribe(speech_of(read_wav(SELENE))[0])
    name = next(w for w in transcript.words if words(w.text) == ["selene"])
    assert transcript.confidence == name.confidence < 0.6


def test_vosk_streams_english_through_the_korean_model_into_hangul(vosk_ko):
    # The Korean model cannot know English; what matters is that loading and streaming really run.
    transcript = vosk_ko.transcribe(speech_of(read_wav(SELENE))[0])
    assert vosk_ko.name == "vosk:ko"
    assert any("\uac00" <= ch <= "\ud7a3" for ch in transcript.text)


def test_a_text_is_as_confident_as_its_weakest_word():
    assert text_confidence([0.9, 0.31, 0.99], fallback=0.8) == 0.31
    assert text_confidence([], fallback=0.8) == 0.8


@pytest.mark.parametrize("spec, message", [
    ("", "unknown speech recogniser ''"),
    ("google", "unknown speech recogniser 'google': choose one of vosk, whisper"),
    ("vosk", "the vosk recogniser needs a model directory: download an English model"),
    ("vosk:/no/such/model", "no vosk model directory /no/such/model"),
    ("whisper:/no/such/model", "no whisper model directory /no/such/model"),
])
def test_a_bad_recogniser_spec_is_one_clear_error(spec, message):
    with pytest.raises(RecogniserError) as error:
        open_recogniser(spec)
    assert str(error.value).startswith(message) and "\n" not in str(error.value)


def test_a_directory_without_a_model_is_named(tmp_path):
    with pytest.raises(RecogniserError, match="holds no whisper model"):
        open_recogniser(f"whisper:{tmp_path}")
    with pytest.raises(RecogniserError, match="is not a vosk model directory"):
        open_recogniser(f"vosk:{tmp_path}")


def test_a_broken_whisper_model_is_said_to_be_unloadable(tmp_path):
    (tmp_path / "model.bin").write_bytes(b"not a model")
    with pytest.raises(RecogniserError, match="cannot load the whisper model in"):
        open_recogniser(f"whisper:{tmp_path}")


def test_a_recogniser_whose_library_is_not_installed_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "faster_whisper", None)  # None in sys.modules: the import fails
    with pytest.raises(RecogniserError, match=r"the whisper recogniser needs the faster-whisper package.*pip install"):
        open_recogniser("whisper")


def test_the_model_part_of_a_spec_keeps_its_colons():
    assert parse_spec("Whisper:C:/models/small.en") == ("whisper", "C:/models/small.en")
    assert parse_spec("vosk") == ("vosk", None)


def test_vosk_is_imported_only_when_it_is_chosen():
    # Imported before NAOqi's qi, vosk aborts the process: nothing else may import it.
    code = ("import sys; import leolani_cli.app; "
            "import leolani_cli.senses.hearing.listening, leolani_cli.senses.hearing.microphone, "
            "leolani_cli.senses.voice.sinks, leolani_cli.senses.hearing.recognisers.whisper; "
            "print('vosk' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"


@pytest.mark.parametrize("name", ["Wiebke", "Maartje"])
def test_whisper_told_the_names_to_expect_spells_a_name_it_otherwise_mishears(whisper, name):
    from leolani_cli.senses.hearing.recognition import expect
    from leolani_cli.senses.voice.synthesis import open_synthesiser

    speech, _ = speech_of(open_synthesiser("espeak-ng:en-gb-x-rp").synthesise(f"Do you know {name}?"))
    unhinted = whisper.transcribe(speech)
    assert name.casefold() not in unhinted.text.casefold()  # tiny.en alone hears other words
    assert expect(whisper, ["Leolani", name, "Bram"]) and whisper.hints == ("Leolani", name, "Bram")
    expect(whisper, [name.upper()])  # a name is expected once, whatever its case
    assert whisper.hints == ("Leolani", name, "Bram")
    hinted = whisper.transcribe(speech)
    assert words(hinted.text) == ["do", "you", "know", name.casefold()]
    assert words(hinted.words[-1].text) == [name.casefold()]


def test_vosk_takes_no_names_to_expect(vosk_ko):
    from leolani_cli.senses.hearing.recognition import expect

    assert expect(vosk_ko, ["Selene"]) is False


def test_a_closing_segment_whisper_thinks_silent_is_made_up_and_a_sure_one_is_not():
    from types import SimpleNamespace

    from leolani_cli.senses.hearing.recognisers.whisper import _made_up

    def segment(no_speech: float, logprob: float):
        return SimpleNamespace(no_speech_prob=no_speech, avg_logprob=logprob)

    assert _made_up(segment(0.72, -0.98)) and _made_up(segment(0.62, -0.66))  # "Thank you.", "We'll see you..."
    assert _made_up(segment(0.34, -1.0))  # maybe silence, and unsure of its words
    assert not _made_up(segment(0.34, -0.4)) and not _made_up(segment(0.05, -1.2))  # speech Whisper is sure of


class _Counted:
    """The real CTranslate2 model, counting the calls of its encoder and decoder."""

    def __init__(self, model) -> None:
        self._model = model
        self.calls = {"encode": 0, "generate": 0}

    def __getattr__(self, name: str):
        method = getattr(self._model, name)
        if name not in self.calls:
            return method

        def counted(*args, **kwargs):
            self.calls[name] += 1
            return method(*args, **kwargs)
        return counted


def test_whisper_encodes_and_decodes_an_utterance_once_with_names_expected_or_not(whisper):
    # The names as a prompt used to make faster-whisper's loop start a second 30 s window after the
    # speech, encoding and decoding silence: twice the time for the same words.
    from leolani_cli.senses.hearing.recognition import expect

    speeches = [speech_of(read_wav(path))[0] for path in (SELENE, YES, MEXICO)]
    model = whisper._model.model
    counted = whisper._model.model = _Counted(model)
    try:
        for hints in ([], ["Selene", "Bram", "Lenka", "Piek", "Jaap", "Suzana", "Thomas", "Maria", "Ann"]):
            expect(whisper, hints)
            for speech in speeches:
                assert whisper.transcribe(speech).text
        assert counted.calls == {"encode": 6, "generate": 6}
    finally:
        whisper._model.model = model


def test_whisper_hears_no_words_in_silence(whisper):
    from leolani_cli.senses.hearing.audio import Audio

    assert whisper.transcribe(Audio(np.zeros(RATE, np.float32))).text == ""


def test_whisper_hears_audio_longer_than_its_window_to_the_end(whisper):
    # 13 sentences over 45 s: beyond one 30 s window, faster-whisper's own loop takes over.
    audio = joined(*[part for _ in range(13) for part in (MEXICO, 2.0)])
    transcript = whisper.transcribe(audio)
    assert audio.seconds > 40 and words(transcript.text).count("mexico") >= 12
    assert transcript.words[-1].end > 40


def test_encoding_only_the_speech_hears_what_the_whole_window_hears(whisper):
    # The rest of the 30 s window is the encoding of silence alone: on these sentences it changes no word.
    for path in (SELENE, YES, MEXICO):
        speech = speech_of(read_wav(path))[0]
        short = whisper.transcribe(speech)
        whisper.short_window = False
        try:
            whole = whisper.transcribe(speech)
        finally:
            whisper.short_window = True
        # (A word's probability may move: "is" in "Yes, that is my name." is 0.95 against 0.55.)
        assert words(short.text) == words(whole.text)
