"""A fresh copy of a kept benchmark brain in a fraction of a second, the original untouched.

`bench_dialogue.py` and `bench_brain.py` write into the brains they time (the transcripts'
captures, the timed captures), so timing a kept brain in place times a brain that grows from run
to run, and copying 15 GB for each run takes minutes. Oxigraph's backup is a RocksDB checkpoint:
opened read-only, the store's immutable files are hard-linked into the copy (same file system),
so the copy is made in milliseconds and shares the original's page cache.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from pyoxigraph import Store

from brain_store.backends import folding
from brain_store.backends.oxigraph_store import FOLDED_LAYOUT, MARKER, STORE_DIR
from brain_store.tallies import FILE as TALLIES


def snapshot(brain: str | Path, target: str | Path) -> str:
    """Copies the embedded brain at ``brain`` to ``target`` (which must not exist); returns it."""
    source, copy = Path(brain), Path(target)
    copy.mkdir(parents=True)
    Store.read_only(str(source / STORE_DIR)).backup(str(copy / STORE_DIR))
    for name in (MARKER, TALLIES):
        if (source / name).exists():
            shutil.copy2(source / name, copy / name)
    return str(copy)


def served_copy(brain: str | Path, target: str | Path) -> str:
    """A store directory at ``target`` for ``oxigraph serve`` holding the kept brain's quads in
    their GRaSP graphs, as a remote brain keeps them: a brain of the embedded folded layout
    (`brain_store.backends.folding`) is unfolded into a fresh store (tens of seconds at 100k
    claims), one of the named layout is snapshot. Returns the store directory."""
    source = Path(brain)
    meta = json.loads((source / MARKER).read_text())
    if meta.get("layout") != FOLDED_LAYOUT:
        return str(Path(snapshot(source, target)) / STORE_DIR)
    store_dir = Path(target) / STORE_DIR
    store_dir.mkdir(parents=True)
    kept = Store.read_only(str(source / STORE_DIR))
    served = Store(str(store_dir))
    served.bulk_extend(folding.unfold(kept))
    served.optimize()
    served.flush()
    del served, kept
    return str(store_dir)
