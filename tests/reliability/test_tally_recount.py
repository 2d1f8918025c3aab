"""Kept tallies equal a full recount (issue 16 point 3): after a replay of every golden transcript
(statements, denials, hearsay, corrections, perception, stories and the beliefs of their people)
into one brain, each kept count and each person's trust tally is what counting the GRaSP graphs
gives, on an embedded brain and on `oxigraph serve`; and `leolani brain check` reports a tally
that drifted and recounts it with --repair."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path


from brain_store import open_brain, people, perception, queries, stored_tallies, thoughts
from tests.reliability import load

ROOT = Path(__file__).resolve().parents[2]
TRANSCRIPTS = sorted(str(p) for p in (ROOT / "transcripts").glob("*.txt"))
# The stories: their events and their people's beliefs are written without mention digests. A
# remote brain then forgets its trust tallies (each counted again when asked): replayed last.
STORIES = [t for t in TRANSCRIPTS if Path(t).name in ("sally-anne.txt", "second-order-belief.txt")]
TALKS = [t for t in TRANSCRIPTS if t not in STORIES]


def replay_into(location: str, transcripts: list[str], fresh: bool) -> None:
    if fresh:
        with open_brain(location) as brain:
            brain.reset()  # a fresh brain: every tally kept from the start
    # Replayed onto one brain the transcripts disagree with each other's replies: only the writes matter.
    done = subprocess.run([load.LEOLANI, "replay", *transcripts, "--brain", location], capture_output=True, text=True)
    assert "Traceback" not in done.stderr, done.stderr


def assert_tallies_equal_a_recount(location: str, kept: bool = True) -> None:
    """Each person's trust tally is a recount's: kept (with ``kept``), or counted when asked."""
    with open_brain(location, create=False) as brain:
        sources = people.source_names(brain.backend)
        assert len(sources) >= 7  # the speakers (and the people of the stories, once told)
        for source in sources:
            counted = thoughts.trust_tally_of(brain.backend, brain.ontology, source)
            assert brain.tallies.trust_tally(source, (lambda: None) if kept else (lambda: counted)) == counted, source
        assert brain.repair_tallies(fix=False) == []


def check(location: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([load.LEOLANI, "brain", "check", "--brain", location, *args], capture_output=True, text=True)


def test_embedded_tallies_equal_a_recount_and_a_drifted_one_is_repaired(tmp_path):
    location = str(tmp_path / "brain")
    replay_into(location, TALKS, fresh=True)
    assert_tallies_equal_a_recount(location)
    replay_into(location, STORIES, fresh=False)
    assert_tallies_equal_a_recount(location)
    # A tally that drifted (written by an older version, or by hand) is reported, then recounted.
    path = tmp_path / "brain" / "tallies.json"
    data = json.loads(path.read_text())
    data["claims"] += 2
    data["trust"]["bram"][0] += 3
    path.write_text(json.dumps(data))
    done = check(location)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "drifted tally of claims: " in done.stdout and "drifted trust tally of Bram: " in done.stdout
    done = check(location, "--repair")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "repaired trust tally of Bram: " in done.stdout
    assert_tallies_equal_a_recount(location)


def test_remote_tallies_equal_a_recount(server):
    replay_into(server.location, TALKS, fresh=True)
    assert_tallies_equal_a_recount(server.location)
    # Friends and objects seen are kept on the server too, as they are made and seen.
    with open_brain(server.location, create=False) as brain:
        for name, query in (("friends", people.FRIEND_COUNT), ("seen", perception.OBJECT_COUNT)):
            rows = brain.backend.select(queries.P + f"SELECT ?v WHERE {{ GRAPH {stored_tallies.G} {{ "
                                        f"{stored_tallies.node(name)} {stored_tallies.VALUE} ?v }} }}")
            assert [r["v"].value for r in rows] == [brain.backend.select(query)[0]["n"].value], name
        assert brain.friend_count() > 0 and brain.seen_count() > 0
    replay_into(server.location, STORIES, fresh=False)
    assert_tallies_equal_a_recount(server.location, kept=False)
    done = check(server.location)
    assert done.returncode == 0, done.stdout + done.stderr
