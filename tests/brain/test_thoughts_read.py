"""A capture's thoughts read at once (one query, from the digests) on a brain that is its store's
sole writer: the same thoughts as the reads asked apart (the path of a shared store), also for a
claim whose digests are missing, and one query for all of them."""

from __future__ import annotations

import pytest
from pyoxigraph import NamedNode, Quad

from brain_store import Perspective, Polarity, grasp, open_brain, reading, thoughts
from brain_store.backends.rdflib_store import _to_rdflib
from brain_store.digests import DIGESTS_GRAPH
from brain_store.model import Entity, EntityNovelty, Triple
from brain_store.namespaces import local_name
from tests.brain.helpers import say

SOLE_WRITERS = ["memory", "embedded", "rdflib"]


@pytest.fixture(params=SOLE_WRITERS)
def brain(request, tmp_path):
    location = {"memory": "memory:", "rdflib": "rdflib:"}.get(request.param, str(tmp_path / "brain"))
    b = open_brain(location)
    yield b
    b.close()


def _reads(brain, claim: str, fresh) -> tuple:
    """Both readings of one claim's thoughts: (at once, apart)."""
    backend, ontology = brain.backend, brain.ontology
    rows = backend.select("SELECT ?s ?p ?o WHERE { GRAPH ?claim { ?s ?p ?o } }", {"claim": NamedNode(claim)})
    s, p, o = rows[0]["s"], rows[0]["p"], rows[0]["o"]
    functional = ontology.is_functional(local_name(p.value))
    sides = [(iri, thoughts.gap_candidates(ontology, reading.classes(ontology, reading.types_of(backend, iri))))
             for iri in (s, o)]
    args = (backend, NamedNode(claim), s, p, o, functional, sides, fresh)
    return thoughts._read_at_once(*args), thoughts._read_apart(*args)


def _conversation(brain) -> list[str]:
    """Captures with every kind of thought (conflicts of both kinds, overlaps beyond the few named,
    gaps, repeated claims); returns their claims."""
    said = [
        say(brain, "Lenka", "Bram", "be-from", "the Netherlands", turn=1, s_types=["person"]),
        say(brain, "Selene", "Bram", "be-from", "Belgium", turn=2),
        say(brain, "Piek", "Bram", "be-from", "Belgium", turn=3, perspective=Perspective(polarity=Polarity.NEGATIVE)),
        say(brain, "Lenka", "Bram", "like", "cats", turn=4),
        say(brain, "Selene", "Bram", "like", "cats", turn=5, perspective=Perspective(polarity=Polarity.NEGATIVE)),
    ]
    for turn, name in enumerate(["Ana", "Bo", "Cy", "Di", "Ed"], start=6):
        said.append(say(brain, name, name, "be-from", "Belgium", turn=turn, s_types=["person"]))
        said.append(say(brain, "Lenka", name, "like", "cats", turn=turn + 10))
    return [t.claim for t in said]


def test_reading_at_once_gives_the_thoughts_reading_apart_gives(brain):
    claims = _conversation(brain)
    fresh = brain.backend.watcher.fresh if getattr(brain.backend, "watcher", None) is not None else None
    for claim in dict.fromkeys(claims):
        at_once, apart = _reads(brain, claim, None)
        assert at_once == apart, claim
        assert _reads(brain, claim, fresh) == (apart, apart)
    # The thoughts have what they read: conflicts, overlaps (more than named) and gaps.
    at_once, _ = _reads(brain, claims[-2], None)
    assert at_once.overlap_count == 5 and len(at_once.overlaps) == 3
    assert {v.value for v in at_once.values} == {"Belgium"}
    assert at_once.known_predicates[0] == {"be-from", "like"}


def test_a_claim_without_digests_is_read_from_the_grasp_graphs(brain):
    claims = _conversation(brain)
    assert _remove_digests(brain, claims[1]) == 2  # Bram from Belgium: Selene's and Piek's mentions
    at_once, apart = _reads(brain, claims[0], None)
    assert at_once == apart
    assert [(v.value, v.sources) for v in at_once.values] == [("Belgium", ("Selene",)), ("the Netherlands", ("Lenka",))]
    at_once, apart = _reads(brain, claims[1], None)
    assert at_once == apart
    assert [m.source for m in at_once.claim_mentions] == ["Selene", "Piek"]
    # Others sharing Belgium, Bram among them: his mentions read without digests too.
    for claim in claims[5::2]:
        assert _reads(brain, claim, None)[0] == _reads(brain, claim, None)[1]


def _remove_digests(brain, claim: str) -> int:
    """Removes the digests of one claim's mentions, as data imported without them would lack."""
    backend = brain.backend
    rows = backend.select("SELECT ?s ?d WHERE { GRAPH ?g { ?s ?c ?d } }", {"c": NamedNode(claim), "g": DIGESTS_GRAPH})
    for row in rows:
        quad = Quad(row["s"], NamedNode(claim), row["d"], DIGESTS_GRAPH)
        if hasattr(backend, "store"):
            backend.store.remove(quad)
        else:  # rdflib's store
            backend._graph(DIGESTS_GRAPH).remove(tuple(_to_rdflib(t) for t in (quad.subject, quad.predicate, quad.object)))
    return len(rows)


def test_a_capture_thinks_in_one_query(brain):
    _conversation(brain)
    backend = brain.backend
    asked: list[str] = []
    select = backend.select

    def counted(query, bindings=None):
        asked.append(query)
        return select(query, bindings)

    backend.select = counted
    try:
        claim = say(brain, "Bo", "Bram", "be-from", "Belgium", turn=40).claim
        asked.clear()
        s, o = grasp.entity_iri("Bram"), grasp.entity_iri("Belgium")
        types = {iri: reading.types_of(backend, iri) for iri in (s, o)}
        asked.clear()
        again = thoughts.think(backend, brain.ontology, Triple(Entity("Bram"), "be-from", Entity("Belgium")), NamedNode(claim),
                               NamedNode("urn:not-a-mention"), "Bo", Perspective(), EntityNovelty(False, False), types)
    finally:
        backend.select = select
    assert len(asked) == 1
    assert [m.source for m in again.statement_novelty] == ["Selene", "Piek", "Bo"]
    assert {v.value for v in again.cardinality_conflicts} == {"Belgium", "the Netherlands"}
    assert again.overlap_count == 5
