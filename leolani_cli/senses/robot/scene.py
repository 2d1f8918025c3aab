"""A recorded scene replayed as if live: timed pictures or videos for the camera, WAV files for the microphone.

A scene is a directory with a ``scene.txt`` that says when each file comes, in seconds from the start::

    # Selene meets Leolani
    0     astronaut.png            # a picture stays in view until the next picture
    2.5   my-name-is-selene.wav    # sound: heard from this second on
    9     -                        # nothing in view
    12    hallway.avi              # a video plays at its own rate
    20    end                      # the scene ends (else a few seconds after the last file)

Files are relative to the directory (or absolute). The camera gives the picture of the moment a few
times a second, and the microphone plays the sound at real-time pace with silence between, so
perception and speech run exactly as with a robot: a slow recogniser is late, never early.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from leolani_cli.dialogue.port import Action, SensorError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.audio import RATE, Audio
from leolani_cli.senses.robot.body import Part, RobotError

SCENE_FILE = "scene.txt"
FRAMES_PER_SECOND = 4
# After the last file, the scene goes on this long: time for the last words to be answered.
TAIL_SECONDS = 4.0
_AUDIO = (".wav",)
_NOTHING = "-"


@dataclass(frozen=True)
class Cue:
    """One line of a scene: at ``second``, a picture (frames, at ``fps``), a sound, or nothing in view."""

    second: float
    frames: tuple[np.ndarray, ...] = ()
    fps: float = 0.0
    audio: Audio | None = None


@dataclass
class Scene:
    """A scene's cues in time order, and when it ends."""

    pictures: list[Cue] = field(default_factory=list)
    sounds: list[Cue] = field(default_factory=list)
    end: float = 0.0


def _picture(path: Path) -> tuple[tuple[np.ndarray, ...], float]:
    from leolani_cli.senses.vision.media import is_video, open_video, read_image, video_frames

    if is_video(path):
        video = open_video(path)
        return tuple(video_frames(video)), float(getattr(video, "fps", 0) or 10.0)
    return (read_image(path),), 0.0


