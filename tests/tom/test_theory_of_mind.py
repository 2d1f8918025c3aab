"""Her theory of mind through the dialogue's port: stories in other words than the benchmarks',
told to a real brain, and what each person therefore believes."""

import pytest

from brain_store import open_brain
from brain_store.namespaces import SPARQL_PREFIXES
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, FaceLeaves, ObjectSeen, Utterance, said
from leolani_cli.dialogue.why import explain


@pytest.fixture
def controller():
    with open_brain("memory:") as brain:
        c = Controller(brain, TranscriptClock())
        c.befriend("Lenka")
        yield c


def tell(controller, *lines):
    out = []
    for line in lines:
        controller.clock.tick()
        out.append(" ".join(said(controller.handle(Utterance(line, speaker="Lenka")))))
    return out


SALLY_ANNE = (
    "Sally walked into the playroom.",
    "Anne walked into the playroom.",
    "Sally put the marble in the basket.",
    "Sally left the playroom.",
    "Anne shifted the marble to the box.",
)


def test_the_false_belief_task_told_in_other_words(controller):
    assert tell(controller, *SALLY_ANNE) == [""] * 5  # a story is listened to
    assert tell(controller, "Where would Sally search for the marble?") == ["In the basket."]
    assert tell(controller, "Where does Anne believe the marble is?") == ["In the box."]
    assert tell(controller, "Where is the marble actually?") == ["In the box."]
    assert tell(controller, "Where was the marble at first?") == ["In the basket."]


def test_second_order_follows_who_saw_whom_leave(controller):
    tell(controller, *SALLY_ANNE)
    # Anne saw Sally leave: she knows Sally still thinks it is in the basket.
    assert tell(controller, "Where does Anne think Sally will look for the marble?") == ["In the basket."]
    # Sally did not see the move, so she thinks Anne would look where she put it.
    assert tell(controller, "Where does Sally think that Anne would search for the marble?") == ["In the basket."]


def test_coming_back_into_the_room_shows_where_things_are(controller):
    tell(controller, *SALLY_ANNE, "Afterwards Sally came back to the playroom.")
    assert tell(controller, "Where will Sally look for the marble?") == ["In the box."]
    assert tell(controller, "Where does Anne think that Sally searches for the marble?") == ["In the box."]


def test_why_gives_the_evidence_and_so_does_slash_why(controller):
    tell(controller, *SALLY_ANNE)
    tell(controller, "Where would Sally search for the marble?")
    evidence = "Sally thinks the marble is in the basket: she left the playroom before Anne shifted the marble to the box"
    assert tell(controller, "Why?") == [evidence + "."]
    assert explain(controller)["reason"] == evidence


def test_a_belief_is_stored_as_the_persons_perspective_with_its_evidence(controller):
    tell(controller, *SALLY_ANNE, "Where would Sally search for the marble?")
    rows = controller.brain.backend.select(SPARQL_PREFIXES +
        "SELECT ?source ?evidence WHERE { GRAPH leolaniTalk:Perspectives { ?m grasp:wasAttributedTo ?source ; n2mu:evidence ?evidence } }")
    assert [(r["source"].value.rsplit("/", 1)[-1], r["evidence"].value) for r in rows] == [
        ("sally", "Sally thinks the marble is in the basket: she left the playroom before Anne shifted the marble to the box")]
    # Her own knowledge stays apart: the marble is in the box, as the narrator said.
    assert tell(controller, "Where is the marble really?") == ["In the box."]


def test_a_repeated_event_is_a_new_event(controller):
    assert tell(controller, "Olivia walked into the hall.", "Olivia walked out of the hall.",
                "Olivia walked into the hall.") == ["", "", ""]
    rows = controller.brain.backend.select(SPARQL_PREFIXES +
        "SELECT ?e WHERE { GRAPH ?g { ?e n2mu:storyOrder ?n } }")
    assert len(rows) == 3
    assert tell(controller, "Is Olivia in the hall?") == ["Yes."]


def test_carrying_dropping_and_where_people_are(controller):
    tell(controller, "Joe picked up the kite.", "Then he ran to the beach.")
    assert tell(controller, "What is Joe carrying?") == ["The kite."]
    tell(controller, "Joe set down the kite.", "Afterwards he strolled to the pier.")
    assert tell(controller, "Is the kite on the beach?", "Where is Joe?", "What is Joe holding?") == [
        "Yes.", "In the pier.", "Nothing."]
    assert tell(controller, "Where was Joe before the pier?") == ["In the beach."]


def test_groups_pronouns_negation_and_open_places(controller):
    tell(controller, "Mia and Lars hurried to the market.", "Later on they wandered to the museum.",
         "Mia is no longer in the museum.", "Lars is either in the museum or in the park.")
    assert tell(controller, "Is Mia in the museum?", "Is Lars in the park?", "Is Lars in the zoo?") == [
        "No.", "Maybe.", "No."]
    assert tell(controller, "Where is Lars?") == ["Either in the museum or in the park."]


def test_what_she_sees_herself_feeds_the_same_tracker(controller):
    controller.befriend("Bram")
    controller.handle(FaceAppears("t1", "Lenka"))
    controller.handle(FaceAppears("t2", "Bram"))
    controller.handle(ObjectSeen("cup", "1", confidence=0.9))
    controller.handle(FaceLeaves("t2"))
    tell(controller, "Lenka put the cup in the drawer.")
    assert tell(controller, "Where does Bram think the cup is?") == ["Here."]
    assert tell(controller, "Why?") == ["Bram thinks the cup is here: he left before Lenka put the cup in the drawer."]
    assert tell(controller, "Where is the cup?") == ["In the drawer."]


def test_a_question_about_nobody_in_the_story_is_for_the_dialogues_grammar(controller):
    assert tell(controller, "Where is Piek?") != [""]


def test_two_events_in_one_sentence_and_it_for_the_thing(controller):
    tell(controller, "Sally went into the kitchen and put the marble in the basket.",
         "Anne came into the kitchen as well.", "Sally walked away.",
         "Anne took the marble out of the basket and then hid it under the sink.")
    assert tell(controller, "Where will Sally look for the marble first?") == ["In the basket."]
    assert tell(controller, "Where is it really?") == ["Under the sink."]


def test_a_belief_she_can_only_assume_is_hedged(controller):
    tell(controller, "Tom walked into the garage.", "The key is in the drawer.", "Kim walked into the attic.")
    assert tell(controller, "Where does Tom think the key is?") == ["In the drawer."]
    assert tell(controller, "Where does Kim think the key is?") == [
        "Probably in the drawer, but I do not know what Kim saw of the key."]


def test_out_for_a_walk_and_back_again(controller):
    tell(controller, "Sally and Anne are in the room.", "Sally puts a marble into her basket.",
         "Sally goes out for a walk.", "Anne takes the marble out of the basket.", "She puts it in her box.")
    assert tell(controller, "Where will Sally look for her marble?", "Why?") == [
        "In the basket.", "Sally thinks the marble is in the basket: she left the room before Anne puts it in her box."]
    tell(controller, "Sally comes back.")
    # Back in the room she sees where things are (containers are taken to be open, as in ToMi).
    assert tell(controller, "Where is Sally?", "Where will Sally look for her marble?") == ["In the room.", "In the box."]
