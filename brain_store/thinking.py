"""What the brain notices, as rules over what it read: novelty, conflicts, gaps, overlaps, trust.

Plain functions of rows (dicts of pyoxigraph terms, as `Backend.select` gives them) and model
values, with no store: `brain_store.thoughts` reads the rows and applies these rules after each
capture, and tests build the rows by hand. See docs/BRAIN.md for what each thought means.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from datetime import datetime
from typing import NamedTuple

from pyoxigraph import Literal, NamedNode

from brain_store import grasp
from brain_store.backends.base import Row
from brain_store.labels import label_text
from brain_store.model import Certainty, EntityNovelty, Gap, MentionInfo, Overlap, Polarity, Trust, ValueSources
from brain_store.namespaces import GRASPF
from brain_store.ontology import PredicateInfo

# How many others sharing a predicate and object a thought names (it counts them all).
OVERLAPS_NAMED = 3

_POLARITIES = {GRASPF + p.value: p for p in Polarity}


def entity_novelty(types_before: Mapping[NamedNode, set[str]], subject: NamedNode, obj: NamedNode) -> EntityNovelty:
    """Whether the subject and object were new: an entity is known once it is a ``gaf:Instance``.

    Args:
        types_before: the IRIs of each entity's types before the capture wrote.
        subject: the claim's subject.
        obj: the claim's object.
    """
    known = grasp.INSTANCE.value
    return EntityNovelty(known not in types_before.get(subject, ()), known not in types_before.get(obj, ()))


def earlier_mentions(mentions: Iterable[MentionInfo], mention: str) -> tuple[MentionInfo, ...]:
    """Statement novelty: every mention of the claim but the one just made (IRI ``mention``)."""
    return tuple(m for m in mentions if m.mention != mention)


def negation_conflicts(earlier: Iterable[MentionInfo], polarity: Polarity) -> tuple[MentionInfo, ...]:
    """The earlier mentions of a claim that give it the other polarity than the new one."""
    return tuple(m for m in earlier if m.perspective.polarity is not polarity)


def claimed_values(
    claims: Iterable[Row], mentions: Mapping[str, Sequence[MentionInfo]], labels: Mapping[str, Literal]
) -> list[ValueSources]:
    """The values claimed for one subject's predicate, each with the sources asserting it.

    Args:
        claims: rows ``?claim ?o`` of the claims with that subject and predicate.
        mentions: every mention of each claim, by claim IRI.
        labels: the objects' labels, by IRI.

    Returns:
        One value per claim some source asserts (denied-only values are left out), by claim IRI.
    """
    values = []
    for row in sorted(claims, key=lambda r: r["claim"].value):
        claim = row["claim"].value
        sources = {m.source for m in mentions.get(claim, ()) if m.perspective.polarity is Polarity.POSITIVE}
        if sources:
            values.append(ValueSources(label_text(row["o"], labels.get(row["o"].value)), tuple(sorted(sources)), claim))
    return values


def cardinality_conflicts(values: Sequence[ValueSources], functional: bool) -> tuple[ValueSources, ...]:
    """Every value of a one-valued (functional) predicate once more than one is asserted; else none."""
    return tuple(values) if functional and len(values) > 1 else ()


def overlaps(
    claims: Iterable[Row], mentions: Mapping[str, Sequence[MentionInfo]], labels: Mapping[str, Literal]
) -> list[Overlap]:
    """A few others sharing the new claim's predicate and object, each with its sources.

    Args:
        claims: rows ``?claim ?x`` of other subjects' claims with the same predicate and object.
        mentions: every mention of each claim, by claim IRI.
        labels: the other subjects' labels, by IRI.

    Returns:
        Up to `OVERLAPS_NAMED` of them: a popular place is shared by thousands, and the thought
        needs only a few names beside the count.
    """
    found = []
    for row in claims:
        sources = {m.source for m in mentions.get(row["claim"].value, ())}
        if sources:
            found.append(Overlap(label_text(row["x"], labels.get(row["x"].value)), "subject", tuple(sorted(sources))))
        if len(found) == OVERLAPS_NAMED:
            break
    return found


def gaps(label: str, candidates: Iterable[PredicateInfo], known: set[str]) -> list[Gap]:
    """What an entity can have that the brain does not know yet.

    Args:
        label: the entity's label, as the gaps name it.
        candidates: the predicates its classes allow as subject, in gap order (`Ontology.predicates_for`).
        known: the local names of the predicates the brain has a claim for with it as subject.
    """
    return [
        Gap(entity=label, predicate=info.name, role="subject", expected=info.range or "thing")
        for info in candidates
        if info.name not in known
    ]


def trust(source: str, own: Iterable[Row], others: Iterable[Row], conflicts: Iterable[Row]) -> Trust:
    """How much the brain trusts a source, from what it said and what others said of it.

    ``support = max(0, claims - denied - conflicts - 0.5 uncertain) + corroborated``,
    ``doubt = denied + conflicts + 0.5 uncertain``, and trust is
    ``(support + 1) / (support + doubt + 2)``: 0.5 for a source nobody knows (docs/BRAIN.md).

    Args:
        source: the source's name, as the `Trust` names it.
        own: rows ``?m ?claim ?val`` of the source's mentions, one per attribution value.
        others: rows ``?claim ?val2`` of other sources' attribution values on those claims.
        conflicts: rows ``?claim`` of the source's claims on one-valued predicates for which
            another source gives another value.
    """
    by_claim: dict[str, dict[str, set[str]]] = defaultdict(lambda: defaultdict(set))
    for row in own:
        by_claim[row["claim"].value][row["m"].value].add(row["val"].value)
    # A claim's stance is that of the source's mention read last (docs/BRAIN.md says its latest;
    # the rows come in the store's order); hedges count per mention.
    own_polarity: dict[str, Polarity] = {}
    uncertain = 0
    for claim, by_mention in by_claim.items():
        for values in by_mention.values():
            perspective = grasp.perspective_of(values)
            if perspective.certainty is not Certainty.CERTAIN:
                uncertain += 1
            own_polarity[claim] = perspective.polarity
    stances: dict[str, set[Polarity]] = defaultdict(set)
    for row in others:
        polarity = _POLARITIES.get(row["val2"].value)
        if polarity is not None:
            stances[row["claim"].value].add(polarity)
    denied = sum(1 for c, pol in own_polarity.items() if pol.opposite() in stances.get(c, ()))
    corroborated = sum(1 for c, pol in own_polarity.items() if pol in stances.get(c, ()))
    conflicting = len({r["claim"].value for r in conflicts if own_polarity.get(r["claim"].value) is Polarity.POSITIVE})
    return trust_from_tally(source, TrustTally(len(own_polarity), uncertain, denied, corroborated, conflicting))


class TrustTally(NamedTuple):
    """What trust in one source is computed from, kept per source as the brain changes
    (`brain_store.tallies`): its claims, its hedged mentions, its claims others deny or confirm,
    and its claims on one-valued predicates another source gives another value for."""

    claims: int = 0
    uncertain: int = 0
    denied: int = 0
    corroborated: int = 0
    conflicting: int = 0

    def plus(self, other: "TrustTally", sign: int = 1) -> "TrustTally":
        return TrustTally(*(a + sign * b for a, b in zip(self, other)))


def trust_from_tally(source: str, tally: TrustTally) -> Trust:
    """`trust`'s formula over a source's tally."""
    claims, uncertain, denied, corroborated, conflicting = tally
    support = max(0.0, claims - denied - conflicting - 0.5 * uncertain) + corroborated
    doubt = denied + conflicting + 0.5 * uncertain
    value = (support + 1.0) / (support + doubt + 2.0)
    return Trust(source, round(value, 4), claims, conflicting, denied, uncertain, corroborated)


def source_key(name: str) -> str:
    """Sources are told apart as friends are: by the case-folded name."""
    return name.casefold()


def trust_tallies(group: Mapping[str, Sequence[MentionInfo]], functional: bool) -> dict[str, TrustTally]:
    """What one group of claims adds to the tally of each source that mentioned them.

    A group is what a source's tally can depend on together: one claim, or, for a one-valued
    predicate, every claim of the subject with that predicate (another value conflicts). So a
    capture changes the tallies of a group's sources by the group's tallies after it less those
    before it, and a source's tally is the sum over the groups of its claims.

    Args:
        group: every mention of each claim of the group, oldest first, by claim IRI.
        functional: whether the group is a subject's values of a one-valued predicate.

    Returns:
        By `source_key`: the source's claims in the group; its hedged mentions; the claims whose
        latest stance of the source another source contradicts (denied) or shares (corroborated);
        and, for a one-valued predicate, its positive claims where another source mentioned
        another value (conflicting).
    """
    by_claim: dict[str, dict[str, list[MentionInfo]]] = {}
    for claim, mentions in group.items():
        by_source: dict[str, list[MentionInfo]] = defaultdict(list)
        for m in mentions:
            if m.source_kind == "self":
                continue  # her own facts: her word never counts for or against anyone's trust
            by_source[source_key(m.source)].append(m)
        by_claim[claim] = by_source
    tallies: dict[str, TrustTally] = {}
    for claim, by_source in by_claim.items():
        for source, own in by_source.items():
            # The source's stance is its latest mention's (the last of equal times).
            latest = max(enumerate(own), key=lambda im: (im[1].time or datetime.min, im[0]))[1]
            polarity = latest.perspective.polarity
            others = {m.perspective.polarity for other, ms in by_source.items() if other != source for m in ms}
            conflicting = functional and polarity is Polarity.POSITIVE and any(
                any(other != source for other in sources) for c2, sources in by_claim.items() if c2 != claim)
            tally = TrustTally(
                1, sum(1 for m in own if m.perspective.certainty is not Certainty.CERTAIN),
                int(polarity.opposite() in others), int(polarity in others), int(conflicting))
            tallies[source] = tallies.get(source, TrustTally()).plus(tally)
    return tallies
