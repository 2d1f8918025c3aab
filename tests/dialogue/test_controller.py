"""The controller over its port: events in, actions out (no transcript, no terminal)."""

from datetime import datetime

import pytest

from brain_store import open_brain
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import (
    FaceAppears, FaceLeaves, LearnName, LookAt, ObjectSeen, Say, Source, Utterance, said,
)


@pytest.fixture
def brain():
    b = open_brain("memory:")
    yield b
    b.close()


@pytest.fixture
def controller(brain):
    return Controller(brain, TranscriptClock(datetime(2018, 5, 12, 10)))


def test_an_unknown_face_is_looked_at_greeted_and_asked_its_name(controller):
    actions = controller.handle(FaceAppears("t1"))
    assert actions[0] == LookAt("t1")
    assert said(actions) == ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]
    assert controller.status()["intention"] == "meet a new person"


def test_a_name_learned_for_a_track_is_an_action_for_the_face_store(controller, brain):
    controller.handle(FaceAppears("t1"))
    actions = controller.handle(Utterance("My name is Selene.", track="t1", source=Source.SPEECH_RECOGNISER))
    assert LearnName("t1", "Selene") in actions
    assert said(actions)[0] == "Nice to meet you Selene. Now I have a new friend."
    assert brain.is_friend("Selene")


def test_a_name_heard_with_low_confidence_is_confirmed_before_it_is_learned(controller, brain):
    controller.handle(FaceAppears("t1"))
    actions = controller.handle(Utterance("My name is Selene.", track="t1", confidence=0.4))
    assert said(actions) == ["I hope I am correct and your name is: Selene."]
    assert not any(isinstance(a, LearnName) for a in actions) and not brain.is_friend("Selene")
    actions = controller.handle(Utterance("Yes that is my name.", track="t1"))
    assert LearnName("t1", "Selene") in actions


def test_a_recognised_face_is_greeted_by_name(controller, brain):
    brain.add_friend("Bram")
    actions = controller.handle(FaceAppears("face-7", identity="Bram"))
    assert said(actions)[0].startswith("Hi Bram")


def test_words_without_a_speaker_belong_to_the_one_face_in_view(controller, brain):
    brain.add_friend("Bram")
    controller.handle(FaceAppears("face-7", identity="Bram"))
    controller.handle(Utterance("I am from Italy."))
    assert brain.people_from("italy") == ["Bram"]


def test_words_without_a_speaker_with_two_faces_in_view_make_her_ask_who_speaks(controller, brain):
    brain.add_friend("Bram")
    brain.add_friend("Lenka")
    controller.handle(FaceAppears("a", identity="Bram"))
    controller.handle(FaceAppears("b", identity="Lenka"))
    assert said(controller.handle(Utterance("I am from Italy."))) == [
        "Sorry, I see more than one of you. Who is speaking?"]
    assert brain.people_from("italy") == []


def test_words_with_nobody_in_view_come_from_someone_new_met_by_voice(controller):
    actions = controller.handle(Utterance("Hello!", source=Source.SPEECH_RECOGNISER))
    assert said(actions) == ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]
    assert controller.status()["in_view"] == ["unknown face"]


def test_a_strangers_hello_is_answered_once(controller):
    actions = controller.handle(Utterance("Hello", track="t1"))
    assert said(actions) == ["Hi there, I would like to know you.", "My name is Leolani, what is your name?"]


def test_a_stranger_naming_a_friend_is_greeted_as_that_friend_not_met_again(controller, brain):
    brain.add_friend("Ana")
    brain.start_chat("Ana", datetime(2018, 5, 1))
    controller.handle(FaceAppears("t1"))
    actions = controller.handle(Utterance("My name is Ana.", track="t1"))
    assert LearnName("t1", "Ana") in actions
    lines = said(actions)
    assert "Now I have a new friend" not in " ".join(lines)
    assert "Ana" in lines[0]


def test_an_object_seen_while_nobody_is_there_is_shared_when_a_friend_arrives(controller, brain):
    brain.add_friend("Bram")
    assert controller.handle(ObjectSeen("cat", "1")) == []
    lines = said(controller.handle(FaceAppears("f", identity="Bram")))
    assert lines[-1] == "Guess what? I just saw a cat!"


def test_a_question_from_a_person_not_in_view_is_answered_without_opening_a_chat(controller, brain):
    brain.add_friend("Bram")
    controller.handle(FaceAppears("f", identity="Bram"))
    controller.handle(Utterance("I am from Italy."))
    chats = brain.chat_count("Carla")
    lines = said(controller.handle(Utterance("Where is Bram from?", speaker="Carla")))
    assert lines == ["Bram is from Italy, Bram said."]
    assert brain.chat_count("Carla") == chats


def test_a_face_that_leaves_is_no_longer_in_view(controller):
    controller.handle(FaceAppears("t1"))
    controller.handle(FaceLeaves("t1"))
    assert controller.status()["in_view"] == []
    assert controller.status()["intention"] == "look for a person to talk to"


def test_not_an_event_is_a_type_error(controller):
    with pytest.raises(TypeError):
        controller.handle("hello")


def test_the_loop_hands_every_action_to_every_sink_in_order(controller):
    got: list = []

    class Sink:
        def act(self, action):
            got.append(action)

    actions = Loop(controller, [Sink()]).step(FaceAppears("t1"))
    assert got == actions and isinstance(got[1], Say)


def test_a_plan_without_english_in_the_grammar_stops_the_dialogue_from_starting(brain):
    import dataclasses

    from leolani_cli.dialogue.language import Speech
    from leolani_cli.language.grammar import GrammarError, load_grammar

    grammar = load_grammar()
    words = dict(grammar.dialogue_words)
    words["intentions"] = {k: v for k, v in words["intentions"].items() if k != "reply"}
    speech = Speech(grammar=dataclasses.replace(grammar, dialogue_words=words))
    with pytest.raises(GrammarError, match=r"dialogue\.toml:\d+: rule 'intentions': no English for \['reply'\]"):
        Controller(brain, TranscriptClock(), speech)


def test_a_person_known_by_name_without_a_face_keeps_one_chat_for_what_they_say(controller, brain):
    controller.handle(Utterance("I am from Peru.", speaker="Carla"))
    controller.handle(Utterance("I like tea.", speaker="Carla"))
    assert brain.chat_count("Carla") == 1
    assert [m.utterance for a in brain.answer("Carla", None, None) for m in a.mentions] == [
        "I am from Peru.", "I like tea."]


def test_the_loop_runs_a_source_event_by_event_with_each_events_actions(controller, brain):
    brain.add_friend("Bram")
    events = [FaceAppears("f", identity="Bram"), Utterance("I am from Italy."), FaceLeaves("f")]
    ran = list(Loop(controller).run(iter(events)))
    assert [event for event, _ in ran] == events
    assert said(ran[0][1])[0].startswith("Hi Bram") and ran[2][1] == []
    assert brain.people_from("italy") == ["Bram"]
