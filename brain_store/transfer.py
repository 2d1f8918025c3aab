"""Moving brains in and out as RDF: the formats, export, and import with the digests it backfills."""

from __future__ import annotations

import re
from pathlib import Path

from pyoxigraph import DefaultGraph, Literal, NamedNode, Quad, RdfFormat, Store, parse, serialize

from brain_store import grasp, ids, queries, reading
from brain_store.backends import Backend, open_backend
from brain_store.digests import DIGESTS_GRAPH, digest_quads, is_digest, read_digest
from brain_store.errors import FormatError
from brain_store.kind_index import KINDS_GRAPH, kind_quads
from brain_store.label_words import WORDS_GRAPH, label_word_quads
from brain_store.labels import LABEL, label_text
from brain_store.literals import check_literals
from brain_store.namespaces import LC, LI, LTALK, PERSPECTIVES_GRAPH, PREFIXES

FORMATS = {
    "trig": RdfFormat.TRIG,
    "nquads": RdfFormat.N_QUADS,
    "turtle": RdfFormat.TURTLE,
    "jsonld": RdfFormat.JSON_LD,
}

_SUFFIXES = {".trig": "trig", ".nq": "nquads", ".nquads": "nquads", ".ttl": "turtle", ".jsonld": "jsonld", ".json": "jsonld"}


def rdf_format(name: str) -> RdfFormat:
    """The RDF format of one of the `FORMATS` names (any case).

    Raises:
        FormatError: no format has that name.
    """
    try:
        return FORMATS[name.lower()]
    except KeyError:
        raise FormatError(f"unknown RDF format {name!r}: use one of {', '.join(FORMATS)}") from None


def format_for_path(path: str) -> str | None:
    """The format a file name implies (``.trig``, ``.nq``, ``.ttl``, ``.jsonld``), or None."""
    return _SUFFIXES.get(Path(path).suffix.lower())


def export(backend: Backend, fmt: str = "trig") -> bytes:
    """The whole store in an RDF format: trig, nquads, jsonld, or turtle (graphs merged).

    Raises:
        FormatError: the format is unknown.
    """
    chosen = rdf_format(fmt)
    # Pure GRaSP: without the digests, the label words and the kinds (caches, rebuilt on import), with what
    # the stored layout leaves implied written out (`grasp.full_grasp`).
    quads = grasp.full_grasp(q for q in parse(backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS)
                             if q.graph_name not in (DIGESTS_GRAPH, WORDS_GRAPH, KINDS_GRAPH))
    if chosen.supports_datasets:
        full = open_backend("memory:")
        try:
            full.add(quads)
            return full.dump(chosen, PREFIXES)
        finally:
            full.close()
    # Turtle has no graphs: the triples of every graph, merged.
    merged = Store()
    merged.extend(Quad(q.subject, q.predicate, q.object, DefaultGraph()) for q in quads)
    return merged.dump(format=chosen, from_graph=DefaultGraph(), prefixes=PREFIXES)


def import_data(backend: Backend, data: bytes, fmt: str = "trig") -> int:
    """Adds RDF data to the store in one write; returns the number of quads read.

    Mentions that come without digests (from another GRaSP brain) get them in the same write.

    Raises:
        FormatError: the format is unknown or the data is not in it.
    """
    chosen = rdf_format(fmt)
    try:
        quads = list(parse(data, format=chosen))
    except (SyntaxError, ValueError) as exc:
        raise FormatError(f"cannot parse {chosen.name} data: {exc}") from exc
    except MemoryError as exc:  # the parser's buffer limit: one term longer than 16 MB
        raise FormatError(f"cannot parse {chosen.name} data: {exc}; nothing was imported") from exc
    check_literals(quads)
    read = len(quads)
    quads = [q for q in quads if q.graph_name != KINDS_GRAPH]  # the brain's own provider says the kinds
    quads, renamed = fresh_legacy_ids(quads, _held(backend, quads))
    # Stored in the brain's layout (an export writes out what it leaves implied: `grasp.full_grasp`);
    # digests of an earlier version's layout are written again in this one.
    quads = grasp.compact_grasp(q for q in quads if q.graph_name != DIGESTS_GRAPH or is_digest(q))
    digests = missing_digests(quads, backend)
    backend.load(serialize(quads + digests + words_of(quads) + kind_quads(quads), format=RdfFormat.N_QUADS),
                 RdfFormat.N_QUADS)
    return read


def words_of(quads: list[Quad]) -> list[Quad]:
    """The label words of the entities these quads label (`label_words`); a quad the brain holds
    already is held once."""
    return [w for q in quads if q.predicate == LABEL and q.graph_name == grasp.INSTANCES_GRAPH
            and isinstance(q.subject, NamedNode) and isinstance(q.object, Literal)
            for w in label_word_quads(q.subject, q.object.value)]


