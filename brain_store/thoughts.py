"""The thoughts after a capture: reads what the rules of `brain_store.thinking` need, and applies them.

Each thought costs a few small, bound queries, so a capture's thoughts cost the same on a brain of
ten claims as of a million: the claim's mentions, the values of a one-valued predicate, how many
others share the predicate and object (and a few of them), and the gaps worth asking about.
"""

from __future__ import annotations

from collections.abc import Mapping

from pyoxigraph import NamedNode

from brain_store import grasp, queries, reading, thinking
from brain_store.backends import Backend
from brain_store.model import EntityNovelty, Gap, Overlap, Perspective, Thoughts, Triple, Trust, ValueSources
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
    fresh = getattr(getattr(backend, "watcher", None), "fresh", None)  # read by the tallies at the write
    known = fresh.mentions_of([claim]) if fresh is not None else None
    claim_mentions = known if known is not None else reading.mentions(backend, [claim])
    earlier = thinking.earlier_mentions(claim_mentions.get(claim.value, []), mention.value)
    s = grasp.entity_iri(triple.subject.label)
    o = grasp.entity_iri(triple.object.label)
    p = grasp.predicate_iri(triple.predicate)
    functional = ontology.is_functional(local_name(p.value))
    values = values_of(backend, s, p, fresh) if functional else []
    named, overlap_count = overlaps_of(backend, s, p, o)
    return Thoughts(
        claim=claim.value,
        statement_novelty=earlier,
        entity_novelty=novelty,
        negation_conflicts=thinking.negation_conflicts(earlier, perspective.polarity),
        cardinality_conflicts=thinking.cardinality_conflicts(values, functional),
        subject_gaps=tuple(gaps_of(backend, ontology, triple.subject.label, s, reading.classes(ontology, types[s]))),
        object_gaps=tuple(gaps_of(backend, ontology, triple.object.label, o, reading.classes(ontology, types[o]))),
        overlaps=tuple(named),
        overlap_count=overlap_count,
        trust_of=lambda: trust_in(backend, ontology, source),
    )


def values_of(backend: Backend, s: NamedNode, p: NamedNode, fresh=None) -> list[ValueSources]:
    """The values claimed for a subject's predicate, each with the sources asserting it (from
    what the tallies read at the write, ``fresh``, when they read it)."""
    claims = fresh.claims.get((s.value, p.value)) if fresh is not None else None
    if claims is None:
        claims = backend.select(queries.MATCHING_CLAIMS, {"s": s, "p": p})
    labels = reading.labels_of(backend, (r["o"] for r in claims))
    mentions = fresh.mentions_of([r["claim"] for r in claims]) if fresh is not None else None
    if mentions is None:
        mentions = reading.mentions(backend, [r["claim"] for r in claims], labels)
    return thinking.claimed_values(claims, mentions, labels)


def overlaps_of(backend: Backend, s: NamedNode, p: NamedNode, o: NamedNode) -> tuple[list[Overlap], int]:
    """A few others with the same predicate and object, with their sources, and how many in all."""
    bound = {"s": s, "p": p, "o": o}
    rows = backend.select(queries.OVERLAP_COUNT, bound)
    total = int(rows[0]["n"].value) if rows else 0
    if not total:
        return [], 0
    claims = backend.select(queries.OVERLAPPING_CLAIMS, bound)
    labels = reading.labels_of(backend, (r["x"] for r in claims))
    mentions = reading.mentions(backend, [r["claim"] for r in claims], labels)
    return thinking.overlaps(claims, mentions, labels), total


def gaps_of(backend: Backend, ontology: Ontology, label: str, iri: NamedNode, classes: frozenset[str]) -> list[Gap]:
    """What the ontology says an entity of these classes can have that the brain does not know."""
    if not classes:
        return []
    candidates = ontology.predicates_for(classes, "subject")
    if not candidates:
        return []
    # Only the predicates worth asking about are looked up, each bound: cheap on any brain.
    bound = {"e": iri, "p": [grasp.predicate_iri(info.name) for info in candidates]}
    known = {local_name(r["p"].value) for r in backend.select(queries.SUBJECT_PREDICATES, bound)}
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


def trust_tally_of(backend: Backend, ontology: Ontology, source: str) -> thinking.TrustTally:
    """A source's trust tally, read from the store: every group of the claims it mentioned."""
    groups: dict[tuple[str, ...], tuple[list[NamedNode], bool]] = {}
    for row in backend.select(queries.CLAIMS_TOLD_BY, {"src": grasp.friend_iri(source)}):
        rows, functional = claim_group(backend, ontology, row["claim"], row["s"], row["p"], row["o"])
        key = (row["s"].value, row["p"].value) if functional else (row["claim"].value,)
        groups.setdefault(key, ([r["claim"] for r in rows], functional))
    wanted = list({c.value: c for claims, _ in groups.values() for c in claims}.values())
    mentions = reading.mentions(backend, wanted) if wanted else {}
    total = thinking.TrustTally()
    key = thinking.source_key(source)
    for claims, functional in groups.values():
        group = {c.value: mentions.get(c.value, []) for c in claims}
        total = total.plus(thinking.trust_tallies(group, functional).get(key, thinking.TrustTally()))
    return total
