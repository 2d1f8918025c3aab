"""What she saw by the label that wins: how many objects each label names, and which of them she
saw last, kept as she sees (issue 16 point 3).

"What animals did you see?" says "100 horses, 100 birds, 100 dogs and 100 cats": four counts and
their order, newest first. Resolving the winning label of each of the 400 objects behind it
(`perception.seen_as`) cost 40-50 ms at 1M claims; these counts make it cost the four labels.

An object counts under its winning label (`winning_label`), which a correction, a
sensor giving the same object another label or a person's denial can change. So every write that
touches an object's label claims reads that object's label mentions before it (one bound lookup
for all its objects), resolves the winner before and after (the write's own mentions added, as the
trust tallies do), and moves the object from one label to the other once the write landed.

Per label it keeps the count and its *lead*: the object that comes first when the objects are
listed newest first (latest sighting, then first seen, then id: the order of `seen_as` sorted by
last seen). A lead only gets newer while the object stays under its label; when it leaves the
label, the label's lead is not known until it is read again (the label's objects only). Kept by
`brain_store.tallies` (embedded and in-memory brains); a brain whose tallies do not keep them (a
remote one, rdflib) reads the objects of the labels asked about, as before.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Sequence
from datetime import datetime
from typing import NamedTuple

from pyoxigraph import Literal, NamedNode

from brain_store import queries, reading
from brain_store.backends import Backend
from brain_store.backends.base import Row
from brain_store.labels import label_text
from brain_store.model import MentionInfo, ObservedObject, Polarity
from brain_store.namespaces import LW

WON = "won-by"  # the key of the kept labels in ``tallies.json``
OBJECT_PREFIX = LW + "object-"  # `grasp.object_iri`; an object's claims' IRIs begin so too
FOLLOWED_OBJECTS = 64  # a write touching more objects (an import) forgets the counts instead


class Sighting(NamedTuple):
    """An object as it is listed newest first: its sightings' span and id."""

    last_seen: datetime | None
    first_seen: datetime | None
    object_id: str

    def before(self, other: Sighting) -> bool:
        """Whether this object comes before ``other`` in a list newest first (`seen_as`'s order,
        first seen first, then sorted stably by last seen, newest first)."""
        mine, theirs = self.last_seen or datetime.min, other.last_seen or datetime.min
        if mine != theirs:
            return mine > theirs
        return (self.first_seen or datetime.min, self.object_id) < (other.first_seen or datetime.min, other.object_id)


class SeenLabel(NamedTuple):
    """A winning label: how many objects it names, and the one of them listed first (None: not
    known, read again when asked)."""

    count: int
    lead: Sighting | None


class ObjectState(NamedTuple):
    """One object's winning label (IRI; None: no label stands) and its sightings."""

    winner: str | None
    sighting: Sighting


class LabelSummary(NamedTuple):
    """What a question about the objects of a label is answered from."""

    iri: str
    label: str  # the label's text
    count: int
    last_seen: datetime | None  # of the object of it seen last


# Only what is typed an object counts as seen (`OBJECTS_SAID_TO_BE`): the typing with the claims.
TYPED_OBJECT_CLAIMS = queries.P + """SELECT ?x ?claim ?l WHERE { GRAPH ?claim { ?x n2mu:be ?l }
    GRAPH leolaniWorld:Instances { ?x a n2mu:physical-object } }"""
Item = tuple[str, str, MentionInfo]  # (label IRI, its text, a mention of the claim)


def label_mentions(backend: Backend, rows: list[Row], texts: bool = False) -> dict[str, list[Item]]:
    """The mentions of objects' label claims (rows ``?x ?claim ?l``), by object; each label
    with its text when ``texts``, else with its IRI (all the winner needs: `winning_label`)."""
    # The labels' own labels with the mentions (one request to a remote brain, `reading.mentions`).
    labels: dict[str, Literal] = {}
    mentions = reading.mentions(backend, list({r["claim"].value: r["claim"] for r in rows}.values()),
                                labels if texts else None, {r["l"].value: r["l"] for r in rows}.values() if texts else ())
    per_object: dict[str, list[Item]] = defaultdict(list)
    for r in rows:
        label = label_text(r["l"], labels.get(r["l"].value)) if texts else r["l"].value
        per_object[r["x"].value] += [(r["l"].value, label, m) for m in mentions.get(r["claim"].value, [])]
    return per_object


