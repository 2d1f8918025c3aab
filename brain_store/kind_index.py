"""The kinds of the brain's entities, kept so that a question naming a kind ("Who likes birds?")
reads the claims of the entities of that kind, not every word the kind has (WordNet files some
8,500 nouns under "animal") nor every claim of the predicate.

A cache like the label words (`brain_store.label_words`): kept in its own graph,
``leolaniTalk:Kinds``, written in the same write as an entity's label, left out of exports,
written on import, and rebuilt from the instances by ``brain check --repair``. One quad per kind
of an entity, ``leolaniTalk:kind-n01503061 leolaniTalk:includes leolaniWorld:heron``: the kind is
the subject, so no read of an entity's own triples (``?e ?p ?o``) meets it, and its predicate is
no claim's.

The store knows no language: what kinds a label names is a provider's, found by the entry point
group ``leolani.kinds`` (this project's is WordNet's, `leolani_cli.dialogue.matching.label_kinds`):
a callable from a label to its kinds' keys. The graph records which provider made it
(``leolaniTalk:Kinds leolaniTalk:madeBy "wordnet-3.0"``), written when a brain is created and by
the repair: an index of another provider, or of a brain from before the index, is not read
(`indexed`), and a question falls back to the kind's words.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable, Sequence
from functools import lru_cache
from typing import NamedTuple

from pyoxigraph import Literal, NamedNode, Quad

from brain_store.namespaces import INSTANCES_GRAPH, LTALK, LW, N2MU, RDF, RDFS, slug

KINDS_GRAPH = NamedNode(LTALK + "Kinds")
INCLUDES = NamedNode(LTALK + "includes")
MADE_BY = NamedNode(LTALK + "madeBy")
ENTRY_POINT_GROUP = "leolani.kinds"
_KIND = LTALK + "kind-"
LABEL = NamedNode(RDFS + "label")
A = NamedNode(RDF + "type")
# A name is no noun: a person called Rose is no flower, the robot no kind of anything.
_NAMED = frozenset({NamedNode(N2MU + "person"), NamedNode(N2MU + "robot")})


class Provider(NamedTuple):
    """What says the kinds of a label: its name (recorded in the brain) and the callable."""

    name: str
    kinds: Callable[[str], Iterable[str]]


@lru_cache(maxsize=1)
def provider() -> Provider | None:
    """The installed provider (the first entry point of ``leolani.kinds`` by name), loaded once;
    None when none is installed or it cannot be loaded (then no index is written or read)."""
    from importlib.metadata import entry_points  # (20 ms to import: only a brain that writes or asks needs it)

    for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        try:
            return Provider(ep.name, ep.load())
        except (ImportError, AttributeError):
            continue
    return None


def kind_iri(key: str) -> NamedNode:
    """The node standing for one kind."""
    return NamedNode(_KIND + slug(key))


def marker_quad(name: str) -> Quad:
    """The quad saying which provider made the brain's index."""
    return Quad(KINDS_GRAPH, MADE_BY, Literal(name), KINDS_GRAPH)


def kind_quads(quads: Sequence[Quad], labelled: Collection[str] = ()) -> list[Quad]:
    """The index quads of the entities these quads label (an entity of the world, not a source,
    and not a person the same quads type so), by the installed provider; none without one, and
    none for the ``labelled`` (IRIs of entities the brain holds already, indexed then)."""
    found = provider()
    if found is None:
        return []
    named = {q.subject for q in quads if q.predicate == A and q.object in _NAMED}
    out: dict[Quad, None] = {}
    for q in quads:
        if (q.predicate == LABEL and q.graph_name == INSTANCES_GRAPH and isinstance(q.object, Literal)
                and q.subject.value.startswith(LW) and q.subject not in named and q.subject.value not in labelled):
            for key in found.kinds(q.object.value):
                out[Quad(kind_iri(key), INCLUDES, q.subject, KINDS_GRAPH)] = None
    return list(out)


def made_by_query() -> str:
    return f"SELECT ?n WHERE {{ GRAPH <{KINDS_GRAPH.value}> {{ <{KINDS_GRAPH.value}> <{MADE_BY.value}> ?n }} }}"


def claims_query(keys: Iterable[str], predicates: Iterable[NamedNode], count: bool = False) -> str:
    """A SELECT of the claims (``?claim ?s ?p ?o``) with one of these predicates whose object is
    of one of these kinds, in the store's order; with ``count``, of how many (``?n``). Terms are
    written as N-Triples, which escapes what could end an IRI."""
    kinds = " ".join(str(kind_iri(k)) for k in sorted(set(keys)))
    # The predicates as a filter: as values, each would be looked up with each object.
    preds = ", ".join(str(p) for p in predicates)
    body = (f"VALUES ?k {{ {kinds} }} GRAPH <{KINDS_GRAPH.value}> {{ ?k <{INCLUDES.value}> ?o }} "
            f"GRAPH ?claim {{ ?s ?p ?o }} FILTER(?p IN ({preds}))")
    if count:
        return f"SELECT (COUNT(DISTINCT ?claim) AS ?n) WHERE {{ {body} }}"
    return f"SELECT DISTINCT ?claim ?s ?p ?o WHERE {{ {body} }}"
