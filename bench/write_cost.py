"""Where a remote write's time goes: the goldens' updates, captured from one replay on a served
snapshot of a kept brain, sent again in the same order to fresh snapshots, each time with a part
left out, over one kept HTTP connection (no product code between them):

- ``full``: each update as the brain sent it (the tallies' operations, the INSERT DATA, the
  first-value write and the tidy-up), form-encoded; ``full, direct POST``: the same text as the
  request's body (the encoding is timed with the request);
- ``no tallies``: without the tallies' operations;
- ``tallies only``: the tallies' operations alone;
- ``insert only``: the INSERT DATA alone;
- ``empty``: an update that writes nothing (``INSERT DATA {}``): the protocol and the server's
  transaction, no parsing of quads;
- ``ask``: ``ASK {}`` as a query: the HTTP round trip alone;
- ``without KIND`` / ``only KIND``: without, or with only, the tallies' operations of one kind
  (`stored_tallies._increment`, `_ranked`, `_trimmed`, `_forget_trust`, `_trust_change`);
- ``with reads``, ``pause 2 ms``, ``pause 5 ms``: the writes among every request of the replay,
  or alone with a pause before each (a turn's own work between its requests);
- ``in process``: the full updates on the same store opened by pyoxigraph, no HTTP.

    python bench/write_cost.py --brain /work/bench-brains/s7/brain-100000 [--repeat 3]
"""

from __future__ import annotations

import argparse
import http.client
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path
from urllib.parse import urlencode

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.bench_dialogue import percentile  # noqa: E402

WRITES: list[dict] = []  # per update: its parts, in the order the backend joins them
PARTS: dict[str, list[str]] = defaultdict(list)  # the parts of the update being built


def capture() -> None:
    """Records each update's parts as `SparqlBackend.add` builds them."""
    from brain_store import stored_tallies
    from brain_store.backends import sparql

    for name in ("insert_data", "insert_first_values", "keep_least_values"):
        original = getattr(sparql, name)

        def recorded(quads, _original=original, _name=name):
            text = _original(quads)
            PARTS[_name].append(text)
            return text

        setattr(sparql, name, recorded)
    operations = stored_tallies.StoredTallies.operations

    def counted(self, quads):
        text = operations(self, quads)
        PARTS["tallies"].append(text)
        return text

    stored_tallies.StoredTallies.operations = counted
    for name in ("_increment", "_ranked", "_trimmed", "_forget_trust", "_trust_change"):
        original = getattr(stored_tallies, name)

        def op(*args, _original=original, _name=name):
            text = _original(*args)
            PARTS["op" + _name].append(text)
            return text

        setattr(stored_tallies, name, op)
    post = sparql.SparqlBackend._post

    def sent(self, url, field, text, accept=None, wait=True):
        parts = {k: list(v) for k, v in PARTS.items()} if field == "update" else {}
        if field == "update":
            PARTS.clear()
        WRITES.append({"field": field, "text": text, "parts": parts, "caller": _caller()})
        return post(self, url, field, text, accept, wait)

    sparql.SparqlBackend._post = sent


def _caller() -> str:
    import traceback

    frames = traceback.extract_stack()[:-3]
    names = [f"{Path(f.filename).stem}.{f.name}" for f in frames
             if "brain_store" in f.filename and "backends" not in f.filename and "labels" not in f.filename]
    return names[-1] if names else "?"


OPS = ["_increment", "_ranked", "_trimmed", "_forget_trust", "_trust_change"]


def rebuilt(parts: dict, leave_out: str) -> str | None:
    """The update as `SparqlBackend.add` joins it, without the tally operations of one kind."""
    from brain_store.namespaces import SPARQL_PREFIXES

    if not parts.get("op" + leave_out):
        return None
    ops = [t for name in OPS if name != leave_out for t in parts.get("op" + name, [])]
    # operations() keeps their order; for timing, the order of kinds does not matter
    counted = SPARQL_PREFIXES + "".join(op + "\n" for op in ops) if ops else ""
    operations = [counted + t for t in parts["insert_data"]]
    operations += parts.get("insert_first_values", []) + parts.get("keep_least_values", [])
    return " ;\n".join(operations)


class Connection:
    def __init__(self, port: int):
        self.connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)

    def post(self, path: str, field: str, text: str, raw: bool = False) -> float:
        """Milliseconds from the text to its answer read (the form's encoding included)."""
        t0 = time.perf_counter()
        if raw:  # the SPARQL protocol's direct POST: the text is the body
            body, kind = text.encode("utf-8"), f"application/sparql-{field}"
        else:
            body, kind = urlencode({field: text}).encode("ascii"), "application/x-www-form-urlencoded; charset=utf-8"
        self.connection.request("POST", path, body, {"Content-Type": kind, "Accept": "application/sparql-results+json"})
        response = self.connection.getresponse()
        data = response.read()
        elapsed = time.perf_counter() - t0
        if response.status >= 300:
            raise RuntimeError(f"HTTP {response.status}: {data[:300]!r}\n{text[:2000]}")
        return elapsed * 1000


