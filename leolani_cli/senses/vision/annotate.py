"""Boxes and labels drawn onto a picture or the frames of a video (OpenCV's drawing)."""

from __future__ import annotations

from pathlib import Path

from leolani_cli.senses.vision.errors import MediaError
from leolani_cli.senses.vision.perception import FrameChanges

KNOWN, UNKNOWN, OBJECT = (40, 200, 40), (230, 60, 60), (250, 200, 40)  # RGB


def _label(image, text: str, left: int, top: int, colour) -> None:
    import cv2

    (w, h), base = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.5, 1)
    top = max(top, h + base + 2)
    cv2.rectangle(image, (left, top - h - base - 2), (left + w + 4, top), colour, -1)
    cv2.putText(image, text, (left + 2, top - base), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)


def draw(image, changes: FrameChanges):
    """A copy of an RGB frame with its faces boxed and named and its objects listed."""
    import cv2

    out = image.copy()
    for track, box in changes.faces:
        colour = KNOWN if track.identity else UNKNOWN
        cv2.rectangle(out, (box.left, box.top), (box.left + box.width, box.top + box.height), colour, 2)
        name = track.identity or "unknown"
        _label(out, f"{name} {track.confidence:.2f}" if track.identity else name, box.left, box.top, colour)
    for row, thing in enumerate(changes.objects):
        _label(out, f"{thing.label} ({thing.cls}) {thing.confidence:.2f}", 4, 22 + 22 * row, OBJECT)
    return out


def write_image(path: Path, image) -> None:
    """Writes an RGB picture; the format is the file's suffix.

    Raises:
        MediaError: OpenCV cannot write that format or that place.
    """
    import cv2

    try:
        written = cv2.imwrite(str(path), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    except cv2.error:  # OpenCV raises for a suffix it has no writer for
        written = False
    if not written:
        raise MediaError(f"{path}: cannot write an annotated image there (use .png or .jpg)")


class VideoOut:
    """An annotated video being written, frame by frame (MJPG in .avi, mp4v in .mp4)."""

    def __init__(self, path: Path, fps: float, size: tuple[int, int]) -> None:
        import cv2

        fourcc = cv2.VideoWriter_fourcc(*("mp4v" if path.suffix.lower() == ".mp4" else "MJPG"))
        self._cv2 = cv2
        self._writer = cv2.VideoWriter(str(path), fourcc, fps, size)
        if not self._writer.isOpened():
            raise MediaError(f"{path}: cannot write an annotated video there (use .avi or .mp4)")

    def write(self, image) -> None:
        self._writer.write(self._cv2.cvtColor(image, self._cv2.COLOR_RGB2BGR))

    def close(self) -> None:
        self._writer.release()
