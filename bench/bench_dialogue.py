"""Turn latency of the dialogue (utterance in, reply out) on brains of N claims, and query cold start.

Every transcript in transcripts/ is replayed on a brain built by `bench/build_brain.py`; each
input line (person line or event) is one turn, timed from the event reaching the controller to
its reply lines (the transcript source, the loop, understanding, brain, thoughts, phrasing). Cold start is the wall time of
``leolani query`` as a fresh process on the 100k brain.

    python bench/bench_dialogue.py [--sizes 10000 100000 1000000] [--runs 5] [--brain 1000000 DIR]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def percentile(values: list[float], p: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100 * (len(ordered) - 1))))]


def turn_latencies(brain, slowest: list | None = None) -> list[float]:
    """Replays every transcript on the brain; returns each turn's latency in seconds (and, into
    ``slowest`` when given, each turn's latency, transcript and event)."""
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

    TranscriptSource.feed = timed
    try:
        for path in sorted((ROOT / "transcripts").glob("*.txt")):
            current[0] = path.name
            run_transcript(read_transcript(path), brain=brain)
    finally:
        TranscriptSource.feed = original
    return timings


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
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--brain", nargs=2, action="append", metavar=("CLAIMS", "PATH"), default=[],
                        help="use a copy of a brain built by bench/build_brain.py instead of building one")
    parser.add_argument("--slowest", type=int, default=5, help="list the N slowest turns")
    args = parser.parse_args()
    from bench.build_brain import build
    from brain_store import open_brain

    with tempfile.TemporaryDirectory() as tmp:
        memory = turn_latencies(open_brain("memory:"))
        print(f"memory brain (empty): {len(memory)} turns, p50 {percentile(memory, 50)*1000:.1f} ms, "
              f"p95 {percentile(memory, 95)*1000:.1f} ms")
        prebuilt = {int(claims): path for claims, path in args.brain}
        for size in sorted(set(args.sizes) | set(prebuilt)):
            location = f"{tmp}/brain{size}"
            if size in prebuilt:
                shutil.copytree(prebuilt[size], location)
                brain = open_brain(location, create=False)
            else:
                brain = build(location, size)["brain"]
            turn_latencies(brain)  # warm: lemminflect tables, grammar, query plans
            slowest: list = []
            timings = turn_latencies(brain, slowest)
            print(f"{size} claims ({brain.backend.count()} quads): {len(timings)} turns, p50 {percentile(timings, 50)*1000:.1f} ms, "
                  f"p95 {percentile(timings, 95)*1000:.1f} ms, max {max(timings)*1000:.1f} ms", flush=True)
            for seconds, transcript, event in sorted(slowest, key=lambda t: -t[0])[:args.slowest]:
                print(f"    {seconds*1000:8.1f} ms  {transcript}: {event}")
            brain.close()
            if size == 100_000:
                starts = cold_start(location, args.runs)
                print(f"cold start of `leolani query` on {size} claims: median {statistics.median(starts):.2f} s, "
                      f"min {min(starts):.2f} s over {args.runs} runs", flush=True)


if __name__ == "__main__":
    main()
