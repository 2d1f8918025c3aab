"""A fresh copy of a kept benchmark brain in a fraction of a second, the original untouched.

`bench_dialogue.py` and `bench_brain.py` write into the brains they time (the transcripts'
captures, the timed captures), so timing a kept brain in place times a brain that grows from run
to run, and copying 15 GB for each run takes minutes. Oxigraph's backup is a RocksDB checkpoint:
opened read-only, the store's immutable files are hard-linked into the copy (same file system),
so the copy is made in milliseconds and shares the original's page cache.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from pyoxigraph import Store

from brain_store.backends.oxigraph_store import MARKER, STORE_DIR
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
