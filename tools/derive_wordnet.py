"""Derives Leolani's WordNet noun table from Debian's ``wordnet-base`` (WordNet 3.0), once.

Run it where the package is installed (``apt-get install wordnet-base``)::

    python3 tools/derive_wordnet.py /usr/share/wordnet leolani_cli/lexicon/data

It writes two gzipped tab-separated files, read by `leolani_cli.lexicon.wordnet`:

- ``noun_synsets.tsv.gz``: one line per noun synset: its 8-digit offset (ImageNet's ``n`` ids are
  ``n`` + this offset), its lemmas (``|``-separated, spaces for WordNet's underscores) and its
  hypernyms and instance hypernyms (space-separated offsets);
- ``noun_index.tsv.gz``: one line per noun lemma: the lemma and its synsets in WordNet's sense
  order (most frequent sense first).
"""

from __future__ import annotations

import gzip
import sys
from pathlib import Path


def synsets(data_noun: Path) -> list[str]:
    rows = []
    for line in data_noun.read_text(encoding="latin-1").splitlines():
        if line.startswith(" "):  # the licence header
            continue
        fields = line.split(" | ", 1)[0].split()
        offset, count = fields[0], int(fields[3], 16)
        lemmas = [fields[4 + 2 * i] for i in range(count)]
        # Adjective markers such as "(a)" follow some lemmas; none do in nouns, but stay safe.
        lemmas = [lemma.split("(")[0].replace("_", " ") for lemma in lemmas]
        at = 4 + 2 * count
        pointers = int(fields[at])
        hypernyms = []
        for i in range(pointers):
            symbol, target, pos = fields[at + 1 + 4 * i: at + 4 + 4 * i]
            if symbol in ("@", "@i") and pos == "n":
                hypernyms.append(target)
        rows.append(f"{offset}\t{'|'.join(lemmas)}\t{' '.join(hypernyms)}")
    return rows


def index(index_noun: Path) -> list[str]:
    rows = []
    for line in index_noun.read_text(encoding="latin-1").splitlines():
        if line.startswith(" "):
            continue
        fields = line.split()
        lemma, count = fields[0].replace("_", " "), int(fields[2])
        rows.append(f"{lemma}\t{' '.join(fields[-count:])}")
    return rows


def write(path: Path, header: str, rows: list[str]) -> None:
    # mtime=0: the same WordNet gives byte-identical files.
    with open(path, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as out:
        out.write(("\n".join([header, *rows]) + "\n").encode("utf-8"))
    print(f"wrote {path} ({len(rows)} rows, {path.stat().st_size / 1e6:.1f} MB)")


if __name__ == "__main__":
    source = Path(sys.argv[1] if len(sys.argv) > 1 else "/usr/share/wordnet")
    target = Path(sys.argv[2] if len(sys.argv) > 2 else "leolani_cli/lexicon/data")
    target.mkdir(parents=True, exist_ok=True)
    write(target / "noun_synsets.tsv.gz", "# offset\tlemmas\thypernyms (WordNet 3.0 nouns, Debian wordnet-base)",
          synsets(source / "data.noun"))
    write(target / "noun_index.tsv.gz", "# lemma\tsynsets in sense order (WordNet 3.0 nouns, Debian wordnet-base)",
          index(source / "index.noun"))
