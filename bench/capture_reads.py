"""What a capture reads, counted: queries and rows a capture, on a snapshot of a kept brain.

    python bench/capture_reads.py 1000000 /work/bench-brains/s5/brain-1000000 [--thoughts FILE]

Times and machines vary with the load; the number of queries a capture asks and the rows they
give do not. Runs `bench_brain.py`'s 300 captures (the same people, things and seed: half a
many-valued ``like``, half the one-valued ``be-from``) on a fresh snapshot (`bench/snapshot.py`),
counting every ``select`` and ``ask`` the brain's backend answers, by query, and prints them a
capture. ``--thoughts FILE`` writes each capture's thoughts (one line each, the chat's IRI left
out: it is made anew each run), so two trees' thoughts can be compared with ``diff``; ``--tree DIR``
counts another checkout's code (run with that checkout's Python).
"""

from __future__ import annotations

import argparse
import collections
import random
import re
import shutil
import sys
import tempfile
import time
from datetime import datetime, timedelta
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

SAMPLES = 300


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("claims", type=int, help="the kept brain's size, as bench/build_brain.py built it")
    parser.add_argument("brain", help="a brain kept by bench_brain.py --keep (never written: a snapshot is)")
    parser.add_argument("--thoughts", type=Path, help="write each capture's thoughts to this file")
    parser.add_argument("--tree", type=Path, help="count another checkout's brain (its code imported instead of this one's)")
    args = parser.parse_args()
    if args.tree is not None:
        sys.path.insert(0, str(args.tree.resolve()))

    from bench.build_brain import COUNTRIES, people_for, person, things
    from bench.snapshot import snapshot
    from brain_store import Entity, Statement, Triple, open_brain

    work = Path(tempfile.mkdtemp(prefix="capture-reads-"))
    try:
        brain = open_brain(snapshot(args.brain, work / "brain"), create=False)
        backend = brain.backend
        asked: collections.Counter[str] = collections.Counter()
        rows = 0
        select, ask = backend.select, backend.ask

        def counted_select(query, bindings=None):
            nonlocal rows
            asked[_shape(query)] += 1
            found = select(query, bindings)
            rows += len(found)
            return found

        def counted_ask(query, bindings=None):
            asked[_shape(query)] += 1
            return ask(query, bindings)

        backend.select, backend.ask = counted_select, counted_ask
        people, liked = people_for(args.claims), things(args.claims)
        rng = random.Random(11)  # bench_brain.py's
        clock = datetime(2019, 1, 1)
        chat = brain.start_chat("benchmark", clock)
        asked.clear()
        rows = 0
        lines = []
        for i in range(SAMPLES):
            who = person(rng.randrange(people))
            if i % 2:
                triple = Triple(Entity(who, ("person",)), "like", Entity(rng.choice(liked)))
            else:
                triple = Triple(Entity(who, ("person",)), "be-from", Entity(rng.choice(COUNTRIES)))
            st = Statement(triple, person(rng.randrange(people)), chat, i + 1, clock + timedelta(seconds=i), "bench")
            t = brain.capture_statement(st)
            lines.append(re.sub(r"chat[0-9A-Z]{26}", "chat", repr((
                t.claim, t.statement_novelty, t.entity_novelty, t.negation_conflicts, t.cardinality_conflicts,
                t.subject_gaps, t.object_gaps, t.overlaps, t.overlap_count))))
        backend.select, backend.ask = select, ask
        brain.close()
    finally:
        shutil.rmtree(work, ignore_errors=True)
    total = sum(asked.values())
    print(f"{args.claims:,} claims, {SAMPLES} captures: {total / SAMPLES:.2f} queries a capture, "
          f"{rows / SAMPLES:.1f} rows a capture")
    for shape, n in asked.most_common():
        print(f"  {n / SAMPLES:5.2f}  {shape}")
    if args.thoughts is not None:
        args.thoughts.write_text("\n".join(lines) + "\n")


def _shape(query: str) -> str:
    """A query told apart by its text after the prefixes, shortened (the bound values left out)."""
    body = re.sub(r"\s+", " ", query[query.find("SELECT") if "SELECT" in query else query.find("ASK"):])
    body = re.sub(r"VALUES \([^)]*\) \{[^}]*\}", "VALUES …", body)
    return body[:110]


if __name__ == "__main__":
    started = time.perf_counter()
    main()
    print(f"({time.perf_counter() - started:.1f} s)")
