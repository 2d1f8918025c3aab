"""A picture or a video in; the people and the objects in it out, one per physical thing.

`Perceiver` holds what the senses need (a face detector, the encoder, the face store, an object
classifier and the brain's classes) and follows faces and objects from frame to frame. It knows
nothing of terminals or files: `perceive_media` reads them, and `eyes` turns its results into
the port's events.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from leolani_cli.dialogue.port import Box
from leolani_cli.senses.vision.face_store import FaceStore
from leolani_cli.senses.vision.tracking import FaceTrack, FaceTracker, ObjectTrack, ObjectTracker, appearance

# Below this (summed) probability a classifier's label is not taken for something seen: at 0.3
# the astronaut's helmet (0.23 "football helmet") is not reported, the cat (0.96) is.
MIN_OBJECT_CONFIDENCE = 0.3
MAX_EMBEDDINGS = 20  # per track: enough to enrol a face from several angles


@dataclass
class FrameChanges:
    """What changed with one frame: tracks that appeared or left, and what is in view in it."""

    index: int
    faces: list[tuple[FaceTrack, Box]] = field(default_factory=list)
    appeared: list[FaceTrack] = field(default_factory=list)
    left: list[FaceTrack] = field(default_factory=list)
    objects: list[ObjectTrack] = field(default_factory=list)
    new_objects: list[ObjectTrack] = field(default_factory=list)


@dataclass(frozen=True)
class Person:
    """A face seen: whose it is (None: unknown), how sure, where (its first box), and its track."""

    track: str
    name: str | None
    confidence: float
    distance: float
    box: Box
    first_frame: int
    last_frame: int


@dataclass(frozen=True)
class Thing:
    """An object seen: her label for it, its brain class and ancestors, the classifier's name."""

    object_id: str
    label: str
    cls: str
    ancestors: tuple[str, ...]
    guess: str
    confidence: float
    box: Box
    first_frame: int
    last_frame: int


@dataclass(frozen=True)
class Scene:
    """Everything perceived in one picture or video."""

    source: str
    frames: int
    people: tuple[Person, ...]
    objects: tuple[Thing, ...]


