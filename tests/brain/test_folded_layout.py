"""The embedded store's folded layout (brain_store/backends/folding.py): the mentions' and the
utterances' graphs kept in Oxigraph's default graph, seen as their GRaSP graphs by everything
above the backend; brains made before it keep them named and read as before."""

from __future__ import annotations

import json

import pyoxigraph as ox
from pyoxigraph import DefaultGraph, RdfFormat, parse

from brain_store import open_brain
from brain_store.backends.folding import AWAY, fold_query
from brain_store.backends.oxigraph_store import MARKER, STORE_DIR
from brain_store.namespaces import INTERACTIONS_GRAPH, PERSPECTIVES_GRAPH
from tests.brain.test_digests import _varied

_TURTLE = b"""@prefix sem: <http://semanticweb.cs.vu.nl/2009/11/sem/> .
@prefix grasp: <http://groundedannotationframework.org/grasp#> .
<http://example.org/c1> a grasp:Chat ; sem:hasActor <http://example.org/somebody> .
"""


def _graphs(store: ox.Store) -> dict:
    counts: dict = {}
    for q in store:
        counts[q.graph_name] = counts.get(q.graph_name, 0) + 1
    return counts


def _record(brain) -> set:
    """What the brain holds as GRaSP, from outside: its export."""
    return set(parse(brain.export("nquads"), format=RdfFormat.N_QUADS))


def test_a_new_brain_keeps_mentions_and_utterances_in_the_default_graph(tmp_path):
    location = tmp_path / "b"
    brain = open_brain(str(location))
    _varied(brain)
    graphs = _graphs(brain.backend.store)
    exported = _record(brain)
    brain.close()
    assert json.loads((location / MARKER).read_text())["layout"] == "folded"
    # The same conversation in a brain of the named layout (a memory brain built unfolded).
    named = open_brain("memory:")
    named.backend.folded = False
    _varied(named)
    named_graphs = _graphs(named.backend.store)
    assert PERSPECTIVES_GRAPH not in graphs and INTERACTIONS_GRAPH not in graphs
    assert graphs[DefaultGraph()] == named_graphs[PERSPECTIVES_GRAPH] + named_graphs[INTERACTIONS_GRAPH] > 50
    # The export gives every triple its GRaSP graph back.
    assert {q.graph_name for q in exported} == {q.graph_name for q in _record(named)}
    assert {q for q in exported if q.graph_name == DefaultGraph()} == set()
    by_graph = {g: {(q.predicate.value) for q in exported if q.graph_name == g} for g in (PERSPECTIVES_GRAPH, INTERACTIONS_GRAPH)}
    assert by_graph == {g: {(q.predicate.value) for q in _record(named) if q.graph_name == g} for g in by_graph}


def _shown(brain) -> list:
    """Every claim and its mentions as an answer shows them, without the minted ids."""
    return sorted((c.subject, c.predicate, c.object,
                   sorted((m.source, m.time, m.perspective.certainty.value, m.perspective.polarity.value,
                           m.utterance or "", m.confidence or 0) for m in c.mentions))
                  for c in brain.answer(None, None, None))


def test_both_layouts_answer_alike():
    folded, named = open_brain("memory:"), open_brain("memory:")
    named.backend.folded = False
    for brain in (folded, named):
        _varied(brain)
    assert _shown(folded) == _shown(named)
    assert len(_shown(folded)) > 5
    assert folded.check() == named.check() == []


def test_a_brain_made_before_the_folded_layout_keeps_its_named_graphs(tmp_path):
    location = tmp_path / "old"
    (location / STORE_DIR).mkdir(parents=True)
    (location / MARKER).write_text(json.dumps({"format": 1, "backend": "oxigraph"}) + "\n")
    brain = open_brain(str(location), create=False)
    assert brain.backend.folded is False
    _varied(brain)
    graphs = _graphs(brain.backend.store)
    assert PERSPECTIVES_GRAPH in graphs and INTERACTIONS_GRAPH in graphs
    claims = brain.answer(None, None, None)
    brain.close()
    again = open_brain(str(location), create=False)
    assert again.answer(None, None, None) == claims
    again.close()


def test_a_layout_this_version_does_not_know_is_refused(tmp_path):
    from brain_store.errors import BrainCorrupt

    location = tmp_path / "future"
    (location / STORE_DIR).mkdir(parents=True)
    (location / MARKER).write_text(json.dumps({"format": 1, "backend": "oxigraph", "layout": "sideways"}) + "\n")
    try:
        open_brain(str(location), create=False)
    except BrainCorrupt as exc:
        assert "layout" in str(exc)
    else:
        raise AssertionError("a brain of an unknown layout was opened")


def test_triples_imported_into_the_default_graph_stay_out_of_the_brains_reads():
    from brain_store.queries import CHATS_WITH

    brain = open_brain("memory:")
    brain.import_data(_TURTLE, "turtle")
    # A chat of the default graph is no chat of hers: the brain reads chats from its Interactions.
    chats = brain.backend.select(CHATS_WITH, {"f": ox.NamedNode("http://example.org/somebody")})
    assert chats[0]["n"].value == "0"
    assert brain.backend.store.quads_for_pattern(None, None, None, AWAY)
    exported = _record(brain)
    assert {q.subject.value for q in exported if q.graph_name == DefaultGraph()} == {"http://example.org/c1"}


def test_only_the_fixed_text_is_rewritten():
    query = "SELECT ?m WHERE { GRAPH leolaniTalk:Perspectives { ?m ?p ?o } GRAPH <http://cltl.nl/leolani/talk/Interactions> { ?o ?q ?r } GRAPH ?claim { ?a ?b ?c } }"
    assert fold_query(query) == "SELECT ?m WHERE { { ?m ?p ?o } { ?o ?q ?r } GRAPH ?claim { ?a ?b ?c } }"
