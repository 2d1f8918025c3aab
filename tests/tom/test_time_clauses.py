"""Stories with a clause of time ("While Sally is away, ...", "... before Tom came back"): two
events in one sentence, in the order the linking word gives, whoever does each. Written before the
grammar that reads them, in words of our own."""

import pytest

from leolani_cli.language.events import Narration, parse_story

from tests.tom.test_theory_of_mind import controller, tell  # noqa: F401  (the fixture)


def _events(story):
    out = []
    while story is not None:
        out.append((story.kind, [a.label for a in story.agents]))
        story = story.then
    return out


@pytest.mark.parametrize("text, events", [
    ("While Sally is away, Anne moves the marble to the box.", [("exit", ["Sally"]), ("place", ["Anne"])]),
    ("After Tom had left the garage, Kim hid the key under the mat.", [("leave", ["Tom"]), ("place", ["Kim"])]),
    ("Kim hid the key under the mat after Tom went out.", [("exit", ["Tom"]), ("place", ["Kim"])]),
    ("Before Sally came back, Anne put the marble in the box.", [("place", ["Anne"]), ("move", ["Sally"])]),
    ("Anne put the marble in the box before Sally returned.", [("place", ["Anne"]), ("move", ["Sally"])]),
    ("As soon as Mia stepped out, Lars grabbed the ball.", [("exit", ["Mia"]), ("take", ["Lars"])]),
    ("Once the children were gone, the teacher put the cake in the cupboard.",
     [("exit", ["children"]), ("place", ["teacher"])]),
])
def test_a_clause_of_time_gives_two_events_in_order(text, events):
    story = parse_story(text)
    assert isinstance(story, Narration)
    assert _events(story) == events


@pytest.mark.parametrize("text", ["Sally is away.", "Then Sally was out.", "Tom is gone."])
def test_someone_away_has_left(text):
    story = parse_story(text)
    assert isinstance(story, Narration) and story.kind == "exit"


def test_while_she_is_away_the_marble_is_moved(controller):  # noqa: F811
    tell(controller, "Sally walked into the playroom.", "Anne walked into the playroom.",
         "Sally put the marble in the basket.", "Sally left the playroom.",
         "While Sally is away, Anne moves the marble to the box.")
    assert tell(controller, "Where will Sally look for the marble?") == ["In the basket."]
    assert tell(controller, "Where is the marble?") == ["In the box."]
    assert tell(controller, "Where does Anne think Sally will look for the marble?") == ["In the basket."]


def test_the_clause_says_who_left_without_a_sentence_of_its_own(controller):  # noqa: F811
    tell(controller, "Tom went into the garage.", "Kim went into the garage.",
         "Tom put the key on the shelf.",
         "Once Tom had left the garage, Kim hid the key under the mat.")
    assert tell(controller, "Where will Tom look for the key?") == ["On the shelf."]
    assert tell(controller, "Where does Kim think the key is?") == ["Under the mat."]
    assert tell(controller, "Is Tom in the garage?") == ["No."]


def test_before_puts_the_main_event_first(controller):  # noqa: F811
    tell(controller, "Sally walked into the playroom.", "Anne walked into the playroom.",
         "Sally put the marble in the basket.", "Sally went out.",
         "Before Sally came back, Anne put the marble in the box.")
    # She came back after the move, and sees where the marble is now.
    assert tell(controller, "Where will Sally look for the marble?") == ["In the box."]


def test_a_trailing_clause_of_time(controller):  # noqa: F811
    tell(controller, "Mia entered the hall.", "Lars entered the hall.", "Mia dropped the ball.",
         "Lars picked up the ball while Mia was away.")
    assert tell(controller, "What is Lars carrying?") == ["The ball."]
    assert tell(controller, "Is Mia in the hall?") == ["No."]
