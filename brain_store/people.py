"""The people the robot knows: its friends, and the chats it had with them."""

from __future__ import annotations

from collections import defaultdict

from pyoxigraph import NamedNode

from brain_store import grasp, queries, reading
from brain_store.backends import Backend
from brain_store.labels import label_text


def last_chat(backend: Backend) -> int:
    """The number of the last chat (0 before the first).

    Chats are numbered 1, 2, 3, ... so the first missing number is found by galloping and
    bisection, in O(log n) lookups rather than a count of every chat (140,000 of them in a
    1M-claim brain).
    """

    def exists(n: int) -> bool:
        return backend.ask(queries.IS_CHAT, {"c": grasp.chat_iri(n)})

    if not exists(1):
        return 0
    low, high = 1, 2
    while exists(high):
        low, high = high, high * 2
    while high - low > 1:  # exists(low) and not exists(high)
        middle = (low + high) // 2
        if exists(middle):
            low = middle
        else:
            high = middle
    return low


def chats_per_partner(backend: Backend) -> dict[str, int]:
    """How many chats the robot had with each person, by the person's name."""
    rows = backend.select(queries.CHAT_PARTNERS)
    labels = reading.labels_of(backend, (r["f"] for r in rows))
    counts: dict[str, int] = defaultdict(int)
    for row in rows:
        counts[label_text(row["f"], labels.get(row["f"].value))] += int(row["n"].value)
    return dict(counts)


PARTNER_COUNT = queries.P + "SELECT (COUNT(DISTINCT ?f) AS ?n) WHERE { GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f } }"


def partner_count(backend: Backend) -> int:
    """How many people the robot had chats with, counted over every chat (what the tally keeps)."""
    rows = backend.select(PARTNER_COUNT)
    return int(rows[0]["n"].value) if rows else 0


# Chats read at a time walking back from the last, and at most how many are read: the few
# partners named are those of the last chats, found in a few lookups even when one person had
# many chats in a row.
_BATCH = 32
CHAT_ACTORS = queries.P + "SELECT ?c ?f WHERE { GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f } }"
_MOST_CHATS_READ = 2048


def recent_partners(backend: Backend, last: int, few: int) -> list[str]:
    """The names of the ``few`` people the robot talked to last, most recent first.

    Walks back from chat ``last`` in batches; stops when it has ``few`` names or has read
    `_MOST_CHATS_READ` chats (then it names those it found).
    """
    found: list[NamedNode] = []
    seen: set[str] = set()
    top = last
    while top >= 1 and len(found) < few and last - top < _MOST_CHATS_READ:
        numbers = list(range(top, max(0, top - _BATCH), -1))
        rows = backend.select(CHAT_ACTORS, {"c": [grasp.chat_iri(n) for n in numbers]})
        by_chat = {r["c"].value: r["f"] for r in rows}
        for n in numbers:
            f = by_chat.get(grasp.chat_iri(n).value)
            if f is not None and f.value not in seen:
                seen.add(f.value)
                found.append(f)
        top -= _BATCH
    found = found[:few]
    labels = reading.labels_of(backend, found)
    return [label_text(f, labels.get(f.value)) for f in found]


def chat_count(backend: Backend, name: str) -> int:
    """How many chats the robot had with this person."""
    rows = backend.select(queries.CHATS_WITH, {"f": grasp.friend_iri(name)})
    return int(rows[0]["n"].value) if rows else 0


def is_friend(backend: Backend, name: str) -> bool:
    """Whether the robot knows this person as a friend."""
    # Friend IRIs are slugs of case-folded names: one lookup, however many friends there are.
    return backend.ask(queries.IS_FRIEND, {"f": grasp.friend_iri(name)})


def friends(backend: Backend) -> list[str]:
    """The names of the robot's friends, in alphabetical order whatever their case."""
    rows = backend.select(queries.FRIENDS)
    return sorted({label_text(r["f"], r.get("l")) for r in rows}, key=str.casefold)
