"""Real pictures from skimage.data, written as files, and short videos assembled from them."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
from skimage import data


def rgb(name: str) -> np.ndarray:
    return np.ascontiguousarray(getattr(data, name)())


def save(path: Path, image: np.ndarray) -> Path:
    assert cv2.imwrite(str(path), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    return path


def flipped_rescaled_astronaut() -> np.ndarray:
    return np.ascontiguousarray(cv2.resize(rgb("astronaut")[:, ::-1], (330, 330), interpolation=cv2.INTER_AREA))


def grey_cat() -> np.ndarray:
    """Chelsea in black and white: still a cat, but one that looks nothing like the ginger one."""
    grey = cv2.cvtColor(rgb("chelsea"), cv2.COLOR_RGB2GRAY)
    return np.ascontiguousarray(np.dstack([grey] * 3))


def lfw_faces(count: int = 8) -> list[np.ndarray]:
    """Faces of other people from lfw_subset (the first 100 are faces), enlarged to 150 pixels."""
    faces = data.lfw_subset()[:count]
    return [np.ascontiguousarray(np.dstack([cv2.resize((f * 255).astype(np.uint8), (150, 150))] * 3))
            for f in faces]


def frame_640(image: np.ndarray) -> np.ndarray:
    """The picture letterboxed into a 640x480 frame."""
    canvas = np.zeros((480, 640, 3), dtype=np.uint8)
    h, w = image.shape[:2]
    scale = min(640 / w, 480 / h)
    small = cv2.resize(image, (int(w * scale), int(h * scale)), interpolation=cv2.INTER_AREA)
    top, left = (480 - small.shape[0]) // 2, (640 - small.shape[1]) // 2
    canvas[top:top + small.shape[0], left:left + small.shape[1]] = small
    return canvas


def write_video(path: Path, frames: list[np.ndarray], fps: float = 10.0) -> Path:
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, (640, 480))
    assert writer.isOpened()
    for f in frames:
        writer.write(cv2.cvtColor(frame_640(f), cv2.COLOR_RGB2BGR))
    writer.release()
    return path


@pytest.fixture(scope="session")
def pictures(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("pictures")
    return {
        "astronaut": save(folder / "astronaut.png", rgb("astronaut")),
        "chelsea": save(folder / "chelsea.png", rgb("chelsea")),
        "coffee": save(folder / "coffee.jpg", rgb("coffee")),
        "flipped": save(folder / "flipped.png", flipped_rescaled_astronaut()),
    }


@pytest.fixture(scope="session")
def cat_video(tmp_path_factory) -> Path:
    """The ginger cat, a cup of coffee, the ginger cat again: two things, not three."""
    folder = tmp_path_factory.mktemp("video")
    frames = [rgb("chelsea")] * 12 + [rgb("coffee")] * 12 + [rgb("chelsea")] * 12
    return write_video(folder / "cat-coffee-cat.avi", frames)


@pytest.fixture(scope="session")
def two_cats_video(tmp_path_factory) -> Path:
    """The ginger cat, a cup of coffee, then a grey cat: two cats."""
    folder = tmp_path_factory.mktemp("video")
    frames = [rgb("chelsea")] * 12 + [rgb("coffee")] * 12 + [grey_cat()] * 12
    return write_video(folder / "two-cats.avi", frames)


@pytest.fixture(scope="session")
def astronaut_video(tmp_path_factory) -> Path:
    """The astronaut for 20 frames, moving a little: one person."""
    folder = tmp_path_factory.mktemp("video")
    base = rgb("astronaut")
    frames = [np.roll(base, 3 * i, axis=1) for i in range(20)]
    return write_video(folder / "astronaut.avi", frames)
