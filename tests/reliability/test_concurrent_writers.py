"""Eight `leolani chat` processes writing one SPARQL server at once, each its own conversation:
the brain stays consistent and holds every statement (issue 15; docs/PERFORMANCE.md)."""

from __future__ import annotations

import pytest

from tests.reliability import load, servers

WRITERS = 8
TURNS = 6


@pytest.fixture(scope="module", params=["oxigraph", "virtuoso"])
def server(request, tmp_path_factory):
    workdir = tmp_path_factory.mktemp(request.param)
    started = servers.start_oxigraph(workdir) if request.param == "oxigraph" else servers.start_virtuoso(workdir)
    yield started
    started.stop()


def test_eight_writers_leave_a_consistent_brain_with_every_statement(server):
    _, talks = load.run_writers(server.location, WRITERS, TURNS)
    assert load.check(server.location) == []
    assert load.missing_statements(server.location, talks) == []
    from brain_store import open_brain

    with open_brain(server.location, create=False) as brain:
        assert brain.stats().chats == WRITERS  # one chat per arrival: no two writers share one
        assert brain.chats_per_partner() == {t.name: 1 for t in talks}
