"""Builds brains of N claims shaped like conversations, by bulk import.

Each person has about 50 claims: where they are from and live, what they do, 30 things they like
(from a vocabulary that grows with the brain), whom they know; each claim is said by one to three people (the subject among them), some deny it, some
hedge, and one in a hundred origins is contradicted by someone else (a cardinality conflict). The
quads are the brain's own (`Brain.statement_quads`), written to N-Quads and bulk-loaded.

    python bench/build_brain.py DIR N_CLAIMS
"""

from __future__ import annotations

import random
import sys
import time
from collections.abc import Iterator
from datetime import datetime, timedelta
from pathlib import Path

from pyoxigraph import Quad, RdfFormat, serialize

from brain_store import Certainty, Entity, Perspective, Polarity, Statement, Triple, open_brain
from brain_store.brain import Brain

COUNTRIES = [f"country{i}" for i in range(60)]
CITIES = [f"city{i}" for i in range(200)]
JOBS = [f"job{i}" for i in range(80)]
CLAIMS_PER_PERSON = 50
LIKES_PER_PERSON = 30
# The things people like grow with the brain (15 per person: each is liked by about two people at
# every size), so a question's answer is as long at 1M claims as at 10k and the growth measured
# is the store's, not the answers'.
THINGS_PER_PERSON = 15


def people_for(n_claims: int) -> int:
    return max(2, n_claims // CLAIMS_PER_PERSON)


def things(n_claims: int) -> list[str]:
    return [f"thing{i}" for i in range(max(LIKES_PER_PERSON, people_for(n_claims) * THINGS_PER_PERSON))]
T0 = datetime(2018, 5, 12)


def person(i: int) -> str:
    return f"person{i}"


def conversation_statements(n_claims: int, seed: int = 7) -> Iterator[Statement]:
    """Statements for about ``n_claims`` distinct claims (more statements than claims)."""
    rng = random.Random(seed)
    people = people_for(n_claims)
    liked = things(n_claims)
    made = 0
    chat, turn = 1, 0
    clock = T0
    for i in range(people):
        name = person(i)
        slots = [("be-from", rng.choice(COUNTRIES)), ("live-in", rng.choice(CITIES)), ("work-as", rng.choice(JOBS))]
        slots += [("like", t) for t in rng.sample(liked, LIKES_PER_PERSON)]
        slots += [("know", person(rng.randrange(people))) for _ in range(CLAIMS_PER_PERSON - len(slots))]
        for predicate, obj in slots:
            if made >= n_claims:
                return
            made += 1
            sources = [name] + [person(rng.randrange(people)) for _ in range(rng.choice((0, 0, 1, 2)))]
            for source in sources:
                turn += 1
                if turn > 12:
                    chat, turn = chat + 1, 1
                clock += timedelta(seconds=7)
                perspective = Perspective(
                    certainty=Certainty.PROBABLE if rng.random() < 0.1 else Certainty.CERTAIN,
                    polarity=Polarity.NEGATIVE if rng.random() < 0.05 else Polarity.POSITIVE,
                )
                text = f"{name} {predicate} {obj}"
                yield Statement(Triple(Entity(name, ("person",)), predicate, Entity(obj)), source, chat, turn, clock, text,
                                perspective=perspective)
            if predicate == "be-from" and rng.random() < 0.01:
                made += 1
                turn += 1
                yield Statement(Triple(Entity(name, ("person",)), predicate, Entity(rng.choice(COUNTRIES))),
                                person(rng.randrange(people)), chat, turn, clock, f"{name} is from elsewhere")


def quads_for(brain: Brain, statements) -> Iterator[Quad]:
    """The brain's quads for these statements, each once, as an export holds them.

    Each statement's quads repeat its entities, its speaker, its perspective's attribution and
    its claim (a capture writes them with every mention; the store keeps one): written once, so the
    import figure counts the brain's quads, not the repeats. Those are the only quads two
    statements share (an utterance or a mention is its own)."""
    from brain_store import grasp
    from brain_store.namespaces import CLAIMS_GRAPH, INSTANCES_GRAPH, PERSPECTIVES_GRAPH

    shared_prefix = getattr(grasp, "PERSPECTIVE_PREFIX", None)  # None: a brain of before the compact store
    seen_chats: set[int] = set()
    seen_claims: set[str] = set()
    shared: set[Quad] = set()
    for st in statements:
        if st.chat not in seen_chats:
            seen_chats.add(st.chat)
            yield from grasp.chat_quads(st.chat, st.source, st.time)
        claim, _, quads = brain.statement_quads(st)
        known_claim = claim.value in seen_claims
        seen_claims.add(claim.value)
        for q in quads:
            if q.graph_name in (CLAIMS_GRAPH, claim) and q.predicate != grasp.DENOTED_BY:
                if known_claim:
                    continue
            elif q.graph_name == INSTANCES_GRAPH or (
                    shared_prefix and q.graph_name == PERSPECTIVES_GRAPH and q.subject.value.startswith(shared_prefix)):
                if q in shared:
                    continue
                shared.add(q)
            yield q


def build(location: str, n_claims: int, seed: int = 7) -> dict:
    """Writes the brain at ``location`` (a directory, or ``rdflib:``/``memory:`` kept in the result)."""
    t0 = time.perf_counter()
    brain = open_brain(location)
    nq = Path(location + ".nq") if not location.endswith(":") else Path(f"/tmp/leolani-bench-{n_claims}.nq")
    with nq.open("wb") as out:
        quads = quads_for(brain, conversation_statements(n_claims, seed))
        # In the store's own layout, which a bulk load takes (`OxigraphBackend.stored`).
        stored = getattr(brain.backend, "stored", None)
        serialize(stored(quads) if stored is not None else quads, out, format=RdfFormat.N_QUADS)
    generated = time.perf_counter() - t0
    size = nq.stat().st_size
    t1 = time.perf_counter()
    if hasattr(brain.backend, "bulk_load"):
        brain.backend.bulk_load(str(nq), RdfFormat.N_QUADS)
    else:
        brain.backend.load(nq.read_bytes(), RdfFormat.N_QUADS)
    loaded = time.perf_counter() - t1
    t2 = time.perf_counter()
    if hasattr(brain.backend, "optimize"):
        brain.backend.optimize()
    optimized = time.perf_counter() - t2
    # A bulk load bypasses the counts a brain keeps as it captures (brain_store/tallies.py):
    # counted once here, as a brain that captured claim by claim has them.
    brain.claim_count()
    brain.partner_count()
    quads = brain.backend.count()
    nq.unlink()
    return {"brain": brain, "quads": quads, "generate_s": generated, "load_s": loaded, "optimize_s": optimized,
            "nquads_bytes": size}


if __name__ == "__main__":
    result = build(sys.argv[1], int(sys.argv[2]))
    result["brain"].close()
    print({k: v for k, v in result.items() if k != "brain"})
