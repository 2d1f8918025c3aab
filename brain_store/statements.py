"""What people tell the brain: statements as captures, written in one batch, with their thoughts."""

from __future__ import annotations

from collections.abc import Sequence

from pyoxigraph import NamedNode, Quad

from brain_store import grasp, reading, tallies, thinking, thoughts
from brain_store.backends import Backend
from brain_store.labels import add_keeping_first_labels
from brain_store.mentions import Capture, capture_quads, entity_instance
from brain_store.model import Statement, Thoughts
from brain_store.namespaces import INSTANCES_GRAPH, local_name
from brain_store.ontology import Ontology


def statement_quads(
    ontology: Ontology, st: Statement, index: int = 0, with_utterance: bool = True, labels: dict[str, str] | None = None,
) -> tuple[NamedNode, NamedNode, list[Quad]]:
    """The claim and mention of one statement, and the quads it adds.

    Args:
        ontology: the ontology whose domains and ranges imply the entities' classes.
        st: the statement.
        index: the statement's place among the claims of its utterance (their mentions differ).
        with_utterance: write the utterance and the speaker too (only its first claim does).
        labels: the labels of the entities the brain already labelled (see `capture_quads`).
    """
    triple = st.triple
    p = grasp.predicate_iri(triple.predicate)
    info = ontology.predicate(local_name(p.value))
    s, s_quads = entity_instance(ontology, triple.subject, info.domain if info else None)
    o, o_quads = entity_instance(ontology, triple.object, info.range if info else None)
    utterance = grasp.utterance_iri(st.chat, st.turn)
    span = st.span if st.span is not None else (0, len(st.utterance))
    said = []
    if with_utterance:
        said = grasp.person_source_quads(st.source)
        said += grasp.utterance_quads(st.chat, st.turn, st.source, st.time, st.utterance, st.confidence)
    if st.attributed_to:
        # Hearsay: the mention is the reporter's utterance's; its attribution names whose claim it is
        said = [*said, *grasp.person_source_quads(st.attributed_to)]
    mention = grasp.mention_iri(utterance, span, index)
    capture = Capture(
        subject=s, predicate=p, obj=o, entity_quads=s_quads + o_quads, signal=utterance, signal_quads=said,
        mention=mention, source=grasp.friend_iri(st.holder), source_name=st.holder, time=st.time,
        perspective=st.perspective, span=span, confidence=st.confidence if st.confidence < 1.0 else None,
        text=st.utterance, chat=st.chat, reporter=st.source if st.attributed_to else None,
    )
    claim, quads = capture_quads(capture, {} if labels is None else labels)
    return claim, mention, quads


def turn_quads(
    ontology: Ontology, statements: Sequence[Statement], labels: dict[str, str]
) -> list[tuple[NamedNode, NamedNode, list[Quad]]]:
    """The claim, mention and quads of each statement of a turn, each utterance and its speaker
    written once."""
    made = []
    seen_utterances = set()
    for index, st in enumerate(statements):
        key = (st.chat, st.turn)
        made.append(statement_quads(ontology, st, index, key not in seen_utterances, labels))
        seen_utterances.add(key)
    return made


def _claim(st: Statement) -> tuple[NamedNode, NamedNode, NamedNode, NamedNode]:
    """The claim a statement mentions, with its subject, predicate and object (as `statement_quads`
    names them), known before its quads are made."""
    s, o = grasp.entity_iri(st.triple.subject.label), grasp.entity_iri(st.triple.object.label)
    p = grasp.predicate_iri(st.triple.predicate)
    return grasp.claim_iri(s, p, o), s, p, o


def capture_statements(backend: Backend, ontology: Ontology, statements: Sequence[Statement]) -> list[Thoughts]:
    """Stores several claims from one utterance (or turn) in one atomic write, and thinks about each."""
    if not statements:
        return []
    # Each entity's types before the write tell whether it is new; with the types this write
    # adds, they are its classes for the gaps. One lookup for all the entities, with their labels.
    iris = []
    for st in statements:
        iris += [grasp.entity_iri(st.triple.subject.label), grasp.entity_iri(st.triple.object.label)]
        iris += [grasp.friend_iri(st.source), grasp.entity_iri(st.source)]
        if st.attributed_to:
            iris += [grasp.friend_iri(st.attributed_to), grasp.entity_iri(st.attributed_to)]
    types, labels = reading.entity_facts(backend, iris, tallies.reads_ahead(ontology, [_claim(st) for st in statements]))
    novelty = [
        thinking.entity_novelty(types, grasp.entity_iri(st.triple.subject.label), grasp.entity_iri(st.triple.object.label))
        for st in statements
    ]
    labelled = set(labels)  # (before the turn's quads add theirs: the labelled are indexed, `kind_index`)
    made = turn_quads(ontology, statements, labels)
    quads = [q for _, _, batch in made for q in batch]
    add_keeping_first_labels(backend, quads, labelled)
    for q in quads:
        if q.predicate == grasp.A and q.subject in types and q.graph_name == INSTANCES_GRAPH:
            types[q.subject].add(q.object.value)
    return [
        thoughts.think(backend, ontology, st.triple, claim, mention, st.holder, st.perspective, nov, types)
        for st, (claim, mention, _), nov in zip(statements, made, novelty)
    ]
