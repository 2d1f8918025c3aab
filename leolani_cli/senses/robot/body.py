"""The robot interface: what a body has (camera, microphone, speaker, motion, gestures, tablet,
LEDs), the streams it gives and the actions it carries out; and the registry of adapters by name.

An adapter gives the camera as RGB frames (`frames`), the microphone as an input-stream factory
of the kind `Microphone` takes (the same callback as sounddevice's), and is an action sink
(`act`): it carries out `Say`, `LookAt` and `Gesture` where it has the parts, and ignores the rest.
The adapters are chosen by name in `registry`.
"""

from __future__ import annotations

import enum
import threading
from collections.abc import Callable, Iterator
from typing import Protocol

import numpy as np

from leolani_cli.dialogue.port import Action
from leolani_cli.senses.errors import SenseError


class Part(str, enum.Enum):
    """What a robot may have; each adapter declares its own (a NAO has no tablet, a laptop no motors)."""

    CAMERA = "camera"
    MICROPHONE = "microphone"
    SPEAKER = "speaker"
    MOTION = "motion"
    GESTURES = "gestures"
    TABLET = "tablet"
    LEDS = "leds"


class RobotError(SenseError):
    """A robot cannot be opened or used: unknown adapter, missing device, refused connection (one line)."""


class ConnectionLost(RobotError):
    """The connection to the robot was lost while it was in use."""


class Robot(Protocol):
    """A body for the dialogue.

    Attributes:
        name: the adapter's name and where it is (``pepper tcp://10.0.0.4:9559``), for messages.
        parts: what it has.
    """

    name: str
    parts: frozenset[Part]

    def frames(self, stop: threading.Event) -> Iterator[np.ndarray]:
        """The camera's RGB frames as they come, until ``stop`` is set or the camera ends.

        Raises:
            ConnectionLost: the robot went away.
        """
        ...

    def microphone(self) -> Callable[..., object]:
        """A factory of input streams (sounddevice's settings and callback) for `Microphone`."""
        ...

    def act(self, action: Action) -> None:
        """Carries out what it can of an action (say it, look at the person, gesture)."""
        ...

    def alive(self) -> bool:
        """True while the robot can be used (a connection is up; a scene is not over)."""
        ...

    def reconnect(self) -> None:
        """Connects again after `ConnectionLost`.

        Raises:
            RobotError: it cannot (yet).
        """
        ...

    def close(self) -> None:
        """Lets go of the devices and the connection."""
        ...
