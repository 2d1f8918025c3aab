"""The people the dialogue knows by name, and the gender it takes their first name for (for he/she)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from functools import lru_cache

from leolani_cli.language.grammar import load_grammar
from leolani_cli.language.tokens import POSSESSIVE

_GENDERS = {"female": "female", "mostly_female": "female", "male": "male", "mostly_male": "male"}


@lru_cache(maxsize=1)
def _gender_detector():
    try:  # imported on first use: it reads its whole name list on import
        import gender_guesser.detector as detector
    except ImportError:  # without the name list, people are "they"
        return None
    return detector.Detector(case_sensitive=False)


def guess_gender(name: str) -> str | None:
    """``female``, ``male`` or None, from the first name (gender-guesser's name list)."""
    detector = _gender_detector()
    if detector is None or not name.split():
        return None
    return _GENDERS.get(detector.get_gender(name.split()[0]))


def relative_gender(description: str) -> str | None:
    """``female``, ``male`` or None for a relative described by the noun ("Sofia's boyfriend": male)."""
    words = load_grammar().words
    noun = "-".join(description.rpartition(POSSESSIVE)[2].split())
    return "male" if noun in words["male_relatives"] else "female" if noun in words["female_relatives"] else None


class People:
    """Names as the dialogue writes them ("Selene", "Anna Maria"), looked up case-insensitively.

    Args:
        names: the people known from the start.
        friend: the name of the brain's friend a label names, else None (`Brain.friend_name`):
            friends are looked up as they are named, not read all when a chat starts (20,000
            friends took 0.5 s to read).
        friends: every friend's name (`Brain.friends`), read only when all are wanted.
        ahead: asks ``friend`` of several labels at once, and whether others are friends
            (`Brain.read_friends_ahead`), for the lookups `known_name` makes next.
    """

    def __init__(self, names: Iterable[str] = (), friend: Callable[[str], str | None] | None = None,
                 friends: Callable[[], list[str]] | None = None,
                 ahead: Callable[[list[str], list[str]], None] | None = None) -> None:
        self._names = {n.casefold(): n for n in names}
        self._genders: dict[str, str | None] = {}
        self._friend = friend
        self._friends = friends
        self._ahead = ahead

    def add(self, name: str) -> None:
        self._names[name.casefold()] = name

    def known_name(self, label: str) -> str | None:
        """The name as written for a label that names a known person ("selene": "Selene")."""
        key = label.casefold()
        if key not in self._names and self._friend is not None and key.strip():
            name = self._friend(label)
            if name is None:
                return None  # not kept: she may make them a friend later in the chat
            self._names[key] = name
        return self._names.get(key)

    def look_up_ahead(self, labels: Iterable[str], persons: Iterable[str] = ()) -> None:
        """The labels `known_name` is about to look up (those that name no one known yet), asked
        together (`ahead`), and with them whether each of ``persons`` is a friend: when any is
        to be looked up (a lookup's request is made anyway)."""
        wanted = list(dict.fromkeys(label for label in labels if label.casefold() not in self._names and label.strip()))
        if self._ahead is not None and wanted:
            self._ahead(wanted, list(dict.fromkeys(persons)))

    def names(self) -> list[str]:
        """Everyone known: the brain's friends (read now) and those met since."""
        every = {n.casefold(): n for n in (self._friends() if self._friends is not None else ())}
        every.update(self._names)
        return sorted(every.values(), key=str.casefold)

    def gender(self, name: str) -> str | None:
        key = name.casefold()
        if key not in self._genders:
            self._genders[key] = relative_gender(key) if POSSESSIVE in key else guess_gender(name)
        return self._genders[key]

    def genders(self, names: Iterable[str]) -> dict[str, str]:
        """Gender by name, both as given and case-folded (the grammar's context looks up either)."""
        out: dict[str, str] = {}
        for name in names:
            gender = self.gender(name)
            if gender:
                out[name] = out[name.casefold()] = gender
        return out