def typed_label_mentions(backend: Backend) -> dict[str, list[Item]]:
    """`label_mentions` of every object typed an object (what `seen_as` can find)."""
    return label_mentions(backend, backend.select(TYPED_OBJECT_CLAIMS))


# Before a write, whether each object is typed an object yet: with its claims, in one lookup.
OBJECT_CLAIMS_TYPED = queries.P + """SELECT ?x ?claim ?l ?t WHERE { GRAPH ?claim { ?x n2mu:be ?l }
    OPTIONAL { GRAPH leolaniWorld:Instances { ?x a ?t } FILTER (?t = n2mu:physical-object) } }"""


def label_mentions_typed(backend: Backend, iris: list[str]) -> tuple[dict[str, list[Item]], set[str]]:
    """`label_mentions` of these objects (typed or not), and which of them are typed an object."""
    if not iris:
        return {}, set()
    rows = backend.select(values_first(OBJECT_CLAIMS_TYPED, "x", iris))
    return label_mentions(backend, rows), {r["x"].value for r in rows if "t" in r}


def winning_label(items: list[Item]) -> tuple[str, str, float | None] | None:
    """The label that wins among an object's mentions: (its IRI, who said it, the sensor's
    confidence, None when a person's word won), or None when no label stands."""
    people: list[tuple[datetime, str, str, Polarity]] = []
    sensors: dict[str, tuple[float, str]] = {}
    for iri, _, m in items:
        polarity = m.perspective.polarity
        if m.source_kind == "sensor":
            conf = m.confidence if m.confidence is not None else 1.0
            if polarity is Polarity.POSITIVE and conf >= sensors.get(iri, (-1.0, ""))[0]:
                sensors[iri] = (conf, m.source)
        else:
            people.append((m.time or datetime.min, iri, m.source, polarity))
    people.sort()
    denied = {label for _, label, _, pol in people if pol is Polarity.NEGATIVE}
    said = next(((label, who) for _, label, who, pol in reversed(people) if pol is Polarity.POSITIVE), None)
    if said is not None:
        return said[0], said[1], None
    candidates = [(conf, label, sensor) for label, (conf, sensor) in sensors.items() if label not in denied]
    if not candidates:
        return None
    confidence, label, sensor = max(candidates)
    return label, sensor, confidence


def state_of(x: str, items: list[Item]) -> ObjectState:
    """An object's state from its label mentions (`label_mentions`)."""
    winner = winning_label(items)
    times = [m.time for _, _, m in items if m.time is not None]
    sighting = Sighting(max(times) if times else None, min(times) if times else None, x[len(OBJECT_PREFIX):])
    return ObjectState(winner[0] if winner else None, sighting)


def counted(states: Iterable[ObjectState]) -> dict[str, SeenLabel]:
    """The labels of these objects' states, counted whole."""
    won: dict[str, SeenLabel] = {}
    for state in states:
        if state.winner is not None:
            moved(won, None, state)
    return won


def recount(backend: Backend) -> dict[str, SeenLabel]:
    """Every object's winning label, read and counted (a brain whose counts are not known)."""
    return counted(state_of(x, items) for x, items in typed_label_mentions(backend).items())


