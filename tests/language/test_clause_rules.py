"""Rules of the clause grammar that issue 9's generalisation set asked for, each tried on sentences
of its own: time phrases anywhere in a clause, lists of any length, hedges anywhere, and adjective
+ preposition predicates that state a feeling."""

from __future__ import annotations

import pytest

from leolani_cli.language.understanding import Context, analyse


def _triples(text: str, speaker: str = "nadia") -> list[tuple[str, str, str]]:
    analysis = analyse(text, Context(speaker=speaker))
    return [(t.subject.text.lower(), t.predicate, t.object.text.lower()) for t in analysis.triples]


@pytest.mark.parametrize("text", [
    "Last winter Tomas climbed Kilimanjaro.",
    "Tomas climbed Kilimanjaro last winter.",
    "Yesterday Tomas climbed Kilimanjaro.",
    "Three years ago Tomas climbed Kilimanjaro.",
    "On Saturday Tomas climbed Kilimanjaro.",
    "Tomas climbed Kilimanjaro in the spring.",
    "This morning, Tomas climbed Kilimanjaro.",
])
def test_a_time_phrase_is_neither_subject_nor_object(text: str) -> None:
    assert _triples(text) == [("tomas", "climb", "kilimanjaro")]


def test_a_fronted_time_phrase_before_the_speaker() -> None:
    assert _triples("Next week I visit Oaxaca.") == [("nadia", "visit", "oaxaca")]


def test_a_time_word_that_is_the_object_stays() -> None:
    assert _triples("Tomas loves the summer.") == [("tomas", "love", "the-summer")]


@pytest.mark.parametrize("text, objects", [
    ("Tomas plays the oboe, the flute and the piano.", ["the-oboe", "the-flute", "the-piano"]),
    ("Tomas speaks Czech, Slovak, Polish and German.", ["czech", "slovak", "polish", "german"]),
    ("Tomas collects stamps, coins, and shells.", ["stamps", "coins", "shells"]),
])
def test_a_list_of_any_length_is_each_of_its_items(text: str, objects: list[str]) -> None:
    assert [o for _, _, o in _triples(text)] == objects


def test_a_list_of_subjects() -> None:
    assert [s for s, _, _ in _triples("Oona, Ilse and Mikko live in Turku.")] == ["oona", "ilse", "mikko"]


@pytest.mark.parametrize("text", [
    "Well, Oona and Ilse live in Turku.",
    "Yesterday, Oona and Ilse moved to Turku.",
])
def test_a_comma_after_an_opener_is_no_list(text: str) -> None:
    assert [s for s, _, _ in _triples(text)] == ["oona", "ilse"]


def test_two_clauses_joined_after_a_comma_stay_two_clauses() -> None:
    assert _triples("I live in Turku, and Ilse works in Espoo.") == [("nadia", "live-in", "turku"),
                                                                       ("ilse", "work-in", "espoo")]


@pytest.mark.parametrize("text", [
    "Mikko probably teaches maths.", "Probably Mikko teaches maths.", "Mikko teaches maths, probably.",
    "Mikko will probably teach maths.",
])
def test_a_hedge_anywhere_lowers_the_certainty(text: str) -> None:
    analysis = analyse(text, Context(speaker="nadia"))
    assert [(t.subject.text, t.predicate, t.object.text) for t in analysis.triples] == [("mikko", "teach", "maths")]
    assert analysis.perspective.certainty < 1.0


def test_afraid_of_is_a_negative_feeling_towards_its_object() -> None:
    analysis = analyse("Ilse is afraid of thunder.", Context(speaker="nadia"))
    assert [(t.subject.text, t.predicate, t.object.text) for t in analysis.triples] == [("ilse", "be-afraid-of", "thunder")]
    assert analysis.perspective.sentiment < 0
    assert analysis.perspective.emotion == "FEAR"


def test_fond_of_is_a_positive_feeling() -> None:
    analysis = analyse("Ilse is fond of opera.", Context(speaker="nadia"))
    assert _triples("Ilse is fond of opera.") == [("ilse", "be-fond-of", "opera")]
    assert analysis.perspective.sentiment > 0


