"""Mention digests: a compact copy of each mention's fields, stored beside its claim.

Answering "what do you know about Bram" lists some fifty claims with every mention of each. Read
from the GRaSP graphs, every mention costs about ten index lookups (its source, attribution values,
utterance, time, text, chat, the source's label), and each lookup into a large on-disk store costs
tens of microseconds: 50 ms for one answer. So each capture also writes one literal per mention,
in the graph ``leolaniTalk:MentionDigests``, holding those fields and the claim's triple as JSON
(``rdf:JSON``), in **one quad**: the claim's subject as subject and the claim itself as predicate,
``leolaniWorld:bram leolaniWorld:bram_like_cats "{…}"``. The store indexes every quad by each of
its terms, so both readings are one range scan of one index: a claim's mentions (predicate bound)
and everything said about an entity (subject bound), where the claims' own IRIs, hashed by the
store, lie scattered. (Before, each digest was two quads, under the claim and under the subject;
`upgrade` rewrites such a brain once, when it is opened.)

Digests are derived data, never the record: the GRaSP graphs stay complete on their own, a digest
repeats what its mention says at capture time, and exports leave them out. A mention never
changes after it is made, so a digest never goes stale (which one literal a claim, rewritten on
each new mention, could: two writers adding mentions at once); mentions imported without digests
(from another GRaSP brain, or any export) get them on import. Only a brain that is its store's
sole writer reads them (see `Backend.sole_writer`).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable
from typing import NamedTuple
from datetime import datetime

from pyoxigraph import Literal, NamedNode, Quad

from brain_store.namespaces import GRASPE, GRASPF, GRASPS, LC, LF, LI, LTALK, LW, N2MU, RDF, SEM, n, source_kind
from brain_store.backends import Backend
from brain_store.model import MentionInfo

DIGESTS_GRAPH = n(LTALK, "MentionDigests")
JSON = NamedNode(RDF + "JSON")
# The layout of earlier versions: each digest twice, under the claim and under its subject.
LEGACY_DIGEST = NamedNode(LTALK + "mentionDigest")
LEGACY_ABOUT = NamedNode(LTALK + "aboutDigest")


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
    """The digest quad of one mention (its claim's subject, the claim, the JSON). ``labels`` are the subject's and object's labels (an
    entity keeps the label it was first given, so they never change); ``time`` and ``confidence``
    are the literals the mention's own quads hold, so both readings give the same values."""
    subject, predicate, obj = triple
    data: dict[str, object] = {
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
    return [Quad(subject, claim, literal, DIGESTS_GRAPH)]


def is_digest(quad: Quad) -> bool:
    return quad.graph_name == DIGESTS_GRAPH and quad.predicate not in (LEGACY_DIGEST, LEGACY_ABOUT)


def read_digest(text: str, fold, claim: str) -> Digest | None:
    """What a digest of this claim (its quad's predicate) says, or None for a digest this version
    cannot read.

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
        if "c" in data and _long(data["c"]) != claim:  # an upgraded earlier digest names its claim
            return None
        return Digest(claim, data.get("sl"), _long(data["p"]), obj, is_iri, data.get("ol"), info)
    except (ValueError, KeyError, TypeError, AttributeError):
        return None


def mention_of(text: str) -> str | None:
    """The IRI of the mention a digest is of, or None for a digest this version cannot read."""
    try:
        return _long(json.loads(text)["m"])
    except (ValueError, KeyError, TypeError, AttributeError):
        return None


def _time(value: str | None) -> datetime | None:
    if value is None:
        return None
    try:
        return datetime.fromisoformat(value)
    except ValueError:
        return None


_HAS_LEGACY = ("ASK { GRAPH <%s> { ?c <%s> ?d } }" % (DIGESTS_GRAPH.value, LEGACY_DIGEST.value))
# The earlier layout's two quads of a digest share its literal: one quad of the new layout each,
# a batch at a time (one transaction each, so a million-claim brain's upgrade is bounded in memory;
# an interrupted upgrade goes on at the next open). Then what had no pair (unreadable) goes.
_UPGRADE_BATCH = ("DELETE { GRAPH <{g}> { ?c <{d}> ?j . ?s <{a}> ?j } } INSERT { GRAPH <{g}> { ?s ?c ?j } } "
                  "WHERE { { SELECT ?c ?s ?j WHERE { GRAPH <{g}> { ?c <{d}> ?j . ?s <{a}> ?j } } LIMIT 100000 } }")
_UPGRADE_REST = "DELETE WHERE { GRAPH <{g}> { ?c <{d}> ?j } } ; DELETE WHERE { GRAPH <{g}> { ?s <{a}> ?j } }"
_HAS_PAIR = "ASK { GRAPH <{g}> { ?c <{d}> ?j . ?s <{a}> ?j } }"
_UPGRADE_BATCH, _UPGRADE_REST, _HAS_PAIR = (
    q.replace("{g}", DIGESTS_GRAPH.value).replace("{d}", LEGACY_DIGEST.value).replace("{a}", LEGACY_ABOUT.value)
    for q in (_UPGRADE_BATCH, _UPGRADE_REST, _HAS_PAIR))


def upgrade(backend: Backend, say: Callable[[str], None]) -> bool:
    """Rewrites the digests of a brain of an earlier version (two quads each) in this layout (one),
    in updates of the store, telling ``say`` first; returns whether there were any.

    Only an embedded or in-memory Oxigraph store is upgraded (SPARQL updates on the store): the
    only backends that keep a brain across versions and read digests (a remote store's are never
    read). The upgrade runs when the brain is opened, before anything is written, so no claim has
    digests of both layouts (which would hide its older mentions)."""
    store = getattr(backend, "store", None)
    if not backend.sole_writer or store is None or not hasattr(store, "update") or not backend.ask(_HAS_LEGACY):
        return False
    say(f"upgrading the mention digests of brain {backend.location} to one quad a mention (once)")
    while backend.ask(_HAS_PAIR):
        store.update(_UPGRADE_BATCH)
    store.update(_UPGRADE_REST)
    return True
