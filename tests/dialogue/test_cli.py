"""The chat, query and replay commands: real subprocesses and in-process runs; bad input."""

import json
import os
import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import pytest

from brain_store import open_brain
from leolani_cli.app import run
from tests.brain.helpers import say

ROOT = Path(__file__).resolve().parents[2]
LEOLANI = str(Path(sys.executable).with_name("leolani"))
APPENDIX_1 = ROOT / "transcripts" / "appendix-1-meeting-a-new-person.txt"


def leolani(*args, stdin="", env_brain=None, env=None):
    env = dict(os.environ, **(env or {}))
    env.pop("LEOLANI_BRAIN", None)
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
    assert run(["query", "who likes rabbits", "--json", "--brain", brain]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["answer"] == "Bram likes rabbits, Lenka said."
    assert data["claims"][0]["mentions"][0]["source"] == "Lenka"


@pytest.mark.parametrize("args, message", [
    (["query", "   ", "--brain", "memory:"], "the question is empty"),
    (["query", "blorp zax", "--brain", "memory:"], "not a question I understand"),
    (["query", "who likes cats", "--as", "x'); DROP", "--brain", "memory:"], "--as needs a name"),
    (["query", "who likes cats", "--as", "R2D2", "--brain", "memory:"], "--as needs a name"),
    (["chat", "--as", "<script>", "--brain", "memory:"], "--as needs a name"),
    (["chat", "--as", "", "--brain", "memory:"], "--as needs a name"),
    (["parse", "--speaker", "a;b", "hello"], "--speaker needs a name"),
])
def test_bad_input_is_a_one_line_error(args, message, capsys):
    assert run(args) == 4
    err = capsys.readouterr().err
    assert err.startswith("leolani: error: ") and message in err and err.count("\n") == 1 and "Traceback" not in err


def test_as_takes_names_with_spaces_hyphens_and_apostrophes(tmp_path, capsys):
    brain = str(tmp_path / "brain")
    leolani("chat", "--brain", brain, stdin="@friend Lenka\n[Lenka arrives]\nLenka: Bram likes rabbits.\n")
    for typed, shown in (("Anna_Maria", "Anna Maria"), ("Anna Maria", "Anna Maria"), ("O'Neil", "O'Neil"),
                         ("Jean-Luc", "Jean-Luc")):
        assert run(["query", "who likes rabbits", "--as", typed, "--json", "--brain", brain]) == 0
        assert json.loads(capsys.readouterr().out)["speaker"] == shown
    done = leolani("chat", "--as", "Anna_Maria", "--brain", "memory:", stdin="@friend Anna_Maria\nI am from Peru.\n")
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["L: Hi Anna Maria, nice to see you.", "L: Anna Maria, where are you from?",
                                        "L: Nice, I did not know anybody from Peru yet."]


def test_version_comes_from_the_installed_package():
    done = leolani("--version")
    assert (done.returncode, done.stdout, done.stderr) == (0, "leolani 0.1.0\n", "")
    assert done.stdout == f"leolani {metadata.version('leolani')}\n"


COMMANDS = [[], ["chat"], ["query"], ["dump"], ["replay"], ["parse"], ["eval"], ["eval", "nlu"], ["brain"],
            ["brain", "stats"], ["brain", "export"], ["brain", "import"], ["brain", "reset"]]


@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: " ".join(c) or "leolani")
def test_help_shows_no_python_types_after_options(command):
    done = leolani(*command, "--help", env={"COLUMNS": "120"})
    assert done.returncode == 0, done.stderr
    assert re.findall(r"<[\w\[\]|, .]+>", done.stdout) == []
    assert re.search(r"│ --help +Show this message and exit\.", done.stdout)


def test_dump_help_reads_like_typers_help():
    done = leolani("dump", "--help", env={"COLUMNS": "120"})
    assert "<bool>" not in done.stdout and "<str>" not in done.stdout
    # A flag is followed by its help, a value by its metavar.
    assert re.search(r"│ --people +The people she knows\.", done.stdout)
    assert re.search(r"│ --format +FORMAT +table, trig, nquads or jsonld\.", done.stdout)
    assert re.search(r"│ --brain +LOCATION +The brain to use\.", done.stdout)
    assert "[env var: LEOLANI_BRAIN]" in done.stdout


def test_replay_onto_a_brain_writes_the_transcript_into_it(tmp_path, capsys):
    brain = str(tmp_path / "brain")
    assert run(["replay", str(APPENDIX_1), "--brain", brain]) == 0
    assert capsys.readouterr().out == f"PASS {APPENDIX_1}\n"
    assert run(["query", "where is Selene from", "--brain", brain]) == 0
    assert capsys.readouterr().out == "Selene is from Mexico, Selene said.\n"


def test_replay_does_not_read_leolani_brain(tmp_path):
    brain = tmp_path / "brain"
    done = leolani("replay", str(APPENDIX_1), env_brain=str(brain))
    assert done.stdout == f"PASS {APPENDIX_1}\n"
    assert not brain.exists()


def test_parse_with_a_brain_knows_its_friends_as_people(tmp_path, capsys):
    brain = str(tmp_path / "brain")
    leolani("chat", "--brain", brain, stdin="@friend Bram\n")
    assert run(["parse", "--json", "I like bram"]) == 0
    assert json.loads(capsys.readouterr().out)["triples"][0]["types"]["object"] == []
    assert run(["parse", "--json", "--brain", brain, "I like bram"]) == 0
    assert json.loads(capsys.readouterr().out)["triples"][0]["types"]["object"] == ["person"]


