"""The people the robot knows: its friends, and the chats it had with them."""

from __future__ import annotations

from collections import defaultdict

from pyoxigraph import NamedNode

from brain_store import grasp, queries, reading
from brain_store.backends import Backend
from brain_store.labels import label_text, shown_labels
from brain_store.namespaces import source_kind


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


# Each person's last chat, newest first: chats are ordered by their times (their ids are random
# beyond the millisecond, so they say nothing of order across processes).
RECENT_PARTNERS = queries.P + """SELECT ?f (MAX(?t) AS ?last) WHERE {
    GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f ; sem:hasBeginTimeStamp ?t }
} GROUP BY ?f ORDER BY DESC(?last) LIMIT %d OFFSET %d"""


def recent_partner_iris(backend: Backend, few: int, start: int = 0) -> list[str]:
    """The IRIs of the ``few`` people the robot talked to last, most recent first, from the
    ``start``-th on (reads every chat: what the tallies keep, `brain_store.tallies`)."""
    return [r["f"].value for r in backend.select(RECENT_PARTNERS % (max(1, int(few)), max(0, int(start))))]


def partner_names(backend: Backend, iris: list[str]) -> list[str]:
    """The names of people, by their IRIs."""
    found = [NamedNode(i) for i in iris]
    labels = reading.labels_of(backend, found)
    return [label_text(f, labels.get(f.value)) for f in found]


def chat_count(backend: Backend, name: str) -> int:
    """How many chats the robot had with this person."""
    rows = backend.select(queries.CHATS_WITH, {"f": grasp.friend_iri(name)})
    return int(rows[0]["n"].value) if rows else 0


def is_friend_read(name: str) -> tuple[str, dict[str, NamedNode]]:
    """The ASK `is_friend` makes of ``name`` (for `brain_store.ahead`)."""
    # Friend IRIs are slugs of case-folded names: one lookup, however many friends there are.
    return queries.IS_FRIEND, {"f": grasp.friend_iri(name)}


def is_friend(backend: Backend, name: str) -> bool:
    """Whether the robot knows this person as a friend."""
    return backend.ask(*is_friend_read(name))


def friends(backend: Backend) -> list[str]:
    """The names of the robot's friends, in alphabetical order whatever their case."""
    # One name a friend, the label the brain shows (a friend met as "kofi" and "Kofi" is one),
    # from the one query that reads them with their labels.
    rows = backend.select(queries.FRIENDS)
    shown = shown_labels((r["f"].value, r["l"]) for r in rows if r.get("l") is not None)
    friends = {r["f"].value: r["f"] for r in rows}
    return sorted({label_text(f, shown.get(iri)) for iri, f in friends.items()}, key=str.casefold)


# Whether ?f is a friend (a row with ?k) and its labels, in one request: each branch of the union
# starts from the bound friend. (The label OPTIONAL instead was planned as a read of every friend:
# 0.7 s at 20,000.)
FRIEND_AND_LABELS = queries.P + """SELECT ?k ?l WHERE { GRAPH leolaniWorld:Instances {
    { ?f a n2mu:friend BIND(1 AS ?k) } UNION { ?f rdfs:label ?l } } }"""


def friend_read(label: str) -> tuple[str, dict[str, NamedNode]]:
    """The read `friend_name` makes of ``label`` (for `brain_store.ahead`)."""
    return FRIEND_AND_LABELS, {"f": grasp.friend_iri(label)}


def friend_name(backend: Backend, label: str) -> str | None:
    """The name a friend is shown by (as `friends` names them) when ``label`` names a friend,
    else None: one bound lookup, however many friends there are."""
    iri = grasp.friend_iri(label)
    rows = backend.select(*friend_read(label))
    if not any("k" in row for row in rows):
        return None
    labels = shown_labels((iri.value, row["l"]) for row in rows if "l" in row)
    return label_text(iri, labels.get(iri.value))


FRIEND_COUNT = queries.P + "SELECT (COUNT(?f) AS ?n) WHERE { GRAPH leolaniWorld:Instances { ?f a n2mu:friend } }"
# A page of friends in the store's order (no sort: a page reads what it names, not every friend).
FRIENDS_PAGE = queries.P + """SELECT ?f WHERE { GRAPH leolaniWorld:Instances { ?f a n2mu:friend } } LIMIT %d OFFSET %d"""


def friend_count(backend: Backend) -> int:
    """How many friends the robot has, counted over every friend (what the tally keeps)."""
    rows = backend.select(FRIEND_COUNT)
    return int(rows[0]["n"].value) if rows else 0


def friends_page(backend: Backend, start: int, count: int) -> list[str]:
    """The names of ``count`` friends from the ``start``-th, in the store's order."""
    iris = [r["f"].value for r in backend.select(FRIENDS_PAGE % (max(1, int(count)), max(0, int(start))))]
    return partner_names(backend, iris)


# The people who are sources of mentions (for `brain check`'s recount of their trust tallies).
SOURCES = queries.P + """SELECT DISTINCT ?src ?l WHERE { GRAPH leolaniTalk:Perspectives { ?a grasp:wasAttributedTo ?src }
    OPTIONAL { GRAPH leolaniWorld:Instances { ?src rdfs:label ?l } } }"""


def source_names(backend: Backend) -> list[str]:
    """The names of every person a mention is attributed to (not sensors, not herself)."""
    rows = [r for r in backend.select(SOURCES) if source_kind(r["src"].value) == "person"]
    shown = shown_labels((r["src"].value, r["l"]) for r in rows if r.get("l") is not None)
    return sorted({label_text(r["src"], shown.get(r["src"].value)) for r in rows}, key=str.casefold)
