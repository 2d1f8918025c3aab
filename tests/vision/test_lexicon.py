"""WordNet's nouns and the brain classes they fall under."""

from pathlib import Path

import pytest

from brain_store.ontology import load_ontology
from leolani_cli.lexicon.brain_classes import BrainClasses, ClassSensesError, read_class_senses
from leolani_cli.lexicon.wordnet import load_wordnet

LABELS = Path(__file__).resolve().parents[2] / "leolani_cli" / "senses" / "vision" / "models" / "imagenet_labels.tsv"


@pytest.fixture(scope="module")
def classes() -> BrainClasses:
    return BrainClasses(load_ontology(), load_wordnet())


def test_egyptian_cat_is_a_cat_and_an_animal(classes):
    found = classes.of_synset("n02124075")
    assert (found.name, found.ancestors) == ("cat", ("cat", "animal", "agent", "thing"))


def test_the_hypernym_chain_of_a_noun_climbs_to_entity():
    wordnet = load_wordnet()
    chain = [s.name for s in wordnet.hypernym_chain(wordnet.senses("Egyptian cat")[0].offset)]
    assert chain[:4] == ["Egyptian cat", "domestic cat", "cat", "feline"]
    assert chain[-1] == "entity"


def test_any_noun_finds_its_class_through_its_senses(classes):
    assert classes.of_noun("tabby").name == "cat"
    assert classes.of_noun("poodle").name == "dog"
    assert classes.of_noun("espresso").name == "food"
    assert classes.of_noun("grandmother").name == "person"
    assert classes.of_noun("no such noun at all") is None


def test_a_computer_mouse_is_an_object_not_an_animal(classes):
    assert classes.of_synset("n03793489").name == "object"


def test_a_class_whose_first_sense_is_another_thing_takes_the_sense_of_class_senses(classes):
    assert classes.of_noun("dining table").name == "table"  # not a tabular array
    assert classes.of_noun("daisy").name == "plant"  # not an industrial plant


def test_every_imagenet_class_maps_to_a_brain_class(classes):
    rows = [line.split("\t") for line in LABELS.read_text().splitlines() if not line.startswith("#")]
    assert len(rows) == 1000
    unmapped = [name for _, synset, name in rows if classes.of_synset(synset) is None]
    assert unmapped == []
    animals = sum(1 for _, synset, _ in rows if "animal" in classes.of_synset(synset).ancestors)
    assert 390 <= animals <= 410  # ImageNet-1k has 398 animal classes


def test_a_malformed_class_senses_line_names_the_file_and_line(tmp_path):
    bad = tmp_path / "class_senses.tsv"
    bad.write_text("# comment\ncat\t2121620\twhy\n", encoding="utf-8")
    with pytest.raises(ClassSensesError, match=r"class_senses.tsv:2: expected"):
        read_class_senses(bad)
