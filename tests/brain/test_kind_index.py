"""The kind index: a cache of what kind each entity is (WordNet's, by the language layer's
provider), so that "Who likes birds?" reads the claims of the birds the brain holds, kept with
each entity, left out of exports, rebuilt on import and by `brain check --repair`; a brain
without one (of an earlier version) is not read by it."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from pyoxigraph import RdfFormat, parse

from brain_store import kind_index, open_brain
from brain_store.kind_index import INCLUDES, KINDS_GRAPH, kind_iri
from brain_store.namespaces import LW
from leolani_cli.dialogue import matching
from tests.brain.helpers import say


def _entries(brain) -> set[tuple[str, str]]:
    rows = brain.backend.select(f"SELECT ?k ?e WHERE {{ GRAPH <{KINDS_GRAPH.value}> {{ ?k <{INCLUDES.value}> ?e }} }}")
    return {(r["k"].value, r["e"].value) for r in rows}


def _of_kind(brain, kind: str) -> set[str]:
    found = {kind_iri(k).value for k in matching.kind_keys(kind)}
    return {e for k, e in _entries(brain) if k in found}


def _told(brain) -> None:
    say(brain, "Lenka", "Bram", "like", "herons", second=1, s_types=("person",))
    say(brain, "Lenka", "Ann", "like", "old grand piano", second=2, s_types=("person",))
    say(brain, "Lenka", "Cas", "like", "teddy bear", second=3, s_types=("person",))
    say(brain, "Lenka", "Dee", "know", "Rose", second=4, s_types=("person",), o_types=("person",))
    say(brain, "Lenka", "Eve", "like", "thing123", second=5, s_types=("person",))


def test_the_provider_is_the_language_layers_and_a_new_brain_is_indexed():
    assert kind_index.provider().name == "wordnet-3.0"
    assert open_brain("memory:").kinds_indexed()


def test_an_entity_is_kept_under_each_kind_its_label_names_and_a_person_under_none():
    brain = open_brain("memory:")
    _told(brain)
    assert _of_kind(brain, "bird") == {LW + "herons"}
    assert _of_kind(brain, "musical instrument") == {LW + "old-grand-piano"}
    assert LW + "teddy-bear" in _of_kind(brain, "toy") and LW + "teddy-bear" not in _of_kind(brain, "animal")
    indexed = {e for _, e in _entries(brain)}
    assert LW + "rose" not in indexed and LW + "bram" not in indexed  # names are no nouns
    assert LW + "thing123" not in indexed  # no kind WordNet knows


def test_the_claims_of_a_kind_are_read_from_the_index_and_bounded():
    brain = open_brain("memory:")
    _told(brain)
    for i, bird in enumerate(["parrot", "robin", "owl", "sparrow"]):
        say(brain, "Lenka", f"Teller{i}", "like", bird, second=10 + i, s_types=("person",))
    found, more = brain.answer_of_kinds(["like"], matching.kind_keys("birds"), 10)
    assert sorted(a.object for a in found) == ["herons", "owl", "parrot", "robin", "sparrow"] and not more
    some, more = brain.answer_of_kinds(["like"], matching.kind_keys("birds"), 3)
    assert len(some) == 3 and more
    assert brain.answer_of_kinds(["know"], matching.kind_keys("birds"), 10) == ([], False)


def test_exports_hold_no_kinds_and_an_import_writes_them_again():
    source = open_brain("memory:")
    _told(source)
    data = source.export("nquads")
    assert KINDS_GRAPH.value.encode() not in data
    target = open_brain("memory:")
    target.import_data(data, "nquads")
    assert _entries(target) == _entries(source) != set()


def test_a_brain_without_an_index_is_not_read_by_it_until_brain_check_repair_writes_it(tmp_path):
    path = tmp_path / "brain"
    with open_brain(str(path)) as brain:
        _told(brain)
        kept = _entries(brain)
        held = list(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))
        brain.backend.clear()
        brain.backend.add([q for q in held if q.graph_name != KINDS_GRAPH])  # a brain of an earlier version
    with open_brain(str(path), create=False) as brain:
        assert not brain.kinds_indexed()
        assert brain.answer_of_kinds(["like"], matching.kind_keys("birds"), 10) is None
    leolani = str(Path(sys.executable).with_name("leolani"))
    done = subprocess.run([leolani, "brain", "check", "--repair", "--brain", str(path)], capture_output=True, text=True)
    assert f"{len(kept)} kind index entries written" in done.stdout, done.stdout + done.stderr
    with open_brain(str(path), create=False) as brain:
        assert brain.kinds_indexed() and _entries(brain) == kept
        assert [a.object for a in brain.answer_of_kinds(["like"], matching.kind_keys("birds"), 10)[0]] == ["herons"]


def test_every_backend_keeps_and_reads_the_kind_index(brain):
    _told(brain)
    assert brain.kinds_indexed()
    found, more = brain.answer_of_kinds(["like"], matching.kind_keys("birds"), 10)
    assert [a.object for a in found] == ["herons"] and not more
    found, _ = brain.answer_of_kinds(["like"], matching.kind_keys("artifacts"), 10)
    assert sorted(a.object for a in found) == ["old grand piano", "teddy bear"]
