"""The label words: a cache that finds the objects a question names in fewer words, kept with
each entity, left out of exports, rebuilt on import and by `brain check --repair`."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from pyoxigraph import RdfFormat, parse

from brain_store import open_brain
from brain_store.label_words import NAMES, WORDS_GRAPH, word_iri
from brain_store.namespaces import LW
from tests.brain.helpers import say


def _words(brain) -> set[tuple[str, str]]:
    rows = brain.backend.select(f"SELECT ?w ?e WHERE {{ GRAPH <{WORDS_GRAPH.value}> {{ ?w <{NAMES.value}> ?e }} }}")
    return {(r["w"].value, r["e"].value) for r in rows}


def test_an_entity_of_several_words_is_kept_under_each_word_and_one_word_under_none():
    brain = open_brain("memory:")
    say(brain, "Lenka", "Bram", "collect", "Old Stamps")
    say(brain, "Lenka", "Bram", "like", "ice-cream")
    say(brain, "Lenka", "Bram", "like", "cats")
    words = _words(brain)
    assert (word_iri("old").value, LW + "old-stamps") in words
    assert (word_iri("stamps").value, LW + "old-stamps") in words
    assert (word_iri("cream").value, LW + "ice-cream") in words
    assert not any(e == LW + "cats" for _, e in words)


def test_exports_hold_no_label_words_and_an_import_writes_them_again():
    source = open_brain("memory:")
    say(source, "Lenka", "Bram", "collect", "old stamps")
    data = source.export("nquads")
    assert WORDS_GRAPH.value.encode() not in data
    target = open_brain("memory:")
    target.import_data(data, "nquads")
    assert _words(target) == _words(source) != set()


def test_the_claims_a_question_names_by_fewer_words_are_found_by_their_words():
    brain = open_brain("memory:")
    say(brain, "Lenka", "Bram", "collect", "old stamps", second=1)
    say(brain, "Lenka", "Ann", "collect", "stamp albums", second=2)
    say(brain, "Lenka", "Cas", "collect", "stamps", second=3)
    say(brain, "Lenka", "Dee", "collect", "old coins", second=4)
    say(brain, "Lenka", "Eve", "like", "old stamps", second=5)
    found = brain.answer_naming(["collect"], [[["stamp", "stamps"]]])
    assert sorted(a.object for a in found) == ["old stamps", "stamp albums", "stamps"]
    both = brain.answer_naming(["collect"], [[["old"], ["stamp", "stamps"]]])
    assert [a.subject for a in both] == ["Bram"]
    assert brain.answer_naming(["collect"], [[["stamp"], ["coin", "coins"]]]) == []


def test_brain_check_repair_writes_the_label_words_a_brain_lacks(tmp_path):
    path = tmp_path / "brain"
    with open_brain(str(path)) as brain:
        say(brain, "Lenka", "Bram", "collect", "old stamps")
        kept = _words(brain)
        held = list(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))
        brain.backend.clear()
        brain.backend.add([q for q in held if q.graph_name != WORDS_GRAPH])  # a brain of an earlier version
        assert _words(brain) == set() != kept
    leolani = str(Path(sys.executable).with_name("leolani"))
    done = subprocess.run([leolani, "brain", "check", "--repair", "--brain", str(path)], capture_output=True, text=True)
    assert "2 label words written" in done.stdout, done.stdout + done.stderr
    with open_brain(str(path), create=False) as brain:
        assert _words(brain) == kept


def test_data_from_elsewhere_whose_iris_are_not_their_labels_is_found_by_its_labels_words():
    source = open_brain("memory:")
    say(source, "Lenka", "Ann", "like", "red sports car")
    # Another brain's names: the same data with the object's IRI not made from its label.
    data = source.export("nquads").replace(b"red-sports-car", b"obj7")
    assert b'"red sports car"' in data
    brain = open_brain("memory:")
    brain.import_data(data, "nquads")
    assert (word_iri("car").value, LW + "obj7") in _words(brain)
    assert [a.object for a in brain.answer_naming(["like"], [[["car", "cars"]]])] == ["red sports car"]
