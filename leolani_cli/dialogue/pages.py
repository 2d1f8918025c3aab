"""Long lists said a page at a time (issue 16, point 3).

A list that can be long (the people she talked to, her friends, the people from a place, what
someone likes) is said in part: its first page, and how many there are. Asked for the rest ("Who
else?", "And the others?", the `more` topic of acts.toml), she says the next page and how many
remain. What was last listed, and where it stopped, is dialogue state (`Beliefs.paged`): each
page is read from the brain when it is said, so a page costs what it names, not the whole list.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

PAGE = 10  # items a follow-up names: a sentence a person can still follow


@dataclass
class Paged:
    """A list she has said in part.

    Args:
        noun: what the items are, in the singular ("person", "thing"), for "That leaves 3 people".
        total: how many items the list has.
        read: the items from ``start``, at most ``count`` of them, in the list's order.
        shown: how many were said so far.
        lines: the items are whole lines (claims said one a line), not names to join.
        at_least: the list was read in part (`Answerer._open_claims`): there may be more than
            ``total``.
    """

    noun: str
    total: int
    read: Callable[[int, int], list[str]]
    shown: int = 0
    lines: bool = False
    at_least: bool = False

    @property
    def remaining(self) -> int:
        return max(0, self.total - self.shown)

    def next_page(self, size: int = PAGE) -> list[str]:
        """The next ``size`` items (fewer at the end), marked as said."""
        if self.remaining == 0:
            return []
        items = self.read(self.shown, min(size, self.remaining))
        self.shown += len(items)
        if not items:
            self.shown = self.total  # the list shrank since: nothing left to say
        return items


def of_items(items: Sequence[str], noun: str, shown: int, lines: bool = False) -> Paged:
    """A list already read (the claims of one subject), of which the first ``shown`` were said."""
    kept = list(items)
    return Paged(noun, len(kept), lambda start, count: kept[start:start + count], shown, lines)
