"""Mention digests (brain_store/digests.py) say exactly what the GRaSP graphs say."""

from __future__ import annotations

from pyoxigraph import RdfFormat, parse, serialize

from brain_store import (
    Certainty,
    Emotion,
    Observation,
    Perspective,
    Polarity,
    Relabelling,
    Sentiment,
    Statement,
    Triple,
    Entity,
    open_brain,
)
from brain_store.digests import DIGESTS_GRAPH
from tests.brain.helpers import at, say


def _varied(brain) -> None:
    """Claims with every kind of mention: hedged, denied, emotional, heard with low confidence,
    several utterances and chats, a sensor's sightings and a person's correction."""
    say(brain, "Lenka", "Bram", "like", "romantic movies", turn=1, second=1,
        perspective=Perspective(certainty=Certainty.PROBABLE, emotion=Emotion.SURPRISE, sentiment=Sentiment.POSITIVE))
    say(brain, "Bram", "Bram", "like", "romantic movies", chat=2, turn=1, second=9,
        perspective=Perspective(polarity=Polarity.NEGATIVE), text='No, I do not "like" them')
    say(brain, "Selene", "Selene", "be-from", "Mexico", chat=3, turn=2, second=20)
    brain.capture_statement(Statement(Triple(Entity("Selene", ("person",)), "live-in", Entity("Amsterdam")), "Selene",
                                      3, 3, at(30), "I live in Amsterdam", confidence=0.62))
    brain.capture_observation(Observation("front-camera", "cat", 0.7, at(40), object_id="1"))
    brain.relabel(Relabelling("1", "rabbit", "Lenka", 4, 1, at(50), "that is not a cat but a rabbit"))
    brain.capture_observation(Observation("face-recognizer", "Lenka", 0.91, at(60), face=True))


def _answers_both_ways(brain, *pattern):
    by_digest = brain.answer(*pattern)
    brain.backend.sole_writer = False  # as on a shared endpoint: read the GRaSP graphs
    try:
        by_graphs = brain.answer(*pattern)
    finally:
        brain.backend.sole_writer = True
    return by_digest, by_graphs


def test_answers_read_from_digests_equal_answers_read_from_the_graphs(brain):
    _varied(brain)
    by_digest, by_graphs = _answers_both_ways(brain, None, None, None)
    assert len(by_graphs) == 6
    assert by_digest == by_graphs
    assert sum(len(a.mentions) for a in by_digest) == 8


def test_answers_about_a_subject_read_from_its_digests_equal_answers_read_from_the_graphs(brain):
    _varied(brain)
    patterns = [(s, None, None) for s in ("Bram", "selene", "object-1", "Leolani", "nobody")]
    patterns += [("Selene", "live-in", None), ("object-1", "be", "rabbit"), ("bram", "like", "cats")]
    for pattern in patterns:
        by_digest, by_graphs = _answers_both_ways(brain, *pattern)
        assert by_digest == by_graphs, pattern
    assert [len(_answers_both_ways(brain, *p)[0]) for p in patterns] == [1, 2, 2, 1, 0, 1, 1, 0]


def test_every_mention_gets_one_digest_in_their_own_graph_under_its_claims_subject(brain):
    _varied(brain)
    rows = brain.backend.select("SELECT ?s ?claim ?d WHERE { GRAPH ?g { ?s ?claim ?d } }", {"g": DIGESTS_GRAPH})
    assert len(rows) == brain.stats().mentions == 8
    triples = {r["claim"].value: r["s"] for r in brain.backend.select(
        "SELECT ?claim ?s WHERE { GRAPH ?claim { ?s ?p ?o } FILTER(?claim != ?g) }", {"g": DIGESTS_GRAPH})}
    assert all(triples[r["claim"].value] == r["s"] for r in rows)


def test_exports_hold_no_digests(brain):
    _varied(brain)
    assert not [q for q in parse(brain.export("nquads"), format=RdfFormat.N_QUADS) if q.graph_name == DIGESTS_GRAPH]


