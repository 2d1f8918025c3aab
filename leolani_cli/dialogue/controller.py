"""The conversation controller (paper §4.II): beliefs, desires and intentions.

Events come in through the port (`handle`, see `port.py`); actions come out. The controller takes
its brain, clock and phrasing as arguments and knows nothing of terminals or devices: which
sensor reported an event, and which device carries out an action, is the `Loop`'s business.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from brain_store.model import Certainty, Entity, Observation, Perspective, Relabelling, Statement, Triple

from leolani_cli.dialogue import language
from leolani_cli.dialogue.answers import Answerer
from leolani_cli.dialogue.beliefs import ActiveIntention, Beliefs, Desire, Face, Intention, PendingName
from leolani_cli.dialogue.claims import ROBOT, ClaimVoice, written_as_name
from leolani_cli.dialogue.clock import Clock
from leolani_cli.dialogue.heard import name_confidence
from leolani_cli.dialogue.people import People
from leolani_cli.dialogue.port import (
    CAMERA_DEVICE, FACE_DEVICE, Action, Event, FaceAppears, FaceLeaves, LearnName, LookAt, ObjectSeen, Say,
    Utterance,
)
from leolani_cli.dialogue.reactions import Reactions
from leolani_cli.dialogue.theory_of_mind import TheoryOfMind, hear
from leolani_cli.language import morphology
from leolani_cli.language.analysis import Act
from leolani_cli.language.grammar import check_words
from leolani_cli.language.understanding import bare_name, introduction_within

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
        self.people = People(friend=brain.friend_name, friends=brain.friends,  # looked up when named
                             ahead=brain.read_friends_ahead)
        self.voice = ClaimVoice(brain, self.speech, self.people)
        self.answerer = Answerer(brain, self.voice, self.beliefs, clock)
        self.reactions = Reactions(brain, self.voice, self.beliefs)
        self.tom = TheoryOfMind(brain, self.people.gender, clock.now, self.speech)  # stories and others' beliefs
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
        self.voice.forget()
        with self.brain.turn():  # a remote brain asks its server once for what a turn asks twice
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
        self.tom.perceive_arrival(event.identity)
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
        self._open_chat(face)
        # Read once the chat is started, with what the greeting reads next (one request to a
        # remote brain): the count and the chats of this session both hold the new chat.
        self.brain.read_greeting_ahead(name, first_in_session and not b.pending_sightings)
        this_session = len(b.session_chats.get(name.casefold(), []))
        talked_before = self.brain.chat_count(name) > this_session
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
        return self.brain.told_by_a_person(name)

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
        gone = b.in_view.pop(event.track, None)
        if gone is not None and gone.identity:
            self.tom.perceive_departure(gone.identity)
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
        self.tom.perceive_object(seen.label)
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
            recent_groups=tuple(b.recent_groups),
            genders=self.people.genders(set(people) | set(b.people_in_view())))

    def analyse(self, text: str, speaker: str | None):
        """The grammar's analysis of what ``speaker`` said, in the dialogue's context."""
        analysis = self._understand(text, self.context(speaker))
        for group in getattr(analysis, "groups", ()):
            self.beliefs.mention_group(group)  # for "they" in the next turns
        return analysis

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
        if face.identity and not (self.beliefs.pending_name and self.beliefs.pending_name.track == face.track):
            told = self._story(face, event)
            if told is not None:
                return actions + told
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
            within = introduction_within(event.text, self.context(None)) if act != "introduction" else None
            if within:
                # "Hello, my name is Tariq and I am from Amman": met, then told the rest
                name, rest = within
                met = self._introduced(face, name, name_confidence(event, name))
                if face.identity is None or not rest:
                    return actions + met
                asked = bool(met) and isinstance(met[-1], Say) and met[-1].text.endswith("?")
                told = self._known_speaker(face, self.analyse(rest, face.identity), replace(event, text=rest))
                # what she would ask a new friend, once she has heard the rest ("Where are you
                # from?" is not asked of one who just said it)
                question = self._gap_question(face.identity) if asked else None
                return actions + (met[:-1] if asked else met) + told + ([Say(question)] if question else [])
            name = bare_name(event.text, self.context(None)) if analysis.act is Act.OTHER else None
            if name:
                # She asked for the name, and the reply is one ("Jonas."): written lower-case, it
                # may be a slip ("helo"), so she makes sure first.
                written = all(w[:1].isupper() for w in event.text.split() if w[:1].isalpha())
                return actions + self._introduced(face, name, name_confidence(event, name) if written else 0.0)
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
        pending = self.beliefs.pending_spelling
        if pending and pending[0].casefold() == speaker.casefold():
            self.beliefs.pending_spelling = None
            if act == "confirmation":
                return self._statement(pending[1], face, turn, replace(event, text=pending[1].utterance))
            if act == "denial":
                return [self._say("spelling_dropped")]
        if act == "statement" and analysis.triples and not all(c[2] for c in analysis.corrections):
            self.beliefs.pending_spelling = (speaker, analysis)  # "Pavel liks reggae": likes?
            return [self._say("confirm_spelling", word=next(c[1] for c in analysis.corrections if not c[2]))]
        if act == "statement" and analysis.triples:
            return self._statement(analysis, face, turn, event)
        if act in ("confirmation", "denial") and self.beliefs.pending_change \
                and self.beliefs.pending_change[0].casefold() == speaker.casefold():
            return self._change_answered(face, turn, event, keep_new=act == "confirmation")
        if act == "retraction" or act == "denial" and self._own_last(speaker):
            return self._retract_last(face, turn, event, deny=act == "denial" or analysis.rule == "own-denial")
        if act in ("confirmation", "denial") and self.beliefs.last_statement:
            return self._agree(face, turn, event, agree=act == "confirmation")
        if act == "correction" and analysis.new_label:
            return self._correction(analysis, face, turn, event)
        return [self._say("not_understood")]

    def _story(self, face: Face, event: Utterance) -> list[Action] | None:
        """A story's event, state or question goes to the theory of mind (None: not a story's line)."""
        def chat() -> str:
            self._open_chat(face)
            return face.chat

        heard = hear(self.tom, event.text, face.identity, chat, face.turns + 1)
        if heard is None:
            return None
        face.turns += 1
        if heard.reply is None:
            self._intend(Intention.LISTEN, Desire.LEARN_ABOUT_PEOPLE, "why_told", name=face.identity)
            # The people the event names together are whom a later "they" is ("Dmitri and Katya
            # moved to Riga." … "They work at the port.").
            self.analyse(event.text, face.identity)
            return []
        if heard.because:
            self._intend(Intention.REPLY, Desire.ANSWER, "why_belief", because=heard.because)
        else:
            self._intend(Intention.REPLY, Desire.ANSWER, "why_asked", name=face.identity)
        return [self._say(heard.reply.template, **heard.reply.slots)]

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
        if face.track is not None:
            self.tom.perceive_arrival(name)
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

    def _statements(self, analysis, speaker: str, chat: str, turn: int, text: str, confidence: float) -> list[Statement]:
        entity = self.voice.entity
        said = [t for t in analysis.triples if not (t.subject.asked or t.object.asked)]
        named = [e for t in said for e in (t.subject, t.object) if self.voice.looks_up(e)]
        # Every label the entities below look up as a friend's, in one request to a remote brain,
        # and whether those `_statement` asks of are people (friends).
        self.people.look_up_ahead([e.label for e in named] + [s for t in said if (s := t.source or analysis.source)],
                                  [e.label for e in named if "person" not in e.types
                                   and e.label.casefold() not in (speaker.casefold(), ROBOT)])
        statements = []
        for t in map(self.voice.typed, said):
            perspective = (t.perspective or analysis.perspective).to_model()
            source = t.source or analysis.source
            reported = self._source_name(source) if source else None
            if reported and reported.casefold() == speaker.casefold():
                reported = None
            statements.append(Statement(Triple(entity(t.subject), t.predicate, entity(t.object)), speaker, chat, turn,
                                        self.clock.now(), text, perspective=perspective, confidence=confidence,
                                        attributed_to=reported))
        return statements

    def _source_name(self, source: str) -> str:
        """A hearsay source's name as the brain keeps people ("lenka-mother": "Lenka's mother")."""
        known = self.people.known_name(source)
        if known:
            return known
        return "'s ".join(language.display_label(part, True) if i == 0 else part
                          for i, part in enumerate(source.split("-")))

    # --- changes of mind and retractions (issue 10) ------------------------------------------

    def _mention_possession(self, st: Statement) -> None:
        """ "I have a tortoise. It is called Shelly.": what someone has is theirs when it is
        spoken of again ("it" is Thabo's tortoise, "her" is Anjali's sister)."""
        words = self.speech.grammar.words
        t = st.triple
        if t.predicate not in words["possession_verbs"] or t.object.label == language.NO_OBJECT \
                or not (self.voice.is_person(t.subject) or written_as_name(t.subject.label, [st.utterance or ""])):
            return  # (one written as a name has what they have: "Brannock has a parrot. Its name is ...")
        label = t.object.label.split()
        if len(label) == 2 and (label[0] in words["cardinals"] or label[0].isdigit()) and label[0] != "one":
            # "two daughters": a group, that "they" and "their" stand for next
            self.beliefs.mention_group((f"{t.subject.label}'s {morphology.plural(label[1])}",))
            return
        if len(label) != 1:
            return
        relative = label[0].casefold() in words["relational_nouns"]
        self.beliefs.mention(f"{t.subject.label}'s {label[0]}", person=relative)

    def _own_last(self, speaker: str):
        """The speaker's own last statement, if the last statement was theirs."""
        last = self.beliefs.last_statement
        return last[0] if last and last[1].casefold() == speaker.casefold() else None

    def _retraction(self, st: Statement, speaker: str, chat: str, turn: int, text: str, deny: bool = False) -> Statement:
        """A new mention by the same person that takes ``st``'s claim back, or denies it (nothing
        is deleted: the earlier mention keeps its perspective)."""
        perspective = (Perspective(polarity=st.perspective.polarity.opposite()) if deny
                       else Perspective(certainty=Certainty.UNDERSPECIFIED))
        return Statement(st.triple, speaker, chat, turn, self.clock.now(), text, perspective=perspective,
                         attributed_to=st.attributed_to)

    def _retract_last(self, face: Face, turn: int, event: Utterance, deny: bool) -> list[Action]:
        last = self._own_last(face.identity)
        if last is None:
            return [self._say("not_understood")]
        self._open_chat(face)
        self.brain.capture_statement(self._retraction(last, face.identity, face.chat, turn, event.text, deny))
        self.beliefs.last_statement = None
        self._intend(Intention.LISTEN, Desire.RESOLVE_CONFLICTS, "why_corrected", name=face.identity)
        return [self._say("retracted_denied" if deny else "retracted")]

    def _change_answered(self, face: Face, turn: int, event: Utterance, keep_new: bool) -> list[Action]:
        """ "Yes" (the new value holds) or "no" (the earlier one does) to her change-of-mind question."""
        who, old, new = self.beliefs.pending_change
        self.beliefs.pending_change = None
        dropped = (Statement(Triple(new.triple.subject, new.triple.predicate, Entity(old)), who, face.chat, turn,
                             self.clock.now(), event.text) if keep_new else new)
        self.brain.capture_statement(self._retraction(dropped, face.identity, face.chat, turn, event.text))
        return []

    def _replaced(self, analysis, statements: list[Statement], speaker: str, chat: str, turn: int,
                  text: str) -> list[Statement]:
        """What a statement takes back: the speaker's last claim after "I was wrong, ...", their
        earlier values of one-valued predicates after "Actually, ...", or the value they did not
        keep after her change-of-mind question."""
        gone: list[Statement] = []
        new = {(s.triple.subject.label.casefold(), s.triple.predicate, s.triple.object.label.casefold())
               for s in statements}
        pending = self.beliefs.pending_change
        if pending and pending[0].casefold() == speaker.casefold():
            self.beliefs.pending_change = None
            who, old, changed = pending
            t = changed.triple
            if (t.subject.label.casefold(), t.predicate, old.casefold()) in new:
                gone.append(changed)  # "No, sorry, I still live in Kumasi"
            elif any(k[:2] == (t.subject.label.casefold(), t.predicate) for k in new):
                gone.append(Statement(Triple(t.subject, t.predicate, Entity(old)), speaker, chat, turn, self.clock.now()))
        denied: list[Statement] = []
        if analysis.retraction in ("retract", "deny"):
            last = self._own_last(speaker)
            if last is not None:
                (denied if analysis.retraction == "deny" else gone).append(last)
        if analysis.retraction or any(s.triple.predicate in self.speech.grammar.words["residence_moves"] for s in statements):
            for st in statements:
                predicate = st.triple.predicate
                if predicate in self.speech.grammar.words["residence_moves"]:
                    predicate = next(iter(self.speech.grammar.words["residence"]))
                for value in self.reactions.own_earlier_values(st.triple.subject.label, predicate,
                                                               st.triple.object.label, speaker):
                    gone.append(Statement(Triple(st.triple.subject, predicate, Entity(value)), speaker, chat, turn,
                                          self.clock.now()))
                if predicate != st.triple.predicate:  # "I moved to Bergen": they live there now
                    statements.append(replace(st, triple=Triple(st.triple.subject, predicate, st.triple.object)))
        return [self._retraction(g, speaker, chat, turn, text, deny=g in denied) for g in gone + denied
                if (g.triple.subject.label.casefold(), g.triple.predicate, g.triple.object.label.casefold()) not in new]

    def _statement(self, analysis, face: Face, turn: int, event: Utterance) -> list[Action]:
        speaker = face.identity
        statements = self._statements(analysis, speaker, face.chat, turn, event.text, event.confidence)
        if not statements:
            return [self._say("not_understood")]
        if analysis.retraction and len(statements) > 1:
            # "Pavel lives in Brno. No wait, he lives in Ostrava.": the first value is said, then replaced
            said = [st for i, st in enumerate(statements) if any(
                _same_slot(st, later) and later.triple.object.label.casefold() != st.triple.object.label.casefold()
                for later in statements[i + 1:])]
            if said:
                self.brain.capture_statements(said)
                self.beliefs.last_statement = (said[-1], speaker)
                statements = [st for st in statements if st not in said]
                turn = face.turns = face.turns + 1
                statements = [replace(s, turn=turn) for s in statements]
        retractions = self._replaced(analysis, statements, speaker, face.chat, turn, event.text)
        if retractions:
            self.brain.capture_statements(retractions)
            turn = face.turns = face.turns + 1  # the new claims are mentions of their own
            statements = [replace(s, turn=turn) for s in statements]
        # Who of them is a person, asked before the write (a statement makes no one a friend):
        # a remote brain read it with the friend lookups, and a write drops what a turn read.
        mentioned = [[(ent.label, self.voice.is_person(ent)) for ent in (st.triple.subject, st.triple.object)
                      if ent.label != language.NO_OBJECT and ent.label.casefold() not in (speaker.casefold(), ROBOT)]
                     for st in statements]
        thoughts = self.brain.capture_statements(statements)
        for st, entities in zip(statements, mentioned):
            for label, person in entities:
                self.beliefs.mention(label, person=person)
            self._mention_possession(st)
        self.beliefs.last_statement = (statements[0], speaker)
        t = statements[0].triple
        self.beliefs.last_claim = (t.subject.label, t.predicate, t.object.label)
        self._intend(Intention.LISTEN, Desire.LEARN_ABOUT_PEOPLE, "why_told", name=speaker)
        lines: list[str] = []
        voiced: list[Statement] = []  # the statements that said something
        for st, th in zip(statements, thoughts):
            if _restates_relative(st, voiced, self.speech.grammar.words["name_predicate"]) \
                    and not (th.negation_conflicts or th.cardinality_conflicts):
                continue
            said = self.reactions.to_statement(st, th, speaker)
            if said:
                voiced.append(st)
            lines += said
        return [Say(line) for line in lines]

    def _agree(self, face: Face, turn: int, event: Utterance, agree: bool) -> list[Action]:
        """ "Yes, you are right" (or "no") to another's statement: the speaker takes that stance."""
        earlier, earlier_speaker = self.beliefs.last_statement
        if earlier_speaker.casefold() == face.identity.casefold():
            return []
        polarity = earlier.perspective.polarity if agree else earlier.perspective.polarity.opposite()
        stance = Statement(earlier.triple, face.identity, face.chat, turn, self.clock.now(), event.text,
                           perspective=Perspective(polarity=polarity), confidence=event.confidence)
        thoughts = self.brain.capture_statement(stance)
        self._intend(Intention.LISTEN, Desire.RESOLVE_CONFLICTS, "why_stance", name=face.identity,
                     other=earlier_speaker)
        return [] if agree else [Say(line) for line in self.reactions.to_statement(stance, thoughts, face.identity)]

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


def _restates_relative(st: Statement, earlier: list[Statement], names) -> bool:
    """ "Karl's wife is called Greta" says Greta is Karl's wife and that Karl's wife's name is
    Greta: the name of a relative the utterance already said back (``earlier``) is not said back twice."""
    t = st.triple
    return t.predicate in names and any(
        f"{e.triple.subject.label}'s {e.triple.predicate}".casefold() == t.subject.label.casefold()
        and e.triple.object.label.casefold() == t.object.label.casefold() for e in earlier)


def _same_slot(a: Statement, b: Statement) -> bool:
    """Two claims about the same subject and predicate."""
    return a.triple.subject.label.casefold() == b.triple.subject.label.casefold() and a.triple.predicate == b.triple.predicate


def _name(name: str) -> str:
    return language.display_label(name, True)
