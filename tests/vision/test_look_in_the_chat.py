"""``/look IMAGE`` in the chat: a picture goes through the camera as the port's events."""

from __future__ import annotations

from brain_store import open_brain
from leolani_cli.dialogue.clock import SessionClock, WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.session import ChatSession
from leolani_cli.senses.vision.eyes import Eyes

from .conftest import flipped_rescaled_astronaut, rgb, save


def chat(brain):
    clock = SessionClock(WallClock())
    return ChatSession(Controller(brain, clock), clock, camera=lambda: Eyes.open(brain, clock=clock.now))


def test_a_face_shown_is_met_and_named_and_known_in_the_next_picture(tmp_path):
    brain = open_brain("memory:")
    session = chat(brain)
    astronaut = save(tmp_path / "astronaut.png", rgb("astronaut"))
    assert session.feed(f"/look {astronaut}").lines == [
        "Hi there, I would like to know you.", "My name is Leolani, what is your name?"]
    assert session.feed("My name is Selene.").lines[0] == "Nice to meet you Selene. Now I have a new friend."
    cat = save(tmp_path / "cat.png", rgb("chelsea"))
    assert session.feed(f"/look {cat}").lines == []  # she left the picture: nobody to tell
    again = save(tmp_path / "again.png", flipped_rescaled_astronaut())
    lines = session.feed(f"/look {again}").lines
    assert lines[0].startswith("Hi Selene") and lines[-1] == "Guess what? I just saw a cat!"
    brain.close()


def test_a_picture_that_cannot_be_read_is_an_error_and_the_chat_goes_on(tmp_path):
    brain = open_brain("memory:")
    session = chat(brain)
    broken = tmp_path / "broken.jpg"
    broken.write_bytes(b"not a picture")
    reply = session.feed(f"/look {broken}")
    assert reply.error.startswith("/look: ") and "broken.jpg" in reply.error and reply.lines == []
    assert session.feed("/look").error == "/look needs a picture, e.g. /look photo.jpg"
    assert brain.seen() == []
    brain.close()


def test_without_a_camera_look_says_what_is_missing():
    clock = SessionClock(WallClock())
    session = ChatSession(Controller(open_brain("memory:"), clock), clock)
    assert "vision extra" in session.feed("/look x.png").error
