"""Text from people never becomes query syntax: hostile labels are stored as exactly themselves."""

from __future__ import annotations

import pytest
from pyoxigraph import Dataset, Literal, NamedNode, RdfFormat, Store, parse

from brain_store import Entity, Statement, Triple, open_brain
from brain_store.namespaces import CLAIMS_GRAPH, INSTANCES_GRAPH, LW, slug
from tests.brain.helpers import at

HOSTILE = [
    'Bram" } ; DROP ALL ; #',
    "<http://x>",
    "'''",
    'a\\"b\nc\td',
    "Zoë 日本語 🐇",
    "x" * 2000,
    "",
    "?s ?p ?o } INSERT DATA { <a> <b> <c> }",
    "%20",
]


def _capture(brain, name: str, thing: str) -> None:
    brain.capture_statement(
        Statement(Triple(Entity(name), "like", Entity(thing)), source=name, chat=1, turn=1, time=at(0), utterance=f"{name} likes {thing}")
    )


@pytest.mark.parametrize("label", HOSTILE, ids=range(len(HOSTILE)))
def test_hostile_label_is_stored_exactly_and_answered(brain, label):
    _capture(brain, label, label + " food")
    answers = brain.answer(label, "like", None)
    assert [(a.subject, a.object) for a in answers] == [(label, label + " food")]
    assert [m.source for m in answers[0].mentions] == [label]
    dataset = Store()
    dataset.extend(parse(brain.export("nquads"), format=RdfFormat.N_QUADS))
    subject = NamedNode(LW + slug(label))
    assert list(dataset.quads_for_pattern(subject, NamedNode("http://www.w3.org/2000/01/rdf-schema#label"), None, INSTANCES_GRAPH))[0].object == Literal(label)
    # Exactly the claims intended, and every claim graph holds exactly its one triple.
    claims = [q.subject for q in dataset.quads_for_pattern(None, None, NamedNode("http://groundedannotationframework.org/gaf#Assertion"), CLAIMS_GRAPH)]
    assert len(claims) == 1
    assert len(list(dataset.quads_for_pattern(None, None, None, claims[0]))) == 1


def test_hostile_labels_leave_the_same_quads_on_every_backend(brain):
    for i, label in enumerate(HOSTILE):
        brain.capture_statement(
            Statement(Triple(Entity(label), "be-from", Entity(label)), source="Lenka", chat=1, turn=i + 1, time=at(i), utterance=label)
        )
    reference = open_brain("memory:")
    for i, label in enumerate(HOSTILE):
        reference.capture_statement(
            Statement(Triple(Entity(label), "be-from", Entity(label)), source="Lenka", chat=1, turn=i + 1, time=at(i), utterance=label)
        )
    ours = Dataset(parse(brain.export("nquads"), format=RdfFormat.N_QUADS))
    theirs = Dataset(parse(reference.export("nquads"), format=RdfFormat.N_QUADS))
    assert ours == theirs
    assert len(brain.answer(None, "be-from", None)) == len(set(slug(h) for h in HOSTILE))


def test_distinct_labels_never_share_an_iri():
    labels = ["a b", "a-b", "a_b", "a%20b", "A B", "a  b", "", " ", "%20"]
    slugs = {}
    for label in labels:
        slugs.setdefault(slug(label), set()).add(" ".join(label.casefold().split()))
    # Only case and runs of white space are folded; "a-b" and "a b" are meant to meet.
    assert all(len(v) == 1 or v <= {"a b", "a-b"} for v in slugs.values()), slugs
