"""A remote brain's turn (`SparqlBackend.one_turn`, issue 16 point 5): a first value's tidy-up goes
with the turn's next write, or unwaited at its end, and racing writers still leave a new entity one
label; an unwaited answer is read before the connection's next request, across a server restart."""

from __future__ import annotations

import threading

from pyoxigraph import Literal, NamedNode, Quad

from brain_store import grasp, open_brain
from brain_store.namespaces import INSTANCES_GRAPH
from tests.reliability import requests_made, servers

WRITERS = 4
ROUNDS = 12


def _labels(brain, iri: NamedNode) -> list[str]:
    rows = brain.backend.select(f"SELECT ?l WHERE {{ GRAPH {INSTANCES_GRAPH} {{ ?e {grasp.LABEL} ?l }} }}", {"e": iri})
    return sorted(r["l"].value for r in rows)


def _label(entity: NamedNode, text: str) -> Quad:
    return Quad(entity, grasp.LABEL, Literal(text), INSTANCES_GRAPH)


def test_a_turns_tidy_up_goes_with_its_next_write_and_unwaited_at_its_end(server, monkeypatch):
    e1, e2 = NamedNode("http://cltl.nl/leolani/world/probe1"), NamedNode("http://cltl.nl/leolani/world/probe2")
    with open_brain(server.location) as brain:
        brain.reset()
        made = requests_made.record(monkeypatch)
        with brain.turn():
            brain.backend.add([], first_values=[_label(e1, "One")])
            brain.backend.add([], first_values=[_label(e2, "Two")])
            assert requests_made.kinds(made) == [("update", True), ("update", True)]  # the first tidy-up went with the second write
        assert requests_made.kinds(made)[-1] == ("update", False)  # the second's, at the turn's end, unwaited
        assert _labels(brain, e1) == ["One"] and _labels(brain, e2) == ["Two"]  # its answer read first
        assert requests_made.kinds(made)[-1] == ("query", True)
        # Outside a turn, a write waits for its tidy-up, as before.
        del made[:]
        brain.backend.add([], first_values=[_label(NamedNode("http://cltl.nl/leolani/world/probe3"), "Three")])
        assert requests_made.kinds(made) == [("update", True), ("update", True)]


def test_racing_writers_in_turns_leave_a_new_entity_one_label(server):
    brains = [open_brain(server.location) for _ in range(WRITERS)]
    barrier = threading.Barrier(WRITERS)
    failures: list[BaseException] = []

    def write(w: int) -> None:
        try:
            for r in range(ROUNDS):
                entity = NamedNode(f"http://cltl.nl/leolani/world/raced{r}")
                barrier.wait(timeout=60)
                with brains[w].turn():  # each turn gives two new entities their first labels
                    brains[w].backend.add([], first_values=[_label(entity, f"label {w}")])
                    brains[w].backend.add([], first_values=[_label(NamedNode(entity.value + "b"), f"label {w}")])
        except BaseException as exc:  # noqa: BLE001 - reported by the test thread
            failures.append(exc)
            barrier.abort()

    threads = [threading.Thread(target=write, args=(w,)) for w in range(WRITERS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    try:
        assert not failures, failures
    finally:
        for b in brains:
            b.close()  # reads every unwaited answer
    with open_brain(server.location, create=False) as brain:
        for r in range(ROUNDS):
            for suffix in ("", "b"):
                labels = _labels(brain, NamedNode(f"http://cltl.nl/leolani/world/raced{r}{suffix}"))
                assert len(labels) == 1 and labels[0] in {f"label {w}" for w in range(WRITERS)}, (r, labels)


def test_an_unwaited_tidy_up_is_sent_again_after_a_server_restart(tmp_path):
    workdir = tmp_path / "restarted"
    first = servers.start_oxigraph(workdir)
    port = int(first.location.rsplit(":", 1)[1].split("/")[0])
    brain = open_brain(first.location)
    again = None
    try:
        brain.reset()
        entity = NamedNode("http://cltl.nl/leolani/world/restart-probe")
        with brain.turn():
            brain.backend.add([], first_values=[_label(entity, "Kept")])
        first.stop()  # its answer, or the request itself, lost with the server
        again = servers.start_oxigraph(workdir, port)
        assert _labels(brain, entity) == ["Kept"]
    finally:
        brain.close()
        if again is not None:
            again.stop()


def test_closing_a_brain_whose_server_is_gone_does_not_fail(tmp_path):
    """A turn's tidy-up left unwaited when the server went away is lost, not an error at close."""
    gone = servers.start_oxigraph(tmp_path / "gone")
    brain = open_brain(gone.location)
    brain.reset()
    with brain.turn():
        brain.backend.add([], first_values=[_label(NamedNode("http://cltl.nl/leolani/world/gone-probe"), "Gone")])
        brain.backend.add([], first_values=[_label(NamedNode("http://cltl.nl/leolani/world/gone-probe2"), "Gone")])
        gone.stop()
    brain.close()
