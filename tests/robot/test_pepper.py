"""The Pepper adapter against a real qi session hosting NAOqi-named services (no robot, no mocks):
its frames, sound, speech, head and gestures go through qi's real calls."""

from __future__ import annotations

import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import Gesture, LookAt, Say
from leolani_cli.dialogue.replay import replay_file
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.microphone import Microphone
from leolani_cli.senses.robot.body import ConnectionLost, Part
from leolani_cli.senses.robot.pepper import PepperRobot
from leolani_cli.senses.robot.recording import SessionTranscript
from leolani_cli.senses.robot.running import RobotRun
from leolani_cli.senses.vision.eyes import Eyes

from tests.speech.conftest import SELENE, words

from .conftest import CONFIRM, FRIEND, HELLO, YES_CORRECT, picture
from .naoqi_robot import NaoqiRobot


@pytest.fixture
def gate():
    return SpeakingGate(tail=0.0)


@pytest.fixture
def nao(gate):
    robot = NaoqiRobot(gate=gate)
    yield robot
    robot.close()


def test_what_the_robot_has_is_read_from_its_services_a_nao_has_no_tablet(gate):
    pepper, nao = NaoqiRobot(), NaoqiRobot(tablet=False)
    try:
        assert PepperRobot.connect(pepper.url, gate).parts == frozenset(Part)
        assert PepperRobot.connect(nao.url, gate).parts == frozenset(Part) - {Part.TABLET}
    finally:
        pepper.close()
        nao.close()


def test_frames_come_from_alvideodevice_as_rgb_pictures(nao, gate):
    nao.video.picture = picture("chelsea")
    robot = PepperRobot.connect(nao.url, gate)
    stop = threading.Event()
    frames = robot.frames(stop)
    first = next(frames)
    assert first.shape == picture("chelsea").shape and np.array_equal(first, picture("chelsea"))
    nao.video.picture = picture("coffee")
    assert np.array_equal(next(frames), picture("coffee"))
    frames.close()
    assert nao.video.subscribed == [("LeolaniListener", 0, 1, 11, 5)]  # top camera, QVGA, RGB, 5 fps
    assert nao.video.unsubscribed == ["LeolaniListener_0"]
    robot.close()


def test_she_speaks_with_gestures_the_microphone_shut_and_looks_at_the_person(nao, gate):
    robot = PepperRobot.connect(nao.url, gate)
    robot.act(Say("Hi there, I would like to know you."))
    assert nao.said == ["Hi there, I would like to know you."]
    assert nao.configurations == [{"bodyLanguageMode": "contextual"}]
    assert nao.gate_shut_while_speaking == [True]  # her microphone does not hear her
    robot.act(LookAt("face-1"))
    robot.act(LookAt("face-1"))  # already following the face: asked once
    robot.act(Gesture("hello"))
    assert nao.calls == [("ALMotion", "setStiffnesses", "Head", 1.0), ("ALTracker", "registerTarget", "Face", 0.15),
                         ("ALTracker", "track", "Face"), ("ALAnimationPlayer", "runTag", "hello")]
    robot.close()
    assert nao.calls[-1] == ("ALTracker", "stopTracker")


def test_without_alanimatedspeech_she_speaks_through_altexttospeech(gate):
    nao = NaoqiRobot(animated=False)
    try:
        PepperRobot.connect(nao.url, gate).act(Say("Where are you from?"))
        assert nao.said == ["Where are you from?"] and nao.configurations == []
    finally:
        nao.close()


def test_the_microphone_hears_what_alaudiodevice_sends_to_processremote(nao, gate, whisper):
    nao.audio.sounds = [(0.3, SELENE)]
    robot = PepperRobot.connect(nao.url, gate)
    heard = Microphone(whisper, gate, None, robot.microphone()).events()
    utterance = next(heard)
    heard.close()
    assert words(utterance.text) == ["my", "name", "is", "selene"]
    assert nao.audio.preferences == [("LeolaniListener", 16000, 3, 0)]  # 16 kHz, the front microphone
    assert nao.audio.subscribers == ["LeolaniListener"]
    robot.close()


