"""The stored layout (brain_store/grasp.py): GRaSP without what it implies, written out in full by
exports and left out again by imports, with the same answers either way."""

from __future__ import annotations

from pyoxigraph import RdfFormat, parse

from brain_store import Entity, Statement, Triple, open_brain
from brain_store.digests import DIGESTS_GRAPH
from brain_store.kind_index import KINDS_GRAPH
from brain_store.namespaces import GAF, GRASP
from tests.brain.helpers import at, say
from tests.brain.test_digests import _varied

_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"


def _part_of_an_utterance() -> Statement:
    return Statement(Triple(Entity("Bram", ("person",)), "like", Entity("cats")), "Lenka", "5", 1, at(70),
                     "I think that Bram likes cats and dogs", span=(13, 27))


def _grasp(brain) -> set:
    return {q for q in _held(brain) if q.graph_name != DIGESTS_GRAPH}


def _held(brain) -> set:
    return set(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))


def test_an_export_imported_into_an_empty_brain_is_the_same_store_quad_for_quad():
    """(Digests aside: exports hold none, and the import writes them from the graphs.)"""
    source = open_brain("memory:")
    _varied(source)
    source.capture_statement(_part_of_an_utterance())
    target = open_brain("memory:")
    target.import_data(source.export("trig"), "trig")
    assert _grasp(target) == _grasp(source)
    assert target.answer(None, None, None) == source.answer(None, None, None)


def test_the_store_leaves_out_what_the_export_writes_out():
    brain = open_brain("memory:")
    say(brain, "Lenka", "Bram", "like", "cats", second=1)
    stored = _held(brain)
    exported = set(parse(brain.export("nquads"), format=RdfFormat.N_QUADS))
    types = {q.object.value for q in exported if q.predicate.value == _TYPE}
    assert {GAF + "Mention", GRASP + "Utterance", GRASP + "Attribution"} <= types
    only_exported = {q.predicate.value.rsplit("#", 1)[-1] for q in exported - stored}
    assert {"denotedBy", "containsDenotation", "isAttributionFor", "beginIndex", "endIndex", "label", "type"} <= only_exported
    assert not {q for q in exported if q.graph_name == DIGESTS_GRAPH}
    assert {q for q in stored - exported if q.graph_name not in (DIGESTS_GRAPH, KINDS_GRAPH)} == {
        q for q in stored if "perspective-" in q.subject.value or "perspective-" in q.object.value}


def test_a_span_that_is_not_the_whole_utterance_is_stored():
    brain = open_brain("memory:")
    brain.capture_statement(_part_of_an_utterance())
    spans = {q.predicate.value.rsplit("#", 1)[-1]: q.object.value for q in _held(brain) if "Index" in q.predicate.value}
    assert spans == {"beginIndex": "13", "endIndex": "27"}
