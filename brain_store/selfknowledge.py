"""What the robot knows of herself: her own facts as GRaSP claims (issue 9, point 2).

Her facts ("leolani be robot", "cltl-lab make leolani") are claims like any other, so a question
reaches them by the same queries as what people said. Each is mentioned once, by the one writer of
mentions (`brain_store.mentions`), with a source that is herself: the mention is derived from no
utterance and no sensor signal but from her self-knowledge (``leolaniTalk:self-knowledge``, an
event of hers, not a chat nor an observation) and attributed to her own instance
(``leolaniWorld:leolani``, typed a ``grasp:Source`` too). Everything in it is fixed by the fact
(no time, no chat; the mention's IRI from the signal and the fact's place), so writing them again
adds nothing and an exported brain imported again holds them once. What people told her is counted
without them (`self_counts`): they are not something anyone said.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from pyoxigraph import NamedNode, Quad

from brain_store import grasp, reading
from brain_store.backends import Backend
from brain_store.backends.base import select_all
from brain_store.labels import add_keeping_first_labels
from brain_store.mentions import Capture, capture_quads, entity_instance
from brain_store.model import Perspective, Triple
from brain_store.namespaces import INSTANCES_GRAPH, INTERACTIONS_GRAPH, LTALK, local_name
from brain_store.ontology import Ontology
from brain_store.queries import P

SELF_SIGNAL = NamedNode(LTALK + "self-knowledge")

SELF_MENTIONS = P + """SELECT ?m WHERE { GRAPH leolaniTalk:Perspectives { ?m grasp:wasAttributedTo leolaniWorld:leolani } }"""

# Her mentions, and her claims no one else mentioned: what the counts of what she was told leave out.
SELF_MENTION_COUNT = P + """SELECT (COUNT(?m) AS ?n) WHERE {
    GRAPH leolaniTalk:Perspectives { ?m grasp:wasAttributedTo leolaniWorld:leolani } }"""
# Her claims, and those of them others mention too, each read from her mentions: a NOT EXISTS
# over every mention is a scan of the whole brain in Oxigraph (7 s at a million claims), a join
# from her mentions to their claims' other mentions is lookups.
SELF_CLAIMS = P + """SELECT DISTINCT ?c WHERE {
    GRAPH leolaniTalk:Perspectives { ?m grasp:wasAttributedTo leolaniWorld:leolani ; gaf:denotes ?c } }"""
# (Asked with her claims, not bound to them afterwards: 0.3 ms for the three at a million claims,
# as the two steps were.)
SELF_CLAIMS_HELD_BY_OTHERS = P + """SELECT DISTINCT ?c WHERE {
    GRAPH leolaniTalk:Perspectives { ?m grasp:wasAttributedTo leolaniWorld:leolani ; gaf:denotes ?c .
        ?m2 gaf:denotes ?c ; grasp:wasAttributedTo ?src2 }
    FILTER(?src2 != leolaniWorld:leolani) }"""


@dataclass(frozen=True)
class SelfFact:
    """One of her facts: the triple, her stance on it, and the fact as written in her data."""

    triple: Triple
    perspective: Perspective
    text: str


def self_source() -> NamedNode:
    """Her own instance, the source of what she knows of herself."""
    return grasp.entity_iri(grasp.ROBOT_NAME)


def self_quads(ontology: Ontology, facts: Sequence[SelfFact], labels: dict[str, str] | None = None
               ) -> tuple[list[NamedNode], list[Quad]]:
    """Her facts' mentions, and every quad they add: the signal, her as a source, each claim and
    its mention. ``labels``: the labels the brain already gave entities (an entity keeps its first)."""
    me = self_source()
    quads = [Quad(SELF_SIGNAL, grasp.A, grasp.EVENT, INTERACTIONS_GRAPH),
             Quad(SELF_SIGNAL, grasp.HAS_ACTOR, me, INTERACTIONS_GRAPH),
             Quad(me, grasp.A, grasp.SOURCE, INSTANCES_GRAPH)]
    labels = {me.value: "Leolani", **(labels or {})}
    mentions = []
    for index, fact in enumerate(facts):
        t = fact.triple
        p = grasp.predicate_iri(t.predicate)
        info = ontology.predicate(local_name(p.value))
        s, s_quads = entity_instance(ontology, t.subject, info.domain if info else None)
        o, o_quads = entity_instance(ontology, t.object, info.range if info else None)
        # She is already in the brain, as a robot: the predicate's domain ("like": a person) is not hers.
        s_quads, o_quads = ([] if s == me else s_quads), ([] if o == me else o_quads)
        capture = Capture(
            subject=s, predicate=p, obj=o, entity_quads=s_quads + o_quads, signal=SELF_SIGNAL, signal_quads=[],
            mention=grasp.mention_iri(SELF_SIGNAL, (0, len(fact.text)), index), source=me, source_name="Leolani",
            time=None, perspective=fact.perspective, span=None, text=fact.text,
        )
        mentions.append(capture.mention)
        quads += capture_quads(capture, labels)[1]
    return mentions, quads


def capture_self(backend: Backend, ontology: Ontology, facts: Sequence[SelfFact]) -> bool:
    """Writes her facts in one atomic write unless the brain holds every one of them already;
    returns whether it wrote them."""
    held = {r["m"].value for r in backend.select(SELF_MENTIONS)}
    iris = [grasp.entity_iri(f.triple.subject.label) for f in facts] + [grasp.entity_iri(f.triple.object.label) for f in facts]
    _, labels = reading.entity_facts(backend, iris)
    mentions, quads = self_quads(ontology, facts, labels)
    if all(m.value in held for m in mentions):
        return False
    add_keeping_first_labels(backend, quads)  # quads it already holds are not added twice (a store is a set)
    return True


def self_counts(backend: Backend) -> tuple[int, int]:
    """How many of the brain's claims only she holds, and how many mentions are hers: three
    reads, each from her mentions, in one request to a remote brain (`select_all`)."""
    hers, shared, mentions = select_all(backend, [(SELF_CLAIMS, None), (SELF_CLAIMS_HELD_BY_OTHERS, None),
                                                  (SELF_MENTION_COUNT, None)])
    held = {r["c"].value for r in shared}
    return len({r["c"].value for r in hers} - held), int(mentions[0]["n"].value) if mentions else 0


def knows_self(backend: Backend) -> bool:
    """Whether the brain holds any of her own facts."""
    return backend.ask(P + "ASK { GRAPH leolaniTalk:Perspectives { ?m grasp:wasAttributedTo leolaniWorld:leolani } }")