def _run_until(run: RobotRun, condition, then) -> threading.Thread:
    """Calls ``then`` once ``condition`` holds (watched from a thread while ``run`` runs)."""
    def watch():
        deadline = time.monotonic() + 60
        while not condition() and time.monotonic() < deadline:
            time.sleep(0.05)
        then()
    thread = threading.Thread(target=watch, daemon=True)
    thread.start()
    return thread


def test_the_loop_on_a_robot_then_a_lost_connection_is_retried_and_told_and_nothing_learned_is_lost(
        nao, gate, whisper, tmp_path):
    nao.video.picture = picture("astronaut")
    nao.audio.sounds = [(1.5, SELENE), (5.5, YES_CORRECT)]
    brain, clock = open_brain(str(tmp_path / "brain")), TranscriptClock()
    robot = PepperRobot.connect(nao.url, gate)
    transcript = SessionTranscript(tmp_path / "session.txt", "on a robot", clock.now())
    run = RobotRun(robot, Loop(Controller(brain, clock)), Eyes.open(brain, clock=clock.now, max_missing=2),
                   whisper, transcript, gate, clock.now, backoff=(0.1, 0.2))
    _run_until(run, lambda: FRIEND[-1] in nao.said, nao.close)
    started = time.monotonic()
    with pytest.raises(ConnectionLost) as lost:
        run.run()
    message = str(lost.value)
    assert message == (f"lost the connection to pepper {nao.url}; tried 2 times over 0.3 s; "
                       f"the session is saved in {tmp_path / 'session.txt'}")
    assert time.monotonic() - started < 30
    run.stop()
    robot.close()
    assert nao.said == HELLO + CONFIRM + FRIEND  # through ALAnimatedSpeech
    assert ("ALTracker", "track", "Face") in nao.calls  # she looked at the face she met
    brain.close()
    again = open_brain(str(tmp_path / "brain"))
    try:
        assert again.is_friend("Selene")  # stored as it was learned, not at the end
    finally:
        again.close()
    result = replay_file(str(tmp_path / "session.txt"))
    assert result.passed, "\n".join(result.diff())


def test_a_robot_that_comes_back_is_reconnected_and_the_session_goes_on(gate, whisper, tmp_path):
    first = NaoqiRobot(gate=gate)
    first.video.picture = picture("astronaut")
    port = first.port
    brain, clock = open_brain("memory:"), TranscriptClock()
    robot = PepperRobot.connect(first.url, gate)
    transcript = SessionTranscript(tmp_path / "session.txt", "reconnected", clock.now())
    run = RobotRun(robot, Loop(Controller(brain, clock)), Eyes.open(brain, clock=clock.now, max_missing=2),
                   None, transcript, gate, clock.now, backoff=(0.5, 1.0, 2.0))
    second: list[NaoqiRobot] = []

    def come_back():
        first.close()
        time.sleep(0.2)
        robot_again = NaoqiRobot(gate=gate, port=port)  # the robot is back, at the same address
        robot_again.video.picture = picture("chelsea")
        second.append(robot_again)

    _run_until(run, lambda: HELLO[-1] in first.said, come_back)
    seen = threading.Event()
    run.on_change = lambda status, event, actions: seen.set() if "cat" in repr(event) else None
    _run_until(run, seen.is_set, lambda: second[0].close())
    with pytest.raises(ConnectionLost):
        run.run()
    assert seen.is_set()  # the camera of the new connection saw the cat
    assert "[sees cat" in (tmp_path / "session.txt").read_text(encoding="utf-8")
    robot.close()
    brain.close()


def test_no_robot_at_the_address_is_one_line():
    leolani = str(Path(sys.executable).parent / "leolani")
    done = subprocess.run([leolani, "run", "--robot", "pepper", "--url",
                           "tcp://127.0.0.1:1", "--brain", "memory:"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 4
    assert done.stderr.splitlines() == [
        "leolani: error: cannot connect to the robot at tcp://127.0.0.1:1: Connect error: 111: Connection refused"]


def test_vosk_loaded_before_qi_is_told_instead_of_aborting():
    code = ("import vosk\n"
            "from leolani_cli.senses.robot.body import RobotError\n"
            "from leolani_cli.senses.robot.pepper import import_qi\n"
            "try:\n    import_qi()\nexcept RobotError as exc:\n    print(exc)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "must be connected before the vosk recogniser" in done.stdout
