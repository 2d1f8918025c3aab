"""rdflib's Memory store as a brain backend, kept to compare against Oxigraph (see bench/).

rdflib is an optional dependency (extra ``rdflib``): the registry imports this module only when a
location asks for this backend, and says so when rdflib is missing. Terms cross between pyoxigraph and rdflib
through their N-Triples forms' parts, never through query text.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import rdflib
from pyoxigraph import BlankNode, DefaultGraph, Literal, NamedNode, Quad, RdfFormat, Store, parse

from brain_store.backends.base import Row, Term, _prefix_arg, bind_values, first_per_key
from brain_store.errors import FormatError


def _to_rdflib(term):
    if isinstance(term, NamedNode):
        return rdflib.URIRef(term.value)
    if isinstance(term, BlankNode):
        return rdflib.BNode(term.value)
    if isinstance(term, Literal):
        if term.language:
            return rdflib.Literal(term.value, lang=term.language)
        return rdflib.Literal(term.value, datatype=rdflib.URIRef(term.datatype.value))
    raise TypeError(f"unsupported term {term!r}")


def _from_rdflib(term):
    if isinstance(term, rdflib.URIRef):
        return NamedNode(str(term))
    if isinstance(term, rdflib.BNode):
        return BlankNode(str(term))
    if isinstance(term, rdflib.Literal):
        if term.language:
            return Literal(str(term), language=term.language)
        datatype = term.datatype or rdflib.XSD.string
        return Literal(str(term), datatype=NamedNode(str(datatype)))
    raise TypeError(f"unsupported term {term!r}")


class RdflibBackend:
    def __init__(self):
        self.dataset = rdflib.Dataset(store="Memory", default_union=False)
        self.name = "rdflib"
        self.location = "rdflib:"
        self.sole_writer = True

    def _graph(self, graph_name):
        if isinstance(graph_name, DefaultGraph):
            return self.dataset.default_graph
        return self.dataset.graph(_to_rdflib(graph_name))

    def add(self, quads: Sequence[Quad], first_values: Sequence[Quad] = ()) -> None:
        if first_values:
            # One process holds this store: nothing can change between this look and the write.
            quads = [*quads, *(q for q in first_per_key(first_values) if next(self._graph(q.graph_name).triples(
                (_to_rdflib(q.subject), _to_rdflib(q.predicate), None)), None) is None)]
        # Converted first, so a term rdflib cannot take fails the batch before anything is added.
        converted = [
            (_to_rdflib(q.subject), _to_rdflib(q.predicate), _to_rdflib(q.object), self._graph(q.graph_name))
            for q in quads
        ]
        self.dataset.addN(converted)

    def select(self, query: str, bindings: Mapping[str, Term] | None = None) -> list[Row]:
        result = self.dataset.query(bind_values(query, bindings))
        names = [str(v) for v in result.vars]
        rows = []
        for solution in result:
            row = {}
            for name, value in zip(names, solution):
                if value is not None:
                    row[name] = _from_rdflib(value)
            rows.append(row)
        return rows

    def ask(self, query: str, bindings: Mapping[str, Term] | None = None) -> bool:
        return bool(self.dataset.query(bind_values(query, bindings)).askAnswer)

    def _quads(self) -> list[Quad]:
        out = []
        for s, p, o, g in self.dataset.quads((None, None, None, None)):
            graph = DefaultGraph() if g is None or g == rdflib.graph.DATASET_DEFAULT_GRAPH_ID else _from_rdflib(g)
            out.append(Quad(_from_rdflib(s), _from_rdflib(p), _from_rdflib(o), graph))
        return out

    def dump(self, fmt: RdfFormat, prefixes: dict[str, str] | None = None) -> bytes:
        local = Store()
        local.extend(self._quads())
        return local.dump(format=fmt, **_prefix_arg(fmt, prefixes))

    def load(self, data: bytes, fmt: RdfFormat) -> int:
        try:
            quads = list(parse(data, format=fmt))
        except (SyntaxError, ValueError) as exc:
            raise FormatError(f"cannot parse {fmt.name} data: {exc}") from exc
        self.add(quads)
        return len(quads)

    def clear(self) -> None:
        for context in list(self.dataset.graphs()):
            self.dataset.remove_graph(context)
        self.dataset.default_graph.remove((None, None, None))

    def count(self) -> int:
        return sum(1 for _ in self.dataset.quads((None, None, None, None)))

    def close(self) -> None:
        pass


def open_rdflib(location: str, create: bool = True) -> RdflibBackend:
    return RdflibBackend()
