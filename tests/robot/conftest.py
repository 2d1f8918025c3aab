"""Fixtures of the robot tests: scenes written from skimage's pictures and the speech WAV fixtures."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
from skimage import data

from tests.speech.conftest import SELENE

DATA = Path(__file__).parent / "data"
YES_CORRECT = DATA / "yes-correct.wav"

HELLO = ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]
CONFIRM = ["I hope I am correct and your name is: Selene."]
FRIEND = ["Nice to meet you Selene. Now I have a new friend.", "Where are you from?"]


def picture(name: str) -> np.ndarray:
    return np.ascontiguousarray(getattr(data, name)())


def astronaut_again() -> np.ndarray:
    """The astronaut flipped and smaller: the same face, not the same picture."""
    return np.ascontiguousarray(cv2.resize(picture("astronaut")[:, ::-1], (330, 330), interpolation=cv2.INTER_AREA))


def write_scene(folder: Path, lines: list[tuple[float, str | np.ndarray | Path]]) -> Path:
    """A scene directory: pictures written as PNG files, sounds named by path, ``-`` and ``end`` as they are."""
    folder.mkdir(parents=True, exist_ok=True)
    script = ["# written by the robot tests"]
    for index, (second, what) in enumerate(lines):
        if isinstance(what, np.ndarray):
            name = f"picture-{index}.png"
            assert cv2.imwrite(str(folder / name), cv2.cvtColor(what, cv2.COLOR_RGB2BGR))
            what = name
        script.append(f"{second:g} {what}")
    (folder / "scene.txt").write_text("\n".join(script) + "\n", encoding="utf-8")
    return folder


def meeting_scene(folder: Path) -> Path:
    """The issue's scene: an unknown face, her name from audio (confirmed: she hears it at low
    confidence), the person leaves, a cat comes by, the person comes back."""
    return write_scene(folder, [
        (0, picture("astronaut")),
        (1.5, SELENE),
        (5.5, YES_CORRECT),
        # Room for a slow recogniser: the "yes" must be answered before she leaves (at ~2 s a reply
        # on a crowded machine, see docs/PERFORMANCE.md), and she must be gone before the cat comes.
        (10, "-"),
        (12, picture("chelsea")),
        (14.5, astronaut_again()),
        (18.5, "end"),
    ])


@pytest.fixture(scope="session")
def whisper():
    from leolani_cli.senses.hearing.recognition import open_recogniser

    return open_recogniser("whisper")
