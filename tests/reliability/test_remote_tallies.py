"""A remote brain's tallies, kept on the server (`brain_store.stored_tallies`, issue 16 point 5):
right after concurrent writers that say the same claims, repaired by `leolani brain check`, never
in an export; and a remote brain answers a conversation as an embedded one does."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from brain_store import open_brain, people, queries, selfknowledge, stored_tallies, thoughts
from tests.reliability import load, servers

ROOT = Path(__file__).resolve().parents[2]
WRITERS = 6
SHARED = ("cats", "tea", "snow")  # said of Bram by every writer: one claim each, counted once


def kept(brain, name: str) -> list[str]:
    """The values the server holds for one tally (more than one: broken)."""
    rows = brain.backend.select(queries.P + f"SELECT ?v WHERE {{ GRAPH {stored_tallies.G} {{ "
                                f"{stored_tallies.node(name)} {stored_tallies.VALUE} ?v }} }}")
    return sorted(r["v"].value for r in rows)


def counted(brain, query: str) -> str:
    return brain.backend.select(query)[0]["n"].value


def test_tallies_are_right_after_concurrent_writers_saying_the_same_claims(server):
    with open_brain(server.location) as brain:
        brain.reset()  # a fresh brain: every tally known from the start
    talks = [load.Conversation(load.NAMES[i], (f"I like {load.THINGS[i]}", *(f"Bram likes {t}" for t in SHARED),
                                                f"Bram lives in {('Paris', 'Rome')[i % 2]}"))
             for i in range(WRITERS)]
    processes = [load.start_writer(server.location, t) for t in talks]
    for p, t in zip(processes, talks):
        _, err = p.communicate(t.transcript(), timeout=300)
        assert p.returncode == 0, err
    with open_brain(server.location, create=False) as brain:
        claims = counted(brain, queries.CLAIM_COUNT)
        assert int(claims) >= WRITERS + len(SHARED) + 2  # each own like, the shared ones, two homes
        # What she answers is what the claims say (a tally two writers changed at once is counted
        # again when read), and then the server keeps that, once.
        assert brain.claim_count() == int(claims) - selfknowledge.self_counts(brain.backend)[0]
        assert brain.partner_count() == WRITERS
        assert kept(brain, "claims") == [claims]
        assert kept(brain, "partners") == [counted(brain, people.PARTNER_COUNT)] == [str(WRITERS)]
        # The last partners are the writers, each once; trust as counted from the claims.
        recent = brain._recent_partners(16)
        assert sorted(recent) == sorted(t.name for t in talks)
        for talk in talks:
            recount = thoughts.trust_tally_of(brain.backend, brain.ontology, talk.name)
            assert brain.tallies.trust_tally(talk.name, lambda: recount) == recount, talk.name
            assert recount.corroborated >= len(SHARED)  # every other writer said the same of Bram


def test_a_wrong_or_missing_tally_is_repaired_by_brain_check(server):
    talk = load.conversation(0, 3)
    with open_brain(server.location) as brain:
        brain.reset()
    process = load.start_writer(server.location, talk)
    _, err = process.communicate(talk.transcript(), timeout=120)
    assert process.returncode == 0, err
    with open_brain(server.location, create=False) as brain:
        right = counted(brain, queries.CLAIM_COUNT)
        g, value = stored_tallies.G, stored_tallies.VALUE
        # One tally lost, another doubled with a wrong value, as a crashed or foreign writer leaves them.
        brain.backend.update(f"DELETE WHERE {{ GRAPH {g} {{ {stored_tallies.node('claims')} {value} ?v }} }} ; "
                             f"INSERT DATA {{ GRAPH {g} {{ {stored_tallies.node('partners')} {value} 41 }} }}")
        assert kept(brain, "claims") == [] and kept(brain, "partners") == ["1", "41"]
    done = subprocess.run([load.LEOLANI, "brain", "check", "--brain", server.location], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "repaired tally of claims: missing → " + right in done.stdout
    assert "repaired tally of partners: 1, 41 → 1" in done.stdout
    assert done.stdout.rstrip().endswith(": consistent")
    with open_brain(server.location, create=False) as brain:
        assert kept(brain, "claims") == [right] and kept(brain, "partners") == ["1"]
        assert brain.partner_count() == 1
    again = subprocess.run([load.LEOLANI, "brain", "check", "--brain", server.location], capture_output=True, text=True)
    assert again.stdout == f"{server.location}: consistent\n"  # nothing left to repair
    # A source's trust tally given a field twice is broken: forgotten, then counted when asked.
    with open_brain(server.location, create=False) as brain:
        tally = brain.tallies.trust_tally(talk.name, lambda: None)
        brain.backend.update(f"INSERT DATA {{ GRAPH {g} {{ {stored_tallies.source_node(talk.name.casefold())} "
                             f"{stored_tallies.FIELDS[0]} 99 }} }}")
    done = subprocess.run([load.LEOLANI, "brain", "check", "--brain", server.location], capture_output=True, text=True)
    assert "repaired trust tallies: broken, forgotten" in done.stdout
    with open_brain(server.location, create=False) as brain:
        assert brain.tallies.trust_tally(talk.name, lambda: thoughts.trust_tally_of(brain.backend, brain.ontology, talk.name)) == tally


def test_tallies_are_never_exported_nor_counted_as_quads(server):
    talk = load.conversation(1, 2)
    with open_brain(server.location) as brain:
        brain.reset()
    process = load.start_writer(server.location, talk)
    process.communicate(talk.transcript(), timeout=120)
    with open_brain(server.location, create=False) as brain:
        assert kept(brain, "claims") != []  # they are on the server
        for fmt in ("trig", "nquads"):
            assert stored_tallies.NS.encode() not in brain.export(fmt)
        every = int(brain.backend.select("SELECT (COUNT(*) AS ?n) WHERE { { GRAPH ?g { ?s ?p ?o } } UNION { ?s ?p ?o } }")[0]["n"].value)
        in_tallies = int(brain.backend.select(f"SELECT (COUNT(*) AS ?n) WHERE {{ GRAPH {stored_tallies.G} {{ ?s ?p ?o }} }}")[0]["n"].value)
        assert in_tallies > 0 and brain.stats().triples == every - in_tallies


def test_a_remote_brain_answers_every_transcript_as_an_embedded_one(server, tmp_path):
    from leolani_cli.dialogue.replay import run_transcript
    from leolani_cli.dialogue.transcript import read_transcript

    said = {}
    for kind, location in (("embedded", str(tmp_path / "embedded")), ("remote", server.location)):
        with open_brain(location) as brain:
            if kind == "remote":
                brain.reset()
            # All the transcripts on one brain, one after another: later ones meet what earlier
            # ones left (counts, partners, trust), as a long-lived brain does.
            said[kind] = [[line for block in run_transcript(read_transcript(path), brain=brain).blocks for line in block.said]
                          for path in sorted((ROOT / "transcripts").glob("*.txt"))]
    assert said["remote"] == said["embedded"]


def test_a_mention_another_client_wrote_without_digests_is_read_from_the_graphs(server):
    """A remote brain reads its mention digests only when they are of every mention the store
    holds: a client that writes plain GRaSP (no digests) is not missed."""
    from brain_store import Entity, Perspective, Statement, Triple
    from brain_store.backends.sparql import SparqlBackend, insert_data, update_url_for
    from brain_store.digests import DIGESTS_GRAPH
    from tests.brain.helpers import at

    def statement(source: str, second: int) -> Statement:
        return Statement(Triple(Entity("Ann"), "like", Entity("cats")), source=source, chat="c1", turn=second,
                         time=at(second), utterance="Ann likes cats", perspective=Perspective())

    with open_brain(server.location) as brain:
        brain.reset()
        brain.capture_statement(statement("Ann", 1))
        claim, _, quads = brain.statement_quads(statement("Bob", 2))
        plain = [q for q in quads if q.graph_name != DIGESTS_GRAPH]
        assert len(plain) < len(quads)  # the brain's own write has digests; the other client's has none
        foreign = SparqlBackend(server.location, update_url_for(server.location))
        foreign.update(insert_data(plain))
        foreign.close()
        with brain.turn():
            found = brain.answer("Ann", "like", "cats")
        assert sorted(m.source for a in found for m in a.mentions) == ["Ann", "Bob"]
        assert sorted(m.source for m in brain.mentions_of(claim.value)) == ["Ann", "Bob"]


def test_a_kept_connection_the_server_closed_is_opened_again(tmp_path):
    """The backend keeps one connection alive; a server restarted between two requests (its end of
    the connection gone) is asked again on a new one, and a server that is down is still one clear
    error."""
    from brain_store import EndpointError

    workdir = tmp_path / "restarted"
    first = servers.start_oxigraph(workdir)
    port = int(first.location.rsplit(":", 1)[1].split("/")[0])
    brain = open_brain(first.location)
    try:
        brain.reset()
        brain.add_friend("Ann")
        assert brain.is_friend("Ann")
        first.stop()
        with pytest.raises(EndpointError, match="cannot reach SPARQL endpoint"):
            brain.is_friend("Ann")
        again = servers.start_oxigraph(workdir, port)
        try:
            assert brain.is_friend("Ann") and brain.friends() == ["Ann"]
            again.stop()
            again = servers.start_oxigraph(workdir, port)
            assert brain.is_friend("Ann")  # the kept connection was closed by the restart: a new one
        finally:
            again.stop()
    finally:
        brain.close()


def test_the_last_partners_keep_only_the_newest_ranks(server, monkeypatch):
    """Each chat started ranks its partner newest and drops every rank below the kept number's
    newest: a returning partner moves up without pushing anyone out, and ranks left above the
    limit (two racing writers) go with the next chat."""
    from tests.brain.helpers import at

    monkeypatch.setattr(stored_tallies, "RECENT_KEPT", 3)
    with open_brain(server.location) as brain:
        brain.reset()
        for second, name in enumerate(["Ann", "Bob", "Cat", "Dan", "Bob", "Eve"]):
            brain.start_chat(name, at(second))
        assert brain._recent_partners(16) == ["Eve", "Bob", "Dan"]
        # Two extra ranks, above the limit, as racing writers may leave them: the next chat trims them.
        g, rank = stored_tallies.G, stored_tallies.RANK
        brain.backend.update(f"INSERT DATA {{ GRAPH {g} {{ <http://cltl.nl/leolani/friends/x> {rank} 0 . "
                             f"<http://cltl.nl/leolani/friends/y> {rank} 1 }} }}")
        brain.start_chat("Ann", at(10))
        assert brain._recent_partners(16) == ["Ann", "Eve", "Bob"]
        ranked = brain.backend.select(f"SELECT ?x WHERE {{ GRAPH {g} {{ ?x {rank} ?r }} }}")
        assert len(ranked) == 3


def test_the_partner_tally_counts_only_people_never_chatted_with(server):
    """A chat start asks of its partner whether she had a chat before (one bounded lookup); a
    write starting chats with more people than `FEW_PARTNERS` asks of all in one join: both
    count each new partner once, and no returning one."""
    from brain_store import grasp, ids
    from tests.brain.helpers import at

    with open_brain(server.location) as brain:
        brain.reset()
        for second, name in enumerate(["Ann", "Bob", "Ann", "Bob", "Cat"]):
            brain.start_chat(name, at(second))
        assert kept(brain, "partners") == ["3"]
        many = [f"Person{i}" for i in range(stored_tallies.FEW_PARTNERS + 2)] + ["Ann", "Cat"]
        quads = [q for i, name in enumerate(many)
                 for q in grasp.person_source_quads(name) + grasp.chat_quads(ids.new_id(at(10 + i)), name, at(10 + i))]
        brain.backend.add(quads)
        assert kept(brain, "partners") == [counted(brain, people.PARTNER_COUNT)] == [str(3 + stored_tallies.FEW_PARTNERS + 2)]
