"""Hearsay and retraction in GRaSP (issue 10), read back with rdflib SPARQL from the N-Quads export.

Hearsay: the mention belongs to the reporter's utterance (prov:wasDerivedFrom, whose sem:hasActor
is the reporter), its attribution names the original source (grasp:wasAttributedTo). A
retraction is a second mention of the same claim by the same source; the first keeps its values.
"""

from __future__ import annotations

from datetime import datetime, timedelta

import pytest
import rdflib

from brain_store import Entity, Perspective, Statement, Triple, open_brain
from brain_store.model import Certainty

T0 = datetime(2019, 3, 12, 10)
PREFIXES = """
PREFIX gaf: <http://groundedannotationframework.org/gaf#>
PREFIX grasp: <http://groundedannotationframework.org/grasp#>
PREFIX prov: <http://www.w3.org/ns/prov#>
PREFIX sem: <http://semanticweb.cs.vu.nl/2009/11/sem/>
PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>
PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#>
"""
JAZZ = Triple(Entity("Oscar", ("person",)), "like", Entity("jazz"))


@pytest.fixture
def brain():
    b = open_brain("memory:")
    yield b
    b.close()


def _dataset(brain) -> rdflib.Dataset:
    dataset = rdflib.Dataset()
    dataset.parse(data=brain.export("nquads").decode("utf-8"), format="nquads")
    return dataset


def _hearsay(brain, turn: int = 1) -> None:
    brain.add_friend("Lenka")
    chat = brain.start_chat("Lenka", T0)
    brain.capture_statement(Statement(JAZZ, "Lenka", chat, turn, T0, "Carla told me that Oscar likes jazz.",
                                      attributed_to="Carla"))


def test_a_hearsay_claim_has_two_distinct_sources_the_reporters_utterance_and_the_original(brain):
    _hearsay(brain)
    rows = list(_dataset(brain).query(PREFIXES + """
        SELECT ?mention ?source ?sourceLabel ?reporterLabel WHERE {
          GRAPH ?g1 { ?mention a gaf:Mention ; grasp:wasAttributedTo ?source ; prov:wasDerivedFrom ?utterance }
          GRAPH ?g2 { ?utterance a grasp:Utterance ; sem:hasActor ?reporter }
          GRAPH ?g3 { ?source rdfs:label ?sourceLabel . ?reporter rdfs:label ?reporterLabel }
        }"""))
    assert len(rows) == 1
    row = rows[0]
    assert str(row.sourceLabel) == "Carla" and str(row.reporterLabel) == "Lenka"


def test_the_reporters_utterance_and_the_attributed_source_are_different_nodes(brain):
    _hearsay(brain)
    (row,) = _dataset(brain).query(PREFIXES + """
        SELECT ?source ?reporter WHERE {
          GRAPH ?g1 { ?mention grasp:wasAttributedTo ?source ; prov:wasDerivedFrom ?utterance }
          GRAPH ?g2 { ?utterance sem:hasActor ?reporter }
        }""")
    assert row.source != row.reporter


def test_the_brain_reads_back_the_source_and_the_reporter(brain):
    _hearsay(brain)
    (answer,) = brain.answer("Oscar", "like", None)
    (mention,) = answer.mentions
    assert (mention.source, mention.reporter) == ("Carla", "Lenka")


def test_a_retraction_leaves_both_mentions_with_their_perspectives(brain):
    brain.add_friend("Femi")
    chat = brain.start_chat("Femi", T0)
    said = Statement(JAZZ, "Femi", chat, 1, T0, "I think Oscar likes jazz.",
                     perspective=Perspective(certainty=Certainty.PROBABLE))
    brain.capture_statement(said)
    brain.capture_statement(Statement(JAZZ, "Femi", chat, 2, T0 + timedelta(seconds=5), "Forget that.",
                                      perspective=Perspective(certainty=Certainty.UNDERSPECIFIED)))
    rows = _dataset(brain).query(PREFIXES + """
        SELECT ?mention ?value WHERE {
          GRAPH ?g1 { ?claim a gaf:Assertion ; gaf:denotedBy ?mention }
          GRAPH ?g2 { ?mention grasp:hasAttribution ?attribution . ?attribution rdf:value ?value }
          FILTER(STRSTARTS(STR(?value), "http://groundedannotationframework.org/grasp/factuality#"))
        }""")
    values = {}
    for row in rows:
        values.setdefault(str(row.mention), set()).add(str(row.value).rsplit("#", 1)[1])
    certainty = {v for vs in values.values() for v in vs if v in ("CERTAIN", "PROBABLE", "POSSIBLE", "UNDERSPECIFIED")}
    assert len(values) == 2 and certainty == {"PROBABLE", "UNDERSPECIFIED"}
