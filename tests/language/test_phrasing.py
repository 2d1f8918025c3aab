"""Phrasing: templates, agreement, pronouns relative to the speaker, sources, counts, gaps."""

from __future__ import annotations

import random
from datetime import datetime

import pytest

from brain_store import model as m
from leolani_cli.language import Phraser, understand

POSITIVE = m.Perspective()
NEGATIVE = m.Perspective(polarity=m.Polarity.NEGATIVE)


def mention(source: str, perspective: m.Perspective = POSITIVE) -> m.MentionInfo:
    return m.MentionInfo("mention", source, "person", datetime(2024, 5, 1, 12), perspective)


def thoughts(**changes) -> m.Thoughts:
    base = dict(claim="c", statement_novelty=(), entity_novelty=m.EntityNovelty(False, False),
                negation_conflicts=(), cardinality_conflicts=(), subject_gaps=(), object_gaps=(),
                overlaps=())
    base.update(changes)
    return m.Thoughts(**base)


@pytest.mark.parametrize("name, params, expected", [
    ("greet_unknown", {}, "Hi there, I would like to know you."),
    ("ask_name", {"robot": "Leolani"}, "My name is Leolani, what is your name?"),
    ("confirm_name", {"name": "Selene"}, "I hope I am correct and your name is: Selene."),
    ("new_friend", {"name": "Selene"}, "Nice to meet you Selene. Now I have a new friend."),
    ("novel_origin", {"place": "Serbia"}, "Nice, I did not know anybody from Serbia yet."),
    ("told_me", {"claim": "Bram likes romantic movies"}, "You told me that Bram likes romantic movies."),
    ("believe", {"object_pronoun": "her"}, "I believe her."),
    ("saw_object", {"thing": "a cat"}, "Guess what? I just saw a cat!"),
    ("never_seen", {"thing": "a cat"}, "No, I have never seen a cat."),
])
def test_appendix_phrasings_are_templates(phraser, name, params, expected):
    assert phraser.say(name, **params) == expected


def test_every_template_renders_with_its_parameters(phraser):
    for name in phraser.template_names():
        template = phraser.grammar.templates[name]
        for alternative in template.alternatives:
            text = alternative.format(**{p: "X" for p in template.params})
            assert "{" not in text and text.strip()


def test_same_seed_gives_the_same_replies():
    a, b = Phraser(random.Random(3)), Phraser(random.Random(3))
    assert [a.say("greet_known", person="Bram") for _ in range(10)] == [b.say("greet_known", person="Bram") for _ in range(10)]


def test_unknown_template_or_missing_parameter_raises_a_clear_error(phraser):
    from leolani_cli.language.phrasing import PhrasingError

    with pytest.raises(PhrasingError):
        phraser.say("no_such_template")
    with pytest.raises(PhrasingError):
        phraser.say("greet_known")


@pytest.mark.parametrize("subject, predicate, obj, speaker, expected", [
    ("bram", "like", "rabbit", "lenka", "Bram likes rabbits"),
    ("rabbit", "bite", "", "lenka", "rabbits bite"),
    ("bram", "like", "rabbit", "bram", "you like rabbits"),
    ("leolani", "like", "rabbit", "lenka", "I like rabbits"),
    ("lenka", "be-from", "the-netherlands", "lenka", "you are from the Netherlands"),
    ("lenka", "be-from", "serbia", "bram", "Lenka is from Serbia"),
    ("leolani", "be", "robot", "lenka", "I am a robot"),
    ("cat", "be", "pet", "lenka", "cats are pets"),
    ("lenka", "favorite-color", "blue", "lenka", "your favorite color is blue"),
    ("lenka's sister", "like", "pizza", "lenka", "your sister likes pizza"),
    ("lenka's sister", "like", "pizza", "bram", "Lenka's sister likes pizza"),
    ("bram", "laugh", "", "lenka", "Bram is laughing"),
    ("selene", "live-in", "new york", "lenka", "Selene lives in New York"),
])
def test_claims_agree_in_person_and_number(phraser, subject, predicate, obj, speaker, expected):
    assert phraser.claim(subject, predicate, obj, speaker=speaker) == expected


