"""Her own facts as GRaSP claims whose source is herself (issue 9, point 2), on a real Oxigraph."""

from datetime import datetime

import pytest

from brain_store import open_brain
from brain_store.model import Entity, Perspective, Statement, Triple
from brain_store.selfknowledge import SelfFact

FACTS = [
    SelfFact(Triple(Entity("leolani"), "be", Entity("robot")), Perspective(), "I am a robot."),
    SelfFact(Triple(Entity("leolani"), "be-from", Entity("Amsterdam", ("location",))), Perspective(),
             "I am from Amsterdam."),
]

SELF_MENTIONS_RDF = """PREFIX grasp: <http://groundedannotationframework.org/grasp#>
PREFIX gaf: <http://groundedannotationframework.org/gaf#>
PREFIX prov: <http://www.w3.org/ns/prov#>
SELECT ?s ?p ?o ?signal WHERE {
  GRAPH <http://cltl.nl/leolani/talk/Perspectives> {
    ?m grasp:wasAttributedTo <http://cltl.nl/leolani/world/leolani> ; gaf:denotes ?c ; prov:wasDerivedFrom ?signal }
  GRAPH ?c { ?s ?p ?o }
}"""


@pytest.fixture
def brain():
    b = open_brain("memory:")
    yield b
    b.close()


def test_her_facts_are_claims_attributed_to_herself_derived_from_her_self_knowledge(brain):
    assert not brain.knows_self()
    assert brain.know_self(FACTS)
    assert brain.knows_self()
    rows = brain.backend.select(SELF_MENTIONS_RDF)
    assert {(r["p"].value.rsplit("/", 1)[1], r["o"].value.rsplit("/", 1)[1]) for r in rows} == {
        ("be", "robot"), ("be-from", "amsterdam")}
    assert {r["signal"].value for r in rows} == {"http://cltl.nl/leolani/talk/self-knowledge"}
    [answer] = brain.answer("leolani", "be-from", None)
    assert answer.object == "Amsterdam"
    assert [m.source_kind for m in answer.mentions] == ["self"]
    assert brain.check() == []


def test_seeding_twice_adds_nothing_and_export_import_keeps_them_once(brain):
    brain.know_self(FACTS)
    before = brain.backend.count()
    assert not brain.know_self(FACTS)
    assert brain.backend.count() == before
    data = brain.export("trig")
    other = open_brain("memory:")
    other.know_self(FACTS)
    other.import_data(data, "trig")
    assert other.backend.count() == before
    assert len(other.answer("leolani", None, None)) == 2
    assert [len(a.mentions) for a in other.answer("leolani", None, None)] == [1, 1]
    other.close()


def test_her_facts_survive_reopening_an_embedded_brain(tmp_path):
    location = str(tmp_path / "brain")
    with open_brain(location) as b:
        b.know_self(FACTS)
        quads = b.backend.count()
    with open_brain(location) as b:
        assert b.knows_self()
        assert not b.know_self(FACTS)
        assert b.backend.count() == quads


def _tell(brain, triple: Triple, turn: int, text: str):
    time = datetime(2018, 5, 12, 10, turn)
    chat = brain.start_chat("Lenka", time)
    return brain.capture_statement(Statement(triple, "Lenka", chat, turn, time, text))


PARIS = Triple(Entity("leolani"), "be-from", Entity("Paris", ("location",)))
ROBOT = Triple(Entity("leolani"), "be", Entity("robot"))


def test_statistics_and_counts_leave_her_own_facts_out(brain):
    empty = brain.stats()
    brain.know_self(FACTS)
    stats = brain.stats()
    assert (stats.claims, stats.mentions, stats.sources, stats.people, stats.observations, stats.chats) == (
        empty.claims, empty.mentions, empty.sources, empty.people, empty.observations, empty.chats)
    assert brain.claim_count() == 0
    assert brain.people_from("Amsterdam") == []
    assert brain.chats_per_partner() == {}
    _tell(brain, PARIS, 1, "You are from Paris.")
    assert (brain.claim_count(), brain.stats().mentions) == (1, 1)
    _tell(brain, ROBOT, 2, "You are a robot.")
    assert brain.claim_count() == 2  # a claim she holds that someone also told her counts


def test_a_conflict_with_her_own_fact_is_a_thought_but_not_a_person_s_distrust(brain):
    plain = open_brain("memory:")
    expected = _tell(plain, PARIS, 1, "You are from Paris.") and plain.trust("Lenka")
    brain.know_self(FACTS)
    thoughts = _tell(brain, PARIS, 1, "You are from Paris.")
    assert {(c.value, c.sources) for c in thoughts.cardinality_conflicts} == {("Amsterdam", ("Leolani",)), ("Paris", ("Lenka",))}
    assert brain.trust("Lenka") == expected
    plain.close()
