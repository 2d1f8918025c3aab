"""GRaSP as quads: how statements, observations and friends are written into the brain's graphs.

Pure functions from the brain's values (`brain_store.model`) to pyoxigraph quads; no store here.

Graphs:
    leolaniWorld:Instances      entities (gaf:Instance plus their n2mu class, rdfs:label), friends
    leolaniWorld:Claims         claims (gaf:Assertion, sem:Event) with gaf:denotedBy their mentions
    <claim IRI>                 the claim's own triple ``s n2mu:pred o``
    leolaniTalk:Interactions    contexts, chats, utterances and sensor signals, with actors and time
    leolaniTalk:Perspectives    mentions and their attributions (who says it, and how)
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from datetime import datetime

from pyoxigraph import Literal, NamedNode, Quad

from brain_store import ids
from brain_store.model import Certainty, Emotion, Entity, Perspective, Polarity, Sentiment
from brain_store.namespaces import (
    CLAIMS_GRAPH,
    GAF,
    GRASP,
    GRASPE,
    GRASPF,
    GRASPS,
    INSTANCES_GRAPH,
    INTERACTIONS_GRAPH,
    ITSRDF,
    LC,
    LF,
    LI,
    LTALK,
    LW,
    N2MU,
    NIF,
    OWL,
    PERSPECTIVES_GRAPH,
    PROV,
    RDF,
    RDFS,
    SEM,
    XSD,
    expand,
    local_name,
    slug,
)

A = NamedNode(RDF + "type")
LABEL = NamedNode(RDFS + "label")
VALUE = NamedNode(RDF + "value")
SAME_AS = NamedNode(OWL + "sameAs")
INSTANCE = NamedNode(GAF + "Instance")
ASSERTION = NamedNode(GAF + "Assertion")
MENTION = NamedNode(GAF + "Mention")
DENOTES = NamedNode(GAF + "denotes")
DENOTED_BY = NamedNode(GAF + "denotedBy")
CONTAINS_DENOTATION = NamedNode(GAF + "containsDenotation")
ATTRIBUTION = NamedNode(GRASP + "Attribution")
HAS_ATTRIBUTION = NamedNode(GRASP + "hasAttribution")
IS_ATTRIBUTION_FOR = NamedNode(GRASP + "isAttributionFor")
ATTRIBUTED_TO = NamedNode(GRASP + "wasAttributedTo")
CHAT = NamedNode(GRASP + "Chat")
UTTERANCE = NamedNode(GRASP + "Utterance")
SIGNAL = NamedNode(GRASP + "Signal")
SOURCE = NamedNode(GRASP + "Source")
DERIVED_FROM = NamedNode(PROV + "wasDerivedFrom")
SOFTWARE_AGENT = NamedNode(PROV + "SoftwareAgent")
EVENT = NamedNode(SEM + "Event")
ACTOR = NamedNode(SEM + "Actor")
HAS_ACTOR = NamedNode(SEM + "hasActor")
SUB_EVENT_OF = NamedNode(SEM + "subEventOf")
TIMESTAMP = NamedNode(SEM + "hasTimeStamp")
BEGIN = NamedNode(SEM + "hasBeginTimeStamp")
BEGIN_INDEX = NamedNode(NIF + "beginIndex")
END_INDEX = NamedNode(NIF + "endIndex")
CONFIDENCE = NamedNode(ITSRDF + "taConfidence")
PERSON = NamedNode(N2MU + "person")
FRIEND = NamedNode(N2MU + "friend")
ROBOT = NamedNode(N2MU + "robot")
PHYSICAL_OBJECT = NamedNode(N2MU + "physical-object")
BE = NamedNode(N2MU + "be")
SEE = NamedNode(N2MU + "see")

ROBOT_NAME = "leolani"


def entity_iri(label: str) -> NamedNode:
    return NamedNode(LW + slug(label))


def friend_iri(name: str) -> NamedNode:
    return NamedNode(LF + slug(name))


def sensor_iri(name: str) -> NamedNode:
    return NamedNode(LI + slug(name))


def object_label(object_id: str) -> str:
    """The label of a perceived object's entity (its IRI is `entity_iri` of it, like any other)."""
    return f"object-{object_id}"


def object_iri(object_id: str) -> NamedNode:
    return entity_iri(object_label(object_id))


def predicate_iri(predicate: str) -> NamedNode:
    return NamedNode(expand(predicate))


