"""Questions that name an object in fewer words than she was told, or by its kind, or name no
object at all, on a kept brain (issue 16, point 3: "Who likes cats?" when she knows of tabby cats,
not of cats; "Who works?").

On a snapshot of a brain `bench_brain.py --keep` built, people first tell her what they like,
in the words of WordNet's nouns ("tabby cat", "old grand piano", "parrots": 2,000 claims, the
same every run), then each question is asked ``--runs`` times; its median, its queries and the
rows they read are printed. The brain's own claims are the benchmark mix ("thing123"), so its
1M claims of ``like`` are what the old reading went through.

    python bench/bench_open_questions.py --brain /work/bench-brains/s7/brain-1000000 --runs 5
"""

from __future__ import annotations

import argparse
import sys
import random
import statistics
import tempfile
import time
from datetime import datetime, timedelta
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from brain_store import Entity, Perspective, Statement, Triple, open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
from leolani_cli.lexicon.kinds import member_lemmas

from bench.snapshot import snapshot

QUESTIONS = ["Who likes cats?", "Who likes birds?", "Who likes dogs?", "Who likes animals?", "Who likes pianos?",
             "Who likes old pianos?", "Who likes fruit?", "Who likes zebras?", "Who likes musical instruments?",
             "Who likes vehicles?",
             # naming neither subject nor object: a bounded read of the predicate's claims
             "Who works?", "Who knows someone?", "Who likes something?", "Does anyone know person7?"]
KINDS = ["animal", "fruit", "musical instrument", "vehicle", "food"]
ADJECTIVES = ["old", "small", "red", "new", "big"]


def told(n: int, seed: int = 16) -> list[Statement]:
    """``n`` claims of people liking nouns of a few kinds, some with an adjective before them."""
    rng = random.Random(seed)
    nouns = sorted({lemma for kind in KINDS for lemma in member_lemmas(kind) if lemma.isascii()})
    t0 = datetime(2018, 6, 4, 9)
    out = []
    for i in range(n):
        noun = rng.choice(nouns)
        obj = f"{rng.choice(ADJECTIVES)} {noun}" if rng.random() < 0.3 else noun
        who = f"teller{i % 500}"
        out.append(Statement(Triple(Entity(who, ("person",)), "like", Entity(obj)), who, 90_000 + i // 10, i % 10 + 1,
                             t0 + timedelta(seconds=i), f"{who} likes {obj}", perspective=Perspective()))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--brain", required=True, help="a brain kept by bench_brain.py --keep")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--told", type=int, default=2000)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="leolani-open-", dir=Path(args.brain).parent) as tmp:
        brain = open_brain(snapshot(args.brain, Path(tmp) / "brain"), create=False)
        if not brain.kinds_indexed():
            # a brain kept before the kind index: what `leolani brain check --repair` does
            start = time.perf_counter()
            written = brain.repair_kinds()
            print(f"kind index written for the kept brain: {written} entries, {time.perf_counter() - start:.1f} s")
        brain.capture_statements(told(args.told))
        stats = {"q": 0, "rows": 0}
        select = brain.backend.select

        def counted(query, bindings=None):
            rows = select(query, bindings)
            stats["q"] += 1
            stats["rows"] += len(rows)
            return rows

        brain.backend.select = counted
        controller = Controller(brain, WallClock())
        controller.handle(FaceAppears("person1", "person1", time=datetime(2018, 6, 4, 9)))
        print(f"load {open('/proc/loadavg').read().split()[:3]}")
        print(f"| question | median ms (of {args.runs}) | queries | rows | answer |")
        print("|---|---|---|---|---|")
        for question in QUESTIONS:
            times = []
            for _ in range(args.runs):
                stats.update(q=0, rows=0)
                start = time.perf_counter()
                said = controller.handle(Utterance(question, "person1"))
                times.append((time.perf_counter() - start) * 1000)
            text = " ".join(a.text for a in said if isinstance(a, Say))
            print(f"| {question} | {statistics.median(times):.1f} | {stats['q']} | {stats['rows']} | {text[:70]} |")
        brain.close()


if __name__ == "__main__":
    main()
