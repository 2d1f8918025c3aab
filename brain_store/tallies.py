"""Counts kept as the brain changes: how many claims it holds and how many people it talked to.

Counting a million claims, or the partners of 150,000 chats, reads the whole brain (0.4 s and 4 s
at 1M claims), and a person asking "how many things do you know?" should not make her do that.
So a brain whose backend reports its writes (`OxigraphBackend.watch`) keeps these counts: before
each write it looks up which of the claims and chat partners the write brings are new (one bound
lookup each), and adds them once the write has landed.

Tallies are a cache, never the record: a count not known (a brain built by bulk load, data from
before tallies, a process that died with the brain open) is counted from the GRaSP graphs the
first time it is asked for, and kept from then on. An embedded brain keeps them in
``tallies.json`` beside its store, written when the brain is closed; the file is removed before
the first write of a session, so a brain left open by a crash has none and counts again. Backends
that do not report their writes (a SPARQL endpoint others also write to) count every time.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterable, Sequence
from typing import NamedTuple
from pathlib import Path

from pyoxigraph import NamedNode, Quad

from brain_store import grasp, queries, reading, seen_labels, thinking, thoughts
from brain_store.backends import Backend
from brain_store.digests import DIGESTS_GRAPH, mention_of, read_digest
from brain_store.seen_labels import WON, SeenLabel
from brain_store.model import ClaimAnswer, Polarity
from brain_store.namespaces import LW, N2MU, local_name, unslug
from brain_store.ontology import Ontology
from brain_store.queries import P
from brain_store.thinking import TrustTally

FILE = "tallies.json"
CLAIMS = "claims"
PARTNERS = "partners"
TRUST = "trust"  # by source: its `TrustTally` (absent: not known, unless every source's is)
ALL_TRUST = "trust-complete"  # every source's tally is known (a source absent has said nothing)
RECENT = "recent-partners"  # the IRIs of the people she talked to last, newest first
RECENT_KEPT = 256  # 25 pages of "who else?" (`leolani_cli/dialogue/pages.py`) before a read of every chat

EXISTING_CLAIMS = P + "SELECT ?claim WHERE { GRAPH leolaniWorld:Claims { ?claim a gaf:Assertion } }"
CLAIM_TRIPLE = P + "SELECT ?s ?p ?o WHERE { GRAPH ?claim { ?s ?p ?o } }"
HAS_CHAT_WITH = P + "ASK { GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f } }"


class Fresh:
    """What the tallies read before a write, with the write added: the claims of a subject and a
    one-valued predicate (rows ``?claim ?s ?p ?o``), and every mention of claims, by claim IRI."""

    def __init__(self) -> None:
        self.claims: dict[tuple[str, str], list] = {}
        self.mentions: dict[str, list] = {}
        # Each group of claims the trust changes were read from (`Tallies._trust_changes`), with
        # how many mentions its claims had before the write: what a remote brain's write checks
        # the server still holds (`stored_tallies`), since another client may have written since.
        self.groups: list[GroupRead] = []

    def mentions_of(self, claims: Sequence[NamedNode]) -> dict[str, list] | None:
        """Every mention of each of these claims (as `reading.mentions`), or None when not read."""
        if not all(c.value in self.mentions for c in claims):
            return None
        return {c.value: self.mentions[c.value] for c in claims if self.mentions[c.value]}


class GroupRead(NamedTuple):
    """A group of claims as read before a write: its claims, or, for a one-valued predicate, its
    subject and predicate (every claim of them is in it), and how many mentions it had."""

    claims: tuple[str, ...]
    functional: tuple[str, str] | None  # (subject, predicate) of a one-valued predicate's group
    mentions: int


class Write(NamedTuple):
    """What one write brings that the tallies count (`scan`)."""

    claims: set  # the claims' IRIs
    chats: set
    actors: list  # the actor quads (of chats, among others)
    digests: list  # (claim IRI, JSON) of each mention digest
    mentions: set
    graphs: dict  # graph IRI -> one triple of it (a claim's graph: the claim's triple)


def scan(quads: Sequence[Quad]) -> Write:
    """One pass over a write: its claims, chats and their actors, mention digests, mentions, and
    a triple of each graph (shared by the embedded and the server's tallies)."""
    found = Write(set(), set(), [], [], set(), {})
    for q in quads:
        predicate = q.predicate
        if predicate == grasp.A:
            if q.object == grasp.ASSERTION and q.graph_name == grasp.CLAIMS_GRAPH:
                found.claims.add(q.subject)
            elif q.object == grasp.CHAT:
                found.chats.add(q.subject)
        elif predicate == grasp.HAS_ACTOR:
            found.actors.append(q)
        elif q.graph_name == DIGESTS_GRAPH:  # (subject, claim, JSON): see brain_store/digests.py
            found.digests.append((predicate.value, q.object.value))
        elif predicate == grasp.DENOTES:
            found.mentions.add(q.subject)
        elif isinstance(q.graph_name, NamedNode) and q.subject != q.graph_name:
            found.graphs.setdefault(q.graph_name.value, q)
    return found


def digests_claims(digests: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """(claim IRI, mention IRI) of each readable digest of a write."""
    return [(claim, m) for claim, text in digests if (m := mention_of(text)) is not None]


def undigested_claims(quads: Sequence[Quad], mentions: set, digests: list[tuple[str, str]]) -> set[str]:
    """The claims that mentions of a write denote when the write brings no digest of them (a
    story's events and the beliefs of its people: `brain_store.situations`)."""
    if not mentions:
        return set()
    digested = {m for _, m in digests_claims(digests)}
    if all(m.value in digested for m in mentions):
        return set()
    return {q.object.value for q in quads if q.predicate == grasp.DENOTES and q.subject.value not in digested}


def reads_ahead(ontology: Ontology, claims: Sequence[tuple[NamedNode, NamedNode, NamedNode, object]]) -> list[tuple[str, dict]]:
    """What the trust tallies read before a write that mentions these claims (each ``(claim, s, p,
    o)``, in the write's order: `Tallies._trust_changes`), as far as it is known before the write:
    the group of each claim of a one-valued predicate (`thoughts.claim_group`); when none has one,
    the claims are their own groups, and their mentions are what is read. For a capture to ask
    with its own read (`reading.entity_facts`)."""
    groups = [(queries.MATCHING_CLAIMS, {"s": s, "p": p}) for _, s, p, _ in claims
              if ontology.is_functional(local_name(p.value))]
    if groups:
        return groups  # the claims of the groups, and so the mentions to read, are known only then
    return reading.digest_reads(list({c.value: c for c, *_ in claims}.values()))


def person_tallies(group: dict[str, list], functional: bool) -> dict[str, TrustTally]:
    """`thinking.trust_tallies`, of people only: trust is in a person (`thoughts.trust_in` reads
    a person's claims), so a sensor's mentions count for and against the people whose claims they
    share, but keep no tally of their own."""
    sensors = {thinking.source_key(m.source) for ms in group.values() for m in ms if m.source_kind == "sensor"}
    return {k: v for k, v in thinking.trust_tallies(group, functional).items() if k not in sensors}


def _add_signed(changes: dict[str, TrustTally], group: dict[str, list], functional: bool, sign: int) -> None:
    """Adds (``sign`` 1) or takes away (-1) the people's tallies of one group's mentions."""
    if any(group.values()):
        for key, tally in person_tallies(group, functional).items():
            changes[key] = changes.get(key, TrustTally()).plus(tally, sign)


class Tallies:
    """The counts of one open brain, by name; a name absent is not known."""

    def __init__(self, backend: Backend, ontology: Ontology, directory: Path | None, fresh: bool):
        self.backend = backend
        self.ontology = ontology
        self.path = directory / FILE if directory is not None else None
        self._changed = fresh  # since opening; then the file on disk is removed until close
        self._counts: dict[str, int] | None = None  # read from the file when first needed
        self._trust: dict[str, TrustTally] = {}
        self.all_trust = False
        self._recent: list[str] | None = None  # `RECENT` (None: not known)
        self._recent_objects: list[str] | None = None  # `RECENT_OBJECTS` (None: not known)
        self._won: dict[str, SeenLabel] | None = None  # `seen_labels`, by label IRI (None: not known)
        self.fresh = Fresh()  # what the last write's tallies read (`Fresh`)
        if fresh:
            self.reset()

    def reset(self) -> None:
        """The counts of an empty brain."""
        self._touch()
        self._counts, self._trust, self.all_trust = {CLAIMS: 0, PARTNERS: 0}, {}, True
        self._recent, self._recent_objects = [], []
        self._won = {}

    @property
    def counts(self) -> dict[str, int]:
        if self._counts is None:
            self._counts = {}
            self._read()
        return self._counts

    @counts.setter
    def counts(self, value: dict[str, int]) -> None:
        self._counts = value

    def _read(self) -> None:
        if self.path is None or not self.path.exists():
            return
        try:
            data = json.loads(self.path.read_text())
            self._counts = {k: v for k, v in data.items() if isinstance(v, int) and not isinstance(v, bool)}
            self._trust = {k: TrustTally(*v) for k, v in data.get(TRUST, {}).items()}
            self.all_trust = data.get(ALL_TRUST) is True
            recent = data.get(RECENT)
            if isinstance(recent, list) and all(isinstance(f, str) for f in recent):
                self._recent = recent[:RECENT_KEPT]
            objects = data.get(RECENT_OBJECTS)
            if isinstance(objects, list) and all(isinstance(x, str) for x in objects):
                self._recent_objects = objects[:RECENT_KEPT]
            self._won = seen_labels.from_json(data.get(WON))
        except (OSError, ValueError, TypeError, AttributeError):
            self._counts, self._trust, self.all_trust = {}, {}, False  # unreadable: counted again when asked
            self._recent = self._recent_objects = None
            self._won = None

    def _touch(self) -> None:
        if not self._changed:
            self._changed = True
            if self.path is not None:
                self.path.unlink(missing_ok=True)

    def get(self, name: str, count: Callable[[], int]) -> int:
        """The tally ``name``, counted by ``count`` (and kept) when it is not known."""
        if name not in self.counts:
            self._touch()
            self.counts[name] = count()
        return self.counts[name]

    def recent_partners(self, read: Callable[[int], list[str]]) -> list[str]:
        """The IRIs of the people she talked to last, newest first; read by ``read(n)`` from the
        chats' times (and kept) when not known."""
        self.counts  # the file read, if not yet
        if self._recent is None:
            self._touch()
            self._recent = read(RECENT_KEPT)[:RECENT_KEPT]
        return list(self._recent)

    def recent_objects(self, read: Callable[[int], list[str]]) -> list[str]:
        """The IRIs of the objects she saw last, newest first; read by ``read(n)`` (and kept)
        when not known."""
        self.counts  # the file read, if not yet
        if self._recent_objects is None:
            self._touch()
            self._recent_objects = read(RECENT_KEPT)[:RECENT_KEPT]
        return list(self._recent_objects)

    def object_labels(self, read: Callable[[], dict[str, int]]) -> dict[str, int]:
        """Every label said of an object (IRI), with how many objects; read by ``read`` (and
        kept) when not known (`SEEN_LABELS` absent)."""
        counts = self.counts
        if SEEN_LABELS not in counts:
            self._touch()
            for key in [k for k in counts if k.startswith(SEEN_AS)]:
                del counts[key]
            labels = read()
            counts.update({SEEN_AS + label: n for label, n in labels.items()})
            counts[SEEN_LABELS] = len(labels)
            return labels
        return {k[len(SEEN_AS):]: n for k, n in counts.items() if k.startswith(SEEN_AS)}

    def won_labels(self) -> dict[str, SeenLabel] | None:
        """How many objects each label wins, and the one of them seen last (`seen_labels`), by
        label IRI; counted from every object (and kept) when not known. None: not kept here."""
        self.counts  # the file read, if not yet
        if self._won is None:
            self._touch()
            self._won = seen_labels.recount(self.backend)
        return self._won

    def lead_read(self, iri: str, lead: seen_labels.Sighting | None) -> None:
        """The object of label ``iri`` listed first, read again (`seen_labels`: not known since
        its last lead left the label)."""
        if self._won is not None and iri in self._won and self._won[iri].lead is None and lead is not None:
            self._touch()
            self._won[iri] = self._won[iri]._replace(lead=lead)

    def trust_tally(self, source: str, count: Callable[[], TrustTally]) -> TrustTally:
        """The source's trust tally, counted by ``count`` (and kept) when it is not known."""
        self.counts  # the file read, if not yet
        key = thinking.source_key(source)
        if key in self._trust:
            return self._trust[key]
        if self.all_trust:
            return TrustTally()
        self._touch()
        self._trust[key] = count()
        return self._trust[key]

    def before_write(self, quads: Sequence[Quad]) -> Callable[[], None] | None:
        """Looks up what a write brings that is new; returns what adds it once the write landed."""
        self.fresh = Fresh()
        counts = self.counts
        tracking_trust = bool(self._trust or self.all_trust)
        if not counts and not tracking_trust and self._recent is None and self._won is None:
            return None
        claims, chats, actors, digests, mentions, graphs = scan(quads)
        # The claims the store holds already (one lookup for all of them).
        existing = {r["claim"].value for r in self.backend.select(EXISTING_CLAIMS, {"claim": list(claims)})} if claims else set()
        gained: dict[str, int] = {}
        if CLAIMS in counts:
            gained[CLAIMS] = len(claims) - len(existing)
        if PARTNERS in counts:
            partners = {q.object for q in actors if q.subject in chats}
            gained[PARTNERS] = sum(1 for f in partners if not self.backend.ask(HAS_CHAT_WITH, {"f": f}))
        unheld = {c.value for c in claims} - existing  # claims the write makes: no mentions yet
        gained.update(subjects_changes(self.backend, counts, digests))
        if FRIENDS in counts:
            gained[FRIENDS] = new_friends(self.backend, quads)
        seen = [q.subject for q in quads if q.predicate == grasp.A and q.object == PHYSICAL_OBJECT]
        if seen and SEEN in counts:
            gained[SEEN] = sum(1 for x in set(seen) if not self.backend.ask(IS_OBJECT, {"x": x}))
        if SEEN_LABELS in counts:
            gained.update(new_object_labels(claims - {NamedNode(c) for c in existing}, graphs))
        undigested = undigested_claims(quads, mentions, digests) if tracking_trust else set()
        if undigested:  # mentions written without digests (a story's events, beliefs): read after
            plan = self._trust_plan({c for c, _ in digests_claims(digests)} | undigested, graphs)
            trust = {}
        else:
            plan = None
            trust = self._trust_changes(digests, graphs, unheld) if tracking_trust and digests else {}
        started = [q.object.value for q in actors if q.subject in chats]  # the chats' partners, in order
        won = self._won_changes(quads, digests, mentions, graphs) if self._won is not None else None
        if not any(gained.values()) and not trust and plan is None and not (started and self._recent is not None) \
                and not (seen and self._recent_objects is not None) and won is None:
            return None

        def commit() -> None:
            self._touch()
            if plan is not None:
                trust.update(self._planned_changes(*plan))
            if self._recent is not None and started:
                newest = list(dict.fromkeys(reversed(started)))
                self._recent = (newest + [f for f in self._recent if f not in newest])[:RECENT_KEPT]
            if self._recent_objects is not None and seen:
                newest = list(dict.fromkeys(x.value for x in reversed(seen)))
                self._recent_objects = (newest + [x for x in self._recent_objects if x not in newest])[:RECENT_KEPT]
            for name, n in gained.items():
                if name in self.counts:
                    self.counts[name] += n
                elif name.startswith(SEEN_AS) and SEEN_LABELS in self.counts:  # a label not said of objects before
                    self.counts[name] = n
                    self.counts[SEEN_LABELS] += 1
            for key, change in trust.items():
                if key in self._trust or self.all_trust:
                    self._trust[key] = self._trust.get(key, TrustTally()).plus(change)
            if won is not None:
                won()

        return commit

    def _won_changes(self, quads: Sequence[Quad], digests: list[tuple[str, str]], mentions: set,
                     graphs: dict[str, Quad]) -> Callable[[], None] | None:
        """What moves the objects a write touches between winning labels (`seen_labels`), to run
        once it landed: each object's label mentions are read before it (one lookup for all), and
        its state after is that with the write's own mentions, or read again when the write's
        mentions come without digests. None when it touches no object's label claims."""
        about: dict[str, tuple[str, str]] = {}  # claim -> (object, label) of the write's claims on objects
        for claim, q in graphs.items():
            if q.predicate == grasp.BE and q.subject.value.startswith(OBJECT_PREFIX):
                about[claim] = (q.subject.value, q.object.value)
        undigested = undigested_claims(quads, mentions, digests)
        for claim in {c for c, _ in digests_claims(digests)} | undigested:
            if claim.startswith(OBJECT_PREFIX) and claim not in about:  # a new mention of a claim held
                spo = self._triple_of(claim, graphs)
                if spo is not None and spo[1] == grasp.BE and spo[0].value.startswith(OBJECT_PREFIX):
                    about[claim] = (spo[0].value, spo[2].value)
        touched = sorted({x for x, _ in about.values()})
        if not touched:
            return None
        if len(touched) > seen_labels.FOLLOWED_OBJECTS:  # an import: counted again when asked
            return self._forget_won
        items, typed = seen_labels.label_mentions_typed(self.backend, touched)
        typed_after = typed | {q.subject.value for q in quads if q.predicate == grasp.A and q.object == PHYSICAL_OBJECT}
        before = {x: seen_labels.state_of(x, items[x]) for x in typed if items.get(x)}
        if any(c in about for c in undigested):
            def after() -> dict:
                read, now_typed = seen_labels.label_mentions_typed(self.backend, touched)
                return {x: seen_labels.state_of(x, read[x]) for x in now_typed if read.get(x)}
        else:
            added = {x: list(items.get(x, [])) for x in touched}
            for claim, text in digests:
                digest = read_digest(text, grasp.perspective_of, claim) if claim in about else None
                if digest is not None:
                    x, label = about[claim]
                    if all(m.mention != digest.mention.mention for _, _, m in added[x]):
                        added[x].append((label, label, digest.mention))
            states = {x: seen_labels.state_of(x, added[x]) for x in touched if x in typed_after and added[x]}
            after = lambda: states  # noqa: E731

        def move() -> None:
            if self._won is None:
                return
            now = after()
            for x in touched:
                seen_labels.moved(self._won, before.get(x), now.get(x))
        return move

    def _forget_won(self) -> None:
        self._won = None

    def _triple_of(self, claim: str, graphs: dict[str, Quad]) -> tuple | None:
        """The claim's subject, predicate and object: from the write when it states the claim,
        else from the store (a new mention of a claim the write does not restate); None when the
        store does not hold it."""
        triple = graphs.get(claim)
        if triple is not None:
            return triple.subject, triple.predicate, triple.object
        rows = self.backend.select(CLAIM_TRIPLE, {"claim": NamedNode(claim)})
        return (rows[0]["s"], rows[0]["p"], rows[0]["o"]) if rows else None

    def _groups(self, claims: Iterable[str], graphs: dict[str, Quad],
                keep_fresh: bool = False) -> dict[tuple[str, ...], tuple[list, bool]]:
        """The groups of claims (`thoughts.claim_group`) that trust tallies take these claims in;
        with ``keep_fresh``, a one-valued predicate's group is kept in `fresh` for the thoughts."""
        groups: dict[tuple[str, ...], tuple[list, bool]] = {}
        for claim in claims:
            spo = self._triple_of(claim, graphs)
            if spo is None:
                continue
            s, p, o = spo
            rows, functional = thoughts.claim_group(self.backend, self.ontology, NamedNode(claim), s, p, o)
            if functional and keep_fresh:
                self.fresh.claims[(s.value, p.value)] = rows
            groups.setdefault((s.value, p.value) if functional else (claim,), ([r["claim"] for r in rows], functional))
        return groups

    def _trust_plan(self, claims: set[str], graphs: dict[str, Quad]) -> tuple[dict, dict]:
        """For a write whose mentions bring no digests: the groups its claims are in and their
        mentions before it; `_planned_changes` reads them again once it landed."""
        groups = self._groups(claims, graphs)
        wanted = list({c.value: c for cs, _ in groups.values() for c in cs}.values())
        return groups, reading.mentions(self.backend, wanted) if wanted else {}

    def _planned_changes(self, groups: dict, before: dict) -> dict[str, TrustTally]:
        """The trust changes of a planned write (`_trust_plan`): its groups' tallies as the store
        now reads them less those before, exactly what a recount of the sources finds."""
        wanted = list({c.value: c for cs, _ in groups.values() for c in cs}.values())
        after = reading.mentions(self.backend, wanted) if wanted else {}
        changes: dict[str, TrustTally] = {}
        for claims, functional in groups.values():
            for sign, read in ((1, after), (-1, before)):
                _add_signed(changes, {c.value: read.get(c.value, []) for c in claims}, functional, sign)
        return {k: v for k, v in changes.items() if any(v)}

    def _trust_changes(self, digests: list[tuple[str, str]], graphs: dict[str, Quad], unheld: set[str]) -> dict[str, TrustTally]:
        """How the write changes each source's trust tally: for each group of claims it mentions
        (`thoughts.claim_group`), the group's tallies with its new mentions less those without.

        What it reads, with the write's own mentions added, is what the store holds once the write
        lands: kept in `fresh` for the capture's thoughts, which would read the same again. A claim
        the store does not hold yet has no mentions to read."""
        new: dict[str, list] = {}
        for claim, text in digests:
            digest = read_digest(text, grasp.perspective_of, claim)
            if digest is not None:
                new.setdefault(digest.claim, []).append(digest.mention)
        groups = self._groups(new, graphs, keep_fresh=True)
        wanted = list({c.value: c for claims, _ in groups.values() for c in claims if c.value not in unheld}.values())
        before = reading.mentions(self.backend, wanted) if wanted else {}
        changes: dict[str, TrustTally] = {}
        for group, (claims, functional) in groups.items():
            old = {c.value: before.get(c.value, []) for c in claims}
            known = {m.mention for ms in old.values() for m in ms}
            self.fresh.groups.append(GroupRead(tuple(old), group if functional else None, len(known)))
            added = {c: reading.oldest_first(ms + [m for m in new.get(c, []) if m.mention not in known]) for c, ms in old.items()}
            self.fresh.mentions.update(added)
            for sign, group in ((1, added), (-1, old)):
                _add_signed(changes, group, functional, sign)
        return {k: v for k, v in changes.items() if any(v)}

    # --- checked against a recount (`leolani brain check`) ----------------------------------------

    def check(self, recount: Callable[[str], int | None], sources: Sequence[str],
              recount_trust: Callable[[str], TrustTally], fix: bool) -> list[str]:
        """Each kept tally against a full recount from the GRaSP graphs: ``recount(name)`` for a
        count (None: not recountable), ``recount_trust(source)`` for each of ``sources``. Says
        what differs; with ``fix``, keeps the recount instead ("repaired …"), else "drifted …"."""
        verb = "repaired" if fix else "drifted"
        lines = self._check_counts(recount, fix) + self._check_won(fix)
        for source in sources:
            counted = recount_trust(source)
            kept = self.trust_tally(source, lambda: counted)  # not known: counted now, so equal
            if kept != counted:
                lines.append(f"{verb} trust tally of {source}: {_shown(kept)} → {_shown(counted)}")
                if fix:
                    self._set_trust(source, counted)
        return lines

    def _check_won(self, fix: bool) -> list[str]:
        """The kept winning labels (`seen_labels`) against every object's, read and resolved."""
        if self._won is None:
            return []
        counted = seen_labels.recount(self.backend)
        lines = [f"{'repaired' if fix else 'drifted'} tally of objects seen as {iri}: {kept} → {now}"
                 for iri, kept, now in seen_labels.differences(self._won, counted)]
        if lines and fix:
            self._touch()
            self._won = counted
        return lines

    def _check_counts(self, recount: Callable[[str], int | None], fix: bool) -> list[str]:
        lines = []
        for name, kept in sorted(self.counts.items()):
            counted = recount(name)
            if counted is not None and counted != kept:
                lines.append(f"{'repaired' if fix else 'drifted'} tally of {name}: {kept} → {counted}")
                if fix:
                    self._touch()
                    self.counts[name] = counted
        return lines

    def _set_trust(self, source: str, tally: TrustTally) -> None:
        self._touch()
        self._trust[thinking.source_key(source)] = tally

    def forget(self) -> None:
        """Every count unknown: the store changed in a way no write reported (a bulk load)."""
        self._touch()
        self._counts, self._trust, self.all_trust = {}, {}, False
        self._recent = self._recent_objects = None
        self._won = None
        self.fresh = Fresh()

    def save(self) -> None:
        """Writes the counts beside the store (when they changed), as the brain closes."""
        if self.path is None or not self._changed or not self.path.parent.is_dir():
            return
        tmp = self.path.with_suffix(".tmp")
        try:
            data = {**self.counts, TRUST: {k: list(v) for k, v in self._trust.items()}, ALL_TRUST: self.all_trust}
            if self._recent is not None:
                data[RECENT] = self._recent
            if self._recent_objects is not None:
                data[RECENT_OBJECTS] = self._recent_objects
            if self._won is not None:
                data[WON] = seen_labels.to_json(self._won)
            tmp.write_text(json.dumps(data, separators=(",", ":")) + "\n")
            os.replace(tmp, self.path)
        except OSError:
            pass  # a cache: counted again next time


# Issue 16: how many friends she has ("How many people do you know?"), kept as friends are made.
FRIENDS = "friends"
IS_FRIEND = P + "ASK { GRAPH leolaniWorld:Instances { ?f a n2mu:friend } }"


def new_friends(backend: Backend, quads: Sequence[Quad]) -> int:
    """How many people a write makes friends who were not (one bound lookup each)."""
    made = {q.subject for q in quads if q.predicate == grasp.A and q.object == grasp.FRIEND}
    return sum(1 for f in made if not backend.ask(IS_FRIEND, {"f": f}))


# Issue 16: what she saw (`brain_store.perception`): how many objects, the labels said of them
# with how many objects each (so "Have you seen a cup?" reads only the objects said to be a kind
# of cup), and the objects seen last, newest first.
SEEN = "seen"
SEEN_LABELS = "seen-labels"  # how many labels: present when every `SEEN_AS` count is known
SEEN_AS = "seen-as "  # + a label's IRI: how many objects are said (by anyone) to be it
RECENT_OBJECTS = "recent-objects"
PHYSICAL_OBJECT = NamedNode(N2MU + "physical-object")
IS_OBJECT = P + "ASK { GRAPH leolaniWorld:Instances { ?x a n2mu:physical-object } }"
OBJECT_PREFIX = LW + "object-"  # `grasp.object_iri`


def new_object_labels(new_claims: set, graphs: dict[str, Quad]) -> dict[str, int]:
    """The labels a write's new claims say of objects (``object-ID be LABEL``), with how many."""
    gained: dict[str, int] = {}
    for claim in new_claims:
        q = graphs.get(claim.value)
        if q is not None and q.predicate == grasp.BE and q.subject.value.startswith(OBJECT_PREFIX):
            key = SEEN_AS + q.object.value
            gained[key] = gained.get(key, 0) + 1
    return gained


# Issue 16: how many subjects are said, positively, to have a predicate and object ("How many
# people are from Ghana?", the reply to "I am from Ghana"), one count a pair asked about, by the
# rule of `Brain.subjects_with`: a claim counts when its latest mention by each source makes it
# positive (`ClaimAnswer.polarity`) and someone besides herself holds it.
SUBJECTS = "subjects"


def subjects_key(predicate: NamedNode, obj: NamedNode) -> str:
    """The name of the kept count of subjects with this predicate and object."""
    return f"{SUBJECTS} {predicate.value} {obj.value}"


def subjects_pair(name: str) -> tuple[str, str] | None:
    """The predicate and object labels a kept subject count (`subjects_key`) is of, as
    `Brain.subjects_with` takes them; None for any other name."""
    head, _, rest = name.partition(" ")
    predicate, _, obj = rest.partition(" ")
    if head != SUBJECTS or not predicate.startswith(N2MU) or not obj.startswith(LW):
        return None
    return unslug(local_name(predicate)), unslug(local_name(obj))


def subjects_changes(backend: Backend, counts: dict[str, int], digests: list[tuple[str, str]]) -> dict[str, int]:
    """How a write changes the kept subject counts: for each claim it mentions on a counted
    predicate and object, whether it counts after the write less whether it did before (its
    mentions before, one bound lookup for all such claims)."""
    if not any(k.startswith(SUBJECTS + " ") for k in counts):
        return {}
    new: dict[str, list] = {}
    keys: dict[str, str] = {}
    for claim, text in digests:
        digest = read_digest(text, grasp.perspective_of, claim)
        if digest is None or not digest.object_is_iri:
            continue
        key = f"{SUBJECTS} {digest.predicate} {digest.obj}"
        if key in counts:
            new.setdefault(digest.claim, []).append(digest.mention)
            keys[digest.claim] = key
    if not new:
        return {}
    before = reading.mentions(backend, [NamedNode(c) for c in new])
    changes: dict[str, int] = {}
    for claim, added in new.items():
        old = before.get(claim, [])
        known = {m.mention for m in old}
        delta = _counts_as_subject(old + [m for m in added if m.mention not in known]) - _counts_as_subject(old)
        if delta:
            changes[keys[claim]] = changes.get(keys[claim], 0) + delta
    return changes


def _counts_as_subject(mentions: list) -> int:
    if not any(m.source_kind != "self" for m in mentions):
        return 0  # no mentions, or only her own facts
    return int(ClaimAnswer("", "", "", "", tuple(mentions)).polarity is Polarity.POSITIVE)


def _shown(tally: TrustTally) -> str:
    return ", ".join(f"{n} {field}" for field, n in zip(TrustTally._fields, tally))


def attach(backend: Backend, ontology: Ontology, fresh: bool) -> Tallies | None:
    """The tallies of a brain over ``backend``, when the backend reports its writes; else None."""
    watch = getattr(backend, "watch", None)
    if watch is None:
        return None
    tallies = Tallies(backend, ontology, getattr(backend, "directory", None), fresh)
    watch(tallies)
    return tallies
