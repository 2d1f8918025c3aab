"""Issue 15's measures: turns per second with 1, 2, 4, 8 concurrent writers on one `oxigraph
serve` and one Virtuoso (with the consistency checker's verdict), and SIGKILL trials on new
embedded brains (unopenable, inconsistent, acknowledged statements lost).

    .venv/bin/python -m bench.bench_reliability [--trials 100] [--turns 10] [--kill-within 4] [--only-kills]
"""

from __future__ import annotations

import argparse
import random
import tempfile
from pathlib import Path

from tests.reliability import kills, load, servers


def scaling(kind: str, turns: int) -> None:
    for writers in (1, 2, 4, 8):
        with tempfile.TemporaryDirectory() as tmp:
            start = servers.start_oxigraph if kind == "oxigraph" else servers.start_virtuoso
            server = start(Path(tmp))
            try:
                elapsed, talks = load.run_writers(server.location, writers, turns)
                problems = load.check(server.location)
                missing = load.missing_statements(server.location, talks)
            finally:
                server.stop()
        total = writers * (turns + 1)  # the arrival and each statement
        print(f"{kind:9} writers={writers} turns={total} {total / elapsed:6.1f} turns/s "
              f"inconsistencies={len(problems)} missing={len(missing)}", flush=True)


def kill_trials(trials: int, within: float) -> None:
    rng = random.Random(2018)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(trials):
            results.append(kills.trial(Path(tmp) / f"brain{i}", within, rng))
    early = sum(r.killed_after < 1.0 for r in results)
    print(f"SIGKILL trials={len(results)} (first second: {early}) "
          f"unopenable={sum(not r.opened for r in results)} inconsistent={sum(bool(r.problems) for r in results)} "
          f"acknowledged={sum(r.acknowledged for r in results)} lost={sum(len(r.lost) for r in results)} "
          f"finished-half-made={sum('finishing' in r.message for r in results)}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--trials", type=int, default=100)
    parser.add_argument("--turns", type=int, default=10)
    parser.add_argument("--kill-within", type=float, default=4.0, help="seconds: each kill lands uniformly in 0..this")
    parser.add_argument("--only-kills", action="store_true")
    args = parser.parse_args()
    if not args.only_kills:
        for kind in ("oxigraph", "virtuoso"):
            scaling(kind, args.turns)
    kill_trials(args.trials, args.kill_within)


if __name__ == "__main__":
    main()