def claim_iri(subject: NamedNode, predicate: NamedNode, obj: NamedNode) -> NamedNode:
    parts = (local_name(subject.value), slug(local_name(predicate.value)), local_name(obj.value))
    return NamedNode(LW + "_".join(parts))


def chat_iri(chat: str) -> NamedNode:
    """The chat's IRI from its id (`brain_store.ids.new_id`; a legacy brain's ids are numbers)."""
    return NamedNode(f"{LTALK}chat{chat}")


def context_iri(chat: str) -> NamedNode:
    return NamedNode(f"{LC}context{chat}")


def utterance_iri(chat: str, turn: int) -> NamedNode:
    return NamedNode(f"{LTALK}chat{chat}_utterance{turn}")


def signal_iri(sensor: str, time: datetime) -> NamedNode:
    """A fresh IRI for a sensor's signal at this time: unique without asking the store."""
    return NamedNode(f"{LI}{slug(sensor)}_signal{ids.new_id(time)}")


def mention_iri(signal: NamedNode, span: tuple[int, int], index: int = 0) -> NamedNode:
    suffix = f"_{index + 1}" if index else ""
    return NamedNode(f"{signal.value}_char{span[0]}-{span[1]}{suffix}")


def time_literal(time: datetime) -> Literal:
    return Literal(time.isoformat(), datatype=NamedNode(XSD + "dateTime"))


def decimal_literal(value: float) -> Literal:
    return Literal(f"{value:.4f}", datatype=NamedNode(XSD + "decimal"))


def perspective_values(perspective: Perspective) -> list[NamedNode]:
    values = [
        NamedNode(GRASPF + perspective.certainty.value),
        NamedNode(GRASPF + perspective.polarity.value),
        NamedNode(GRASPS + perspective.sentiment.value),
    ]
    if perspective.emotion is not None:
        values.append(NamedNode(GRASPE + perspective.emotion.value))
    return values


# Each attribution value IRI and the perspective field it sets (certainty, polarity, sentiment or
# emotion): folding is a dictionary lookup per value, which answers do thousands of times.
_PERSPECTIVE_VALUES: dict[str, tuple[int, object]] = {
    **{GRASPF + m.name: (0, m) for m in Certainty},
    **{GRASPF + m.name: (1, m) for m in Polarity},
    **{GRASPS + m.name: (2, m) for m in Sentiment},
    **{GRASPE + m.name: (3, m) for m in Emotion},
}


def perspective_of(values: Iterable[str]) -> Perspective:
    """The perspective an attribution's values (IRIs) give: the inverse of `perspective_values`.

    A field that no value sets keeps its default; values of other vocabularies are ignored.
    """
    return _perspective_of(frozenset(values))


@functools.lru_cache(maxsize=1024)
def _perspective_of(values: frozenset[str]) -> Perspective:
    # A few dozen combinations of values recur across every answer; Perspective is frozen.
    fields: list = [Certainty.CERTAIN, Polarity.POSITIVE, Sentiment.NEUTRAL, None]
    for v in values:
        known = _PERSPECTIVE_VALUES.get(v)
        if known is not None:
            fields[known[0]] = known[1]
    return Perspective(*fields)


def instance_quads(iri: NamedNode, label: str, classes: Iterable[str]) -> list[Quad]:
    g = INSTANCES_GRAPH
    quads = [Quad(iri, A, INSTANCE, g), Quad(iri, LABEL, Literal(label), g)]
    quads.extend(Quad(iri, A, NamedNode(N2MU + c), g) for c in classes)
    return quads


def person_source_quads(name: str, friend: bool = False) -> list[Quad]:
    """The person as a source (leolaniFriends) and as a world instance, linked by owl:sameAs."""
    g = INSTANCES_GRAPH
    f = friend_iri(name)
    quads = [
        Quad(f, A, SOURCE, g),
        Quad(f, A, ACTOR, g),
        Quad(f, A, PERSON, g),
        Quad(f, LABEL, Literal(name), g),
        Quad(f, SAME_AS, entity_iri(name), g),
    ]
    if friend:
        quads.append(Quad(f, A, FRIEND, g))
    quads.extend(instance_quads(entity_iri(name), name, ["person"]))
    return quads


def sensor_quads(name: str) -> list[Quad]:
    g = INSTANCES_GRAPH
    s = sensor_iri(name)
    return [Quad(s, A, SOURCE, g), Quad(s, A, SOFTWARE_AGENT, g), Quad(s, LABEL, Literal(name), g)]


