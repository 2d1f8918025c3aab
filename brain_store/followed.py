"""Reads a remote turn keeps through its own writes, brought up to date from what it wrote.

A remote brain keeps a turn's reads until it writes (`SparqlBackend.one_turn`): a write may change
what was read. For some reads the client knows exactly what its write changed: an entity's types
and whether it is a friend are the ``rdf:type`` quads of the Instances graph, and the write holds
every quad it adds. So, rather than being dropped and asked again after the write (a statement's
phrasing asks whether its object is a friend, and the types of what it names, each a round trip),
these answers are followed: the types the write gives an entity are added to them. A read of
labels is dropped when the write gives one of its entities a label (a first label lands only if
none is there yet: that is for the server to say).

As with every read a turn keeps, what another client writes meanwhile is seen by the next turn.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

from pyoxigraph import Literal, NamedNode, Quad

from brain_store import grasp, people, queries
from brain_store.backends.base import Row, Term

_ONE = Literal("1", datatype=NamedNode("http://www.w3.org/2001/XMLSchema#integer"))


class SubjectRead(NamedTuple):
    """A read of the Instances graph bound to its subjects: what of theirs it reads."""

    subject: str  # the variable bound to the entities read
    type: str | None = None  # the variable of their types (rows with the subject when ``rows_name_it``)
    rows_name_it: bool = False  # whether each row binds the subject too
    friend: str | None = None  # the variable bound to 1 for a friend (``?f a n2mu:friend``)
    labels: bool = False  # whether it reads their labels too
    asks_friend: bool = False  # an ASK: whether the one subject is a friend


# The reads followed, by their query (as asked, before their values are bound).
FOLLOWED: dict[str, SubjectRead] = {
    queries.IS_FRIEND: SubjectRead("f", asks_friend=True),
    queries.ENTITY_CLASSES: SubjectRead("e", type="t"),
    queries.ENTITY_TYPES: SubjectRead("e", type="t", rows_name_it=True),
    queries.ENTITY_FACTS: SubjectRead("e", type="t", rows_name_it=True, labels=True),
    people.FRIEND_AND_LABELS: SubjectRead("f", friend="k", labels=True),
}


def followed(read: SubjectRead, bindings: Mapping[str, Term | Sequence[Term]], answer: object,
             written: Sequence[Quad]) -> object | None:
    """``answer`` (rows, or an ASK's boolean) of ``read`` bound to ``bindings``, as it is once
    ``written`` has landed; None when the write may have changed it in a way not known here.

    Args:
        written: every quad the write adds or may add (its first values too).
    """
    bound = bindings.get(read.subject)
    subjects = set(bound) if isinstance(bound, (list, tuple)) else {bound}
    mine = [q for q in written if q.subject in subjects and q.graph_name == grasp.INSTANCES_GRAPH]
    if read.labels and any(q.predicate == grasp.LABEL for q in mine):
        return None
    types = [q for q in mine if q.predicate == grasp.A]
    if read.asks_friend:
        return bool(answer) or any(q.object == grasp.FRIEND for q in types)
    rows: list[Row] = [dict(r) for r in answer]  # type: ignore[union-attr]
    if read.type is not None:
        held = {(r.get(read.subject), r[read.type]) for r in rows if read.type in r}
        for q in types:
            key = (q.subject if read.rows_name_it else None, q.object)
            if key not in held:
                held.add(key)
                rows.append({read.subject: q.subject, read.type: q.object} if read.rows_name_it else {read.type: q.object})
    if read.friend is not None and not any(read.friend in r for r in rows) and any(q.object == grasp.FRIEND for q in types):
        rows.append({read.friend: _ONE})
    return rows


def attach(backend: object) -> None:
    """Has a backend that keeps a turn's reads (`SparqlBackend.follow`) follow these through its
    writes; other backends keep no reads, and are left as they are."""
    follow = getattr(backend, "follow", None)
    if follow is not None:
        follow({query: _follower(read) for query, read in FOLLOWED.items()})


def _follower(read: SubjectRead):
    return lambda bindings, answer, written: followed(read, bindings, answer, written)
