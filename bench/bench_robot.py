"""The robot loop's reply time: from the end of a spoken utterance to the start of her reply, on a scene.

The scene is the robot tests' meeting (tests/robot/conftest.py: the astronaut, "My name is Selene."
and "Yes, correct." as sound, the person leaving, a cat, the person back), replayed live by the
``scene`` robot: the microphone's sound at real-time pace, the camera's pictures perceived as they
come. The end of an utterance is where voice activity detection finds its speech ends; the start
of the reply is when the first `Say` of its actions goes to the robot. This includes the pause the
microphone waits for before it takes the utterance as ended (450 ms), the recogniser, and the dialogue.

    python bench/bench_robot.py [--runs 3] [--asr whisper]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def reply_times(speech_ended: list[float], replies_started: list[float]) -> list[float]:
    """For each utterance's end, the seconds until the first reply that started after it."""
    times = []
    for end in speech_ended:
        later = [t for t in replies_started if t >= end]
        if later:
            times.append(later[0] - end)
    return times


def one_run(folder: Path, recogniser) -> list[float]:
    from brain_store import open_brain

    from leolani_cli.dialogue.clock import WallClock
    from leolani_cli.dialogue.controller import Controller
    from leolani_cli.dialogue.loop import Loop
    from leolani_cli.senses.gate import SpeakingGate
    from leolani_cli.senses.robot.recording import SessionTranscript
    from leolani_cli.senses.robot.running import RobotRun
    from leolani_cli.senses.robot.scene import SceneRobot
    from leolani_cli.senses.vision.eyes import Eyes
    from tests.robot.conftest import meeting_scene

    from datetime import datetime

    scene = meeting_scene(folder / "scene")
    gate, brain, clock = SpeakingGate(), open_brain("memory:"), WallClock()
    robot = SceneRobot.open(scene, gate)
    eyes = Eyes.open(brain, clock=clock.now, max_missing=2)
    run = RobotRun(robot, Loop(Controller(brain, clock)), eyes, recogniser,
                   SessionTranscript(folder / "session.txt", "bench", datetime.now()), gate, clock.now)
    run.run()
    robot.close()
    brain.close()
    heard = reply_times(robot.speech_ended, run.heard_at)
    print("  heard after: " + ", ".join(f"{t:.2f} s" for t in heard))
    return reply_times(robot.speech_ended, run.replies_started)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--asr", default="whisper")
    args = parser.parse_args()
    from leolani_cli.senses.hearing.recognition import open_recogniser

    recogniser = open_recogniser(args.asr)
    times: list[float] = []
    for index in range(args.runs):
        with tempfile.TemporaryDirectory() as tmp:
            run_times = one_run(Path(tmp), recogniser)
        print(f"run {index + 1}: " + ", ".join(f"{t:.2f} s" for t in run_times))
        times += run_times
    print(f"end of utterance to start of reply ({args.asr}, {len(times)} replies): "
          f"median {statistics.median(times):.2f} s, max {max(times):.2f} s")


if __name__ == "__main__":
    main()
