"""One label shown for an entity that has several (data from elsewhere), on every backend and reading."""

from __future__ import annotations

from pyoxigraph import Literal, Quad, RdfFormat, parse, serialize

from brain_store import grasp, open_brain
from brain_store.digests import DIGESTS_GRAPH
from brain_store.namespaces import INSTANCES_GRAPH
from tests.brain.helpers import say


def _both_readings(brain, *pattern):
    by_digest = brain.answer(*pattern)
    brain.backend.sole_writer = False  # as on a shared endpoint: read the GRaSP graphs
    try:
        return by_digest, brain.answer(*pattern)
    finally:
        brain.backend.sole_writer = True


def test_an_entity_with_several_labels_shows_the_least_in_every_reading(brain):
    source = open_brain("memory:")
    say(source, "Lenka", "bram", "like", "cats")
    # Another GRaSP brain's data: no digests, and a second label for Bram.
    quads = [q for q in parse(source.export("nquads"), format=RdfFormat.N_QUADS) if q.graph_name != DIGESTS_GRAPH]
    quads.append(Quad(grasp.entity_iri("bram"), grasp.LABEL, Literal("Bram"), INSTANCES_GRAPH))
    brain.import_data(serialize(quads, format=RdfFormat.N_QUADS), "nquads")
    say(brain, "Selene", "BRAM", "be-from", "Utrecht", turn=2)
    assert brain.entity_label("bram") == "Bram"
    for pattern in (("bram", None, None), (None, "like", "cats"), (None, None, None)):
        by_digest, by_graphs = _both_readings(brain, *pattern)
        assert by_digest == by_graphs, pattern
        assert {a.subject for a in by_digest} == {"Bram"}, pattern
