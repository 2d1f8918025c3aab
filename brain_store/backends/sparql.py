"""A remote brain: any SPARQL 1.1 endpoint (Oxigraph server, GraphDB, Fuseki, Virtuoso).

The location is the query URL; the update URL is derived from it (``…/query`` → ``…/update``,
GraphDB's ``…/repositories/NAME`` → ``…/repositories/NAME/statements``, otherwise the same URL),
or given explicitly as ``QUERY_URL|UPDATE_URL``. Each capture is one SPARQL update request, which
SPARQL 1.1 servers apply atomically.
"""

from __future__ import annotations

import contextlib
import http.client
import os
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Callable, Iterator, Mapping, Sequence
from urllib.parse import ParseResult, urlencode, urlparse

from pyoxigraph import (
    DefaultGraph, Literal, Quad, QueryBoolean, QueryResultsFormat, QuerySolutions, RdfFormat, Store, parse,
    parse_query_results, serialize,
)

from brain_store.backends.base import Row, Term, _prefix_arg, bind_values, chunked, first_per_key
from brain_store.errors import EndpointError, FormatError
from brain_store.namespaces import SPARQL_PREFIXES

# The whole of one request, connection to last byte (a dripping server times out), in seconds;
# LEOLANI_SPARQL_TIMEOUT sets another (a slow server, or a test that must not wait 30 s).
def _timeout() -> float:
    try:
        value = float(os.environ.get("LEOLANI_SPARQL_TIMEOUT") or 30.0)
    except ValueError:
        return 30.0
    return value if value > 0 else 30.0


TIMEOUT = _timeout()
# Every graph the brain writes is named in the lab's namespace (see `SparqlBackend._all_quads`).
BRAIN_GRAPHS = "http://cltl.nl/leolani/"
_BRANCH = "leolaniBranch"  # the variable `select_many` numbers its subqueries' rows with
_ASKED = "leolaniAsked"  # the variable bound where `read_ahead` finds an ASK's first solution
# The tallies' graph is a cache on the server, not the brain: never exported, nor counted.
_NOT_TALLIES = "FILTER (?g != <http://cltl.nl/leolani/tallies/Tallies>)"
MAX_ANSWER = 512 * 1024 * 1024  # bytes of one answer: more is refused, not held in memory
# A server that chose this request as the victim of a deadlock between concurrent writers
# (Virtuoso: "40001 Error SR172: Transaction deadlocked") says to send it again; what the brain
# writes lands once however often it is sent. Sent again this many times, after a short pause.
DEADLOCK_MARKS = ("40001",)
DEADLOCK_RETRIES = 5


# What a read's answer is once a write has landed, from the quads it wrote (None: not known, so
# asked again): `brain_store.followed`. Called with the read's bindings, its answer, the quads.
Follower = Callable[[Mapping[str, object], object, Sequence[Quad]], object]


class Deadlocked(EndpointError):
    """The server rolled the request back as a deadlock's victim: it may be sent again."""
# Quads sent in one update; a larger import goes to a transactional Graph Store, else in chunks.
ATOMIC_LOAD_LIMIT = 200_000


def update_url_for(query_url: str) -> str:
    path = urlparse(query_url).path.rstrip("/")
    if path.endswith("/query"):
        return query_url.rstrip("/")[: -len("query")] + "update"
    parts = path.split("/")
    if len(parts) >= 2 and parts[-2] == "repositories":
        return query_url.rstrip("/") + "/statements"
    return query_url


def graph_store_url_for(url: str) -> str | None:
    """The Graph Store URL beside a ``…/query`` or ``…/update`` URL (``…/store``), else None."""
    path = urlparse(url).path.rstrip("/")
    for end in ("/query", "/update"):
        if path.endswith(end):
            return url.rstrip("/")[: -len(end)] + "/store"
    return None


def insert_data(quads: Sequence[Quad]) -> str:
    """The INSERT DATA update for these quads, written with N-Triples term syntax (escaped)."""
    by_graph: dict[str, list[str]] = {}
    for q in quads:
        key = "" if isinstance(q.graph_name, DefaultGraph) else str(q.graph_name)
        by_graph.setdefault(key, []).append(f"{q.subject} {q.predicate} {q.object} .")
    blocks = []
    for graph, triples in by_graph.items():
        body = "\n".join(triples)
        blocks.append(f"GRAPH {graph} {{\n{body}\n}}" if graph else body)
    return "INSERT DATA {\n" + "\n".join(blocks) + "\n}"


