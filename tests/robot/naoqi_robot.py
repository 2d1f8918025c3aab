"""A robot without a robot: a real qi session (`listenStandalone`) hosting services named like NAOqi's.

They do what the adapter relies on and record what it asks: ALVideoDevice serves the current
picture, ALAudioDevice calls the subscriber's ``processRemote`` with WAV files at real-time pace
(NAOqi's protocol), ALAnimatedSpeech and ALTextToSpeech record what is said, ALMotion, ALTracker
and ALAnimationPlayer record what they are asked. Binary values travel as qi's raw type, as NAOqi's do.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path

import numpy as np
import qi

qi.logging.setLevel(qi.logging.SILENT)  # libqi logs every service registered; the tests need none of it

from leolani_cli.senses.hearing.audio import RATE, read_wav

# NAOqi's front microphone buffers: 170 ms at 16 kHz (what a Pepper sends, give or take).
BUFFER_SAMPLES = 2730


class Video:
    def __init__(self) -> None:
        self.picture: np.ndarray | None = None
        self.subscribed: list[tuple] = []
        self.unsubscribed: list[str] = []

    def subscribeCamera(self, name, camera, resolution, colour_space, fps):  # noqa: N802
        self.subscribed.append((name, camera, resolution, colour_space, fps))
        return f"{name}_0"

    @qi.bind("(iiiiiiri)", ["m"])
    def getImageRemote(self, handle):  # noqa: N802
        picture = self.picture if self.picture is not None else np.zeros((240, 320, 3), np.uint8)
        height, width, layers = picture.shape
        return (width, height, layers, 11, int(time.time()), 0, np.ascontiguousarray(picture).tobytes(), 0)

    def unsubscribe(self, handle):
        self.unsubscribed.append(handle)


class Audio:
    """Plays the queued sounds (with silence between) into the subscriber, as the robot's microphone would."""

    def __init__(self, session: qi.Session) -> None:
        self.session = session
        self.preferences: list[tuple] = []
        self.subscribers: list[str] = []
        self.sounds: list[tuple[float, Path]] = []   # (seconds after subscribe, file)
        self._stop = threading.Event()

    def setClientPreferences(self, name, rate, channel, deinterleave):  # noqa: N802
        self.preferences.append((name, rate, channel, deinterleave))

    def subscribe(self, name):
        self.subscribers.append(name)
        threading.Thread(target=self._play, args=(name,), daemon=True).start()

    def unsubscribe(self, name):
        self._stop.set()

    def _play(self, name: str) -> None:
        client = self.session.service(name)
        end = max((at + read_wav(p).seconds for at, p in self.sounds), default=0.0) + 2.0
        track = np.zeros(int(end * RATE), np.float32)
        for at, path in self.sounds:
            samples = read_wav(path).samples
            track[int(at * RATE):int(at * RATE) + len(samples)] = samples
        pcm = (np.clip(track, -1, 1) * 32767).astype("<i2")
        started = time.monotonic()
        for index, offset in enumerate(range(0, len(pcm), BUFFER_SAMPLES)):
            if self._stop.is_set():
                return
            block = pcm[offset:offset + BUFFER_SAMPLES]
            try:
                client.processRemote(1, len(block), [int(time.time()), 0], block.tobytes())
            except RuntimeError:
                return  # the subscriber went away
            time.sleep(max(0.0, started + (index + 1) * BUFFER_SAMPLES / RATE - time.monotonic()))


class Speech:
    def __init__(self, robot: "NaoqiRobot") -> None:
        self.robot = robot

    def say(self, text, configuration=None):
        self.robot.said.append(text)
        self.robot.configurations.append(configuration)
        self.robot.gate_shut_while_speaking.append(self.robot.gate.is_shut() if self.robot.gate else None)


class TextToSpeech:
    def __init__(self, robot: "NaoqiRobot") -> None:
        self.robot = robot

    def say(self, text):
        self.robot.said.append(text)


class Recorder:
    """Any service whose calls are only recorded: ALMotion, ALTracker, ALAnimationPlayer, ALLeds."""

    def __init__(self, service: str, calls: list, methods: tuple[str, ...]) -> None:
        for method in methods:
            setattr(self, method, self._recording(service, method, calls))

    @staticmethod
    def _recording(service, method, calls):
        def call(*args):
            calls.append((service, method, *args))
        return call


class NaoqiRobot:
    """The session and its services; ``url`` is where the adapter connects.

    Args:
        tablet: offer ALTabletService (a Pepper) or not (a NAO).
        animated: offer ALAnimatedSpeech, or only ALTextToSpeech.
        port: listen on this port (0: any free one).
    """

    def __init__(self, tablet: bool = True, animated: bool = True, port: int = 0, gate=None) -> None:
        self.session = qi.Session()
        self.session.listenStandalone(f"tcp://127.0.0.1:{port}")
        self.url = self.session.endpoints()[0]
        self.said: list[str] = []
        self.configurations: list = []
        self.gate_shut_while_speaking: list = []
        self.gate = gate
        self.calls: list[tuple] = []
        self.video = Video()
        self.audio = Audio(self.session)
        self.session.registerService("ALVideoDevice", self.video)
        self.session.registerService("ALAudioDevice", self.audio)
        if animated:
            self.session.registerService("ALAnimatedSpeech", Speech(self))
        self.session.registerService("ALTextToSpeech", TextToSpeech(self))
        self.session.registerService("ALMotion", Recorder("ALMotion", self.calls, ("setStiffnesses",)))
        self.session.registerService("ALTracker", Recorder("ALTracker", self.calls,
                                                           ("registerTarget", "track", "stopTracker")))
        self.session.registerService("ALAnimationPlayer", Recorder("ALAnimationPlayer", self.calls, ("runTag",)))
        self.session.registerService("ALLeds", Recorder("ALLeds", self.calls, ("fadeRGB",)))
        if tablet:
            self.session.registerService("ALTabletService", Recorder("ALTabletService", self.calls, ("showWebview",)))

    @property
    def port(self) -> int:
        return int(self.url.rsplit(":", 1)[1])

    def close(self) -> None:
        self.session.close()
