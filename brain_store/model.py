"""What the brain takes in and gives back: statements, observations, answers and thoughts.

These are plain values. The language layer fills `Statement`s from utterances and phrases
`Thoughts` and `ClaimAnswer`s as English; the brain turns them into GRaSP RDF and back. Labels are
free text from people: the brain never pastes them into query syntax.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime
from functools import cached_property


class Certainty(enum.Enum):
    """How sure the source is (graspf factuality values)."""

    CERTAIN = "CERTAIN"
    PROBABLE = "PROBABLE"
    POSSIBLE = "POSSIBLE"
    UNDERSPECIFIED = "UNDERSPECIFIED"

    @classmethod
    def from_score(cls, score: float) -> "Certainty":
        """Maps a 0..1 certainty (the grammar's scale) onto the GRaSP categories."""
        if score >= 0.9:
            return cls.CERTAIN
        if score >= 0.7:
            return cls.PROBABLE
        if score > 0.0:
            return cls.POSSIBLE
        return cls.UNDERSPECIFIED

    @property
    def score(self) -> float:
        return {"CERTAIN": 1.0, "PROBABLE": 0.75, "POSSIBLE": 0.5, "UNDERSPECIFIED": 0.0}[self.value]


class Polarity(enum.Enum):
    """Whether the source confirms or denies the claim (graspf:POSITIVE / graspf:NEGATIVE)."""

    POSITIVE = "POSITIVE"
    NEGATIVE = "NEGATIVE"

    @property
    def sign(self) -> int:
        return 1 if self is Polarity.POSITIVE else -1

    def opposite(self) -> "Polarity":
        return Polarity.NEGATIVE if self is Polarity.POSITIVE else Polarity.POSITIVE


class Sentiment(enum.Enum):
    """The source's sentiment towards the claim (grasps values)."""

    POSITIVE = "POSITIVE"
    NEGATIVE = "NEGATIVE"
    NEUTRAL = "NEUTRAL"

    @classmethod
    def from_score(cls, score: float) -> "Sentiment":
        if score > 0:
            return cls.POSITIVE
        if score < 0:
            return cls.NEGATIVE
        return cls.NEUTRAL


class Emotion(enum.Enum):
    """Emotions a source shows (graspe values: Ekman's basic emotions)."""

    ANGER = "ANGER"
    DISGUST = "DISGUST"
    FEAR = "FEAR"
    HAPPINESS = "HAPPINESS"
    SADNESS = "SADNESS"
    SURPRISE = "SURPRISE"


@dataclass(frozen=True)
class Perspective:
    """A source's stance towards one claim."""

    certainty: Certainty = Certainty.CERTAIN
    polarity: Polarity = Polarity.POSITIVE
    sentiment: Sentiment = Sentiment.NEUTRAL
    emotion: Emotion | None = None


@dataclass(frozen=True)
class Entity:
    """Something a claim is about, by its label ("Bram", "rabbit", "the Netherlands").

    Args:
        label: the label as people say it; the brain identifies entities by its case-folded form.
        types: ontology classes (local names such as ``person`` or ``cat``) known for it.
    """

    label: str
    types: tuple[str, ...] = ()


@dataclass(frozen=True)
class Triple:
    """One claim's content: ``subject predicate object``.

    The predicate is a local name in the n2mu ontology in the Leolani convention (``be-from``,
    ``like``), or a prefixed name of a known namespace (``sem:hasActor``).
    """

    subject: Entity
    predicate: str
    object: Entity


@dataclass(frozen=True)
class Statement:
    """Someone told the robot something.

    Args:
        triple: what was claimed.
        source: the name of the person who said it.
        chat: the chat's id (see `Brain.start_chat`).
        turn: the utterance number in the chat, from 1.
        time: when it was said.
        utterance: the text as heard.
        span: the character span of the claim in the utterance; the whole text by default.
        perspective: the speaker's stance.
        confidence: the speech recogniser's confidence in the text.
        attributed_to: hearsay ("Carla told me that ..."): the original source, whose claim the
            speaker (``source``) reports; None when the claim is the speaker's own.
    """

    triple: Triple
    source: str
    chat: str
    turn: int
    time: datetime
    utterance: str = ""
    span: tuple[int, int] | None = None
    perspective: Perspective = field(default_factory=Perspective)
    confidence: float = 1.0
    attributed_to: str | None = None

    @property
    def holder(self) -> str:
        """Whose claim it is: the original source of hearsay, else the speaker."""
        return self.attributed_to or self.source


@dataclass(frozen=True)
class Observation:
    """A sensor perceived an object or a face.

    Args:
        sensor: the sensor's name in leolaniInputs (``front-camera``, ``face-recognizer``).
        label: what the detector says it is (``cat``), or for a face the person's name.
        confidence: the detector's confidence, 0..1.
        time: when it was perceived.
        object_id: the physical object's identity; sightings with the same id are the same thing.
            None mints a new object.
        face: True when this is a recognised face (the label is then a friend's name).
    """

    sensor: str
    label: str
    confidence: float
    time: datetime
    object_id: str | None = None
    face: bool = False


@dataclass(frozen=True)
class Relabelling:
    """A person says an observed object is not ``old_label`` but ``new_label``."""

    object_id: str
    new_label: str
    source: str
    chat: str
    turn: int
    time: datetime
    utterance: str = ""
    old_label: str | None = None


@dataclass(frozen=True)
class MentionInfo:
    """One mention of a claim: who or what said or saw it, when, and with what perspective."""

    mention: str
    source: str
    source_kind: str  # "person", "sensor" or "self" (her own knowledge of herself)
    time: datetime | None
    perspective: Perspective
    utterance: str | None = None
    confidence: float | None = None
    chat: str | None = None
    reporter: str | None = None  # hearsay: who told the robot (the source is whose claim it is)


@dataclass(frozen=True)
class ClaimAnswer:
    """A claim matching a question, with every mention of it."""

    claim: str
    subject: str
    predicate: str
    object: str
    mentions: tuple[MentionInfo, ...]

    @property
    def polarity(self) -> Polarity:
        """The claim's polarity as its latest mention by each source has it, majority first."""
        latest: dict[str, MentionInfo] = {}
        for m in self.mentions:
            if m.source not in latest or (m.time or datetime.min) >= (latest[m.source].time or datetime.min):
                latest[m.source] = m
        score = sum(m.perspective.polarity.sign for m in latest.values())
        return Polarity.POSITIVE if score >= 0 else Polarity.NEGATIVE


@dataclass(frozen=True)
class Gap:
    """Something the ontology says an entity can have that the brain does not know yet.

    ``role`` is "subject" (``entity predicate ?``) or "object" (``? predicate entity``).
    """

    entity: str
    predicate: str
    role: str
    expected: str


@dataclass(frozen=True)
class ValueSources:
    """One value of a subject's predicate, with the sources that claimed it."""

    value: str
    sources: tuple[str, ...]
    claim: str


@dataclass(frozen=True)
class Overlap:
    """Another entity sharing the predicate and object (or subject) of the new claim."""

    entity: str
    role: str  # "subject": others with the same predicate and object; "object": same subject, predicate
    sources: tuple[str, ...]


@dataclass(frozen=True)
class Trust:
    """How much the brain trusts a source, and why.

    ``value = (support + 1) / (support + doubt + 2)`` where support counts the source's claims that
    are not in conflict, weighted by the source's own certainty, plus corroborations by others;
    doubt counts claims in conflict with another source and the uncertainty the source expressed.
    See docs/BRAIN.md.
    """

    source: str
    value: float
    claims: int
    conflicts: int
    denied_by_others: int
    uncertain: int
    corroborated: int


@dataclass(frozen=True)
class EntityNovelty:
    subject_is_new: bool
    object_is_new: bool


@dataclass(frozen=True)
class Thoughts:
    """What the brain notices after a capture, as data for the language layer to phrase."""

    claim: str
    statement_novelty: tuple[MentionInfo, ...]
    entity_novelty: EntityNovelty
    negation_conflicts: tuple[MentionInfo, ...]
    cardinality_conflicts: tuple[ValueSources, ...]
    subject_gaps: tuple[Gap, ...]
    object_gaps: tuple[Gap, ...]
    overlaps: tuple[Overlap, ...]  # some of the others sharing the predicate and object, with sources
    overlap_count: int = 0  # how many others share them in all (a popular place has thousands)
    # Trust aggregates over everything the speaker ever said, and most turns never phrase it: it
    # is computed when first read, not on every capture.
    trust_of: Callable[[], Trust] | None = field(default=None, compare=False, repr=False)

    @cached_property
    def trust(self) -> Trust | None:
        """The brain's trust in the speaker (computed on first use)."""
        return self.trust_of() if self.trust_of is not None else None


@dataclass(frozen=True)
class ObservedObject:
    """A physical object the sensors saw, with the label that wins and why."""

    object_id: str
    label: str
    label_source: str  # the sensor, or the person whose correction won
    confidence: float | None
    first_seen: datetime | None
    last_seen: datetime | None


@dataclass(frozen=True)
class BrainStats:
    triples: int
    claims: int
    mentions: int
    people: int
    friends: int
    chats: int
    observations: int
    sources: int
    location: str
    backend: str
