"""Turn latency of the dialogue on a remote brain (`oxigraph serve` on loopback) beside the same
brain embedded, in one run, with each store's floor beside it.

Two copies of a kept benchmark brain are made (`bench/snapshot.py`): one, hard-linked, is opened
embedded; the other, its quads in their GRaSP graphs as a remote brain keeps them (a brain of the
embedded folded layout is unfolded into a fresh store: `snapshot.served_copy`), is served by
``oxigraph serve --location COPY`` on a free loopback port and opened by URL.
Every transcript in transcripts/ is replayed on each, alternating embedded and remote rounds; after
every turn one floor turn is timed on the same store: `bench.floor.Floor` on the embedded store,
and the same floor over one keep-alive HTTP connection to the server (`HttpStore`: the server's
own cost with no product code). Each figure is printed with its ratio to the embedded turn and to
its floor, the HTTP requests a turn makes, and whether the two brains gave the same replies.

    python bench/bench_remote.py --brain 100000 /work/bench-brains/brain-100000 [--rounds 3]
"""

from __future__ import annotations

import argparse
import http.client
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from urllib.parse import urlencode

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.bench_dialogue import percentile  # noqa: E402
from bench.floor import load  # noqa: E402


class HttpStore:
    """The part of pyoxigraph's `Store` that `bench.floor.Floor` uses, over one kept HTTP
    connection: the floor of a remote store (the server's work and the protocol's, nothing else)."""

    def __init__(self, host: str, port: int):
        self.connection = http.client.HTTPConnection(host, port, timeout=30)

    def _post(self, path: str, field: str, text: str) -> bytes:
        body = urlencode({field: text}).encode("ascii")
        self.connection.request("POST", path, body, {
            "Content-Type": "application/x-www-form-urlencoded; charset=utf-8",
            "Accept": "application/sparql-results+json"})
        response = self.connection.getresponse()
        data = response.read()
        if response.status >= 300:
            raise RuntimeError(f"HTTP {response.status}: {data[:200]!r}")
        return data

    def query(self, text: str):
        from pyoxigraph import QueryResultsFormat, parse_query_results

        return parse_query_results(self._post("/query", "query", text), format=QueryResultsFormat.JSON)

    def extend(self, quads) -> None:
        from brain_store.backends.sparql import insert_data

        self._post("/update", "update", insert_data(quads))


def replay(brain, floor, counter=None) -> tuple[list[float], list[float], list[int], list[list[str]]]:
    """Every transcript replayed on ``brain``: each turn's latency (s), the floor turn timed after
    it, the HTTP requests it made (``counter()`` before and after), and the replies said."""
    from leolani_cli.dialogue.replay import run_transcript
    from leolani_cli.dialogue.transcript import read_transcript
    from leolani_cli.dialogue.transcript_source import TranscriptSource

    timings, floors, requests = [], [], []
    original = TranscriptSource.feed

    def timed(self, line):
        if not self.is_input(line):
            return original(self, line)
        before = counter() if counter else 0
        t0 = time.perf_counter()
        try:
            return original(self, line)
        finally:
            timings.append(time.perf_counter() - t0)
            requests.append((counter() - before) if counter else 0)
            t1 = time.perf_counter()
            floor.turn()
            floors.append(time.perf_counter() - t1)

    replies = []
    TranscriptSource.feed = timed
    try:
        for path in sorted((ROOT / "transcripts").glob("*.txt")):
            result = run_transcript(read_transcript(path), brain=brain)
            replies.append((path.name, [line for block in result.blocks for line in block.said]))
    finally:
        TranscriptSource.feed = original
    return timings, floors, requests, replies


def figures(timings: list[float], floors: list[float], requests: list[int]) -> dict:
    ms = [t * 1000 for t in timings]
    out = {"p50": percentile(ms, 50), "p95": percentile(ms, 95), "max": max(ms),
           "floor_p50": percentile(floors, 50) * 1000, "floor_p95": percentile(floors, 95) * 1000,
           "requests": statistics.mean(requests), "requests_p95": percentile(requests, 95),
           "requests_max": max(requests)}
    out["ratio_floor"] = out["p95"] / out["floor_p95"]
    return out


def describe(f: dict, remote: bool) -> str:
    text = (f"p50 {f['p50']:.1f} ms, p95 {f['p95']:.1f} ms ({f['ratio_floor']:.1f}x its floor), max {f['max']:.0f} ms;"
            f" floor p50 {f['floor_p50']:.2f} ms, p95 {f['floor_p95']:.2f} ms")
    if remote:
        text += f"; HTTP requests a turn: mean {f['requests']:.1f}, p95 {f['requests_p95']}, max {f['requests_max']}"
    return text


