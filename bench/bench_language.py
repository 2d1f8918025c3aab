"""Speed of the language layer: grammar load, parse (utterances/s) and NLG (sentences/s).

NLG is `Speech`, the one English generator: claims relative to the listener, with their source.

Run: .venv/bin/python bench/bench_language.py [--runs 5]
Reads the lab's gold utterances from ../shared/benchmarks/cltl-nlu (or $LEOLANI_SHARED).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def _utterances() -> list[str]:
    shared = Path(os.environ.get("LEOLANI_SHARED", REPO / ".." / "shared"))
    files = sorted((shared / "benchmarks" / "cltl-nlu").glob("*.txt"))
    if not files:
        raise SystemExit(f"no gold files under {shared}")
    return [line.split(":")[0].strip() for f in files for line in f.read_text().splitlines() if ":" in line]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--rounds", type=int, default=20, help="passes over the gold utterances per run")
    args = parser.parse_args()

    from leolani_cli.dialogue.language import NO_OBJECT, Speech
    from leolani_cli.language import Context
    from leolani_cli.language import morphology
    from leolani_cli.language.grammar import load_grammar
    from leolani_cli.language.understanding import understand

    loads = []
    for _ in range(args.runs):
        load_grammar.cache_clear()
        start = time.perf_counter()
        load_grammar()
        loads.append(time.perf_counter() - start)
    start = time.perf_counter()
    morphology.lemmas("warmup")
    lemminflect_load = time.perf_counter() - start

    utterances = _utterances()
    context = Context()
    for text in utterances:  # warm caches the way a running robot has them
        understand(text, context)
    parse_rates = []
    for _ in range(args.runs):
        start = time.perf_counter()
        for _ in range(args.rounds):
            for text in utterances:
                understand(text, context)
        parse_rates.append(args.rounds * len(utterances) / (time.perf_counter() - start))

    morphology.lemmas.cache_clear()
    morphology.verb_lemma.cache_clear()
    start = time.perf_counter()
    for text in utterances:
        understand(text, context)
    cold_rate = len(utterances) / (time.perf_counter() - start)

    speech = Speech(seed=0)
    kinds = {"rabbit", "cat", "owl"}
    names = {"bram", "lenka", "selene", "the-netherlands", "new york"}
    claims = [("bram", "like", "rabbit"), ("lenka", "be-from", "the-netherlands"), ("rabbit", "bite", NO_OBJECT),
              ("leolani", "see", "owl"), ("lenka's sister", "favorite-color", "blue"), ("selene", "live-in", "new york")]
    speakers = ["lenka", "bram", "selene"]
    nlg_rates = []
    for _ in range(args.runs):
        count = 0
        start = time.perf_counter()
        for _ in range(200):
            for speaker in speakers:
                for s, p, o in claims:
                    text = speech.claim(s, p, o, listener=speaker, kind=kinds.__contains__, proper=names.__contains__)
                    speech.say("answer_said", claim=text, source="Lenka")
                    count += 1
        nlg_rates.append(count / (time.perf_counter() - start))

    print(f"utterances: {len(utterances)} gold utterances x {args.rounds} rounds, {args.runs} runs")
    print(f"grammar load (median): {statistics.median(loads) * 1000:.1f} ms")
    print(f"lemminflect tables, first lookup: {lemminflect_load * 1000:.0f} ms")
    print(f"parse, warm caches (median): {statistics.median(parse_rates):,.0f} utterances/s")
    print(f"parse, cold morphology cache, one pass: {cold_rate:,.0f} utterances/s")
    print(f"NLG (median): {statistics.median(nlg_rates):,.0f} sentences/s")


if __name__ == "__main__":
    main()
