"""Which label wins for a perceived object (brain_store/perception.py), over rows built by hand."""

from __future__ import annotations

from pyoxigraph import Literal, NamedNode

from brain_store import grasp
from brain_store.labels import shown_labels
from brain_store.model import Perspective, Polarity
from brain_store.perception import resolve_object
from tests.brain.helpers import at

OBJECT = grasp.object_iri("1")


def sighting(name: str, label: str, source: tuple[NamedNode, str], second: int, confidence: float | None = None,
             polarity: Polarity = Polarity.POSITIVE) -> list[dict]:
    """OBSERVED_OBJECTS rows of one mention of ``object-1 be LABEL``: one per attribution value."""
    row = {"x": OBJECT, "l": grasp.entity_iri(label), "ll": Literal(label), "m": NamedNode(f"{OBJECT.value}_{name}"),
           "src": source[0], "srcl": Literal(source[1]), "time": grasp.time_literal(at(second))}
    if confidence is not None:
        row["conf"] = grasp.decimal_literal(confidence)
    return [{**row, "val": v} for v in grasp.perspective_values(Perspective(polarity=polarity))]


CAMERA = (grasp.sensor_iri("front-camera"), "front-camera")
LENKA = (grasp.friend_iri("Lenka"), "Lenka")


def test_the_best_scored_sensor_label_wins_when_no_person_spoke():
    seen = resolve_object(OBJECT.value, sighting("a", "cat", CAMERA, 1, 0.7) + sighting("b", "dog", CAMERA, 2, 0.8))
    assert (seen.object_id, seen.label, seen.label_source, seen.confidence) == ("1", "dog", "front-camera", 0.8)
    assert (seen.first_seen, seen.last_seen) == (at(1), at(2))


def test_a_label_given_by_a_person_is_not_overwritten_by_a_later_better_sensor_label():
    rows = sighting("a", "cat", CAMERA, 1, 0.7) + sighting("b", "rabbit", LENKA, 2)
    rows += sighting("c", "cat", CAMERA, 3, 0.99)
    seen = resolve_object(OBJECT.value, rows)
    assert (seen.label, seen.label_source, seen.confidence) == ("rabbit", "Lenka", None)


def test_a_label_a_person_denied_loses_to_the_next_sensor_label():
    rows = sighting("a", "cat", CAMERA, 1, 0.9) + sighting("b", "dog", CAMERA, 2, 0.4)
    rows += sighting("c", "cat", LENKA, 3, polarity=Polarity.NEGATIVE)
    assert resolve_object(OBJECT.value, rows).label == "dog"


def test_the_least_label_in_code_point_order_is_shown_whatever_the_order_found():
    pairs = [("e", Literal("bram")), ("f", Literal("Lenka")), ("e", Literal("Bram")), ("e", Literal("BRAM"))]
    for order in (pairs, pairs[::-1]):
        assert {k: v.value for k, v in shown_labels(order).items()} == {"e": "BRAM", "f": "Lenka"}
