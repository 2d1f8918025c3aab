"""NAOqi 2.9's login comes from the environment or a config file, never the command line; the local
robot names the device it lacks."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.robot.body import RobotError
from leolani_cli.senses.robot.naoqi_auth import AuthenticatorFactory, read_login
from leolani_cli.senses.robot.pepper import PepperRobot

LEOLANI = str(Path(sys.executable).parent / "leolani")


@pytest.fixture
def no_login(monkeypatch, tmp_path):
    for name in ("LEOLANI_NAOQI_USER", "LEOLANI_NAOQI_PASSWORD"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("LEOLANI_ROBOT_CONFIG", str(tmp_path / "robot.toml"))
    return tmp_path / "robot.toml"


def test_the_login_is_read_from_the_environment_first_then_the_config_file(no_login, monkeypatch):
    assert read_login() is None
    no_login.write_text('[naoqi]\nuser = "nao"\npassword = "from-the-file"\n', encoding="utf-8")
    login = read_login()
    assert (login.user, login.password, login.origin) == ("nao", "from-the-file", str(no_login))
    assert "from-the-file" not in repr(login)  # never in a log or a traceback
    monkeypatch.setenv("LEOLANI_NAOQI_USER", "nao")
    monkeypatch.setenv("LEOLANI_NAOQI_PASSWORD", "from-the-environment")
    assert read_login().password == "from-the-environment"
    # What libqi asks for when the robot wants a login.
    assert AuthenticatorFactory(read_login()).newAuthenticator().initialAuthData() == {
        "user": "nao", "token": "from-the-environment"}


def test_half_a_login_or_a_broken_config_file_is_one_line(no_login, monkeypatch):
    no_login.write_text("[naoqi\n", encoding="utf-8")
    with pytest.raises(RobotError, match=r"robot.toml: cannot read the robot config"):
        read_login()
    no_login.write_text('[naoqi]\nuser = "nao"\n', encoding="utf-8")
    with pytest.raises(RobotError, match=r"\[naoqi\] needs both user and password"):
        read_login()
    monkeypatch.setenv("LEOLANI_NAOQI_USER", "nao")
    with pytest.raises(RobotError, match="set both LEOLANI_NAOQI_USER and LEOLANI_NAOQI_PASSWORD"):
        read_login()


def test_naoqi_2_9_without_a_login_says_where_to_put_one(no_login):
    with pytest.raises(RobotError) as told:
        PepperRobot.connect("tcps://127.0.0.1:9503", SpeakingGate())
    assert str(told.value) == (f"NAOqi 2.9 (tcps://127.0.0.1:9503) needs a login: set LEOLANI_NAOQI_USER and "
                               f"LEOLANI_NAOQI_PASSWORD, or write [naoqi] user and password in {no_login}")


def test_the_command_line_has_no_way_to_pass_a_password():
    done = subprocess.run([LEOLANI, "run", "--help"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0
    assert "--password" not in done.stdout and "--user" not in done.stdout


def test_the_local_robot_without_a_camera_names_it_in_one_line():
    # This machine has no webcam (nor microphone): the first missing device is told, in one line.
    done = subprocess.run([LEOLANI, "run", "--robot", "local", "--brain", "memory:"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 4
    assert done.stderr.splitlines() == [
        "leolani: error: no camera: cannot open video device 0 (/dev/video0 on Linux); the local robot needs a "
        "webcam (--robot scene:DIR replays a recorded scene instead)"]


def test_an_unknown_robot_or_a_url_for_a_robot_without_one_is_one_line():
    done = subprocess.run([LEOLANI, "run", "--robot", "nao"], capture_output=True, text=True, timeout=60)
    assert (done.returncode, done.stderr) == (4, "leolani: error: unknown robot 'nao': choose pepper, local or scene:DIR\n")
    done = subprocess.run([LEOLANI, "run", "--robot", "local", "--url", "tcp://10.0.0.4:9559"],
                          capture_output=True, text=True, timeout=60)
    assert (done.returncode, done.stderr) == (
        4, "leolani: error: --url is the address of a NAOqi robot: --robot local has none\n")
