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

from brain_store.namespaces import GRASPE, GRASPF, GRASPS, LC, LF, LI, LTALK, LW, N2MU, RDF, SEM, n, source_kind
from brain_store.model import MentionInfo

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


# IRIs in a digest are written short, ``w:bram`` for ``leolaniWorld:bram`` (a digest is read
# ninety times for one broad answer: half the text is half the reading); others as ``<IRI>``.
_SHORT = {"w": LW, "t": LTALK, "f": LF, "i": LI, "n": N2MU, "c": LC, "sem": SEM, "gf": GRASPF, "gs": GRASPS, "ge": GRASPE}
_BY_LENGTH = sorted(_SHORT.items(), key=lambda item: -len(item[1]))


def _short(iri: str) -> str:
    for prefix, namespace in _BY_LENGTH:
        if iri.startswith(namespace):
            return f"{prefix}:{iri[len(namespace):]}"
    return f"<{iri}>"


def _long(text: str) -> str:
    if text.startswith("<"):
        return text[1:-1]
    prefix, _, local = text.partition(":")
    return _SHORT[prefix] + local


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
    chat: str | None = None,
    reporter: str | None = None,
) -> list[Quad]:
    """The two digest quads of one mention. ``labels`` are the subject's and object's labels (an
    entity keeps the label it was first given, so they never change); ``time`` and ``confidence``
    are the literals the mention's own quads hold, so both readings give the same values."""
    subject, predicate, obj = triple
    data: dict[str, object] = {
        "c": _short(claim.value),
        "p": _short(predicate.value),
        "o": _short(obj.value) if isinstance(obj, NamedNode) else None,
        "m": _short(mention.value),
        "src": _short(source.value),
        "n": source_name,
        "v": " ".join(sorted(_short(v.value) for v in values)),
    }
    # "o" is the object's IRI, "ot" a literal object's text; "sl" and "ol" the entities' labels.
    optional = {"ot": obj.value if not isinstance(obj, NamedNode) else None, "sl": labels[0], "ol": labels[1],
                "t": time.value if time is not None else None, "x": text,
                "cf": confidence.value if confidence is not None else None, "ch": chat, "r": reporter}
    data.update((k, v) for k, v in optional.items() if v is not None)
    literal = Literal(json.dumps(data, ensure_ascii=False, separators=(",", ":"), sort_keys=True), datatype=JSON)
    return [Quad(claim, DIGEST, literal, DIGESTS_GRAPH), Quad(subject, ABOUT, literal, DIGESTS_GRAPH)]


def read_digest(text: str, fold) -> Digest | None:
    """What a digest says, or None for a digest this version cannot read.

    ``fold`` turns attribution values (a tuple of IRIs) into a `Perspective` (the brain's own
    rule, shared with the GRaSP reading).
    """
    try:
        data = json.loads(text)
        conf = data.get("cf")
        src = _long(data["src"])
        info = MentionInfo(
            mention=_long(data["m"]),
            source=data["n"],
            source_kind=source_kind(src),
            time=_time(data.get("t")),
            perspective=fold(tuple(_long(v) for v in data["v"].split())),
            utterance=data.get("x"),
            confidence=float(conf) if conf is not None else None,
            chat=str(data["ch"]) if data.get("ch") is not None else None,  # a legacy digest's is a number
            reporter=data.get("r"),
        )
        is_iri = data["o"] is not None
        obj = _long(data["o"]) if is_iri else data["ot"]
        return Digest(_long(data["c"]), data.get("sl"), _long(data["p"]), obj, is_iri, data.get("ol"), info)
    except (ValueError, KeyError, TypeError, AttributeError):
        return None


def _time(value: str | None) -> datetime | None:
    if value is None:
        return None
    try:
        return datetime.fromisoformat(value)
    except ValueError:
        return None
