"""Faces in a picture: where they are (a detector) and whose they look like (a 128-d embedding).

Detectors are one interface with a registry (``hog``, dlib's HOG + linear SVM, fast on a CPU;
``cnn``, dlib's MMOD CNN, slower and better at angles). The encoder is dlib's ResNet face
recogniser over the 5-point landmarks: faces of one person lie within 0.6 of each other.
The model files come from the PyPI package ``face-recognition-models``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import Protocol

from leolani_cli.dialogue.port import Box
from leolani_cli.senses.vision.errors import VisionUnavailable

ENCODER_MODEL = "dlib_face_recognition_resnet_model_v1"


@dataclass(frozen=True)
class DetectedFace:
    """A face found in a frame, with the detector's score mapped to 0..1."""

    box: Box
    confidence: float


class FaceDetector(Protocol):
    """Finds faces in an RGB frame."""

    name: str

    def detect(self, frame) -> list[DetectedFace]: ...


def _dlib():
    try:
        import dlib
        import face_recognition_models
    except ImportError as exc:
        raise VisionUnavailable(f"face recognition needs {exc.name}: pip install 'leolani[vision]'") from None
    return dlib, face_recognition_models


def _box(rect, scale: float, width: int, height: int) -> Box:
    left, top = max(int(rect.left() / scale), 0), max(int(rect.top() / scale), 0)
    right, bottom = min(int(rect.right() / scale), width - 1), min(int(rect.bottom() / scale), height - 1)
    return Box(left, top, max(right - left, 1), max(bottom - top, 1))


def _scaled(frame, max_side: int):
    """The frame shrunk so its longer side is at most ``max_side`` (detection time grows with area)."""
    import cv2

    height, width = frame.shape[:2]
    scale = min(1.0, max_side / max(height, width))
    if scale < 1.0:
        frame = cv2.resize(frame, (round(width * scale), round(height * scale)), interpolation=cv2.INTER_AREA)
    return frame, scale


class HogDetector:
    """dlib's HOG face detector, run on the frame shrunk to ``max_side`` and upsampled when small.

    Args:
        max_side: the longer side the frame is shrunk to first; faces smaller than about 40 pixels
            at that size are missed.
    """

    name = "hog"

    def __init__(self, max_side: int = 480) -> None:
        dlib, _ = _dlib()
        self._detector = dlib.get_frontal_face_detector()
        self.max_side = max_side

    def detect(self, frame) -> list[DetectedFace]:
        small, scale = _scaled(frame, self.max_side)
        # Small pictures (a 250-pixel portrait) need one upsampling for their faces to reach 80 pixels.
        upsample = 1 if max(small.shape[:2]) < 400 else 0
        rects, scores, _ = self._detector.run(small, upsample, 0.0)
        height, width = frame.shape[:2]
        return [DetectedFace(_box(r, scale, width, height), _unit(score))
                for r, score in zip(rects, scores)]


class CnnDetector:
    """dlib's MMOD CNN face detector (several times slower than HOG on a CPU)."""

    name = "cnn"

    def __init__(self, max_side: int = 480) -> None:
        dlib, models = _dlib()
        self._detector = dlib.cnn_face_detection_model_v1(models.cnn_face_detector_model_location())
        self.max_side = max_side

    def detect(self, frame) -> list[DetectedFace]:
        small, scale = _scaled(frame, self.max_side)
        height, width = frame.shape[:2]
        return [DetectedFace(_box(d.rect, scale, width, height), _unit(d.confidence))
                for d in self._detector(small, 1 if max(small.shape[:2]) < 400 else 0)]


def _unit(score: float) -> float:
    """A detector's margin (about -0.5..3) as a 0..1 confidence: a logistic curve."""
    import math

    return round(1.0 / (1.0 + math.exp(-2.0 * float(score))), 3)


DETECTORS: dict[str, Callable[[], FaceDetector]] = {"hog": HogDetector, "cnn": CnnDetector}


def face_detector(name: str = "hog") -> FaceDetector:
    """The detector registered under ``name``.

    Raises:
        KeyError: no detector has that name (the message lists those that do).
    """
    try:
        return DETECTORS[name]()
    except KeyError:
        raise KeyError(f"no face detector {name!r}: use one of {', '.join(DETECTORS)}") from None


class FaceEncoder:
    """dlib's ResNet: a 128-d embedding of a face from its 5 landmarks (an aligned 150-pixel chip)."""

    model = ENCODER_MODEL

    def __init__(self) -> None:
        dlib, models = _dlib()
        self._dlib = dlib
        self._landmarks = dlib.shape_predictor(models.pose_predictor_five_point_model_location())
        self._resnet = dlib.face_recognition_model_v1(models.face_recognition_model_location())

    def encode(self, frame, box: Box):
        """The face's embedding as a numpy vector of 128 floats."""
        import numpy as np

        rect = self._dlib.rectangle(box.left, box.top, box.left + box.width, box.top + box.height)
        shape = self._landmarks(frame, rect)
        return np.asarray(self._resnet.compute_face_descriptor(frame, shape), dtype=np.float64)


@lru_cache(maxsize=1)
def shared_encoder() -> FaceEncoder:
    """One encoder per process: loading the ResNet takes a quarter of a second."""
    return FaceEncoder()
