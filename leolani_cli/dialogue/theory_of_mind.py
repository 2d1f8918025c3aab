"""Theory of mind: where people and things are, and what each person therefore believes.

Every narrated event or state (`leolani_cli.language.events`) and every arrival, departure and
sighting she perceives herself is kept in order, with the place where it happened and what it
changed. Her own knowledge (reality) takes in everything; a person takes in only what happens where
they are (or what they do themselves); what X believes Y believes takes in what X saw while X took
Y to be there too. So a belief of any depth is the story replayed through the eyes of a chain of
people. A derived belief is stored in the brain as that person's perspective with its evidence
(`brain_store.situations`), and the evidence in words is what "Why?" and ``/why`` give.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from datetime import datetime

from brain_store.situations import HeldBelief, SituationEvent

from leolani_cli.dialogue.language import Speech
from leolani_cli.language.events import Narration, Phrase, StoryQuestion, asks_why, clause_of, parse_story

HERE = "here"  # the room she is in herself, for what her own senses report


@dataclass(frozen=True)
class Where:
    """Where an entity is in one mind: at one place (``places`` of one), at one of several, or
    unknown but not at any of ``excluded``. ``via``: the event (its index) that made it so."""

    places: tuple[str, ...] = ()
    excluded: frozenset[str] = frozenset()
    preposition: str = "in"
    via: int = -1


@dataclass(frozen=True)
class InRoomOf:
    """The scene of a state told of a thing in a container whose room is not known yet: the room
    the container turns out to be in (someone handles it there later), else where most people
    were when it was told."""

    container: str
    fallback: str | None


@dataclass
class Happening:
    """One event of the story: what it changed as seen from each place (``views``: scene, facts),
    who did it, and its words."""

    index: int
    kind: str
    actors: tuple[str, ...]
    views: list[tuple[str | InRoomOf | None, dict[str, Where]]]
    text: str
    thing: str | None = None
    claim: str | None = None
    clause: str | None = None  # its words inside another sentence, pronoun subjects named


@dataclass
class Reply:
    """What the tracker gives the dialogue: a template and its slots, and the evidence in words."""

    template: str
    slots: dict[str, str] = field(default_factory=dict)
    because: str | None = None


class TheoryOfMind:
    """The situations of one conversation and the beliefs they give each person.

    Args:
        brain: where events and derived beliefs are stored.
        gender: the gender a first name is taken for (``female``, ``male`` or None), for he/she.
        now: the clock.
        speech: the words of places, things and evidence (``tom_*`` templates of dialogue.toml).
    """

    def __init__(self, brain, gender: Callable[[str], str | None], now: Callable[[], datetime],
                 speech: Speech) -> None:
        self.brain = brain
        self.speech = speech
        self._gender = gender
        self._now = now
        self.log: list[Happening] = []
        self.reality: dict[str, Where] = {}
        self.history: dict[str, list[Where]] = {}  # every place an entity was at, in order
        self.labels: dict[str, str] = {}
        self.people: set[str] = set()
        self.rooms: set[str] = set()
        self.focus: str | None = None  # where the story last took place
        self._recent: list[tuple[str, ...]] = []  # agents of recent events, newest last
        self._things: list[str] = []
        self._beliefs = 0
        self.last_because: str | None = None

    # --- telling --------------------------------------------------------------------------

    def knows(self, phrase: Phrase) -> bool:
        """Whether the story has this entity (a question about others is for the brain's answers)."""
        key = self._resolve_one(phrase, peek=True)
        return key is not None and (key in self.reality or key in self.history or key in self.people)

    def tell(self, story: Narration, narrator: str, chat: str, turn: int, text: str) -> bool:
        """Takes in one narrated event or state; False when it cannot be placed (a pronoun that
        refers to nobody yet)."""
        agents = self._resolve(story.agents, people=story.kind != "state")
        if not agents:
            return False
        if story.thing is not None and story.thing.pronoun == "thing":
            if not self._things:
                return False
            story = replace(story, thing=Phrase(self.labels[self._things[-1]]))
        kind = story.kind
        if kind == "leave":
            carried = [a for a in agents if self._carrier(_key(story.thing.label)) == a]
            kind = "drop" if carried else "exit"
            story = replace(story, kind=kind, thing=story.thing if carried else None,
                            place=None if carried else story.thing)
        happening = getattr(self, f"_{kind}")(story, agents, text)
        if happening is None:
            return False
        happening.clause = self._named_clause(story.text or text, story, agents)
        self._apply(happening)
        self._store(happening, story, agents, narrator, chat, turn, text)
        if story.then is not None:  # "... and then put it in the box", "... before Sally came back"
            return self.tell(story.then, narrator, chat, turn, text)
        return True

    def _key(self, phrase: Phrase, person: bool = False) -> str:
        key = _key(phrase.label)
        self.labels.setdefault(key, phrase.label)
        if person or phrase.name:
            self.people.add(key)
        return key

    def _resolve(self, phrases: tuple[Phrase, ...], people: bool = True) -> tuple[str, ...]:
        """The entities the phrases stand for; ``people``: they are agents (the subjects of a state
        are people only when named so or known as people)."""
        out: list[str] = []
        for p in phrases:
            if p.pronoun == "group":
                group = next((g for g in reversed(self._recent) if len(g) > 1), None) or (
                    self._recent[-1] if self._recent else None)
                if group is None:
                    return ()
                out.extend(group)
            elif p.pronoun:
                one = self._resolve_one(p)
                if one is None:
                    return ()
                out.append(one)
            else:
                out.append(self._key(p, person=people or _key(p.label) in self.people))
        return tuple(dict.fromkeys(out))

    def _resolve_one(self, p: Phrase, peek: bool = False) -> str | None:
        if p.pronoun == "thing":
            return self._things[-1] if self._things else None
        if p.pronoun in ("female", "male"):
            singles = [g[0] for g in reversed(self._recent) if len(g) == 1]
            singles += [a for g in reversed(self._recent) for a in g]
            for name in singles:
                if self._gender(self.labels.get(name, name)) in (None, p.pronoun):
                    return name
            return None
        if p.pronoun == "group":
            return None
        return _key(p.label) if peek else self._key(p)

    def _at(self, key: str, mind: dict[str, Where] | None = None) -> str | None:
        """The place an entity is at for certain in a mind (reality by default), through carriers
        and containers up to a room."""
        mind = self.reality if mind is None else mind
        seen: set[str] = set()
        while key in mind and len(mind[key].places) == 1 and key not in seen:
            seen.add(key)
            key = mind[key].places[0]
            if key in self.rooms:
                return key
        return key if key in self.rooms else None

    def _carrier(self, thing: str) -> str | None:
        where = self.reality.get(thing)
        if where and len(where.places) == 1 and where.places[0] in self.people:
            return where.places[0]
        return None

    def _new(self, kind: str, actors: tuple[str, ...], text: str, thing: str | None = None) -> Happening:
        return Happening(len(self.log), kind, actors, [], text, thing)

    def _present(self, room: str) -> dict[str, Where]:
        """Who and what is in a room now: what someone arriving there sees (the people, and where
        the things in it are, as her own knowledge has them)."""
        seen = {p: Where((room,), via=len(self.log)) for p in self.people if self._at(p) == room}
        seen.update({t: self.reality[t] for t in self._things if t in self.reality and self._at(t) == room})
        return seen

    def _move(self, story: Narration, agents: tuple[str, ...], text: str) -> Happening | None:
        if story.place is None:  # back to where they were before
            left = [w.excluded for w in reversed(self.history.get(agents[0], [])) if w.excluded]
            if not left:
                return None
            back = next(iter(left[0]))
            story = replace(story, place=Phrase(self.labels.get(back, back)))
        room = self._key(story.place)
        self.rooms.add(room)
        h = self._new("move", agents, text)
        for a in agents:
            left = self._at(a)
            if left and left != room:
                h.views.append((left, {a: Where((), frozenset({left}), via=h.index)}))
        arrival = {a: Where((room,), via=h.index) for a in agents}
        h.views.append((room, {**self._present(room), **arrival}))
        self.focus = room
        return h

    def _exit(self, story: Narration, agents: tuple[str, ...], text: str) -> Happening:
        h = self._new("exit", agents, text)
        for a in agents:
            room = self._key(story.place) if story.place else self._at(a)
            if room is None:
                continue
            self.rooms.add(room)
            h.views.append((room, {a: Where((), frozenset({room}), via=h.index)}))
        return h

    def _thing_event(self, kind: str, story: Narration, agents: tuple[str, ...], text: str,
                     place: str, preposition: str = "in") -> Happening:
        thing = self._key(story.thing)
        scene = self._at(agents[0]) or self.focus
        h = self._new(kind, agents, text, thing)
        facts = {thing: Where((place,), preposition=preposition, via=h.index)}
        if scene:
            # A container is in the room where someone handles what is in it, and stays there.
            before = self.reality.get(thing)
            if before is not None and len(before.places) == 1 and self._unplaced(before.places[0]):
                self.reality[before.places[0]] = Where((scene,), via=h.index)
            if self._unplaced(place):
                facts[place] = Where((scene,), via=h.index)
        h.views.append((scene, facts))
        self._things.append(thing)
        return h

    def _place(self, story: Narration, agents: tuple[str, ...], text: str) -> Happening:
        return self._thing_event("place", story, agents, text, self._key(story.place), (story.preposition or self.speech.say("tom_in")))

    def _take(self, story: Narration, agents: tuple[str, ...], text: str) -> Happening:
        return self._thing_event("take", story, agents, text, agents[0], "with")

    def _drop(self, story: Narration, agents: tuple[str, ...], text: str) -> Happening | None:
        room = self._at(agents[0])
        if room is None:
            return None
        return self._thing_event("drop", story, agents, text, room)

    def _give(self, story: Narration, agents: tuple[str, ...], text: str) -> Happening:
        recipient = self._key(story.recipient, person=True)
        return self._thing_event("give", story, agents, text, recipient, "with")

    def _state(self, story: Narration, subjects: tuple[str, ...], text: str) -> Happening:
        place = self._key(story.place)
        people = [s for s in subjects if s in self.people]
        things = [s for s in subjects if s not in self.people]
        h = self._new("state", tuple(people), text)  # someone is where they are: they know it
        if people:
            self.rooms.update(_key(p.label) for p in (story.alternatives or (story.place,)))
        facts: dict[str, Where] = {}
        for s in subjects:
            if story.negated:
                before = self.reality.get(s, Where())
                places = tuple(p for p in before.places if p != place)
                facts[s] = Where(places if len(places) != 1 or len(before.places) > 1 else (),
                                 before.excluded | {place}, via=h.index)
            elif story.alternatives:
                facts[s] = Where(tuple(self._key(p) for p in story.alternatives), via=h.index)
            else:
                facts[s] = Where((place,), preposition=(story.preposition or self.speech.say("tom_in")), via=h.index)
        scene: str | InRoomOf | None = None
        if things:
            self._things.extend(things)
            h.thing = things[-1]
            scene = self._at(place) or (InRoomOf(place, self._crowded()) if self._unplaced(place) else self.focus)
        elif people and not story.negated and not story.alternatives:
            scene = place
        h.views.append((scene, facts))
        return h

    def _unplaced(self, key: str) -> bool:
        """A container (or any place) not yet known to be in a room."""
        return key not in self.reality and key not in self.people and key not in self.rooms

    def _crowded(self) -> str | None:
        """The room where most people are now (the story's last place on a tie)."""
        counts: dict[str, int] = {}
        for p in self.people:
            room = self._at(p)
            if room:
                counts[room] = counts.get(room, 0) + 1
        if not counts:
            return self.focus
        best = max(counts.values())
        return self.focus if counts.get(self.focus or "", 0) == best else max(counts, key=lambda r: counts[r])

    def _scene(self, scene: str | InRoomOf | None) -> str | None:
        if isinstance(scene, InRoomOf):
            return self._at(scene.container) or scene.fallback
        return scene

    def _apply(self, h: Happening) -> None:
        self.log.append(h)
        subjects = h.actors or tuple(k for _, facts in h.views for k in facts if k in self.people)[:1]
        if subjects:
            self._recent.append(subjects)
        for _, facts in h.views:
            for key, where in facts.items():
                self.reality[key] = where
                self.history.setdefault(key, []).append(where)

    def _store(self, h: Happening, story: Narration, agents, narrator: str, chat: str, turn: int, text: str) -> None:
        subject, predicate, obj = _claim(h, story, agents, self)
        classes = {self.labels.get(k, k): "person" for k in agents if k in self.people}
        if h.kind in ("move", "exit") and obj:
            classes[obj] = "room"
        h.claim = self.brain.capture_event(SituationEvent(
            len(self.log), subject, predicate, obj, [self.labels.get(a, a) for a in h.actors], narrator,
            chat, turn, self._now(), text, negated=story.negated), classes)

    # --- perceiving ------------------------------------------------------------------------

    def perceive_arrival(self, name: str) -> None:
        """Someone came into her view: they are here now (and see who and what is)."""
        text = self.speech.say("tom_seen_arrival", name=name)
        self._perceived("move", Narration("move", (Phrase(name, name=True),), place=Phrase(HERE)), text)

    def perceive_departure(self, name: str) -> None:
        """Someone left her view: they are no longer here, and see nothing more of it."""
        text = self.speech.say("tom_seen_departure", name=name)
        self._perceived("exit", Narration("exit", (Phrase(name, name=True),), place=Phrase(HERE)), text)

    def perceive_object(self, label: str) -> None:
        """She saw a thing here: it is here, and whoever is here sees it too."""
        thing = self._key(Phrase(label))
        text = self.speech.say("tom_seen_object", thing=self._phrase(thing))
        h = self._new("state", (), text, thing)
        h.views.append((HERE, {thing: Where((HERE,), via=h.index)}))
        self._apply(h)

    def _perceived(self, kind: str, story: Narration, text: str) -> None:
        agents = self._resolve(story.agents)
        if not agents:
            return
        h = getattr(self, f"_{kind}")(story, agents, text)
        self._apply(h)

    # --- minds -----------------------------------------------------------------------------

    def minds(self, chain: tuple[str, ...], upto: int | None = None) -> list[dict[str, Where]]:
        """The story replayed through a chain of people: for each depth (0 hers, 1 the first
        person's, ...) where each entity is in that mind (after the first ``upto`` events)."""
        minds: list[dict[str, Where]] = [{} for _ in range(len(chain) + 1)]
        for h in self.log[:upto]:
            for seen_at, facts in h.views:
                for k, seen in enumerate(self._seeing(chain, h, seen_at, minds)):
                    if seen:
                        minds[k].update(facts)
        return minds

    def _seeing(self, chain: tuple[str, ...], h: Happening, seen_at, minds: list[dict[str, Where]]) -> list[bool]:
        """For each depth of the chain, whether that mind takes in one view of an event: the person
        did it, or is where it happens as the next mind out has them."""
        scene = self._scene(seen_at)
        seeing = [True]
        for k, person in enumerate(chain):
            seeing.append(seeing[-1] and (person in h.actors or (
                scene is not None and self._at(person, minds[k]) == scene)))
        return seeing

    def _missed_by(self, chain: tuple[str, ...], thing: str, index: int) -> str | None:
        """The first person of the chain who (as the chain has it) did not see an event move a thing."""
        h = self.log[index]
        minds = self.minds(chain, index)
        for seen_at, facts in h.views:
            if thing in facts:
                seeing = self._seeing(chain, h, seen_at, minds)
                return next((chain[k - 1] for k in range(1, len(seeing)) if not seeing[k]), None)
        return None

    def _believed(self, thing: str, chain: tuple[str, ...]) -> tuple[Where | None, bool]:
        """Where the innermost of ``chain`` is believed to think ``thing`` is; certain is False when
        they never saw it and are taken to believe what the next mind out believes."""
        minds = self.minds(chain)
        for depth in range(len(chain), -1, -1):
            where = minds[depth].get(thing)
            if where is not None:
                return where, depth == len(chain)
        return None, False

    # --- questions -------------------------------------------------------------------------

    def answer(self, q: StoryQuestion) -> Reply | None:
        """The reply to a question about the story; None when it is about nothing in the story."""
        if not self.knows(q.target):
            return None
        target = self._resolve_one(q.target, peek=True)
        holders = tuple(_key(h.label) if not h.pronoun else self._resolve_one(h, peek=True) for h in q.holders)
        if any(h is None for h in holders):
            return None
        self.last_because = None
        if q.kind == "whether":
            return self._whether(target, _key(q.place.label))
        if q.kind == "carrying":
            things = [self.labels.get(k, k) for k, w in self.reality.items() if w.places == (target,)]
            if not things and not any(w.places == (target,) for ws in self.history.values() for w in ws):
                return None  # no story has them handle anything: what they have is the dialogue's to answer
            if not things:
                return Reply("tom_carrying_nothing")
            return Reply("tom_carrying", {"things": self._and([self._phrase(_key(t)) for t in things])})
        if q.time == "beginning":
            first = next((w for w in self.history.get(target, []) if len(w.places) == 1), None)
            return self._place_reply(target, first)
        if q.time == "before" and q.before is not None:
            return self._place_reply(target, self._before(target, _key(q.before.label)))
        if not holders or q.time == "reality":
            where = self.reality.get(target)
            reply = self._place_reply(target, where)
            if where is not None and len(where.places) == 1 and 0 <= where.via < len(self.log):
                # Her own knowledge has its evidence too: the event that put it there.
                reply.because = self.last_because = self.speech.say(
                    "tom_evidence_fact", thing=self._phrase(target), where=self._where(where.places[0], where.preposition),
                    seen=self._clause(self.log[where.via]))
            return reply
        where, certain = self._believed(target, holders)
        reply = self._place_reply(target, where, certain=certain, holder=holders[-1])
        if where is not None and where.places:
            because = self._because(target, holders, where)
            reply.because = because
            self.last_because = because
            self._beliefs += 1
            self.brain.capture_belief(HeldBelief(
                [self.labels.get(h, h) for h in holders], self.labels.get(target, target),
                self.labels.get(where.places[0], where.places[0]),
                self.log[where.via].claim if 0 <= where.via < len(self.log) else None, because,
                self._now(), certain), self._beliefs)
        return reply

    def _whether(self, target: str, place: str) -> Reply:
        where = self.reality.get(target)
        if where is None:
            return Reply("tom_dont_know")
        if place in where.places:
            return Reply("tom_yes" if len(where.places) == 1 else "tom_maybe")
        if where.places and len(where.places) == 1 and place in self.rooms and self._at(target) == place:
            return Reply("tom_yes")
        if where.places or place in where.excluded:
            return Reply("tom_no")
        return Reply("tom_maybe")

    def _before(self, target: str, place: str) -> Where | None:
        places = [w for w in self.history.get(target, []) if len(w.places) == 1]
        for i in range(len(places) - 1, 0, -1):
            if places[i].places[0] == place and places[i - 1].places[0] != place:
                return places[i - 1]
        return None

    def _place_reply(self, target: str, where: Where | None, certain: bool = True, holder: str | None = None) -> Reply:
        thing = self._phrase(target)
        if where is None:
            return Reply("tom_unknown", {"thing": thing})
        if len(where.places) == 1:
            slots = {"where": self._where(where.places[0], where.preposition), "thing": thing}
            if not certain:
                slots["holder"] = self.labels.get(holder, holder) if holder else thing
            return Reply("tom_place" if certain else "tom_place_assumed", slots)
        if where.places:
            options = [self._where(p, where.preposition) for p in where.places]
            return Reply("tom_alternatives", {"first": ", ".join(options[:-1]), "last": options[-1]})
        return Reply("tom_not_there", {"thing": thing, "where": self._and(
            [self._where(p, "") for p in sorted(where.excluded)])})

    def _phrase(self, key: str) -> str:
        label = self.labels.get(key, key)
        return label if key in self.people else self.speech.say("tom_thing", label=label)

    def _where(self, key: str, preposition: str) -> str:
        """"in the box", "with Mary", "here": where something is, in words."""
        if key in self.people:
            return self.speech.say("tom_with", name=self.labels.get(key, key))
        if key == HERE:
            return self.speech.say("tom_here")
        return self.speech.say("tom_at", preposition=preposition or self.speech.say("tom_in"),
                               thing=self._phrase(key))

    def _and(self, items: list[str]) -> str:
        return items[0] if len(items) == 1 else self.speech.say("tom_and", first=", ".join(items[:-1]), last=items[-1])

    def _clause(self, h: Happening) -> str:
        """An event's words inside a sentence ("Anne moved the marble to the box")."""
        return self.speech.lower_first(h.clause or clause_of(h.text), proper=lambda w: w.casefold() in self.people)

    def _named_clause(self, text: str, story: Narration, agents: tuple[str, ...]) -> str:
        """The told clause with a pronoun subject replaced by whom it stands for ("she put it in
        the box" -> "Anne put it in the box"), so the evidence can be read on its own."""
        clause = clause_of(text)
        first, _, rest = clause.partition(" ")
        if story.agents and story.agents[0].pronoun and first.casefold() == story.agents[0].label.casefold():
            return f"{self._and([self.labels.get(a, a) for a in agents])} {rest}"
        return clause

    def _because(self, thing: str, chain: tuple[str, ...], where: Where) -> str:
        """The evidence of a belief in words: what the believer saw, and what they missed."""
        say = self.speech.say
        name = self.labels.get
        belief = say("tom_belief", holder=name(chain[-1], chain[-1]), thing=self._phrase(thing),
                     where=self._where(where.places[0], where.preposition))
        for outer in reversed(chain[:-1]):
            belief = say("tom_belief_nested", holder=name(outer, outer), belief=belief)
        real = self.reality.get(thing)
        pronoun = self._pronoun(chain[-1])
        if real is not None and real.via != where.via and 0 <= real.via < len(self.log):
            missed = self._clause(self.log[real.via])
            who = self._missed_by(chain, thing, real.via) or chain[-1]
            # In a chain, name who missed it: "he" could be anyone of it.
            pronoun = self._pronoun(who) if len(chain) == 1 else self.labels.get(who, who)
            gone = next((h for h in reversed(self.log[where.via + 1:real.via])
                         if who in h.actors and h.kind in ("exit", "move")), None)
            left = next((s for s, facts in gone.views if who in facts and facts[who].excluded),
                        None) if gone is not None else None
            if left == HERE:
                return say("tom_evidence_left_here", belief=belief, pronoun=pronoun, missed=missed)
            if left:
                return say("tom_evidence_left", belief=belief, pronoun=pronoun, place=self._phrase(left), missed=missed)
            return say("tom_evidence_missed", belief=belief, pronoun=pronoun, missed=missed)
        if 0 <= where.via < len(self.log) and chain[-1] in self.log[where.via].actors:
            return say("tom_evidence_did", belief=belief, seen=self._clause(self.log[where.via]))
        if 0 <= where.via < len(self.log):
            return say("tom_evidence_saw", belief=belief, pronoun=pronoun, seen=self._clause(self.log[where.via]))
        return belief

    def _pronoun(self, key: str) -> str:
        label = self.labels.get(key, key)
        return self.speech.pronouns(self._gender(label), label)[0]


def _key(label: str) -> str:
    return label.casefold()


def _claim(h: Happening, story: Narration, agents: tuple[str, ...], tom: TheoryOfMind) -> tuple[str, str, str]:
    """The claim an event is stored as: ``Mary go-to garden``, ``apple put-in box``, ``apple be-in box``."""
    label = tom.labels.get
    if h.kind == "move":
        room = h.views[-1][0]  # the room arrived at (also for "came back", which names none)
        return label(agents[0], agents[0]), "go-to", label(room, room)
    if h.kind == "exit":
        place = next((s for s, _ in h.views if s), "") or ""
        return label(agents[0], agents[0]), "leave", label(place, place)
    if h.kind in ("place", "drop"):
        facts = h.views[0][1]
        return label(h.thing, h.thing), "put-in", label(facts[h.thing].places[0], facts[h.thing].places[0])
    if h.kind == "take":
        return label(h.thing, h.thing), "taken-by", label(agents[0], agents[0])
    if h.kind == "give":
        recipient = h.views[0][1][h.thing].places[0]
        return label(h.thing, h.thing), "given-to", label(recipient, recipient)
    subject = agents[0]
    return label(subject, subject), "be-in", story.place.label


@dataclass
class Heard:
    """What a story line calls for: the reply (None: nothing to say, the story goes on) and the
    evidence of the answer (for ``/why``)."""

    reply: Reply | None
    because: str | None = None


def hear(tom: TheoryOfMind, text: str, narrator: str, chat: Callable[[], str], turn: int) -> Heard | None:
    """A line said to her, if it is a story's: an event or state (taken in), a question about the
    story (answered), or "Why?" after such an answer. None: not a story's line (the dialogue's
    grammar reads it). ``chat`` opens the narrator's chat when an event needs one."""
    story = parse_story(text)
    if story is None:
        if tom.last_because is not None and asks_why(text):
            return Heard(Reply("tom_because", {"because": tom.last_because}), tom.last_because)
        return None
    if isinstance(story, StoryQuestion):
        reply = tom.answer(story)
        return Heard(reply, reply.because) if reply is not None else None
    if not tom.tell(story, narrator, chat(), turn, text):
        return None
    return Heard(None)
