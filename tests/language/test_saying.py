"""What people really say (issue 10): hearsay, the whole perspective, clauses, pronouns, spelling."""

from __future__ import annotations

import pytest

from leolani_cli.language import Act, Context, understand
from leolani_cli.language.nlu_eval import evaluate, read_gold

from .conftest import DATA

LENKA = Context(speaker="lenka")


def _one(text: str, context: Context = LENKA):
    analysis = understand(text, context)
    return analysis, [t.lab() for t in analysis.triples]


def test_the_hedged_negated_emotional_and_hearsay_set_meets_the_issue_target():
    (score,) = evaluate([DATA / "perspective-ii.txt"])
    assert score.utterances >= 100
    assert score.triple_accuracy >= 90, score.misses
    assert score.perspective_accuracy >= 90, score.misses


def test_the_labs_perspective_set_stays_at_its_level(gold_files):
    scores = {s.file: s for s in evaluate(gold_files)}
    assert scores["perspective.txt"].perspective_accuracy >= 96


def test_gold_reader_takes_emotion_and_source_keys(tmp_path):
    path = tmp_path / "gold.txt"
    path.write_text("Chidi told me he is scared: chidi feel fear: 1 1 0 emotion=fear source=chidi\n")
    (item,) = read_gold(path)
    assert item.numbers == (1.0, 1.0, 0.0) and (item.emotion, item.source) == ("fear", "chidi")


@pytest.mark.parametrize("text, triple, source", [
    ("Wanjiru told me that Kofi sells maps", ("kofi", "sell", "maps"), "wanjiru"),
    ("Kofi says Wanjiru lives in Nairobi", ("wanjiru", "live-in", "nairobi"), "kofi"),
    ("According to Imani, Baraka plays the flute", ("baraka", "play", "the-flute"), "imani"),
    ("Baraka plays the flute, according to my aunt", ("baraka", "play", "the-flute"), "lenka-aunt"),
    ("I heard from Imani that Baraka swims", ("baraka", "swim", ""), "imani"),
    ("Imani mentioned that she paints", ("imani", "paint", "something"), "imani"),
])
def test_hearsay_keeps_the_original_source(text, triple, source):
    analysis, triples = _one(text)
    assert triples[0] == triple and analysis.source == source


def test_what_the_speaker_says_themselves_has_no_other_source():
    analysis, triples = _one("I told you that Baraka swims")
    assert analysis.source is None


@pytest.mark.parametrize("text, certainty, polarity", [
    ("Baraka swims, I guess", 0.75, 1), ("Baraka probably swims", 0.75, 1), ("Baraka swims, perhaps", 0.5, 1),
    ("I am not sure that Baraka swims", 0.5, 1), ("I'm not sure whether Baraka swims", 0.5, 1),
    ("I doubt that Baraka swims", 0.75, -1), ("I don't think Baraka swims", 0.75, -1),
])
def test_certainty_comes_from_hedges_anywhere_and_not_sure_is_no_denial(text, certainty, polarity):
    analysis, triples = _one(text)
    assert triples == [("baraka", "swim", "")] or triples[0][:2] == ("baraka", "swim")
    assert (analysis.perspective.certainty, analysis.perspective.polarity) == (certainty, polarity)


@pytest.mark.parametrize("text, sentiment", [
    ("Imani likes maps a lot", 1.0), ("Imani really enjoys maps", 1.0), ("Imani does not like maps much", -0.5),
    ("Imani does not like maps", -1.0), ("Imani dislikes maps", -0.75),
])
def test_sentiment_from_the_verb_and_its_adverbs(text, sentiment):
    analysis, triples = _one(text)
    assert triples[0][2] == "maps" and analysis.perspective.sentiment == sentiment


@pytest.mark.parametrize("text, triple, emotion", [
    ("I am furious", ("lenka", "feel", "anger"), "ANGER"), ("Imani is scared", ("imani", "feel", "fear"), "FEAR"),
    ("My uncle is very sad today", ("lenka-uncle", "feel", "sadness"), "SADNESS"),
])
def test_an_emotion_is_a_persons_feeling_not_a_thing(text, triple, emotion):
    analysis, triples = _one(text)
    assert triples == [triple] and analysis.perspective.emotion == emotion


