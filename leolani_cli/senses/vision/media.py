"""Pictures and videos as frames: what `perceive` reads, with a clear error for every bad input.

An image's header is read (with Pillow) before any pixel is decoded, so a file that claims
20000x20000 pixels is refused without allocating a gigabyte. Frames are RGB ``uint8`` arrays,
the order dlib and the classifier expect.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from leolani_cli.senses.vision.errors import MediaError

# 40 megapixels: a good phone camera's picture; more is refused rather than decoded.
MAX_PIXELS = 40_000_000
IMAGE_SUFFIXES = frozenset({".jpg", ".jpeg", ".png", ".bmp", ".gif", ".tif", ".tiff", ".webp", ".ppm", ".pgm"})
VIDEO_SUFFIXES = frozenset({".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg"})


@dataclass(frozen=True)
class Video:
    """A video file that opened and has at least one frame."""

    path: Path
    frames: int  # as the container says; 0 when it does not say
    fps: float
    width: int
    height: int


def _check_file(path: Path) -> None:
    if not path.exists():
        raise MediaError(f"{path}: no such file or directory")
    if not path.is_file():
        raise MediaError(f"{path}: not a file")
    if path.stat().st_size == 0:
        raise MediaError(f"{path}: the file is empty")


def read_image(path: Path):
    """The picture in a file as an RGB array.

    Raises:
        MediaError: missing, empty, not an image, corrupt, or larger than `MAX_PIXELS`.
    """
    import cv2
    import numpy as np
    from PIL import Image, UnidentifiedImageError

    _check_file(path)
    try:
        with Image.open(path) as header:  # reads the header only
            width, height = header.size
    except UnidentifiedImageError:
        raise MediaError(f"{path}: not an image (or a format that cannot be read)") from None
    except Image.DecompressionBombError as exc:
        # Pillow refuses a header of more than twice its own limit before we see the size.
        raise MediaError(f"{path}: the image claims too many pixels ({exc})") from None
    except (OSError, ValueError, SyntaxError) as exc:
        raise MediaError(f"{path}: cannot read the image: {exc}") from None
    if width * height > MAX_PIXELS:
        raise MediaError(f"{path}: the image claims {width}x{height} pixels, more than the "
                         f"{MAX_PIXELS // 1_000_000}-megapixel limit")
    data = np.fromfile(str(path), dtype=np.uint8)
    bgr = cv2.imdecode(data, cv2.IMREAD_COLOR)
    if bgr is None or bgr.size == 0:
        raise MediaError(f"{path}: the image is corrupt and cannot be decoded")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def open_video(path: Path) -> Video:
    """Checks that a video opens and has a first frame.

    Raises:
        MediaError: missing, empty, not a video, or no frames.
    """
    import cv2

    _check_file(path)
    capture = cv2.VideoCapture(str(path))
    try:
        if not capture.isOpened():
            raise MediaError(f"{path}: not a video that can be read")
        ok, frame = capture.read()
        if not ok or frame is None:
            raise MediaError(f"{path}: the video has no frames")
        frames = max(int(capture.get(cv2.CAP_PROP_FRAME_COUNT) or 0), 0)
        fps = float(capture.get(cv2.CAP_PROP_FPS) or 0.0)
        if frame.shape[0] * frame.shape[1] > MAX_PIXELS:
            raise MediaError(f"{path}: the video's frames are {frame.shape[1]}x{frame.shape[0]} pixels, "
                             f"more than the {MAX_PIXELS // 1_000_000}-megapixel limit")
        return Video(path, frames, fps if fps > 0 else 25.0, frame.shape[1], frame.shape[0])
    finally:
        capture.release()


def video_frames(video: Video) -> Iterator:
    """The frames of a video, in order, as RGB arrays."""
    import cv2

    capture = cv2.VideoCapture(str(video.path))
    try:
        while True:
            ok, frame = capture.read()
            if not ok:
                return
            yield cv2.cvtColor(frame, cv2.COLOR_BGR2RGB)
    finally:
        capture.release()


def is_video(path: Path) -> bool:
    return path.suffix.lower() in VIDEO_SUFFIXES


def images_in(directory: Path) -> list[Path]:
    """The image files of a directory (not its subdirectories), by name.

    Raises:
        MediaError: the directory holds no image.
    """
    found = sorted(p for p in directory.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)
    if not found:
        raise MediaError(f"{directory}: no images in the directory "
                         f"(looked for {', '.join(sorted(IMAGE_SUFFIXES))})")
    return found


def inputs(path: Path) -> list[Path]:
    """The files one command-line argument names: itself, or a directory's images.

    Raises:
        MediaError: nothing there, or a directory without images.
    """
    if path.is_dir():
        return images_in(path)
    _check_file(path)
    return [path]
