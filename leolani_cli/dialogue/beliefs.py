"""The controller's beliefs (what is sensed, understood and remembered) and its plan library."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field


class Intention(str, enum.Enum):
    """The plan library (paper §4.II): what the robot can set out to do next.

    The values name the plans; how they read in English is in ``grammars/en/dialogue.toml``
    (``[intentions]``).
    """

    LOOK_FOR_PERSON = "look-for-person"
    MEET_NEW_PERSON = "meet-new-person"
    GREET_KNOWN_PERSON = "greet-known-person"
    DETECT_OBJECTS = "detect-objects"
    ASK = "ask"
    STATE = "state"
    LISTEN = "listen"
    REPLY = "reply"


class Desire(str, enum.Enum):
    """What the robot wants: it is hungry for social knowledge (English in ``[desires]``)."""

    LEARN_ABOUT_PEOPLE = "learn-about-people"
    RESOLVE_CONFLICTS = "resolve-conflicts"
    SHARE_PERCEPTIONS = "share-perceptions"
    ANSWER = "answer"


@dataclass
class Face:
    """A face in view: its track, whom the robot takes it for (None: not yet known), their chat, and
    how many turns they have spoken in it.

    A person known by name but not seen (``leolani query --as``) is a face with no track.
    """

    track: str | None
    identity: str | None
    chat: str | None = None
    turns: int = 0


@dataclass
class PendingName:
    """A name heard with low confidence, waiting for the person of the track to confirm it."""

    track: str
    name: str


@dataclass
class ActiveIntention:
    """The intention now active, with the desire it serves and the belief that triggered it."""

    intention: Intention
    desire: Desire | None = None
    reason: str = ""


@dataclass
class Beliefs:
    """What the robot holds true right now, besides what is in the brain.

    Args:
        in_view: faces in view, by track, in order of arrival.
        unseen: people who spoke without a face (known by name to the source), by case-folded name.
        sightings: objects seen in this session (object id to label), most recent last.
        pending_sightings: objects seen while nobody was there to tell.
        shared: which objects were shared with whom (person name to object ids).
        recent_people: people mentioned recently, most recent last (for he and she).
        recent_entities: other things mentioned recently, most recent last (for it and that).
        greeted: the people greeted in this session.
        session_chats: the chats opened in this session, by person (case-folded).
        pending_name: a name waiting to be confirmed.
        last_answer: the claims behind the last answer (for /why).
        last_statement: the last statement captured (for "yes, you are right").
        met: the people met for the first time in this session.
        pending_change: a change of mind she asked about: (who, the earlier value, the new
            statement), until they say which holds.
        pending_spelling: a statement with a misspelt word she asked about ("Do you mean 'likes'?").
        recent_groups: groups of people mentioned together, most recent last (for they, them).
        paged: the long list she said last in part, and where it stopped (`pages.Paged`), for
            "Who else?"; None when her last answer was not such a list.
    """

    in_view: dict[str, Face] = field(default_factory=dict)
    unseen: dict[str, Face] = field(default_factory=dict)
    sightings: dict[str, str] = field(default_factory=dict)
    pending_sightings: list[str] = field(default_factory=list)
    shared: dict[str, set[str]] = field(default_factory=dict)
    recent_people: list[str] = field(default_factory=list)
    recent_entities: list[str] = field(default_factory=list)
    greeted: list[str] = field(default_factory=list)
    session_chats: dict[str, list[str]] = field(default_factory=dict)
    pending_name: PendingName | None = None
    last_answer: list = field(default_factory=list)
    last_statement: tuple | None = None
    met: list[str] = field(default_factory=list)
    pending_change: tuple | None = None
    pending_spelling: tuple | None = None
    last_claim: tuple[str, str, str] | None = None  # the claim "that" stands for: last said or answered  # (who, the analysis with a guessed correction)
    recent_groups: list[tuple[str, ...]] = field(default_factory=list)
    paged: object | None = None

    def mention(self, label: str, person: bool) -> None:
        target = self.recent_people if person else self.recent_entities
        folded = label.casefold()
        for existing in list(target):
            if existing.casefold() == folded:
                target.remove(existing)
        target.append(label)
        del target[:-8]

    def mention_group(self, members: tuple[str, ...]) -> None:
        """People mentioned together ("Pavel and Radek are my colleagues"), for they and we."""
        if members in self.recent_groups:
            self.recent_groups.remove(members)
        self.recent_groups.append(members)
        del self.recent_groups[:-4]

    def people_in_view(self) -> list[str]:
        return [f.identity for f in self.in_view.values() if f.identity]
