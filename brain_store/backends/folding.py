"""The embedded store's folded layout: the brain's two bookkeeping graphs kept in Oxigraph's default graph.

Oxigraph indexes a quad of a named graph six ways (four terms of 17 bytes each) and a triple of
the default graph three ways (three terms), so a quad of a named graph costs it about 390 bytes on
disk and a default-graph triple about 160. Nine in ten of a brain's quads are the mentions of
``leolaniTalk:Perspectives`` and the utterances and chats of ``leolaniTalk:Interactions``, and
nothing is ever asked of them by their graph's name alone: so an embedded brain keeps those two
graphs' triples in the default graph (7.5 KB a claim becomes about 4.6 on the benchmark's brains;
docs/PERFORMANCE.md). Claims, entities, the ontology and the digests stay in their named graphs.

Everything else sees the GRaSP graphs as they are. Writes move the two graphs' quads into the
default graph (and data that came in the default graph, a Turtle import, into `AWAY`, where no
query of the brain reads it); the brain's fixed queries read the two graphs as the default graph
(`fold_query`); a dump gives each default-graph triple its graph back (`unfold`): a triple is the
Perspectives graph's when its subject is a mention (it denotes something) or an attribution,
and the Interactions graph's otherwise, which is what the brain writes (docs/BRAIN.md).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Iterator

from pyoxigraph import DefaultGraph, NamedNode, Quad, Store

from brain_store.namespaces import GAF, GRASP, INTERACTIONS_GRAPH, LTALK, PERSPECTIVES_GRAPH, RDF

FOLDED = frozenset({INTERACTIONS_GRAPH, PERSPECTIVES_GRAPH})
# Where triples that came in the default graph are kept, out of the brain's reads; a dump gives
# them back to the default graph.
AWAY = NamedNode(LTALK + "DefaultGraphOfImports")

_DENOTES = NamedNode(GAF + "denotes")
_HAS_ATTRIBUTION = NamedNode(GRASP + "hasAttribution")
_ATTRIBUTION = NamedNode(GRASP + "Attribution")
_TYPE = NamedNode(RDF + "type")
_DEFAULT = DefaultGraph()

# "GRAPH leolaniTalk:Perspectives {" or "GRAPH <http://cltl.nl/leolani/talk/Interactions> {":
# the group that follows reads the default graph instead.
_FOLDED_GROUP = re.compile(
    r"\bGRAPH\s+(?:leolaniTalk:(?:Perspectives|Interactions)\b|<"
    + re.escape(LTALK) + r"(?:Perspectives|Interactions)>)\s*(?=\{)")


def fold_graph(graph: NamedNode | DefaultGraph) -> NamedNode | DefaultGraph:
    """Where the folded store keeps (and a pattern reads) the quads of ``graph``."""
    if graph in FOLDED:
        return _DEFAULT
    if graph == _DEFAULT:
        return AWAY
    return graph


def fold_quad(q: Quad) -> Quad:
    """The quad as the folded store keeps it."""
    kept = q.graph_name
    graph = fold_graph(kept)
    return q if graph is kept else Quad(q.subject, q.predicate, q.object, graph)


@functools.lru_cache(maxsize=512)
def fold_query(query: str) -> str:
    """The brain's fixed query, reading the folded graphs from the default graph. Only the fixed
    text is rewritten, before values are bound (`base.bind_values`): no person's words are."""
    if "GRAPH" not in query:
        return query
    return _FOLDED_GROUP.sub("", query)


def unfold(store: Store) -> Iterator[Quad]:
    """Every quad of the folded store, in the graph it was written to."""
    perspective = {q.subject for q in store.quads_for_pattern(None, _DENOTES, None, _DEFAULT)}
    perspective.update(q.object for q in store.quads_for_pattern(None, _HAS_ATTRIBUTION, None, _DEFAULT))
    perspective.update(q.subject for q in store.quads_for_pattern(None, _TYPE, _ATTRIBUTION, _DEFAULT))
    for q in store:
        graph = q.graph_name
        if graph == _DEFAULT:
            yield Quad(q.subject, q.predicate, q.object,
                       PERSPECTIVES_GRAPH if q.subject in perspective else INTERACTIONS_GRAPH)
        elif graph == AWAY:
            yield Quad(q.subject, q.predicate, q.object, _DEFAULT)
        else:
            yield q


def folded(quads: Iterable[Quad]) -> Iterator[Quad]:
    """The quads as the folded store keeps them (for bulk loads)."""
    return (fold_quad(q) for q in quads)
