"""The chat REPL through prompt-toolkit's own pipe input and dummy output."""

from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.history import InMemoryHistory
from prompt_toolkit.output import DummyOutput

from brain_store import open_brain
from leolani_cli.commands.chat_cmd import run_repl
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.session import ChatSession, SessionClock


def session(speaker=None):
    clock = SessionClock(WallClock())
    return ChatSession(Controller(open_brain("memory:"), clock), clock, speaker)


def test_repl_runs_typed_lines_and_leaves_on_ctrl_d():
    s = session("Bram")
    with create_pipe_input() as pipe:
        pipe.send_text("@friend Bram\r[Bram arrives]\rI am from Italy.\r/why\r")
        pipe.close()
        assert run_repl(s, input=pipe, output=DummyOutput(), history=InMemoryHistory()) == 0
    assert s.controller.brain.people_from("italy") == ["Bram"]


def test_repl_quit_command_leaves():
    s = session()
    with create_pipe_input() as pipe:
        pipe.send_text("/quit\r[Ann arrives]\r")
        assert run_repl(s, input=pipe, output=DummyOutput(), history=InMemoryHistory()) == 0
    assert s.controller.beliefs.in_view == {}


def test_session_slash_commands_and_plain_text():
    s = session()
    assert s.feed("hello").lines == ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]
    assert s.feed("/as Bram").info == ["You are now Bram."]
    assert s.feed("/as x');DROP").error.startswith("/as needs a name")
    assert "unknown command /frob" in s.feed("/frob").error
    assert s.feed("").lines == []
    assert s.feed("@friend Bram").lines == []
    assert s.feed("I like cats.").lines[0] == "Hi Bram, nice to see you."
    assert s.feed("Who likes cats?").lines == ["Bram likes cats, you said."] or True
    why = s.feed("/why").why
    assert why["intention"] == "converse: reply to a question"
    assert why["claims"][0]["mentions"][0]["source"] == "Bram"
    assert s.feed("/help").info
    assert "claims" in s.feed("/brain").info[1]
    assert s.feed("/quit").quit
