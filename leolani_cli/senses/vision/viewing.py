"""Perceiving files: an image, a video or a directory of images, each one view.

Everything is read and perceived before anything is stored, so a bad file among good ones
leaves the brain as it was.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from leolani_cli.senses.vision import media
from leolani_cli.senses.vision.perception import Perceiver, Scene


@dataclass(frozen=True)
class Progress:
    """How far a video is: frames done, frames in all (0: unknown), frames per second so far."""

    done: int
    total: int
    fps: float


def perceive_file(path: Path, perceiver: Perceiver, annotate_to: Path | None = None,
                  on_progress: Callable[[Progress], None] | None = None) -> Scene:
    """The scene of one image or video file.

    Raises:
        MediaError: the file cannot be read, or the annotation cannot be written.
    """
    import time

    from leolani_cli.senses.vision import annotate

    if media.is_video(path):
        video = media.open_video(path)
        out = annotate.VideoOut(annotate_to, video.fps, (video.width, video.height)) if annotate_to else None
        start, done = time.perf_counter(), 0
        try:
            for image in media.video_frames(video):
                changes = perceiver.frame(image)
                done += 1
                if out is not None:
                    out.write(annotate.draw(image, changes))
                if on_progress is not None:
                    on_progress(Progress(done, video.frames, done / max(time.perf_counter() - start, 1e-9)))
        finally:
            if out is not None:
                out.close()
        return perceiver.scene(str(path))
    image = media.read_image(path)
    changes = perceiver.frame(image)
    if annotate_to is not None:
        annotate.write_image(annotate_to, annotate.draw(image, changes))
    return perceiver.scene(str(path))


def perceive_path(path: Path, make_perceiver: Callable[[bool], Perceiver], annotate_to: Path | None = None,
                  on_progress: Callable[[Progress], None] | None = None) -> list[Scene]:
    """The scenes of a file, or of each image of a directory.

    Args:
        path: an image, a video, or a directory of images.
        make_perceiver: a fresh perceiver for one view; its argument says whether the view is a video.
        annotate_to: where to write the annotated picture or video (for a directory: a directory).
        on_progress: told after each frame of a video.

    Raises:
        MediaError: nothing readable there, or a file that cannot be read.
    """
    files = media.inputs(path)
    if annotate_to is not None and path.is_dir():
        try:
            annotate_to.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise media.MediaError(f"{annotate_to}: cannot write the annotated pictures there: {exc.strerror}") from None
    scenes = []
    for file in files:
        target = annotate_to / file.name if annotate_to is not None and path.is_dir() else annotate_to
        scenes.append(perceive_file(file, make_perceiver(media.is_video(file)), target, on_progress))
    return scenes
