"""The plain-store floor: what the store alone costs for the shapes of work a turn does.

A figure of the product means little on a shared machine unless the store's own cost is measured
beside it, in the same run, on the same brain: `Floor` runs the brain's query shapes (the same
SPARQL text, bound to random people and things of a `bench/build_brain.py` brain) straight on the
pyoxigraph `Store` under the brain, consuming every solution but doing nothing with it, and writes
GRaSP-shaped captures of ten quads in one transaction. The benchmarks interleave one floor sample
with each sample of the product and print each figure with its ratio to the floor.

Floor writes use their own IRIs (``urn:floor:``), so the product never reads them: no floor claim
has a subject, predicate or object the product's questions bind.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable, Mapping

from pyoxigraph import Literal, NamedNode, Quad, Store

from brain_store import queries
from brain_store.backends import folding
from brain_store.backends.base import bind_values
from brain_store.namespaces import GAF, GRASP, GRASPF, LTALK, LW, N2MU, PROV, RDF, SEM, XSD

CLAIMS = NamedNode(LW + "Claims")
PERSPECTIVES = NamedNode(LTALK + "Perspectives")
INTERACTIONS = NamedNode(LTALK + "Interactions")
INSTANCES = NamedNode(LW + "Instances")


def _bind(query: str, bindings: Mapping[str, object]) -> str:
    # The brain's own binder: plain text, a VALUES clause first in the outer group.
    return bind_values(query, bindings)


def _run(store: Store, query: str, bindings: Mapping[str, object]) -> None:
    result = store.query(_bind(query, bindings))
    if isinstance(result, bool) or type(result).__name__ == "QueryBoolean":
        bool(result)
        return
    names = [v.value for v in result.variables]
    for solution in result:  # decode every term, as any reader of the answer must
        for name in names:
            solution[name]


class _FoldedStore:
    """A store in the embedded brain's folded layout (`brain_store.backends.folding`), as the
    brain's backend reads and writes it: the floor works on the same indexes as the product."""

    def __init__(self, store: Store):
        self.store = store

    def query(self, text: str):
        # The floor binds only its own IRIs, so the bound text may be folded whole.
        return self.store.query(folding.fold_query(text))

    def extend(self, quads) -> None:
        self.store.extend(folding.folded(quads))


