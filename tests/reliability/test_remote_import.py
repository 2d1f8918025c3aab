"""A remote import too large for one update: on a server whose Graph Store loads a dataset in one
transaction (Oxigraph server's ``/store``) it is one request, all or nothing, even when the server
is killed in the middle. Elsewhere it goes in chunks, each all or nothing: when the server is
killed in the middle, the importer says exactly how much landed, the brain (restarted on its
database) holds just that and is consistent, and importing again finishes it. (The chunked tests
run on Oxigraph server with its Graph Store hidden, as a server without one.)"""

from __future__ import annotations

import random
import subprocess
import sys
import threading
import time

from pyoxigraph import RdfFormat, serialize

from brain_store import open_brain
from brain_store.backends import sparql
from tests.reliability import load, servers

QUADS = 30_000
CHUNK = 3_000


def _data(tag: str) -> bytes:
    from pyoxigraph import Literal, NamedNode, Quad

    g = NamedNode(f"http://example.org/{tag}")
    quads = [Quad(NamedNode(f"http://example.org/{tag}/s{i}"), NamedNode("http://example.org/p"), Literal(f"v{i}"), g)
             for i in range(QUADS - 1)]
    quads.append(Quad(NamedNode(f"http://example.org/{tag}/s"), NamedNode("http://example.org/p"), Literal("default")))
    return serialize(quads, format=RdfFormat.N_QUADS)


def _count(location: str, tag: str) -> int:
    with open_brain(location, create=False) as brain:
        rows = brain.backend.select(
            f"SELECT (COUNT(*) AS ?n) WHERE {{ {{ GRAPH ?g {{ ?s ?p ?o }} }} UNION {{ ?s ?p ?o }} "
            f"FILTER STRSTARTS(STR(?s), 'http://example.org/{tag}/') }}")
        return int(rows[0]["n"].value)


def test_a_chunked_import_lands_whole(tmp_path, monkeypatch):
    server = servers.start_oxigraph(tmp_path)
    monkeypatch.setattr(sparql, "ATOMIC_LOAD_LIMIT", CHUNK)
    monkeypatch.setattr(sparql, "graph_store_url_for", lambda url: None)
    try:
        with open_brain(server.location) as brain:
            assert brain.import_data(_data("a"), "nquads") == QUADS
        assert _count(server.location, "a") == QUADS
        assert load.check(server.location) == []
    finally:
        server.stop()


_IMPORTER = """
import sys
from brain_store import open_brain
from brain_store.backends import sparql
sparql.ATOMIC_LOAD_LIMIT = int(sys.argv[2])
sparql.graph_store_url_for = lambda url: None  # as a server without a transactional Graph Store
with open_brain(sys.argv[1]) as brain:
    brain.import_data(open(sys.argv[3], "rb").read(), "nquads")
"""


def test_a_server_killed_mid_import_holds_what_the_importer_says_landed_and_a_second_import_finishes(tmp_path):
    import re

    rng = random.Random(7)
    stopped = 0
    for trial in range(3):
        workdir = tmp_path / f"t{trial}"
        server = servers.start_oxigraph(workdir)
        data = workdir / "data.nq"
        data.write_bytes(_data("a"))
        importer = subprocess.Popen([sys.executable, "-c", _IMPORTER, server.location, str(CHUNK), str(data)],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        # Killed once part of the import has landed (then a little later, at random), so the kill
        # falls mid-import however fast the machine is.
        deadline = time.monotonic() + 60
        while importer.poll() is None and time.monotonic() < deadline and _count(server.location, "a") == 0:
            time.sleep(0.02)
        time.sleep(rng.uniform(0.0, 0.3))
        server.kill()
        _, err = importer.communicate(timeout=120)
        server = servers.start_oxigraph(workdir)  # on its database, on a new port
        try:
            held = _count(server.location, "a")
            if importer.returncode == 0:
                assert held == QUADS
            else:
                said = re.search(rb"import stopped: ([\d,]+) of [\d,]+ quads landed, the next ([\d,]+)", err)
                if said is None:  # killed before the import began writing
                    assert b"EndpointError: cannot reach SPARQL endpoint" in err and held == 0, err
                else:
                    stopped += 1
                    landed, next_batch = (int(x.replace(b",", b"")) for x in said.groups())
                    assert held in (landed, landed + next_batch), (held, landed)
            assert load.check(server.location) == []
            with open_brain(server.location) as brain:
                brain.import_data(_data("a"), "nquads")
            assert _count(server.location, "a") == QUADS
        finally:
            server.stop()
    assert stopped  # the kills landed mid-import


def _import_in_background(location: str, data: bytes) -> tuple[threading.Thread, dict]:
    outcome: dict = {}

    def run() -> None:
        try:
            with open_brain(location) as brain:
                outcome["read"] = brain.import_data(data, "nquads")
        except Exception as exc:  # noqa: BLE001 - the test reads it
            outcome["error"] = exc

    thread = threading.Thread(target=run)
    thread.start()
    return thread, outcome


def test_an_import_through_the_graph_store_is_all_or_nothing_when_the_server_is_killed(tmp_path, monkeypatch):
    monkeypatch.setattr(sparql, "ATOMIC_LOAD_LIMIT", CHUNK)
    data = _data("a")
    server = servers.start_oxigraph(tmp_path / "whole")
    try:
        with open_brain(server.location) as brain:
            assert brain.backend._transactional_store() is not None  # the one-request path is the one taken
        start = time.monotonic()
        thread, outcome = _import_in_background(server.location, data)
        thread.join(timeout=300)
        took = time.monotonic() - start
        assert outcome == {"read": QUADS} and _count(server.location, "a") == QUADS
    finally:
        server.stop()
    rng = random.Random(11)
    interrupted = 0
    for trial in range(4):
        workdir = tmp_path / f"t{trial}"
        server = servers.start_oxigraph(workdir)
        thread, outcome = _import_in_background(server.location, data)
        time.sleep(rng.uniform(0.1, 0.9) * took)
        server.kill()
        thread.join(timeout=300)
        server = servers.start_oxigraph(workdir)  # on its database, on a new port
        try:
            held = _count(server.location, "a")
            assert held in (0, QUADS), held  # never part of it
            if "error" in outcome:
                interrupted += 1
                message = str(outcome["error"])
                assert "all 30,000 quads landed or none did" in message or "cannot reach" in message, message
            else:
                assert held == QUADS
            assert load.check(server.location) == []
            with open_brain(server.location) as brain:
                brain.import_data(data, "nquads")
            assert _count(server.location, "a") == QUADS
        finally:
            server.stop()
    assert interrupted  # the kills landed mid-import
