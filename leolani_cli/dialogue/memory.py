"""What the dialogue asks of the brain beyond its public methods, as fixed SPARQL with bindings.

These belong in the brain (`brain_store`); they live here until it offers them. Values reach the
queries only as bindings, never as text.
"""

from __future__ import annotations

from collections import Counter

from brain_store.namespaces import SPARQL_PREFIXES

# One row per chat: who the robot talked with.
_CHATS = SPARQL_PREFIXES + """SELECT ?c ?f ?l WHERE {
    GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f }
    OPTIONAL { GRAPH leolaniWorld:Instances { ?f rdfs:label ?l } }
}"""


def chats_per_partner(brain) -> Counter:
    """How many chats the robot had with each person, by the person's name."""
    counts: Counter = Counter()
    seen: set[tuple[str, str]] = set()
    for row in brain.backend.select(_CHATS):
        key = (row["c"].value, row["f"].value)
        if key in seen:
            continue
        seen.add(key)
        label = row.get("l")
        counts[label.value if label is not None else row["f"].value.rsplit("/", 1)[-1]] += 1
    return counts


def chat_count(brain, name: str) -> int:
    """How many chats the robot had with this person (names compared case-insensitively)."""
    folded = name.casefold()
    return sum(n for who, n in chats_per_partner(brain).items() if who.casefold() == folded)
