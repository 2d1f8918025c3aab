"""Turn latency of the dialogue (utterance in, reply out) on brains of N claims, and query cold start.

Every transcript in transcripts/ is replayed on a brain built by `bench/build_brain.py`; each
input line (person line or event) is one turn, timed from the event reaching the controller to
its reply lines (understanding, brain, thoughts, phrasing). Cold start is the wall time of
``leolani query`` as a fresh process on the 100k brain.

    python bench/bench_dialogue.py [--sizes 10000 100000 1000000] [--runs 5]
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


def percentile(values: list[float], p: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100 * (len(ordered) - 1))))]


def turn_latencies(brain) -> list[float]:
    """Replays every transcript on the brain; returns each turn's latency in seconds."""
    from leolani_cli.dialogue.controller import Controller
    from leolani_cli.dialogue.replay import run_transcript
    from leolani_cli.dialogue.transcript import read_transcript

    timings: list[float] = []
    original = Controller.handle

    def timed(self, event):
        t0 = time.perf_counter()
        try:
            return original(self, event)
        finally:
            timings.append(time.perf_counter() - t0)

    Controller.handle = timed
    try:
        for path in sorted((ROOT / "transcripts").glob("*.txt")):
            run_transcript(read_transcript(path), brain=brain)
    finally:
        Controller.handle = original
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
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    from bench.build_brain import build
    from brain_store import open_brain

    with tempfile.TemporaryDirectory() as tmp:
        memory = turn_latencies(open_brain("memory:"))
        print(f"memory brain (empty): {len(memory)} turns, p50 {percentile(memory, 50)*1000:.1f} ms, "
              f"p95 {percentile(memory, 95)*1000:.1f} ms")
        for size in args.sizes:
            location = f"{tmp}/brain{size}"
            built = build(location, size)
            brain = built["brain"]
            turn_latencies(brain)  # warm: lemminflect tables, grammar, query plans
            timings = turn_latencies(brain)
            print(f"{size} claims ({built['quads']} quads): {len(timings)} turns, p50 {percentile(timings, 50)*1000:.1f} ms, "
                  f"p95 {percentile(timings, 95)*1000:.1f} ms, max {max(timings)*1000:.1f} ms", flush=True)
            brain.close()
            if size == 100_000:
                starts = cold_start(location, args.runs)
                print(f"cold start of `leolani query` on {size} claims: median {statistics.median(starts):.2f} s, "
                      f"min {min(starts):.2f} s over {args.runs} runs", flush=True)


if __name__ == "__main__":
    main()
