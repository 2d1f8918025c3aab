"""Rebuilding the mention digests, the label words and the kind index from the GRaSP graphs: all
are caches, and this is how `leolani brain check --repair` refills them.

A mention without a digest is read from the graphs only when none of its claim's mentions has one
(`reading.mentions`), so a claim whose digests lack a mention would be answered without it: the
repair writes the digest of every mention that has none, read from the graphs as an import does
(`transfer.missing_digests`), in one write. A digest that names no mention the brain holds is
left: readers key digests by mention, and it answers nothing but its own mention.
"""

from __future__ import annotations

from pyoxigraph import Literal, NamedNode, Quad

from brain_store import grasp, queries, transfer
from brain_store.backends import Backend
from brain_store.digests import mention_of
from brain_store import kind_index
from brain_store.label_words import label_word_quads

_ALL_DIGESTS = queries.P + "SELECT ?d WHERE { GRAPH leolaniTalk:MentionDigests { ?s ?claim ?d } }"
_ALL_LABELS = queries.P + "SELECT ?e ?l WHERE { GRAPH leolaniWorld:Instances { ?e rdfs:label ?l } }"
_ALL_WORDS = queries.P + "SELECT ?w ?e WHERE { GRAPH leolaniTalk:LabelWords { ?w leolaniTalk:names ?e } }"
_ALL_NAMED = queries.P + """SELECT ?e ?t WHERE { VALUES ?t { n2mu:person n2mu:robot }
    GRAPH leolaniWorld:Instances { ?e a ?t } }"""
_ALL_KINDS = queries.P + "SELECT ?k ?e WHERE { GRAPH leolaniTalk:Kinds { ?k leolaniTalk:includes ?e } }"
_ALL_MENTIONS = queries.P + "SELECT ?m ?claim WHERE { GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?claim } }"


def missing(backend: Backend) -> dict[str, NamedNode]:
    """The mentions without a readable digest (mention IRI -> its claim)."""
    digested = {mention_of(row["d"].value) for row in backend.select(_ALL_DIGESTS)}  # None: unreadable
    return {r["m"].value: r["claim"] for r in backend.select(_ALL_MENTIONS) if r["m"].value not in digested}


def repair_digests(backend: Backend) -> int:
    """Writes the digest of every mention that has none, in one write; returns how many. Only a
    brain that is its store's sole writer reads (and so keeps) digests: elsewhere, none."""
    if not backend.sole_writer:
        return 0
    lacking = missing(backend)
    if not lacking:
        return 0
    quads = transfer.digests_of(backend, lacking)
    backend.add(quads)
    return len(quads)


def repair_label_words(backend: Backend) -> int:
    """Writes the label words (`brain_store.label_words`) that the brain's entities lack (data
    of an earlier version, or a store written by other means), in one write; returns how many."""
    held = {(r["w"].value, r["e"].value) for r in backend.select(_ALL_WORDS)}
    quads = [q for r in backend.select(_ALL_LABELS) if isinstance(r["e"], NamedNode) and isinstance(r["l"], Literal)
             for q in label_word_quads(r["e"], r["l"].value) if (q.subject.value, q.object.value) not in held]
    if quads:
        backend.add(quads)
    return len(quads)


def repair_kinds(backend: Backend) -> int | None:
    """Writes the kind index quads (`brain_store.kind_index`) that the brain's entities lack, by
    the installed provider, and marks the index as that provider's, in one write; returns how many
    quads, None when no provider is installed. (Entries another provider wrote are left: a
    question's own rule still decides what each claim found answers.)"""
    made = kind_index.provider()
    if made is None:
        return None
    held = {(r["k"].value, r["e"].value) for r in backend.select(_ALL_KINDS)}
    typed = [Quad(r["e"], kind_index.A, r["t"], grasp.INSTANCES_GRAPH) for r in backend.select(_ALL_NAMED)]
    labels = [Quad(r["e"], kind_index.LABEL, r["l"], grasp.INSTANCES_GRAPH) for r in backend.select(_ALL_LABELS)
              if isinstance(r["e"], NamedNode) and isinstance(r["l"], Literal)]
    quads = [q for q in kind_index.kind_quads(typed + labels) if (q.subject.value, q.object.value) not in held]
    backend.add(quads + [kind_index.marker_quad(made.name)])
    return len(quads)
