"""The conversation controller (paper §4.II): beliefs, desires and intentions.

Events in the transcript language come in (`handle`); the robot's lines come out. The controller
takes its brain, clock and phrasing as arguments and knows nothing of terminals.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

from brain_store.model import Observation, Relabelling, Statement, Triple, Entity

from leolani_cli.dialogue import language
from leolani_cli.dialogue.answers import Answerer
from leolani_cli.dialogue.beliefs import ActiveIntention, Beliefs, Desire, Face, Intention, PendingName
from leolani_cli.dialogue.clock import Clock
from leolani_cli.dialogue.events import (
    Arrives, Friend, Leaves, Lenient, Says, Seed, Seen, Sees, SetDate, Told,
)
from leolani_cli.dialogue.reactions import react_to_statement

CAMERA = "front-camera"
FACE_SENSOR = "face-recognizer"
ROBOT = "leolani"
# Below this speech-recogniser confidence a heard name is confirmed before it is stored.
NAME_CONFIDENCE = 0.6
KIND_CLASSES = {"animal", "object", "movie", "food"}
PROPER_TYPES = {"person", "location", "country", "city", "organization", "organisation"}


@lru_cache(maxsize=1)
def _gender_detector():
    try:
        import gender_guesser.detector as detector
    except ImportError:  # without the name list, people are "they"
        return None
    return detector.Detector(case_sensitive=False)


def guess_gender(name: str) -> str | None:
    """``female``, ``male`` or None, from the first name (gender-guesser's name list)."""
    detector = _gender_detector()
    if detector is None or not name:
        return None
    guess = detector.get_gender(name.split()[0])
    return {"female": "female", "mostly_female": "female", "male": "male", "mostly_male": "male"}.get(guess)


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
        self.beliefs.faces = {name.casefold(): name for name in brain.friends()}
        self.active = ActiveIntention(Intention.LOOK_FOR_PERSON, Desire.LEARN_ABOUT_PEOPLE, "nobody is in view")
        self.answerer = Answerer(self)

    # --- directives ------------------------------------------------------------------------

    def apply(self, directive) -> None:
        """Applies a setup directive (@friend, @told, @seen, @seed; @date is the clock's)."""
        if isinstance(directive, Friend):
            self._befriend(directive.name)
        elif isinstance(directive, Told):
            self._told(directive.name, directive.text)
        elif isinstance(directive, Seen):
            self.brain.capture_observation(Observation(
                CAMERA, directive.label, directive.confidence, self.clock.now(), directive.object_id))
        elif isinstance(directive, Seed):
            self.speech.reseed(directive.value)
        elif isinstance(directive, (SetDate, Lenient)):
            pass

    def _befriend(self, name: str) -> None:
        self.brain.add_friend(name)
        self.beliefs.faces[name.casefold()] = name

    def _told(self, name: str, text: str) -> None:
        """An utterance from an earlier chat: stored as such, nothing said."""
        self._befriend(name)
        chat = self.brain.start_chat(name, self.clock.now())
        analysis = self._analyse(text, name)
        if analysis.act.value == "statement" and analysis.triples:
            self.brain.capture_statements(self._statements(analysis, name, chat, 1, text, 1.0))

    # --- events ----------------------------------------------------------------------------

    def handle(self, event) -> list[str]:
        """Takes in one perception or utterance and returns what the robot says, line by line."""
        if isinstance(event, Arrives):
            return self._arrives(event.name)
        if isinstance(event, Leaves):
            return self._leaves(event.name)
        if isinstance(event, Sees):
            return self._sees(event)
        if isinstance(event, Says):
            lines = [] if event.name in self.beliefs.in_view else self._arrives(event.name)
            return lines + self._says(event)
        raise TypeError(f"not an event: {event!r}")

    def _intend(self, intention: Intention, desire: Desire | None, reason: str) -> None:
        self.active = ActiveIntention(intention, desire, reason)

    def _arrives(self, face: str) -> list[str]:
        b = self.beliefs
        if face in b.in_view:
            return []
        identity = b.faces.get(face.casefold())
        b.in_view[face] = Face(face, identity)
        if identity is None:
            self._intend(Intention.MEET_NEW_PERSON, Desire.LEARN_ABOUT_PEOPLE, "an unknown face is in view")
            return [self.speech.say("meet_hello"), self.speech.say("meet_ask_name")]
        return self._greet(b.in_view[face])

    def _open_chat(self, face: Face) -> None:
        if face.chat is None and face.identity:
            face.chat = self.brain.start_chat(face.identity, self.clock.now())
            self.beliefs.session_chats.setdefault(face.identity.casefold(), []).append(face.chat)
            self.brain.capture_observation(Observation(FACE_SENSOR, face.identity, 1.0, self.clock.now(), face=True))

    def _greet(self, face: Face) -> list[str]:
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
        self._intend(Intention.GREET_KNOWN_PERSON, Desire.LEARN_ABOUT_PEOPLE, f"recognised {name}'s face")
        lines = [self.speech.say(key, person=name)]
        shared = self._share_pending(name)
        if shared:
            return lines + shared
        if first_in_session and not self._known_about(name):
            question = self._gap_question(name)
            if question:
                self._intend(Intention.ASK, Desire.LEARN_ABOUT_PEOPLE, f"knows nothing about {name} yet")
                lines.append(self.speech.say("ask_gap_vocative", person=name, question=question[:1].lower() + question[1:]))
        return lines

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
        info = self.brain.ontology.predicate(predicate)
        rank = getattr(info, "gap_rank", None)
        return rank if rank is not None else 99

    def _leaves(self, face: str) -> list[str]:
        b = self.beliefs
        b.in_view.pop(face, None)
        if b.pending_name and b.pending_name.face == face:
            b.pending_name = None
        if not b.in_view:
            self._intend(Intention.LOOK_FOR_PERSON, Desire.LEARN_ABOUT_PEOPLE, "nobody is in view")
        return []

    # --- perception ------------------------------------------------------------------------

    def _sees(self, event: Sees) -> list[str]:
        b = self.beliefs
        seen = self.brain.capture_observation(
            Observation(CAMERA, event.label, event.confidence, self.clock.now(), event.object_id))
        b.sightings.pop(seen.object_id, None)
        b.sightings[seen.object_id] = seen.label
        self._intend(Intention.DETECT_OBJECTS, Desire.SHARE_PERCEPTIONS, f"the camera saw a {event.label}")
        people = b.people_in_view()
        if not people:
            if seen.object_id not in b.pending_sightings:
                b.pending_sightings.append(seen.object_id)
            return []
        if all(seen.object_id in b.shared.get(p.casefold(), set()) for p in people):
            return []
        for p in people:
            b.shared.setdefault(p.casefold(), set()).add(seen.object_id)
        return [self._share_line(seen)]

    def _share_line(self, seen) -> str:
        self.beliefs.mention(seen.label, person=False)
        by_person = seen.label_source not in (CAMERA, FACE_SENSOR, "")
        self._intend(Intention.STATE, Desire.SHARE_PERCEPTIONS, f"wants to share the {seen.label} she saw")
        return self.speech.say("share_known_object" if by_person else "share_new_object", label=seen.label)

    def _share_pending(self, name: str) -> list[str]:
        b = self.beliefs
        lines = []
        for object_id in list(b.pending_sightings):
            b.pending_sightings.remove(object_id)
            b.shared.setdefault(name.casefold(), set()).add(object_id)
            lines.append(self._share_line(self.brain.observed_object(object_id)))
        return lines

    # --- utterances ------------------------------------------------------------------------

    def context(self, speaker: str | None):
        b = self.beliefs
        in_view = tuple(b.sightings.values())
        people = tuple(b.recent_people)
        genders = {}
        for person in set(people) | set(b.people_in_view()):
            gender = b.genders.get(person) or guess_gender(person)
            if gender:
                b.genders[person] = gender
                genders[person.casefold()] = gender
                genders[person] = gender
        return language.make_context(
            speaker=speaker or "stranger", robot=ROBOT, recent_people=tuple(p.casefold() for p in people),
            recent_entities=tuple(b.recent_entities), in_view=in_view, genders=genders)

    def _analyse(self, text: str, speaker: str | None):
        return self._understand(text, self.context(speaker))

    def _says(self, event: Says) -> list[str]:
        b = self.beliefs
        face = b.in_view[event.name]
        analysis = self._analyse(event.text, face.identity)
        b.last_analysis = analysis
        act = analysis.act.value
        self._intend(Intention.LISTEN, Desire.LEARN_ABOUT_PEOPLE, f"{face.identity or 'someone'} is talking")
        if b.pending_name and b.pending_name.face == face.face:
            return self._confirm_name(face, analysis, event)
        if face.identity is None:
            if act == "introduction" and analysis.name:
                return self._introduced(face, analysis.name, event.confidence)
            return [self.speech.say("meet_name_first")]
        speaker = face.identity
        turn = self._next_turn(face)
        if act == "introduction" and analysis.name:
            if analysis.name.casefold() == speaker.casefold():
                return [self.speech.say("meet_known_already", name=speaker)]
            return [self.speech.say("meet_name_mismatch", seen=speaker, claimed=_name(analysis.name))]
        if act == "greeting":
            return [self.speech.say("greet_reply", person=speaker)]
        if act == "farewell":
            return [self.speech.say("farewell", person=speaker)]
        if act == "statement" and analysis.triples:
            return self._statement(analysis, face, turn, event)
        if act in ("confirmation", "denial") and b.last_statement:
            return self._agree(analysis, face, turn, event, agree=act == "confirmation")
        if act == "correction" and analysis.new_label:
            return self._correction(analysis, face, turn, event)
        if act in ("wh-question", "verb-question", "knowledge-question"):
            self._intend(Intention.REPLY, Desire.ANSWER, f"{speaker} asked a question")
            lines = self.answerer.reply(analysis, speaker)
            if lines:
                return lines
        return [self.speech.say("not_understood")]

    def _next_turn(self, face: Face) -> int:
        self._open_chat(face)
        turn = self.beliefs.turns.get(face.chat, 0) + 1
        self.beliefs.turns[face.chat] = turn
        return turn

    # --- meeting people --------------------------------------------------------------------

    def _introduced(self, face: Face, name: str, confidence: float) -> list[str]:
        name = _name(name)
        if confidence < NAME_CONFIDENCE:
            self.beliefs.pending_name = PendingName(face.face, name)
            self._intend(Intention.MEET_NEW_PERSON, Desire.LEARN_ABOUT_PEOPLE,
                         f"heard the name {name} with confidence {confidence}")
            return [self.speech.say("meet_confirm_name", name=name)]
        return self._new_friend(face, name)

    def _confirm_name(self, face: Face, analysis, event: Says) -> list[str]:
        pending = self.beliefs.pending_name
        act = analysis.act.value
        if act == "confirmation":
            self.beliefs.pending_name = None
            return self._new_friend(face, pending.name)
        if act == "introduction" and analysis.name:
            self.beliefs.pending_name = None
            return self._introduced(face, analysis.name, event.confidence)
        if act == "denial":
            self.beliefs.pending_name = None
            return [self.speech.say("meet_ask_name_again")]
        return [self.speech.say("meet_confirm_name", name=pending.name)]

    def _new_friend(self, face: Face, name: str) -> list[str]:
        self._befriend(name)
        self.beliefs.faces[face.face.casefold()] = name
        face.identity = name
        self._open_chat(face)
        self.beliefs.greeted.append(name)
        self.beliefs.met.append(name)
        self.beliefs.mention(name, person=True)
        lines = [self.speech.say("meet_new_friend", name=name)]
        question = self._gap_question(name)
        if question:
            self._intend(Intention.ASK, Desire.LEARN_ABOUT_PEOPLE, f"just met {name} and knows nothing about them")
            lines.append(question)
        return lines

    # --- statements ------------------------------------------------------------------------

    def entity(self, element) -> Entity:
        """The brain entity for a triple element: names and places keep their words and capitals."""
        types = tuple(t for t in element.types if t)
        if element.label == "" or element.text == "":
            return Entity(language.NO_OBJECT)
        known = self.beliefs.faces.get(element.label.casefold())
        if known or "person" in types:
            return Entity(known or language.display_label(element.label, True), types)
        if set(types) & PROPER_TYPES:
            return Entity(language.display_label(element.text, True), types)
        return Entity(element.label, types)

    def _statements(self, analysis, speaker: str, chat: int, turn: int, text: str, confidence: float,
                    perspective=None) -> list[Statement]:
        perspective = perspective or analysis.perspective.to_model()
        out = []
        for triple in analysis.triples:
            if triple.subject.asked or triple.object.asked:
                continue
            out.append(Statement(
                Triple(self.entity(triple.subject), triple.predicate, self.entity(triple.object)),
                speaker, chat, turn, self.clock.now(), text, perspective=perspective, confidence=confidence))
        return out

    def _statement(self, analysis, face: Face, turn: int, event: Says) -> list[str]:
        speaker = face.identity
        statements = self._statements(analysis, speaker, face.chat, turn, event.text, event.confidence)
        if not statements:
            return [self.speech.say("not_understood")]
        thoughts = self.brain.capture_statements(statements)
        for st in statements:
            for ent in (st.triple.subject, st.triple.object):
                if ent.label != language.NO_OBJECT and ent.label.casefold() not in (speaker.casefold(), ROBOT):
                    self.beliefs.mention(ent.label, person="person" in ent.types or self.brain.is_friend(ent.label))
        self.beliefs.last_statement = (statements[0], speaker)
        self._intend(Intention.LISTEN, Desire.LEARN_ABOUT_PEOPLE, f"{speaker} told her something")
        lines: list[str] = []
        for st, th in zip(statements, thoughts):
            lines += react_to_statement(self, st, th, speaker)
        return lines

    def _agree(self, analysis, face: Face, turn: int, event: Says, agree: bool) -> list[str]:
        """ "Yes, you are right" (or "no") to another's statement: the speaker takes that stance."""
        from brain_store.model import Perspective

        earlier, earlier_speaker = self.beliefs.last_statement
        if earlier_speaker.casefold() == face.identity.casefold():
            return []
        p = earlier.perspective
        polarity = p.polarity if agree else p.polarity.opposite()
        st = Statement(earlier.triple, face.identity, face.chat, turn, self.clock.now(), event.text,
                       perspective=Perspective(polarity=polarity), confidence=event.confidence)
        self.brain.capture_statement(st)
        self._intend(Intention.LISTEN, Desire.RESOLVE_CONFLICTS, f"{face.identity} took a stance on {earlier_speaker}'s claim")
        return []

    def _correction(self, analysis, face: Face, turn: int, event: Says) -> list[str]:
        b = self.beliefs
        old = analysis.old_label
        candidates = [oid for oid, label in reversed(b.sightings.items())
                      if old is None or label.casefold() == old.casefold()] or list(reversed(b.sightings))
        if not candidates:
            return [self.speech.say("correction_nothing_seen")]
        object_id = candidates[0]
        seen = self.brain.relabel(Relabelling(object_id, analysis.new_label, face.identity, face.chat, turn,
                                              self.clock.now(), event.text, old_label=old))
        b.sightings[object_id] = seen.label
        b.mention(seen.label, person=False)
        self._intend(Intention.LISTEN, Desire.RESOLVE_CONFLICTS, f"{face.identity} corrected what she saw")
        return []

    # --- claims as English -----------------------------------------------------------------

    def is_kind(self, label: str) -> bool:
        """True for labels that name a kind of thing ("rabbit"), which English says in the plural."""
        head = label.split()[-1].casefold() if label.split() else ""
        classes = (self.brain.entity_classes(label) | self.brain.ontology.ancestors(label.replace(" ", "-").casefold())
                   | self.brain.ontology.ancestors(head))
        return bool(classes & KIND_CLASSES) and "person" not in classes

    def is_proper(self, label: str) -> bool:
        classes = self.brain.entity_classes(label)
        return bool(classes & PROPER_TYPES) or self.brain.is_friend(label)

    def claim_text(self, subject: str, predicate: str, obj: str, negative: bool = False,
                   listener: str | None = None) -> str:
        """A claim as English, relative to the listener ("you") and the robot ("I")."""
        return self.speech.claim(subject, predicate, obj, negative=negative, listener=listener, robot=ROBOT,
                                 kind=self.is_kind, proper=self.is_proper)

    def ask(self, question: str, speaker: str) -> tuple[list[str], object]:
        """Answers one question without a conversation around it (``leolani query``).

        Returns:
            The reply lines and the analysis; no lines when the text is not a question.
        """
        analysis = self._analyse(question, speaker)
        self.beliefs.last_analysis = analysis
        if analysis.act.value not in ("wh-question", "verb-question", "knowledge-question"):
            return [], analysis
        self._intend(Intention.REPLY, Desire.ANSWER, f"{speaker} asked a question")
        return self.answerer.reply(analysis, speaker), analysis

    # --- introspection ---------------------------------------------------------------------

    def status(self) -> dict:
        """Who is in view and what the robot intends, for a status line."""
        return {
            "in_view": [f.identity or "unknown face" for f in self.beliefs.in_view.values()],
            "intention": self.active.intention.value,
            "reason": self.active.reason,
        }


def _name(name: str) -> str:
    return " ".join(w[:1].upper() + w[1:] for w in name.split())
