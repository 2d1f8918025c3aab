"""A remote brain's tallies when clients write at the same moment (`brain_store.stored_tallies`):
`oxigraph serve` evaluates an update on a snapshot, so two writers that change a tally at once
both read its old value. Each such tally is counted again when next read, never kept wrong; and
a write whose trust changes were read before another client's write forgets them."""

from __future__ import annotations

import threading
from datetime import datetime, timezone

import pytest

from brain_store import Entity, Statement, Triple, open_brain, people, queries, thoughts
from tests.reliability import load, servers
from tests.reliability.test_remote_tallies import kept

WRITERS = 8
SAID = 8


@pytest.fixture(params=["oxigraph", "virtuoso"])
def server(request, tmp_path):
    """Each kind of server these tallies are kept on: a real one, fresh for each test."""
    started = servers.start_oxigraph(tmp_path) if request.param == "oxigraph" else servers.start_virtuoso(tmp_path)
    yield started
    started.stop()


def said(name: str, chat: str, turn: int, predicate: str, obj: str) -> Statement:
    return Statement(Triple(Entity("Bram", ("person",)), predicate, Entity(obj)), name, chat, turn,
                     datetime.now(timezone.utc), f"Bram {predicate} {obj}")


def write_at_once(location: str) -> None:
    """``WRITERS`` clients, each its own connection, start a chat at the same moment and say
    ``SAID`` things of Bram, half of them what the others say too."""
    start, failures = threading.Barrier(WRITERS), []

    def writer(i: int) -> None:
        try:
            name = load.NAMES[i]
            with open_brain(location, create=False) as brain:
                start.wait()
                chat = brain.start_chat(name, datetime.now(timezone.utc))
                for k in range(SAID):
                    thing = load.THINGS[k if k % 2 else (k + i) % len(load.THINGS)]
                    with brain.turn():
                        brain.capture_statement(said(name, chat, k + 1, "like", thing))
                with brain.turn():
                    brain.capture_statement(said(name, chat, SAID + 1, "live-in", ("Paris", "Rome")[i % 2]))
        except Exception as exc:  # reported below, in the test's thread
            failures.append(repr(exc))

    threads = [threading.Thread(target=writer, args=(i,)) for i in range(WRITERS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures, failures


def test_tallies_are_right_after_writers_that_write_at_the_same_moment(server):
    with open_brain(server.location) as brain:
        brain.reset()  # every tally known from the start
    for _ in range(2):  # the second round starts from what the first left
        write_at_once(server.location)
        with open_brain(server.location, create=False) as brain:
            claims = brain.backend.select(queries.CLAIM_COUNT)[0]["n"].value
            assert brain.claim_count() == int(claims)  # she knows no facts of herself here
            assert brain.partner_count() == WRITERS
            assert kept(brain, "claims") == [claims] and kept(brain, "partners") == [str(WRITERS)]
            assert sorted(brain._recent_partners(16)) == sorted(load.NAMES[:WRITERS])
            for name in load.NAMES[:WRITERS]:
                recount = thoughts.trust_tally_of(brain.backend, brain.ontology, name)
                assert brain.tallies.trust_tally(name, lambda: recount) == recount, name
                assert recount.corroborated >= SAID // 2  # what every other writer said too


class WritesBetween:
    """A client's tally watcher that, once it has read what its write changes and before the write
    is sent, lets another client write: the moment two racing clients meet."""

    def __init__(self, watcher, meanwhile) -> None:
        self.watcher, self.meanwhile = watcher, meanwhile

    def operations(self, quads):
        operations = self.watcher.operations(quads)
        meanwhile, self.meanwhile = self.meanwhile, None
        if meanwhile is not None:
            meanwhile()
        return operations

    def __getattr__(self, name: str):
        return getattr(self.watcher, name)


def test_trust_changes_read_before_another_clients_write_are_not_kept(server):
    with open_brain(server.location) as brain:
        brain.reset()
    with open_brain(server.location, create=False) as ann, open_brain(server.location, create=False) as bob:
        now = datetime.now(timezone.utc)
        ann_chat, bob_chat = ann.start_chat("Ann", now), bob.start_chat("Bob", now)
        # Bob says what Ann says, after Ann's client read the claim's mentions, before it writes.
        ann.backend.watch(WritesBetween(ann.backend.watcher,
                                        lambda: bob.capture_statement(said("Bob", bob_chat, 1, "like", "tea"))))
        with ann.turn():
            ann.capture_statement(said("Ann", ann_chat, 1, "like", "tea"))
    with open_brain(server.location, create=False) as brain:
        for name in ("Ann", "Bob"):
            recount = thoughts.trust_tally_of(brain.backend, brain.ontology, name)
            assert recount.corroborated == 1  # each said what the other said
            assert brain.tallies.trust_tally(name, lambda: recount) == recount, name
        assert brain.partner_count() == people.partner_count(brain.backend) == 2