def missing_digests(quads: list[Quad], backend: Backend | None = None) -> list[Quad]:
    """Digests for the mentions among these quads that come without one (data from another GRaSP
    brain, or an export: exports hold none) and that ``backend`` does not hold already, read from
    the quads themselves in a scratch in-memory brain."""
    denoted = {q.subject.value: q.object for q in quads if q.predicate == grasp.DENOTES and q.graph_name == PERSPECTIVES_GRAPH}
    if backend is not None and denoted:
        # A mention the brain holds has its digest, written when it was captured (hers keep the
        # fact as she wrote it, which no graph holds).
        known = [NamedNode(m) for m in denoted]
        for start in range(0, len(known), reading.BATCH):
            for r in backend.select(_HELD_MENTIONS, {"m": known[start:start + reading.BATCH]}):
                denoted.pop(r["m"].value, None)
    if not denoted:
        return []
    for q in quads:
        if is_digest(q) and isinstance(q.object, Literal):
            read = read_digest(q.object.value, grasp.perspective_of, q.predicate.value)
            if read is not None:
                denoted.pop(read.mention.mention, None)
    if not denoted:
        return []
    scratch = open_backend("memory:")
    try:
        scratch.add(quads)
        return digests_of(scratch, denoted)
    finally:
        scratch.close()


def digests_of(scratch: Backend, denoted: dict[str, object]) -> list[Quad]:
    """The digests of these mentions (mention IRI -> the claim it denotes), read from the GRaSP
    graphs of ``scratch`` (a scratch brain of imported data, or the brain itself: `repair`)."""
    claims = list({c.value: c for c in denoted.values() if isinstance(c, NamedNode)}.values())
    triples = {r["claim"].value: (r["s"], r["p"], r["o"]) for r in scratch.select(queries.CLAIM_TRIPLE, {"claim": claims})}
    labels = reading.labels_of(scratch, (t for s, _, o in triples.values() for t in (s, o)))
    digests = []
    for row, _ in reading.by_mention(reading.mention_rows(scratch, claims)):
        if row["m"].value not in denoted or row["claim"].value not in triples:
            continue
        s, _, o = triples[row["claim"].value]
        entity_labels = tuple(labels[t.value].value if t.value in labels else None for t in (s, o))
        digests += digest_quads(
            row["claim"], triples[row["claim"].value], entity_labels, row["m"], row["src"],
            label_text(row["src"], row.get("srcl")), row.get("time"),
            [NamedNode(v) for v in row["vals"].value.split()], row["text"].value if "text" in row else None,
            row.get("conf"), reading.chat_id(row.get("chat")),
        )
    return digests


# The names a brain of an earlier version numbered "last + 1" (chat12, context12) or by the clock
# (front-camera_signal20180512T100000000000-2): unique only within that brain. On import, each
# that the brain already holds gets a fresh minted id, so two such brains never merge their chats,
# utterances or mentions (and a brain exported and imported into an empty one stays the same).
_LEGACY_CHAT = re.compile("^" + re.escape(LTALK) + r"chat(\d+)(?=_|$)")
_LEGACY_CONTEXT = re.compile("^" + re.escape(LC) + r"context(\d+)$")
_LEGACY_SIGNAL = re.compile("^(" + re.escape(LI) + r"[^/_]*_signal)(\d{8}T\d{6,12}(?:-\d+)?)(?=_|$)")
_HELD_MENTIONS = queries.P + "SELECT ?m WHERE { GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?c } }"
_HELD = queries.P + "SELECT ?x WHERE { GRAPH leolaniTalk:Interactions { ?x a ?t } }"


def _held(backend: Backend, quads: list[Quad]) -> set[str]:
    """The legacy-numbered chats and signals of the data that the brain already holds."""
    legacy = list({q.subject.value: q.subject for q in quads if q.predicate == grasp.A and q.graph_name == grasp.INTERACTIONS_GRAPH
                   and isinstance(q.subject, NamedNode)
                   and (_LEGACY_CHAT.fullmatch(q.subject.value) or _LEGACY_SIGNAL.fullmatch(q.subject.value))}.values())
    held = set()
    for start in range(0, len(legacy), reading.BATCH):
        held.update(r["x"].value for r in backend.select(_HELD, {"x": legacy[start:start + reading.BATCH]}))
    return held


def fresh_legacy_ids(quads: list[Quad], held: set[str]) -> tuple[list[Quad], bool]:
    """The quads with each legacy-numbered chat (with its context) and signal in ``held`` (and
    the utterances, mentions and attributions named from them) renamed to a fresh minted id, and
    whether any was. Their digests, which name them inside JSON, are dropped, to be written again.
    """
    if not held:
        return quads, False
    chats = {m.group(1): ids.new_id() for x in held if (m := _LEGACY_CHAT.fullmatch(x)) is not None}
    signals = {x: ids.new_id() for x in held if _LEGACY_SIGNAL.fullmatch(x)}

    def fresh(term):
        if not isinstance(term, NamedNode):
            return term
        value = term.value
        if (m := _LEGACY_CHAT.match(value)) is not None and m.group(1) in chats:
            return NamedNode(f"{LTALK}chat{chats[m.group(1)]}{value[m.end():]}")
        if (m := _LEGACY_CONTEXT.match(value)) is not None and m.group(1) in chats:
            return NamedNode(f"{LC}context{chats[m.group(1)]}")
        if (m := _LEGACY_SIGNAL.match(value)) is not None and m.group(0) in signals:
            return NamedNode(f"{m.group(1)}{signals[m.group(0)]}{value[m.end():]}")
        return term

    renamed = [Quad(fresh(q.subject), q.predicate, fresh(q.object), fresh(q.graph_name)) for q in quads]
    return [q for q in renamed if q.graph_name != DIGESTS_GRAPH], True
