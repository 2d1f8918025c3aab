"""The robot adapters by name: ``pepper``, ``local``, ``scene:DIR`` (each imported only when chosen:
qi, OpenCV and sounddevice take time to load, and a laptop has no use for qi)."""

from __future__ import annotations

from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.robot.body import Robot, RobotError

# NAOqi's own port on the robot (NAOqi 2.9 listens with TLS on 9503: tcps://HOST:9503).
DEFAULT_URL = "tcp://127.0.0.1:9559"


def open_robot(spec: str, gate: SpeakingGate, url: str | None = None, voice: str = "espeak-ng") -> Robot:
    """The adapter a spec names, opened: ``pepper``, ``local`` or ``scene:DIR`` (as ``--asr vosk:DIR``).

    Args:
        spec: the adapter's name, and for ``scene`` the directory of the recorded scene.
        gate: shut while the robot speaks, so its microphone does not hear her.
        url: the robot's NAOqi address (``pepper``), ``tcp://HOST:9559`` or ``tcps://HOST:9503``.
        voice: the synthesiser of the ``local`` speaker.

    Raises:
        RobotError: an unknown name, a missing scene, or a device or robot that cannot be had.
    """
    name, _, argument = spec.partition(":")
    if url is not None and name != "pepper":
        raise RobotError(f"--url is the address of a NAOqi robot: --robot {name} has none")
    if name == "pepper":
        from leolani_cli.senses.robot.pepper import PepperRobot

        return PepperRobot.connect(url or DEFAULT_URL, gate)
    if name == "local":
        from leolani_cli.senses.robot.local import LocalRobot

        return LocalRobot.open(gate, voice)
    if name == "scene":
        from leolani_cli.senses.robot.scene import SceneRobot

        if not argument:
            raise RobotError("the scene robot needs its directory: --robot scene:DIR")
        return SceneRobot.open(argument, gate)
    raise RobotError(f"unknown robot {name!r}: choose pepper, local or scene:DIR")