def served(store_dir: str, port: int) -> subprocess.Popen:
    from tests.reliability.servers import _wait_ready, oxigraph_binary

    server = subprocess.Popen([oxigraph_binary(), "serve", "--location", store_dir, "--bind", f"127.0.0.1:{port}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _wait_ready(f"http://127.0.0.1:{port}/query", server, time.monotonic() + 60, "oxigraph serve")
    return server


def copy_of(base: str, target: str) -> str:
    from pyoxigraph import Store

    Store.read_only(base).backup(target)
    return target


def variant(write: dict, name: str) -> tuple[str, str] | None:
    """(field, text) of ``write`` in variant ``name``, or None when it has no such part."""
    from brain_store.namespaces import SPARQL_PREFIXES

    parts = write["parts"]
    tallies = "".join(parts.get("tallies", []))
    inserts = parts.get("insert_data", [])
    rest = parts.get("insert_first_values", []) + parts.get("keep_least_values", [])
    if name in ("full", "full, direct POST"):
        return "update", write["text"]
    if name == "no tallies":
        ops = inserts + rest
        return ("update", " ;\n".join(ops)) if ops else None
    if name == "tallies only":
        return ("update", tallies.rstrip().rstrip(";")) if tallies.strip() and tallies.strip() != SPARQL_PREFIXES.strip() else None
    if name == "insert only":
        return ("update", " ;\n".join(inserts)) if inserts else None
    if name.startswith("without "):
        text = rebuilt(parts, name[len("without "):])
        return ("update", text) if text else None
    if name.startswith("only "):
        ops = parts.get("op" + name[len("only "):], [])
        return ("update", SPARQL_PREFIXES + "\n".join(ops).rstrip().rstrip(";")) if ops else None
    if name == "empty":
        return "update", "INSERT DATA {}"
    if name == "ask":
        return "query", "ASK {}"
    raise ValueError(name)


VARIANTS = (["full", "full, direct POST", "no tallies", "tallies only", "insert only", "empty", "ask"]
            + [f"without {op}" for op in OPS] + [f"only {op}" for op in OPS])
# Every request of the replay in its order, the writes timed: with the reads between them, or
# the writes alone with a pause before each (the client's own work in a turn).
SEQUENCES = ["with reads", "pause 2 ms", "pause 5 ms"]


def sequence(connection: Connection, requests: list[dict], name: str) -> list[float]:
    timed = []
    for r in requests:
        write = bool(r["parts"].get("insert_data"))
        if name == "with reads":
            ms = connection.post("/" + r["field"], r["field"], r["text"])
        elif not write:
            continue
        else:
            time.sleep(0.002 if name == "pause 2 ms" else 0.005)
            ms = connection.post("/update", "update", r["text"])
        if write:
            timed.append(ms)
    return timed


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--brain", required=True)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--dump", help="a file to write the captured updates to")
    args = parser.parse_args()
    from bench.bench_remote import replay
    from bench.snapshot import served_copy
    from brain_store import open_brain
    from tests.reliability.servers import free_port

    capture()

    class NoFloor:
        def turn(self) -> None:
            pass

    with tempfile.TemporaryDirectory(ignore_cleanup_errors=True) as tmp:
        base = served_copy(args.brain, f"{tmp}/base")
        port = free_port()
        server = served(copy_of(base, f"{tmp}/capture"), port)
        try:
            brain = open_brain(f"http://127.0.0.1:{port}/query")
            replay(brain, NoFloor())
            brain.close()
        finally:
            server.terminate()
            server.wait(timeout=30)
        writes = [w for w in WRITES if w["parts"].get("insert_data")]
        if args.dump:
            Path(args.dump).write_text("\n\n#####\n\n".join(w["text"] for w in writes))
        sizes = [len(w["text"]) for w in writes]
        print(f"{len(WRITES)} updates, {len(writes)} with an INSERT DATA; text p50 {percentile(sizes, 50):.0f} "
              f"chars, of it tallies p50 {percentile([len(''.join(w['parts'].get('tallies', []))) for w in writes], 50):.0f}")
        times: dict[str, list[float]] = defaultdict(list)
        by_caller: dict[tuple[str, str], list[float]] = defaultdict(list)
        for r in range(args.repeat):
            for name in VARIANTS + SEQUENCES:
                port = free_port()
                server = served(copy_of(base, f"{tmp}/{name}-{r}"), port)
                try:
                    connection = Connection(port)
                    connection.post("/query", "query", "ASK { ?s ?p ?o }")
                    if name in SEQUENCES:
                        times[name] += sequence(connection, WRITES, name)
                        continue
                    for w in writes:
                        sent = variant(w, name)
                        if sent is not None:
                            ms = connection.post("/" + sent[0], sent[0], sent[1], raw="direct" in name)
                            times[name].append(ms)
                            by_caller[name, w["caller"]].append(ms)
                finally:
                    server.terminate()
                    server.wait(timeout=30)
            from pyoxigraph import Store

            store = Store(copy_of(base, f"{tmp}/inproc-{r}"))
            for w in writes:
                t0 = time.perf_counter()
                store.update(w["text"])
                times["in process"].append((time.perf_counter() - t0) * 1000)
            del store
        print(f"{'variant':<22} {'n':>5} {'p50 ms':>7} {'mean':>6} {'p95':>6}")
        for name, ms in times.items():
            print(f"{name:<22} {len(ms):5} {percentile(ms, 50):7.2f} {statistics.mean(ms):6.2f} {percentile(ms, 95):6.2f}")
        callers = sorted({c for _, c in by_caller})
        print("\nby caller, mean ms (n writes): " + ", ".join(
            f"{c} {len(by_caller['full', c]) // args.repeat}" for c in callers))
        print(f"{'variant':<22} " + " ".join(f"{c.split('.')[-1][:14]:>14}" for c in callers))
        for name in VARIANTS:
            print(f"{name:<22} " + " ".join(
                f"{statistics.mean(by_caller[name, c]) if by_caller[name, c] else float('nan'):14.2f}" for c in callers))


if __name__ == "__main__":
    main()
