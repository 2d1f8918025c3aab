"""Turn latency of the dialogue (utterance in, reply out) on brains of N claims, and query cold start.

Every transcript in transcripts/ is replayed on a brain built by `bench/build_brain.py`; each
input line (person line or event) is one turn, timed from the event reaching the controller to
its reply lines (the transcript source, the loop, understanding, brain, thoughts, phrasing). Cold start is the wall time of
``leolani query`` as a fresh process on the 100k brain.

    python bench/bench_dialogue.py [--sizes 10000 100000 1000000] [--rounds 3] [--brain 1000000 DIR [--in-place]]

Each brain is replayed once to warm it, then --rounds times; after every turn one turn of the
plain-store floor (`bench/floor.py`: the same query shapes with pyoxigraph alone, on the same
store) is timed, so each figure is printed with its ratio to the floor measured beside it.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


# The answers that read the whole brain before issue 16: how they cost now.
WATCHED = ["Who have you talked to?", "How many things do you know?", "Do you believe"]


def percentile(values: list[float], p: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100 * (len(ordered) - 1))))]


EXTRA: list[Path] = []  # --transcripts: more transcripts replayed after the goldens (each round)


def turn_latencies(brain, slowest: list | None = None, floor=None, floor_times: list | None = None) -> list[float]:
    """Replays every transcript on the brain; returns each turn's latency in seconds (and, into
    ``slowest`` when given, each turn's latency, transcript and event). With a `bench.floor.Floor`,
    each turn is followed by one floor turn on the same store, timed into ``floor_times``."""
    from leolani_cli.dialogue.replay import run_transcript
    from leolani_cli.dialogue.transcript import read_transcript
    from leolani_cli.dialogue.transcript_source import TranscriptSource

    timings: list[float] = []
    # A turn is one input line: its events through the loop (an implied arrival included).
    original = TranscriptSource.feed

    current = [""]

    def timed(self, line):
        if not self.is_input(line):
            return original(self, line)
        t0 = time.perf_counter()
        try:
            return original(self, line)
        finally:
            timings.append(time.perf_counter() - t0)
            if slowest is not None:
                slowest.append((timings[-1], current[0], line))
            if floor is not None:
                floor_times.append(timed_call(floor.turn))

    TranscriptSource.feed = timed
    try:
        for path in sorted((ROOT / "transcripts").glob("*.txt")) + [p for d in EXTRA for p in sorted(d.glob("*.txt"))]:
            current[0] = path.name
            run_transcript(read_transcript(path), brain=brain)
    finally:
        TranscriptSource.feed = original
    return timings


def timed_call(action) -> float:
    t0 = time.perf_counter()
    action()
    return time.perf_counter() - t0


def summary(timings: list[float], floor: list[float]) -> dict:
    """p50, p95 and max of the turns (ms), the floor's p50 and p95, and the p95 ratio."""
    out = {"turns": len(timings), "p50": percentile(timings, 50) * 1000, "p95": percentile(timings, 95) * 1000,
           "max": max(timings) * 1000}
    if floor:
        out |= {"floor_p50": percentile(floor, 50) * 1000, "floor_p95": percentile(floor, 95) * 1000}
        out["ratio_p95"] = out["p95"] / out["floor_p95"]
        out["ratio_p50"] = out["p50"] / out["floor_p50"]
    return out


def describe(s: dict) -> str:
    text = f"p50 {s['p50']:.1f} ms, p95 {s['p95']:.1f} ms, max {s['max']:.1f} ms"
    if "floor_p95" in s:
        text = (f"p95 {s['ratio_p95']:.1f}x floor, p50 {s['ratio_p50']:.1f}x floor; " + text
                + f"; floor p50 {s['floor_p50']:.2f} ms, p95 {s['floor_p95']:.2f} ms")
    return text


