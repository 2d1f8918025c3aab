"""The interface every brain backend keeps, and what the backends share: binding values into the
brain's fixed queries, and writing in batches."""

from __future__ import annotations

import functools
import itertools
import re
from collections.abc import Iterable, Mapping, Sequence
from typing import Protocol, runtime_checkable

from pyoxigraph import Quad, RdfFormat

Term = object  # a pyoxigraph NamedNode, BlankNode or Literal
Row = dict[str, object]


@runtime_checkable
class Backend(Protocol):
    """A quad store the brain reads with SPARQL and writes in atomic batches.

    Queries are fixed SPARQL text from this package; values from people only ever travel in
    ``bindings`` (pyoxigraph terms), which each backend binds without pasting text into syntax.
    """

    name: str
    location: str
    # True when no other process can write to the store (it is locked, or lives in this process):
    # then data the brain derives and stores beside the record (mention digests) is never stale.
    sole_writer: bool

    def add(self, quads: Sequence[Quad], first_values: Sequence[Quad] = ()) -> None:
        """Adds all the quads or, on any failure, none of them.

        ``first_values`` (quads in named graphs) are written in the same write, each only if its
        subject has no value yet for its predicate in its graph: an entity keeps its first label
        without the writer reading the store first (see `brain_store.labels`). Where two writers
        race to give the first value, the least in code-point order is the one kept.
        """

    def select(self, query: str, bindings: Mapping[str, Term] | None = None) -> list[Row]:
        """Runs a SELECT; each row maps variable names to terms (unbound ones are absent)."""

    def ask(self, query: str, bindings: Mapping[str, Term] | None = None) -> bool:
        """Runs an ASK."""

    def dump(self, fmt: RdfFormat, prefixes: dict[str, str] | None = None) -> bytes:
        """Serialises the whole dataset (every graph) in a dataset format."""

    def load(self, data: bytes, fmt: RdfFormat) -> int:
        """Adds the parsed data atomically and returns how many quads it read."""

    def clear(self) -> None:
        """Removes every quad."""

    def count(self) -> int:
        """The number of quads held."""

    def close(self) -> None:
        """Releases the store (and its lock, for an on-disk one)."""


_OUTER_GROUP = re.compile(r"\b(?:WHERE|ASK)\s*\{", re.IGNORECASE)


@functools.lru_cache(maxsize=256)
def _outer_group_end(query: str) -> int:
    """Where the outer group of a query opens (-1: nowhere). The queries are a fixed few, and the
    search through their prefixes costs more than a small query's evaluation."""
    opening = _OUTER_GROUP.search(query)
    return opening.end() if opening is not None else -1


def bind_values(query: str, bindings: Mapping[str, Term | Sequence[Term]] | None) -> str:
    """Appends a VALUES clause: how every backend binds values into the brain's fixed queries.

    Terms are written by pyoxigraph's N-Triples serialisation (``str(term)``), which escapes every
    character that could end a literal or an IRI: a label never becomes syntax. A list of terms for
    one variable gives one row per term (and the product, for several lists).
    """
    if not bindings:
        return query
    names = list(bindings)
    columns = [v if isinstance(v, (list, tuple)) else [v] for v in bindings.values()]
    rows = [" ".join(str(t) for t in row) for row in itertools.product(*columns)]
    head = " ".join(f"?{k}" for k in names)
    body = " ".join(f"({r})" for r in rows)
    values = f"VALUES ({head}) {{ {body} }}"
    # First inside the outer group: Oxigraph (and most engines) then start from the bound values
    # instead of joining them after evaluating the whole pattern.
    end = _outer_group_end(query)
    if end < 0:
        return f"{query}\n{values}"
    return f"{query[:end]}\n    {values}\n{query[end:]}"


def select_all(backend: Backend, reads: Sequence[tuple[str, Mapping[str, Term] | None]]) -> list[list[Row]]:
    """The rows of several independent SELECTs, in order: in one request to a backend that can
    (``select_many``: a remote store, where each request is a round trip), else one by one."""
    many = getattr(backend, "select_many", None)
    if many is not None:
        return many(reads)
    return [backend.select(query, bindings) for query, bindings in reads]


def chunked(quads: Iterable[Quad], size: int) -> Iterable[list[Quad]]:
    """The quads in lists of ``size`` (the last one shorter), for stores that limit a write."""
    batch: list[Quad] = []
    for q in quads:
        batch.append(q)
        if len(batch) >= size:
            yield batch
            batch = []
    if batch:
        yield batch


def first_per_key(quads: Iterable[Quad]) -> list[Quad]:
    """The first of the quads for each (graph, subject, predicate), in their order: the value a
    first-value write gives (see `Backend.add`)."""
    seen, kept = set(), []
    for q in quads:
        key = (q.graph_name, q.subject, q.predicate)
        if key not in seen:
            seen.add(key)
            kept.append(q)
    return kept


def _prefix_arg(fmt: RdfFormat, prefixes: dict[str, str] | None) -> dict:
    # Only the Turtle family writes prefixed names; the line formats have no prefixes.
    if prefixes and fmt in (RdfFormat.TRIG, RdfFormat.TURTLE):
        return {"prefixes": prefixes}
    return {}
