"""What was perceived, stored in the brain: one observation per person or thing, with its sensor.

A recognised friend is an observation of the face recogniser (``leolani see NAME``); an unknown
face is a ``person`` the camera saw; a thing is an object the camera saw under her label for it,
and a label that is not itself a class ("espresso") is recorded as a kind of its class (food).
"""

from __future__ import annotations

from datetime import datetime

from brain_store.model import Observation

from leolani_cli.dialogue.port import CAMERA_DEVICE, FACE_DEVICE
from leolani_cli.senses.vision.perception import Scene


def record_scene(brain, scene: Scene, time: datetime, run: str) -> int:
    """Stores the scene's people and objects; returns how many observations were stored.

    Args:
        brain: the brain.
        scene: what was perceived.
        time: when.
        run: a prefix that makes this run's object ids unique in the brain.

    Raises:
        BrainError: the brain could not be written.
    """
    from brain_store.kinds import record_kind

    stored = 0
    for person in scene.people:
        if person.name is not None and brain.is_friend(person.name):
            brain.capture_observation(Observation(FACE_DEVICE, person.name, person.confidence, time, face=True))
        else:
            brain.capture_observation(Observation(CAMERA_DEVICE, "person", min(person.confidence, 1.0), time,
                                                  f"{run}-{person.track}"))
        stored += 1
    for thing in scene.objects:
        if not brain.ontology.is_class(thing.label):
            record_kind(brain, thing.label, thing.cls)
        brain.capture_observation(Observation(CAMERA_DEVICE, thing.label, thing.confidence, time,
                                              f"{run}-{thing.object_id}"))
        stored += 1
    return stored
