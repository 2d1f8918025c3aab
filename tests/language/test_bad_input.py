"""Bad input never raises: the act is "other" and the reply is graceful."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from leolani_cli.dialogue.language import NO_OBJECT, Speech
from leolani_cli.language import Act, Context
from leolani_cli.language.understanding import analyse

BAD = ["", "   \t\n", "?!...,;", "a" * 10_000, "🙂🙂🙂", "привет как дела", "你好吗",
       "SELECT ?s WHERE { ?s ?p ?o }", "'; DROP TABLE claims; --", '"unbalanced', "'''", "\x00\x01"]


@pytest.mark.parametrize("text", BAD)
def test_bad_input_is_other(text):
    analysis = analyse(text, Context())
    assert analysis.act is Act.OTHER


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=200))
def test_random_text_never_breaks_the_parser_or_the_generator(text):
    analysis = analyse(text, Context(speaker="lenka", recent_people=("bram",), in_view=("cat",)))
    speech = Speech()
    for triple in analysis.triples:
        subject = None if triple.subject.asked else triple.subject.label
        obj = None if triple.object.asked else (triple.object.label or NO_OBJECT)
        if subject is None and obj is None:
            continue
        reply = speech.say("answer_unknown", question=speech.embedded_question(
            analysis.wh, subject, triple.predicate, obj, listener="lenka"))
        assert isinstance(reply, str) and reply.endswith(".")


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(["I", "you", "my", "sister", "like", "cats", "and", "not", "is", "from",
                                 "what", "who", "do", "the", "a", "'s", "to", "can", "Bram", "think", "that",
                                 "where", "never", "been", "going"]), max_size=12))
def test_random_word_salad_never_breaks_the_parser(words):
    analysis = analyse(" ".join(words), Context())
    for triple in analysis.triples:
        assert isinstance(triple.predicate, str)


@settings(max_examples=200, deadline=None)
@given(st.text(min_size=0, max_size=30), st.sampled_from(["be-from", "like", "live-in", "name", "see", "bite"]),
       st.text(max_size=30), st.integers(-1, 1))
def test_random_labels_never_break_the_claim_phrasing(subject, predicate, obj, polarity):
    text = Speech().claim(subject or "x", predicate, obj, listener="lenka", negative=polarity < 0,
                          kind=lambda label: len(label) % 2 == 0, proper=lambda label: len(label) % 3 == 0)
    assert isinstance(text, str)


def test_going_to_future_is_understood_not_swallowed_by_the_safety_net():
    # Found by the word-salad property test: this clause shape raised inside the parser, and
    # understand()'s safety net turned a plain statement into "other".
    from leolani_cli.language import Context, understand

    analysis = understand("I am going to eat pizza", Context(speaker="lenka"))
    assert analysis.act.value == "statement"
    assert [t.lab() for t in analysis.triples] == [("lenka", "eat", "pizza")]
