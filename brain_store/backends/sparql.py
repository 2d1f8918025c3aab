"""A remote brain: any SPARQL 1.1 endpoint (Oxigraph server, GraphDB, Fuseki, Virtuoso).

The location is the query URL; the update URL is derived from it (``…/query`` → ``…/update``,
GraphDB's ``…/repositories/NAME`` → ``…/repositories/NAME/statements``, otherwise the same URL),
or given explicitly as ``QUERY_URL|UPDATE_URL``. Each capture is one SPARQL update request, which
SPARQL 1.1 servers apply atomically.
"""

from __future__ import annotations

import http.client
import os
import time
import urllib.error
import urllib.request
from collections.abc import Mapping, Sequence
from urllib.parse import urlencode, urlparse

from pyoxigraph import (
    DefaultGraph, Literal, Quad, QueryBoolean, QueryResultsFormat, QuerySolutions, RdfFormat, Store, parse,
    parse_query_results, serialize,
)

from brain_store.backends.base import Row, Term, _prefix_arg, bind_values, chunked, first_per_key
from brain_store.errors import EndpointError, FormatError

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
MAX_ANSWER = 512 * 1024 * 1024  # bytes of one answer: more is refused, not held in memory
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

    def _post(self, url: str, field: str, text: str, accept: str | None = None) -> bytes:
        # The SPARQL 1.1 protocol's form-encoded POST (``query=`` or ``update=``): every server
        # takes it (Virtuoso 7 ignores a bare ``application/sparql-query`` body).
        headers = {"Content-Type": "application/x-www-form-urlencoded; charset=utf-8"}
        if accept:
            headers["Accept"] = accept
        body = urlencode({field: text}).encode("ascii")
        request = urllib.request.Request(url, data=body, headers=headers, method="POST")
        deadline = time.monotonic() + TIMEOUT
        try:
            with urllib.request.urlopen(request, timeout=TIMEOUT) as response:
                return _read_until(response, deadline, url)
        except urllib.error.HTTPError as exc:
            detail = exc.read(300).decode("utf-8", "replace").strip().splitlines()
            reason = detail[0] if detail else exc.reason
            raise EndpointError(f"{url} answered HTTP {exc.code}: {reason}") from exc
        except urllib.error.URLError as exc:
            raise EndpointError(f"cannot reach SPARQL endpoint {url}: {exc.reason}") from exc
        except (TimeoutError, OSError, ValueError) as exc:
            raise EndpointError(f"cannot reach SPARQL endpoint {url}: {exc}") from exc
        except http.client.HTTPException as exc:
            raise EndpointError(f"{url} does not answer as an HTTP server: {type(exc).__name__}") from exc

    def _query(self, query: str) -> object:
        data = self._post(self.query_url, "query", query, "application/sparql-results+json")
        try:
            return parse_query_results(data, format=QueryResultsFormat.JSON)
        except (SyntaxError, ValueError) as exc:
            raise EndpointError(f"{self.query_url} answered with unreadable results: {exc}") from exc

    def update(self, update: str) -> None:
        self._post(self.update_url, "update", update)

    def add(self, quads: Sequence[Quad], first_values: Sequence[Quad] = ()) -> None:
        first = first_per_key(first_values)
        operations = ([insert_data(quads)] if quads else []) + ([insert_first_values(first)] if first else [])
        if not operations:
            return
        self.update(" ;\n".join(operations))  # one request: all of it or nothing
        if first:
            # A server whose updates see a snapshot (Oxigraph server does) lets two writers that
            # give one new entity its first value at once both pass the FILTER. Once its own
            # write has landed, each writer removes every value but the least, so the last to
            # finish sees both and the entity is left with one, whichever order they came in.
            self.update(keep_least_values(first))

    def select(self, query: str, bindings: Mapping[str, Term] | None = None) -> list[Row]:
        solutions = self._query(bind_values(query, bindings))
        if not isinstance(solutions, QuerySolutions):
            raise EndpointError(f"{self.query_url} answered a SELECT with a {_kind(solutions)}, not rows")
        names = [v.value for v in solutions.variables]
        rows = []
        for solution in solutions:
            rows.append({n: solution[n] for n in names if solution[n] is not None})
        return rows

    def ask(self, query: str, bindings: Mapping[str, Term] | None = None) -> bool:
        answer = self._query(bind_values(query, bindings))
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
            "SELECT ?g ?s ?p ?o WHERE { GRAPH ?g { ?s ?p ?o } FILTER STRSTARTS(STR(?g), ?ns) }",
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
            "SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } FILTER STRSTARTS(STR(?g), ?ns) }",
            {"ns": Literal(BRAIN_GRAPHS)},
        )
        return int(rows[0]["n"].value) if rows else 0

    def close(self) -> None:
        pass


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
