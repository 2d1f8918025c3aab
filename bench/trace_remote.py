"""Where a remote brain's turn time goes, request by request: the goldens' workload replayed on a
snapshot of a kept brain served by ``oxigraph serve`` on loopback, every HTTP request the SPARQL
backend makes timed in three parts (until the answer's headers: the server's evaluation and the
protocol; reading the body; parsing the results on the client) and named by the brain function
that asked it. Prints the requests grouped by caller, the slowest ones, and per-turn totals.

    python bench/trace_remote.py --brain 100000 /work/bench-brains/s5/brain-100000 [--rounds 2]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
import traceback
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.bench_dialogue import percentile  # noqa: E402

RECORDS: list[dict] = []
DIGESTS: dict[str, int] = defaultdict(int)  # claims whose digests a remote read checked, and what it found
MADE = [0]  # input lines answered so far
TURN = [None]  # the number of the input line being answered (None: between turns)
LINES: dict[int, str] = {}  # each input line's number: its text, as the transcript writes it


def _caller() -> str:
    """The innermost brain function outside the backend that led to this request."""
    frames = traceback.extract_stack()[:-3]
    names = [f"{Path(f.filename).stem}.{f.name}" for f in frames
             if "brain_store" in f.filename and "backends" not in f.filename]
    return " < ".join(reversed(names[-2:])) if names else "?"


def instrument() -> None:
    """Wraps the backend's request, its HTTP exchange and its result parsing with timers."""
    from brain_store.backends import sparql

    post, query = sparql.SparqlBackend._post, sparql.SparqlBackend._query
    connection_post = sparql.Connections.post

    def timed_connection_post(self, url, body, headers, deadline, wait=True):
        import http.client

        original = http.client.HTTPConnection.getresponse

        def getresponse(conn):
            response = original(conn)
            RECORDS[-1]["headers_at"] = time.perf_counter()
            return response

        http.client.HTTPConnection.getresponse = getresponse
        try:
            return connection_post(self, url, body, headers, deadline, wait)
        finally:
            http.client.HTTPConnection.getresponse = original

    def timed_post(self, url, field, text, accept=None, wait=True):
        record = {"field": field if wait else field + " (unwaited)", "text": text, "caller": _caller(), "turn": TURN[0], "start": time.perf_counter()}
        RECORDS.append(record)
        data = post(self, url, field, text, accept, wait)
        record["end"] = time.perf_counter()
        record["bytes"] = len(data)
        return data

    def timed_query(self, text, rows=False):
        answer = query(self, text, rows)
        RECORDS[-1]["parsed"] = time.perf_counter()
        return answer

    sparql.Connections.post = timed_connection_post
    from leolani_cli.dialogue.transcript_source import TranscriptSource

    feed = TranscriptSource.feed
    made = MADE

    def numbered(self, line):
        if not self.is_input(line):
            return feed(self, line)
        made[0] += 1
        TURN[0] = made[0]
        LINES[made[0]] = getattr(line, "text", None) or f"[{type(line).__name__} {getattr(line, 'name', '')}]"
        try:
            return feed(self, line)
        finally:
            TURN[0] = None

    TranscriptSource.feed = numbered
    from brain_store import reading

    checked = reading._digests_checked

    def counted(claims, digests, denoting, found):
        rest = checked(claims, digests, denoting, found)
        held = {r["claim"].value for r in denoting}
        DIGESTS["claims asked"] += len(claims)
        DIGESTS["with mentions"] += len(held)
        DIGESTS["read from digests"] += sum(1 for c in claims if c.value in found)
        DIGESTS["read from the graphs"] += len(rest)
        return rest

    reading._digests_checked = counted
    sparql.SparqlBackend._post = timed_post
    sparql.SparqlBackend._query = timed_query


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--brain", nargs=2, required=True, metavar=("CLAIMS", "PATH"))
    parser.add_argument("--rounds", type=int, default=2, help="replays after one warm-up")
    parser.add_argument("--slowest", type=int, default=15)
    parser.add_argument("--dump", help="a file to write the slowest requests' whole texts to")
    parser.add_argument("--by-line", type=int, default=0, metavar="N",
                        help="also the N input lines that make the most requests a turn, with what asks them")
    args = parser.parse_args()
    from bench.bench_remote import replay
    from bench.snapshot import served_copy
    from brain_store import open_brain
    from tests.reliability.servers import _wait_ready, free_port, oxigraph_binary

    instrument()

    class NoFloor:
        def turn(self) -> None:
            pass

    turns: list[tuple[int, float]] = []
    with tempfile.TemporaryDirectory(ignore_cleanup_errors=True) as tmp:
        served = served_copy(args.brain[1], f"{tmp}/remote")
        port = free_port()
        server = subprocess.Popen([oxigraph_binary(), "serve", "--location", served,
                                   "--bind", f"127.0.0.1:{port}"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            url = f"http://127.0.0.1:{port}/query"
            _wait_ready(url, server, time.monotonic() + 60, "oxigraph serve")
            brain = open_brain(url)
            replay(brain, NoFloor())
            RECORDS.clear()
            DIGESTS.clear()
            for _ in range(args.rounds):
                first = MADE[0]
                timings, _, _, _ = replay(brain, NoFloor())
                turns += [(first + i + 1, t) for i, t in enumerate(timings)]
            brain.close()
        finally:
            server.terminate()
            server.wait(timeout=30)
    report(turns, args.slowest)
    if args.by_line:
        by_line(args.by_line)
    if args.dump:
        worst = sorted(RECORDS, key=lambda r: -(r["total"] + r["parse"]))[:args.slowest]
        Path(args.dump).write_text("\n\n#####\n\n".join(r["text"] for r in worst))


def report(turns: list[tuple[int, float]], slowest: int) -> None:
    for r in RECORDS:
        r["total"] = (r["end"] - r["start"]) * 1000
        r["server"] = (r.get("headers_at", r["end"]) - r["start"]) * 1000
        r["body"] = (r["end"] - r.get("headers_at", r["end"])) * 1000
        r["parse"] = (r["parsed"] - r["end"]) * 1000 if "parsed" in r else 0.0
    n_turns = len(turns)
    by_turn: dict[int, list[dict]] = defaultdict(list)
    for r in RECORDS:
        by_turn[r["turn"]].append(r)
    within = sum(len(v) for k, v in by_turn.items() if k is not None)
    print(f"{n_turns} turns, {len(RECORDS)} requests, {within} within turns ({within / n_turns:.2f} a turn)")
    turn_ms = [t * 1000 for _, t in turns]
    req_ms = [sum(r["total"] + r["parse"] for r in by_turn[a]) for a, _ in turns]
    print(f"turn p50 {percentile(turn_ms, 50):.1f} p95 {percentile(turn_ms, 95):.1f} ms; "
          f"of it in requests: p50 {percentile(req_ms, 50):.1f} p95 {percentile(req_ms, 95):.1f} ms; "
          f"share of all turn time in requests {sum(req_ms) / sum(turn_ms):.0%}")
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in RECORDS:
        groups[("" if r["turn"] else "(between) ") + r["field"], r["caller"]].append(r)
    print("digests checked:", ", ".join(f"{k} {v}" for k, v in DIGESTS.items()))
    print(f"\n{'count':>6} {'sum ms':>8} {'mean':>6} {'p95':>6} {'server':>7} {'body':>5} {'parse':>6} {'KB':>6}  caller")
    for (field, caller), rs in sorted(groups.items(), key=lambda kv: -sum(r["total"] + r["parse"] for r in kv[1])):
        tot = [r["total"] + r["parse"] for r in rs]
        print(f"{len(rs):6} {sum(tot):8.1f} {statistics.mean(tot):6.2f} {percentile(tot, 95):6.2f} "
              f"{statistics.mean(r['server'] for r in rs):7.2f} {statistics.mean(r['body'] for r in rs):5.2f} "
              f"{statistics.mean(r['parse'] for r in rs):6.2f} {statistics.mean(r['bytes'] for r in rs) / 1024:6.1f}  "
              f"{field} {caller}")
    print("\nslowest turns:")
    for a, t in sorted(turns, key=lambda x: -x[1])[:8]:
        parts = ", ".join(f"{r['caller'].split(' < ')[0]} {r['total'] + r['parse']:.1f}" for r in by_turn[a])
        print(f"  {t * 1000:6.1f} ms, {len(by_turn[a])} requests: {parts}")
    print("\nslowest requests:")
    for r in sorted(RECORDS, key=lambda r: -(r["total"] + r["parse"]))[:slowest]:
        text = " ".join(r["text"].split())
        text = text[text.find("SELECT") if "SELECT" in text else 0:]
        print(f"  {r['total'] + r['parse']:6.1f} ms (server {r['server']:.1f}, parse {r['parse']:.1f}) {r['field']} "
              f"{r['caller']}: {text[:300]}")


def by_line(few: int) -> None:
    """The input lines whose turns make the most requests (mean over their replays), each with
    the callers of one of its turns: where a turn asks more than it needs."""
    turns: dict[int, list[dict]] = defaultdict(list)
    for r in RECORDS:
        if r["turn"] is not None:
            turns[r["turn"]].append(r)
    by_text: dict[str, list[int]] = defaultdict(list)
    for number, text in LINES.items():
        if number in turns or number > min(turns, default=0):
            by_text[text].append(number)
    counts = {text: statistics.mean(len(turns.get(n, [])) for n in numbers) for text, numbers in by_text.items()}
    print(f"\nthe {few} input lines with the most requests a turn:")
    for text, mean in sorted(counts.items(), key=lambda kv: -kv[1])[:few]:
        last = turns.get(by_text[text][-1], [])
        callers = ", ".join(r["caller"].split(" < ")[0] + ("" if r["field"] == "query" else f" ({r['field']})")
                            for r in last)
        print(f"  {mean:4.1f}  {text[:60]!r}: {callers}")


if __name__ == "__main__":
    main()