class Perceiver:
    """Faces and objects followed across the frames of one view.

    Args:
        faces: the face store that recognises faces (and enrols them).
        detector: a `FaceDetector` (``hog`` by default).
        encoder: the `FaceEncoder`.
        classifier: an `ObjectClassifier`; None with ``objects=False``.
        kinds: the brain classes of the classifier's labels (`objects.Kinds`).
        objects: whether to classify objects at all.
        recognise: whether to embed and recognise faces (off: detection only, for the benchmark).
        recognise_every: a followed face is embedded again every this many frames.
        classify_every: the picture is classified every this many frames (1 for a still).
        min_confidence: the least probability of a label to count as seen.
        max_missing: frames a face may be gone before it left the view.
        ids: names the tracks: ``ids("face")`` gives ``face-1``, ``face-2`` ...
    """

    def __init__(self, faces: FaceStore, detector=None, encoder=None, classifier=None, kinds=None, *,
                 objects: bool = True, recognise: bool = True, recognise_every: int = 5, classify_every: int = 1,
                 min_confidence: float = MIN_OBJECT_CONFIDENCE, max_missing: int = 10,
                 ids: Callable[[str], str] | None = None) -> None:
        from leolani_cli.senses.vision.faces import face_detector, shared_encoder

        self.store = faces
        self.detector = detector or face_detector("hog")
        self.encoder = encoder or (shared_encoder() if recognise else None)
        self.objects = objects
        if objects and (classifier is None or kinds is None):
            raise ValueError("objects need a classifier and the brain's kinds")
        self.classifier, self.kinds = classifier, kinds
        self.recognise = recognise
        self.recognise_every = max(1, recognise_every)
        self.classify_every = max(1, classify_every)
        self.min_confidence = min_confidence
        self._ids = ids or _counter_ids()
        self.face_tracker = FaceTracker(lambda: self._ids("face"), max_missing)
        self.object_tracker = ObjectTracker(lambda: self._ids("object"), max(1, max_missing // self.classify_every))
        self._index = -1
        self._classifications = 0
        self.size: tuple[int, int] = (0, 0)

    # --- faces --------------------------------------------------------------------------------

    def _encode(self, image, box: Box):
        return self.encoder.encode(image, box) if self.recognise else None

    def _identify(self, track: FaceTrack) -> None:
        mean = track.mean_embedding()
        if mean is None:
            return
        found = self.store.recognise(mean)
        track.identity, track.confidence, track.distance = found.name, found.confidence, found.distance

    def name_track(self, track: str, name: str) -> FaceTrack | None:
        """The dialogue learned whose face a track is; returns the track (None if never seen)."""
        for t in self.face_tracker.tracks():
            if t.track == track:
                t.identity, t.confidence, t.distance = name, 1.0, 0.0
                return t
        return None

    def frame(self, image) -> FrameChanges:
        """Takes in the next frame (RGB) and returns what changed."""
        self._index += 1
        i = self._index
        self.size = (image.shape[1], image.shape[0])
        changes = FrameChanges(i)
        detected = self.detector.detect(image)
        tracks = self.face_tracker.match(i, [d.box for d in detected])
        for d, track in zip(detected, tracks):
            if track is None:
                embedding = self._encode(image, d.box)
                track = self.face_tracker.start(i, d.box, d.confidence, embedding)
                if embedding is not None:
                    track.embeddings.append(embedding)
                self._identify(track)
                changes.appeared.append(track)
            else:
                track.box, track.last_frame = d.box, i
                track.detection_confidence = max(track.detection_confidence, d.confidence)
                if self.recognise and (i - track.first_frame) % self.recognise_every == 0:
                    track.embeddings = (track.embeddings + [self._encode(image, d.box)])[-MAX_EMBEDDINGS:]
                    if track.identity is None or track.distance > 0.0:  # a name the dialogue gave is kept
                        self._identify(track)
            changes.faces.append((track, d.box))
        changes.left = self.face_tracker.end_missing(i)
        if self.objects and i % self.classify_every == 0:
            self._classify(image, changes)
        return changes

    # --- objects ------------------------------------------------------------------------------

    def _classify(self, image, changes: FrameChanges) -> None:
        k = self._classifications
        self._classifications += 1
        totals: dict[str, list] = {}
        for guess in self.classifier.classify(image, top=5):
            kind = self.kinds.of(guess)
            entry = totals.setdefault(kind.label, [0.0, kind, guess.name, 0.0])
            entry[0] += guess.confidence  # the label's probability: the sum of its classes'
            if guess.confidence > entry[3]:
                entry[2], entry[3] = guess.name, guess.confidence
        look = appearance(image)
        for label, (p, kind, guess, _) in totals.items():
            if p < self.min_confidence:
                continue
            track, new = self.object_tracker.see(k, label, kind.cls, kind.ancestors, guess, round(min(p, 1.0), 4), look)
            changes.objects.append(track)
            if new:
                changes.new_objects.append(track)
        self.object_tracker.end_missing(k)

    # --- the whole view -----------------------------------------------------------------------

    def scene(self, source: str) -> Scene:
        """Everything perceived so far, one entry per track."""
        width, height = self.size
        people = tuple(
            Person(t.track, t.identity, t.confidence if t.embeddings or t.distance == 0.0 else t.detection_confidence,
                   t.distance, t.box, t.first_frame, t.last_frame)
            for t in self.face_tracker.tracks())
        objects = tuple(
            Thing(t.object_id, t.label, t.cls, t.ancestors, t.guess, t.confidence, Box(0, 0, width, height),
                  t.first_frame * self.classify_every, t.last_frame * self.classify_every)
            for t in self.object_tracker.tracks())
        return Scene(source, self._index + 1, people, objects)

    def watch(self, frames: Iterable, source: str, on_frame: Callable[[FrameChanges], None] | None = None) -> Scene:
        """Every frame in turn; returns the scene."""
        for image in frames:
            changes = self.frame(image)
            if on_frame is not None:
                on_frame(changes)
        return self.scene(source)


def _counter_ids() -> Callable[[str], str]:
    counters: dict[str, itertools.count] = {}

    def next_id(kind: str) -> str:
        return f"{kind}-{next(counters.setdefault(kind, itertools.count(1)))}"

    return next_id