def cold_start(location: str, runs: int) -> list[float]:
    leolani = str(Path(sys.executable).with_name("leolani"))
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run([leolani, "query", "where is person1 from", "--brain", location], capture_output=True, check=False)
        times.append(time.perf_counter() - t0)
    return times


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", type=int, nargs="*", default=[10_000, 100_000])
    parser.add_argument("--runs", type=int, default=5, help="cold starts timed at 100k")
    parser.add_argument("--rounds", type=int, default=3,
                        help="timed replays of all transcripts per brain (after one warm-up); figures are their medians")
    parser.add_argument("--brain", nargs=2, action="append", metavar=("CLAIMS", "PATH"), default=[],
                        help="use a snapshot (bench/snapshot.py) of a brain built by bench/build_brain.py instead of building one")
    parser.add_argument("--in-place", action="store_true",
                        help="time the --brain brains where they lie (they gain the transcripts' captures) instead of copies")
    parser.add_argument("--slowest", type=int, default=5, help="list the N slowest turns")
    parser.add_argument("--over", type=float, default=50.0, help="list every turn slower than this (ms)")
    parser.add_argument("--watch", action="append", default=[],
                        help="report the turns whose text starts with this (repeatable; default: the answers issue 16 bounds)")
    parser.add_argument("--transcripts", action="append", default=[], type=Path, metavar="DIR",
                        help="also replay the transcripts in DIR (e.g. bench/transcripts: questions in the benchmark brain's words)")
    args = parser.parse_args()
    EXTRA.extend(args.transcripts)
    from bench.build_brain import people_for, things
    from bench.build_brain import build
    from bench.floor import Floor, load
    from bench.snapshot import snapshot
    from brain_store import open_brain

    print(f"load average at start: {load()}", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        memory = turn_latencies(open_brain("memory:"))
        rounds = [summary(turn_latencies(open_brain("memory:")), []) for _ in range(args.rounds)]
        print(f"memory brain (empty): {len(memory)} turns; median of {args.rounds} rounds: "
              f"p50 {statistics.median(r['p50'] for r in rounds):.1f} ms, p95 {statistics.median(r['p95'] for r in rounds):.1f} ms",
              flush=True)
        prebuilt = {int(claims): path for claims, path in args.brain}
        for size in sorted(set(args.sizes) | set(prebuilt)):
            location = f"{tmp}/brain{size}"
            if size in prebuilt and args.in_place:
                location = prebuilt[size]
                brain = open_brain(location, create=False)
            elif size in prebuilt:
                snapshot(prebuilt[size], location)  # hard links: fresh for each run, the original untouched
                brain = open_brain(location, create=False)
            else:
                brain = build(location, size)["brain"]
            floor = Floor(brain.backend.store, people_for(size), len(things(size)), folded=brain.backend.folded)
            turn_latencies(brain, floor=floor, floor_times=[])  # warm: lemminflect tables, grammar, query plans
            results, over, every_turn = [], [], []
            print(f"{size} claims ({brain.backend.count()} quads), load {load()}:", flush=True)
            for number in range(args.rounds):
                slowest: list = []
                floor_times: list = []
                timings = turn_latencies(brain, slowest, floor, floor_times)
                results.append(summary(timings, floor_times))
                print(f"  round {number + 1}: {len(timings)} turns, {describe(results[-1])} (load {load()})", flush=True)
                over += [t for t in slowest if t[0] * 1000 > args.over]
                every_turn += slowest
                if number == args.rounds - 1:
                    for seconds, transcript, event in sorted(slowest, key=lambda t: -t[0])[:args.slowest]:
                        print(f"    {seconds*1000:8.1f} ms  {transcript}: {event}")
            watched: dict[str, list[float]] = {}
            for seconds, transcript, event in every_turn:
                text = getattr(event, "text", "")
                for start in args.watch or WATCHED:
                    if text.startswith(start):
                        watched.setdefault(start, []).append(seconds * 1000)
            for start, values in watched.items():
                print(f"  {start!r}: {len(values)} turns, median {statistics.median(values):.1f} ms, max {max(values):.1f} ms")
            median = {k: statistics.median(r[k] for r in results) for k in results[0]}
            print(f"  median of {args.rounds} rounds: {describe(median)}", flush=True)
            print(f"  turns over {args.over:.0f} ms in all rounds: {len(over)}", flush=True)
            for seconds, transcript, event in sorted(over, key=lambda t: -t[0])[:10]:
                print(f"    {seconds*1000:8.1f} ms  {transcript}: {event}")
            # The floor holds the store too: released with the brain, so that nothing writes into
            # the directory while it is removed (RocksDB's threads run until the store is freed).
            del floor
            brain.close()
            if size == 100_000:
                starts = cold_start(location, args.runs)
                print(f"cold start of `leolani query` on {size} claims: median {statistics.median(starts):.2f} s, "
                      f"min {min(starts):.2f} s over {args.runs} runs", flush=True)
    print(f"load average at end: {load()}", flush=True)


if __name__ == "__main__":
    main()
