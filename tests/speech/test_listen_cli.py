"""`leolani listen`: the transcript alone on stdout, --json with confidences and timings, one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from leolani_cli.app import run

from tests.speech.conftest import DATA, MEXICO, SELENE, words

LEOLANI = [sys.executable, "-c", "import sys; from leolani_cli.app import main; sys.argv[0] = 'leolani'; main()"]


def test_listen_prints_the_transcript_alone_as_a_real_subprocess():
    done = subprocess.run([*LEOLANI, "listen", str(SELENE)], capture_output=True, text=True, timeout=300)
    assert (done.returncode, done.stdout) == (0, "My name is Selene.\n"), done.stderr


def test_listen_json_gives_confidences_per_word_and_the_timings(capsys):
    assert run(["listen", "--json", str(DATA / "i-am-from-mexico-22k-stereo.wav")]) == 0
    heard = json.loads(capsys.readouterr().out)
    assert words(heard["text"]) == ["i", "am", "from", "mexico"]  # or "I'm from Mexico."
    assert heard["recogniser"] == "whisper:tiny.en"
    assert words(" ".join(w["word"] for w in heard["words"])) == words(heard["text"])
    assert heard["confidence"] == min(w["confidence"] for w in heard["words"])
    assert len(heard["speech"]) == 1 and heard["audio_seconds"] == pytest.approx(1.37, abs=0.01)
    assert set(heard["timings"]) == {"read", "detect_speech", "load_model", "recognise"}
    assert heard["real_time_factor"] == pytest.approx(heard["timings"]["recognise"] / heard["audio_seconds"], abs=0.01)


def test_listen_with_vosk_streams_through_a_packaged_model(capsys):
    assert run(["listen", "--asr", "vosk:ko", str(MEXICO)]) == 0
    out = capsys.readouterr().out
    assert out.endswith("\n") and out.strip() and out.count("\n") == 1


def _empty(tmp: Path) -> Path:
    (tmp / "empty.wav").write_bytes(b"")
    return tmp / "empty.wav"


def _text(tmp: Path) -> Path:
    (tmp / "notes.wav").write_text("not audio\n")
    return tmp / "notes.wav"


@pytest.mark.parametrize("make, args, message", [
    (_empty, [], "empty.wav is empty"),
    (_text, [], "notes.wav is not a WAV file (it has no RIFF/WAVE header)"),
    (lambda tmp: DATA / "silence.wav", [], "no speech heard in"),
    (lambda tmp: DATA / "clipped.wav", [], "clipped.wav is clipped: 19% of its samples are at full scale"),
    (lambda tmp: tmp / "missing.wav", [], "no such audio file:"),
    (lambda tmp: MEXICO, ["--asr", "siri"], "unknown speech recogniser 'siri'"),
    (lambda tmp: MEXICO, ["--asr", "vosk"], "the vosk recogniser needs a model directory"),
    (lambda tmp: MEXICO, ["--asr", "vosk:/no/such/dir"], "no vosk model directory /no/such/dir"),
    (lambda tmp: MEXICO, ["--asr", "whisper:/no/such/dir"], "no whisper model directory /no/such/dir"),
])
def test_bad_input_is_one_line_on_stderr_and_exit_4(tmp_path, capsys, make, args, message):
    assert run(["listen", *args, str(make(tmp_path))]) == 4
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("leolani: error: ") and captured.err.count("\n") == 1
    assert message in captured.err


def test_a_recogniser_that_is_not_installed_is_named_with_what_to_install(capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "vosk", None)
    assert run(["listen", "--asr", "vosk:ko", str(MEXICO)]) == 4
    err = capsys.readouterr().err
    assert err.startswith("leolani: error: the vosk recogniser needs the vosk package, which is not installed")
    assert err.count("\n") == 1


def test_a_bad_file_is_told_before_any_model_is_loaded():
    # Loading a model takes seconds: a silent file is told at once, with faster-whisper never imported.
    code = ("import sys; from leolani_cli.app import run; "
            f"code = run(['listen', {str(DATA / 'silence.wav')!r}]); "
            "print(code, 'faster_whisper' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.stdout == "4 False\n"
    assert done.stderr == f"leolani: error: no speech heard in {DATA / 'silence.wav'} (it is silent or holds only noise)\n"


def test_listen_without_the_speech_extra_says_which_extra_to_install():
    # As on an install without leolani[speech]: the audio library cannot be imported.
    blocked = [sys.executable, "-c", "import sys; sys.modules['soundfile'] = None; from leolani_cli.app import main; "
                                     "sys.argv[0] = 'leolani'; main()"]
    done = subprocess.run([*blocked, "listen", str(SELENE)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 4
    assert done.stderr == "leolani: error: reading and writing audio needs soundfile: pip install 'leolani[speech]'\n"


def test_listen_expect_spells_a_name_it_otherwise_mishears(tmp_path):
    from leolani_cli.senses.hearing.audio import write_wav
    from leolani_cli.senses.voice.synthesis import open_synthesiser

    wav = tmp_path / "maartje.wav"
    write_wav(open_synthesiser("espeak-ng:en-gb-x-rp").synthesise("Do you know Maartje?"), wav)
    plain = subprocess.run([*LEOLANI, "listen", str(wav)], capture_output=True, text=True, timeout=300)
    hinted = subprocess.run([*LEOLANI, "listen", str(wav), "--expect", "Maartje"], capture_output=True, text=True,
                            timeout=300)
    assert plain.returncode == hinted.returncode == 0, (plain.stderr, hinted.stderr)
    assert "Maartje" not in plain.stdout and "Maartje" in hinted.stdout
    vosk = subprocess.run([*LEOLANI, "listen", str(wav), "--expect", "Maartje", "--asr", "vosk:ko"],
                          capture_output=True, text=True, timeout=300)
    assert vosk.returncode == 4 and vosk.stderr == "leolani: error: vosk:ko cannot be told names to expect " \
                                                   "(--expect needs whisper)\n"
