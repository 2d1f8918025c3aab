"""Counts kept as the brain changes: how many claims it holds and how many people it talked to.

Counting a million claims, or the partners of 150,000 chats, reads the whole brain (0.4 s and 4 s
at 1M claims), and a person asking "how many things do you know?" should not make her do that.
So a brain whose backend reports its writes (`OxigraphBackend.watch`) keeps these counts: before
each write it looks up which of the claims and chat partners the write brings are new (one bound
lookup each), and adds them once the write has landed.

Tallies are a cache, never the record: a count not known (a brain built by bulk load, data from
before tallies, a process that died with the brain open) is counted from the GRaSP graphs the
first time it is asked for, and kept from then on. An embedded brain keeps them in
``tallies.json`` beside its store, written when the brain is closed; the file is removed before
the first write of a session, so a brain left open by a crash has none and counts again. Backends
that do not report their writes (a SPARQL endpoint others also write to) count every time.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Sequence
from pathlib import Path

from pyoxigraph import Quad

from brain_store import grasp
from brain_store.backends import Backend
from brain_store.queries import P

FILE = "tallies.json"
CLAIMS = "claims"
PARTNERS = "partners"

IS_CLAIM = P + "ASK { GRAPH leolaniWorld:Claims { ?claim a gaf:Assertion } }"
HAS_CHAT_WITH = P + "ASK { GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f } }"
# What the tallies count, counted from the GRaSP graphs (when a tally is not known).
PARTNER_COUNT = P + "SELECT (COUNT(DISTINCT ?f) AS ?n) WHERE { GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f } }"


class Tallies:
    """The counts of one open brain, by name; a name absent is not known."""

    def __init__(self, backend: Backend, directory: Path | None, fresh: bool):
        self.backend = backend
        self.path = directory / FILE if directory is not None else None
        self.counts: dict[str, int] = {CLAIMS: 0, PARTNERS: 0} if fresh else self._read()
        self._changed = fresh  # since opening; then the file on disk is removed until close

    def _read(self) -> dict[str, int]:
        if self.path is None or not self.path.exists():
            return {}
        try:
            data = json.loads(self.path.read_text())
        except (OSError, ValueError):
            return {}  # unreadable: counted again when asked
        return {k: v for k, v in data.items() if isinstance(v, int)} if isinstance(data, dict) else {}

    def _touch(self) -> None:
        if not self._changed:
            self._changed = True
            if self.path is not None:
                self.path.unlink(missing_ok=True)

    def get(self, name: str, count: Callable[[], int]) -> int:
        """The tally ``name``, counted by ``count`` (and kept) when it is not known."""
        if name not in self.counts:
            self._touch()
            self.counts[name] = count()
        return self.counts[name]

    def before_write(self, quads: Sequence[Quad]) -> Callable[[], None] | None:
        """Looks up what a write brings that is new; returns what adds it once the write landed."""
        if not self.counts:
            return None
        gained: dict[str, int] = {}
        if CLAIMS in self.counts:
            claims = {q.subject for q in quads if q.predicate == grasp.A and q.object == grasp.ASSERTION
                      and q.graph_name == grasp.CLAIMS_GRAPH}
            gained[CLAIMS] = sum(1 for c in claims if not self.backend.ask(IS_CLAIM, {"claim": c}))
        if PARTNERS in self.counts:
            chats = {q.subject for q in quads if q.predicate == grasp.A and q.object == grasp.CHAT}
            actors = {q.object for q in quads if q.predicate == grasp.HAS_ACTOR and q.subject in chats}
            gained[PARTNERS] = sum(1 for f in actors if not self.backend.ask(HAS_CHAT_WITH, {"f": f}))
        if not any(gained.values()):
            return None

        def commit() -> None:
            self._touch()
            for name, n in gained.items():
                if name in self.counts:
                    self.counts[name] += n

        return commit

    def forget(self) -> None:
        """Every count unknown: the store changed in a way no write reported (a bulk load)."""
        self._touch()
        self.counts = {}

    def save(self) -> None:
        """Writes the counts beside the store (when they changed), as the brain closes."""
        if self.path is None or not self._changed or not self.path.parent.is_dir():
            return
        tmp = self.path.with_suffix(".tmp")
        try:
            tmp.write_text(json.dumps(self.counts) + "\n")
            os.replace(tmp, self.path)
        except OSError:
            pass  # a cache: counted again next time


def attach(backend: Backend, fresh: bool) -> Tallies | None:
    """The tallies of a brain over ``backend``, when the backend reports its writes; else None."""
    watch = getattr(backend, "watch", None)
    if watch is None:
        return None
    tallies = Tallies(backend, getattr(backend, "directory", None), fresh)
    watch(tallies)
    return tallies