def moved(won: dict[str, SeenLabel], before: ObjectState | None, after: ObjectState | None) -> None:
    """Moves one object in ``won`` from its state before a write to its state after."""
    old = before.winner if before is not None else None
    new = after.winner if after is not None else None
    if old is not None and old != new:
        kept = won.get(old)
        if kept is not None:
            lead = kept.lead
            if lead is not None and lead.object_id == before.sighting.object_id:
                lead = None  # the label's next newest object is not known without reading its objects
            won[old] = SeenLabel(kept.count - 1, lead)
            if kept.count <= 1:
                del won[old]
    if new is not None:
        kept = won.get(new)
        if kept is None:
            won[new] = SeenLabel(1, after.sighting)
            return
        lead = kept.lead
        if lead is not None and (lead.object_id == after.sighting.object_id or after.sighting.before(lead)):
            # Its own lead: a sighting only gets newer (mentions are never taken away).
            lead = after.sighting
        won[new] = SeenLabel(kept.count + (old != new), lead)


def led(objects: Sequence[ObservedObject]) -> Sighting | None:
    """The object listed first of these (newest first), or None for none."""
    lead = None
    for o in objects:
        s = Sighting(o.last_seen, o.first_seen, o.object_id)
        if lead is None or s.before(lead):
            lead = s
    return lead


def newest_first(summaries: Iterable[tuple[LabelSummary, Sighting]]) -> list[LabelSummary]:
    """The labels in the order their objects are listed newest first (each by its lead)."""
    ordered = sorted(summaries, key=lambda pair: (pair[1].first_seen or datetime.min, pair[1].object_id))
    ordered.sort(key=lambda pair: pair[1].last_seen or datetime.min, reverse=True)
    return [summary for summary, _ in ordered]


def by_label(objects: Sequence[ObservedObject], iri_of) -> list[LabelSummary]:
    """Objects (each with its winning label) summarised by label, newest first: for a brain that
    keeps no counts, from the objects read (``iri_of(object)``: its label's IRI)."""
    groups: dict[str, list[ObservedObject]] = {}
    for o in objects:
        groups.setdefault(iri_of(o), []).append(o)
    return newest_first((LabelSummary(iri, os[0].label, len(os), led(os).last_seen), led(os)) for iri, os in groups.items())


def to_json(won: dict[str, SeenLabel]) -> dict[str, list]:
    def when(t: datetime | None) -> str | None:
        return t.isoformat() if t is not None else None
    return {iri: [s.count] + ([when(s.lead.last_seen), when(s.lead.first_seen), s.lead.object_id] if s.lead else [])
            for iri, s in won.items()}


def from_json(data: object) -> dict[str, SeenLabel] | None:
    """The kept labels as `to_json` wrote them; None when unreadable (counted again)."""
    if not isinstance(data, dict):
        return None
    won = {}
    try:
        for iri, value in data.items():
            count, *lead = value
            if not isinstance(count, int) or isinstance(count, bool) or count < 1 or not isinstance(iri, str):
                return None
            sighting = None
            if lead:
                last, first, object_id = lead
                sighting = Sighting(datetime.fromisoformat(last) if last else None,
                                    datetime.fromisoformat(first) if first else None, str(object_id))
            won[iri] = SeenLabel(count, sighting)
    except (TypeError, ValueError):
        return None
    return won


def differences(kept: dict[str, SeenLabel], counted_now: dict[str, SeenLabel]) -> list[tuple[str, str, str]]:
    """(label IRI, kept, counted) of each label whose kept count or lead (when known) differs."""
    found = []
    for iri in sorted(set(kept) | set(counted_now)):
        k, c = kept.get(iri), counted_now.get(iri)
        if k is None or c is None or k.count != c.count or (k.lead is not None and k.lead != c.lead):
            found.append((iri, _shown(k), _shown(c)))
    return found


def _shown(s: SeenLabel | None) -> str:
    if s is None:
        return "none"
    last = s.lead.last_seen.isoformat() if s.lead and s.lead.last_seen else "?"
    return f"{s.count} (last {s.lead.object_id if s.lead else '?'} at {last})"


def values_first(query: str, name: str, iris: list[str]) -> str:
    """``query`` with ``?name`` bound to these IRIs by a VALUES first in its WHERE group."""
    values = " ".join(str(NamedNode(i)) for i in iris)  # N-Triples serialisation: escaped
    head, where, body = query.partition("WHERE {")
    return f"{head}{where} VALUES ?{name} {{ {values} }}{body}"
