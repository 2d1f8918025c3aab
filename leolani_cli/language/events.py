"""Narrated events, states and belief questions: "Sally put the marble in the basket.", "Anne is no
longer in the kitchen.", "Where will Sally look for the marble?".

The words are data (``grammars/en/events.toml``); this module reads a sentence by structure: a
subject (names joined by "and", a pronoun, or a thing), a verb found by its lemma in a verb class,
and what follows it (a direct object, a preposition and its noun). What the verb class and the
structure together mean is decided here once for every verb of the class, never per sentence.
Pronouns are left for the dialogue to resolve (it knows who was talked about).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from functools import cache, lru_cache

from grammars import language_dir

from leolani_cli.language.grammar import parse_toml
from leolani_cli.language.morphology import verb_lemma

_WORD = re.compile(r"[\w']+|&")
_WORD_OR_COMMA = re.compile(_WORD.pattern + "|,")  # the words, and the commas between them


@dataclass(frozen=True)
class Phrase:
    """A noun phrase of a story: a person's name, a thing or place ("green_bucket"), or a pronoun.

    Args:
        label: the words without their determiner, as written ("Sally", "green bucket").
        pronoun: for a pronoun, what it refers to: ``female``, ``male``, ``group`` or ``thing``.
        name: written as a name (no determiner, capitalised).
    """

    label: str
    pronoun: str | None = None
    name: bool = False


@dataclass(frozen=True)
class Narration:
    """One narrated event or state.

    ``kind`` is one of ``move`` (the agents go to ``place``), ``exit`` (they leave ``place``, or
    where they are when None), ``take``, ``drop``, ``leave`` (a place or a thing: the dialogue
    decides by what the agent carries), ``place`` (``thing`` put at ``place``), ``give`` (``thing``
    to ``recipient``) and ``state`` (``agents`` are at ``place``; ``negated``: not there;
    ``alternatives``: at one of them).
    """

    kind: str
    agents: tuple[Phrase, ...]
    thing: Phrase | None = None
    place: Phrase | None = None
    recipient: Phrase | None = None
    preposition: str = ""
    negated: bool = False
    alternatives: tuple[Phrase, ...] = ()
    then: Narration | None = None  # the next event of the sentence ("... and then put it in the box")
    text: str = ""  # its own words, when the sentence tells more than one event by clauses of time


@dataclass(frozen=True)
class StoryQuestion:
    """A question about where something is, or is believed to be.

    ``kind``: ``where`` (the place of ``target``), ``whether`` (is ``target`` at ``place``?) or
    ``carrying`` (what ``target`` has). ``holders``: whose belief, outermost first ("Where does
    Anne think that Sally searches for the marble?" has Anne, Sally); empty for what is so.
    ``time``: ``now``, ``reality`` ("really"), ``beginning`` or ``before`` (``before`` the place).
    """

    kind: str
    target: Phrase
    holders: tuple[Phrase, ...] = ()
    time: str = "now"
    place: Phrase | None = None
    before: Phrase | None = None


@dataclass(frozen=True)
class EventGrammar:
    """The word lists of ``events.toml``, multi-word entries as word tuples."""

    sequence: frozenset[tuple[str, ...]]
    pronouns: dict[str, str]  # word -> female | male | group | thing
    conj_and: frozenset[str]
    conj_or: frozenset[str]
    either: frozenset[str]
    determiners: frozenset[str]
    fillers: frozenset[tuple[str, ...]]
    verbs: dict[str, frozenset[tuple[str, ...]]]  # class -> lemma phrases
    prepositions: dict[str, frozenset[tuple[str, ...]]]
    negation: frozenset[tuple[str, ...]]
    questions: dict[str, frozenset[tuple[str, ...]]]
    non_story_subjects: frozenset[str]
    earlier: frozenset[tuple[str, ...]] = frozenset()  # clauses of time whose event comes first
    later: frozenset[tuple[str, ...]] = frozenset()  # ... whose event comes after the main one
    absent: frozenset[tuple[str, ...]] = frozenset()
    perfect: frozenset[str] = frozenset()
    possessive: str = ""
    resulting: dict[str, str] = field(default_factory=dict)  # destination -> location preposition
    function_words: frozenset[str] = field(default=frozenset())


def _phrases(values: list[str]) -> frozenset[tuple[str, ...]]:
    return frozenset(tuple(v.split()) for v in values)


@cache
def event_grammar() -> EventGrammar:
    """Reads ``grammars/en/events.toml`` (once).

    Raises:
        ValueError: a section the module needs is missing.
    """
    path = language_dir("en") / "events.toml"
    data = parse_toml(path, path.read_text(encoding="utf-8"))  # parsed once, then from the cache
    try:
        pronouns = {w: kind for kind, words in data["pronouns"].items() for w in words}
        prepositions = {k: _phrases(v) for k, v in data["prepositions"].items()}
        questions = {k: _phrases(v) for k, v in data["questions"].items()}
        g = EventGrammar(
            sequence=_phrases(data["sequence"]["words"]),
            pronouns=pronouns,
            conj_and=frozenset(data["conjunctions"]["and"]),
            conj_or=frozenset(data["conjunctions"]["or"]),
            either=frozenset(data["conjunctions"]["either"]),
            determiners=frozenset(data["determiners"]["words"]),
            fillers=_phrases(data["fillers"]["words"]),
            verbs={k: _phrases(v) for k, v in data["verbs"].items()},
            prepositions=prepositions,
            negation=_phrases(data["states"]["negation"]),
            questions=questions,
            non_story_subjects=frozenset(data["subjects"]["not_in_stories"]),
            earlier=_phrases(data["time_clauses"]["earlier"]),
            later=_phrases(data["time_clauses"]["later"]),
            absent=_phrases(data["states"]["absent"]),
            perfect=frozenset(data["states"]["perfect"]),
            resulting={str(k): str(v) for k, v in data["resulting_preposition"].items()},
            possessive=str(data["determiners"].get("possessive_ending", "")),
        )
    except (KeyError, TypeError) as exc:
        raise ValueError(f"{path}: section or key missing: {exc}") from exc
    # Words that end a noun phrase: every grammatical word of the file.
    words = {w for group in (*g.prepositions.values(), *g.questions.values(), g.negation, g.fillers, g.sequence,
                             g.earlier, g.later) for phrase in group for w in phrase}
    words |= g.conj_and | g.conj_or | g.either | set(g.pronouns)
    return EventGrammar(**{**g.__dict__, "function_words": frozenset(words)})


# --- reading ---------------------------------------------------------------------------------


def _words(text: str) -> list[str]:
    return _WORD.findall(text.replace("\u2019", "'"))


@lru_cache(maxsize=256)
def _by_first_word(phrases: frozenset[tuple[str, ...]]) -> dict[str, list[tuple[str, ...]]]:
    """The phrases by their first word, longest first (a sentence is read word by word)."""
    index: dict[str, list[tuple[str, ...]]] = {}
    for phrase in sorted(phrases, key=len, reverse=True):
        index.setdefault(phrase[0], []).append(phrase)
    return index


def _match(words: list[str], i: int, phrases: frozenset[tuple[str, ...]]) -> int:
    """The length of the longest phrase of ``phrases`` at ``words[i:]`` (lower case), 0 if none."""
    if i >= len(words):
        return 0
    for phrase in _by_first_word(phrases).get(words[i], ()):
        n = len(phrase)
        if tuple(words[i:i + n]) == phrase:
            return n
    return 0


class _Reader:
    """One sentence's words and a position in them."""

    def __init__(self, words: list[str], grammar: EventGrammar) -> None:
        self.w = words
        self.low = [w.lower() for w in words]
        self.i = 0
        self.g = grammar

    @property
    def done(self) -> bool:
        return self.i >= len(self.w)

    def peek(self) -> str:
        return self.low[self.i] if not self.done else ""

    def take(self, phrases: frozenset[tuple[str, ...]]) -> tuple[str, ...] | None:
        n = _match(self.low, self.i, phrases)
        if not n:
            return None
        found = tuple(self.low[self.i:self.i + n])
        self.i += n
        return found

    def word(self, words: frozenset[str]) -> bool:
        if self.peek() in words:
            self.i += 1
            return True
        return False

    def clause_ends(self) -> bool:
        """At the end of the sentence, or of a clause another one follows ("and then ...")."""
        return self.done or bool(_match(self.low, self.i, self.g.sequence))

    def skip_fillers(self) -> None:
        """Words that add nothing to the event ("there", "again"), and a purpose ("for a walk")."""
        while True:
            if self.take(self.g.fillers):
                continue
            mark = self.i
            if self.take(self.g.prepositions["purpose"]) and self.phrase() is not None:
                continue
            self.i = mark
            return

    def verbs(self, classes: tuple[str, ...]) -> list[tuple[int, str, tuple[str, ...]]]:
        """The verbs of ``classes`` that start here, by lemma with their particles, longest first:
        (words used, class, lemma phrase)."""
        if self.done:
            return []
        rest = [verb_lemma(self.peek())] + self.low[self.i + 1:]
        found = []
        for cls in classes:
            for phrase in _by_first_word(self.g.verbs.get(cls, frozenset())).get(rest[0], ()):
                n = len(phrase)
                if tuple(rest[:n]) == phrase:
                    found.append((n, cls, phrase))
        return sorted(found, key=lambda f: -f[0])

    def verb(self, classes: tuple[str, ...]) -> tuple[str, tuple[str, ...]] | None:
        """The longest verb of one of ``classes`` here (consumed): (class, lemma phrase)."""
        found = self.verbs(classes)
        if not found:
            return None
        self.i += found[0][0]
        return found[0][1], found[0][2]

    def is_verb_here(self) -> bool:
        return bool(self.verbs(tuple(self.g.verbs)))

    def phrase(self) -> Phrase | None:
        """A noun phrase: a pronoun, a name (capitalised words), or a determiner and its words."""
        if self.done:
            return None
        word = self.peek()
        if word in self.g.pronouns:
            self.i += 1
            return Phrase(word, pronoun=self.g.pronouns[word])
        if word in self.g.non_story_subjects:
            return None
        possessive = bool(self.g.possessive) and word.endswith(self.g.possessive) and self.i + 1 < len(self.w)
        if word in self.g.determiners or possessive:
            start = self.i = self.i + 1
            while not self.done and self.peek() not in self.g.function_words and not (
                    self.i > start and self.is_verb_here()):
                self.i += 1
            if self.i == start:
                return None
            return Phrase(" ".join(self.w[start:self.i]))
        start = self.i
        # "Yesterday I ...": the speaker's "I" is never part of a name
        while not self.done and self.w[self.i][:1].isupper() and self.peek() not in self.g.function_words \
                and self.peek() not in self.g.non_story_subjects:
            self.i += 1
        if self.i == start:
            return None
        return Phrase(" ".join(self.w[start:self.i]), name=True)

    def phrases(self) -> tuple[Phrase, ...]:
        """Noun phrases joined by "and" ("Mary, John and Sue": the commas are gone with the punctuation)."""
        found: list[Phrase] = []
        while True:
            p = self.phrase()
            if p is None:
                return tuple(found)
            found.append(p)
            mark = self.i
            if not self.word(self.g.conj_and):
                return tuple(found)
            if self.phrase_ahead():
                continue
            self.i = mark
            return tuple(found)

    def phrase_ahead(self) -> bool:
        mark = self.i
        p = self.phrase()
        self.i = mark
        return p is not None


def clause_of(text: str) -> str:
    """A told sentence as a clause to go inside another: without its sequence words and its final
    punctuation ("Afterwards Anne moved the marble." -> "Anne moved the marble")."""
    words = text.strip().rstrip(".!?").split()
    r = _Reader(words, event_grammar())
    while r.take(r.g.sequence):
        pass
    return " ".join(words[r.i:]) if r.i < len(words) else " ".join(words)


def asks_why(text: str) -> bool:
    """Whether the sentence asks for the reason of the last answer ("Why?", "How come?")."""
    words = tuple(w.lower() for w in _words(text))
    return bool(words) and words in event_grammar().questions["why"]


def parse_story(text: str) -> Narration | StoryQuestion | None:
    """The event, state or question a sentence tells of, or None when it is none of them."""
    g = event_grammar()
    words = _words(text)
    if not words:
        return None
    r = _Reader(words, g)
    if text.rstrip().endswith("?") or r.peek() in {w for p in g.questions["where"] | g.questions["what"] for w in p}:
        return _question(r)
    return _with_time_clause(words, _commas(text), g) or _narration(r)


def _commas(text: str) -> frozenset[int]:
    """The positions in the sentence's words that a comma stands before."""
    at, found = 0, set()
    for token in _WORD_OR_COMMA.findall(text.replace("\u2019", "'")):
        if token == ",":
            found.add(at)
        else:
            at += 1
    return frozenset(found)


def _with_time_clause(words: list[str], commas: frozenset[int], g: EventGrammar) -> Narration | None:
    """A sentence of two clauses joined by a word of time, leading ("While Sally is away, Anne
    moves the marble.") or following ("... before Sally came back"): both events, in the order the
    word gives. Both clauses must read whole; else None."""
    low = [w.lower() for w in words]
    start = 0
    while n := _match(low, start, g.sequence):
        start += n
    for at in range(start, len(words)):
        for phrases, earlier_first in ((g.earlier, True), (g.later, False)):
            n = _match(low, at, phrases)
            if not n:
                continue
            if at == start:  # leading: the clause ends at its comma, else where the main one reads whole
                cuts = sorted(c for c in commas if c > at + n) or range(len(words) - 1, at + n, -1)
                for cut in cuts:
                    clause, main = _whole(words[at + n:cut], g), _whole(words[cut:], g)
                    if clause and main:
                        return _in_order(clause, main, earlier_first)
            else:
                main, clause = _whole(words[start:at], g), _whole(words[at + n:], g)
                if clause and main:
                    return _in_order(clause, main, earlier_first)
    return None


def _whole(words: list[str], g: EventGrammar) -> Narration | None:
    """The narration these words tell when they read to their end, with its words."""
    story = _narration(_Reader(words, g)) if words else None
    return replace(story, text=" ".join(words)) if story is not None else None


def _in_order(clause: Narration, main: Narration, clause_first: bool) -> Narration:
    first, second = (clause, main) if clause_first else (main, clause)
    return _chain(first, second)


def _chain(first: Narration, second: Narration) -> Narration:
    return replace(first, then=second if first.then is None else _chain(first.then, second))


def _narration(r: _Reader) -> Narration | None:
    g = r.g
    while r.take(g.sequence):
        pass
    agents = r.phrases()
    if not agents:
        return None
    r.skip_fillers()
    if r.verb(("be",)):
        return _state(r, agents)
    mark = r.i
    event = _predicate(r, agents)
    if event is None and r.word(g.perfect):  # "Tom had left the garage"
        event = _predicate(r, agents)
    if event is None:
        r.i = mark
    return event


def _predicate(r: _Reader, agents: tuple[Phrase, ...]) -> Narration | None:
    """What the agents did: a verb and what follows it, and maybe "and (then)" another such."""
    g = r.g
    start = r.i
    # A verb with its particles ("walk out") or without them ("walk" + "out of"): the first
    # reading, longest first, that the rest of the sentence fits.
    for n, _, lemma in r.verbs(("movement", "returning", "arrival", "departure", "departure_bare", "taking",
                                "dropping", "placing", "giving")):
        r.i = start + n
        classes = {cls for cls, phrases in g.verbs.items() if lemma in phrases}
        r.skip_fillers()
        event = _after_verb(r, agents, classes)
        r.skip_fillers()
        if event is None:
            continue
        if r.done:
            return event
        if r.take(g.sequence):
            while r.take(g.sequence):
                pass
            rest = _predicate(r, agents)
            if rest is not None:
                return replace(event, then=rest)
    r.i = start
    return None


def _after_verb(r: _Reader, agents: tuple[Phrase, ...], classes: set[str]) -> Narration | None:
    g = r.g
    if r.clause_ends():
        if "departure_bare" in classes:
            return Narration("exit", agents)
        # "came back": to where they were before (the dialogue knows where that is).
        return Narration("move", agents) if "returning" in classes else None
    prep = r.take(g.prepositions["source"])
    if prep and classes & {"movement", "departure", "departure_bare"}:
        place = r.phrase()
        return Narration("exit", agents, place=place) if place else None
    prep = r.take(g.prepositions["destination"])
    if prep:
        place = r.phrase()
        if place and "movement" in classes:
            return Narration("move", agents, place=place, preposition=_resulting(g, prep))
        return None
    thing = r.phrase()
    if thing is None:
        return None
    r.skip_fillers()
    if "taking" in classes and r.take(g.prepositions["source"]):  # "took the marble out of the basket"
        source = r.phrase()
        return Narration("take", agents, thing=thing, place=source) if source else None
    if r.clause_ends():
        if classes & {"departure", "dropping"} == {"departure", "dropping"}:
            return Narration("leave", agents, thing=thing)
        for cls, kind in (("arrival", "move"), ("departure", "exit")):
            if cls in classes:
                return Narration(kind, agents, place=thing)
        if "taking" in classes:
            return Narration("take", agents, thing=thing)
        if "dropping" in classes:
            return Narration("drop", agents, thing=thing)
        return None
    if "giving" in classes:
        if r.take(g.prepositions["recipient"]):
            recipient = r.phrase()
            return Narration("give", agents, thing=thing, recipient=recipient) if recipient else None
        second = r.phrase()  # "handed Mary the apple"
        return Narration("give", agents, thing=second, recipient=thing) if second else None
    prep = r.take(g.prepositions["destination"])
    if prep and classes & {"placing", "movement"}:
        place = r.phrase()
        return Narration("place", agents, thing=thing, place=place, preposition=_resulting(g, prep)) if place else None
    return None


def _resulting(g: EventGrammar, preposition: tuple[str, ...]) -> str:
    """Where a destination leaves its thing: "to the box" is "in the box"."""
    word = " ".join(preposition)
    return g.resulting.get(word, word)


def _state(r: _Reader, agents: tuple[Phrase, ...]) -> Narration | None:
    g = r.g
    mark = r.i
    r.skip_fillers()
    if r.take(g.absent):  # "Sally is away": she has left where she was
        r.skip_fillers()
        if r.done:
            return Narration("exit", agents)
    r.i = mark
    negated = bool(r.take(g.negation))
    either = r.word(g.either)
    prep = r.take(g.prepositions["location"])
    if not prep:
        return None
    place = r.phrase()
    if place is None:
        return None
    alternatives = [place]
    while r.word(g.conj_or):
        r.take(g.prepositions["location"])
        other = r.phrase()
        if other is None:
            return None
        alternatives.append(other)
    r.skip_fillers()
    if not r.done or (either and len(alternatives) < 2):
        return None
    return Narration("state", agents, place=place, preposition=" ".join(prep), negated=negated,
                     alternatives=tuple(alternatives) if len(alternatives) > 1 else ())


# --- questions -------------------------------------------------------------------------------


def _question(r: _Reader) -> StoryQuestion | None:
    g, q = r.g, r.g.questions
    if r.take(q["where"]):
        r.take(q["auxiliaries"])
        located = _located(r)
        if located is None or not r.done:
            return None
        return located
    if r.take(q["what"]):
        r.take(q["auxiliaries"])
        target = r.phrase()
        if target is None or not r.verb(("carrying",)):
            return None
        r.skip_fillers()
        return StoryQuestion("carrying", target) if r.done else None
    if r.verb(("be",)) or r.take(q["auxiliaries"]):
        target = r.phrase()
        if target is None:
            return None
        r.skip_fillers()
        if not r.take(g.prepositions["location"]):
            return None
        place = r.phrase()
        r.skip_fillers()
        return StoryQuestion("whether", target, place=place) if place and r.done else None
    return None


def _located(r: _Reader) -> StoryQuestion | None:
    """What follows "where AUX": a thing and its time, or a believer and what they believe."""
    q = r.g.questions
    subject = r.phrase()
    if subject is None:
        return None
    r.take(q["auxiliaries"])
    if r.verb(("belief",)):
        r.take(q["complementisers"])
        inner = _located(r)
        if inner is None:
            return None
        return StoryQuestion(inner.kind, inner.target, (subject, *inner.holders), inner.time, inner.before)
    if r.verb(("search",)):
        thing = r.phrase()  # the verb phrase has its preposition ("look for")
        r.skip_fillers()
        return StoryQuestion("where", thing, (subject,)) if thing else None
    r.verb(("be",))
    time, before = "now", None
    if r.take(q["reality"]):
        time = "reality"
    elif r.take(q["beginning"]):
        time = "beginning"
    elif r.take(q["before"]):
        before = r.phrase()
        if before is None:
            return None
        time = "before"
    r.skip_fillers()
    return StoryQuestion("where", subject, (), time, before=before)
