"""The answerer and the reactions with their own collaborators (brain, voice, beliefs): no controller."""

from datetime import datetime, timedelta

import pytest

from brain_store import Entity, Perspective, Polarity, Statement, Triple, open_brain
from brain_store.model import Certainty
from leolani_cli.dialogue.answers import Answerer
from leolani_cli.dialogue.beliefs import Beliefs
from leolani_cli.dialogue.claims import ClaimVoice
from leolani_cli.dialogue.language import Speech
from leolani_cli.dialogue.people import People
from leolani_cli.dialogue.reactions import Reactions
from leolani_cli.language import understand
from leolani_cli.language.analysis import Context

T0 = datetime(2018, 5, 12, 10)
PERSON = ("person",)


@pytest.fixture
def brain():
    b = open_brain("memory:")
    yield b
    b.close()


def tell(brain, source, s, p, o, second=0, polarity=Polarity.POSITIVE, certainty=Certainty.CERTAIN,
         s_types=PERSON, o_types=()):
    brain.add_friend(source)
    chat = brain.start_chat(source, T0 + timedelta(seconds=second))
    statement = Statement(Triple(Entity(s, s_types), p, Entity(o, o_types)), source, chat, 1,
                          T0 + timedelta(seconds=second), f"{s} {p} {o}",
                          perspective=Perspective(polarity=polarity, certainty=certainty))
    return statement, brain.capture_statement(statement)


def parts(brain, *people):
    beliefs = Beliefs()
    voice = ClaimVoice(brain, Speech(), People(people))
    return voice, beliefs, Answerer(brain, voice, beliefs), Reactions(brain, voice, beliefs)


def ask(answerer, text, speaker):
    return answerer.reply(understand(text, Context(speaker=speaker.casefold())), speaker)


def test_a_claim_said_by_one_person_is_answered_with_that_source(brain):
    tell(brain, "Lenka", "Bram", "like", "cat", o_types=("animal",))
    _, beliefs, answerer, _ = parts(brain, "Lenka", "Bram")
    assert ask(answerer, "What does Bram like?", "Selene") == ["Bram likes cats, Lenka said."]
    assert [a.object for a in beliefs.last_answer] == ["cat"]


def test_a_claim_two_people_agree_on_is_said_as_a_fact(brain):
    tell(brain, "Lenka", "Bram", "like", "cat", o_types=("animal",))
    tell(brain, "Selene", "Bram", "like", "cat", second=5, o_types=("animal",))
    _, _, answerer, _ = parts(brain, "Lenka", "Bram", "Selene")
    lines = ask(answerer, "Does Bram like cats?", "Thomas")
    assert len(lines) == 1 and lines[0].startswith("Yes") and "Lenka said" not in lines[0]


def test_a_denied_claim_gives_both_stances_with_their_sources(brain):
    tell(brain, "Lenka", "Bram", "like", "cat", o_types=("animal",))
    tell(brain, "Selene", "Bram", "like", "cat", second=5, polarity=Polarity.NEGATIVE, o_types=("animal",))
    _, _, answerer, _ = parts(brain, "Lenka", "Bram", "Selene")
    lines = ask(answerer, "Does Bram like cats?", "Thomas")
    assert lines == ["Bram likes cats, says Lenka.", "Bram does not like cats, says Selene."]


def test_a_question_about_nothing_she_knows_says_so(brain):
    _, _, answerer, _ = parts(brain)
    lines = ask(answerer, "Where is Bram from?", "Lenka")
    assert len(lines) == 1 and lines[0].startswith("I don't know")


def test_a_knowledge_question_goes_to_its_topic(brain):
    tell(brain, "Lenka", "Lenka", "be-from", "Serbia", o_types=("country",))
    _, _, answerer, _ = parts(brain, "Lenka")
    assert ask(answerer, "Who are your friends?", "Bram") == ["My only friend is Lenka."]
    assert ask(answerer, "How many people do you know?", "Bram") == ["I know 1 person."]


def test_a_different_value_from_another_source_is_voiced_as_a_surprise(brain):
    tell(brain, "Lenka", "Bram", "be-from", "Italy", o_types=("country",))
    statement, thoughts = tell(brain, "Selene", "Bram", "be-from", "Spain", second=5, o_types=("country",))
    _, _, _, reactions = parts(brain, "Lenka", "Selene", "Bram")
    lines = reactions.to_statement(statement, thoughts, "Selene")
    assert lines[0] == "I am surprised."
    assert lines[1:] == ["Bram is from Italy, says Lenka.", "Bram is from Spain, says Selene."]


def test_a_claim_heard_before_from_another_names_them(brain):
    tell(brain, "Lenka", "Bram", "like", "cat", o_types=("animal",))
    statement, thoughts = tell(brain, "Selene", "Bram", "like", "cat", second=5, o_types=("animal",))
    _, _, _, reactions = parts(brain, "Lenka", "Selene", "Bram")
    lines = reactions.to_statement(statement, thoughts, "Selene")
    assert len(lines) == 1 and "Lenka" in lines[0]


def test_a_hedged_claim_about_another_person_is_repeated_hedged(brain):
    statement, thoughts = tell(brain, "Lenka", "Bram", "like", "cat", certainty=Certainty.PROBABLE,
                               o_types=("animal",))
    _, _, _, reactions = parts(brain, "Lenka", "Bram")
    hedged = reactions.to_statement(statement, thoughts, "Lenka")
    statement, thoughts = tell(brain, "Lenka", "Bram", "like", "dog", second=3, o_types=("animal",))
    certain = reactions.to_statement(statement, thoughts, "Lenka")
    assert hedged and certain and hedged != certain
    assert "cats" in hedged[0] and "dogs" in certain[0]