def test_mentions_imported_without_digests_get_them(tmp_path):
    source = open_brain("memory:")
    _varied(source)
    expected = source.answer(None, None, None)
    foreign = [q for q in parse(source.export("nquads"), format=RdfFormat.N_QUADS) if q.graph_name != DIGESTS_GRAPH]
    target = open_brain(str(tmp_path / "brain"))
    target.import_data(serialize(foreign, format=RdfFormat.TRIG), "trig")
    assert len(target.backend.select("SELECT ?d WHERE { GRAPH ?g { ?s ?c ?d } }", {"g": DIGESTS_GRAPH})) == 8
    assert target.answer(None, None, None) == expected
    target.close()


def test_a_claim_whose_only_digest_is_unreadable_is_read_from_the_graphs(brain):
    from pyoxigraph import Literal, Quad

    from brain_store.digests import JSON

    say(brain, "Lenka", "Lenka", "be-from", "Serbia", second=3)
    expected = brain.answer("Lenka", "be-from", "Serbia")
    held = list(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))
    [digest] = [q for q in held if q.graph_name == DIGESTS_GRAPH]
    brain.backend.clear()
    brain.backend.add([q for q in held if q != digest]
                      + [Quad(digest.subject, digest.predicate, Literal("{not json", datatype=JSON), DIGESTS_GRAPH)])
    assert brain.answer("Lenka", "be-from", "Serbia") == expected
    assert expected[0].mentions[0].time == at(3)


def test_a_brain_with_digests_of_the_earlier_layout_is_upgraded_when_opened(tmp_path, capsys):
    """Earlier versions kept each digest twice, under the claim and under its subject, each naming
    its claim: opening such a brain rewrites them in one quad each, once, and answers stay the same."""
    import json

    from pyoxigraph import Literal, NamedNode, Quad

    from brain_store.digests import JSON, LEGACY_ABOUT, LEGACY_DIGEST
    from brain_store.namespaces import LW

    location = str(tmp_path / "brain")
    brain = open_brain(location)
    _varied(brain)
    expected = brain.answer(None, None, None), brain.answer("Bram", None, None)
    held = list(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))
    digests = [q for q in held if q.graph_name == DIGESTS_GRAPH]
    legacy = []
    for q in digests:
        data = {**json.loads(q.object.value), "c": "w:" + q.predicate.value[len(LW):]}
        old = Literal(json.dumps(data, separators=(",", ":"), sort_keys=True), datatype=JSON)
        legacy += [Quad(NamedNode(q.predicate.value), LEGACY_DIGEST, old, DIGESTS_GRAPH), Quad(q.subject, LEGACY_ABOUT, old, DIGESTS_GRAPH)]
    brain.backend.clear()
    brain.backend.add([q for q in held if q.graph_name != DIGESTS_GRAPH] + legacy)
    brain.close()

    brain = open_brain(location)
    assert "upgrading the mention digests" in capsys.readouterr().err
    now = list(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))
    assert not [q for q in now if q.predicate in (LEGACY_DIGEST, LEGACY_ABOUT)]
    assert len([q for q in now if q.graph_name == DIGESTS_GRAPH]) == len(digests) == 8
    assert (brain.answer(None, None, None), brain.answer("Bram", None, None)) == expected
    brain.close()
    brain = open_brain(location)
    assert "upgrading" not in capsys.readouterr().err
    brain.close()


def test_repair_writes_the_digests_a_brain_lacks_from_the_graphs(brain):
    _varied(brain)
    expected = brain.answer(None, None, None), brain.answer("Bram", None, None)
    held = list(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))
    lost = next(q for q in held if q.graph_name == DIGESTS_GRAPH and '"n":"Bram"' in q.object.value)  # of a claim Lenka said too
    brain.backend.clear()
    brain.backend.add([q for q in held if q != lost])
    assert brain.answer("Bram", None, None) != expected[1] or not brain.backend.sole_writer  # a mention unread
    assert brain.repair_digests() == (1 if brain.backend.sole_writer else 0)
    assert (brain.answer(None, None, None), brain.answer("Bram", None, None)) == expected
    assert brain.repair_digests() == 0


def test_brain_check_repair_says_how_many_digests_it_wrote(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    location = str(tmp_path / "brain")
    b = open_brain(location)
    _varied(b)
    b.close()
    leolani = str(Path(sys.executable).with_name("leolani"))
    done = subprocess.run([leolani, "brain", "check", "--repair", "--brain", location], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "0 mention digests written" in done.stdout and "consistent" in done.stdout