def insert_first_values(quads: Sequence[Quad]) -> str:
    """The update that writes each quad unless its subject has a value of its predicate in its
    graph already: the check and the write are one operation, no read before it."""
    rows = " ".join(f"({q.graph_name} {q.subject} {q.predicate} {q.object})" for q in quads)
    return ("INSERT { GRAPH ?g { ?s ?p ?o } } WHERE {\n"
            f"  VALUES (?g ?s ?p ?o) {{ {rows} }}\n"
            "  FILTER NOT EXISTS { GRAPH ?g { ?s ?p ?any } }\n}")


def keep_least_values(quads: Sequence[Quad]) -> str:
    """The update that leaves each of these subjects one value of its predicate, the least in
    code-point order: run after a first-value write, it undoes what two racing writers gave."""
    rows = " ".join(f"({q.graph_name} {q.subject} {q.predicate})" for q in quads)
    return ("DELETE { GRAPH ?g { ?s ?p ?o } } WHERE {\n"
            f"  VALUES (?g ?s ?p) {{ {rows} }}\n"
            "  GRAPH ?g { ?s ?p ?o . ?s ?p ?less }\n"
            "  FILTER (STR(?less) < STR(?o))\n}")


class SparqlBackend:
    def __init__(self, query_url: str, update_url: str):
        self.query_url = query_url
        self.update_url = update_url
        self.name = "sparql"
        self.location = query_url
        self.sole_writer = False  # anyone may write to an endpoint, without digests
        self._connections = Connections()
        # Its tallies are kept on the server, each change sent with the write it counts
        # (`brain_store.stored_tallies`); `watcher` gives the operations.
        self.tallies_in_store = True
        self._watcher = None
        self._memo: dict[tuple[str, str], object] | None = None  # `one_turn`'s answers
        self._memo_thread = 0
        self._writes = 0  # updates sent, for `_remembered`
        self._tidy: list[Quad] = []  # first values written in this turn whose tidy-up is not sent yet
        self._follows: Mapping[str, Follower] = {}  # by query: the reads kept through this client's writes
        self._following: dict[tuple[str, str], tuple[Follower, Mapping]] = {}  # the turn's kept reads of them

    @contextlib.contextmanager
    def one_turn(self) -> Iterator[None]:
        """One turn of a conversation: within it, a read asked again (the same query bound to the
        same values) is answered as it was the first time, until this client writes. A turn's
        phrasing asks the types of the same few entities a dozen times, each a round trip to the
        server; so a turn reads one state of the brain for what it asks twice (another client's
        write in between is seen by the next turn). The reads `follow` names are kept through
        this client's writes, brought up to date from what it wrote. Only the thread that opened
        the turn reads from it."""
        if self._memo is not None:
            yield
            return
        self._memo, self._memo_thread = {}, threading.get_ident()
        self._following = {}
        try:
            yield
        finally:
            self._memo = None
            self._following = {}
            if self._tidy:
                # The turn's last tidy-up is sent, its answer read before this connection's next
                # request (or at close): nothing of the turn waits for it. A server gone by now
                # costs the turn nothing: the next request says it is gone, and without the
                # tidy-up every reader still shows the least label (see `close`).
                with contextlib.suppress(EndpointError):
                    self._send_tidy(wait=False)

    @contextlib.contextmanager
    def fresh_reads(self) -> Iterator[None]:
        """Within it, every read goes to the server, even in a turn: a count that is kept only if
        nothing changed since a token was read (`stored_tallies`) must read the store as it is
        now, not as the turn first read it."""
        memo, writes = self._memo, self._writes
        self._memo = None
        try:
            yield
        finally:
            self._memo = memo
            if memo is not None and writes != self._writes:
                memo.clear()

    def remember(self, query: str, bindings: Mapping[str, Term] | None, rows: list[Row]) -> None:
        """Within a turn, answers a later ``select(query, bindings)`` with ``rows``: what another
        read of the turn found of it (an entity's types, read with its labels)."""
        if self._memo is not None and self._memo_thread == threading.get_ident():
            text = bind_values(query, bindings)
            self._memo.setdefault(("select", text), rows)
            self._track("select", query, bindings, text)

    def follow(self, follows: Mapping[str, Follower]) -> None:
        """Keeps the turn's answers of these queries (any bindings) through this client's writes,
        each brought up to date by its follower from the quads written, rather than asking them
        again after the write (`brain_store.followed`)."""
        self._follows = follows

    def _track(self, kind: str, query: str, bindings: Mapping | None, text: str) -> None:
        if query in self._follows and self._in_turn():
            self._following[(kind, text)] = (self._follows[query], bindings or {})

    def _followed(self, written: Sequence[Quad]) -> dict[tuple[str, str], object]:
        """The turn's kept answers of followed reads as they are once ``written`` lands."""
        kept: dict[tuple[str, str], object] = {}
        if self._memo is None or not self._in_turn():
            return kept
        for key, (follower, bindings) in self._following.items():
            if key in self._memo:
                answer = follower(bindings, self._memo[key], written)
                if answer is not None:
                    kept[key] = answer
        return kept

    def _remembered(self, kind: str, text: str, read):
        memo = self._memo
        if memo is None or self._memo_thread != threading.get_ident():
            return read(text)
        key = (kind, text)
        if key in memo:
            return memo[key]
        writes = self._writes
        answer = read(text)
        if writes == self._writes:  # kept unless a write (another thread's) came in between
            memo[key] = answer
        return answer

    @property
    def watcher(self):
        """Who gives each write the tally operations to send with it (None: nobody)."""
        return self._watcher

    def watch(self, watcher) -> None:
        """Sends ``watcher.operations(quads)`` (SPARQL update operations, read before the write)
        first in the request of every write."""
        self._watcher = watcher

    def _post(self, url: str, field: str, text: str, accept: str | None = None, wait: bool = True) -> bytes:
        if self._connections.is_oxigraph(url):
            # The protocol's direct POST, the text itself as the body: form-encoding a capture's
            # 5-10 KB update costs the client 0.15-0.4 ms (`urlencode` is per character, in
            # Python), about a third of the whole write on loopback (`bench/write_cost.py`).
            headers = {"Content-Type": f"application/sparql-{field}; charset=utf-8"}
            body = text.encode("utf-8")
        else:
            # The form-encoded POST (``query=`` or ``update=``): every SPARQL 1.1 server takes it
            # (Virtuoso 7 ignores a bare ``application/sparql-query`` body), and a server not yet
            # known gets it (the first answer says whether it is Oxigraph).
            headers = {"Content-Type": "application/x-www-form-urlencoded; charset=utf-8"}
            body = urlencode({field: text}).encode("ascii")
        if accept:
            headers["Accept"] = accept
        deadline = time.monotonic() + TIMEOUT
        try:
            return self._connections.post(url, body, headers, deadline, wait)
        except EndpointError:
            raise
        except (TimeoutError, OSError, ValueError) as exc:
            raise EndpointError(f"cannot reach SPARQL endpoint {url}: {exc}") from exc
        except http.client.HTTPException as exc:
            raise EndpointError(f"{url} does not answer as an HTTP server: {type(exc).__name__}") from exc

    def _query(self, query: str, rows: bool = False) -> object:
        # Rows from an Oxigraph server come as TSV: half the bytes of JSON (no per-term wrapper),
        # cheaper for the server to write and for the client to parse. Other servers, and every
        # ASK (TSV has no boolean), get JSON, which every SPARQL 1.1 server writes.
        fmt = QueryResultsFormat.TSV if rows and self._connections.is_oxigraph(self.query_url) else QueryResultsFormat.JSON
        data = self._post(self.query_url, "query", query, fmt.media_type)
        try:
            return parse_query_results(data, format=fmt)
        except (SyntaxError, ValueError) as exc:
            raise EndpointError(f"{self.query_url} answered with unreadable results: {exc}") from exc

    def update(self, update: str, wait: bool = True, kept: Mapping[tuple[str, str], object] | None = None) -> None:
        """Sends an update; the turn's reads are dropped (what it read may have changed), but for
        ``kept``: answers as they are once it lands (`_followed`), kept only if it did."""
        self._writes += 1
        if self._memo is not None:
            self._memo.clear()  # what this turn read before may have changed
        self._post(self.update_url, "update", update, wait=wait)
        if kept and self._memo is not None:
            self._memo.update(kept)

    def _in_turn(self) -> bool:
        return self._memo is not None and self._memo_thread == threading.get_ident()

    def is_oxigraph(self) -> bool:
        """Whether the server said it is Oxigraph (the ``Server`` header of an answer so far)."""
        return self._connections.is_oxigraph(self.query_url)

    def keeps_reads(self) -> bool:
        """Whether this thread is in a turn (`one_turn`), which keeps what it reads until it
        writes: then reads asked ahead, in one request with a read needed now, answer the reads
        made later in the turn without another round trip (`reading.entity_facts`).

        Only on an Oxigraph server, the one they were tested and measured on: on Virtuoso, one
        of eight concurrent writers once failed on a digests row without its digest (KeyError
        'd') with them, not seen again in four runs; until that is understood, other servers
        are asked each read when it is made, as before."""
        return self._in_turn() and self._connections.is_oxigraph(self.query_url)

    def _send_tidy(self, wait: bool = True) -> None:
        tidy, self._tidy = self._tidy, []
        self.update(keep_least_values(first_per_key(tidy)), wait=wait)

    def add(self, quads: Sequence[Quad], first_values: Sequence[Quad] = ()) -> None:
        first = first_per_key(first_values)
        operations = []
        if quads:
            # The tallies' changes, then the write; the server applies the request whole.
            counted = self._watcher.operations(quads) if self._watcher is not None else ""
            operations.append(counted + insert_data(quads))
        if first:
            operations.append(insert_first_values(first))
        if not operations:
            return
        in_turn = self._in_turn()
        # What the request may change of the followed reads: its quads, first values and tidy-up.
        kept = self._followed([*quads, *first, *self._tidy]) if in_turn else None
        if in_turn and self._tidy:
            # An earlier write's tidy-up (below), its write landed: it goes with this one.
            operations.append(keep_least_values(first_per_key(self._tidy)))
        self.update(" ;\n".join(operations), kept=kept)  # one request: all of it or nothing
        self._tidy = [] if in_turn else self._tidy
        if first:
            # A server whose updates see a snapshot (Oxigraph server does) lets two writers that
            # give one new entity its first value at once both pass the FILTER. Once its own
            # write has landed, each writer removes every value but the least, so the last to
            # finish sees both and the entity is left with one, whichever order they came in.
            # Within a turn it goes with the turn's next write, or unwaited at the turn's end
            # (`one_turn`): meanwhile a racing writer's second value may be seen, and every
            # reader shows the least (`labels.shown_labels`), which is what the tidy-up keeps.
            if in_turn:
                self._tidy += first
            else:
                self.update(keep_least_values(first))

    def select(self, query: str, bindings: Mapping[str, Term] | None = None) -> list[Row]:
        text = bind_values(query, bindings)
        rows = self._remembered("select", text, self._select)
        self._track("select", query, bindings, text)
        return [dict(r) for r in rows]  # callers may change what they get

    def _select(self, text: str) -> list[Row]:
        solutions = self._query(text, rows=True)
        if not isinstance(solutions, QuerySolutions):
            raise EndpointError(f"{self.query_url} answered a SELECT with a {_kind(solutions)}, not rows")
        names = [v.value for v in solutions.variables]
        rows = []
        for solution in solutions:
            rows.append({n: solution[n] for n in names if solution[n] is not None})
        return rows

    def select_many(self, reads: Sequence[tuple[str, Mapping[str, Term] | None]]) -> list[list[Row]]:
        """The rows of several independent SELECTs in one request: each a subquery of one
        UNION, its rows told apart by a number bound beside them. (Queries without the brain's
        prefixes are asked one by one.)"""
        texts = [bind_values(query, bindings) for query, bindings in reads]
        if len(texts) < 2 or not all(t.startswith(SPARQL_PREFIXES) for t in texts):
            return [self.select(q, b) for q, b in reads]
        memo = self._memo if self._memo_thread == threading.get_ident() else None
        known = {t: rows for t in texts if memo is not None and (rows := memo.get(("select", t))) is not None}
        wanted = [t for t in dict.fromkeys(texts) if t not in known]
        found: dict[str, list[Row]] = {t: [] for t in wanted}
        writes = self._writes
        if len(wanted) == 1:
            found[wanted[0]] = self._select(wanted[0])
        elif wanted:
            branches = " UNION ".join(
                f"{{ {{ {t[len(SPARQL_PREFIXES):]} }} BIND({i} AS ?{_BRANCH}) }}" for i, t in enumerate(wanted))
            for row in self._select(SPARQL_PREFIXES + f"SELECT * WHERE {{ {branches} }}"):
                found[wanted[int(row.pop(_BRANCH).value)]].append(row)
        if memo is not None and writes == self._writes:
            memo.update({("select", t): rows for t, rows in found.items()})
            for (query, bindings), text in zip(reads, texts):
                self._track("select", query, bindings, text)
        return [[dict(r) for r in (found[t] if t in found else known[t])] for t in texts]

    def read_ahead(self, reads: Sequence[tuple[str, Mapping[str, Term] | None]]) -> None:
        """Asks these reads (SELECTs and ASKs) in one request and keeps their answers for the
        turn, as if each had been asked (`one_turn`): the reads a turn makes next, one after the
        other with nothing written between (what a greeting reads once its writes are done),
        each of which would be a round trip. Outside a turn that keeps its reads (`keeps_reads`)
        nothing is asked: each read is asked when it is made."""
        if not self.keeps_reads():
            return
        texts = [bind_values(query, bindings) for query, bindings in reads]
        if not all(t.startswith(SPARQL_PREFIXES) for t in texts):
            return
        asks: dict[str, str] = {}  # an ASK's text: the SELECT that finds its first solution
        for text in texts:
            body = text[len(SPARQL_PREFIXES):].lstrip()
            if body[:3].upper() == "ASK":
                asks[text] = f"{SPARQL_PREFIXES}SELECT (1 AS ?{_ASKED}) WHERE {body[3:]} LIMIT 1"
        writes = self._writes
        found = self.select_many([(asks.get(t, t), None) for t in texts])
        if writes == self._writes and self._memo is not None:
            for (query, bindings), text, rows in zip(reads, texts, found):
                if text in asks:
                    self._memo[("ask", text)] = bool(rows)
                self._track("ask" if text in asks else "select", query, bindings, text)

    def ask(self, query: str, bindings: Mapping[str, Term] | None = None) -> bool:
        text = bind_values(query, bindings)
        answer = self._remembered("ask", text, self._ask)
        self._track("ask", query, bindings, text)
        return answer

    def _ask(self, text: str) -> bool:
        answer = self._query(text)
        if isinstance(answer, QueryBoolean):
            return bool(answer)
        # Virtuoso 7 answers an ASK with rows: one of one integer, 1 or 0, or none for false.
        if isinstance(answer, QuerySolutions):
            rows = list(answer)
            values = [t.value for row in rows for t in row if t is not None]
            if not rows:
                return False
            if len(rows) == 1 and len(values) == 1 and values[0] in ("0", "1"):
                return values[0] == "1"
            raise EndpointError(f"{self.query_url} answered an ASK with {len(rows)} rows, not true or false")
        raise EndpointError(f"{self.query_url} answered an ASK with {_kind(answer)}, not true or false")

    def _all_quads(self) -> list[Quad]:
        """The brain's quads: those of its named graphs, all in the lab's namespace.

        An endpoint is not the brain alone: Virtuoso keeps graphs of its own on it (its schema
        graph, OWL, LDP: 2,656 quads, some with blank nodes its JSON names as no parser takes),
        and answers for its default graph the union of every graph; other clients may keep
        theirs. The brain writes only named graphs of its own namespace, so those are its dump.
        """
        rows = self.select(
            f"SELECT ?g ?s ?p ?o WHERE {{ GRAPH ?g {{ ?s ?p ?o }} FILTER STRSTARTS(STR(?g), ?ns) {_NOT_TALLIES} }}",
            {"ns": Literal(BRAIN_GRAPHS)},
        )
        return [Quad(r["s"], r["p"], r["o"], r["g"]) for r in rows]

    def dump(self, fmt: RdfFormat, prefixes: dict[str, str] | None = None) -> bytes:
        local = Store()
        local.extend(self._all_quads())
        return local.dump(format=fmt, **_prefix_arg(fmt, prefixes))

    def load(self, data: bytes, fmt: RdfFormat) -> int:
        try:
            quads = list(parse(data, format=fmt))
        except (SyntaxError, ValueError) as exc:
            raise FormatError(f"cannot parse {fmt.name} data: {exc}") from exc
        if len(quads) <= ATOMIC_LOAD_LIMIT:
            self.add(quads)  # one update: all or nothing
            return len(quads)
        store = self._transactional_store()
        if store is not None:
            self._store_load(store, quads)
        else:
            self._chunked_load(quads)
        return len(quads)

    def _transactional_store(self) -> str | None:
        """The endpoint's Graph Store URL when it loads a whole dataset in one transaction, else None.

        Oxigraph server's ``/store`` (beside ``/query`` and ``/update``) does: a POST of N-Quads
        is one transaction unless ``?no_transaction`` is asked for. It is recognised by its
        ``Server`` header on a HEAD, which changes nothing; of other servers the brain does not
        know that their Graph Store is transactional (Virtuoso's is per graph, and not).
        """
        if hasattr(self, "_graph_store"):
            return self._graph_store
        found = None
        url = graph_store_url_for(self.update_url) or graph_store_url_for(self.query_url)
        if url is not None:
            try:
                request = urllib.request.Request(url, method="HEAD")
                with urllib.request.urlopen(request, timeout=TIMEOUT) as response:
                    if response.headers.get("Server", "").startswith("Oxigraph/"):
                        found = url
            except urllib.error.HTTPError:
                pass  # no Graph Store there: the chunked import
            except (OSError, ValueError, http.client.HTTPException) as exc:
                raise EndpointError(f"cannot reach SPARQL endpoint {url}: {exc}; nothing was imported") from exc
        self._graph_store = found
        return found

    def _store_load(self, url: str, quads: list[Quad]) -> None:
        """All the quads in one Graph Store request, one transaction on the server: all or nothing.

        Raises:
            EndpointError: nothing landed (the server refused), or the answer was lost, and then
                all landed or none did; saying which, and that importing again is safe.
        """
        body = serialize(quads, format=RdfFormat.N_QUADS)
        # A large load takes the server seconds per 100k quads: the deadline grows with it.
        timeout = max(TIMEOUT, len(quads) / 5_000)
        request = urllib.request.Request(url, data=body, method="POST",
                                         headers={"Content-Type": "application/n-quads"})
        try:
            with urllib.request.urlopen(request, timeout=timeout) as response:
                _read_until(response, time.monotonic() + timeout, url)
        except urllib.error.HTTPError as exc:
            detail = exc.read(300).decode("utf-8", "replace").strip().splitlines()
            raise EndpointError(f"{url} refused the import (HTTP {exc.code}: {detail[0] if detail else exc.reason}); "
                                f"nothing was imported") from exc
        except (OSError, ValueError, http.client.HTTPException, EndpointError) as exc:
            raise EndpointError(
                f"import interrupted: {url} loads it in one transaction, so all {len(quads):,} quads landed or none "
                f"did; import the same data again to be sure (what landed is not doubled): {exc}"
            ) from exc

    def _chunked_load(self, quads: list[Quad]) -> None:
        """An import too large for one update, in updates of `ATOMIC_LOAD_LIMIT` quads, each all
        or nothing. RDF is a set, so importing the same data again resumes it: what landed is
        not doubled. (Staging it all in a graph and moving it in one update would make it atomic,
        but Oxigraph server's move takes minutes where the chunks take seconds.)

        Raises:
            EndpointError: saying exactly what landed and how to finish.
        """
        landed = 0
        for batch in chunked(quads, ATOMIC_LOAD_LIMIT):
            try:
                self.add(batch)
            except EndpointError as exc:
                # An HTTP error is the server's refusal (nothing of the batch landed); a lost
                # connection leaves the batch's fate unknown (the server applies it whole or not).
                fate = "did not land" if " answered HTTP " in str(exc) else "landed whole or not at all"
                raise EndpointError(
                    f"import stopped: {landed:,} of {len(quads):,} quads landed, the next {len(batch):,} {fate}; "
                    f"import the same data again to finish (what landed is not doubled): {exc}"
                ) from exc
            landed += len(batch)

    def clear(self) -> None:
        # The brain's graphs only (see `_all_quads`): CLEAR ALL would take the endpoint's own
        # graphs (Virtuoso's schema graph among them) and other clients' data with it.
        self.update("DELETE { GRAPH ?g { ?s ?p ?o } } WHERE { GRAPH ?g { ?s ?p ?o } "
                    f"FILTER STRSTARTS(STR(?g), {Literal(BRAIN_GRAPHS)}) }}")

    def count(self) -> int:
        rows = self.select(
            f"SELECT (COUNT(*) AS ?n) WHERE {{ GRAPH ?g {{ ?s ?p ?o }} FILTER STRSTARTS(STR(?g), ?ns) {_NOT_TALLIES} }}",
            {"ns": Literal(BRAIN_GRAPHS)},
        )
        return int(rows[0]["n"].value) if rows else 0

    def close(self) -> None:
        # A tidy-up still to send, or an unwaited answer still to read. A server gone by now
        # loses only the tidy-up: a racing writer's second label may stay, and every reader
        # shows the least (what the tidy-up would keep). So closing does not fail for it.
        try:
            if self._tidy:
                self._send_tidy()
            self._connections.settle()
        except EndpointError:
            pass
        finally:
            self._connections.close()