def read_scene(directory: str | Path) -> Scene:
    """Reads ``scene.txt`` and every file it names (all before the scene starts).

    Raises:
        RobotError: no such directory or scene file, a malformed line, or a file that cannot be read.
    """
    from leolani_cli.senses.hearing.audio import read_wav

    folder = Path(directory)
    script = folder / SCENE_FILE
    if not folder.is_dir():
        raise RobotError(f"no such scene directory: {folder}")
    if not script.is_file():
        raise RobotError(f"{folder} is not a scene: it has no {SCENE_FILE} (see docs/ROBOT.md)")
    scene, last, explicit_end = Scene(), 0.0, None
    for number, raw in enumerate(script.read_text(encoding="utf-8").splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        where = f"{script}:{number}"
        parts = line.split(maxsplit=1)
        try:
            second = float(parts[0])
        except ValueError:
            raise RobotError(f"{where}: a line is SECONDS FILE, not {raw.strip()!r}") from None
        if len(parts) < 2 or second < 0:
            raise RobotError(f"{where}: a line is SECONDS FILE (seconds from the start, 0 or more)")
        name = parts[1].strip()
        if name == "end":
            explicit_end = second
            continue
        try:
            if name == _NOTHING:
                scene.pictures.append(Cue(second))
                last = max(last, second)
                continue
            path = Path(name) if Path(name).is_absolute() else folder / name
            if path.suffix.lower() in _AUDIO:
                audio = read_wav(path)
                scene.sounds.append(Cue(second, audio=audio))
                last = max(last, second + audio.seconds)
            else:
                frames, fps = _picture(path)
                scene.pictures.append(Cue(second, frames, fps))
                last = max(last, second + (len(frames) / fps if fps else 0.0))
        except SensorError as exc:  # an unreadable picture, video or sound
            raise RobotError(f"{where}: {exc}") from None
    scene.pictures.sort(key=lambda c: c.second)
    scene.sounds.sort(key=lambda c: c.second)
    scene.end = explicit_end if explicit_end is not None else last + TAIL_SECONDS
    return scene


def _speech_end(audio: Audio) -> float:
    """Where the speech in a sound ends (voice activity detection), in seconds: the end of the utterance."""
    from leolani_cli.senses.hearing.vad import speech_segments

    segments = list(speech_segments(audio))
    return segments[-1].end if segments else audio.seconds


class _SceneStream:
    """The scene's sound as a sounddevice-like input stream: blocks at real-time pace into the callback."""

    def __init__(self, robot: "SceneRobot", **settings) -> None:
        if settings.get("samplerate", RATE) != RATE or settings.get("channels", 1) != 1:
            raise RobotError("a scene's sound is 16 kHz mono only")
        self.robot = robot
        self.callback = settings["callback"]
        self.finished = settings.get("finished_callback")
        self.blocksize = settings["blocksize"]
        self._thread: threading.Thread | None = None

    def _play(self) -> None:
        robot, started = self.robot, self.robot.started
        total = int(robot.scene.end * RATE)
        track = np.zeros(total, dtype=np.float32)
        ends: list[int] = []
        for cue in robot.scene.sounds:
            at = int(cue.second * RATE)
            piece = cue.audio.samples[: max(0, total - at)]
            track[at:at + len(piece)] = piece
            ends.append(at + int(_speech_end(cue.audio) * RATE))
        samples = (np.clip(track, -1.0, 1.0) * 32767).astype(np.int16)
        for index, offset in enumerate(range(0, total, self.blocksize)):
            if robot.stopped.is_set():
                break
            block = samples[offset:offset + self.blocksize]
            if len(block) < self.blocksize:
                block = np.pad(block, (0, self.blocksize - len(block)))
            self.callback(block.reshape(-1, 1), len(block), None, None)
            while ends and ends[0] <= offset + self.blocksize:
                robot.speech_ended.append(time.monotonic())  # the end of an utterance was just heard
                ends.pop(0)
            due = started + (index + 1) * self.blocksize / RATE
            robot.stopped.wait(max(0.0, due - time.monotonic()))
        if self.finished:
            self.finished()

    def __enter__(self) -> "_SceneStream":
        self._thread = threading.Thread(target=self._play, name="scene-sound", daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.robot.stopped.set()
        if self._thread is not None:
            self._thread.join()


class SceneRobot:
    """A recorded scene as a robot with a camera and a microphone (and nothing to carry out actions).

    The clock of the scene starts on the first call to `frames` or the microphone, whichever is first.

    Attributes:
        speech_ended: when (``time.monotonic``) the speech of each sound ended, for timing the replies.
    """

    parts = frozenset({Part.CAMERA, Part.MICROPHONE})

    def __init__(self, scene: Scene, name: str, gate: SpeakingGate | None = None) -> None:
        self.scene = scene
        self.name = name
        self.gate = gate
        self.stopped = threading.Event()
        self.speech_ended: list[float] = []
        self._started: float | None = None
        self._lock = threading.Lock()

    @classmethod
    def open(cls, directory: str | Path, gate: SpeakingGate | None = None) -> "SceneRobot":
        """The scene of a directory, read.

        Raises:
            RobotError: the scene cannot be read.
        """
        return cls(read_scene(directory), f"scene {directory}", gate)

    @property
    def started(self) -> float:
        with self._lock:
            if self._started is None:
                self._started = time.monotonic()
            return self._started

    def elapsed(self) -> float:
        """Seconds since the scene started (starting it now if it had not)."""
        started = self.started  # first: on the first call the clock starts here, never after now
        return time.monotonic() - started

    def frames(self, stop: threading.Event) -> Iterator[np.ndarray]:
        """The picture of each moment, a few times a second; none while nothing is in view."""
        blank: np.ndarray | None = None
        while not stop.is_set() and not self.stopped.is_set():
            now = self.elapsed()
            if now >= self.scene.end:
                return
            current = [c for c in self.scene.pictures if c.second <= now]
            if current and current[-1].frames:
                cue = current[-1]
                index = min(len(cue.frames) - 1, int((now - cue.second) * cue.fps)) if cue.fps else 0
                yield cue.frames[index]
            else:
                if blank is None:
                    # An empty view is a dark frame: the camera still sees, there is nobody in it.
                    shape = next((c.frames[0].shape for c in self.scene.pictures if c.frames), (240, 320, 3))
                    blank = np.zeros(shape, dtype=np.uint8)
                yield blank
            self.stopped.wait(1 / FRAMES_PER_SECOND)

    def microphone(self) -> Callable[..., _SceneStream]:
        return lambda **settings: _SceneStream(self, **settings)

    def act(self, action: Action) -> None:
        """A recording cannot answer: what she says goes to the transcript and the status only."""

    def alive(self) -> bool:
        return True  # a recording is never disconnected: it ends when its sources do

    def reconnect(self) -> None:
        raise RobotError("a recorded scene cannot reconnect")

    def close(self) -> None:
        self.stopped.set()
