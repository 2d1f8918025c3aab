"""The chat REPL through prompt-toolkit's own pipe input and a plain-text output read back.

`run_repl` prints its replies with Rich through the prompt's output, so the output holds both the
prompt's redrawing and what the REPL printed; `printed` keeps the second: every line that is not
the prompt, its echo or the status bar.
"""

from __future__ import annotations

import io
import re

from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.history import InMemoryHistory
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import create_output

from brain_store import open_brain
from leolani_cli.commands.chat_cmd import run_repl
from leolani_cli.commands.chat_completion import ChatCompleter
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.session import ChatSession, SessionClock
from tests.brain.helpers import say


def session(speaker=None):
    clock = SessionClock(WallClock())
    return ChatSession(Controller(open_brain("memory:"), clock), clock, speaker)


def repl(chat: ChatSession, typed: str) -> tuple[int, list[str]]:
    """Runs the REPL on the typed keys; returns its exit code and the lines it printed."""
    screen = io.StringIO()
    with create_pipe_input() as pipe:
        pipe.send_text(typed)
        pipe.close()
        code = run_repl(chat, input=pipe, output=create_output(stdout=screen), history=InMemoryHistory())
    return code, printed(screen.getvalue())


def printed(screen: str) -> list[str]:
    lines = [line.strip("\r") for line in screen.replace("\r\n", "\n").split("\n")]
    prompt = ("you>", "Bram>", "Ann>", "Lenka>")
    return [line.rstrip() for line in lines
            if line.strip() and not line.lstrip().startswith(prompt) and not line.startswith(" in view:")]


def test_repl_prints_the_robot_lines_and_leaves_on_ctrl_d():
    s = session("Bram")
    code, lines = repl(s, "@friend Bram\r[Bram arrives]\rI am from Italy.\r")
    assert code == 0
    assert lines == ["L: Hi Bram, nice to see you.", "L: Bram, where are you from?",
                     "L: Nice, I did not know anybody from Italy yet."]
    assert s.controller.brain.people_from("italy") == ["Bram"]


def test_repl_why_prints_the_intention_and_the_sources_of_the_last_answer():
    s = session("Bram")
    _, lines = repl(s, "@friend Bram\r[Bram arrives]\rI like cats.\rWho likes cats?\r/why\r")
    said = lines.index("L: You like cats, you said.")
    # The tree is as wide as the prompt's output (80 columns), so the mention wraps.
    why = [re.sub(r"\d{4}-\d\d-\d\d \d\d:\d\d:\d\d", "TIME", line) for line in lines[said + 1:]]
    assert why == [
        "converse: reply to a question",
        "├── desire: answer what she is asked, with her sources",
        "├── because: Bram asked a question",
        "└── last answer",
        "    └── claim: Bram like cat",
        '        └── Bram (person) at TIME "I like cats.": POSITIVE,',
        "            CERTAIN, POSITIVE",
    ]


def test_repl_prints_errors_and_command_output_and_goes_on():
    _, lines = repl(session(), "[Bram arrives\r/as Bram\r/frob\r")
    # The output is 80 columns wide: the long error wraps onto a second line.
    assert [lines[0] + " " + lines[1], *lines[2:]] == ["error: <input>:1: unknown event '[Bram arrives': use [NAME arrives], [NAME leaves] or [sees LABEL [CONF] [#ID]]",
                     "You are now Bram.", "error: unknown command /frob: try /help"]


def test_repl_meets_the_person_at_the_keyboard_when_nobody_is_named():
    _, lines = repl(session(), "hello\r")
    assert lines == ["L: Hi there, I would like to know you.", "L: My name is Leolani, what is your name?"]


def test_repl_quit_command_leaves_before_the_next_line():
    s = session()
    code, lines = repl(s, "/quit\r[Ann arrives]\r")
    assert code == 0 and lines == []
    assert s.controller.beliefs.in_view == {}


def test_repl_does_not_print_terminal_escapes_from_the_brain():
    s = session("Ann")
    # As if imported from someone else's RDF: a name that retitles the terminal and clears it.
    say(s.controller.brain, "Lenka", "Bo\x1b]0;owned\x07b\x1b[2J", "like", "cat", text="Bob likes cats")
    _, lines = repl(s, "@friend Ann\r[Ann arrives]\rWho likes cats?\r")
    assert lines[-1] == "L: Bob likes cats, Lenka said."


