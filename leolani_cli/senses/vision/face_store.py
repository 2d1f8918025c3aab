"""Whose face it is: nearest neighbour among the friends' embeddings, "unknown" past a threshold.

The store keeps every enrolled embedding of every friend in memory; the brain keeps them for
good (`brain_store.faces`), so a store opened on a brain knows that brain's friends' faces.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime

from leolani_cli.dialogue.port import FACE_DEVICE
from leolani_cli.senses.vision.faces import ENCODER_MODEL

# dlib's own figure for its ResNet: two faces within 0.6 are the same person (99.38% on LFW).
UNKNOWN_DISTANCE = 0.6


@dataclass(frozen=True)
class Recognition:
    """Whom a face was taken for (None: nobody known), how far its nearest friend was, how sure.

    ``confidence`` is 1 for an identical face and falls to 0.5 at the threshold; for an unknown
    face it says how sure the store is that it knows nobody with that face.
    """

    name: str | None
    distance: float
    confidence: float


class FaceStore:
    """Friends' face embeddings, and recognition of a new one.

    Args:
        threshold: the largest distance at which a face is still taken for its nearest friend.
        brain: where enrolled faces are kept (None: in memory only).
        clock: what gives the time of an enrolment (``datetime.now`` by default).
        write: whether enrolments go into the brain (False: its faces are read, nothing written).
    """

    def __init__(self, threshold: float = UNKNOWN_DISTANCE, brain=None, clock=None, write: bool = True) -> None:
        import numpy as np

        self.threshold = threshold
        self.brain = brain
        self._write = write
        self._now = clock or datetime.now
        self._names: list[str] = []
        self._vectors = np.zeros((0, 128))
        if brain is not None:
            from brain_store.faces import known_faces

            for name, vectors in known_faces(brain, ENCODER_MODEL).items():
                self._add(name, vectors)

    def _add(self, name: str, vectors: Sequence[Sequence[float]]) -> None:
        import numpy as np

        if not len(vectors):
            return
        self._names.extend([name] * len(vectors))
        self._vectors = np.vstack([self._vectors, np.asarray(vectors, dtype=np.float64).reshape(len(vectors), 128)])

    @property
    def friends(self) -> list[str]:
        """The names with at least one enrolled face, in order of enrolment."""
        return list(dict.fromkeys(self._names))

    def enrol(self, name: str, vectors: Sequence[Sequence[float]], sensor: str = FACE_DEVICE) -> None:
        """Adds embeddings of ``name``'s face (and, with a brain, stores them there as a friend's).

        Raises:
            ValueError: no embedding given, or one that is not 128 numbers.
            BrainError: the brain could not be written.
        """
        if not len(vectors) or any(len(v) != 128 for v in vectors):
            raise ValueError("a face is enrolled from 128-number embeddings, at least one")
        if self.brain is not None and self._write:
            from brain_store.faces import enrol_face

            enrol_face(self.brain, name, [tuple(float(x) for x in v) for v in vectors], ENCODER_MODEL,
                       sensor, self._now())
        self._add(name, vectors)

    def recognise(self, vector) -> Recognition:
        """The nearest friend of an embedding, or an unknown face past the threshold."""
        import numpy as np

        if not self._names:
            return Recognition(None, float("inf"), 1.0)
        distances = np.linalg.norm(self._vectors - np.asarray(vector), axis=1)
        best = int(np.argmin(distances))
        distance = float(distances[best])
        # Linear in the distance: 1 at 0, 0.5 at the threshold, 0 at twice the threshold.
        sameness = max(0.0, 1.0 - distance / (2 * self.threshold))
        if distance <= self.threshold:
            return Recognition(self._names[best], distance, round(sameness, 3))
        return Recognition(None, distance, round(1.0 - sameness, 3))
