"""The chat, query and replay commands: real subprocesses and in-process runs; bad input."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from leolani_cli.app import run

ROOT = Path(__file__).resolve().parents[2]
LEOLANI = str(Path(sys.executable).with_name("leolani"))
APPENDIX_1 = ROOT / "transcripts" / "appendix-1-meeting-a-new-person.txt"


def leolani(*args, stdin="", env_brain=None):
    env = dict(os.environ)
    if env_brain:
        env["LEOLANI_BRAIN"] = env_brain
    return subprocess.run([LEOLANI, *args], input=stdin, capture_output=True, text=True, env=env, timeout=120)


def test_replay_passes_the_appendix_in_a_subprocess():
    done = leolani("replay", str(APPENDIX_1))
    assert done.returncode == 0, done.stderr
    assert done.stdout == f"PASS {APPENDIX_1}\n"


def test_replay_exits_1_with_a_diff_when_a_transcript_fails(tmp_path, capsys):
    bad = tmp_path / "bad.txt"
    bad.write_text("[Selene arrives]\nL: Go away.\n", encoding="utf-8")
    assert run(["replay", str(bad)]) == 1
    out = capsys.readouterr().out
    assert out.splitlines()[0] == f"FAIL {bad}"
    assert "- 2: L: Go away." in out


def test_replay_of_a_malformed_transcript_is_one_line_error(tmp_path, capsys):
    bad = tmp_path / "bad.txt"
    bad.write_text("[Selene arrives]\n[Selene dances]\n", encoding="utf-8")
    assert run(["replay", str(bad)]) == 4
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{bad}:2: unknown event" in err and "Traceback" not in err


def test_piped_chat_prints_only_the_robot_lines():
    lines = [l for l in APPENDIX_1.read_text().splitlines() if not l.startswith("L:")]
    done = leolani("chat", "--brain", "memory:", stdin="\n".join(lines) + "\n")
    assert done.returncode == 0, done.stderr
    expected = [l for l in APPENDIX_1.read_text().splitlines() if l.startswith("L:")]
    assert done.stdout.splitlines() == expected


def test_a_second_chat_session_remembers_the_first(tmp_path):
    brain = str(tmp_path / "brain")
    first = leolani("chat", "--brain", brain, stdin="[Ann arrives]\nAnn: My name is Ann.\nAnn: I am from Peru.\n")
    assert first.returncode == 0, first.stderr
    second = leolani("chat", "--brain", brain, stdin="[Ann arrives]\nAnn: Where am I from?\n")
    assert second.stdout.splitlines() == ["L: Greetings Ann. Nice to see you again.", "L: You are from Peru, you said."]


def test_query_answers_with_sources_and_json(tmp_path, capsys):
    brain = str(tmp_path / "brain")
    leolani("chat", "--brain", brain, stdin="@friend Lenka\n[Lenka arrives]\nLenka: Bram likes rabbits.\n")
    assert run(["query", "who likes rabbits", "--brain", brain]) == 0
    assert capsys.readouterr().out == "Bram likes rabbits, Lenka said.\n"
    import json

    assert run(["query", "who likes rabbits", "--json", "--brain", brain]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["answer"] == "Bram likes rabbits, Lenka said."
    assert data["claims"][0]["mentions"][0]["source"] == "Lenka"


@pytest.mark.parametrize("args, message", [
    (["query", "   ", "--brain", "memory:"], "the question is empty"),
    (["query", "blorp zax", "--brain", "memory:"], "not a question I understand"),
    (["query", "who likes cats", "--as", "x'); DROP", "--brain", "memory:"], "--as needs a name"),
    (["chat", "--as", "<script>", "--brain", "memory:"], "--as needs a name"),
])
def test_bad_input_is_a_one_line_error(args, message, capsys):
    assert run(args) == 4
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def test_a_brain_path_that_is_a_file_is_a_one_line_error(tmp_path):
    path = tmp_path / "file"
    path.write_text("not a brain")
    done = leolani("query", "who likes cats", "--brain", str(path))
    assert done.returncode != 0
    assert "Traceback" not in done.stderr and done.stderr.count("\n") == 1


def test_piped_chat_reports_malformed_lines_and_keeps_the_rest(tmp_path):
    brain = str(tmp_path / "brain")
    done = leolani("chat", "--brain", brain, stdin="@friend Bram\n[Bram dances]\n\n[Bram arrives]\n/nonsense\nBram: I like cats.\n")
    assert done.returncode == 4
    assert "<stdin>:2: unknown event" in done.stderr
    assert "unknown command /nonsense" in done.stderr
    assert "Traceback" not in done.stderr
    again = leolani("query", "who likes cats", "--brain", brain)
    assert again.stdout == "Bram likes cats, Bram said.\n"
