"""What understanding an utterance gives back: a dialogue act, triples and a perspective."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field


class Act(str, enum.Enum):
    """The dialogue act of an utterance."""

    STATEMENT = "statement"
    WH_QUESTION = "wh-question"
    VERB_QUESTION = "verb-question"
    GREETING = "greeting"
    FAREWELL = "farewell"
    INTRODUCTION = "introduction"
    CONFIRMATION = "confirmation"
    DENIAL = "denial"
    CORRECTION = "correction"
    RETRACTION = "retraction"
    KNOWLEDGE_QUESTION = "knowledge-question"
    OTHER = "other"

    @property
    def is_question(self) -> bool:
        """True for acts that ask something."""
        return self in (Act.WH_QUESTION, Act.VERB_QUESTION, Act.KNOWLEDGE_QUESTION)


ASKED = "?"


@dataclass(frozen=True)
class Element:
    """One slot of a triple.

    Args:
        text: the element in the lab's convention (``the-netherlands``, ``lenka-sister``), or ``?``
            for the slot a question asks for.
        label: the normalised entity label the brain identifies it by (singular lemma: ``rabbit``
            for "rabbits", "a rabbit" and "the rabbit"); ``?`` when asked.
        types: ontology class hints (``person``, ``animal``, ``location``...) the lexicon knows.
    """

    text: str
    label: str
    types: tuple[str, ...] = ()

    @property
    def asked(self) -> bool:
        """True when this is the slot a question asks for."""
        return self.text == ASKED


@dataclass(frozen=True)
class TripleAnalysis:
    """``subject predicate object`` as understood, with the predicate in the lab's convention."""

    subject: Element
    predicate: str
    object: Element
    # The clause's own stance and source when an utterance has several clauses ("I love pierogi
    # but I hate beetroot"); None: the utterance's.
    perspective: "PerspectiveAnalysis | None" = None
    source: str | None = None

    def lab(self) -> tuple[str, str, str]:
        """The triple as the lab writes it (``?`` for the asked slot, ``""`` for no object)."""
        return (self.subject.text, self.predicate, self.object.text)


@dataclass(frozen=True)
class PerspectiveAnalysis:
    """The speaker's stance: certainty 0..1, polarity -1 or 1, sentiment -1..1, emotion."""

    certainty: float = 1.0
    polarity: int = 1
    sentiment: float = 0.0
    emotion: str | None = None

    def to_model(self):  # -> brain_store.model.Perspective (imported lazily: keeps import cheap)
        """The perspective as the brain's `Perspective` value."""
        from brain_store import model

        return model.Perspective(
            certainty=model.Certainty.from_score(self.certainty),
            polarity=model.Polarity.POSITIVE if self.polarity >= 0 else model.Polarity.NEGATIVE,
            sentiment=model.Sentiment.from_score(self.sentiment),
            emotion=model.Emotion(self.emotion) if self.emotion else None,
        )


@dataclass(frozen=True)
class Context:
    """What the understanding needs to know about the conversation.

    Args:
        speaker: the name of the person speaking ("I", "me", "my").
        robot: the robot's name ("you", "your").
        recent_people: people mentioned in recent turns, most recent last (for he, she, they).
        recent_entities: other things mentioned recently, most recent last (for it, that, there).
        in_view: labels of objects in view, most salient last (for this, that, "this rabbit").
        genders: optional ``name -> "male" | "female"`` to choose between antecedents.
        recent_groups: people mentioned together ("Pavel and Radek"), most recent last (for
            they, them, and we when the speaker is one of them).
    """

    speaker: str = "lenka"
    robot: str = "leolani"
    recent_people: tuple[str, ...] = ()
    recent_entities: tuple[str, ...] = ()
    in_view: tuple[str, ...] = ()
    genders: dict[str, str] = field(default_factory=dict)
    recent_groups: tuple[tuple[str, ...], ...] = ()


@dataclass(frozen=True)
class Analysis:
    """The analysis of one utterance.

    Args:
        utterance: the text as given.
        act: the dialogue act.
        triples: the claims or questions it carries (several for coordination).
        perspective: the speaker's stance towards the triples.
        cues: the perspective cue words in the lab's convention (``think``, ``not``, ``might``).
        rule: the grammar rule that recognised the act (for explanations and debugging).
        name: the name given in an introduction.
        old_label: for a correction, what the thing is not.
        new_label: for a correction, what it is instead.
        person: the person a knowledge question is about (``do you believe Lenka``).
        topic: for knowledge questions, what is asked (``trust``, ``count-people``, ``friends``...).
        wh: the question word of a wh-question (``where``, ``who``...).
        place: the place a count question is about (``how many friends are from Amsterdam``).
        source: for hearsay ("Carla told me that ..."), the original source as a triple element
            (``carla``); None when the claims are the speaker's own.
    """

    utterance: str
    act: Act
    triples: tuple[TripleAnalysis, ...] = ()
    perspective: PerspectiveAnalysis = PerspectiveAnalysis()
    cues: tuple[str, ...] = ()
    rule: str = ""
    name: str | None = None
    old_label: str | None = None
    new_label: str | None = None
    person: str | None = None
    topic: str | None = None
    wh: str | None = None
    place: str | None = None
    source: str | None = None
    # The speaker's own last claim: "deny" ("I was wrong, ..."), "retract" ("Forget that, ...") or
    # "replace" ("Actually, ..."): see `leolani_cli.dialogue.controller`.
    retraction: str | None = None
    groups: tuple[tuple[str, ...], ...] = ()  # people mentioned together, as triple elements
    # A yes/no question about someone's perspective on the claim ("Is Sven sure that P?", "Does
    # Sven think that P?"): whose mention of it is asked, as a triple element.
    holder: str | None = None
    # Misspelt words taken for a verb of the lexicon: (typed, corrected, certain) each.
    corrections: tuple[tuple[str, str, bool], ...] = ()

    @property
    def triple(self) -> TripleAnalysis | None:
        """The first triple, or None."""
        return self.triples[0] if self.triples else None
