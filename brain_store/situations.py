"""Events of a story and the beliefs others hold about them, as GRaSP quads.

An event ("Emma moved the apple to the basket") is a claim of its own: the narrator's utterance is
its mention, and the claim carries its order in the story and its actors. Telling the same event
twice makes two events (two claims), never a repeated claim. A belief ("Oliver thinks the apple is
in the box") is a mention of the location claim attributed to the believer, derived from the event
they saw, with its evidence in words; a belief about a belief names who holds it (n2mu:seenBy).
Nothing here knows language: the dialogue passes labels and predicates.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime
from functools import lru_cache

from pyoxigraph import Literal, NamedNode, Quad

from brain_store import grasp
from brain_store.backends import Backend
from brain_store.labels import add_keeping_first_labels
from brain_store.model import Certainty, Perspective, Polarity
from brain_store.namespaces import CLAIMS_GRAPH, LW, N2MU, PERSPECTIVES_GRAPH, XSD, slug
from brain_store.ontology import Ontology

STORY_ORDER = NamedNode(N2MU + "storyOrder")
SEEN_BY = NamedNode(N2MU + "seenBy")
EVIDENCE = NamedNode(N2MU + "evidence")
BE_IN = "be-in"


@dataclass(frozen=True)
class SituationEvent:
    """One event or state of a story, as told.

    Args:
        order: its place in the story (1 first); with ``chat`` it names the event.
        subject, predicate, obj: the claim (``apple put-in basket``, ``Mary go-to garden``).
        actors: who did it (none for a state).
        narrator: who told it; chat, turn, time, text: the utterance.
        negated: the state is denied ("is no longer in").
    """

    order: int
    subject: str
    predicate: str
    obj: str
    actors: Sequence[str]
    narrator: str
    chat: str
    turn: int
    time: datetime
    text: str
    negated: bool = False


@dataclass(frozen=True)
class HeldBelief:
    """Where one person believes (or, nested, is believed to believe) a thing is.

    Args:
        holders: the chain of believers, outermost first (("Anne", "Sally"): Anne thinks Sally thinks).
        thing, place: the located thing and where it is believed to be.
        evidence: the event the belief comes from (its claim IRI), None when it is only assumed.
        because: the evidence in words.
        time: when she derived it.
    """

    holders: Sequence[str]
    thing: str
    place: str
    evidence: str | None
    because: str
    time: datetime
    certain: bool = True


def _entity(ontology: Ontology, label: str, cls: str | None) -> tuple[NamedNode, tuple[Quad, ...]]:
    return _instance(label, cls if cls and ontology.is_class(cls) else None)


# A story names the same few people, rooms and things in every event (and a benchmark tells
# thousands of stories): their IRIs and instance quads are built once.
@lru_cache(maxsize=8192)
def _instance(label: str, cls: str | None) -> tuple[NamedNode, tuple[Quad, ...]]:
    iri = grasp.entity_iri(label)
    return iri, tuple(grasp.instance_quads(iri, label, [cls] if cls else []))


@lru_cache(maxsize=1024)
def _source(name: str) -> tuple[Quad, ...]:
    return tuple(grasp.person_source_quads(name))


def event_iri(chat: str, order: int) -> NamedNode:
    return NamedNode(f"{LW}event{chat}_{order}")


def event_quads(ontology: Ontology, event: SituationEvent, classes: dict[str, str]) -> tuple[NamedNode, list[Quad]]:
    """The event's claim IRI and every quad it adds (entities, utterance, claim, mention).

    Args:
        classes: the class to record for an entity, by label ("person", "room", "container").
    """
    e = event
    s, s_quads = _entity(ontology, e.subject, classes.get(e.subject))
    o, o_quads = _entity(ontology, e.obj, classes.get(e.obj))
    claim = event_iri(e.chat, e.order)
    utterance = grasp.utterance_iri(e.chat, e.turn)
    mention = grasp.mention_iri(utterance, (0, len(e.text)))
    quads = [*s_quads, *o_quads, *_source(e.narrator)]
    quads += grasp.utterance_quads(e.chat, e.turn, e.narrator, e.time, e.text, 1.0)
    quads += grasp.claim_quads(claim, s, grasp.predicate_iri(e.predicate), o)
    quads.append(Quad(claim, STORY_ORDER, Literal(str(e.order), datatype=NamedNode(XSD + "integer")), CLAIMS_GRAPH))
    quads.append(Quad(claim, grasp.TIMESTAMP, grasp.time_literal(e.time), CLAIMS_GRAPH))
    for actor in e.actors:
        quads.append(Quad(claim, grasp.HAS_ACTOR, grasp.entity_iri(actor), CLAIMS_GRAPH))
    perspective = Perspective(polarity=Polarity.NEGATIVE if e.negated else Polarity.POSITIVE)
    quads += grasp.mention_quads(mention, claim, utterance, grasp.friend_iri(e.narrator), perspective,
                                 (0, len(e.text)), None, len(e.text))
    return claim, quads


def capture_event(backend: Backend, ontology: Ontology, event: SituationEvent, classes: dict[str, str]) -> str:
    """Stores one event in one write; returns its claim IRI."""
    claim, quads = event_quads(ontology, event, classes)
    add_keeping_first_labels(backend, quads)
    return claim.value


def belief_quads(belief: HeldBelief, index: int) -> list[Quad]:
    """The mention of ``thing be-in place`` attributed to the innermost holder, with its evidence."""
    b = belief
    thing, place = grasp.entity_iri(b.thing), grasp.entity_iri(b.place)
    claim = grasp.claim_iri(thing, grasp.predicate_iri(BE_IN), place)
    chain = "-".join(slug(h) for h in b.holders)
    mention = NamedNode(f"{LW}belief_{chain}_{index}")
    signal = NamedNode(b.evidence) if b.evidence else claim
    source = grasp.friend_iri(b.holders[-1])
    quads = grasp.claim_quads(claim, thing, grasp.predicate_iri(BE_IN), place)
    perspective = Perspective() if b.certain else Perspective(certainty=Certainty.PROBABLE)
    quads += grasp.mention_quads(mention, claim, signal, source, perspective, None, None)
    for h in b.holders:
        quads += _source(h)
    quads.extend(Quad(mention, SEEN_BY, grasp.friend_iri(h), PERSPECTIVES_GRAPH) for h in b.holders[:-1])
    quads.append(Quad(mention, EVIDENCE, Literal(b.because), PERSPECTIVES_GRAPH))
    quads.append(Quad(mention, grasp.TIMESTAMP, grasp.time_literal(b.time), PERSPECTIVES_GRAPH))
    return quads


def capture_belief(backend: Backend, belief: HeldBelief, index: int) -> None:
    """Stores one derived belief in one write."""
    add_keeping_first_labels(backend, belief_quads(belief, index))
