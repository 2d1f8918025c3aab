"""One track per physical thing across the frames of a video.

A face keeps its track while its box overlaps the last one (IoU), and gets it back after it was
hidden when its embedding is near the track's; so a video gives one person per face, not one per
frame. An ImageNet classifier names the whole picture, not regions, so an object's track is its
label while that label stays in view; a label seen again after it was gone is the same thing when
the picture's colours match (an HSV histogram), and another thing (a second cat) when they do not.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from leolani_cli.dialogue.port import Box

IOU_SAME = 0.3  # boxes overlapping this much in consecutive frames are the same face
APPEARANCE_SAME = 0.7  # histogram correlation above which a returning label is the same thing


def iou(a: Box, b: Box) -> float:
    """Intersection over union of two boxes."""
    left, top = max(a.left, b.left), max(a.top, b.top)
    right = min(a.left + a.width, b.left + b.width)
    bottom = min(a.top + a.height, b.top + b.height)
    inter = max(0, right - left) * max(0, bottom - top)
    union = a.width * a.height + b.width * b.height - inter
    return inter / union if union else 0.0


@dataclass
class FaceTrack:
    """A face followed across frames: its boxes, its embeddings, whom it was taken for."""

    track: str
    box: Box
    first_frame: int
    last_frame: int
    detection_confidence: float
    embeddings: list = field(default_factory=list)
    identity: str | None = None
    confidence: float = 0.0
    distance: float = float("inf")

    def mean_embedding(self):
        import numpy as np

        return np.mean(self.embeddings, axis=0) if self.embeddings else None


class FaceTracker:
    """Assigns each detected face of a frame to a track.

    Args:
        new_track: gives the name of the next track (``face-1``, ...).
        max_missing: frames a face may be missing before its track ends.
        same_distance: embedding distance within which a returning face gets its old track.
    """

    def __init__(self, new_track, max_missing: int = 10, same_distance: float = 0.5) -> None:
        self._new_track = new_track
        self.max_missing = max_missing
        self.same_distance = same_distance
        self.active: list[FaceTrack] = []
        self.ended: list[FaceTrack] = []

    def match(self, frame: int, boxes: list[Box]) -> list[FaceTrack | None]:
        """For each box, the active track it continues (by overlap), or None for a face not followed."""
        pairs = sorted(((iou(t.box, b), ti, bi) for ti, t in enumerate(self.active) for bi, b in enumerate(boxes)),
                       reverse=True)
        taken_tracks, found = set(), [None] * len(boxes)
        for overlap, ti, bi in pairs:
            if overlap < IOU_SAME or ti in taken_tracks or found[bi] is not None:
                continue
            taken_tracks.add(ti)
            found[bi] = self.active[ti]
        return found

    def start(self, frame: int, box: Box, confidence: float, embedding) -> FaceTrack:
        """A face not followed: an ended track whose face is near, back in view, or a new track."""
        import numpy as np

        best, best_distance = None, self.same_distance
        for track in self.ended:
            mean = track.mean_embedding()
            if mean is not None and embedding is not None:
                distance = float(np.linalg.norm(mean - embedding))
                if distance < best_distance:
                    best, best_distance = track, distance
        if best is not None:
            self.ended.remove(best)
            best.box, best.last_frame = box, frame
            track = best
        else:
            track = FaceTrack(self._new_track(), box, frame, frame, confidence)
        self.active.append(track)
        return track

    def end_missing(self, frame: int) -> list[FaceTrack]:
        """Ends the tracks not seen for ``max_missing`` frames; returns them."""
        gone = [t for t in self.active if frame - t.last_frame > self.max_missing]
        for t in gone:
            self.active.remove(t)
            self.ended.append(t)
        return gone

    def tracks(self) -> list[FaceTrack]:
        """Every track so far, in the order they started."""
        return sorted(self.active + self.ended, key=lambda t: (t.first_frame, t.track))


@dataclass
class ObjectTrack:
    """A thing followed across frames by its label (and the look of the picture it was in)."""

    object_id: str
    label: str
    cls: str
    ancestors: tuple[str, ...]
    guess: str  # the classifier's own best name for it ("Egyptian cat")
    confidence: float
    first_frame: int
    last_frame: int
    appearance: object = None


def appearance(frame):
    """A colour signature of a picture: a normalised 2-D hue-saturation histogram."""
    import cv2

    small = cv2.resize(frame, (64, 64), interpolation=cv2.INTER_AREA)
    hsv = cv2.cvtColor(small, cv2.COLOR_RGB2HSV)
    hist = cv2.calcHist([hsv], [0, 1], None, [16, 8], [0, 180, 0, 256])
    return cv2.normalize(hist, hist).flatten()


def same_look(a, b) -> bool:
    import cv2

    return a is not None and b is not None and cv2.compareHist(a, b, cv2.HISTCMP_CORREL) >= APPEARANCE_SAME


class ObjectTracker:
    """Assigns each label a frame's classifier gives to a track.

    Args:
        new_id: gives the id of the next object.
        max_missing: frames a label may be missing before its track ends.
    """

    def __init__(self, new_id, max_missing: int = 10) -> None:
        self._new_id = new_id
        self.max_missing = max_missing
        self.active: dict[str, ObjectTrack] = {}
        self.ended: list[ObjectTrack] = []

    def see(self, frame: int, label: str, cls: str, ancestors: tuple[str, ...], guess: str, confidence: float,
            look) -> tuple[ObjectTrack, bool]:
        """The track of a label seen in this frame, and whether it is a new thing."""
        track = self.active.get(label)
        new = False
        if track is None:
            returning = [t for t in self.ended if t.label == label and same_look(t.appearance, look)]
            if returning:
                track = returning[-1]
                self.ended.remove(track)
            else:
                track = ObjectTrack(self._new_id(), label, cls, ancestors, guess, confidence, frame, frame, look)
                new = True
            self.active[label] = track
        track.last_frame = frame
        if confidence > track.confidence:
            track.confidence, track.guess = confidence, guess
        return track, new

    def end_missing(self, frame: int) -> list[ObjectTrack]:
        gone = [t for t in self.active.values() if frame - t.last_frame > self.max_missing]
        for t in gone:
            del self.active[t.label]
            self.ended.append(t)
        return gone

    def tracks(self) -> list[ObjectTrack]:
        return sorted([*self.active.values(), *self.ended], key=lambda t: (t.first_frame, t.object_id))
