"""`leolani run --robot NAME [--url tcp://HOST:9559] [--brain LOCATION] [--asr NAME[:MODEL]] [--transcript FILE]`:
Leolani in a body (a Pepper or NAO, this laptop, or a recorded scene), until Ctrl-C or the scene's end."""

from __future__ import annotations

import sys
from datetime import datetime
from pathlib import Path
from typing import Annotated, Optional, TextIO

import typer

from leolani_cli.errors import InputError
from leolani_cli.exit_status import ExitStatus
from leolani_cli.options import BrainOption
from leolani_cli.render import terminal_safe
from leolani_cli.speech_options import AsrOption

RobotOption = Annotated[
    str,
    typer.Option("--robot", metavar="NAME", show_default=False,
                 help="The body: pepper (a Pepper or NAO over NAOqi, see --url), local (webcam, microphone, "
                      "espeak-ng), or scene:DIR (a recorded scene replayed as live, see docs/ROBOT.md)."),
]
UrlOption = Annotated[
    Optional[str],
    typer.Option("--url", metavar="URL", show_default=False,
                 help="The robot's NAOqi address: tcp://HOST:9559, or tcps://HOST:9503 for NAOqi 2.9 (its login "
                      "comes from LEOLANI_NAOQI_USER and LEOLANI_NAOQI_PASSWORD or the robot config file, never "
                      "from the command line)."),
]
TranscriptOption = Annotated[
    Optional[Path],
    typer.Option("--transcript", metavar="FILE", show_default=False,
                 help="Write the session here as a transcript (leolani replay FILE replays it). "
                      "Default: a new file under sessions/ in the user data dir."),
]


def default_transcript(start: datetime) -> Path:
    from platformdirs import user_data_dir

    return Path(user_data_dir("leolani", appauthor=False)) / "sessions" / f"run-{start:%Y%m%d-%H%M%S}.txt"


class _Printer:
    """The session as lines on a pipe (what the live status shows on a terminal)."""

    def __init__(self, out: TextIO) -> None:
        self.out = out

    def __call__(self, status, event, actions) -> None:
        from leolani_cli.dialogue.port import FaceAppears, FaceLeaves, ObjectSeen, Say, Utterance

        if isinstance(event, Utterance):
            print(f"heard ({event.confidence:.2f}): {terminal_safe(event.text)}", file=self.out)
        elif isinstance(event, FaceAppears):
            print(f"sees a face: {terminal_safe(event.identity or 'unknown')}", file=self.out)
        elif isinstance(event, FaceLeaves):
            print("a face left", file=self.out)
        elif isinstance(event, ObjectSeen):
            print(f"sees: {terminal_safe(event.label)} ({event.confidence:.2f})", file=self.out)
        for action in actions:
            if isinstance(action, Say):
                print(f"L: {terminal_safe(action.text)}", file=self.out)
        self.out.flush()


def status_table(status, robot_name: str):
    """The live status: who is in view, the active intention, what was last heard and said."""
    from rich.table import Table
    from rich.text import Text

    table = Table(title=Text(f"Leolani on {terminal_safe(robot_name)}"), show_header=False, expand=False)
    table.add_column(style="bold")
    table.add_column()
    for label, value in (("in view", ", ".join(status.in_view) or "nobody"), ("intention", status.intention),
                         ("last heard", status.heard or "-"), ("last said", status.said or "-")):
        table.add_row(label, Text(terminal_safe(value)))
    return table


def run_robot(spec: str, url: str | None, brain_location: str | None, asr: str, transcript: Path | None,
              out: TextIO = sys.stdout, err: TextIO = sys.stderr, live: bool | None = None) -> int:
    """Opens the robot, the brain, perception and speech; runs until the end, Ctrl-C or a lost robot.

    Returns:
        The exit code: 0 at the scene's end or on Ctrl-C, 1 when the robot was lost for good.

    Raises:
        InputError: the robot, a device, the recogniser or the scene cannot be had.
    """
    from brain_store import open_brain

    from leolani_cli.dialogue.clock import WallClock
    from leolani_cli.dialogue.controller import Controller
    from leolani_cli.dialogue.loop import Loop
    from leolani_cli.dialogue.port import SensorError
    from leolani_cli.senses.gate import SpeakingGate
    from leolani_cli.senses.robot.body import ConnectionLost, Part
    from leolani_cli.senses.robot.registry import open_robot
    from leolani_cli.senses.robot.recording import SessionTranscript
    from leolani_cli.senses.robot.running import RobotRun

    start = datetime.now()
    gate = SpeakingGate()
    try:
        # The robot first: qi must be loaded before vosk (see senses/robot/pepper.py).
        robot = open_robot(spec, gate, url)
    except SensorError as exc:
        raise InputError(str(exc)) from None
    brain = None
    try:
        try:
            from leolani_cli.senses.hearing.recognition import open_recogniser

            recogniser = open_recogniser(asr) if Part.MICROPHONE in robot.parts else None
            brain = open_brain(brain_location)
            clock = WallClock()
            eyes = None
            if Part.CAMERA in robot.parts:
                from leolani_cli.senses.vision.eyes import Eyes

                # A camera's frames are one view: a face missed in two frames has not left.
                eyes = Eyes.open(brain, clock=clock.now, max_missing=2)
        except SensorError as exc:
            raise InputError(str(exc)) from None
        path = transcript or default_transcript(start)
        record = SessionTranscript(path, f"Leolani on {robot.name}, {start:%Y-%m-%d %H:%M}", start)
        show_live = out.isatty() if live is None else live
        display = None
        if show_live:
            from rich.console import Console
            from rich.live import Live

            display = Live(status_table(_blank_status(), robot.name), console=Console(file=out), auto_refresh=False)

            def on_change(status, event, actions) -> None:
                display.update(status_table(status, robot.name), refresh=True)
        else:
            on_change = _Printer(out)
        run = RobotRun(robot, Loop(Controller(brain, clock)), eyes, recogniser, record, gate, clock.now, on_change)
        code = int(ExitStatus.OK)
        try:
            if display is not None:
                display.start()
            run.run()
        except KeyboardInterrupt:
            print("leolani: stopped (Ctrl-C)", file=err)
        except ConnectionLost as exc:
            print(f"leolani: error: {terminal_safe(str(exc))}", file=err)
            code = int(ExitStatus.FAILURE)
        except SensorError as exc:
            print(f"leolani: error: {terminal_safe(str(exc))}", file=err)
            code = int(ExitStatus.INPUT)
        finally:
            if display is not None:
                display.stop()
            run.stop()
            print(f"leolani: session saved in {path} (leolani replay {path})", file=err)
        return code
    finally:
        robot.close()
        if brain is not None:
            brain.close()


def _blank_status():
    from leolani_cli.senses.robot.running import Status

    return Status()


def register(app: typer.Typer) -> None:
    @app.command("run")
    def run(
        robot: RobotOption,
        url: UrlOption = None,
        brain: BrainOption = None,
        asr: AsrOption = "whisper",
        transcript: TranscriptOption = None,
    ) -> None:
        """Leolani in a body: camera and microphone in, speech and gestures out, until Ctrl-C."""
        code = run_robot(robot, url, brain, asr, transcript)
        if code:
            raise typer.Exit(code)
