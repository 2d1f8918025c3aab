"""Understanding: dialogue acts, triples in the lab's convention, perspective, context."""

from __future__ import annotations

import pytest

from leolani_cli.language import Act, Context, understand


def lab(text: str, context: Context | None = None):
    return [t.lab() for t in understand(text, context or Context(speaker="lenka")).triples]


@pytest.mark.parametrize("text, act", [
    ("hello", Act.GREETING), ("Hi Leolani!", Act.GREETING), ("goodbye", Act.FAREWELL),
    ("my name is Selene", Act.INTRODUCTION), ("I am Selene", Act.INTRODUCTION), ("call me Bram", Act.INTRODUCTION),
    ("yes that is my name", Act.CONFIRMATION), ("yes you are right", Act.CONFIRMATION), ("no", Act.DENIAL),
    ("that is not a cat but a rabbit", Act.CORRECTION),
    ("do you believe Lenka", Act.KNOWLEDGE_QUESTION), ("do you know Lenka", Act.KNOWLEDGE_QUESTION),
    ("how many people do you know", Act.KNOWLEDGE_QUESTION), ("who are your friends", Act.KNOWLEDGE_QUESTION),
    ("what do you know about Bram", Act.KNOWLEDGE_QUESTION), ("tell me everything I told you", Act.KNOWLEDGE_QUESTION),
    ("how many things do you know", Act.KNOWLEDGE_QUESTION), ("who have you talked to", Act.KNOWLEDGE_QUESTION),
    ("how many friends are from Amsterdam", Act.KNOWLEDGE_QUESTION), ("what do you like", Act.KNOWLEDGE_QUESTION),
    ("I am from Serbia", Act.STATEMENT), ("where is Bram from", Act.WH_QUESTION), ("do you like cats", Act.VERB_QUESTION),
])
def test_dialogue_act_is_recognised(text, act):
    assert understand(text).act is act


def test_introduction_carries_the_name_and_a_statement_with_a_known_word_does_not():
    assert understand("my name is selene").name == "Selene"
    assert understand("I am a person").act is Act.STATEMENT


def test_correction_gives_old_and_new_label_singular():
    analysis = understand("no, that is not a cat but a rabbit")
    assert (analysis.old_label, analysis.new_label) == ("cat", "rabbit")


def test_knowledge_questions_name_topic_person_and_place():
    assert understand("do you believe Lenka").person == "Lenka"
    assert understand("how many friends are from Amsterdam").place == "amsterdam"
    assert understand("do you know Lenka").triple.lab() == ("leolani", "know", "lenka")


@pytest.mark.parametrize("text, triples", [
    ("I am from serbia", [("lenka", "be-from", "serbia")]),
    ("you live in the Netherlands", [("leolani", "live-in", "the-netherlands")]),
    ("my sister's name is Emma", [("lenka-sister", "name", "emma")]),
    ("Bram and Lenka like cats", [("bram", "like", "cats"), ("lenka", "like", "cats")]),
    ("I like cats and dogs", [("lenka", "like", "cats"), ("lenka", "like", "dogs")]),
    ("who works at the university", [("?", "work-at", "the-university")]),
    ("what do I like", [("lenka", "like", "?")]),
    ("is your best friend Selene", [("leolani-best-friend", "be", "selene")]),
])
def test_triples_follow_the_lab_convention(text, triples):
    assert lab(text) == triples


@pytest.mark.parametrize("text, certainty, polarity, sentiment, cues", [
    ("I think selene works in Amsterdam", 0.75, 1, 0.0, {"think"}),
    ("bram doesn't love sport", 1.0, -1, -1.0, {"not"}),
    ("Bob might be from england", 0.5, 1, 0.0, {"might"}),
    ("maybe Bram is from Mexico", 0.5, 1, 0.0, {"maybe"}),
    ("I like either cats or dogs", 0.5, 1, 0.75, {"either"}),
    ("Bram no longer lives in Amsterdam", 1.0, -1, 0.0, {"not"}),
    ("I am sure that Bram likes pizza", 1.0, 1, 0.75, {"sure"}),
])
def test_perspective_is_read_from_the_cue_words(text, certainty, polarity, sentiment, cues):
    analysis = understand(text)
    p = analysis.perspective
    assert (p.certainty, p.polarity, p.sentiment) == (certainty, polarity, sentiment)
    assert set(analysis.cues) == cues


def test_surprise_is_shown_by_wow_and_by_i_am_surprised_that():
    assert understand("wow, you like cats").perspective.emotion == "SURPRISE"
    analysis = understand("I am surprised that you like cats")
    assert analysis.perspective.emotion == "SURPRISE"
    assert analysis.triple.lab() == ("leolani", "like", "cats")


def test_pronouns_resolve_from_the_conversation_and_the_view():
    context = Context(speaker="lenka", recent_people=("bram",), recent_entities=("amsterdam",), in_view=("rabbit",))
    subject, _, obj = lab("he lives there", context)[0]
    assert (subject, obj) == ("bram", "amsterdam")
    assert lab("she likes cats", context)[0][0] == "bram"
    assert understand("this rabbit bites", context).triple.subject.label == "rabbit"
    assert lab("that is cute", context) == [("rabbit", "be", "cute")]
    assert lab("it is a big city", context) == [("amsterdam", "be", "big-city")]


