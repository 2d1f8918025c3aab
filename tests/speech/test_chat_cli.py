"""`leolani chat --audio/--mic/--speak-to`: a spoken conversation as a user runs it."""

from __future__ import annotations

import subprocess
import sys

from tests.speech.conftest import DATA, MEXICO, SELENE, YES

LEOLANI = [sys.executable, "-c", "import sys; from leolani_cli.app import main; sys.argv[0] = 'leolani'; main()"]


def chat(*args: str, stdin: str = "") -> subprocess.CompletedProcess:
    return subprocess.run([*LEOLANI, "chat", "--brain", "memory:", *args], input=stdin, capture_output=True,
                          text=True, timeout=600)


def test_meeting_a_new_person_from_audio_files_with_the_replies_written_as_wav(tmp_path):
    replies = tmp_path / "replies"
    done = chat("--audio", str(SELENE), "--audio", str(YES), "--audio", str(MEXICO), "--speak-to", str(replies))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("heard (0.") and lines[0].endswith("My name is Selene.")
    said = [line for line in lines if line.startswith("L: ")]
    assert said == [
        "L: Hi there, I would like to know you.",
        "L: My name is Leolani, what is your name?",
        "L: I hope I am correct and your name is: Selene.",  # the recogniser was not sure of the name
        "L: Nice to meet you Selene. Now I have a new friend.",
        "L: Where are you from?",
        "L: Now I know 1 person from Mexico.",
    ]
    assert sorted(p.name for p in replies.iterdir()) == [f"reply-{n:04}.wav" for n in range(1, 7)]


def test_a_file_that_cannot_be_heard_is_told_and_the_turns_go_on():
    done = chat("--audio", str(DATA / "silence.wav"), "--audio", str(SELENE))
    assert done.returncode == 0  # told, and the turns went on: as a line that cannot be read
    assert done.stderr.startswith("leolani: error: no speech heard in") and done.stderr.count("\n") == 1
    assert "L: Hi there, I would like to know you." in done.stdout.splitlines()


def test_speech_options_that_cannot_be_had_are_one_line_errors():
    for args, message in [
        (("--mic", "--audio", str(SELENE)), "leolani: error: --mic and --audio: choose one\n"),
        (("--asr", "nope", "--audio", str(SELENE)), "leolani: error: unknown speech recogniser 'nope'"),
        (("--audio", "/no/such.wav"), "leolani: error: no such audio file: /no/such.wav\n"),
    ]:
        done = chat(*args)
        assert done.returncode == 4 and done.stderr.startswith(message), (args, done.stderr)
        assert "Traceback" not in done.stderr


def test_typed_lines_get_their_replies_written_as_wav_too(tmp_path):
    done = chat("--speak-to", str(tmp_path), stdin="Hello\n")
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["L: Hi there, I would like to know you.",
                                        "L: My name is Leolani, what is your name?"]
    assert len(list(tmp_path.glob("reply-*.wav"))) == 2


def test_replies_in_the_pyttsx3_voice(tmp_path):
    done = chat("--speak-to", str(tmp_path), "--voice", "pyttsx3:en-us", stdin="Hello\n")
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["L: Hi there, I would like to know you.",
                                        "L: My name is Leolani, what is your name?"], done  # nothing pyttsx3 printed
    assert len(list(tmp_path.glob("reply-*.wav"))) == 2
    unknown = chat("--speak-to", str(tmp_path), "--voice", "pyttsx3:xx-nowhere", stdin="Hello\n")
    assert unknown.returncode == 4, unknown
    assert unknown.stderr.startswith("leolani: error: pyttsx3 has no voice 'xx-nowhere'"), unknown
