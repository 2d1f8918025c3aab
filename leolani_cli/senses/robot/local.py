"""A laptop as the robot: the webcam through OpenCV, the microphone through sounddevice, espeak-ng
on the loudspeaker. No motors: `LookAt` and `Gesture` are ignored."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator

import numpy as np

from leolani_cli.dialogue.port import Action
from leolani_cli.senses.errors import SenseError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.robot.body import Part, RobotError


def open_webcam(index: int = 0):
    """The webcam as an opened ``cv2.VideoCapture``.

    Raises:
        RobotError: OpenCV is missing, or there is no camera at that index.
    """
    from leolani_cli.senses.extras import need

    try:
        cv2 = need("cv2", "vision", "the webcam")
    except SenseError as exc:
        raise RobotError(str(exc)) from None
    # OpenCV prints its own warnings about a missing device; the one line below says it instead.
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)
    capture = cv2.VideoCapture(index)
    if not capture.isOpened():
        capture.release()
        raise RobotError(f"no camera: cannot open video device {index} (/dev/video{index} on Linux); "
                         "the local robot needs a webcam (--robot scene:DIR replays a recorded scene instead)")
    return capture


class LocalRobot:
    """The webcam, the microphone and the loudspeaker of this computer."""

    parts = frozenset({Part.CAMERA, Part.MICROPHONE, Part.SPEAKER})

    def __init__(self, capture, stream: Callable[..., object], speaker) -> None:
        self.name = "local"
        self._capture = capture
        self._stream = stream
        self._speaker = speaker

    @classmethod
    def open(cls, gate: SpeakingGate, voice: str = "espeak-ng", camera: int = 0,
             input_device: int | str | None = None, output_device: int | str | None = None) -> "LocalRobot":
        """Opens the camera, then the microphone, then the loudspeaker; the first missing one is told.

        Raises:
            RobotError: a device (camera, microphone, loudspeaker) or the voice cannot be had.
        """
        from leolani_cli.senses.hearing.microphone import sounddevice_stream
        from leolani_cli.senses.voice.sinks import Loudspeaker
        from leolani_cli.senses.voice.synthesis import open_synthesiser

        capture = open_webcam(camera)
        try:
            stream = sounddevice_stream(input_device)
            speaker = Loudspeaker(open_synthesiser(voice), gate, output_device)
        except SenseError as exc:
            capture.release()
            raise RobotError(str(exc)) from None
        return cls(capture, stream, speaker)

    def frames(self, stop: threading.Event) -> Iterator[np.ndarray]:
        import cv2

        while not stop.is_set():
            ok, frame = self._capture.read()
            if not ok:
                return
            yield cv2.cvtColor(frame, cv2.COLOR_BGR2RGB)

    def microphone(self) -> Callable[..., object]:
        return self._stream

    def act(self, action: Action) -> None:
        self._speaker.act(action)

    def alive(self) -> bool:
        return self._capture.isOpened()

    def reconnect(self) -> None:
        raise RobotError("the webcam stopped")

    def close(self) -> None:
        self._capture.release()
