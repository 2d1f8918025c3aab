"""The default backends: Oxigraph embedded on disk, and Oxigraph in memory.

An embedded brain is a directory holding a marker file (``leolani-brain.json``) and the Oxigraph
store (``store/``). Only one process opens it at a time: Oxigraph's RocksDB takes an exclusive
lock, and opening it read-only while another process writes is undefined behaviour in Oxigraph, so
a second process waits up to `BUSY_WAIT` seconds for the lock and then fails with `BrainBusy`. To
share one brain between processes, serve it (``oxigraph serve``) and open it by URL.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

from pyoxigraph import Quad, QueryBoolean, RdfFormat, Store, parse, serialize

from brain_store.backends import folding
from brain_store.backends.base import Row, Term, _prefix_arg, bind_values, first_per_key
from brain_store.errors import BrainBusy, BrainCorrupt, BrainError, BrainNotFound, FormatError

MARKER = "leolani-brain.json"
STORE_DIR = "store"
FORMAT_VERSION = 1
# The marker's "layout" of a brain whose bookkeeping graphs are kept in the default graph
# (`brain_store.backends.folding`); a brain made before it has none and keeps them named.
FOLDED_LAYOUT = "folded"
BUSY_WAIT = 3.0


class OxigraphBackend:
    """A pyoxigraph `Store`, on disk or in memory."""

    def __init__(self, store: Store, name: str, location: str, directory: Path | None = None,
                 folded: bool = True):
        self.store = store
        # Whether the two bookkeeping graphs live in the default graph (`folding`): the brain's
        # queries and writes are translated at this boundary, and nothing above it knows.
        self.folded = folded
        self.name = name
        self.location = location
        self.sole_writer = True  # on disk, RocksDB's lock keeps every other process out
        # Where the brain may keep caches beside its store (None in memory), and who is told of
        # each write (`brain_store.tallies`): being the sole writer, it sees every change.
        self.directory = directory
        self._watcher = None

    @property
    def watcher(self):
        """Who is told of every write (None: nobody)."""
        return self._watcher

    def watch(self, watcher) -> None:
        """Tells ``watcher`` of every write: ``before_write(quads)`` before it (returning what to
        do once it landed, or None), ``forget()`` after a change it cannot follow, ``save()`` at
        close."""
        self._watcher = watcher

    def add(self, quads: Sequence[Quad], first_values: Sequence[Quad] = ()) -> None:
        if first_values:
            # The sole writer (RocksDB's lock, or one process in memory): what it reads here no
            # other writer can change before the write below.
            graph = folding.fold_graph if self.folded else (lambda g: g)
            quads = [*quads, *(q for q in first_per_key(first_values)
                               if next(self.store.quads_for_pattern(q.subject, q.predicate, None, graph(q.graph_name)),
                                       None) is None)]
        landed = self._watcher.before_write(quads) if self._watcher is not None else None
        # Store.extend is one transaction: all the quads land or none do.
        try:
            self.store.extend(folding.folded(quads) if self.folded else quads)
        except OSError as exc:
            raise BrainError(f"cannot write to brain {self.location}: {exc}") from exc
        if landed is not None:
            landed()

    def _query(self, query: str, bindings: Mapping[str, Term] | None):
        return self.store.query(bind_values(folding.fold_query(query) if self.folded else query, bindings))

    def select(self, query: str, bindings: Mapping[str, Term] | None = None) -> list[Row]:
        solutions = self._query(query, bindings)
        names = [v.value for v in solutions.variables]
        rows = []
        for solution in solutions:
            row = {}
            for name in names:
                value = solution[name]
                if value is not None:
                    row[name] = value
            rows.append(row)
        return rows

    def ask(self, query: str, bindings: Mapping[str, Term] | None = None) -> bool:
        result = self._query(query, bindings)
        assert isinstance(result, QueryBoolean)
        return bool(result)

    def dump(self, fmt: RdfFormat, prefixes: dict[str, str] | None = None) -> bytes:
        if self.folded:
            return serialize(folding.unfold(self.store), format=fmt, **_prefix_arg(fmt, prefixes))
        return self.store.dump(format=fmt, **_prefix_arg(fmt, prefixes))

    def load(self, data: bytes, fmt: RdfFormat) -> int:
        try:
            quads = list(parse(data, format=fmt))
        except (SyntaxError, ValueError) as exc:
            raise FormatError(f"cannot parse {fmt.name} data: {exc}") from exc
        self.add(quads)
        return len(quads)

    def stored(self, quads: Iterable[Quad]) -> Iterable[Quad]:
        """The quads in the store's own layout: what `bulk_load` takes."""
        return folding.folded(quads) if self.folded else quads

    def bulk_load(self, path: str, fmt: RdfFormat) -> None:
        """Loads a large file of quads in the store's own layout (`stored`) fast, without one
        transaction (for building benchmark brains)."""
        if self._watcher is not None:
            self._watcher.forget()
        # Lenient: the file is quads this brain serialized itself (bench/build_brain.py), valid
        # already; checking each IRI again costs a third of the load. (Folding them here instead,
        # as they are read, took the load from 64k to 35k quads a second at 100k claims.)
        self.store.bulk_load(path=path, format=fmt, lenient=True)

    def optimize(self) -> None:
        """Compacts the store. A bulk load leaves many overlapping files that every lookup must
        search (about twice the cost of each lookup at 100k claims) until this runs."""
        if hasattr(self.store, "optimize"):
            self.store.optimize()

    def clear(self) -> None:
        if self._watcher is not None:
            self._watcher.forget()
        self.store.clear()

    def count(self) -> int:
        return len(self.store)

    def close(self) -> None:
        if self._watcher is not None:
            self._watcher.save()
            self._watcher = None
        if hasattr(self.store, "flush"):
            try:
                self.store.flush()
            except OSError:
                pass
        del self.store