def robot_quads() -> list[Quad]:
    return instance_quads(entity_iri(ROBOT_NAME), "Leolani", ["robot"])


def chat_quads(chat: str, speaker: str, time: datetime) -> list[Quad]:
    g = INTERACTIONS_GRAPH
    c, ctx = chat_iri(chat), context_iri(chat)
    return [
        Quad(ctx, A, EVENT, g),
        Quad(ctx, BEGIN, time_literal(time), g),
        Quad(c, A, CHAT, g),
        Quad(c, A, EVENT, g),
        Quad(c, HAS_ACTOR, friend_iri(speaker), g),
        Quad(c, BEGIN, time_literal(time), g),
        Quad(c, SUB_EVENT_OF, ctx, g),
    ]


def utterance_quads(
    chat: str, turn: int, speaker: str, time: datetime, text: str, confidence: float
) -> list[Quad]:
    g = INTERACTIONS_GRAPH
    u = utterance_iri(chat, turn)
    quads = [
        Quad(u, A, UTTERANCE, g),
        Quad(u, A, EVENT, g),
        Quad(u, SUB_EVENT_OF, chat_iri(chat), g),
        Quad(u, HAS_ACTOR, friend_iri(speaker), g),
        Quad(u, TIMESTAMP, time_literal(time), g),
        Quad(u, VALUE, Literal(text), g),
    ]
    if confidence < 1.0:
        quads.append(Quad(u, CONFIDENCE, decimal_literal(confidence), g))
    return quads


def signal_quads(signal: NamedNode, sensor: str, time: datetime) -> list[Quad]:
    g = INTERACTIONS_GRAPH
    return [
        Quad(signal, A, SIGNAL, g),
        Quad(signal, A, EVENT, g),
        Quad(signal, HAS_ACTOR, sensor_iri(sensor), g),
        Quad(signal, TIMESTAMP, time_literal(time), g),
    ]


def claim_quads(
    claim: NamedNode, subject: NamedNode, predicate: NamedNode, obj: NamedNode, mention: NamedNode
) -> list[Quad]:
    g = CLAIMS_GRAPH
    label = Literal(claim.value[len(LW):])
    return [
        Quad(claim, A, ASSERTION, g),
        Quad(claim, A, EVENT, g),
        Quad(claim, LABEL, label, g),
        Quad(claim, DENOTED_BY, mention, g),
        Quad(subject, predicate, obj, claim),
    ]


def mention_quads(
    mention: NamedNode,
    claim: NamedNode,
    signal: NamedNode,
    source: NamedNode,
    entities: Iterable[NamedNode],
    perspective: Perspective,
    span: tuple[int, int] | None,
    confidence: float | None,
) -> list[Quad]:
    g = PERSPECTIVES_GRAPH
    attribution = NamedNode(mention.value + "_ATTR")
    quads = [
        Quad(mention, A, MENTION, g),
        Quad(mention, DENOTES, claim, g),
        Quad(mention, DERIVED_FROM, signal, g),
        Quad(mention, ATTRIBUTED_TO, source, g),
        Quad(mention, HAS_ATTRIBUTION, attribution, g),
        Quad(attribution, A, ATTRIBUTION, g),
        Quad(attribution, IS_ATTRIBUTION_FOR, mention, g),
    ]
    quads.extend(Quad(mention, CONTAINS_DENOTATION, e, g) for e in dict.fromkeys(entities))
    quads.extend(Quad(attribution, VALUE, v, g) for v in perspective_values(perspective))
    if span is not None:
        quads.append(Quad(mention, BEGIN_INDEX, Literal(str(span[0]), datatype=NamedNode(XSD + "integer")), g))
        quads.append(Quad(mention, END_INDEX, Literal(str(span[1]), datatype=NamedNode(XSD + "integer")), g))
    if confidence is not None:
        quads.append(Quad(mention, CONFIDENCE, decimal_literal(confidence), g))
    return quads


def entity_classes(entity: Entity, implied: str | None, is_class) -> list[str]:
    """The n2mu classes to record for an entity: its own, the class its label names, or the
    class the predicate's domain or range implies when nothing else is known."""
    classes = [c for c in (slug(t) for t in entity.types) if c]
    named = slug(entity.label)
    if is_class(named):
        classes.append(named)
    if not classes and implied and implied not in ("thing", "agent"):
        classes.append(implied)
    return list(dict.fromkeys(classes))
