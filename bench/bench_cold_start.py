"""Cold start of ``leolani query``: the wall time of one question in a fresh process.

Each run starts the installed ``leolani`` command anew (interpreter, imports, grammar, brain,
answer) and is timed from launch to exit; the questions take turns so that a change in the
machine's load falls on all of them alike. One untimed run per question first puts the brain's
files in the page cache, as they are on a machine that has used its brain before.

Two rounds: Python as this environment runs it, and with the bytecode of every module cached (in
a temporary PYTHONPYCACHEPREFIX, written by the untimed runs), as an installed package has it.
With PYTHONDONTWRITEBYTECODE set, as on the development machine, the first round compiles the
project's modules from source on every start.

    python bench/bench_cold_start.py --brain PATH [--runs 7] [--question "who likes thing5" ...] [--against TREE]
    python bench/bench_cold_start.py [--claims 100000]   # builds a brain with bench/build_brain.py

Questions do not change what the brain holds. Every run must succeed and print what the first
run printed.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

QUESTIONS = ["who likes thing5", "where is person3 from"]


def command_for(tree: str | None) -> list[str]:
    """How to start ``leolani``: the installed command, or the project at ``tree`` (another
    checkout, e.g. the code before a change) run by this Python with ``tree`` first on its path."""
    if tree is None:
        return [str(Path(sys.executable).with_name("leolani"))]
    code = f"import sys; sys.path.insert(0, {str(Path(tree).resolve())!r}); sys.argv[0] = 'leolani'; from leolani_cli.app import main; main()"
    return [sys.executable, "-c", code]


def time_query(leolani: list[str] | str, question: str, brain: str, env: dict[str, str]) -> tuple[float, str]:
    """Runs one ``leolani query`` in a new process; returns its wall time and its output."""
    command = [leolani] if isinstance(leolani, str) else leolani
    used = _children_cpu()
    start = time.perf_counter()
    done = subprocess.run(command + ["query", question, "--brain", brain], capture_output=True, text=True, check=False,
                          env=env)
    elapsed = time.perf_counter() - start
    LAST_CPU[0] = _children_cpu() - used
    if done.returncode != 0:
        raise SystemExit(f"leolani query {question!r} failed ({done.returncode}): {done.stderr.strip()}")
    return elapsed, done.stdout


# The CPU time (user and system) of the last run: what a start costs whatever else the machine
# runs, beside the wall time a person waits (which a busy machine stretches).
LAST_CPU = [0.0]
CPU: dict[str, list[float]] = {}


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def cold_starts(brain: str, questions: list[str], runs: int, env: dict[str, str],
                trees: list[str | None] = [None]) -> dict[str, list[float]]:
    """The wall times of ``runs`` fresh runs of each question (by each tree, in turns, keyed
    ``TREE: QUESTION`` when there are several), after one untimed run each."""
    commands = {tree: command_for(tree) for tree in trees}
    key = (lambda tree, q: q) if len(trees) == 1 else (lambda tree, q: f"{tree or 'this tree'}: {q}")
    expected = {(t, q): time_query(c, q, brain, env)[1] for t, c in commands.items() for q in questions}
    times: dict[str, list[float]] = {key(t, q): [] for t in trees for q in questions}
    CPU.clear()
    for _ in range(runs):
        for question in questions:
            for tree, command in commands.items():
                elapsed, output = time_query(command, question, brain, env)
                if output != expected[tree, question]:
                    raise SystemExit(f"leolani query {question!r} answered differently between runs")
                times[key(tree, question)].append(elapsed)
                CPU.setdefault(key(tree, question), []).append(LAST_CPU[0])
    return times


def report(title: str, times: dict[str, list[float]], trees: list[str | None] = [None]) -> None:
    print(f"{title} (load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}):")
    for question, values in times.items():
        print(f"  {question!r}: median {statistics.median(values):.3f} s, min {min(values):.3f} s over {len(values)} runs")
    for tree in trees:
        prefix = f"{tree or 'this tree'}: "
        every = [t for k, values in times.items() if len(trees) == 1 or k.startswith(prefix) for t in values]
        label = "all" if len(trees) == 1 else f"all, {tree or 'this tree'}"
        cpu = [t for k, values in CPU.items() if len(trees) == 1 or k.startswith(prefix) for t in values]
        print(f"  {label}: median {statistics.median(every):.3f} s, min {min(every):.3f} s over {len(every)} runs"
              f" (CPU median {statistics.median(cpu):.3f} s, min {min(cpu):.3f} s)", flush=True)


def measure(brain: str, questions: list[str], runs: int, trees: list[str | None] = [None]) -> None:
    print(f"{os.cpu_count()} cores, Python {sys.version.split()[0]}, "
          f"PYTHONDONTWRITEBYTECODE={os.environ.get('PYTHONDONTWRITEBYTECODE', '')!r}")
    report("as this environment runs Python", cold_starts(brain, questions, runs, dict(os.environ), trees), trees)
    with tempfile.TemporaryDirectory() as cache:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = cache
        report("with bytecode cached", cold_starts(brain, questions, runs, env, trees), trees)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--brain", help="an existing brain directory (or URL); without it one is built")
    parser.add_argument("--claims", type=int, default=100_000, help="size of the brain to build (without --brain)")
    parser.add_argument("--runs", type=int, default=7, help="timed runs per question")
    parser.add_argument("--question", action="append", help=f"a question to ask (repeatable; default {QUESTIONS})")
    parser.add_argument("--against", metavar="TREE", action="append", default=[],
                        help="also time the project checked out at TREE (e.g. the code before a change), in turns")
    args = parser.parse_args()
    questions = args.question or QUESTIONS
    if args.brain:
        # Compared trees all start the same way (this one too, from its checkout).
        trees = [str(ROOT), *args.against] if args.against else [None]
        measure(args.brain, questions, args.runs, trees)
        return
    from bench.build_brain import build

    with tempfile.TemporaryDirectory() as tmp:
        location = f"{tmp}/brain{args.claims}"
        built = build(location, args.claims)
        built["brain"].close()
        print(f"built {args.claims} claims ({built['quads']} quads) in {built['generate_s'] + built['load_s']:.0f} s")
        measure(location, questions, args.runs)


if __name__ == "__main__":
    main()