# A connection's key: the thread using it, and the server's scheme, host and port.
Key = tuple[int, str, str, int | None]


class Connections:
    """One kept-alive HTTP connection per server (query and update URLs may name two), reused by
    every request: a new TCP connection and urllib's machinery cost more than a small query's
    evaluation on loopback. A connection the server closed while idle (keep-alive timeouts,
    restarts) is opened again once; a failure on a new connection is reported. A connection is
    never shared between threads (the robot's senses may ask from their own).

    A request sent unwaited (``wait=False``: an update nothing waits for) leaves its answer on the
    connection; it is read before that connection's next request (`settle`), and a failure is
    reported there."""

    def __init__(self) -> None:
        self._open: dict[Key, http.client.HTTPConnection] = {}
        # Per connection, the unwaited request whose answer is not read yet: (url, body, headers).
        self._unread: dict[Key, tuple[str, bytes, dict[str, str]]] = {}
        self._oxigraph: set[tuple[str, str, int | None]] = set()  # servers that said they are Oxigraph

    def is_oxigraph(self, url: str) -> bool:
        """Whether the server at ``url`` said it is Oxigraph (its ``Server`` header) in an answer."""
        parsed = urlparse(url)
        return (parsed.scheme, parsed.hostname or "", parsed.port) in self._oxigraph

    def post(self, url: str, body: bytes, headers: dict[str, str], deadline: float, wait: bool = True) -> bytes:
        """The answer's body to a POST, read until `deadline` (nothing, not waited for, when not
        ``wait``: read before the connection's next request).

        Raises:
            EndpointError: the server answered an HTTP error, too much, or too slowly (this
                request's, or an unwaited one's before it).
            OSError, http.client.HTTPException: the connection failed (the caller says so).
        """
        parsed = urlparse(url)
        key = (threading.get_ident(), parsed.scheme, parsed.hostname or "", parsed.port)
        self._settle(key, deadline)
        return self._post(key, parsed, url, body, headers, deadline, wait)

    def _settle(self, key: Key, deadline: float) -> None:
        """Reads the answer of the unwaited request on this connection, if any. A connection that
        failed meanwhile (a restarted server) sends it again, waited: what the brain writes
        lands once however often it is sent."""
        unread = self._unread.pop(key, None)
        if unread is None:
            return
        url, body, headers = unread
        connection = self._open.get(key)
        try:
            if connection is None:
                raise ConnectionError("no connection")
            self._answer(key, connection.getresponse(), url, deadline)
        except Deadlocked:
            self._post(key, urlparse(url), url, body, headers, deadline, True)
        except EndpointError:
            raise
        except (OSError, http.client.HTTPException):
            self.drop(key)
            self._post(key, urlparse(url), url, body, headers, deadline, True)

    def settle(self) -> None:
        """Reads every unwaited answer of this thread's connections."""
        for key in [k for k in self._unread if k[0] == threading.get_ident()]:
            self._settle(key, time.monotonic() + TIMEOUT)

    def _post(self, key: Key, parsed: ParseResult, url: str, body: bytes, headers: dict[str, str], deadline: float,
              wait: bool) -> bytes:
        for victim in range(DEADLOCK_RETRIES + 1):
            try:
                return self._post_once(key, parsed, url, body, headers, deadline, wait)
            except Deadlocked:
                if victim == DEADLOCK_RETRIES or time.monotonic() > deadline:
                    raise
                time.sleep(0.02 * 2 ** victim)  # the other transaction finishes meanwhile
        raise AssertionError("unreachable")

    def _post_once(self, key: Key, parsed: ParseResult, url: str, body: bytes, headers: dict[str, str],
                   deadline: float, wait: bool) -> bytes:
        target = (parsed.path or "/") + (f"?{parsed.query}" if parsed.query else "")
        for attempt in (0, 1):
            connection = self._open.get(key)
            reused = connection is not None
            if connection is None:
                kind = http.client.HTTPSConnection if parsed.scheme == "https" else http.client.HTTPConnection
                connection = self._open[key] = kind(parsed.hostname, parsed.port, timeout=TIMEOUT)
            try:
                connection.request("POST", target, body, headers)
                if not wait:
                    self._unread[key] = (url, body, headers)
                    return b""
                response = connection.getresponse()
            except (ConnectionError, http.client.RemoteDisconnected, http.client.CannotSendRequest) as exc:
                self.drop(key)
                # A kept connection the server closed since its last answer: once more, anew.
                # (Re-sending is safe: what the brain writes lands once however often it is sent.)
                if reused and attempt == 0 and not isinstance(exc, ConnectionRefusedError):
                    continue
                raise
            except BaseException:
                self.drop(key)
                raise
            return self._answer(key, response, url, deadline)
        raise AssertionError("unreachable")

    def _answer(self, key: Key, response: http.client.HTTPResponse, url: str, deadline: float) -> bytes:
        try:
            if response.status >= 300:
                detail = response.read(300).decode("utf-8", "replace").strip().splitlines()
                reason = detail[0] if detail else response.reason
                error = Deadlocked if response.status == 500 and any(m in reason for m in DEADLOCK_MARKS) else EndpointError
                raise error(f"{url} answered HTTP {response.status}: {reason}")
            data = _read_until(response, deadline, url)
            response.read()  # the end of the answer read: the connection is ready for the next
        except BaseException:
            self.drop(key)  # a half-read answer leaves the connection unusable
            raise
        if response.will_close:
            self.drop(key)
        if (response.getheader("Server") or "").startswith("Oxigraph/"):
            self._oxigraph.add(key[1:])
        return data

    def drop(self, key: Key) -> None:
        self._unread.pop(key, None)
        connection = self._open.pop(key, None)
        if connection is not None:
            connection.close()

    def close(self) -> None:
        for key in list(self._open):
            self.drop(key)


