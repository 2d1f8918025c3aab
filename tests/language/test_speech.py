"""The one English generator, `Speech`: templates, claims relative to listener and robot, embedded questions."""

from __future__ import annotations

import pytest

from leolani_cli.dialogue.language import NO_OBJECT, Speech, display_label, join_names, with_article

KINDS = {"rabbit", "cat", "dog", "pet", "romantic movie", "science fiction movie", "person"}
NAMES = {"bram", "lenka", "selene", "piek", "the-netherlands", "new york", "serbia", "mexico", "Bram", "New York"}


def kind(label: str) -> bool:
    return label in KINDS


def proper(label: str) -> bool:
    return label in NAMES


@pytest.fixture
def speech() -> Speech:
    return Speech(seed=7)


def claim(speech: Speech, s: str, p: str, o: str, **options) -> str:
    return speech.claim(s, p, o, kind=kind, proper=proper, **options)


@pytest.mark.parametrize("subject, predicate, obj, listener, expected", [
    ("bram", "like", "rabbit", "lenka", "Bram likes rabbits"),
    ("rabbit", "bite", NO_OBJECT, "lenka", "Rabbits bite"),
    ("bram", "like", "rabbit", "bram", "You like rabbits"),
    ("leolani", "like", "rabbit", "lenka", "I like rabbits"),
    ("lenka", "be-from", "the-netherlands", "lenka", "You are from the Netherlands"),
    ("lenka", "be-from", "serbia", "bram", "Lenka is from Serbia"),
    ("selene", "live-in", "new york", "lenka", "Selene lives in New York"),
    ("cat", "be", "pet", "lenka", "Cats are pets"),
    ("leolani", "be", "robot", "lenka", "I am a robot"),
    ("bram", "be", "owl", "lenka", "Bram is an owl"),
    ("shirt", "be", "lovely", "lenka", "Shirt is lovely"),
    ("bram", "like", "science fiction movie", "lenka", "Bram likes science fiction movies"),
    ("bram", "know", "lenka", "lenka", "Bram knows you"),
    ("bram", "know", "leolani", "lenka", "Bram knows me"),
    ("lenka's sister", "like", "pizza", "lenka", "Your sister likes pizza"),
    ("lenka's sister", "like", "pizza", "bram", "Lenka's sister likes pizza"),
    ("leolani's friend", "be-from", "mexico", "bram", "My friend is from Mexico"),
])
def test_claims_agree_in_person_and_number_relative_to_listener_and_robot(speech, subject, predicate, obj,
                                                                          listener, expected):
    assert claim(speech, subject, predicate, obj, listener=listener) == expected


@pytest.mark.parametrize("subject, expected", [
    ("leolani", "I do not like cats"), ("lenka", "You do not like cats"),
    ("bram", "Bram does not like cats"), ("dog", "Dogs do not like cats"),
])
def test_negation_agrees_for_first_second_third_person_and_plural(speech, subject, expected):
    assert claim(speech, subject, "like", "cat", negative=True, listener="lenka") == expected


def test_negated_be_particles(speech):
    assert claim(speech, "bram", "be-from", "serbia", negative=True) == "Bram is not from Serbia"
    assert claim(speech, "leolani", "be-from", "serbia", negative=True) == "I am not from Serbia"


def test_clause_keeps_names_capitalised_and_common_nouns_not(speech):
    assert speech.clause("rabbit", "bite", NO_OBJECT, kind=kind) == "rabbits bite"
    assert speech.clause("bram", "like", "cat", kind=kind, proper=proper) == "Bram likes cats"
    assert speech.clause("leolani", "like", "cat", kind=kind) == "I like cats"


@pytest.mark.parametrize("wh, subject, predicate, obj, expected", [
    (None, "piek", "be-from", None, "where Piek is from"),
    ("where", "lenka", "work-at", None, "where you work"),
    (None, "lenka", "live-in", None, "where you live"),
    (None, "bram", "like", None, "what Bram likes"),
    ("what", "cat", "eat", None, "what cats eat"),
    (None, None, "like", "cat", "who likes cats"),
    ("who", None, "be-from", "mexico", "who is from Mexico"),
    (None, None, "know", "lenka", "who knows you"),
    (None, "bram", "like", "dog", "whether Bram likes dogs"),
    (None, "cat", "bite", NO_OBJECT, "whether cats bite"),
    (None, "lenka", "be-from", "serbia", "whether you are from Serbia"),
])
def test_embedded_questions_of_each_kind(speech, wh, subject, predicate, obj, expected):
    assert speech.embedded_question(wh, subject, predicate, obj, listener="lenka", kind=kind, proper=proper) == expected


def test_embedded_question_in_the_unknown_answer(speech):
    question = speech.embedded_question(None, "cat", "bite", NO_OBJECT, kind=kind, proper=proper)
    assert speech.say("answer_unknown", question=question) == "I don't know whether cats bite."


def test_yes_no_answers_put_the_answer_before_the_claim(speech):
    yes = speech.yes_no(True, speech.clause("bram", "like", "cat", kind=kind, proper=proper))
    assert speech.say("answer_said", claim=yes, source="Lenka") == "Yes, Bram likes cats, Lenka said."
    no = speech.yes_no(False, speech.clause("lenka", "like", "dog", negative=True, listener="lenka", kind=kind))
    assert no == "No, you do not like dogs"


