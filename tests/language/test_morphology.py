"""Articles, plurals and counts: one morphology module, articles by sound (CMU Pronouncing Dictionary)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from leolani_cli.language import article_table, morphology
from leolani_cli.language.grammar import load_grammar


@pytest.fixture(scope="module")
def cmu_sounds() -> dict[str, bool]:
    """Every word of the CMU Pronouncing Dictionary: does its first pronunciation start with a vowel?"""
    return article_table.first_sounds(article_table.dictionary_path().read_text(encoding="utf-8"))


@pytest.mark.parametrize("phrase, article", [
    ("uniform", "a"), ("hour", "an"), ("honest man", "an"), ("university", "a"), ("one", "a"),
    ("one-eyed cat", "a"), ("MRI", "an"), ("FBI agent", "an"), ("European", "a"), ("heir", "an"),
    ("unicorn", "a"), ("apple", "an"), ("orange", "an"), ("ewe", "a"), ("x-ray", "an"), ("UFO", "a"),
    ("NASA probe", "a"), ("owl", "an"), ("rabbit", "a"), ("umbrella", "an"), ("user", "a"), ("8", "an"),
    ("11", "an"), ("110", "a"), ("18000", "an"), ("teddy bear", "a"),
])
def test_indefinite_article_goes_by_the_first_sound(phrase, article):
    assert morphology.indefinite_article(phrase) == article
    assert morphology.with_article(phrase) == f"{article} {phrase}"


@pytest.mark.parametrize("word, article", [
    # Not in the dictionary: the lexicon's spelling rules guess.
    ("unixification", "a"), ("eurovisionary", "a"), ("oomphalicious", "an"), ("blorptastic", "a"),
    ("XKCD", "an"), ("LPG", "an"), ("BMX", "a"), ("SPQR", "an"),
])
def test_words_the_dictionary_lacks_get_the_spelling_rules_guess(cmu_sounds, word, article):
    assert word.lower() not in cmu_sounds
    assert morphology.indefinite_article(word) == article


def test_every_dictionary_word_gets_the_article_of_its_sound(cmu_sounds):
    # The whole dictionary, not a sample: the exceptions table plus the rules must agree with it.
    wrong = [w for w, vowel in cmu_sounds.items() if w[:1].isalpha()
             and (morphology.indefinite_article(w) == "an") != vowel]
    assert wrong == []


def test_the_exceptions_table_is_the_one_the_dictionary_and_rules_give():
    expected = article_table.table_text(article_table.dictionary_path().read_text(encoding="utf-8"),
                                        load_grammar().articles)
    assert morphology.ARTICLE_EXCEPTIONS.read_text(encoding="utf-8") == expected, \
        "stale: run python -m leolani_cli.language.article_table"


@settings(max_examples=300, deadline=None)
@given(st.data())
def test_any_dictionary_word_before_a_noun_decides_the_article(cmu_sounds, data):
    word = data.draw(st.sampled_from(sorted(w for w in cmu_sounds if w.isalpha())))
    phrase = f"{word} cat"
    assert morphology.with_article(phrase) == ("an " if cmu_sounds[word] else "a ") + phrase


@pytest.mark.parametrize("noun, expected", [
    ("person", "people"), ("child", "children"), ("fish", "fish"), ("mouse", "mice"), ("sheep", "sheep"),
    ("analysis", "analyses"), ("cactus", "cactuses"), ("science fiction movie", "science fiction movies"),
    ("woman", "women"), ("city", "cities"), ("knife", "knives"), ("box", "boxes"), ("tooth", "teeth"),
    ("criterion", "criteria"), ("thing", "things"), ("claim", "claims"), ("Person", "People"),
])
def test_plurals_of_hard_nouns(noun, expected):
    assert morphology.plural(noun) == expected
    assert morphology.plural(noun, 1) == noun


NOUNS = ["cat", "dog", "rabbit", "movie", "claim", "thing", "person", "friend", "chat", "mention", "observation",
         "city", "bus", "church", "wolf", "hero", "day", "baby", "glass", "potato", "leaf", "man", "goose"]


@given(st.sampled_from(NOUNS), st.integers(0, 10_000))
def test_counts_agree_with_their_number(noun, n):
    text = morphology.count(n, noun)
    number, _, said = text.partition(" ")
    assert number == str(n)
    assert said == (noun if n == 1 else morphology.plural(noun))
    assert (said == noun) == (n == 1) or noun in ("sheep", "fish")
    assert morphology.is_plural_noun(said) == (n != 1)


def test_plural_nouns_are_recognised_for_agreement():
    assert all(morphology.is_plural_noun(w) for w in ("cats", "people", "children", "men", "mice"))
    assert not any(morphology.is_plural_noun(w) for w in ("cat", "person", "fish", "bus", "news"))


@pytest.mark.parametrize("noun", ["children", "geese", "cats", "women"])
def test_a_noun_already_plural_stays_as_it_is_in_the_plural(noun):
    assert morphology.plural(noun, 2) == noun


def test_a_noun_the_same_in_both_numbers_is_kept():
    assert morphology.plural("sheep", 3) == "sheep"
    assert morphology.plural("child", 2) == "children"
