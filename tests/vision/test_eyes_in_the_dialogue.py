"""Perception feeds the dialogue: the port's events through a real Controller and Loop."""

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import FaceAppears, FaceLeaves, LearnName, ObjectSeen, Source, Utterance, said
from leolani_cli.senses.vision.eyes import Eyes

from .conftest import flipped_rescaled_astronaut, rgb


def run(loop, events):
    return [action for event in events for action in loop.step(event)]


def test_an_unknown_face_is_met_named_enrolled_and_greeted_next_time_with_the_cat_she_saw():
    brain, clock = open_brain("memory:"), TranscriptClock()
    eyes = Eyes.open(brain, clock=clock.now)
    loop = Loop(Controller(brain, clock), [eyes])

    first = eyes.look(rgb("astronaut"))
    (arrival,) = first
    assert isinstance(arrival, FaceAppears) and arrival.identity is None
    assert arrival.source is Source.FACE_RECOGNISER and arrival.box is not None and 0 < arrival.confidence <= 1
    assert said(run(loop, first)) == ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]

    actions = loop.step(Utterance("My name is Selene.", track=arrival.track))
    assert LearnName(arrival.track, "Selene") in actions
    assert eyes.perceiver.store.friends == ["Selene"]  # the sink enrolled the track's face

    cat = eyes.look(rgb("chelsea"))
    assert [type(e) for e in cat] == [FaceLeaves, ObjectSeen]
    assert (cat[1].label, cat[1].source) == ("cat", Source.OBJECT_RECOGNISER)
    assert said(run(loop, cat)) == []  # nobody is in view to tell

    again = eyes.look(flipped_rescaled_astronaut())
    (seen,) = again
    assert isinstance(seen, FaceAppears) and seen.identity == "Selene"
    lines = said(run(loop, again))
    assert lines[0].startswith("Hi Selene")
    assert "Guess what? I just saw a cat!" in lines
    assert [o.label for o in brain.seen("animal")] == ["cat"]


def test_the_face_a_dialogue_names_is_known_to_a_later_session_on_the_same_brain():
    brain, clock = open_brain("memory:"), TranscriptClock()
    eyes = Eyes.open(brain, clock=clock.now)
    loop = Loop(Controller(brain, clock), [eyes])
    (arrival,) = eyes.look(rgb("astronaut"))
    run(loop, [arrival, Utterance("My name is Selene.", track=arrival.track)])

    later = Eyes.open(brain, clock=clock.now)  # a new session: a fresh store read from the brain
    (seen,) = later.look(flipped_rescaled_astronaut())
    assert seen.identity == "Selene" and seen.track != arrival.track


def test_an_object_seen_with_someone_in_view_is_shared_at_once_and_what_she_saw_is_stored():
    brain, clock = open_brain("memory:"), TranscriptClock()
    brain.add_friend("Selene")
    eyes = Eyes.open(brain, clock=clock.now)
    loop = Loop(Controller(brain, clock), [eyes])
    loop.step(Utterance("Hello.", speaker="Selene"))
    run(loop, [FaceAppears("keyboard", "Selene")])
    coffee = eyes.look(rgb("coffee"))
    assert [(e.label, round(e.confidence, 1)) for e in coffee] == [("espresso", 0.9)]
    (line,) = said(run(loop, coffee))
    # The article is the English generator's business ("a espresso" today): not asserted here.
    assert line.startswith("Guess what? I just saw a") and line.endswith(" espresso!")
    assert [o.label for o in brain.seen("food")] == ["espresso"]


def test_a_video_is_one_arrival_and_one_departure_per_face(astronaut_video):
    from leolani_cli.senses.vision.media import open_video, video_frames

    brain = open_brain("memory:")
    eyes = Eyes.open(brain, objects=False, max_missing=10)
    events = list(eyes.watch(video_frames(open_video(astronaut_video))))
    assert [type(e) for e in events] == [FaceAppears, FaceLeaves]
    assert events[0].track == events[1].track


def test_two_cats_in_a_video_are_two_sightings_with_their_own_object_ids(two_cats_video):
    from leolani_cli.senses.vision.media import open_video, video_frames

    brain, clock = open_brain("memory:"), TranscriptClock()
    eyes = Eyes.open(brain, clock=clock.now, classify_every=3)
    loop = Loop(Controller(brain, clock), [eyes])
    events = list(eyes.watch(video_frames(open_video(two_cats_video))))
    cats = [e for e in events if isinstance(e, ObjectSeen) and e.label == "cat"]
    assert len(cats) == 2 and cats[0].object_id != cats[1].object_id
    run(loop, events)
    assert sorted(o.object_id for o in brain.seen("cat")) == sorted(e.object_id for e in cats)