def _kind(answer: object) -> str:
    return "boolean" if isinstance(answer, QueryBoolean) else "rows" if isinstance(answer, QuerySolutions) else "graph"


def _read_until(response, deadline: float, url: str) -> bytes:
    """The body, read in pieces, refused past `MAX_ANSWER` bytes or after the deadline."""
    parts, size = [], 0
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            raise EndpointError(f"{url} did not answer within {TIMEOUT:.0f} s")
        # Each read waits at most TIMEOUT for a byte; a server that drips bytes is caught here.
        piece = response.read1(65536)
        if not piece:
            return b"".join(parts)
        size += len(piece)
        if size > MAX_ANSWER:
            raise EndpointError(f"{url} answered more than {MAX_ANSWER // (1024 * 1024)} MB: refused")
        parts.append(piece)


def open_sparql(location: str, create: bool = True) -> SparqlBackend:
    """The endpoint at ``QUERY_URL`` or ``QUERY_URL|UPDATE_URL``, asked once to check it answers.

    Raises:
        EndpointError: a URL is malformed, or the endpoint does not answer.
    """
    query_url, sep, update_url = location.partition("|")
    for url in (query_url, update_url) if sep else (query_url,):
        try:
            parsed = urlparse(url)
            parsed.port  # noqa: B018 - reading it checks the port
        except ValueError as exc:
            raise EndpointError(f"{url} is not a URL: {exc}") from None
        if parsed.scheme not in ("http", "https") or not parsed.hostname:
            raise EndpointError(f"{url} is not an http(s) URL with a host")
    backend = SparqlBackend(query_url, update_url if sep else update_url_for(query_url))
    # Fail now, with the URL, rather than at the first capture.
    backend.ask("ASK { ?s ?p ?o }")
    return backend
