"""Perception as the port's events, and the face store as a sink of the dialogue's `LearnName`.

`Eyes` is what the chat's ``/look IMAGE`` and a robot's camera loop use::

    eyes = Eyes.open(brain)                       # the face store of the brain's friends
    loop = Loop(controller, [terminal, eyes])      # eyes enrols a face on LearnName
    for event in eyes.look(image):                # an RGB array or a path
        loop.step(event)

Each look is one view: faces not in it leave (`FaceLeaves`), faces in it appear with their track,
identity, box and confidence (`FaceAppears`), and each thing seen is an `ObjectSeen` whose
``object_id`` is its track. A video is many frames of one view (`watch`).
"""

from __future__ import annotations

import uuid
from collections.abc import Callable, Iterable, Iterator
from datetime import datetime
from pathlib import Path

from leolani_cli.dialogue.port import (
    CAMERA_DEVICE, FACE_DEVICE, Action, Event, FaceAppears, FaceLeaves, LearnName, ObjectSeen,
)
from leolani_cli.senses.vision.face_store import FaceStore
from leolani_cli.senses.vision.perception import FrameChanges, Perceiver


class Eyes:
    """A camera's perception as events, and the enrolment of faces the dialogue names.

    Args:
        perceiver: what follows faces and objects (its face store enrols on `LearnName`).
        clock: the time of each event (``datetime.now`` by default).
        camera: the device the events name for objects; faces name the face recogniser.
        brain: where to record what kind of thing a label is ("espresso" is food), so that
            ``brain.seen("food")`` finds what the dialogue stores; None records nothing.
    """

    def __init__(self, perceiver: Perceiver, clock: Callable[[], datetime] | None = None,
                 camera: str = CAMERA_DEVICE, brain=None) -> None:
        self.perceiver = perceiver
        self.brain = brain
        self._now = clock or datetime.now
        self.camera = camera
        self._in_view: set[str] = set()

    @classmethod
    def open(cls, brain, clock: Callable[[], datetime] | None = None, **options) -> "Eyes":
        """Eyes with the brain's face store, the default detector and classifier, and ids unique to
        this session (so the objects of two sessions never share an id in the brain).

        ``options`` go to the `Perceiver`. By default a face not in a frame has left
        (``max_missing=0``: each still is its own view); for a camera's video, pass e.g.
        ``max_missing=10`` so a face missed in a frame or two does not leave and come back.

        Raises:
            VisionUnavailable: the ``vision`` extra is not installed.
        """
        from leolani_cli.senses.vision.objects import Kinds, object_classifier

        session = uuid.uuid4().hex[:8]
        counters: dict[str, int] = {}

        def ids(kind: str) -> str:
            counters[kind] = counters.get(kind, 0) + 1
            return f"{kind}-{session}-{counters[kind]}"

        store = FaceStore(brain=brain, clock=clock)
        options.setdefault("max_missing", 0)
        perceiver = Perceiver(store, classifier=object_classifier(), kinds=Kinds(brain.ontology), ids=ids, **options)
        return cls(perceiver, clock, brain=brain)

    # --- an event source ----------------------------------------------------------------------

    def _events(self, changes: FrameChanges, leave_unseen: bool) -> list[Event]:
        now = self._now()
        events: list[Event] = []
        seen = {track.track for track, _ in changes.faces}
        gone = set(self._in_view) - seen if leave_unseen else {t.track for t in changes.left}
        for track in sorted(gone):
            self._in_view.discard(track)
            events.append(FaceLeaves(track, time=now))
        for track, box in changes.faces:
            if track.track not in self._in_view:
                self._in_view.add(track.track)
                events.append(FaceAppears(track.track, track.identity, device=FACE_DEVICE, time=now,
                                          confidence=track.confidence if track.identity else track.detection_confidence,
                                          box=box))
        for thing in changes.new_objects:
            if self.brain is not None and not self.brain.ontology.is_class(thing.label):
                from brain_store.kinds import record_kind

                record_kind(self.brain, thing.label, thing.cls)
            events.append(ObjectSeen(thing.label, thing.object_id, device=self.camera, time=now,
                                     confidence=thing.confidence, box=None))
        return events

    def look(self, picture) -> list[Event]:
        """One picture (an RGB array, or the path of an image file) as one view's events.

        Raises:
            MediaError: the path is not a readable image.
        """
        if isinstance(picture, (str, Path)):
            from leolani_cli.senses.vision.media import read_image

            picture = read_image(Path(picture))
        return self._events(self.perceiver.frame(picture), leave_unseen=True)

    def frame(self, image) -> list[Event]:
        """One frame of a camera's video (an RGB array) as events: a face leaves only once the
        perceiver has missed it for ``max_missing`` frames (a robot's camera, frame by frame)."""
        return self._events(self.perceiver.frame(image), leave_unseen=False)

    def watch(self, frames: Iterable) -> Iterator[Event]:
        """The frames of a video as events, as they happen; every face leaves at the end."""
        for image in frames:
            yield from self.frame(image)
        for track in sorted(self._in_view):
            yield FaceLeaves(track, time=self._now())
        self._in_view.clear()

    # --- an action sink -----------------------------------------------------------------------

    def act(self, action: Action) -> None:
        """On `LearnName`, enrols the track's embeddings under the name (in the brain, too)."""
        if not isinstance(action, LearnName):
            return
        track = self.perceiver.name_track(action.track, action.name)
        if track is not None and track.embeddings:
            self.perceiver.store.enrol(action.name, [list(map(float, e)) for e in track.embeddings])