@pytest.mark.parametrize("subject, expected", [
    ("leolani", "I do not like cats"), ("lenka", "you do not like cats"),
    ("bram", "Bram does not like cats"), ("dog", "dogs do not like cats"),
])
def test_negation_agrees_for_first_second_third_person_and_plural(phraser, subject, expected):
    assert phraser.claim(subject, "like", "cat", speaker="lenka", polarity=-1) == expected


def test_uncertain_claims_are_hedged(phraser):
    assert phraser.claim("bram", "like", "cat", "lenka", certainty=0.75) == "Bram probably likes cats"
    assert phraser.claim("bram", "be-from", "mexico", "lenka", certainty=0.5) == "Bram may be from Mexico"


def test_counts_use_number_agreement(phraser):
    assert phraser.count(1, "person") == "1 person" and phraser.count(2, "person") == "2 people"


def test_seen_objects_get_articles_and_a_list(phraser):
    assert phraser.saw(["rabbit", "panda"]) == "I saw a rabbit and a panda."
    assert phraser.saw(["cat"], just_now=True) == "Guess what? I just saw a cat!"


def test_know_person_and_trust_use_pronouns(phraser):
    assert phraser.know_person("lenka", "female") == "Yes I know her, she is a very good friend of mine."
    assert phraser.trust("lenka", 0.8, "female") == "I believe her."


@pytest.mark.parametrize("entity, predicate, expected", [
    ("lenka", "be-from", "Where are you from?"), ("bram", "be-from", "Where is Bram from?"),
    ("lenka", "work-as", "What do you do for a living?"), ("bram", "work-as", "What does Bram do for a living?"),
    ("lenka", "name", "What is your name?"),
])
def test_gaps_become_grammatical_questions(phraser, entity, predicate, expected):
    assert phraser.gap_question(m.Gap(entity, predicate, "subject", "location"), speaker="lenka") == expected


def test_answer_names_the_source_relative_to_the_speaker(phraser):
    answer = m.ClaimAnswer("c", "lenka", "be-from", "the netherlands", (mention("lenka"),))
    assert phraser.answer(understand("where am I from"), [answer], speaker="lenka") == "You are from the Netherlands, you said."
    answer = m.ClaimAnswer("c", "lenka", "be-from", "serbia", (mention("lenka"),))
    assert phraser.answer(understand("where is Lenka from"), [answer], speaker="bram") in (
        "Lenka is from Serbia, Lenka said.", "Lenka is from Serbia, says Lenka.")


def test_empty_answers_say_what_is_not_known(phraser):
    assert phraser.answer(understand("have you seen a cat"), [], speaker="lenka") == "No, I have never seen a cat."
    assert phraser.answer(understand("where is Bram from"), [], speaker="lenka") in (
        "I don't know where Bram is from.", "I have no idea where Bram is from.")


def test_cardinality_conflict_gives_each_value_with_its_source(phraser):
    t = thoughts(cardinality_conflicts=(m.ValueSources("romantic movie", ("lenka",), "c1"),
                                        m.ValueSources("science fiction movie", ("bram",), "c2")))
    text = phraser.thought_options(t, "selene", ("bram", "like", "romantic movie"))[0]
    assert text.startswith("I am surprised. Bram likes romantic movies, ")
    assert "Lenka" in text and "Bram likes science fiction movies, " in text


def test_negation_conflict_names_believer_and_denier(phraser):
    t = thoughts(negation_conflicts=(mention("lenka"), mention("selene", NEGATIVE)))
    assert phraser.thought_options(t, "bram", ("bram", "laugh", ""))[0] == \
        "Lenka thinks that you are laughing, but Selene says you are not."
    assert phraser.thought_options(t, "selene", ("bram", "laugh", ""))[0] == \
        "Lenka thinks that Bram is laughing, but you say he is not."


def test_thoughts_about_new_origin_overlaps_and_repeats(phraser):
    new = thoughts(entity_novelty=m.EntityNovelty(False, True))
    assert phraser.thoughts(new, "selene", ("selene", "be-from", "serbia")) == "Nice, I did not know anybody from Serbia yet."
    repeat = thoughts(statement_novelty=(mention("lenka"),), overlaps=(m.Overlap("bram", "subject", ("bram",)),),
                      overlap_count=1)
    assert phraser.thoughts(repeat, "lenka", ("lenka", "be-from", "mexico")) == \
        "You told me that you are from Mexico. Now I know 2 people from Mexico."
