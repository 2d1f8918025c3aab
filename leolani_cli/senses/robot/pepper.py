"""Pepper and NAO through NAOqi's Python SDK `qi`: ALVideoDevice frames, ALAudioDevice sound,
ALAnimatedSpeech (or ALTextToSpeech) speech, ALMotion and ALTracker to look at the person.

Sound comes the NAOqi way: the adapter registers a service of its own whose ``processRemote`` the
robot calls with each buffer of the front microphone (16 kHz mono, 16-bit), after
``ALAudioDevice.setClientPreferences`` and ``subscribe``. What the robot has is read from the
services it offers (a NAO has no ALTabletService).
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Callable, Iterator
from types import ModuleType

import numpy as np

from leolani_cli.dialogue.port import Action, Gesture, LookAt, Say
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.robot.body import ConnectionLost, Part, RobotError
from leolani_cli.senses.robot.naoqi_auth import AuthenticatorFactory, Login, read_login

# ALVideoDevice's constants: the top camera, 320x240 (kQVGA), RGB (kRGBColorSpace).
TOP_CAMERA, QVGA, RGB_COLOURS = 0, 1, 11
# ALAudioDevice's front microphone, at the rate the recognisers take; 0: not interleaved.
FRONT_MICROPHONE, AUDIO_RATE = 3, 16000
FRAMES_PER_SECOND = 5
# The name under which the robot calls back with sound, and under which the camera is subscribed.
CLIENT = "LeolaniListener"

# Which service gives which part.
PART_SERVICES = {
    Part.CAMERA: ("ALVideoDevice",),
    Part.MICROPHONE: ("ALAudioDevice",),
    Part.SPEAKER: ("ALAnimatedSpeech", "ALTextToSpeech"),
    Part.MOTION: ("ALMotion", "ALTracker"),
    Part.GESTURES: ("ALAnimationPlayer",),
    Part.TABLET: ("ALTabletService",),
    Part.LEDS: ("ALLeds",),
}


def import_qi() -> ModuleType:
    """NAOqi's qi module.

    Raises:
        RobotError: qi is not installed, or vosk was imported first (qi then aborts the process).
    """
    if "qi" not in sys.modules and "vosk" in sys.modules:
        # libqi and vosk's Kaldi clash when vosk is loaded first: the process aborts, no exception.
        raise RobotError("the pepper robot must be connected before the vosk recogniser is loaded "
                         "(qi aborts the process when vosk came first)")
    try:
        import qi
    except ImportError:
        raise RobotError("the pepper robot needs NAOqi's qi package: pip install 'leolani[robot]'") from None
    # libqi logs to standard error on its own ("[W] ... No Application was created"); what matters
    # reaches the user as one line from this adapter instead.
    qi.logging.setLevel(qi.logging.SILENT)
    return qi


def _bytes(data) -> bytes:
    """A NAOqi binary value (bytearray from qi's raw type, or bytes) as bytes."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    raise RobotError(f"the robot sent {type(data).__name__} where a binary buffer was expected")


class _Listener:
    """The service the robot calls with sound; it cuts the buffers into the blocks `Microphone` reads."""

    def __init__(self) -> None:
        self.callback: Callable | None = None
        self.blocksize = 0
        self._pending = b""
        self._lock = threading.Lock()

    def processRemote(self, channels: int, samples: int, timestamp, buffer) -> None:  # noqa: N802 - NAOqi's name
        with self._lock:
            callback = self.callback
            if callback is None:
                return
            self._pending += _bytes(buffer)
            step = self.blocksize * 2
            while len(self._pending) >= step:
                block, self._pending = self._pending[:step], self._pending[step:]
                callback(np.frombuffer(block, dtype="<i2").reshape(-1, 1), self.blocksize, None, None)


def _bind_listener(qi: ModuleType) -> type:
    """The listener with ``processRemote`` typed, so the sound arrives as raw bytes (a dynamic would not)."""

    class Listener(_Listener):
        @qi.bind(qi.Void, [qi.Int32, qi.Int32, qi.Dynamic, qi.Buffer])
        def processRemote(self, channels, samples, timestamp, buffer) -> None:  # noqa: N802
            _Listener.processRemote(self, channels, samples, timestamp, buffer)

    return Listener


class _RobotStream:
    """An input stream over the robot's microphone, shaped like sounddevice's (`Microphone` opens it)."""

    def __init__(self, robot: "PepperRobot", **settings) -> None:
        if settings.get("samplerate", AUDIO_RATE) != AUDIO_RATE or settings.get("channels", 1) != 1:
            raise RobotError("the robot's microphone gives 16 kHz mono only")
        self.robot = robot
        self.settings = settings

    def __enter__(self) -> "_RobotStream":
        self.robot._listen(self.settings["callback"], self.settings["blocksize"], self.settings.get("finished_callback"))
        return self

    def __exit__(self, *exc) -> None:
        self.robot._stop_listening()


class PepperRobot:
    """A Pepper or NAO over a qi session.

    Args:
        url: the robot's address, ``tcp://HOST:9559`` (or ``tcps://HOST:9503`` on NAOqi 2.9).
        gate: shut while she speaks, so the robot's microphone does not hear her.
        login: NAOqi 2.9's user and password; None: `read_login` (environment or config file).
    """

    def __init__(self, url: str, gate: SpeakingGate, login: Login | None = None) -> None:
        self.qi = import_qi()
        self.url = url
        self.name = f"pepper {url}"
        self.gate = gate
        self.login = login if login is not None else read_login()
        self.session = None
        self.parts: frozenset[Part] = frozenset()
        self._services: dict[str, object] = {}
        self._offered: set[str] = set()
        self._listener = _bind_listener(self.qi)()
        self._listener_id: int | None = None
        self._finished: Callable[[], None] | None = None
        self._tracking = False

    @classmethod
    def connect(cls, url: str, gate: SpeakingGate, login: Login | None = None) -> "PepperRobot":
        """A robot, connected.

        Raises:
            RobotError: qi is missing, or the robot cannot be reached or refuses the login.
        """
        robot = cls(url, gate, login)
        robot.reconnect()
        return robot

    # --- the connection -----------------------------------------------------------------------

    def reconnect(self) -> None:
        """Opens a new session to the robot and reads what it has.

        Raises:
            RobotError: it cannot be reached, refuses the login, or has no camera nor microphone.
        """
        session = self.qi.Session()
        if self.login is not None:
            session.setClientAuthenticatorFactory(AuthenticatorFactory(self.login))
        elif self.url.startswith("tcps://"):
            from leolani_cli.senses.robot.naoqi_auth import PASSWORD_VARIABLE, USER_VARIABLE, config_path

            raise RobotError(f"NAOqi 2.9 ({self.url}) needs a login: set {USER_VARIABLE} and {PASSWORD_VARIABLE}, "
                             f"or write [naoqi] user and password in {config_path()}")
        try:
            session.connect(self.url)
        except RuntimeError as exc:
            raise RobotError(f"cannot connect to the robot at {self.url}: {' '.join(str(exc).split())}") from None
        offered = {info["name"] for info in session.services()}
        self.session = session
        self._services = {}
        self.parts = frozenset(part for part, names in PART_SERVICES.items() if any(n in offered for n in names))
        self._offered = offered
        self._listener_id = None
        self._tracking = False
        if Part.CAMERA not in self.parts and Part.MICROPHONE not in self.parts:
            raise RobotError(f"the robot at {self.url} offers neither ALVideoDevice nor ALAudioDevice")

    def alive(self) -> bool:
        return self.session is not None and self.session.isConnected()

    def _service(self, *names: str):
        """The first of the named services the robot offers (cached for this session), or None."""
        for name in names:
            if name in self._services:
                return self._services[name]
            if name in self._offered:
                self._services[name] = self._call(self.session.service, name)
                return self._services[name]
        return None

    def _call(self, method, *args):
        """A call to the robot; a dropped connection becomes `ConnectionLost`."""
        try:
            return method(*args)
        except RuntimeError as exc:
            if not self.alive():
                raise ConnectionLost(f"lost the connection to the robot at {self.url}") from None
            raise RobotError(f"the robot at {self.url}: {' '.join(str(exc).split())}") from None

    # --- the camera ---------------------------------------------------------------------------

    def frames(self, stop: threading.Event) -> Iterator[np.ndarray]:
        """The top camera's RGB frames, about five a second."""
        video = self._service("ALVideoDevice")
        if video is None:
            return
        handle = self._call(video.subscribeCamera, CLIENT, TOP_CAMERA, QVGA, RGB_COLOURS, FRAMES_PER_SECOND)
        try:
            while not stop.is_set():
                started = time.monotonic()
                image = self._call(video.getImageRemote, handle)
                if image:
                    width, height, layers, data = int(image[0]), int(image[1]), int(image[2]), _bytes(image[6])
                    yield np.frombuffer(data, dtype=np.uint8).reshape(height, width, layers)[:, :, :3].copy()
                stop.wait(max(0.0, 1 / FRAMES_PER_SECOND - (time.monotonic() - started)))
        finally:
            if self.alive():
                try:
                    video.unsubscribe(handle)
                except RuntimeError:
                    pass  # the robot is going away: nothing to let go of

    # --- the microphone -----------------------------------------------------------------------

    def microphone(self) -> Callable[..., _RobotStream]:
        if Part.MICROPHONE not in self.parts:
            raise RobotError(f"the robot at {self.url} has no microphone (no ALAudioDevice)")
        return lambda **settings: _RobotStream(self, **settings)

    def _listen(self, callback: Callable, blocksize: int, finished: Callable[[], None] | None) -> None:
        audio = self._service("ALAudioDevice")
        self._listener.blocksize, self._listener.callback = blocksize, callback
        self._finished = finished
        self.session.disconnected.connect(lambda reason: self._end_listening())
        if self._listener_id is None:
            self._listener_id = self._call(self.session.registerService, CLIENT, self._listener)
        self._call(audio.setClientPreferences, CLIENT, AUDIO_RATE, FRONT_MICROPHONE, 0)
        self._call(audio.subscribe, CLIENT)

    def _end_listening(self) -> None:
        """The microphone's stream ends (its reader stops waiting) when the connection drops or on close."""
        self._listener.callback = None
        finished, self._finished = self._finished, None
        if finished is not None:
            finished()

    def _stop_listening(self) -> None:
        if self.alive():
            try:
                self._service("ALAudioDevice").unsubscribe(CLIENT)
            except RuntimeError:
                pass
        self._listener.callback = None

    # --- the actions --------------------------------------------------------------------------

    def act(self, action: Action) -> None:
        """`Say` with gestures where it can (ALAnimatedSpeech), `LookAt` by face tracking, `Gesture` by tag."""
        if isinstance(action, Say):
            animated = self._service("ALAnimatedSpeech")
            with self.gate.speaking():
                if animated is not None:
                    # "contextual": the robot moves its arms with what it says, as people do.
                    self._call(animated.say, action.text, {"bodyLanguageMode": "contextual"})
                else:
                    self._call(self._service("ALTextToSpeech").say, action.text)
        elif isinstance(action, LookAt) and Part.MOTION in self.parts:
            self._look_at_faces()
        elif isinstance(action, Gesture) and Part.GESTURES in self.parts:
            self._call(self._service("ALAnimationPlayer").runTag, action.name)

    def _look_at_faces(self) -> None:
        """Head stiff and ALTracker following the face: the robot keeps looking at the person it talks to."""
        if self._tracking:
            return
        motion, tracker = self._service("ALMotion"), self._service("ALTracker")
        if motion is not None:
            self._call(motion.setStiffnesses, "Head", 1.0)
        if tracker is not None:
            self._call(tracker.registerTarget, "Face", 0.15)  # a face about 15 cm wide
            self._call(tracker.track, "Face")
            self._tracking = True

    def close(self) -> None:
        if self.session is None:
            return
        if self.alive():
            try:
                if self._tracking:
                    self._service("ALTracker").stopTracker()
                if self._listener_id is not None:
                    self.session.unregisterService(self._listener_id)
            except RuntimeError:
                pass
            self.session.close()
        self._end_listening()
