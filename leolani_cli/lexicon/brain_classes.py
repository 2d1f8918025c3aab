"""Which class of the brain's ontology a WordNet noun falls under: Egyptian cat -> cat -> animal.

Each ontology class is anchored to one WordNet synset: the first noun sense of its label, unless
``data/class_senses.tsv`` names another (a rule as data: "table" is first a tabular array, and
the brain means furniture). A synset's class is the nearest anchored synset among it and its
hypernyms, so a class added to the ontology is found without editing any table.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from leolani_cli.lexicon.wordnet import DATA, WordNet

CLASS_SENSES = DATA / "class_senses.tsv"


class ClassSensesError(ValueError):
    """``class_senses.tsv`` is malformed: the message names the file and the line."""


@dataclass(frozen=True)
class BrainClass:
    """The brain class of a noun, with that class's ancestors (nearest first, the class itself first)."""

    name: str
    ancestors: tuple[str, ...]
    via: str  # the WordNet synset (head lemma) that matched the class's anchor


def read_class_senses(path: Path = CLASS_SENSES) -> dict[str, list[str]]:
    """The class -> synsets overrides: lines of ``class<TAB>offset<TAB>why``; ``#`` starts a comment.

    A class may stand for several synsets (one line each).

    Raises:
        ClassSensesError: a line has too few fields or an offset that is not 8 digits.
    """
    senses: dict[str, list[str]] = {}
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        fields = line.split("\t")
        if len(fields) < 3 or not (len(fields[1]) == 8 and fields[1].isdigit()):
            raise ClassSensesError(f"{path.name}:{number}: expected class<TAB>8-digit offset<TAB>why, got {line!r}")
        senses.setdefault(fields[0], []).append(fields[1])
    return senses


class BrainClasses:
    """Maps WordNet synsets onto the classes of one ontology (`brain_store.ontology.Ontology`).

    Args:
        ontology: the brain's ontology (its ``classes``, ``labels`` and ``ancestors``).
        wordnet: the noun table.
        senses: class -> synset offsets overrides (``read_class_senses()`` by default).
    """

    def __init__(self, ontology, wordnet: WordNet, senses: dict[str, list[str]] | None = None) -> None:
        self.ontology = ontology
        self.wordnet = wordnet
        senses = read_class_senses() if senses is None else senses
        self._anchors: dict[str, str] = {}
        for cls in sorted(ontology.classes):
            offsets = senses.get(cls)
            if offsets is None:
                label = ontology.labels.get(cls, cls.replace("-", " "))
                found = wordnet.senses(label)
                offsets = [found[0].offset] if found else []
            for offset in offsets:
                self._anchors.setdefault(offset, cls)

    def anchor(self, cls: str) -> str | None:
        """The synset offset a class stands for, or None when WordNet has no such noun."""
        return next((o for o, c in self._anchors.items() if c == cls), None)

    def of_synset(self, ref: str) -> BrainClass | None:
        """The brain class of a synset (offset or ImageNet id), or None when none is above it."""
        for _, synset in self.wordnet.hypernym_closure(ref):
            cls = self._anchors.get(synset.offset)
            if cls is not None:
                return BrainClass(cls, self._ancestors(cls), synset.name)
        return None

    def of_noun(self, lemma: str) -> BrainClass | None:
        """The brain class of a noun's most frequent sense that has one ("tabby" -> cat)."""
        for synset in self.wordnet.senses(lemma):
            found = self.of_synset(synset.offset)
            if found is not None:
                return found
        return None

    def _ancestors(self, cls: str) -> tuple[str, ...]:
        above = self.ontology.ancestors(cls) - {cls}
        # Nearest first: a class with more ancestors of its own is closer to ``cls``.
        ranked = sorted(above, key=lambda c: (-len(self.ontology.ancestors(c)), c))
        return (cls, *ranked)
