"""GRaSP as quads: how statements, observations and friends are written into the brain's graphs.

Pure functions from the brain's values (`brain_store.model`) to pyoxigraph quads; no store here.

Graphs:
    leolaniWorld:Instances      entities (gaf:Instance plus their n2mu class, rdfs:label), friends
    leolaniWorld:Claims         claims (gaf:Assertion; exports add sem:Event, gaf:denotedBy their mentions)
    <claim IRI>                 the claim's own triple ``s n2mu:pred o``
    leolaniTalk:Interactions    contexts, chats, utterances and sensor signals, with actors and time
    leolaniTalk:Perspectives    mentions and their attributions (who says it, and how)

The brain stores GRaSP without what the model implies (`full_grasp` writes it back, for exports;
`compact_grasp` leaves it out again, for imports): a mention's ``gaf:Mention`` type (GAF's
``gaf:denotes`` implies it); an utterance's ``grasp:Utterance`` type (it is what has a text in a
chat); a claim's ``sem:Event`` type and its label (its IRI's local name); the inverse links
``gaf:denotedBy`` and ``grasp:isAttributionFor``; a mention's ``gaf:containsDenotation`` (its
claim's subject and object); the span of a mention that covers its whole utterance; and the
``sem:Event`` type of utterances, chats and signals (each has its own GRaSP class). A mention's
attribution is one of a few shared nodes, one per perspective
(``leolaniTalk:perspective-CERTAIN-POSITIVE-NEUTRAL``), holding its values: the values are all an
attribution says. See docs/BRAIN.md, "The stored layout and exports".
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from datetime import datetime

from pyoxigraph import Literal, NamedNode, Quad

from brain_store import ids
from brain_store.kind_index import KINDS_GRAPH
from brain_store.label_words import WORDS_GRAPH, word_quads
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


PERSPECTIVE_PREFIX = LTALK + "perspective-"
_FIXED_GRAPHS = {CLAIMS_GRAPH, INSTANCES_GRAPH, INTERACTIONS_GRAPH, PERSPECTIVES_GRAPH,
                 NamedNode(LW + "Ontology"), NamedNode(LTALK + "MentionDigests"), WORDS_GRAPH,
                 KINDS_GRAPH}  # the graphs that are no claim's


def attribution_iri(perspective: Perspective) -> NamedNode:
    """The shared attribution node of a perspective, named by its values in a fixed order."""
    return NamedNode(PERSPECTIVE_PREFIX + "-".join(local_name(v.value) for v in perspective_values(perspective)))


def attribution_quads(perspective: Perspective) -> list[Quad]:
    """The shared attribution of a perspective: written with each mention that takes it (quads are
    a set: the store holds it once)."""
    a, g = attribution_iri(perspective), PERSPECTIVES_GRAPH
    return [Quad(a, A, ATTRIBUTION, g), *(Quad(a, VALUE, v, g) for v in perspective_values(perspective))]


def instance_quads(iri: NamedNode, label: str, classes: Iterable[str]) -> list[Quad]:
    g = INSTANCES_GRAPH
    quads = [Quad(iri, A, INSTANCE, g), Quad(iri, LABEL, Literal(label), g)]
    quads.extend(Quad(iri, A, NamedNode(N2MU + c), g) for c in classes)
    quads.extend(word_quads(iri))  # the label's words, for questions that say fewer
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
        Quad(signal, HAS_ACTOR, sensor_iri(sensor), g),
        Quad(signal, TIMESTAMP, time_literal(time), g),
    ]


def claim_quads(claim: NamedNode, subject: NamedNode, predicate: NamedNode, obj: NamedNode) -> list[Quad]:
    """The claim: its type and its triple in its own graph (its mentions denote it)."""
    return [Quad(claim, A, ASSERTION, CLAIMS_GRAPH), Quad(subject, predicate, obj, claim)]


def mention_quads(
    mention: NamedNode,
    claim: NamedNode,
    signal: NamedNode,
    source: NamedNode,
    perspective: Perspective,
    span: tuple[int, int] | None,
    confidence: float | None,
    text_length: int | None = None,
) -> list[Quad]:
    """A mention of a claim, derived from a signal, attributed to a source, with its perspective's
    shared attribution. ``text_length``: the length of the utterance it is derived from; a span
    covering all of it is not written (`full_grasp` writes it back)."""
    g = PERSPECTIVES_GRAPH
    attribution = attribution_iri(perspective)
    quads = [
        Quad(mention, DENOTES, claim, g),
        Quad(mention, DERIVED_FROM, signal, g),
        Quad(mention, ATTRIBUTED_TO, source, g),
        Quad(mention, HAS_ATTRIBUTION, attribution, g),
        *attribution_quads(perspective),
    ]
    if span is not None and span != (0, text_length):
        quads.append(Quad(mention, BEGIN_INDEX, integer_literal(span[0]), g))
        quads.append(Quad(mention, END_INDEX, integer_literal(span[1]), g))
    if confidence is not None:
        quads.append(Quad(mention, CONFIDENCE, decimal_literal(confidence), g))
    return quads


def integer_literal(value: int) -> Literal:
    return Literal(str(value), datatype=NamedNode(XSD + "integer"))


def full_grasp(quads: Iterable[Quad]) -> list[Quad]:
    """The quads with what the stored layout leaves implied written out (see the module's
    docstring): GRaSP as the lab's brains hold it, for exports. Quads already in the full layout
    (a brain of an earlier version, data imported from elsewhere) are kept as they are; the
    result has each quad once."""
    quads = list(quads)
    claims: set = set()
    triples: dict = {}
    texts: dict = {}
    shared: dict = {}
    mentions: dict = {}  # mention -> [claim, signal, attribution, has a span]
    in_chat: set = set()  # what is a sub-event of something, in the interactions
    typed: set = set()  # what has a type there
    for q in quads:
        g, p = q.graph_name, q.predicate
        if g == CLAIMS_GRAPH and p == A and q.object == ASSERTION:
            claims.add(q.subject)
        elif g == INTERACTIONS_GRAPH and p == VALUE:
            texts[q.subject] = len(q.object.value)
        elif g == INTERACTIONS_GRAPH and p in (SUB_EVENT_OF, A):
            (in_chat if p == SUB_EVENT_OF else typed).add(q.subject)
        elif g == PERSPECTIVES_GRAPH:
            if p == VALUE and q.subject.value.startswith(PERSPECTIVE_PREFIX):
                shared.setdefault(q.subject, []).append(q.object)
            elif p in (DENOTES, DERIVED_FROM, HAS_ATTRIBUTION, BEGIN_INDEX):
                fields = mentions.setdefault(q.subject, [None, None, None, False])
                fields[(DENOTES, DERIVED_FROM, HAS_ATTRIBUTION, BEGIN_INDEX).index(p)] = q.object if p != BEGIN_INDEX else True
        elif isinstance(g, NamedNode) and g not in _FIXED_GRAPHS and q.subject != g:
            triples.setdefault(g, (q.subject, q.object))
    out: dict[Quad, None] = {}
    for q in quads:
        if q.graph_name == PERSPECTIVES_GRAPH and q.subject.value.startswith(PERSPECTIVE_PREFIX):
            continue  # shared attributions: each mention gets its own below
        if q.predicate == HAS_ATTRIBUTION and q.object.value.startswith(PERSPECTIVE_PREFIX):
            continue
        out[q] = None
        if q.graph_name == INTERACTIONS_GRAPH and q.predicate == A and q.object in (UTTERANCE, CHAT, SIGNAL):
            out[Quad(q.subject, A, EVENT, q.graph_name)] = None
    for u in (texts.keys() & in_chat) - typed:  # utterances: a text, in a chat, and no other class
        out[Quad(u, A, UTTERANCE, INTERACTIONS_GRAPH)] = None
        out[Quad(u, A, EVENT, INTERACTIONS_GRAPH)] = None
    for claim in claims:
        out[Quad(claim, A, EVENT, CLAIMS_GRAPH)] = None
        out[Quad(claim, LABEL, Literal(claim.value[len(LW):]), CLAIMS_GRAPH)] = None
    g = PERSPECTIVES_GRAPH
    for m, (claim, signal, attribution, has_span) in mentions.items():
        if claim is None:
            continue
        out[Quad(m, A, MENTION, g)] = None
        out[Quad(claim, DENOTED_BY, m, CLAIMS_GRAPH)] = None
        for e in dict.fromkeys(triples.get(claim, ())):
            out[Quad(m, CONTAINS_DENOTATION, e, g)] = None
        if attribution is not None and attribution.value.startswith(PERSPECTIVE_PREFIX):
            own = NamedNode(m.value + "_ATTR")
            out[Quad(m, HAS_ATTRIBUTION, own, g)] = None
            out[Quad(own, A, ATTRIBUTION, g)] = None
            out[Quad(own, IS_ATTRIBUTION_FOR, m, g)] = None
            for v in shared.get(attribution, ()):
                out[Quad(own, VALUE, v, g)] = None
        if not has_span and signal in texts:
            out[Quad(m, BEGIN_INDEX, integer_literal(0), g)] = None
            out[Quad(m, END_INDEX, integer_literal(texts[signal]), g)] = None
    return list(out)


def compact_grasp(quads: Iterable[Quad]) -> list[Quad]:
    """The quads in the stored layout: the inverse of `full_grasp`, for imports. What the data
    itself implies is left out (a claim's inverse link only when its mention's ``gaf:denotes`` is
    in the data too, and so on); an attribution becomes its perspective's shared node only when its
    values are exactly a perspective's; anything else is kept as it is."""
    quads = list(dict.fromkeys(quads))
    typed: dict = {}
    texts: dict = {}
    triples: dict = {}
    denotes: dict = {}
    derived: dict = {}
    values: dict = {}
    spans: dict = {}
    in_chat: set = set()
    for q in quads:
        g, p = q.graph_name, q.predicate
        if p == A:
            typed.setdefault(q.subject, set()).add(q.object)
        if g == INTERACTIONS_GRAPH and p == VALUE:
            texts[q.subject] = len(q.object.value)
        elif g == INTERACTIONS_GRAPH and p == SUB_EVENT_OF:
            in_chat.add(q.subject)
        elif g == PERSPECTIVES_GRAPH and p == DENOTES:
            denotes[q.subject] = q.object
        elif g == PERSPECTIVES_GRAPH and p == DERIVED_FROM:
            derived[q.subject] = q.object
        elif g == PERSPECTIVES_GRAPH and p == VALUE:
            values.setdefault(q.subject, []).append(q.object)
        elif g == PERSPECTIVES_GRAPH and p in (BEGIN_INDEX, END_INDEX):
            spans.setdefault(q.subject, {})[p] = q.object.value
        elif isinstance(g, NamedNode) and g not in _FIXED_GRAPHS and q.subject != g:
            triples.setdefault(g, (q.subject, q.object))
    # Per-mention attributions whose values are exactly a perspective's become its shared node.
    shared: dict = {}
    for a, vals in values.items():
        if ATTRIBUTION in typed.get(a, ()) and not a.value.startswith(PERSPECTIVE_PREFIX):
            perspective = perspective_of(v.value for v in vals)
            if {v.value for v in perspective_values(perspective)} == {v.value for v in vals}:
                shared[a] = perspective
    out: dict[Quad, None] = {}
    for q in quads:
        g, p, s_, o = q.graph_name, q.predicate, q.subject, q.object
        if p == A and o == EVENT and typed.get(s_, set()) & {UTTERANCE, CHAT, SIGNAL, ASSERTION}:
            continue
        if p == A and o == MENTION and g == PERSPECTIVES_GRAPH and s_ in denotes:
            continue
        if (p == A and o == UTTERANCE and g == INTERACTIONS_GRAPH and s_ in texts and s_ in in_chat
                and typed[s_] <= {UTTERANCE, EVENT}):
            continue  # an utterance is what has a text in a chat (`full_grasp`)
        if g == CLAIMS_GRAPH and ASSERTION in typed.get(s_, ()) and (
                (p == LABEL and o.value == s_.value[len(LW):]) or (p == DENOTED_BY and denotes.get(o) == s_)):
            continue
        if p == CONTAINS_DENOTATION and o in triples.get(denotes.get(s_), ()):
            continue
        if s_ in shared:
            continue  # the attribution's own quads: its shared node's are added below
        if p == HAS_ATTRIBUTION and o in shared:
            for shared_quad in (Quad(s_, HAS_ATTRIBUTION, attribution_iri(shared[o]), g), *attribution_quads(shared[o])):
                out[shared_quad] = None
            continue
        if p in (BEGIN_INDEX, END_INDEX) and derived.get(s_) in texts and spans.get(s_) == {
                BEGIN_INDEX: "0", END_INDEX: str(texts[derived[s_]])}:
            continue  # a span covering its whole utterance
        out[q] = None
    return list(out)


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
