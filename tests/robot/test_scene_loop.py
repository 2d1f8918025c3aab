"""The whole loop on a recorded scene: camera and microphone through perception and speech into the
controller, her replies out, the session written as a transcript that replays to the same lines."""

from __future__ import annotations

import io

import pytest

from brain_store import open_brain
from leolani_cli.commands.run_cmd import run_robot
from leolani_cli.dialogue.replay import replay_file
from leolani_cli.errors import InputError

from .conftest import CONFIRM, FRIEND, HELLO, meeting_scene, write_scene


def said_lines(out: str) -> list[str]:
    return [line[3:] for line in out.splitlines() if line.startswith("L: ")]


def test_she_meets_a_face_learns_its_name_from_audio_and_greets_it_by_name_with_the_cat_she_saw(tmp_path):
    scene = meeting_scene(tmp_path / "scene")
    transcript = tmp_path / "session.txt"
    brain_dir = tmp_path / "brain"
    out, err = io.StringIO(), io.StringIO()
    code = run_robot(f"scene:{scene}", None, str(brain_dir), "whisper", transcript, out=out, err=err, live=False)
    assert code == 0, err.getvalue()
    lines = said_lines(out.getvalue())
    assert lines[:5] == HELLO + CONFIRM + FRIEND
    back = lines[5:]
    assert back[0].startswith("Hi Selene"), out.getvalue()  # the same face, flipped and smaller, by name
    assert "Guess what? I just saw a cat!" in back
    assert "heard (" in out.getvalue()
    # Everything learned is in the brain after the run.
    brain = open_brain(str(brain_dir))
    try:
        assert brain.is_friend("Selene")
        assert [o.label for o in brain.seen("animal")] == ["cat"]
    finally:
        brain.close()
    # The session replays to the same lines on a fresh brain.
    text = transcript.read_text(encoding="utf-8")
    assert "[Selene arrives]" in text and "[Selene leaves]" in text and "[sees cat " in text
    result = replay_file(str(transcript))
    assert result.passed, "\n".join(result.diff())
    assert f"session saved in {transcript}" in err.getvalue()


def test_a_scene_that_is_not_there_or_malformed_is_one_line(tmp_path):
    with pytest.raises(InputError, match="no such scene directory"):
        run_robot(f"scene:{tmp_path / 'nowhere'}", None, "memory:", "whisper", None)
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "scene.txt").write_text("soon astronaut.png\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"scene.txt:1: a line is SECONDS FILE"):
        run_robot(f"scene:{bad}", None, "memory:", "whisper", None)
    missing = write_scene(tmp_path / "missing", [(0, "no-such-picture.png")])
    with pytest.raises(InputError, match=r"scene.txt:2: .*no-such-picture.png"):
        run_robot(f"scene:{missing}", None, "memory:", "whisper", None)


def test_ctrl_c_stops_cleanly_with_the_session_and_what_she_learned_stored(tmp_path):
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    from .conftest import SELENE, YES_CORRECT, picture

    scene = write_scene(tmp_path / "scene", [(0, picture("astronaut")), (1.5, SELENE), (5.5, YES_CORRECT),
                                            (120, "end")])
    transcript, brain_dir = tmp_path / "session.txt", tmp_path / "brain"
    leolani = str(Path(sys.executable).parent / "leolani")
    process = subprocess.Popen([leolani, "run", "--robot", f"scene:{scene}", "--brain", str(brain_dir),
                                "--transcript", str(transcript)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True)
    lines: list[str] = []
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline:
        line = process.stdout.readline()
        if not line:
            break
        lines.append(line.rstrip("\n"))
        if line.startswith("L: " + FRIEND[-1]):
            break
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert said_lines("\n".join(lines)) == HELLO + CONFIRM + FRIEND
    assert err.splitlines() == ["leolani: stopped (Ctrl-C)",
                                f"leolani: session saved in {transcript} (leolani replay {transcript})"]
    brain = open_brain(str(brain_dir))  # closed cleanly: it opens again, with what she learned
    try:
        assert brain.is_friend("Selene")
    finally:
        brain.close()
    replayed = subprocess.run([leolani, "replay", str(transcript)], capture_output=True, text=True, timeout=120)
    assert replayed.returncode == 0, replayed.stdout + replayed.stderr


def test_the_live_status_shows_who_is_in_view_the_intention_and_what_was_heard_and_said(tmp_path):
    from rich.console import Console

    from leolani_cli.commands.run_cmd import status_table
    from leolani_cli.senses.robot.running import Status

    from .conftest import SELENE, picture

    status = Status(in_view=["unknown face"], intention="meet the person in view",
                    heard="My name is Selene. (0.36)", said="I hope I am correct and your name is: Selene.")
    console = Console(file=io.StringIO(), width=100, color_system=None)
    console.print(status_table(status, "scene demo"))
    shown = console.file.getvalue()
    for text in ("Leolani on scene demo", "in view", "unknown face", "intention", "meet the person in view",
                 "last heard", "My name is Selene. (0.36)", "last said", "your name is: Selene."):
        assert text in shown
    # The command draws it live: at the end the last status stays on the screen.
    scene = write_scene(tmp_path / "scene", [(0, picture("astronaut")), (1, SELENE), (5, "end")])
    out = io.StringIO()
    code = run_robot(f"scene:{scene}", None, "memory:", "whisper", tmp_path / "s.txt", out=out,
                     err=io.StringIO(), live=True)
    assert code == 0
    final = out.getvalue()
    assert "unknown face" in final and "My name is Selene." in final and "your name is: Selene." in final
