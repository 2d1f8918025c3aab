"""Brain benchmark: capture plus thoughts, question answering, bulk import, disk and memory.

    python bench/bench_brain.py --sizes 10000 100000 1000000 --rdflib-max 10000

Each size runs in its own process (so peak RSS is that size's), builds the brain by bulk import
(`bench/build_brain.py`), then times 300 captures (30 on rdflib, where each takes long) (each followed by its thoughts, as the chat does)
and 300 questions, and prints one JSON line; `--markdown` prints the table for docs/PERFORMANCE.md.
After each timed capture and question, the same work's plain-store floor (`bench/floor.py`: the
same query shapes run by pyoxigraph alone on the same store) is timed, and the tables give each
figure's ratio to it first.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timedelta
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

SAMPLES = 300


def _percentiles(values: list[float]) -> tuple[float, float]:
    ordered = sorted(values)
    p95 = ordered[min(len(ordered) - 1, int(round(0.95 * (len(ordered) - 1))))]
    return statistics.median(ordered), p95


def _du(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file())


def measure(backend: str, n_claims: int, workdir: Path, samples: int = SAMPLES, reuse: str | None = None) -> dict:
    from bench.build_brain import COUNTRIES, build, people_for, person, things
    from bench.floor import Floor, timed
    from brain_store import Entity, Statement, Triple, open_brain, tallies

    location = str(workdir / f"brain-{n_claims}") if backend == "oxigraph" else "rdflib:"
    if reuse:
        # A brain built by an earlier run (--keep), no import figures. Timed in a snapshot
        # (bench/snapshot.py): hard links to the same files, so warm in the page cache as the
        # original is, and the original does not gain the timed captures.
        from bench.snapshot import snapshot

        location = snapshot(reuse, workdir / f"snapshot-{n_claims}-{time.time_ns()}")
        brain = open_brain(location, create=False)
        built = {"brain": brain, "quads": brain.backend.count(), "load_s": None, "optimize_s": None}
    else:
        built = build(location, n_claims)
    brain = built["brain"]
    people = people_for(n_claims)
    liked = things(n_claims)
    rng = random.Random(11)
    clock = datetime(2019, 1, 1)
    chat = brain.start_chat("benchmark", clock)
    # The plain-store floor on the same store, one sample after each of the product's (oxigraph only).
    floor = Floor(brain.backend.store, people, len(liked), folded=brain.backend.folded) if hasattr(brain.backend, "store") else None
    floor_capture_ms: list[float] = []
    floor_by_kind: dict[str, list[float]] = {"s_p": [], "s": [], "p_o": []}
    capture_ms = []
    for i in range(samples):
        who = person(rng.randrange(people))
        if i % 2:
            triple = Triple(Entity(who, ("person",)), "like", Entity(rng.choice(liked)))  # often known
        else:
            triple = Triple(Entity(who, ("person",)), "be-from", Entity(rng.choice(COUNTRIES)))  # conflicts
        st = Statement(triple, person(rng.randrange(people)), chat, i + 1, clock + timedelta(seconds=i), "bench")
        t = time.perf_counter()
        brain.capture_statement(st)
        capture_ms.append((time.perf_counter() - t) * 1000)
        if floor is not None:
            floor_capture_ms.append(timed(floor.capture) * 1000)
    question_ms = []
    # Three kinds of question, in turn: where is X from (one claim), what do you know about X
    # (all of a person's ~50 claims) and who likes T (a thing's few claims).
    kinds = {
        "s_p": lambda: brain.answer(person(rng.randrange(people)), "be-from", None),
        "s": lambda: brain.answer(person(rng.randrange(people)), None, None),
        "p_o": lambda: brain.answer(None, "like", rng.choice(liked)),
    }
    by_kind: dict[str, list[float]] = {k: [] for k in kinds}
    for i in range(samples):
        kind = list(kinds)[i % 3]
        t = time.perf_counter()
        kinds[kind]()
        elapsed = (time.perf_counter() - t) * 1000
        question_ms.append(elapsed)
        by_kind[kind].append(elapsed)
        if floor is not None:
            floor_by_kind[kind].append(timed(lambda: floor.question(kind)) * 1000)
    cap50, cap95 = _percentiles(capture_ms)
    q50, q95 = _percentiles(question_ms)
    brain.close()
    if backend == "oxigraph":
        # The floor's captures wrote the store behind the brain's back: its kept counts no
        # longer hold, so they are counted again when the brain is next opened.
        (Path(location) / tallies.FILE).unlink(missing_ok=True)
    disk = _du(Path(location)) if backend == "oxigraph" else None
    if reuse:
        shutil.rmtree(location, ignore_errors=True)
    floors = {}
    if floor is not None:
        floor_q = [v for values in floor_by_kind.values() for v in values]
        floors = {
            "floor_capture_p50_p95_ms": [round(v, 3) for v in _percentiles(floor_capture_ms)],
            "floor_question_p50_p95_ms": [round(v, 3) for v in _percentiles(floor_q)],
            **{f"floor_question_{k}_p50_p95_ms": [round(v, 3) for v in _percentiles(ms)] for k, ms in floor_by_kind.items()},
        }
    return {
        **floors,
        "load_average": [round(x, 2) for x in os.getloadavg()],
        "backend": backend,
        "samples": samples,
        "claims": n_claims,
        "quads": built["quads"],
        "capture_p50_ms": round(cap50, 3),
        "capture_p95_ms": round(cap95, 3),
        "question_p50_ms": round(q50, 3),
        "question_p95_ms": round(q95, 3),
        **{f"question_{k}_p50_p95_ms": [round(v, 3) for v in _percentiles(ms)] for k, ms in by_kind.items()},
        "import_quads_per_s": round(built["quads"] / built["load_s"]) if built["load_s"] else None,
        "import_s": round(built["load_s"], 1) if built["load_s"] else None,
        "optimize_s": round(built["optimize_s"], 1) if built["optimize_s"] is not None else None,
        "disk_mb": round(disk / 1e6, 1) if disk is not None else None,
        "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024),
    }


def _cell(value) -> str:
    return "–" if value is None else f"{value:,}"


def _ratio(value: float, floor: float) -> str:
    return f"{value / floor:.1f}x" if floor else "–"


def markdown(rows: list[dict]) -> str:
    """The tables for docs/PERFORMANCE.md: ratios to the floor first, then absolute times."""
    lines = ["| backend | claims | capture+thoughts p95 / floor | question p95 / floor | capture+thoughts p50 / p95 (ms) | floor (ms) | question p50 / p95 (ms) | floor (ms) | load |",
             "|" + "---|" * 9]
    for r in rows:
        fc = r.get("floor_capture_p50_p95_ms", [0, 0])
        fq = r.get("floor_question_p50_p95_ms", [0, 0])
        lines.append(
            f"| {r['backend']} | {r['claims']:,} | {_ratio(r['capture_p95_ms'], fc[1])} | {_ratio(r['question_p95_ms'], fq[1])} | "
            f"{r['capture_p50_ms']} / {r['capture_p95_ms']} | {fc[0]} / {fc[1]} | {r['question_p50_ms']} / {r['question_p95_ms']} | "
            f"{fq[0]} / {fq[1]} | {' '.join(str(x) for x in r.get('load_average', []))} |")
    lines += ["", "| backend | claims | quads | bulk import (quads/s) | compaction (s) | disk (MB) | peak RSS (MB) |", "|" + "---|" * 7]
    for r in rows:
        lines.append(f"| {r['backend']} | {r['claims']:,} | {r['quads']:,} | {_cell(r['import_quads_per_s'])} | "
                     f"{_cell(r.get('optimize_s'))} | {r['disk_mb'] or '–'} | {r['peak_rss_mb']:,} |")
    lines += ["", "| backend | claims | where is X from p95 / floor (p50 / p95 ms; floor) | what do you know about X | who likes T |",
              "|---|---|---|---|---|"]
    for r in rows:
        cells = []
        for k in ("s_p", "s", "p_o"):
            p50, p95 = r[f"question_{k}_p50_p95_ms"]
            f50, f95 = r.get(f"floor_question_{k}_p50_p95_ms", [0, 0])
            cells.append(f"{_ratio(p95, f95)} ({p50} / {p95}; {f50} / {f95})")
        lines.append(f"| {r['backend']} | {r['claims']:,} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    parser.add_argument("--rdflib-max", type=int, default=10_000, help="largest size to also run on rdflib's Memory store")
    parser.add_argument("--rdflib-samples", type=int, default=30, help="captures and questions timed on rdflib (each is slow)")
    parser.add_argument("--samples", type=int, default=SAMPLES, help=argparse.SUPPRESS)
    parser.add_argument("--one", nargs=2, metavar=("BACKEND", "CLAIMS"), help=argparse.SUPPRESS)
    parser.add_argument("--workdir", default=None)
    parser.add_argument("--markdown", action="store_true")
    parser.add_argument("--keep", metavar="DIR", help="build the embedded brains in DIR and keep them (for bench_dialogue.py --brain)")
    parser.add_argument("--reuse", nargs=2, action="append", metavar=("CLAIMS", "DIR"), default=[],
                        help="time captures and questions on a snapshot of a brain kept by --keep, instead of building one")
    parser.add_argument("--reuse-one", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        workdir = Path(args.workdir)
        print(json.dumps(measure(args.one[0], int(args.one[1]), workdir, args.samples, args.reuse_one)), flush=True)
        return
    rows = []
    workdir = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="leolani-bench-"))
    workdir.mkdir(parents=True, exist_ok=True)
    try:
        for size in args.sizes:
            for backend in ("oxigraph", "rdflib"):
                if backend == "rdflib" and size > args.rdflib_max:
                    continue
                samples = args.rdflib_samples if backend == "rdflib" else SAMPLES
                reuse = dict((int(c), d) for c, d in args.reuse).get(size) if backend == "oxigraph" else None
                command = [sys.executable, __file__, "--one", backend, str(size), "--workdir", str(workdir), "--samples", str(samples)]
                if reuse:
                    command += ["--reuse-one", reuse]
                out = subprocess.run(command, capture_output=True, text=True, check=True)
                row = json.loads(out.stdout.strip().splitlines()[-1])
                rows.append(row)
                print(json.dumps(row), flush=True)
                if backend == "oxigraph" and not args.keep:
                    shutil.rmtree(workdir / f"brain-{size}", ignore_errors=True)
    finally:
        if not args.keep:
            shutil.rmtree(workdir, ignore_errors=True)
    if args.markdown:
        print(markdown(rows))


if __name__ == "__main__":
    main()
