"""Numbers said in words, of any size (session 9): the lexicon's [number_words] and the ages they say."""

from __future__ import annotations

import pytest

from leolani_cli.language.grammar import load_grammar
from leolani_cli.language.numbers import spoken_number
from tests.language.test_understanding import lab


@pytest.mark.parametrize("words, number", [
    ("sixty", (60, 1)),
    ("seventy-five", (75, 1)),
    ("seventy five years old", (75, 2)),
    ("a hundred and two", (102, 4)),
    ("two thousand three hundred", (2300, 4)),
    ("forty-two", (42, 1)),
    ("90", (90, 1)),
])
def test_number_words_of_any_size_add_up_and_multiply(words, number):
    assert spoken_number(words.split(), load_grammar().number_words) == number


@pytest.mark.parametrize("words", ["a dog", "and ten", "a two", "several", "beagle"])
def test_words_that_say_no_number_are_none(words):
    assert spoken_number(words.split(), load_grammar().number_words) is None


@pytest.mark.parametrize("text, triple", [
    ("Karl is sixty", ("karl", "age", "60")),
    ("My aunt is seventy-three", ("lenka-aunt", "age", "73")),
    ("My aunt is eighty one years old", ("lenka-aunt", "age", "81")),
    ("My grandfather is a hundred and two", ("lenka-grandfather", "age", "102")),
])
def test_an_age_in_number_words_of_any_size_is_an_age(text, triple):
    assert lab(text) == [triple]


@pytest.mark.parametrize("text, triple", [
    ("This is one", ("this", "be", "one")),
    ("My dog is a beagle", ("lenka-dog", "be", "beagle")),
])
def test_what_is_pointed_at_or_a_kind_is_no_age(text, triple):
    assert lab(text) == [triple]
