"""Mention digests: a compact copy of each mention's fields, stored beside its claim.

Answering "what do you know about Bram" lists some fifty claims with every mention of each. Read
from the GRaSP graphs, every mention costs about ten index lookups (its source, attribution values,
utterance, time, text, chat, the source's label), and each lookup into a large on-disk store costs
tens of microseconds: 50 ms for one answer. So each capture also writes one literal per mention,
in the graph ``leolaniTalk:MentionDigests`` and with the claim as subject, holding those fields as
JSON (``rdf:JSON``): a claim's mentions are then one lookup.

Digests are derived data, never the record: the GRaSP graphs stay complete on their own, and a
digest repeats what its mention says at capture time. A mention never changes after it is made, so
a digest never goes stale; mentions imported without digests (from another Leolani brain) get them
on import. Only a brain that is its store's sole writer reads them (see `Backend.sole_writer`).
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from datetime import datetime

from pyoxigraph import Literal, NamedNode, Quad

from brain_store.namespaces import LI, LTALK, RDF, n
from brain_store.model import MentionInfo, Perspective

DIGESTS_GRAPH = n(LTALK, "MentionDigests")
DIGEST = NamedNode(LTALK + "mentionDigest")
JSON = NamedNode(RDF + "JSON")


def digest_quad(
    claim: NamedNode,
    mention: NamedNode,
    source: NamedNode,
    source_name: str,
    time: Literal | None,
    values: Iterable[NamedNode],
    text: str | None = None,
    confidence: Literal | None = None,
    chat: int | None = None,
) -> Quad:
    """The digest of one mention. ``time`` and ``confidence`` are the literals the mention's own
    quads hold, so both readings give the same values."""
    data = {
        "m": mention.value,
        "src": source.value,
        "name": source_name,
        "time": time.value if time is not None else None,
        "values": sorted(v.value for v in values),
        "text": text,
        "conf": confidence.value if confidence is not None else None,
        "chat": chat,
    }
    text_json = json.dumps(data, ensure_ascii=False, separators=(",", ":"), sort_keys=True)
    return Quad(claim, DIGEST, Literal(text_json, datatype=JSON), DIGESTS_GRAPH)


def read_digest(text: str, fold) -> MentionInfo | None:
    """The mention a digest describes, or None for a digest this version cannot read.

    ``fold`` turns attribution values into a `Perspective` (the brain's own rule, shared with the
    GRaSP reading).
    """
    try:
        data = json.loads(text)
        perspective: Perspective = fold(data["values"])
        when = data.get("time")
        conf = data.get("conf")
        return MentionInfo(
            mention=data["m"],
            source=data["name"],
            source_kind="sensor" if data["src"].startswith(LI) else "person",
            time=_time(when),
            perspective=perspective,
            utterance=data.get("text"),
            confidence=float(conf) if conf is not None else None,
            chat=data.get("chat"),
        )
    except (ValueError, KeyError, TypeError, AttributeError):
        return None


def _time(value: str | None) -> datetime | None:
    if value is None:
        return None
    try:
        return datetime.fromisoformat(value)
    except ValueError:
        return None
