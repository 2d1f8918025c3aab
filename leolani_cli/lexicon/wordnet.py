"""WordNet 3.0's nouns: lemmas, synsets and hypernym chains, from the table in ``data/``.

The table is derived once from Debian's ``wordnet-base`` by ``tools/derive_wordnet.py`` (see
``data/README.md`` for provenance and licence). A synset is named by its 8-digit offset, which is
also what ImageNet's class ids carry after their ``n``.
"""

from __future__ import annotations

import gzip
import marshal
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from leolani_cli.language.cache import cache_dir, write_atomically

DATA = Path(__file__).with_name("data")


@dataclass(frozen=True)
class Synset:
    """One WordNet noun sense: its offset, its lemmas (first is the head word), its hypernyms."""

    offset: str
    lemmas: tuple[str, ...]
    hypernyms: tuple[str, ...]

    @property
    def name(self) -> str:
        return self.lemmas[0]


class WordNet:
    """The noun part of WordNet, in memory.

    Args:
        synsets: every synset by offset.
        index: every lemma (case-folded) with its synsets' offsets, most frequent sense first.
    """

    def __init__(self, synsets: dict[str, str], index: dict[str, str]) -> None:
        # Lines stay text until asked for: parsing all 82,000 synsets up front costs a second.
        self._lines = synsets
        self._index = index
        self._synsets: dict[str, Synset] = {}
        self._children: dict[str, list[str]] | None = None

    def _get(self, offset: str) -> Synset:
        found = self._synsets.get(offset)
        if found is None:
            lemmas, _, hypernyms = self._lines[offset].partition("\t")
            found = self._synsets[offset] = Synset(offset, tuple(lemmas.split("|")), tuple(hypernyms.split()))
        return found

    def synset(self, ref: str) -> Synset:
        """The synset of an offset (``02124075``) or an ImageNet id (``n02124075``).

        Raises:
            KeyError: no noun synset has that offset.
        """
        offset = ref[1:] if ref[:1] == "n" else ref
        return self._get(offset)

    def senses(self, lemma: str) -> list[Synset]:
        """The noun senses of a lemma ("cat", "teddy bear"), most frequent first; [] if none."""
        key = " ".join(lemma.casefold().replace("_", " ").split())
        return [self._get(o) for o in self._index.get(key, "").split()]

    def hypernym_closure(self, ref: str) -> Iterator[tuple[int, Synset]]:
        """The synset and everything above it, nearest first, each once, with its distance."""
        start = self.synset(ref)
        seen = {start.offset}
        frontier = [start]
        depth = 0
        while frontier:
            next_frontier = []
            for synset in frontier:
                yield depth, synset
                for h in synset.hypernyms:
                    if h not in seen:
                        seen.add(h)
                        next_frontier.append(self._get(h))
            frontier = next_frontier
            depth += 1

    def hyponym_closure(self, ref: str) -> set[str]:
        """The offsets of the synset and of everything below it (instances included)."""
        children = self._hyponyms()
        found = {self.synset(ref).offset}
        frontier = list(found)
        while frontier:
            frontier = [c for o in frontier for c in children.get(o, ()) if c not in found]
            found.update(frontier)
        return found

    def _hyponyms(self) -> dict[str, list[str]]:
        if self._children is None:
            self._children = _inverted(self._lines)
        return self._children

    def hypernym_chain(self, ref: str) -> list[Synset]:
        """One path up to the root (the first hypernym at each step): Egyptian cat, domestic cat, ..."""
        chain = [self.synset(ref)]
        while chain[-1].hypernyms:
            chain.append(self._get(chain[-1].hypernyms[0]))
        return chain


def _inverted(lines: dict[str, str]) -> dict[str, list[str]]:
    """Each synset's hyponyms, from the table's hypernyms: a quarter of a second to derive, so
    kept (marshal) in the cache (`cache.cache_dir`), named by the table file's size and time."""
    kept = None
    try:
        stat = (DATA / "noun_synsets.tsv.gz").stat()
        kept = cache_dir() / f"wordnet-hyponyms-{stat.st_size}-{stat.st_mtime_ns}"
        return marshal.loads(kept.read_bytes())
    except (OSError, ValueError, EOFError, TypeError):
        pass
    children: dict[str, list[str]] = {}
    for offset, line in lines.items():
        for hypernym in line.partition("\t")[2].split():
            children.setdefault(hypernym, []).append(offset)
    if kept is not None:
        write_atomically(kept, marshal.dumps(children))
    return children


def _table(name: str) -> dict[str, str]:
    """The first column of a table mapped to the rest of each line."""
    with gzip.open(DATA / name, "rt", encoding="utf-8") as file:
        text = file.read()
    return dict(line.split("\t", 1) for line in text.splitlines() if not line.startswith("#"))


@lru_cache(maxsize=1)
def load_wordnet() -> WordNet:
    """Reads the packaged table and keeps it for the process."""
    return WordNet(_table("noun_synsets.tsv.gz"), _table("noun_index.tsv.gz"))
