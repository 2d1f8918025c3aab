"""The pieces of the loop without models: a session written as a transcript, a scene read and played."""

from __future__ import annotations

import threading
from datetime import datetime

import cv2
import numpy as np
import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, FaceLeaves, ObjectSeen, Source, Utterance
from leolani_cli.dialogue.replay import replay_file
from leolani_cli.senses.robot.body import RobotError
from leolani_cli.senses.robot.recording import SessionTranscript
from leolani_cli.senses.robot.scene import SceneRobot, read_scene

from tests.speech.conftest import SELENE

from .conftest import picture, write_scene


def session(tmp_path, events, friends=()):
    brain, clock = open_brain("memory:"), TranscriptClock(datetime(2026, 12, 15, 9))
    for name in friends:
        brain.add_friend(name)
    controller = Controller(brain, clock)
    record = SessionTranscript(tmp_path / "s.txt", "a test session", clock.now())
    for event in events:
        clock.tick()
        record.record(event, controller.handle(event))
    return record


def heard(text, confidence=1.0):
    return Utterance(text, source=Source.SPEECH_RECOGNISER, confidence=confidence)


def test_a_session_is_written_with_the_names_its_tracks_end_up_with_and_replays(tmp_path):
    record = session(tmp_path, [
        FaceAppears("face-a"), heard("My name is Selene.", 0.3617), heard("Yes, correct.", 0.75),
        ObjectSeen("cat", "object-x", confidence=0.9674), FaceLeaves("face-a"),
        FaceAppears("face-b", "Selene"), FaceAppears("face-c"), FaceLeaves("face-c"),
    ])
    text = (tmp_path / "s.txt").read_text(encoding="utf-8")
    lines = [l for l in text.splitlines() if not l.startswith("L:")]
    assert lines == ["# a test session", "@date 2026-12-15T09:00", "[Selene arrives]",
                     "Selene (0.362): My name is Selene.", "Selene (0.75): Yes, correct.", "[sees cat 0.967 #1]",
                     "[Selene leaves]", "[Selene arrives]", "[Person_1 arrives]", "[Person_1 leaves]"]
    assert text == record.text()
    result = replay_file(str(tmp_path / "s.txt"))
    assert result.passed, "\n".join(result.diff())


def test_a_friend_the_brain_knew_before_the_session_is_a_friend_of_the_transcript(tmp_path):
    session(tmp_path, [FaceAppears("face-a", "Mary Ann"), heard("I like cats.")], friends=["Mary Ann"])
    text = (tmp_path / "s.txt").read_text(encoding="utf-8")
    assert "@friend Mary_Ann\n[Mary_Ann arrives]\n" in text and "Mary_Ann: I like cats." in text
    result = replay_file(str(tmp_path / "s.txt"))
    assert result.passed, "\n".join(result.diff())


def test_a_scene_is_read_whole_before_it_plays(tmp_path):
    video = tmp_path / "scene" / "cat.avi"
    video.parent.mkdir()
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (320, 240))
    for _ in range(10):
        writer.write(cv2.resize(picture("chelsea"), (320, 240)))
    writer.release()
    folder = write_scene(tmp_path / "scene", [(0, picture("astronaut")), (1, SELENE), (3, "-"), (4, "cat.avi")])
    scene = read_scene(folder)
    assert [(c.second, len(c.frames)) for c in scene.pictures] == [(0, 1), (3, 0), (4, 10)]
    assert [c.second for c in scene.sounds] == [1]
    assert scene.end == pytest.approx(4 + 1.0 + 4.0)  # the video's second, and the tail


def test_the_scene_camera_gives_the_picture_of_the_moment_and_its_microphone_the_sound(tmp_path):
    folder = write_scene(tmp_path / "scene", [(0, picture("coffee")), (0.6, "-"), (0.2, SELENE), (1.2, "end")])
    robot = SceneRobot.open(folder)
    frames = list(robot.frames(threading.Event()))
    assert np.array_equal(frames[0], picture("coffee")) and not frames[-1].any()  # then nobody: a dark frame
    assert 4 <= len(frames) <= 6  # four a second for 1.2 s
    blocks = []
    robot2 = SceneRobot.open(folder)
    stream = robot2.microphone()(samplerate=16000, channels=1, dtype="int16", blocksize=480,
                                 callback=lambda data, n, t, s: blocks.append(data.copy()),
                                 finished_callback=lambda: blocks.append(None))
    with stream:
        while not blocks or blocks[-1] is not None:
            threading.Event().wait(0.05)
    sound = np.concatenate([b.reshape(-1) for b in blocks[:-1]])
    assert len(sound) == pytest.approx(1.2 * 16000, abs=480)
    assert not sound[:3000].any() and sound[3200:20000].any()  # silence, then her words from 0.2 s
    assert robot2.speech_ended == []  # the scene ends at 1.2 s, before her words do: they never ended


def test_a_scene_line_that_is_not_seconds_and_a_file_is_told_with_its_line(tmp_path):
    folder = tmp_path / "scene"
    folder.mkdir()
    (folder / "scene.txt").write_text("# ok\n0 -\n-1 x.png\n", encoding="utf-8")
    with pytest.raises(RobotError, match=r"scene.txt:3: a line is SECONDS FILE"):
        read_scene(folder)
    (folder / "scene.txt").write_text("0 -\n1 silence.wav\n", encoding="utf-8")
    with pytest.raises(RobotError, match=r"scene.txt:2: no such audio file"):
        read_scene(folder)
