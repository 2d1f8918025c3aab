"""Bytes on disk of one brain's quads in the named and the folded layout, written as captures write.

    python bench/bench_layout_disk.py --brain /work/bench-brains/s6/brain-100000 [--batch 1000]

Reads every quad of a kept brain (`bench_brain.py --keep`), in its GRaSP graphs, and writes them
into two fresh stores in transactions of ``--batch`` quads (as captures write, not as a bulk load
does, whose compressed files the first compaction rewrites): once with every graph named, once
folded (`brain_store/backends/folding.py`). Each store is then reopened and flushed, so what
RocksDB keeps on disk is measured, not its write-ahead logs. Prints one JSON line a layout.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyoxigraph import Store  # noqa: E402

from brain_store.backends import folding  # noqa: E402


def _du(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file())


def write(quads: list, directory: Path, batch: int, folded: bool) -> dict:
    store = Store(str(directory))
    t0 = time.perf_counter()
    for start in range(0, len(quads), batch):
        chunk = quads[start:start + batch]
        store.extend(folding.folded(chunk) if folded else chunk)
    written = time.perf_counter() - t0
    del store
    store = Store(str(directory))  # reopened: the write-ahead logs are replayed and let go
    store.flush()
    n = len(store)
    del store
    size = _du(directory)
    return {"layout": "folded" if folded else "named", "quads": n, "write_s": round(written, 1),
            "disk_bytes": size, "bytes_a_quad": round(size / n, 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--brain", required=True, help="a kept embedded brain's directory (read only)")
    parser.add_argument("--batch", type=int, default=1000, help="quads a transaction")
    parser.add_argument("--claims", type=int, help="claims of the brain, for bytes a claim")
    args = parser.parse_args()
    source = Store.read_only(str(Path(args.brain) / "store"))
    quads = list(folding.unfold(source))
    del source
    work = Path(tempfile.mkdtemp(prefix="leolani-layout-"))
    try:
        for folded in (False, True):
            result = write(quads, work / str(folded), args.batch, folded)
            if args.claims:
                result["kb_a_claim"] = round(result["disk_bytes"] / args.claims / 1000, 2)
            print(json.dumps(result), flush=True)
            shutil.rmtree(work / str(folded), ignore_errors=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