def test_session_slash_commands_and_plain_text():
    s = session()
    assert s.feed("hello").lines == ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]
    assert s.feed("/as Bram").info == ["You are now Bram."]
    assert s.feed("/as x');DROP").error.startswith("/as needs a name")
    assert s.feed("/frob").error == "unknown command /frob: try /help"
    assert s.feed("").lines == []
    assert s.feed("@friend Bram").lines == []
    assert s.feed("I like cats.").lines == ["Hi Bram, nice to see you.", "Bram, where are you from?"]
    assert s.feed("Who likes cats?").lines == ["You like cats, you said."]
    why = s.feed("/why").why
    assert why["intention"] == "converse: reply to a question"
    assert [m["source"] for m in why["claims"][0]["mentions"]] == ["Bram"]
    assert s.feed("/help").info[0].startswith("/help")
    assert s.feed("/brain").info[1].startswith("2 claims, 2 mentions")
    assert s.feed("/quit").quit


def completions(completer: ChatCompleter, text: str, tab: bool = False) -> list[tuple[str, str]]:
    """What the completer offers for the text before the cursor: (the whole word, as displayed)."""
    document = Document(text)
    offered = completer.get_completions(document, CompleteEvent(completion_requested=tab))
    return [(text[:len(text) + c.start_position] + c.text, c.display_text) for c in offered]


def test_tab_completes_slash_commands_and_the_names_for_as():
    completer = ChatCompleter(["Lenka", "Anna Maria", "Zoë"])
    assert [word for word, _ in completions(completer, "/")] == ["/help", "/as", "/why", "/brain", "/look", "/quit"]
    assert completions(completer, "/a") == [("/as", "/as")]
    assert [word for word, _ in completions(completer, "/as ")] == ["/as Anna Maria", "/as Lenka", "/as Zoë"]
    assert completions(completer, "/as an") == [("/as Anna Maria", "Anna Maria")]
    assert completions(completer, "/why ") == []


def test_tab_completes_the_file_to_look_at(tmp_path, monkeypatch):
    (tmp_path / "cat.png").write_bytes(b"")
    (tmp_path / "notes").mkdir()
    monkeypatch.chdir(tmp_path)
    completer = ChatCompleter()
    assert sorted(word for word, _ in completions(completer, "/look ")) == ["/look cat.png", "/look notes"]
    assert completions(completer, "/look ca") == [("/look cat.png", "cat.png")]


def test_tab_completes_the_events_of_the_transcript_language():
    completer = ChatCompleter(["Lenka", "Anna Maria", "O'Neil"], ["cat", "teddy bear"])
    assert completions(completer, "[L") == [("[Lenka arrives]", "[Lenka arrives]"), ("[Lenka leaves]", "[Lenka leaves]")]
    # A transcript NAME joins words with _; O'Neil cannot be written as one, so no event is offered.
    assert [word for word, _ in completions(completer, "[")] == [
        "[Anna_Maria arrives]", "[Anna_Maria leaves]", "[Lenka arrives]", "[Lenka leaves]",
        "[sees cat]", "[sees teddy bear]", "[sees "]
    assert completions(completer, "[sees t") == [("[sees teddy bear]", "[sees teddy bear]")]
    assert completions(completer, "[se")[-1] == ("[sees ", "[sees LABEL]")


def test_tab_completes_names_she_knows_in_what_is_said():
    completer = ChatCompleter(["Lenka", "Zoë", "O'Neil"])
    assert completions(completer, "Where is Zo") == [("Where is Zoë", "Zoë")]
    assert completions(completer, "I met O'N") == [("I met O'Neil", "O'Neil")]
    assert completions(completer, "hello ") == []  # typing a space opens no menu
    assert [word for word, _ in completions(completer, "hello ", tab=True)] == ["hello Lenka", "hello O'Neil", "hello Zoë"]


def test_the_completer_learns_friends_and_seen_things_from_the_brain():
    s = session("Lenka")
    for line in ("@friend Lenka", "@friend Anna_Maria", "[sees teddy bear 0.8 #1]"):
        s.feed(line)
    completer = ChatCompleter()
    completer.learn_from(s.controller.brain)
    assert completer.names == ["Anna Maria", "Lenka"]
    assert completions(completer, "[sees t") == [("[sees teddy bear]", "[sees teddy bear]")]
    assert completions(completer, "/as A") == [("/as Anna Maria", "Anna Maria")]