@pytest.mark.parametrize("text, expected", [
    ("You like cats", "you like cats"), ("Rabbits bite", "rabbits bite"), ("I like cats", "I like cats"),
    ("Bram likes cats", "Bram likes cats"), ("New York is big", "New York is big"), ("Cats bite", "cats bite"),
])
def test_lower_first_keeps_the_robots_I_and_names(speech, text, expected):
    assert speech.lower_first(text, proper=proper) == expected


def test_articles_in_templates_go_by_sound(speech):
    assert speech.say("share_new_object", label="owl") == "Guess what? I just saw an owl!"
    assert speech.say("have_seen", label="uniform") == "Yes I have seen a uniform."
    assert speech.say("never_seen", label="hour glass") == "No I have never seen an hour glass."
    assert with_article("teddy-bear") == "a teddy bear"
    assert speech.say("saw_nothing", kind="animal") == "I have not seen any animals yet."
    assert speech.say("saw_list", things=join_names([with_article(x) for x in ("uniform", "owl", "cat")])) == \
        "I saw a uniform, an owl and a cat."


@pytest.mark.parametrize("n, expected", [(0, "0 people"), (1, "1 person"), (2, "2 people")])
def test_counts(speech, n, expected):
    assert speech.count(n, "person") == expected
    assert speech.say("count_people", count=n) == f"I know {expected}."


def test_brain_summary_counts_each_noun(speech):
    assert speech.brain_summary(1, 2, 1, 0, 3, 1) == \
        "1 claim, 2 mentions, 1 person, 0 friends, 3 chats, 1 observation"
    assert "2 people" in speech.brain_summary(0, 0, 2, 0, 0, 0)


@pytest.mark.parametrize("denied, conflicts, uncertain, expected", [
    (1, 0, 0, "others denied 1 thing she said"),
    (2, 1, 0, "others denied 2 things she said and 1 claim conflicts with what others said"),
    (0, 2, 3, "2 claims conflict with what others said and she was not sure 3 times"),
    (0, 0, 1, "she was not sure 1 time"),
    (0, 0, 0, "I do not know enough"),
])
def test_trust_reasons_agree_with_their_counts(speech, denied, conflicts, uncertain, expected):
    assert speech.trust_reasons("she", denied, conflicts, uncertain) == expected
    assert speech.say("doubt", object="her", reason=expected) == f"I am not sure I believe her: {expected}."


def test_pronouns_by_gender_and_the_name_when_unknown(speech):
    assert speech.pronouns("female") == ("she", "her")
    assert speech.pronouns("male") == ("he", "him")
    assert speech.pronouns(None, "Piek") == ("Piek", "Piek")


def test_display_label_capitalises_names_but_not_their_particles():
    assert display_label("the-netherlands", True) == "the Netherlands"
    assert display_label("vincent van gogh", True) == "Vincent van Gogh"
    assert display_label("teddy-bear", False) == "teddy bear"


def test_same_seed_gives_the_same_choices():
    from leolani_cli.language.grammar import Template

    templates = {"hi": Template("hi", ("person",), ("Hi {person}.", "Hello {person}.", "Hey {person}."))}
    a, b = Speech(3, templates), Speech(3, templates)
    assert [a.say("hi", person="Bram") for _ in range(10)] == [b.say("hi", person="Bram") for _ in range(10)]


def test_unknown_template_or_missing_slot_raises_key_error(speech):
    with pytest.raises(KeyError):
        speech.say("no_such_template")
    with pytest.raises(KeyError):
        speech.say("greet_reply")


def test_every_template_renders_with_its_slots(speech):
    for name, template in speech.templates.items():
        slots = {p: 2 for p in template.params}
        text = speech.say(name, **slots)
        assert "{" not in text and text.strip()


def test_a_chat_says_articles_by_sound(tmp_path):
    # Through the product: what the robot saw, shared and listed, with the article English wants.
    import subprocess
    import sys
    from pathlib import Path

    leolani = str(Path(sys.executable).with_name("leolani"))
    # A clock of its own (one second a line): on the wall clock, the two sightings fell in one
    # second or in two depending on the machine's load, and the list's order with them.
    lines = "@date 2018-05-12T10:30\n@friend Lenka\n[Lenka arrives]\n[sees owl]\n[sees uniform]\nLenka: What did you see?\n"
    done = subprocess.run([leolani, "chat", "--brain", str(tmp_path / "brain")], input=lines,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    said = done.stdout.splitlines()
    assert "L: Guess what? I just saw an owl!" in said
    assert "L: Guess what? I just saw a uniform!" in said
    assert said[-1] == "L: I saw a uniform and an owl."  # the newest first


def test_why_reasons_are_templates_with_articles_by_sound(speech):
    assert speech.say("why_camera_saw", label="owl") == "the camera saw an owl"
    assert speech.say("why_recognised_face", name="Bram") == "recognised Bram's face"
    assert speech.say("why_stance", name="Lenka", other="Selene") == "Lenka took a stance on Selene's claim"