def test_rabbits_a_rabbit_and_the_rabbit_share_one_entity_label():
    labels = {understand(f"I saw {np}").triple.object.label for np in ("rabbits", "a rabbit", "the rabbit")}
    assert labels == {"rabbit"}
    assert understand("I saw rabbits").triple.object.text == "rabbits"  # the lab's string is untouched


def test_class_hints_come_from_lexicon_and_predicate():
    triple = understand("Bram is from Mexico").triple
    assert "location" in triple.object.types and "person" in triple.subject.types
    assert "animal" in understand("I have a rabbit").triple.object.types


def test_perspective_converts_to_the_brains_model():
    from brain_store.model import Certainty, Polarity

    p = understand("I think Bram doesn't like cats").perspective.to_model()
    assert p.certainty is Certainty.PROBABLE and p.polarity is Polarity.NEGATIVE


@pytest.mark.parametrize("text, triple", [
    ("Peter works as a baker", ("peter", "work-as", "baker")),
    ("Peter lived in Lyon", ("peter", "live-in", "lyon")),
    ("Grace works at a school", ("grace", "work-at", "school")),
])
def test_a_first_word_that_is_no_noun_before_an_agreeing_verb_is_a_name(text, triple):
    assert lab(text) == [triple]


@pytest.mark.parametrize("text", ["Please sing a song", "Will you marry me"])
def test_a_first_word_before_a_base_verb_or_an_auxiliary_is_no_name(text):
    assert not any(t[0] in ("please", "will") for t in lab(text))


@pytest.mark.parametrize("text, triple", [
    ("I have been married for ten years", ("lenka", "married", "")),
    ("I have lived in Oslo for 5 years", ("lenka", "live-in", "oslo")),
    ("She has studied French for a year", ("she", "study", "french")),
])
def test_a_duration_is_not_the_object(text, triple):
    assert lab(text) == [triple]


@pytest.mark.parametrize("text, triple", [
    ("I work for a bank", ("lenka", "work-for", "bank")),
    ("I was born in 1987", ("lenka", "born-in", "1987")),
])
def test_for_or_a_time_that_is_no_duration_stays_the_object(text, triple):
    assert lab(text) == [triple]


def test_relatives_had_and_named_in_one_breath_are_each_had_and_named():
    assert lab("I have a son named Kenji and a daughter named Yumi") == [
        ("lenka", "son", "kenji"), ("lenka-son", "name", "kenji"),
        ("lenka", "daughter", "yumi"), ("lenka-daughter", "name", "yumi")]


def test_a_relative_named_then_a_clause_of_its_own_are_two_clauses():
    assert lab("I have a sister named Pua and my brother called me")[-1] == ("lenka-brother", "call", "lenka")


@pytest.mark.parametrize("text, triple", [
    ("What is my parrot called", ("lenka-parrot", "name", "?")),
    ("What is Leo's dog called", ("leo-dog", "name", "?")),
])
def test_what_something_is_called_asks_its_name(text, triple):
    assert lab(text) == [triple]


def test_what_one_studies_and_where_are_two_claims_but_not_what_for():
    assert lab("I study law at Leiden University") == [("lenka", "study", "law"), ("lenka", "study-at", "leiden-university")]
    assert lab("I teach yoga for fun") == [("lenka", "teach", "yoga-for-fun")]


def test_a_name_that_is_also_an_adjective_is_a_name_and_a_relative_still_described():
    assert lab("My dog's name is Lucky") == [("lenka-dog", "name", "lucky")]
    assert lab("Its name is Sunny", Context(speaker="lenka", recent_entities=("lenka's cat",))) == [
        ("lenka's cat", "name", "sunny")]
    assert lab("My brother is tall") == [("lenka-brother", "be", "tall")]


@pytest.mark.parametrize("text, triple", [
    ("My son is ten", ("lenka-son", "age", "10")),
    ("This is one", ("this", "be", "one")),
])
def test_a_bare_number_word_is_an_age_of_anyone_but_what_is_pointed_at(text, triple):
    assert lab(text) == [triple]


@pytest.mark.parametrize("text, triple", [
    ("Who is called Pipkin?", ("?", "name", "pipkin")),
    ("Who is named Pipkin?", ("?", "name", "pipkin")),
    ("What is my parrot called?", ("lenka-parrot", "name", "?")),
    ("Who is married to Greta?", ("?", "married-to", "greta")),
])
def test_who_is_called_a_name_asks_who_bears_it(text, triple):
    assert lab(text) == [triple]


@pytest.mark.parametrize("text, triple", [
    ("Tom feeds his cat", ("tom", "feed", "tom-cat")),
    ("My brother washes his car", ("lenka-brother", "wash", "lenka's brother-car")),
    ("The gallery sells her paintings", ("the-gallery", "sell", "saoirse-paintings")),
    ("He feeds his cat", ("saoirse", "feed", "saoirse-cat")),
])
def test_a_possessive_after_the_verb_stands_for_a_person_subject_first(text, triple):
    assert lab(text, Context(speaker="lenka", recent_people=("saoirse",))) == [triple]
