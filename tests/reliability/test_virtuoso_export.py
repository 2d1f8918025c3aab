"""A brain on Virtuoso exports as pure GRaSP (issue 15): a conversation written through `leolani
chat` into Virtuoso, exported with `leolani brain export`, is the brain's graphs and nothing of
Virtuoso's own (its schema, OWL and LDP graphs, its union default graph); it is what an embedded
brain holds after the same conversation, up to minted ids; and it round-trips through a fresh
embedded brain, which `brain check` finds consistent."""

from __future__ import annotations

import subprocess

import pytest
from pyoxigraph import DefaultGraph, RdfFormat, parse

from tests.rdf_compare import assert_isomorphic_datasets, canonical_ids
from tests.reliability import servers
from tests.reliability.load import LEOLANI

BRAIN_NAMESPACE = "http://cltl.nl/leolani/"
CONVERSATION = """@date 2018-05-12T10:00
@friend Lenka
[Lenka arrives]
Lenka: Bram likes cats
Lenka: I am from Peru
Lenka: Selene told me that Bram hates dogs
Who likes cats?
[sees cat 0.9]
"""


def leolani(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([LEOLANI, *args], input=stdin, capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def virtuoso(tmp_path_factory):
    started = servers.start_virtuoso(tmp_path_factory.mktemp("virtuoso-export"))
    yield started
    started.stop()


def _export(location: str) -> str:
    done = leolani("brain", "export", "--format", "nquads", "--brain", location)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_an_export_from_virtuoso_is_pure_grasp_and_round_trips(virtuoso, tmp_path):
    chat = leolani("chat", "--brain", virtuoso.location, stdin=CONVERSATION)
    assert chat.returncode == 0 and chat.stderr == "", chat.stderr
    assert "L: Bram likes cats, Lenka said." in chat.stdout.splitlines()
    exported = _export(virtuoso.location)

    quads = list(parse(exported.encode(), format=RdfFormat.N_QUADS))
    assert quads
    assert all(not isinstance(q.graph_name, DefaultGraph) and q.graph_name.value.startswith(BRAIN_NAMESPACE)
               for q in quads), {q.graph_name for q in quads if not str(q.graph_name).startswith(f"<{BRAIN_NAMESPACE}")}
    assert "openlinksw" not in exported and "nodeID://" not in exported

    # The same conversation in an embedded brain: the same dataset, up to minted ids.
    embedded = str(tmp_path / "embedded")
    assert leolani("chat", "--brain", embedded, stdin=CONVERSATION).returncode == 0
    assert_isomorphic_datasets(canonical_ids(exported.encode()), canonical_ids(_export(embedded).encode()), "nquads")

    # Into a fresh embedded brain and out again: nothing lost, nothing added, consistent.
    path = tmp_path / "virtuoso.nq"
    path.write_text(exported, encoding="utf-8")
    fresh = str(tmp_path / "fresh")
    imported = leolani("brain", "import", str(path), "--brain", fresh)
    assert imported.returncode == 0, imported.stderr
    assert_isomorphic_datasets(canonical_ids(_export(fresh).encode()), canonical_ids(exported.encode()), "nquads")
    check = leolani("brain", "check", "--brain", fresh)
    assert check.returncode == 0, check.stdout + check.stderr
    answer = leolani("query", "who likes cats", "--brain", fresh)
    assert answer.stdout == "Bram likes cats, Lenka said.\n", answer


def test_a_reset_through_virtuoso_forgets_the_brain_and_keeps_the_servers_own_graphs(virtuoso):
    from brain_store import open_brain

    with open_brain(virtuoso.location) as brain:
        own = "SELECT (COUNT(*) AS ?n) WHERE { GRAPH <http://www.openlinksw.com/schemas/virtrdf#> { ?s ?p ?o } }"
        before = int(brain.backend.select(own)[0]["n"].value)
        assert before > 0
        brain.add_friend("Lenka")
        brain.reset()
        assert not brain.is_friend("Lenka") and brain.stats().claims == 0
        assert int(brain.backend.select(own)[0]["n"].value) == before
        # What `brain stats` counts is what an export holds, the ontology and her own instance,
        # and the kind index's mark (a cache, which exports leave out).
        from brain_store.kind_index import KINDS_GRAPH

        kinds = int(brain.backend.select(f"SELECT (COUNT(*) AS ?n) WHERE {{ GRAPH <{KINDS_GRAPH.value}> {{ ?s ?p ?o }} }}")[0]["n"].value)
        assert kinds == 1
        assert brain.backend.count() == len(list(parse(brain.export("nquads"), format=RdfFormat.N_QUADS))) + kinds > 1
