"""Kinds of things from WordNet's hypernyms: a heron is a bird, Lisbon a city, a teddy bear a toy.

What counts as an animal, a fruit, a country or a job is WordNet 3.0's hierarchy (the packaged
table of `leolani_cli.lexicon.wordnet`), not a list: a word is of a kind when some noun sense of
it has the kind's most frequent noun sense among its hypernyms (instances included: Lisbon is an
instance of city). The kind's first sense only (or those ``data/kind_senses.tsv`` names): "country" is then a nation, not the countryside
that every city is part of.
"""

from __future__ import annotations

from functools import lru_cache

from leolani_cli.lexicon.wordnet import DATA, load_wordnet

KIND_SENSES = DATA / "kind_senses.tsv"


@lru_cache(maxsize=1)
def kind_senses() -> dict[str, frozenset[str]]:
    """``kind_senses.tsv``: the kinds meant in another sense than their first (kind -> offsets)."""
    senses: dict[str, set[str]] = {}
    for line in KIND_SENSES.read_text(encoding="utf-8").splitlines():
        fields = line.split("\t")
        if line.startswith("#") or len(fields) < 2:
            continue
        senses.setdefault(fields[0], set()).add(fields[1])
    return {k: frozenset(v) for k, v in senses.items()}


def known_noun(word: str) -> bool:
    """Whether WordNet has the word (or phrase: "teddy bear") as a noun."""
    return bool(load_wordnet().senses(word))


@lru_cache(maxsize=4096)
def noun_is_a(word: str, kind: str, first_sense: bool = False) -> bool:
    """Whether some noun sense of ``word`` falls under the first noun sense of ``kind``.

    ``first_sense``: only the word's most frequent sense counts (a rabbit is first an animal,
    though WordNet also knows it as meat).

    >>> noun_is_a("heron", "bird"), noun_is_a("teddy bear", "animal")
    (True, False)
    """
    wordnet = load_wordnet()
    kinds = kind_senses().get(kind) or {s.offset for s in wordnet.senses(kind)[:1]}
    if not kinds:
        return False
    senses = wordnet.senses(word)
    for sense in senses[:1] if first_sense else senses:
        if any(s.offset in kinds for _, s in wordnet.hypernym_closure(sense.offset)):
            return True
    return False


def kind_offsets(kind: str) -> frozenset[str]:
    """The synsets a kind means (`noun_is_a`'s: its first noun sense, or those
    ``kind_senses.tsv`` names), as WordNet offsets; empty for a word that is no noun."""
    wordnet = load_wordnet()
    return frozenset(kind_senses().get(kind) or {s.offset for s in wordnet.senses(kind)[:1]})


@lru_cache(maxsize=8192)
def hypernym_offsets(word: str) -> frozenset[str]:
    """Every synset some noun sense of ``word`` falls under, itself included: ``word`` is of a
    kind exactly when one of the kind's offsets is among them (`noun_is_a`)."""
    wordnet = load_wordnet()
    return frozenset(s.offset for sense in wordnet.senses(word) for _, s in wordnet.hypernym_closure(sense.offset))


@lru_cache(maxsize=64)
def member_lemmas(kind: str) -> frozenset[str]:
    """Every lemma of a noun sense under the kind's (the words `noun_is_a` says are of the kind,
    each as WordNet writes it, case-folded): "cat" gives "tabby", "lion", "house cat"."""
    wordnet = load_wordnet()
    kinds = kind_senses().get(kind) or {s.offset for s in wordnet.senses(kind)[:1]}
    offsets = set().union(*(wordnet.hyponym_closure(k) for k in kinds)) if kinds else set()
    return frozenset(lemma.casefold().replace("_", " ") for o in offsets for lemma in wordnet.synset(o).lemmas)