def counting_requests():
    """Counts every HTTP request the SPARQL backend makes (its one request method, wrapped)."""
    from brain_store.backends import sparql

    made = [0]
    original = sparql.SparqlBackend._post

    def counted(self, *args, **kwargs):
        made[0] += 1
        return original(self, *args, **kwargs)

    sparql.SparqlBackend._post = counted
    return lambda: made[0]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--brain", nargs=2, required=True, metavar=("CLAIMS", "PATH"),
                        help="a kept brain built by bench/build_brain.py (copied, never written)")
    parser.add_argument("--rounds", type=int, default=3, help="timed replays of each brain, alternating")
    args = parser.parse_args()
    from bench.build_brain import people_for, things
    from bench.floor import Floor
    from bench.snapshot import served_copy, snapshot
    from brain_store import open_brain
    from tests.reliability.servers import free_port, oxigraph_binary, _wait_ready

    size = int(args.brain[0])
    counter = counting_requests()
    print(f"load average at start: {load()}", flush=True)
    with tempfile.TemporaryDirectory(ignore_cleanup_errors=True) as tmp:
        embedded_copy = snapshot(args.brain[1], f"{tmp}/embedded")
        remote_store = served_copy(args.brain[1], f"{tmp}/remote")
        port = free_port()
        log = open(f"{tmp}/oxigraph.log", "wb")
        server = subprocess.Popen([oxigraph_binary(), "serve", "--location", remote_store,
                                   "--bind", f"127.0.0.1:{port}"], stdout=subprocess.DEVNULL, stderr=log)
        try:
            url = f"http://127.0.0.1:{port}/query"
            _wait_ready(url, server, time.monotonic() + 60, "oxigraph serve")
            embedded = open_brain(embedded_copy, create=False)
            remote = open_brain(url)
            people, n_things = people_for(size), len(things(size))
            floors = {"embedded": Floor(embedded.backend.store, people, n_things, folded=embedded.backend.folded),
                      "remote": Floor(HttpStore("127.0.0.1", port), people, n_things, seed=5)}
            brains = {"embedded": embedded, "remote": remote}
            print(f"{size} claims, {embedded.backend.count()} quads in each; warming both", flush=True)
            for name in brains:  # lemminflect tables, grammar, query plans, the server's caches
                replay(brains[name], floors[name], counter)
            results: dict[str, list[dict]] = {"embedded": [], "remote": []}
            for number in range(args.rounds):
                said = {}
                for name in ("embedded", "remote"):
                    timings, floor_times, requests, replies = replay(brains[name], floors[name], counter)
                    said[name] = replies
                    results[name].append(figures(timings, floor_times, requests))
                    print(f"  round {number + 1} {name:8}: {len(timings)} turns, {describe(results[name][-1], name == 'remote')}"
                          f" (load {load()})", flush=True)
                e, r = results["embedded"][-1], results["remote"][-1]
                same = sum(a == b for a, b in zip(said["embedded"], said["remote"]))
                for (name, a), (_, b) in zip(said["embedded"], said["remote"]):
                    if a != b:
                        first = next((x, y) for x, y in zip(a + [""] * len(b), b + [""] * len(a)) if x != y)
                        print(f"    {name}: embedded {first[0]!r}, remote {first[1]!r}")
                print(f"  round {number + 1}: remote p95 / embedded p95 = {r['p95'] / e['p95']:.2f}, "
                      f"p50 ratio {r['p50'] / e['p50']:.2f}; same replies in {same}/{len(said['remote'])} transcripts", flush=True)
            for name in ("embedded", "remote"):
                median = {k: statistics.median(f[k] for f in results[name]) for k in results[name][0]}
                print(f"  median of {args.rounds} rounds, {name}: {describe(median, name == 'remote')}")
            ratios = [r["p95"] / e["p95"] for e, r in zip(results["embedded"], results["remote"])]
            print(f"  remote/embedded p95 per round: {', '.join(f'{x:.2f}' for x in ratios)}")
            remote.close()
            embedded.close()
            floors.clear()  # the embedded floor holds the store open
        finally:
            server.terminate()
            server.wait(timeout=30)
            log.close()
    print(f"load average at end: {load()}", flush=True)


if __name__ == "__main__":
    main()
