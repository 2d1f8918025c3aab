"""The chat session over the port: a transcript piped into `leolani chat` says what its replay says,
and the person at the keyboard is met as a face."""

import subprocess
import sys
from datetime import datetime
from pathlib import Path

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import SessionClock, TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.replay import replay_file
from leolani_cli.dialogue.session import ChatSession

ROOT = Path(__file__).resolve().parents[2]
LEOLANI = str(Path(sys.executable).with_name("leolani"))
TRANSCRIPTS = sorted((ROOT / "transcripts").glob("*.txt"))


def chat(brain, speaker=None):
    clock = SessionClock(TranscriptClock(datetime(2018, 5, 12)))
    return ChatSession(Controller(brain, clock), clock, speaker)


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=lambda p: p.stem)
def test_a_transcript_piped_into_chat_gives_the_replies_of_its_replay(path):
    replayed = [line for block in replay_file(str(path)).blocks for line in block.said]
    done = subprocess.run([LEOLANI, "chat", "--brain", "memory:"], input=path.read_text(encoding="utf-8"),
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    piped = [line.removeprefix("L: ") for line in done.stdout.splitlines()]
    assert piped == replayed


def test_the_person_at_the_keyboard_is_met_as_a_new_face_then_as_the_friend_they_said_they_were():
    brain = open_brain("memory:")
    first = chat(brain)
    assert first.feed("Hello").lines == ["Hi there, I would like to know you.",
                                         "My name is Leolani, what is your name?"]
    met = first.feed("My name is Ana").lines
    assert met[0] == "Nice to meet you Ana. Now I have a new friend."
    first.feed("I am from Peru.")
    assert brain.people_from("peru") == ["Ana"]

    again = chat(brain)  # the next time: a face she has not seen, who says who they are
    assert again.feed("Hi!").lines == ["Hi there, I would like to know you.",
                                       "My name is Leolani, what is your name?"]
    lines = again.feed("I am Ana.").lines
    assert lines and "new friend" not in " ".join(lines) and "Ana" in lines[0]
    again.feed("I like tea.")
    assert [a.object for a in brain.answer("Ana", "like", None)] == ["tea"]
    brain.close()


def test_plain_text_after_a_named_line_is_said_by_that_person():
    brain = open_brain("memory:")
    s = chat(brain)
    s.feed("@friend Bram")
    s.feed("Bram: Hello")
    s.feed("I am from Italy.")
    assert brain.people_from("italy") == ["Bram"]
    brain.close()


def test_a_person_line_whose_name_differs_in_case_is_still_the_friends_face():
    brain = open_brain("memory:")
    s = chat(brain)
    s.feed("@friend Bram")
    s.feed("[Bram arrives]")
    lines = s.feed("bram: I am from Italy.").lines
    assert "Hi there, I would like to know you." not in lines and lines[0].startswith("Hi Bram")
    assert brain.people_from("italy") == ["Bram"]
    brain.close()
