"""The conversation controller (paper §4.II): beliefs, desires and intentions.

Events come in through the port (`handle`, see `port.py`); actions come out. The controller takes
its brain, clock and phrasing as arguments and knows nothing of terminals or devices: which
sensor reported an event, and which device carries out an action, is the `Loop`'s business.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from brain_store.model import Entity, Observation, Perspective, Relabelling, Statement, Triple

from leolani_cli.dialogue import language
from leolani_cli.dialogue.answers import Answerer
from leolani_cli.dialogue.beliefs import ActiveIntention, Beliefs, Desire, Face, Intention, PendingName
from leolani_cli.dialogue.claims import ROBOT, ClaimVoice
from leolani_cli.dialogue.clock import Clock
from leolani_cli.dialogue.heard import name_confidence
from leolani_cli.dialogue.people import People
from leolani_cli.dialogue.port import (
    CAMERA_DEVICE, FACE_DEVICE, Action, Event, FaceAppears, FaceLeaves, LearnName, LookAt, ObjectSeen, Say,
    Utterance,
)
from leolani_cli.dialogue.reactions import Reactions
from leolani_cli.language.grammar import check_words

# Below this speech-recogniser confidence a heard name is confirmed before it is stored.
NAME_CONFIDENCE = 0.6


class Controller:
    """Leolani's conversation flow over one brain.

    Args:
        brain: the brain to remember in (`brain_store.Brain`).
        clock: where the time comes from.
        speech: the phrasing of replies (seed 0 by default).
        understand: the grammar's understanding (`leolani_cli.language.understand` by default).
    """

    def __init__(self, brain, clock: Clock, speech: language.Speech | None = None,
                 understand: Callable | None = None) -> None:
        self.brain = brain
        self.clock = clock
        self.speech = speech or language.Speech()
        self._understand = understand or language.understand
        self.beliefs = Beliefs()
        self.people = People(brain.friends())
        self.voice = ClaimVoice(brain, self.speech, self.people)
        self.answerer = Answerer(brain, self.voice, self.beliefs)
        self.reactions = Reactions(brain, self.voice, self.beliefs)
        self.active = ActiveIntention(Intention.LOOK_FOR_PERSON, Desire.LEARN_ABOUT_PEOPLE,
                                      self.speech.say("why_nobody_in_view"))
        check_words("intentions", [i.value for i in Intention], self.speech.grammar)
        check_words("desires", [d.value for d in Desire], self.speech.grammar)
        self._handlers: dict[type, Callable[[Event], list[Action]]] = {
            FaceAppears: self._face_appears,
            FaceLeaves: self._face_leaves,
            ObjectSeen: self._object_seen,
            Utterance: self._utterance,
        }

    # --- the port ---------------------------------------------------------------------------

    def handle(self, event: Event) -> list[Action]:
        """Takes in one event and returns the actions it calls for, in order.

        Raises:
            TypeError: not an event of the port.
        """
        handler = self._handlers.get(type(event))
        if handler is None:
            raise TypeError(f"not an event: {event!r}")
        return handler(event)

    # --- what she was told or saw before (a transcript's directives) ------------------------

    def befriend(self, name: str) -> None:
        """``name`` is a friend of hers (their face is known to the recogniser, not to her)."""
        self.brain.add_friend(name)
        self.people.add(name)

    def told_before(self, name: str, text: str) -> None:
        """An utterance from an earlier chat: stored as such, nothing said."""
        self.befriend(name)
        chat = self.brain.start_chat(name, self.clock.now())
        analysis = self.analyse(text, name)
        if analysis.act.value == "statement" and analysis.triples:
            self.brain.capture_statements(self._statements(analysis, name, chat, 1, text, 1.0))

    def seen_before(self, label: str, confidence: float, object_id: str | None) -> None:
        """An observation already in the brain."""
        self.brain.capture_observation(Observation(CAMERA_DEVICE, label, confidence, self.clock.now(), object_id))

    # --- faces ------------------------------------------------------------------------------

    def _intend(self, intention: Intention, desire: Desire | None, why: str, /, **slots) -> None:
        """Makes an intention active, with the belief that triggered it (the template ``why``)."""
        self.active = ActiveIntention(intention, desire, self.speech.say(why, **slots))

    def _say(self, template: str, /, **slots) -> Say:
        return Say(self.speech.say(template, **slots))

    def _face_appears(self, event: FaceAppears) -> list[Action]:
        b = self.beliefs
        if event.track in b.in_view:
            return []
        face = b.in_view[event.track] = Face(event.track, event.identity)
        if event.identity is None:
            self._intend(Intention.MEET_NEW_PERSON, Desire.LEARN_ABOUT_PEOPLE, "why_unknown_face")
            return [LookAt(event.track), self._say("meet_hello"), self._say("meet_ask_name")]
        self.people.add(event.identity)
        return [LookAt(event.track), *self._greet(face)]

    def _open_chat(self, face: Face) -> None:
        if face.chat is None and face.identity:
            face.chat = self.brain.start_chat(face.identity, self.clock.now())
            self.beliefs.session_chats.setdefault(face.identity.casefold(), []).append(face.chat)
            if face.track is not None:
                self.brain.capture_observation(
                    Observation(FACE_DEVICE, face.identity, 1.0, self.clock.now(), face=True))

    def _greet(self, face: Face) -> list[Action]:
        b = self.beliefs
        name = face.identity
        first_in_session = not b.greeted
        this_session = len(b.session_chats.get(name.casefold(), []))
        talked_before = self.brain.chat_count(name) > this_session
        self._open_chat(face)
        b.greeted.append(name)
        b.mention(name, person=True)
        key = ("greet_known_again" if talked_before else "greet_known_first") if first_in_session else (
            "greet_next_again" if talked_before else "greet_next_first")
        self._intend(Intention.GREET_KNOWN_PERSON, Desire.LEARN_ABOUT_PEOPLE, "why_recognised_face", name=name)
        actions: list[Action] = [self._say(key, person=name)]
        shared = self._share_pending(name)
        if shared:
            return actions + shared
        if first_in_session and not self._known_about(name):
            question = self._gap_question(name)
            if question:
                self._intend(Intention.ASK, Desire.LEARN_ABOUT_PEOPLE, "why_knows_nothing_about", name=name)
                actions.append(self._say("ask_gap_vocative", person=name,
                                         question=self.speech.lower_first(question)))
        return actions

    def _known_about(self, name: str) -> bool:
        return any(m.source_kind == "person" for a in self.brain.answer(name, None, None) for m in a.mentions)

    def _gap_question(self, name: str) -> str | None:
        gaps = self.brain.gaps(name)
        ranked = sorted(gaps, key=lambda g: (self._gap_rank(g.predicate), g.predicate))
        for gap in ranked:
            template = f"gap_{gap.predicate}"
            if self.speech.has(template):
                return self.speech.say(template)
        return None

    def _gap_rank(self, predicate: str) -> int:
        rank = getattr(self.brain.ontology.predicate(predicate), "gap_rank", None)  # None: not in the ontology
        return rank if rank is not None else 99

    def _face_leaves(self, event: FaceLeaves) -> list[Action]:
        b = self.beliefs
        b.in_view.pop(event.track, None)
        if b.pending_name and b.pending_name.track == event.track:
            b.pending_name = None
        if not b.in_view:
            self._intend(Intention.LOOK_FOR_PERSON, Desire.LEARN_ABOUT_PEOPLE, "why_nobody_in_view")
        return []

    # --- objects ----------------------------------------------------------------------------

    def _object_seen(self, event: ObjectSeen) -> list[Action]:
        b = self.beliefs
        seen = self.brain.capture_observation(
            Observation(event.device, event.label, event.confidence, self.clock.now(), event.object_id))
        b.sightings.pop(seen.object_id, None)
        b.sightings[seen.object_id] = seen.label
        self._intend(Intention.DETECT_OBJECTS, Desire.SHARE_PERCEPTIONS, "why_camera_saw", label=event.label)
        people = b.people_in_view()
        if not people:
            if seen.object_id not in b.pending_sightings:
                b.pending_sightings.append(seen.object_id)
            return []
        if all(seen.object_id in b.shared.get(p.casefold(), set()) for p in people):
            return []
        for p in people:
            b.shared.setdefault(p.casefold(), set()).add(seen.object_id)
        return [self._share(seen)]

    def _share(self, seen) -> Say:
        self.beliefs.mention(seen.label, person=False)
        by_person = seen.label_source not in (CAMERA_DEVICE, FACE_DEVICE, "")
        self._intend(Intention.STATE, Desire.SHARE_PERCEPTIONS, "why_share_seen", label=seen.label)
        return self._say("share_known_object" if by_person else "share_new_object", label=seen.label)

    def _share_pending(self, name: str) -> list[Action]:
        b = self.beliefs
        actions: list[Action] = []
        for object_id in list(b.pending_sightings):
            b.pending_sightings.remove(object_id)
            b.shared.setdefault(name.casefold(), set()).add(object_id)
            actions.append(self._share(self.brain.observed_object(object_id)))
        return actions

    # --- utterances -------------------------------------------------------------------------

    def context(self, speaker: str | None):
        """The grammar's context for the next utterance of ``speaker``."""
        b = self.beliefs
        people = tuple(b.recent_people)
        return language.make_context(
            speaker=speaker or "stranger", robot=ROBOT, recent_people=tuple(p.casefold() for p in people),
            recent_entities=tuple(b.recent_entities), in_view=tuple(b.sightings.values()),
            genders=self.people.genders(set(people) | set(b.people_in_view())))

    def analyse(self, text: str, speaker: str | None):
        """The grammar's analysis of what ``speaker`` said, in the dialogue's context."""
        return self._understand(text, self.context(speaker))

    def _speaking_face(self, event: Utterance) -> tuple[Face | None, list[Action]]:
        """The face the words belong to, and what its coming into view calls for."""
        b = self.beliefs
        if event.track is not None:
            if event.track in b.in_view:
                return b.in_view[event.track], []
            arrival = self._face_appears(FaceAppears(event.track, None, event.source, time=event.time))
            return b.in_view[event.track], arrival
        if event.speaker is not None:
            # Known by name without a face: one chat and one count of turns for all they say.
            return b.unseen.setdefault(event.speaker.casefold(), Face(None, event.speaker)), []
        faces = list(b.in_view.values())
        if len(faces) == 1:
            return faces[0], []
        if not faces:
            # Nobody is in view: whoever spoke is someone new, unseen; meet them by their voice.
            track = f"#{event.source.value}"  # not a transcript NAME, so no one's face
            return self._speaking_face(replace(event, track=track, speaker=None))
        return None, [self._say("ask_who_speaks")]

    def _utterance(self, event: Utterance) -> list[Action]:
        face, actions = self._speaking_face(event)
        if face is None:
            return actions
        analysis = self.analyse(event.text, face.identity)
        act = analysis.act.value
        if face.identity:
            self._intend(Intention.LISTEN, Desire.LEARN_ABOUT_PEOPLE, "why_talking", name=face.identity)
        else:
            self._intend(Intention.LISTEN, Desire.LEARN_ABOUT_PEOPLE, "why_someone_talking")
        b = self.beliefs
        if b.pending_name and b.pending_name.track == face.track:
            return actions + self._confirm_name(face, analysis, event)
        if face.identity is None:
            if act == "introduction" and analysis.name:
                return actions + self._introduced(face, analysis.name, name_confidence(event, analysis.name))
            if actions and act == "greeting":
                return actions  # she has just said hello and asked the name
            return actions + [self._say("meet_name_first")]
        return actions + self._known_speaker(face, analysis, event)

    def _known_speaker(self, face: Face, analysis, event: Utterance) -> list[Action]:
        speaker = face.identity
        act = analysis.act.value
        face.turns += 1
        turn = face.turns
        if analysis.act.is_question:
            self._intend(Intention.REPLY, Desire.ANSWER, "why_asked", name=speaker)
            lines = self.answerer.reply(analysis, speaker)
            return [Say(line) for line in lines] or [self._say("not_understood")]
        if act == "introduction" and analysis.name:
            if analysis.name.casefold() == speaker.casefold():
                return [self._say("meet_known_already", name=speaker)]
            return [self._say("meet_name_mismatch", seen=speaker, claimed=_name(analysis.name))]
        if act == "greeting":
            return [self._say("greet_reply", person=speaker)]
        if act == "farewell":
            return [self._say("farewell", person=speaker)]
        self._open_chat(face)
        if act == "statement" and analysis.triples:
            return self._statement(analysis, face, turn, event)
        if act in ("confirmation", "denial") and self.beliefs.last_statement:
            return self._agree(face, turn, event, agree=act == "confirmation")
        if act == "correction" and analysis.new_label:
            return self._correction(analysis, face, turn, event)
        return [self._say("not_understood")]

    # --- meeting people ---------------------------------------------------------------------

    def _introduced(self, face: Face, name: str, confidence: float) -> list[Action]:
        name = _name(name)
        if confidence < NAME_CONFIDENCE:
            self.beliefs.pending_name = PendingName(face.track, name)
            self._intend(Intention.MEET_NEW_PERSON, Desire.LEARN_ABOUT_PEOPLE, "why_heard_name", name=name,
                         confidence=confidence)
            return [self._say("meet_confirm_name", name=name)]
        return self._named(face, name)

    def _confirm_name(self, face: Face, analysis, event: Utterance) -> list[Action]:
        pending = self.beliefs.pending_name
        act = analysis.act.value
        if act == "confirmation":
            self.beliefs.pending_name = None
            return self._named(face, pending.name)
        if act == "introduction" and analysis.name:
            self.beliefs.pending_name = None
            return self._introduced(face, analysis.name, name_confidence(event, analysis.name))
        if act == "denial":
            self.beliefs.pending_name = None
            return [self._say("meet_ask_name_again")]
        return [self._say("meet_confirm_name", name=pending.name)]

    def _named(self, face: Face, name: str) -> list[Action]:
        """An unknown face said who they are: a friend met again, or a new one."""
        known = self.brain.is_friend(name)
        name = self.people.known_name(name) or name
        face.identity = name
        actions: list[Action] = [LearnName(face.track, name)]
        if known:
            self.people.add(name)
            return actions + self._greet(face)
        self.befriend(name)
        self._open_chat(face)
        self.beliefs.greeted.append(name)
        self.beliefs.met.append(name)
        self.beliefs.mention(name, person=True)
        actions.append(self._say("meet_new_friend", name=name))
        question = self._gap_question(name)
        if question:
            self._intend(Intention.ASK, Desire.LEARN_ABOUT_PEOPLE, "why_just_met", name=name)
            actions.append(Say(question))
        return actions

    # --- statements -------------------------------------------------------------------------

    def _statements(self, analysis, speaker: str, chat: int, turn: int, text: str, confidence: float) -> list[Statement]:
        perspective = analysis.perspective.to_model()
        entity = self.voice.entity
        return [
            Statement(Triple(entity(t.subject), t.predicate, entity(t.object)), speaker, chat, turn, self.clock.now(),
                      text, perspective=perspective, confidence=confidence)
            for t in analysis.triples if not (t.subject.asked or t.object.asked)
        ]

    def _statement(self, analysis, face: Face, turn: int, event: Utterance) -> list[Action]:
        speaker = face.identity
        statements = self._statements(analysis, speaker, face.chat, turn, event.text, event.confidence)
        if not statements:
            return [self._say("not_understood")]
        thoughts = self.brain.capture_statements(statements)
        for st in statements:
            for ent in (st.triple.subject, st.triple.object):
                if ent.label != language.NO_OBJECT and ent.label.casefold() not in (speaker.casefold(), ROBOT):
                    self.beliefs.mention(ent.label, person=self.voice.is_person(ent))
        self.beliefs.last_statement = (statements[0], speaker)
        self._intend(Intention.LISTEN, Desire.LEARN_ABOUT_PEOPLE, "why_told", name=speaker)
        return [Say(line) for st, th in zip(statements, thoughts)
                for line in self.reactions.to_statement(st, th, speaker)]

    def _agree(self, face: Face, turn: int, event: Utterance, agree: bool) -> list[Action]:
        """ "Yes, you are right" (or "no") to another's statement: the speaker takes that stance."""
        earlier, earlier_speaker = self.beliefs.last_statement
        if earlier_speaker.casefold() == face.identity.casefold():
            return []
        polarity = earlier.perspective.polarity if agree else earlier.perspective.polarity.opposite()
        self.brain.capture_statement(Statement(
            earlier.triple, face.identity, face.chat, turn, self.clock.now(), event.text,
            perspective=Perspective(polarity=polarity), confidence=event.confidence))
        self._intend(Intention.LISTEN, Desire.RESOLVE_CONFLICTS, "why_stance", name=face.identity,
                     other=earlier_speaker)
        return []

    def _correction(self, analysis, face: Face, turn: int, event: Utterance) -> list[Action]:
        b = self.beliefs
        old = analysis.old_label
        candidates = [oid for oid, label in reversed(b.sightings.items())
                      if old is None or label.casefold() == old.casefold()] or list(reversed(b.sightings))
        if not candidates:
            return [self._say("correction_nothing_seen")]
        object_id = candidates[0]
        seen = self.brain.relabel(Relabelling(object_id, analysis.new_label, face.identity, face.chat, turn,
                                              self.clock.now(), event.text, old_label=old))
        b.sightings[object_id] = seen.label
        b.mention(seen.label, person=False)
        self._intend(Intention.LISTEN, Desire.RESOLVE_CONFLICTS, "why_corrected", name=face.identity)
        return []

    # --- introspection ----------------------------------------------------------------------

    def status(self) -> dict:
        """Who is in view and what the robot intends, for a status line."""
        return {
            "in_view": [f.identity or "unknown face" for f in self.beliefs.in_view.values()],
            "intention": self.speech.plan("intentions", self.active.intention.value),
            "reason": self.active.reason,
        }


def _name(name: str) -> str:
    return language.display_label(name, True)