@pytest.mark.parametrize("question, triple", [
    ("What is Ilse afraid of?", ("ilse", "be-afraid-of", "?")),
    ("Who is afraid of thunder?", ("?", "be-afraid-of", "thunder")),
    ("Is Ilse afraid of thunder?", ("ilse", "be-afraid-of", "thunder")),
])
def test_questions_about_a_feeling_reach_the_statements_triple(question: str, triple: tuple[str, str, str]) -> None:
    assert _triples(question) == [triple]


def test_an_adjective_without_a_feeling_keeps_the_copula() -> None:
    assert _triples("Ilse is close to Mikko.")[0][1] != "be-close-to"


@pytest.mark.parametrize("question, holder", [
    ("Is Mikko sure that Ilse sings?", "mikko"),
    ("Is Mikko certain that Ilse sings?", "mikko"),
    ("Does Mikko think that Ilse sings?", "mikko"),
])
def test_a_question_about_someones_perspective_asks_for_their_mention(question: str, holder: str) -> None:
    analysis = analyse(question, Context(speaker="nadia"))
    assert [(t.subject.text, t.predicate) for t in analysis.triples] == [("ilse", "sing")]
    assert analysis.holder == holder


def test_her_own_certainty_is_her_belief_not_a_mention() -> None:
    analysis = analyse("Are you sure that Ilse sings?", Context(speaker="nadia"))
    assert analysis.holder is None and analysis.triples[0].predicate == "sing"


def test_a_time_phrase_after_an_asked_object_is_not_the_object() -> None:
    assert _triples("Which mountain did Tomas climb last winter?") == [("tomas", "climb", "?")]


@pytest.mark.parametrize("text, triple", [
    ("Tomas was born in 1990.", ("tomas", "born-in", "1990")),
    ("Who was born in 1990?", ("?", "born-in", "1990")),
])
def test_a_time_that_is_the_verbs_own_object_stays(text: str, triple: tuple[str, str, str]) -> None:
    assert _triples(text) == [triple]


def test_a_plural_day_is_a_time_noun() -> None:
    assert _triples("Tomas climbed Elbrus on Sundays.") == [("tomas", "climb", "elbrus")]


@pytest.mark.parametrize("text, triple", [
    ("Ilse is interested in geology.", ("ilse", "be-interested-in", "geology")),
    ("Who is interested in geology?", ("?", "be-interested-in", "geology")),
    ("Ilse is tired of winter rain.", ("ilse", "be-tired-of", "winter-rain")),
])
def test_a_participle_with_a_feeling_is_a_feeling_not_a_passive(text: str, triple: tuple[str, str, str]) -> None:
    assert _triples(text) == [triple]


@pytest.mark.parametrize("text, triple", [
    ("My aunt is a pharmacist.", ("nadia-aunt", "be", "pharmacist")),
    ("My neighbour is an architect.", ("nadia-neighbour", "be", "architect")),
    ("Tomas's wife is a pilot.", ("tomas-wife", "be", "pilot")),
    # a name says who the relative is, and an attribute that is no person stays the owner's
    ("My aunt is Zofia.", ("nadia", "aunt", "zofia")),
    ("My hobby is a secret.", ("nadia", "hobby", "secret")),
])
def test_an_indefinite_article_after_a_relative_says_what_the_relative_is(text: str, triple: tuple) -> None:
    assert _triples(text) == [triple]


@pytest.mark.parametrize("text", ["I am not sure, maybe Tomas plays chess.", "I am not sure if perhaps Tomas plays chess."])
def test_a_hedge_inside_a_hedge_is_no_part_of_the_subject(text: str) -> None:
    analysis = analyse(text, Context(speaker="nadia"))
    assert _triples(text) == [("tomas", "play", "chess")]
    assert analysis.perspective.certainty < 1.0


@pytest.mark.parametrize("text, triples", [
    ("I work as a baker, my wife is a pilot.", [("nadia", "work-as", "baker"), ("nadia-wife", "be", "pilot")]),
    ("Tomas does not live in Brno anymore, he lives in Zlin.",
     [("tomas", "live-in", "brno"), ("tomas", "live-in", "zlin")]),
    ("I play the cello, my sister plays the harp, Tomas sings.",
     [("nadia", "play", "the-cello"), ("nadia-sister", "play", "the-harp"), ("tomas", "sing", "")]),
    ("Tomas sings, I play the cello.", [("tomas", "sing", ""), ("nadia", "play", "the-cello")]),
])
def test_clauses_joined_by_a_comma_alone_are_each_a_claim(text: str, triples: list) -> None:
    assert _triples(text) == triples