def test_emotions_are_asked_for():
    assert _one("How does Imani feel?")[1] == [("imani", "feel", "?")]
    assert _one("Who is scared?")[1] == [("?", "feel", "fear")]


def test_coordinated_and_subordinate_clauses_each_keep_their_own_perspective():
    analysis, triples = _one("I am from Kenya and I love maps, but I do not like rain")
    assert triples == [("lenka", "be-from", "kenya"), ("lenka", "love", "maps"), ("lenka", "like", "rain")]
    assert [t.perspective.polarity for t in analysis.triples] == [1, 1, -1]
    analysis, triples = _one("Imani lives in Mombasa because she works at the port")
    assert [t[1] for t in triples] == ["live-in", "work-at"]
    analysis, _ = _one("I swim and I think Imani paints")
    assert [t.perspective.certainty for t in analysis.triples] == [1.0, 0.75]


def test_several_sentences_are_one_turn_and_a_replacement_is_marked():
    analysis, triples = _one("Baraka lives in Lamu. No wait, he lives in Malindi.")
    assert triples == [("baraka", "live-in", "lamu"), ("baraka", "live-in", "malindi")]
    assert analysis.retraction == "replace"
    assert understand("Sorry, I was wrong, Baraka is not from Lamu", LENKA).retraction == "deny"
    assert understand("Forget that.", LENKA).act is Act.RETRACTION


def test_they_and_we_stand_for_groups_and_there_for_a_place():
    analysis = understand("Imani and Baraka are my colleagues", LENKA)
    assert ("imani", "baraka") in analysis.groups
    context = Context(speaker="lenka", recent_groups=(("imani", "baraka"),), recent_entities=("mombasa",))
    assert _one("They work at the port", context)[1] == [("imani", "work-at", "the-port"), ("baraka", "work-at", "the-port")]
    context = Context(speaker="lenka", recent_groups=(("imani", "lenka"),))
    assert _one("We study law", context)[1] == [("imani", "study", "law"), ("lenka", "study", "law")]
    assert _one("I work there", Context(speaker="lenka", recent_entities=("mombasa",)))[1] == [("lenka", "work-in", "mombasa")]


@pytest.mark.parametrize("text, triples", [
    ("My aunt is called Wanjiru", [("lenka", "aunt", "wanjiru"), ("lenka-aunt", "name", "wanjiru")]),
    ("I have a cousin named Baraka", [("lenka", "cousin", "baraka"), ("lenka-cousin", "name", "baraka")]),
    ("My uncle is 71", [("lenka-uncle", "age", "71")]),
    ("I am 29 years old", [("lenka", "age", "29")]),
    ("What is the name of Imani's aunt?", [("imani-aunt", "name", "?")]),
    ("I've got three cousins", [("lenka", "have", "three-cousins")]),
])
def test_relations_people_talk_about(text, triples):
    assert _one(text)[1] == triples


@pytest.mark.parametrize("text, triple", [
    ("Imani's from Kenya", ("imani", "be-from", "kenya")),
    ("ya know, Imani swims", ("imani", "swim", "")),
    ("Um, I'm not gonna lie, I love maps", ("lenka", "love", "maps")),
    ("I'd love to tell you that I swim", ("lenka", "swim", "")),
])
def test_informal_forms(text, triple):
    assert _one(text)[1][0][:2] == triple[:2] and _one(text)[1][0][2] in (triple[2], "something")


def test_a_misspelt_verb_is_corrected_against_the_lexicon_and_flagged_when_unsure():
    analysis, triples = _one("Imani swms in the lake")
    assert triples == [("imani", "swim-in", "the-lake")]
    assert analysis.corrections == (("swms", "swims", False),)
    assert _one("Imani swims in the lake")[0].corrections == ()


def test_names_of_several_words_and_a_corrected_name():
    assert understand("My name is Anna Maria", LENKA).name == "Anna Maria"
    assert understand("No, Wanjiru.", LENKA).name == "Wanjiru"
    assert understand("I am from Kenya", LENKA).act is Act.STATEMENT
