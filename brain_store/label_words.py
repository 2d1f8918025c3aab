"""The words of entities' labels, kept so that a question names an object in fewer words than
it was told ("Who collects stamps?" finds "old stamps") without reading every claim.

A cache like the digests: kept in its own graph, ``leolaniTalk:LabelWords``, written in the same
write as the entity, left out of exports, written on import for the entities that come without,
and rebuilt from the instances by ``brain check --repair``. One quad per word,
``leolaniTalk:word-stamps leolaniTalk:names leolaniWorld:old-stamps``: the word is the subject, so
no read of an entity's own triples (``?e ?p ?o``) meets it.

The words are those of the label an entity's IRI is made from (`grasp.entity_iri`), case-folded,
split at spaces and hyphens. Only labels of more than one word are indexed: a one-word label's
entity is found by its IRI, which is the word. The language layer asks for every form it accepts
("stamp", "stamps"), so the store knows no language.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from pyoxigraph import NamedNode, Quad

from brain_store.namespaces import LTALK, LW, slug, unslug

WORDS_GRAPH = NamedNode(LTALK + "LabelWords")
NAMES = NamedNode(LTALK + "names")
_WORD = LTALK + "word-"


def label_words(label: str) -> list[str]:
    """The words a label is indexed by: case-folded, split at spaces and hyphens, each once."""
    return list(dict.fromkeys(label.replace("-", " ").casefold().split()))


def word_iri(word: str) -> NamedNode:
    """The node standing for one word of labels."""
    return NamedNode(_WORD + slug(word))


def word_quads(iri: NamedNode) -> list[Quad]:
    """The index quads of an entity: the words of the label its IRI is made from (the first label
    it was given: `grasp.entity_iri`), none for one word, which the IRI itself is."""
    if not iri.value.startswith(LW):
        return []
    words = label_words(unslug(iri.value[len(LW):]))
    if len(words) < 2:
        return []
    return [Quad(word_iri(w), NAMES, iri, WORDS_GRAPH) for w in words]


def label_word_quads(iri: NamedNode, label: str) -> list[Quad]:
    """The index quads of an entity and one of its labels, for data from elsewhere, whose IRIs
    need not be made from their labels (``leolaniWorld:obj7`` labelled "red car"): the IRI's words
    and the label's, when it has several. (The brain's own entities are named by their labels, so
    a label adds nothing; a perceived object's ``#3`` is one word.)"""
    if not iri.value.startswith(LW):
        return []  # a source (leolaniFriends:) is no object of a claim
    quads = word_quads(iri)
    words = label_words(label)
    if len(words) > 1 and set(words) != set(label_words(unslug(iri.value[len(LW):]))):
        quads += [Quad(word_iri(w), NAMES, iri, WORDS_GRAPH) for w in words]
    return quads


def named_by_iri(forms: Iterable[str]) -> list[NamedNode]:
    """The entities whose one-word label is one of these forms (their IRI is the word's)."""
    found: dict[str, NamedNode] = {}
    for form in forms:
        words = label_words(form)
        if len(words) == 1:
            found.setdefault(words[0], NamedNode(LW + slug(words[0])))
    return list(found.values())


def entities_query(groups: Sequence[Sequence[str]]) -> str:
    """A SELECT of ``?o``: the indexed entities that have, for each group, one of its words.

    Terms are written as N-Triples (``str(NamedNode)``), which escapes what could end an IRI: a
    word never becomes query syntax.
    """
    patterns, values = [], []
    for i, group in enumerate(groups):
        patterns.append(f"?w{i} <{NAMES.value}> ?o .")
        values.append(f"VALUES ?w{i} {{ {' '.join(str(word_iri(w)) for w in dict.fromkeys(group))} }}")
    return (f"SELECT DISTINCT ?o WHERE {{ {' '.join(values)} GRAPH <{WORDS_GRAPH.value}> {{ {' '.join(patterns)} }} }}")
