"""Mention digests: a compact copy of each mention's fields, stored beside its claim.

Answering "what do you know about Bram" lists some fifty claims with every mention of each. Read
from the GRaSP graphs, every mention costs about ten index lookups (its source, attribution values,
utterance, time, text, chat, the source's label), and each lookup into a large on-disk store costs
tens of microseconds: 50 ms for one answer. So each capture also writes one literal per mention,
in the graph ``leolaniTalk:MentionDigests``, holding those fields and the claim's triple as JSON
(``rdf:JSON``), twice: with the claim as subject (``leolaniTalk:mentionDigest``: a claim's mentions
are one lookup) and with the claim's subject as subject (``leolaniTalk:aboutDigest``: everything
said about an entity is one lookup, where the claims' IRIs, being hashed by the store, lie
scattered). The store keeps the literal once; the second quad costs only its index entries.

Digests are derived data, never the record: the GRaSP graphs stay complete on their own, and a
digest repeats what its mention says at capture time. A mention never changes after it is made, so
a digest never goes stale; mentions imported without digests (from another Leolani brain) get them
on import. Only a brain that is its store's sole writer reads them (see `Backend.sole_writer`).
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from typing import NamedTuple
from datetime import datetime

from pyoxigraph import Literal, NamedNode, Quad

from brain_store.namespaces import LI, LTALK, RDF, n
from brain_store.model import MentionInfo, Perspective

DIGESTS_GRAPH = n(LTALK, "MentionDigests")
DIGEST = NamedNode(LTALK + "mentionDigest")
ABOUT = NamedNode(LTALK + "aboutDigest")
JSON = NamedNode(RDF + "JSON")


class Digest(NamedTuple):
    """What one digest says: the claim, its triple with the entities' labels, and the mention."""

    claim: str
    subject_label: str | None
    predicate: str
    obj: str  # an IRI, or a literal's text when `object_is_iri` is false
    object_is_iri: bool
    object_label: str | None
    mention: MentionInfo

    def object_term(self) -> NamedNode | Literal:
        return NamedNode(self.obj) if self.object_is_iri else Literal(self.obj)


def digest_quads(
    claim: NamedNode,
    triple: tuple[NamedNode, NamedNode, object],
    labels: tuple[str | None, str | None],
    mention: NamedNode,
    source: NamedNode,
    source_name: str,
    time: Literal | None,
    values: Iterable[NamedNode],
    text: str | None = None,
    confidence: Literal | None = None,
    chat: int | None = None,
) -> list[Quad]:
    """The two digest quads of one mention. ``labels`` are the subject's and object's labels (an
    entity keeps the label it was first given, so they never change); ``time`` and ``confidence``
    are the literals the mention's own quads hold, so both readings give the same values."""
    subject, predicate, obj = triple
    data = {
        "claim": claim.value,
        "s": subject.value,
        "sl": labels[0],
        "ol": labels[1],
        "p": predicate.value,
        "o": obj.value,
        "o_is_iri": isinstance(obj, NamedNode),
        "m": mention.value,
        "src": source.value,
        "name": source_name,
        "time": time.value if time is not None else None,
        "values": sorted(v.value for v in values),
        "text": text,
        "conf": confidence.value if confidence is not None else None,
        "chat": chat,
    }
    literal = Literal(json.dumps(data, ensure_ascii=False, separators=(",", ":"), sort_keys=True), datatype=JSON)
    return [Quad(claim, DIGEST, literal, DIGESTS_GRAPH), Quad(subject, ABOUT, literal, DIGESTS_GRAPH)]


def read_digest(text: str, fold) -> Digest | None:
    """What a digest says, or None for a digest this version cannot read.

    ``fold`` turns attribution values into a `Perspective` (the brain's own rule, shared with the
    GRaSP reading).
    """
    try:
        data = json.loads(text)
        perspective: Perspective = fold(tuple(data["values"]))
        conf = data.get("conf")
        info = MentionInfo(
            mention=data["m"],
            source=data["name"],
            source_kind="sensor" if data["src"].startswith(LI) else "person",
            time=_time(data.get("time")),
            perspective=perspective,
            utterance=data.get("text"),
            confidence=float(conf) if conf is not None else None,
            chat=data.get("chat"),
        )
        return Digest(data["claim"], data.get("sl"), data["p"], data["o"], data.get("o_is_iri", True), data.get("ol"), info)
    except (ValueError, KeyError, TypeError, AttributeError):
        return None


def _time(value: str | None) -> datetime | None:
    if value is None:
        return None
    try:
        return datetime.fromisoformat(value)
    except ValueError:
        return None