def test_a_comma_spliced_clause_keeps_its_own_polarity() -> None:
    analysis = analyse("Tomas does not live in Brno anymore, he lives in Zlin.", Context(speaker="nadia"))
    assert [t.perspective.polarity for t in analysis.triples] == [-1, 1]


@pytest.mark.parametrize("text, triples", [
    ("Tomas speaks Czech, Slovak and German.", [("tomas", "speak", "czech"), ("tomas", "speak", "slovak"),
                                                ("tomas", "speak", "german")]),
    ("My cousin, Tomas, lives in Zlin.", [("tomas", "live-in", "zlin"), ("nadia", "cousin", "tomas")]),
    ("Tomas lives in Zlin, you know.", [("tomas", "live-in", "zlin")]),
    ("I am not sure, maybe Tomas plays chess.", [("tomas", "play", "chess")]),
    ("Well, Tomas lives in Zlin.", [("tomas", "live-in", "zlin")]),
])
def test_a_comma_that_ends_no_clause_is_read_as_before(text: str, triples: list) -> None:
    assert _triples(text) == triples


@pytest.mark.parametrize("text, triples", [
    ("I live in Lyon with my husband and three kids.",
     [("nadia", "live-in", "lyon"), ("nadia", "live-with", "nadia-husband"), ("nadia", "live-with", "three-kids")]),
    ("I play chess with my father.", [("nadia", "play", "chess"), ("nadia", "play-with", "nadia-father")]),
    ("I go climbing with my colleagues.", [("nadia", "go", "climbing"), ("nadia", "go-with", "nadia-colleagues")]),
    ("I have a flat with a balcony.", [("nadia", "have", "flat-with-a-balcony")]),  # what a thing comes with
    ("I drink tea with honey.", [("nadia", "drink", "tea-with-honey")]),
])
def test_the_people_one_does_something_with_are_a_claim_of_their_own(text: str, triples: list) -> None:
    assert _triples(text) == triples


def test_a_question_about_who_one_does_something_with_asks_for_them() -> None:
    analysis = analyse("Who do I play chess with?", Context(speaker="nadia"))
    assert [(t.subject.text, t.predicate, t.object.text) for t in analysis.triples] == [("nadia", "play-with", "?")]


@pytest.mark.parametrize("text, triples", [
    ("Two dogs bark.", [("two-dogs", "bark", "")]),
    ("I have two kids and a cat.", [("nadia", "have", "two-kids"), ("nadia", "have", "cat")]),
])
def test_what_follows_a_number_is_a_noun(text: str, triples: list) -> None:
    assert _triples(text) == triples


@pytest.mark.parametrize("text, triples", [
    ("We have a boat.", [("nadia", "have", "boat")]),
    ("We live in Lyon.", [("nadia", "live-in", "lyon")]),
    ("Our dog Rex barks.", [("rex", "bark", ""), ("nadia-dog", "name", "rex")]),
    ("Emil and I are neighbours. We play chess.", [("emil", "be", "neighbours"), ("nadia", "be", "neighbours"),
                                                   ("emil", "play", "chess"), ("nadia", "play", "chess")]),
])
def test_we_is_the_group_the_speaker_was_named_in_else_the_speaker(text: str, triples: list) -> None:
    assert _triples(text) == triples


@pytest.mark.parametrize("text, triples", [
    ("I love gardening and baking cakes.", [("nadia", "love", "gardening"), ("nadia", "love", "baking-cakes")]),
    ("Tomas enjoys hiking, cycling and reading books.",
     [("tomas", "enjoy", "hiking"), ("tomas", "enjoy", "cycling"), ("tomas", "enjoy", "reading-books")]),
    ("I like swimming in the sea.", [("nadia", "like", "swimming-in-the-sea")]),
])
def test_activities_joined_are_each_one_thing(text: str, triples: list) -> None:
    assert _triples(text) == triples