class Floor:
    """The store's floor on one brain of ``people`` people and ``things`` things (``folded``: the
    store is in the embedded brain's folded layout, `OxigraphBackend.folded`)."""

    def __init__(self, store: Store, people: int, things: int, seed: int = 5, folded: bool = False):
        self.store = _FoldedStore(store) if folded else store
        self.people = people
        self.things = things
        self.rng = random.Random(seed)
        self.made = 0

    def _person(self) -> NamedNode:
        return NamedNode(f"{LW}person{self.rng.randrange(self.people)}")

    def _thing(self) -> NamedNode:
        return NamedNode(f"{LW}thing{self.rng.randrange(self.things)}")

    def _some_claim(self) -> NamedNode:
        """A claim of the brain: where some person is from (built for every person)."""
        rows = self.store.query(_bind(queries.MATCHING_CLAIMS, {"s": self._person(), "p": NamedNode(N2MU + "be-from")}))
        for row in rows:
            return row["claim"]
        return NamedNode(f"{LW}none")

    def write(self) -> None:
        """One claim with one mention, GRaSP-shaped (ten quads), in one transaction."""
        self.made += 1
        i = self.made
        claim, mention, attribution, signal = (NamedNode(f"urn:floor:{kind}{i}") for kind in "cmas")
        s, o = NamedNode(f"urn:floor:s{i}"), NamedNode(f"urn:floor:o{i}")
        self.store.extend([
            Quad(s, NamedNode(N2MU + "like"), o, claim),
            Quad(claim, NamedNode(RDF + "type"), NamedNode(GAF + "Assertion"), CLAIMS),
            Quad(mention, NamedNode(GAF + "denotes"), claim, PERSPECTIVES),
            Quad(mention, NamedNode(GRASP + "wasAttributedTo"), NamedNode("urn:floor:source"), PERSPECTIVES),
            Quad(mention, NamedNode(GRASP + "hasAttribution"), attribution, PERSPECTIVES),
            Quad(attribution, NamedNode(RDF + "value"), NamedNode(GRASPF + "POSITIVE"), PERSPECTIVES),
            Quad(mention, NamedNode(PROV + "wasDerivedFrom"), signal, PERSPECTIVES),
            Quad(signal, NamedNode(SEM + "hasTimeStamp"), Literal("2019-01-01T00:00:00", datatype=NamedNode(XSD + "dateTime")), INTERACTIONS),
            Quad(signal, NamedNode(RDF + "value"), Literal(f"floor {i}"), INTERACTIONS),
            Quad(signal, NamedNode(SEM + "subEventOf"), NamedNode("urn:floor:chat"), INTERACTIONS),
        ])

    def capture(self) -> None:
        """A capture and its thoughts' reads: the write, the claim's mentions, the subject's values
        of a one-valued predicate, the count and a few of the others sharing predicate and object,
        the subject's known predicates (gaps), the entities' types and labels."""
        s, claim = self._person(), self._some_claim()
        be_from = NamedNode(N2MU + "be-from")
        country = NamedNode(f"{LW}country{self.rng.randrange(60)}")
        self.write()
        _run(self.store, queries.ENTITY_FACTS, {"e": s})
        _run(self.store, queries.DIGESTS_OF_CLAIM, {"claim": claim})
        _run(self.store, queries.MATCHING_CLAIMS, {"s": s, "p": be_from})
        _run(self.store, queries.OVERLAP_COUNT, {"s": s, "p": be_from, "o": country})
        _run(self.store, queries.OVERLAPPING_CLAIMS, {"s": s, "p": be_from, "o": country})
        _run(self.store, queries.SUBJECT_PREDICATES, {"e": s, "p": NamedNode(N2MU + "live-in")})

    def question(self, kind: str) -> None:
        """One question of ``kind`` (as `bench_brain.py` asks them): the claims, then their digests."""
        if kind == "s":  # what do you know about X: every digest about X
            _run(self.store, queries.DIGESTS_ABOUT, {"s": self._person()})
            return
        if kind == "s_p":
            bound = {"s": self._person(), "p": NamedNode(N2MU + "be-from")}
        else:
            bound = {"p": NamedNode(N2MU + "like"), "o": self._thing()}
        claims = [row["claim"] for row in self.store.query(_bind(queries.MATCHING_CLAIMS, bound))]
        for claim in claims:
            _run(self.store, queries.DIGESTS_OF_CLAIM, {"claim": claim})

    def turn(self) -> None:
        """A dialogue turn's store work: five bound reads (is the speaker a friend, the entity's
        types and labels, the claims of a subject and predicate, one claim's mentions, the
        subject's known predicates) and a capture's write."""
        s = self._person()
        _run(self.store, queries.IS_FRIEND, {"f": NamedNode(f"http://cltl.nl/leolani/friends/person{self.rng.randrange(self.people)}")})
        _run(self.store, queries.ENTITY_FACTS, {"e": s})
        _run(self.store, queries.MATCHING_CLAIMS, {"s": s, "p": NamedNode(N2MU + "be-from")})
        _run(self.store, queries.DIGESTS_OF_CLAIM, {"claim": self._some_claim()})
        _run(self.store, queries.SUBJECT_PREDICATES, {"e": s, "p": NamedNode(N2MU + "work-as")})
        self.write()


def timed(action: Callable[[], object]) -> float:
    """The wall time of one call, in seconds."""
    start = time.perf_counter()
    action()
    return time.perf_counter() - start


def load() -> str:
    """The machine's load average (1, 5, 15 minutes), as the reports print it."""
    import os

    return " ".join(f"{x:.2f}" for x in os.getloadavg())
