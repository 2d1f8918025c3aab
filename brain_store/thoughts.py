"""The thoughts after a capture: reads what the rules of `brain_store.thinking` need, and applies them.

Each thought reads a little, bound to the claim's terms, so a capture's thoughts cost the same on a
brain of ten claims as of a million: the claim's mentions, the values of a one-valued predicate,
how many others share the predicate and object (and a few of them), and the gaps worth asking
about. A brain that is its store's sole writer reads them all in one query, their mentions and
labels from the digests (`_read_at_once`); on a shared store they are read apart, the mentions
from the GRaSP graphs, in one request to a remote store (`_read_apart`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import NamedTuple

from pyoxigraph import Literal, NamedNode

from brain_store import grasp, queries, reading, thinking
from brain_store.backends import Backend
from brain_store.backends.base import bind_values, select_all
from brain_store.digests import read_digest
from brain_store.labels import shown_labels
from brain_store.model import EntityNovelty, Gap, MentionInfo, Overlap, Perspective, Thoughts, Triple, Trust, ValueSources
from brain_store.namespaces import local_name
from brain_store.ontology import Ontology


def think(
    backend: Backend, ontology: Ontology, triple: Triple, claim: NamedNode, mention: NamedNode, source: str,
    perspective: Perspective, novelty: EntityNovelty, types: Mapping[NamedNode, set[str]],
) -> Thoughts:
    """What the brain notices about a claim just captured.

    Args:
        backend: the store, holding the capture.
        ontology: the ontology to reason with.
        triple: what was claimed.
        claim: the claim's IRI.
        mention: the new mention's IRI.
        source: who said it, by name.
        perspective: the source's stance.
        novelty: whether subject and object were new before the capture.
        types: the IRIs of the subject's and object's types, the capture's included.
    """
    s = grasp.entity_iri(triple.subject.label)
    o = grasp.entity_iri(triple.object.label)
    p = grasp.predicate_iri(triple.predicate)
    functional = ontology.is_functional(local_name(p.value))
    sides = [(triple.subject.label, s, gap_candidates(ontology, reading.classes(ontology, types[s]))),
             (triple.object.label, o, gap_candidates(ontology, reading.classes(ontology, types[o])))]
    fresh = getattr(getattr(backend, "watcher", None), "fresh", None)  # read by the tallies at the write
    read = _read_at_once if backend.sole_writer else _read_apart
    found = read(backend, claim, s, p, o, functional, [(iri, c) for _, iri, c in sides], fresh)
    earlier = thinking.earlier_mentions(found.claim_mentions, mention.value)
    gaps = [thinking.gaps(label, candidates, known) if candidates else []
            for (label, _, candidates), known in zip(sides, found.known_predicates)]
    return Thoughts(
        claim=claim.value,
        statement_novelty=earlier,
        entity_novelty=novelty,
        negation_conflicts=thinking.negation_conflicts(earlier, perspective.polarity),
        cardinality_conflicts=thinking.cardinality_conflicts(found.values, functional),
        subject_gaps=tuple(gaps[0]),
        object_gaps=tuple(gaps[1]),
        overlaps=tuple(found.overlaps),
        overlap_count=found.overlap_count,
        trust_of=lambda: trust_in(backend, ontology, source),
    )


class _Read(NamedTuple):
    """What a capture's thoughts read: the claim's mentions, the predicates subject and object
    are known to have (of those worth asking about), the values of a one-valued predicate, and a
    few others sharing predicate and object, with how many in all."""

    claim_mentions: list[MentionInfo]
    known_predicates: list[set[str]]
    values: list[ValueSources]
    overlaps: list[Overlap]
    overlap_count: int


def _read_apart(backend: Backend, claim: NamedNode, s: NamedNode, p: NamedNode, o: NamedNode, functional: bool,
                sides: list[tuple[NamedNode, list]], fresh) -> _Read:
    """`think`'s reads on a store shared with other writers (whose digests may fall short): the
    mentions from the GRaSP graphs, the reads that do not depend on each other asked together
    (`select_all`: one request to a remote store)."""
    known = fresh.mentions_of([claim]) if fresh is not None else None
    claim_mentions = known if known is not None else reading.mentions(backend, [claim])
    # The others sharing predicate and object, the known predicates of subject and object, and
    # the subject's values of a one-valued predicate (or, when the tallies read those at the
    # write, their labels).
    bound = {"s": s, "p": p, "o": o}
    # A few of the others with what checks their mentions' digests, where reads are asked
    # together (a remote brain): read after them, it was a round trip of its own. Only on an
    # Oxigraph server (`keeps_reads`): Virtuoso answered the joined reads, under eight concurrent
    # writers, with a datatype no parser takes ("No scheme found in an absolute IRI").
    keeps = getattr(backend, "keeps_reads", None)
    together = keeps is not None and keeps()
    overlapping = bind_values(queries.OVERLAPPING_CLAIMS[len(queries.P):], bound)
    reads = [(queries.OVERLAP_COUNT, bound)]
    reads += [(q % overlapping, None) for q in queries.OVERLAPPING_WITH] if together else [(queries.OVERLAPPING_CLAIMS, bound)]
    reads += [gap_read(iri, candidates) for iri, candidates in sides if candidates]
    value_claims = fresh.claims.get((s.value, p.value)) if functional and fresh is not None else None
    if functional and value_claims is None:
        reads.append((queries.MATCHING_CLAIMS, {"s": s, "p": p}))
    elif value_claims:
        reads.append((queries.LABELS, {"e": list({r["o"].value: r["o"] for r in value_claims if isinstance(r["o"], NamedNode)}.values())}))
    answers = select_all(backend, reads)
    read_with = answers[1:4] if together else None
    overlap_rows, rest = [answers[0], answers[1]], iter(answers[4 if together else 2:])
    if read_with is not None:
        # The claims and their subjects, in the order read, each once. Each of the three reads
        # picks its few of them: should they differ, the mentions are read anew (`overlaps_of`).
        picked = [list({(r["claim"].value, r["x"].value): {"claim": r["claim"], "x": r["x"]} for r in rows}.values())
                  for rows in read_with]
        overlap_rows[1] = picked[0]
        read_with = read_with if picked[0] == picked[1] == picked[2] else None
    known_predicates = [{local_name(r["p"].value) for r in next(rest)} if candidates else set() for _, candidates in sides]
    values: list[ValueSources] = []
    if functional and value_claims is None:
        values = values_of(backend, s, p, fresh, claims=next(rest))
    elif functional:
        labels = shown_labels((r["e"].value, r["l"]) for r in next(rest, [])) if value_claims else {}
        values = values_of(backend, s, p, fresh, claims=value_claims, labels=labels)
    named, overlap_count = overlaps_of(backend, s, p, o, overlap_rows, read_with)
    return _Read(claim_mentions.get(claim.value, []), known_predicates, values, named, overlap_count)


# `_read_at_once`'s parts: the store's answer to each, tagged by ``?part``, in one query.
# The claim's mentions, from its digests (subject and claim bound: one range of one index).
_CLAIM_DIGESTS = "SELECT ?claim ?d (\"m\" AS ?part) WHERE { GRAPH leolaniTalk:MentionDigests { ?s ?claim ?d } }"
# The subject's claims of a one-valued predicate with their digests (the objects' labels in them).
_VALUE_DIGESTS = ("SELECT ?claim ?o ?d (\"v\" AS ?part) WHERE { GRAPH ?claim { ?s ?p ?o } " + queries.NOT_A_CLAIM_GRAPH
                  + " OPTIONAL { GRAPH leolaniTalk:MentionDigests { ?s ?claim ?d } } }")
# The labels of values the tallies read at the write (their mentions too).
_VALUE_LABELS = "SELECT ?e ?l (\"l\" AS ?part) WHERE { GRAPH leolaniWorld:Instances { ?e rdfs:label ?l } }"
# How many others share predicate and object (OVERLAP_COUNT), and a few of them with their digests
# (the others' labels and their sources' names in them): OVERLAPPING_CLAIMS, bound, inside.
_OVERLAP_COUNT = "SELECT ?n (\"n\" AS ?part) WHERE { { %s } }"
_OVERLAP_DIGESTS = ("SELECT ?claim ?x ?d (\"o\" AS ?part) WHERE { { %s } "
                    "OPTIONAL { GRAPH leolaniTalk:MentionDigests { ?x ?claim ?d } } }")
_COUNTED, _OVERLAPPING = (q.removeprefix(queries.P) for q in (queries.OVERLAP_COUNT, queries.OVERLAPPING_CLAIMS))
# Which of the predicates worth asking about subject and object have (SUBJECT_PREDICATES).
_KNOWN_PREDICATES = "SELECT DISTINCT ?p (\"g%d\" AS ?part) WHERE { GRAPH ?claim { ?e ?p ?o } }"


def _read_at_once(backend: Backend, claim: NamedNode, s: NamedNode, p: NamedNode, o: NamedNode, functional: bool,
                  sides: list[tuple[NamedNode, list]], fresh) -> _Read:
    """`think`'s reads on a store whose digests are complete (its sole writer): one query, the
    union of the parts needed, each bound inside its own group (so each starts from its values,
    as the queries asked apart do); the mentions, labels and sources come from the digests.

    Every query costs its parse and plan, and each part reads little: asked apart, the parsing and
    planning were a quarter of a capture's time. A part the tallies read at the write (``fresh``)
    is not asked again."""
    known = fresh.mentions_of([claim]) if fresh is not None else None
    value_claims = fresh.claims.get((s.value, p.value)) if functional and fresh is not None else None
    bound = {"s": s, "p": p, "o": o}
    parts = [_OVERLAP_COUNT % bind_values(_COUNTED, bound), _OVERLAP_DIGESTS % bind_values(_OVERLAPPING, bound)]
    for i, (iri, candidates) in enumerate(sides):
        if candidates:
            parts.append(bind_values(_KNOWN_PREDICATES % i, {"e": iri, "p": [grasp.predicate_iri(c.name) for c in candidates]}))
    if functional and value_claims is None:
        parts.append(bind_values(_VALUE_DIGESTS, {"s": s, "p": p}))  # the claim among them
    elif known is None:
        parts.append(bind_values(_CLAIM_DIGESTS, {"s": s, "claim": claim}))
    if value_claims:
        objects = list({r["o"].value: r["o"] for r in value_claims if isinstance(r["o"], NamedNode)}.values())
        if objects:
            parts.append(bind_values(_VALUE_LABELS, {"e": objects}))
    rows = backend.select(queries.P + "SELECT * WHERE { " + " UNION ".join("{ " + q + " }" for q in parts) + " }")
    by_part: dict[str, list] = {}
    for row in rows:
        by_part.setdefault(row.pop("part").value, []).append(row)
    known_predicates = [{local_name(r["p"].value) for r in by_part.get(f"g{i}", [])} for i in range(len(sides))]
    values: list[ValueSources] = []
    if functional and value_claims is None:
        heads, mentions, labels = _digested(backend, by_part.get("v", []), "o", object_labels=True)
        values = thinking.claimed_values(heads.values(), mentions, labels)
        known = mentions
    elif functional:
        labels = shown_labels((r["e"].value, r["l"]) for r in by_part.get("l", []))
        values = values_of(backend, s, p, fresh, claims=value_claims, labels=labels)
    if known is None:
        known = _digested(backend, by_part.get("m", []) or [{"claim": claim}], None)[1]
    counted = by_part.get("n", [])
    total = int(counted[0]["n"].value) if counted else 0
    named: list[Overlap] = []
    if total:
        heads, mentions, labels = _digested(backend, by_part.get("o", []), "x", object_labels=False)
        named = thinking.overlaps(heads.values(), mentions, labels)
    return _Read(known.get(claim.value, []), known_predicates, values, named, total)


def _digested(backend: Backend, rows: list[dict], term: str | None, object_labels: bool = False
              ) -> tuple[dict[str, dict], dict[str, list[MentionInfo]], dict[str, Literal]]:
    """Rows ``?claim ?d`` (a claim's digests, ``?d`` absent for a claim without any), with the
    claim's ``term`` (its object or subject), folded: the claims' rows in the store's order, every
    mention of each oldest first (as `reading.mentions`), and the terms' labels the digests hold
    (the object's or the subject's, as ``object_labels`` says). A claim whose digests cannot be
    read, or that has none, is read as `reading.mentions` reads it (the GRaSP graphs)."""
    heads: dict[str, dict] = {}
    found: dict[str, dict[str, MentionInfo]] = {}
    labels: dict[str, Literal] = {}
    for row in rows:
        c = row["claim"].value
        heads.setdefault(c, row)
        if "d" not in row:
            continue
        digest = read_digest(row["d"].value, grasp.perspective_of, c)
        if digest is None:
            continue
        found.setdefault(c, {}).setdefault(digest.mention.mention, digest.mention)
        label = digest.object_label if object_labels else digest.subject_label
        if term is not None and label is not None and isinstance(row[term], NamedNode):
            labels.setdefault(row[term].value, Literal(label))
    mentions = {c: reading.oldest_first(infos.values()) for c, infos in found.items()}
    rest = [NamedNode(c) for c in heads if c not in found]
    if rest:
        wanted = [heads[c.value][term] for c in rest] if term is not None else []
        mentions.update(reading.mentions(backend, rest, labels, wanted))
    return heads, mentions, labels


def values_of(backend: Backend, s: NamedNode, p: NamedNode, fresh=None, claims: list | None = None,
              labels: dict | None = None) -> list[ValueSources]:
    """The values claimed for a subject's predicate, each with the sources asserting it (from
    what the tallies read at the write, ``fresh``, when they read it; ``claims``, the subject's
    claims of the predicate, and ``labels``, their objects', when read already)."""
    if claims is None:
        claims = fresh.claims.get((s.value, p.value)) if fresh is not None else None
    if claims is None:
        claims = backend.select(queries.MATCHING_CLAIMS, {"s": s, "p": p})
    mentions = fresh.mentions_of([r["claim"] for r in claims]) if fresh is not None else None
    if mentions is None:
        # The objects' labels with the mentions (one request to a remote store).
        labels = dict(labels or {})
        mentions = reading.mentions(backend, [r["claim"] for r in claims], labels, (r["o"] for r in claims))
    elif labels is None:
        labels = reading.labels_of(backend, (r["o"] for r in claims))
    return thinking.claimed_values(claims, mentions, labels)


def overlaps_of(backend: Backend, s: NamedNode, p: NamedNode, o: NamedNode,
                rows: list[list] | None = None, read_with: list | None = None) -> tuple[list[Overlap], int]:
    """A few others with the same predicate and object, with their sources, and how many in all
    (``rows``: the answers to OVERLAP_COUNT and OVERLAPPING_CLAIMS, when read already;
    ``read_with``: the rows of OVERLAPPING_WITH_MENTIONS they came from, with their mentions)."""
    bound = {"s": s, "p": p, "o": o}
    counted, claims = rows if rows is not None else (backend.select(queries.OVERLAP_COUNT, bound), None)
    total = int(counted[0]["n"].value) if counted else 0
    if not total:
        return [], 0
    if claims is None:
        claims = backend.select(queries.OVERLAPPING_CLAIMS, bound)
    labels: dict = {}
    if read_with is not None:
        mentions = reading.mentions_read_with(backend, [r["claim"] for r in claims], read_with, labels)
    else:
        mentions = reading.mentions(backend, [r["claim"] for r in claims], labels, (r["x"] for r in claims))
    return thinking.overlaps(claims, mentions, labels), total


def gap_candidates(ontology: Ontology, classes: frozenset[str]) -> list:
    """The predicates the ontology gives an entity of these classes, worth asking about."""
    return ontology.predicates_for(classes, "subject") if classes else []


def gap_read(iri: NamedNode, candidates: list) -> tuple[str, dict]:
    """The read of which of these predicates the entity has (only they, bound: cheap on any brain)."""
    return queries.SUBJECT_PREDICATES, {"e": iri, "p": [grasp.predicate_iri(info.name) for info in candidates]}


def gaps_of(backend: Backend, ontology: Ontology, label: str, iri: NamedNode, classes: frozenset[str]) -> list[Gap]:
    """What the ontology says an entity of these classes can have that the brain does not know."""
    candidates = gap_candidates(ontology, classes)
    if not candidates:
        return []
    known = {local_name(r["p"].value) for r in backend.select(*gap_read(iri, candidates))}
    return thinking.gaps(label, candidates, known)


def trust_in(backend: Backend, ontology: Ontology, source: str) -> Trust:
    """How much the brain trusts a person: `thinking.trust_from_tally` over the source's tally,
    kept as the brain changes when the backend follows its writes (`brain_store.tallies`), else
    read from what the store holds of them."""
    kept = getattr(backend, "watcher", None)
    if kept is not None and hasattr(kept, "trust_tally"):
        tally = kept.trust_tally(source, lambda: trust_tally_of(backend, ontology, source))
    else:
        tally = trust_tally_of(backend, ontology, source)
    return thinking.trust_from_tally(source, tally)


def claim_group(
    backend: Backend, ontology: Ontology, claim: NamedNode, s: NamedNode, p: NamedNode, o: object,
) -> tuple[list[dict], bool]:
    """The claims a source's trust tally takes together with ``claim`` (`thinking.trust_tallies`),
    as rows ``?claim ?s ?p ?o``: itself, or, for a one-valued predicate, every claim of its subject
    with that predicate (``claim`` among them, written or not)."""
    row = {"claim": claim, "s": s, "p": p, "o": o}
    if not ontology.is_functional(local_name(p.value)):
        return [row], False
    rows = backend.select(queries.MATCHING_CLAIMS, {"s": s, "p": p})
    if all(r["claim"] != claim for r in rows):
        rows.append(row)
    return rows, True


# The one-valued predicates' groups `trust_tally_of` reads in one request: a source who said
# thousands of things is read in requests of a bounded size.
GROUPS_A_REQUEST = 64


def trust_tally_of(backend: Backend, ontology: Ontology, source: str) -> thinking.TrustTally:
    """A source's trust tally, read from the store: every group of the claims it mentioned."""
    groups: dict[tuple[str, ...], tuple[list[NamedNode], bool]] = {}
    # A one-valued predicate's group is every claim of its subject with it: read once for each
    # (subject, predicate), and all of them in few requests (each a round trip to a remote store).
    first_of: dict[tuple[str, str], dict] = {}
    for row in backend.select(queries.CLAIMS_TOLD_BY, {"src": grasp.friend_iri(source)}):
        if ontology.is_functional(local_name(row["p"].value)):
            key = (row["s"].value, row["p"].value)
            first_of.setdefault(key, row)
            groups.setdefault(key, ([], True))  # filled below, in the order told
        else:
            groups.setdefault((row["claim"].value,), ([row["claim"]], False))
    heads = list(first_of.items())
    for start in range(0, len(heads), GROUPS_A_REQUEST):
        batch = heads[start:start + GROUPS_A_REQUEST]
        reads = [(queries.MATCHING_CLAIMS, {"s": row["s"], "p": row["p"]}) for _, row in batch]
        for (key, row), rows in zip(batch, select_all(backend, reads)):
            claims = [r["claim"] for r in rows]
            groups[key] = (claims if row["claim"] in claims else [*claims, row["claim"]], True)
    wanted = list({c.value: c for claims, _ in groups.values() for c in claims}.values())
    mentions = reading.mentions(backend, wanted) if wanted else {}
    total = thinking.TrustTally()
    key = thinking.source_key(source)
    for claims, functional in groups.values():
        group = {c.value: mentions.get(c.value, []) for c in claims}
        total = total.plus(thinking.trust_tallies(group, functional).get(key, thinking.TrustTally()))
    return total
