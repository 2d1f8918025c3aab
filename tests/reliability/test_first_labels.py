"""An entity's first label without a read before the write (issue 15): writers that give one new
entity different labels at the same moment, on one `oxigraph serve`, leave it one label, which
every client reads, and a consistent brain.

Oxigraph server evaluates an update on a snapshot, so a FILTER NOT EXISTS alone lets racing
writers both pass (measured: 8 threads gave 300 new entities 327 labels); the tidy-up
update after it (`keep_least_values`) is what this test can catch failing.
"""

from __future__ import annotations

import threading
from datetime import datetime, timedelta

import pytest
from pyoxigraph import Literal, NamedNode, Quad

from brain_store import grasp, open_brain
from brain_store.model import Entity, Statement, Triple
from brain_store.namespaces import INSTANCES_GRAPH
from tests.reliability import load, servers

WRITERS = 8
ROUNDS = 25
PEOPLE = ("Ann", "Bob", "Cleo", "Dan", "Eve", "Finn", "Gus", "Hana")


def _variant(text: str, writer: int) -> str:
    """One spelling of ``text`` per writer, all the same entity (the same case-folded form)."""
    words = text.split()
    return " ".join(w.upper() if (writer >> k) & 1 else w.lower() for k, w in enumerate(words))


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    started = servers.start_oxigraph(tmp_path_factory.mktemp("first-labels"))
    yield started
    started.stop()


def _labels(brain, iri: NamedNode) -> list[str]:
    query = f"SELECT ?l WHERE {{ GRAPH {INSTANCES_GRAPH} {{ ?e {grasp.LABEL} ?l }} }}"
    rows = brain.backend.select(query, {"e": iri})
    return sorted(r["l"].value for r in rows)


def test_racing_writers_leave_a_new_entity_one_label(server):
    brains = [open_brain(server.location) for _ in range(WRITERS)]
    start = datetime(2026, 1, 1, 10, 0)
    chats = [b.start_chat(name, start) for b, name in zip(brains, PEOPLE)]
    barrier = threading.Barrier(WRITERS)
    failures: list[BaseException] = []

    def write(w: int) -> None:
        try:
            for r in range(ROUNDS):
                place = _variant(f"blue harbour town {r}", w)
                st = Statement(Triple(Entity(PEOPLE[w]), "like", Entity(place)), PEOPLE[w], chats[w], r + 1,
                               start + timedelta(seconds=r), f"I like {place}")
                barrier.wait(timeout=60)  # every writer gives round r's new entity its label at once
                brains[w].capture_statement(st)
        except BaseException as exc:  # noqa: BLE001 - reported by the test thread
            failures.append(exc)
            barrier.abort()

    threads = [threading.Thread(target=write, args=(w,)) for w in range(WRITERS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert not failures, failures
    try:
        for r in range(ROUNDS):
            given = {_variant(f"blue harbour town {r}", w) for w in range(WRITERS)}
            iri = grasp.entity_iri(f"blue harbour town {r}")
            labels = _labels(brains[0], iri)
            assert len(labels) == 1 and labels[0] in given, (r, labels)
            assert {b.entity_label(f"blue harbour town {r}") for b in brains} == set(labels)
        assert load.check(server.location) == []
    finally:
        for b in brains:
            b.close()


def test_a_first_value_is_written_once_and_never_replaced(server):
    with open_brain(server.location) as brain:
        backend = brain.backend
        e = NamedNode("http://cltl.nl/leolani/world/first-value-probe")
        first, second = (Quad(e, grasp.LABEL, Literal(text), INSTANCES_GRAPH) for text in ("Zed", "Abe"))
        backend.add([], first_values=[first, second])  # within one write: the first one given
        assert _labels(brain, e) == ["Zed"]
        backend.add([], first_values=[second])  # later, a labelled entity keeps its label
        assert _labels(brain, e) == ["Zed"]