def test_query_strips_terminal_control_sequences_from_stored_names(tmp_path, capsys):
    brain = str(tmp_path / "brain")
    with open_brain(brain) as b:
        say(b, "Lenka", "Bo\x1b]0;owned\x07b\x1b[2J\u202e", "like", "rabbit", text="Bob likes rabbits")
    assert run(["query", "who likes rabbits", "--brain", brain]) == 0
    assert capsys.readouterr().out == "Bob likes rabbits, Lenka said.\n"
    # JSON keeps the data as stored: its escapes are not terminal control sequences.
    assert run(["query", "who likes rabbits", "--json", "--brain", brain]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and json.loads(out)["claims"][0]["claim"].startswith("Bo\x1b]0;owned")


def test_no_module_imports_the_app_and_no_command_needs_it():
    # The app imports the commands; a command importing the app back would be a circle.
    importing_the_app = re.compile(r"^\s*(?:from leolani_cli\.app import|import leolani_cli\.app|from leolani_cli import .*\bapp\b)", re.M)
    for module in (ROOT / "leolani_cli").rglob("*.py"):
        assert not importing_the_app.search(module.read_text(encoding="utf-8")), module
    script = ("import sys, importlib\n"
              "for name in ('brain_cmd', 'chat_cmd', 'chat_completion', 'dump_cmd', 'eval_cmd', 'parse_cmd',"
              " 'query_cmd', 'replay_cmd'):\n"
              "    importlib.import_module('leolani_cli.commands.' + name)\n"
              "print('leolani_cli.app' in sys.modules)\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stdout) == (0, "False\n"), done.stderr


def test_a_query_loads_no_rich_prompt_toolkit_or_pyvis(tmp_path):
    brain = str(tmp_path / "brain")
    leolani("chat", "--brain", brain, stdin="@friend Lenka\n[Lenka arrives]\nLenka: Bram likes rabbits.\n")
    script = ("import sys\nfrom leolani_cli.app import run\n"
              f"assert run(['query', 'who likes rabbits', '--brain', {brain!r}]) == 0\n"
              "print(sorted({m.split('.')[0] for m in sys.modules} & {'rich', 'prompt_toolkit', 'pyvis', 'jinja2'}))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stdout) == (0, "Bram likes rabbits, Lenka said.\n[]\n"), done.stderr


def test_a_brain_path_that_is_a_file_is_a_one_line_error(tmp_path):
    path = tmp_path / "file"
    path.write_text("not a brain")
    done = leolani("query", "who likes cats", "--brain", str(path))
    assert done.returncode != 0
    assert "Traceback" not in done.stderr and done.stderr.count("\n") == 1


def test_piped_chat_reports_malformed_lines_and_keeps_the_rest(tmp_path):
    brain = str(tmp_path / "brain")
    done = leolani("chat", "--brain", brain, stdin="@friend Bram\n[Bram dances]\n\n[Bram arrives]\n/nonsense\nBram: I like cats.\n")
    assert done.returncode == 0  # each bad line is told and the chat goes on: it has done its job
    assert "<stdin>:2: unknown event" in done.stderr
    assert "unknown command /nonsense" in done.stderr
    assert "Traceback" not in done.stderr
    again = leolani("query", "who likes cats", "--brain", brain)
    assert again.stdout == "Bram likes cats, Bram said.\n"


def test_piped_chat_reads_a_line_that_is_not_utf8_with_replacements_and_goes_on():
    done = subprocess.run([LEOLANI, "chat", "--brain", "memory:"], capture_output=True, timeout=120,
                          input=b"@friend Bram\nBram: I like \xff\xfe cats.\nBram: I am from Italy.\nWhere is Bram from?\n")
    assert done.returncode == 0
    assert done.stderr.decode() == "leolani: error: <stdin>:2: not UTF-8; read with replacement characters\n"
    assert done.stdout.decode().splitlines()[-1] == "L: You are from Italy, you said."


def test_piped_chat_prints_what_help_brain_and_why_show():
    done = leolani("chat", "--brain", "memory:", stdin="@friend Bram\nBram: I like cats.\nWho likes cats?\n/brain\n/why\n/help\n")
    assert done.returncode == 0, done.stderr
    out = done.stdout.splitlines()
    assert "brain: memory: (memory)" in out
    assert "2 claims, 2 mentions, 1 person, 1 friend, 1 chat, 1 observation" in out
    assert "converse: reply to a question" in out
    assert any(line.startswith("/look IMAGE  show her a picture") for line in out)


def test_replay_of_a_pattern_that_never_ends_matching_is_one_line_error(tmp_path, capsys):
    name = "A" + "a" * 40
    path = tmp_path / "slow.txt"
    path.write_text(f"# t\n@lenient\n[{name} arrives]\n{name}: My name is {name}.\nL~ nice to meet you (a|aa)+b\n",
                    encoding="utf-8")
    assert run(["replay", str(path)]) == 4
    err = capsys.readouterr().err
    assert err.startswith(f"leolani: error: {path}:5: the pattern took longer than 1 s") and err.count("\n") == 1
