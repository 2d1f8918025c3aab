"""The one writer of mentions: every capture, said or sensed, becomes the same quads.

A person's statement and a sensor's observation differ in where the mention comes from (an
utterance in a chat, or a sensor's signal) and in how sure the source is; both are a `Capture`,
and `capture_quads` writes any of them: the entities, the utterance or signal with its source, the
claim, the mention with its attribution, and the mention's digests (`brain_store.digests`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime

from pyoxigraph import NamedNode, Quad

from brain_store import grasp
from brain_store.digests import digest_quads
from brain_store.model import Entity, Perspective
from brain_store.namespaces import INSTANCES_GRAPH
from brain_store.ontology import Ontology


@dataclass(frozen=True)
class Capture:
    """One mention of a claim, as any capture makes it.

    Args:
        subject: the claim's subject.
        predicate: the claim's predicate.
        obj: the claim's object.
        entity_quads: the subject's and object's instance quads.
        signal: the utterance or sensor signal the mention is derived from.
        signal_quads: the signal's quads and its source's, or none when an earlier capture of the
            same write gave them (several claims of one utterance).
        mention: the mention's IRI.
        source: the person or sensor the mention is attributed to.
        source_name: the source's name as given, shown unless the source already has a label.
        time: when it was said or sensed (None: timeless, her own facts).
        perspective: the source's stance.
        span: the characters of the utterance the mention covers (None for a signal).
        confidence: the recogniser's or detector's confidence (None: certain, not recorded).
        text: the utterance's text (None for a signal).
        chat: the chat's id (None for a signal).
        reporter: hearsay: the person whose utterance reported the source's claim (the signal's
            actor); None when the source said it themselves.
    """

    subject: NamedNode
    predicate: NamedNode
    obj: NamedNode
    entity_quads: Sequence[Quad]
    signal: NamedNode
    signal_quads: Sequence[Quad]
    mention: NamedNode
    source: NamedNode
    source_name: str
    time: datetime | None
    perspective: Perspective
    span: tuple[int, int] | None = None
    confidence: float | None = None
    text: str | None = None
    chat: str | None = None
    reporter: str | None = None


def capture_quads(capture: Capture, labels: dict[str, str]) -> tuple[NamedNode, list[Quad]]:
    """The claim a capture mentions, and every quad the capture adds.

    Args:
        capture: the mention to write.
        labels: the labels of the entities the brain already labelled, by IRI: an entity keeps
            the label it was first given, so no second one is written, and the digests name it by
            that label. The labels this capture gives are added to it.
    """
    c = capture
    claim = grasp.claim_iri(c.subject, c.predicate, c.obj)
    quads = [*c.entity_quads, *c.signal_quads]
    quads += grasp.claim_quads(claim, c.subject, c.predicate, c.obj)
    quads += grasp.mention_quads(
        c.mention, claim, c.signal, c.source, c.perspective, c.span, c.confidence,
        len(c.text) if c.text is not None else None,
    )
    quads = keep_first_labels(quads, labels)
    quads += digest_quads(
        claim, (c.subject, c.predicate, c.obj), (labels.get(c.subject.value), labels.get(c.obj.value)), c.mention,
        c.source, labels.get(c.source.value, c.source_name), grasp.time_literal(c.time) if c.time is not None else None,
        grasp.perspective_values(c.perspective), c.text,
        grasp.decimal_literal(c.confidence) if c.confidence is not None else None,
        str(c.chat) if c.chat is not None else None, c.reporter,
    )
    return claim, quads


def keep_first_labels(quads: list[Quad], labels: dict[str, str]) -> list[Quad]:
    """The quads without a second label for an entity: those in ``labels`` (already labelled)
    lose theirs, and the first label of each other one is added to ``labels``.

    Leaving out the labels the brain was read to hold saves writing them, never changes what is
    written: the write gives every label as a first value (`labels.add_keeping_first_labels`),
    which a labelled entity ignores, and a label is never removed (but the greater of two that
    racing writers gave). Whether an entity is labelled is decided by that write, not this read."""
    kept = []
    for q in quads:
        if q.predicate == grasp.LABEL and q.graph_name == INSTANCES_GRAPH:
            if q.subject.value in labels:
                continue
            labels[q.subject.value] = q.object.value
        kept.append(q)
    return kept


def entity_instance(ontology: Ontology, entity: Entity, implied: str | None) -> tuple[NamedNode, list[Quad]]:
    """An entity's IRI and instance quads, with the classes it has or ``implied`` suggests."""
    iri = grasp.entity_iri(entity.label)
    classes = grasp.entity_classes(entity, implied, ontology.is_class)
    return iri, grasp.instance_quads(iri, entity.label, classes)
