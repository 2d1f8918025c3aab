"""A remote import too large for one update goes in chunks, each all or nothing: when the server
is killed in the middle, the importer says exactly how much landed, the brain (restarted on its
database) holds just that and is consistent, and importing again finishes it."""

from __future__ import annotations

import random
import subprocess
import sys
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