def open_memory(location: str, create: bool = True) -> OxigraphBackend:
    return OxigraphBackend(Store(), "memory", "memory:")


def open_embedded(location: str, create: bool = True) -> OxigraphBackend:
    root = Path(location).expanduser()
    shown = str(root)
    if root.exists() and not root.is_dir():
        raise BrainCorrupt(f"{shown} is a file, not a brain directory")
    marker = root / MARKER
    half_made = False  # found without a marker, as a killed creator leaves it (before our mkdir)
    if not marker.exists():
        half_made = root.exists() and _half_made(root)
        if root.exists() and any(root.iterdir()) and not half_made:
            raise BrainCorrupt(f"{shown} is not a Leolani brain (it has no {MARKER}); nothing was changed")
        if not create and not half_made:
            raise BrainNotFound(f"no brain at {shown}")
        try:
            (root / STORE_DIR).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise BrainError(f"cannot create brain {shown}: {exc.strerror}") from exc
    else:
        try:
            meta = json.loads(marker.read_text())
        except (OSError, ValueError) as exc:
            raise BrainCorrupt(f"{shown} has an unreadable {MARKER}") from exc
        if not isinstance(meta, dict) or meta.get("format") != FORMAT_VERSION:
            raise BrainCorrupt(f"{shown} is a brain in a format this version cannot read")
        if meta.get("layout", None) not in (None, FOLDED_LAYOUT):
            raise BrainCorrupt(f"{shown} is a brain in a layout this version cannot read")
        if not (root / STORE_DIR).is_dir():
            raise BrainCorrupt(f"{shown} has no {STORE_DIR}/ directory")
    store = _open_store(root / STORE_DIR, shown)
    folded = not marker.exists() or meta.get("layout") == FOLDED_LAYOUT
    if half_made and not marker.exists():
        # A creator was killed before it wrote the marker (one creating it now holds the store's
        # lock, so this open waited and said "busy" instead). Finishing it is safe: nothing but
        # an empty or partly initialised store can be in it.
        print(f"leolani: finishing brain {shown}, whose creation was interrupted", file=sys.stderr)
    if not marker.exists():
        # Written last, so a directory without it was never a finished brain.
        tmp = root / (MARKER + ".tmp")
        tmp.write_text(json.dumps({"format": FORMAT_VERSION, "backend": "oxigraph", "layout": FOLDED_LAYOUT}) + "\n")
        os.replace(tmp, marker)
    return OxigraphBackend(store, "oxigraph", shown, root, folded=folded)


def _half_made(root: Path) -> bool:
    """Whether a directory without a marker holds only what `open_embedded` makes before it
    writes the marker: the store directory and the marker's temporary file."""
    names = {p.name for p in root.iterdir()}
    return STORE_DIR in names and names <= {STORE_DIR, MARKER + ".tmp"} and (root / STORE_DIR).is_dir()


def _open_store(path: Path, shown: str) -> Store:
    deadline = time.monotonic() + BUSY_WAIT
    while True:
        try:
            return Store(str(path))
        except RuntimeError as exc:  # RocksDB reports corruption this way
            raise BrainCorrupt(f"cannot open brain {shown}: {str(exc).splitlines()[0]}") from exc
        except OSError as exc:
            message = str(exc)
            if "lock" not in message.lower():
                raise BrainCorrupt(f"cannot open brain {shown}: {message.splitlines()[0]}") from exc
            if time.monotonic() >= deadline:
                raise BrainBusy(
                    f"brain {shown} is busy: another Leolani process has it open "
                    "(serve it with 'oxigraph serve' and use its URL to share it)"
                ) from exc
            time.sleep(0.05)
