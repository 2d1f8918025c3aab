"""The story grammar reads events, states and belief questions by structure, in any wording."""

import pytest

from leolani_cli.language.events import Narration, StoryQuestion, asks_why, parse_story


@pytest.mark.parametrize("text, kind, agents, place", [
    ("Sally walked into the kitchen.", "move", ["Sally"], "kitchen"),
    ("Tom and Lisa ran back to the big hall.", "move", ["Tom", "Lisa"], "big hall"),
    ("Later on she headed to the attic.", "move", ["she"], "attic"),
    ("Peter reached the station.", "move", ["Peter"], "station"),
    ("Anne stepped out of the garage.", "exit", ["Anne"], "garage"),
    ("Then Anne went out.", "exit", ["Anne"], None),
    ("Bob quit the office quietly.", "exit", ["Bob"], "office"),
])
def test_movements_in_other_words(text, kind, agents, place):
    story = parse_story(text)
    assert isinstance(story, Narration) and story.kind == kind
    assert [a.label for a in story.agents] == agents
    assert (story.place.label if story.place else None) == place


@pytest.mark.parametrize("text, kind, thing, place", [
    ("Sally placed the marble inside the wicker basket.", "place", "marble", "wicker basket"),
    ("Anne shifted the marble to the box.", "place", "marble", "box"),
    ("Kim hid the key under the mat.", "place", "key", "mat"),
    ("Joe grabbed the red apple.", "take", "red apple", None),
    ("Joe set down the red apple there.", "drop", "red apple", None),
    ("Joe threw away the apple.", "drop", "apple", None),
])
def test_placements_and_transfers(text, kind, thing, place):
    story = parse_story(text)
    assert isinstance(story, Narration) and story.kind == kind
    assert story.thing.label == thing
    assert (story.place.label if story.place else None) == place


def test_giving_with_and_without_to():
    one = parse_story("Mia passed the ball to Lars.")
    two = parse_story("Mia handed Lars the ball.")
    assert (one.kind, one.thing.label, one.recipient.label) == ("give", "ball", "Lars")
    assert (two.kind, two.thing.label, two.recipient.label) == ("give", "ball", "Lars")


def test_leave_is_left_for_the_dialogue_to_read_as_a_departure_or_a_drop():
    assert parse_story("Ben left the umbrella.").kind == "leave"


def test_states_negated_and_open():
    assert parse_story("The coin is inside the jar.").place.label == "jar"
    gone = parse_story("Eva is not in the study anymore.")
    assert gone.negated and gone.place.label == "study"
    open_ = parse_story("Eva is either at the bakery or in the library.")
    assert [p.label for p in open_.alternatives] == ["bakery", "library"]


@pytest.mark.parametrize("text, holders, target, time", [
    ("Where would Sally search for the marble?", ["Sally"], "marble", "now"),
    ("Where does Anne believe the marble is?", ["Anne"], "marble", "now"),
    ("Where does Anne think Sally will look for the marble?", ["Anne", "Sally"], "marble", "now"),
    ("Where does Tom suppose that Lisa thinks that Kim believes the key is?", ["Tom", "Lisa", "Kim"], "key", "now"),
    ("Where is the marble actually?", [], "marble", "reality"),
    ("Where was the marble at first?", [], "marble", "beginning"),
    ("Where is Sally?", [], "Sally", "now"),
])
def test_questions_of_belief_at_any_depth(text, holders, target, time):
    q = parse_story(text)
    assert isinstance(q, StoryQuestion) and q.kind == "where"
    assert [h.label for h in q.holders] == holders
    assert (q.target.label, q.time) == (target, time)


def test_yes_no_and_carrying_questions():
    assert parse_story("Is Eva at the bakery?").kind == "whether"
    assert parse_story("What is Joe holding?").kind == "carrying"


def test_the_dialogues_own_sentences_are_not_stories():
    for text in ("Where is Bram from?", "I am from Serbia.", "I went to the kitchen.", "Bram likes cats.",
                 "Do you know Bram?", "Where do you live?"):
        assert parse_story(text) is None, text


def test_why_is_asked_in_several_ways():
    assert asks_why("Why?") and asks_why("How come?") and not asks_why("Why is Bram here?")


def test_a_possessive_name_is_a_determiner():
    story = parse_story("Anne put Sally's marble in her box.")
    assert (story.thing.label, story.place.label) == ("marble", "box")
