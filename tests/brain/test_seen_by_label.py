"""What she saw, by the label that wins (issue 16 point 3): how many objects each label names and
when she saw the last of them, kept as she sees (`brain_store.seen_labels`), stay what resolving
every object gives after corrections, a sensor's other label and a person's denial, on every
backend; kept counts equal a recount, across a reopen, and `brain check` repairs one that drifted."""

from __future__ import annotations

import json
import subprocess
from datetime import datetime, timedelta

from brain_store import grasp, open_brain, seen_labels
from brain_store.model import Entity, Observation, Perspective, Polarity, Relabelling, Statement, Triple
from tests.reliability import load

T0 = datetime(2018, 6, 16, 9)
LABELS = ["cat", "dog", "horse", "cup"]


def _at(minutes: int) -> datetime:
    return T0 + timedelta(minutes=minutes)


def _see(brain, label: str, object_id: str, confidence: float, minute: int) -> None:
    brain.capture_observation(Observation("front-camera", label, confidence, _at(minute), object_id=object_id))


def _deny(brain, object_id: str, label: str, minute: int) -> None:
    """Bram says the object is not a ``label`` (and says nothing of what it is)."""
    brain.capture_statement(Statement(
        Triple(Entity(grasp.object_label(object_id)), "be", Entity(label)), "Bram", "c1", minute, _at(minute),
        f"That is not a {label}", perspective=Perspective(polarity=Polarity.NEGATIVE)))


def _iris(labels=LABELS) -> list[str]:
    return [grasp.entity_iri(label).value for label in labels]


def _summary(brain) -> list[tuple[str, int, datetime | None]]:
    return [(s.label, s.count, s.last_seen) for s in brain.seen_by_label(_iris())]


def _resolved(brain) -> list[tuple[str, int, datetime | None]]:
    """The same, from every object of these labels read and resolved (`seen_as`)."""
    objects = sorted(brain.seen_as(_iris()), key=lambda o: o.last_seen or datetime.min, reverse=True)
    return [(s.label, s.count, s.last_seen) for s in seen_labels.by_label(objects, lambda o: o.label)]


def _corrected(brain) -> None:
    for i in range(3):
        _see(brain, "cat", f"c{i}", 0.7, i)
    _see(brain, "dog", "d0", 0.6, 3)
    _see(brain, "dog", "d1", 0.6, 4)
    _see(brain, "horse", "h0", 0.8, 5)
    assert _summary(brain) == [("horse", 1, _at(5)), ("dog", 2, _at(4)), ("cat", 3, _at(2))]
    # "That is not a cat, it is a dog": the person's word wins over the camera's.
    brain.relabel(Relabelling("c0", "dog", "Bram", "c1", 1, _at(6), "That is not a cat, it is a dog", old_label="cat"))
    # The camera takes c1 for a dog, surer than it was of a cat; and d0 for a cat, less sure.
    _see(brain, "dog", "c1", 0.9, 7)
    _see(brain, "cat", "d0", 0.5, 8)
    # A person's denial alone: no label stands for c2 (the camera only said cat).
    _deny(brain, "c2", "cat", 9)


def test_every_backend_counts_each_object_under_the_label_that_wins_after_corrections(brain):
    _corrected(brain)
    # dogs: c0 (corrected at 6), c1 (seen at 7), d0 (seen at 8, still a dog), d1; cats: none stands.
    assert _summary(brain) == [("dog", 4, _at(8)), ("horse", 1, _at(5))]
    assert _summary(brain) == _resolved(brain)
    # The lead leaves its label: the horse is a cup, says Bram; the dog seen last is now a cat.
    brain.relabel(Relabelling("h0", "cup", "Bram", "c1", 2, _at(10), "That is a cup", old_label="horse"))
    brain.relabel(Relabelling("d0", "cat", "Bram", "c1", 3, _at(11), "That is a cat", old_label="dog"))
    assert _summary(brain) == [("cat", 1, _at(11)), ("cup", 1, _at(10)), ("dog", 3, _at(7))]
    assert _summary(brain) == _resolved(brain)


def test_kept_winning_labels_equal_a_recount_across_a_reopen_and_a_drifted_one_is_repaired(tmp_path):
    location = str(tmp_path / "brain")
    with open_brain(location) as brain:
        brain.reset()  # a fresh brain: every tally kept from the start
        _corrected(brain)
        kept = brain.tallies.won_labels()
        assert seen_labels.differences(kept, seen_labels.recount(brain.backend)) == []
        assert {iri: s.count for iri, s in kept.items()} == {_iris(["dog"])[0]: 4, _iris(["horse"])[0]: 1}
        brain.relabel(Relabelling("d0", "cat", "Bram", "c1", 3, _at(11), "That is a cat", old_label="dog"))
        assert brain.tallies.won_labels()[_iris(["dog"])[0]].lead is None  # its lead left: read when asked
        assert _summary(brain) == _resolved(brain) == [("cat", 1, _at(11)), ("dog", 3, _at(7)), ("horse", 1, _at(5))]
        assert brain.tallies.won_labels()[_iris(["dog"])[0]].lead.object_id == "c1"
    path = tmp_path / "brain" / "tallies.json"
    with open_brain(location, create=False) as brain:  # as kept across processes
        assert seen_labels.differences(brain.tallies.won_labels(), seen_labels.recount(brain.backend)) == []
        assert brain.repair_tallies(fix=False) == []
    data = json.loads(path.read_text())
    data[seen_labels.WON][_iris(["dog"])[0]][0] += 2
    path.write_text(json.dumps(data))
    done = subprocess.run([load.LEOLANI, "brain", "check", "--brain", location], capture_output=True, text=True)
    assert done.returncode == 1 and "drifted tally of objects seen as " in done.stdout, done.stdout + done.stderr
    done = subprocess.run([load.LEOLANI, "brain", "check", "--repair", "--brain", location], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    with open_brain(location, create=False) as brain:
        assert brain.repair_tallies(fix=False) == []
        assert _summary(brain) == _resolved(brain)


def test_a_brain_without_kept_labels_counts_them_once_from_its_objects(tmp_path):
    location = str(tmp_path / "brain")
    with open_brain(location) as brain:
        _corrected(brain)
    path = tmp_path / "brain" / "tallies.json"
    data = json.loads(path.read_text())
    del data[seen_labels.WON]  # a brain from before these counts
    path.write_text(json.dumps(data))
    with open_brain(location, create=False) as brain:
        assert _summary(brain) == _resolved(brain) == [("dog", 4, _at(8)), ("horse", 1, _at(5))]
        _see(brain, "horse", "h1", 0.8, 12)
        assert _summary(brain) == [("horse", 2, _at(12)), ("dog", 4, _at(8))]
