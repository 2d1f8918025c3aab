"""Spelling errors in typed words, corrected against the grammar's own verbs.

"Pavel liks reggae" has no verb the grammar knows; the closest form of a verb of the lexicon
("likes") is found with rapidfuzz's normalised Indel similarity. A close match is taken as it is;
a less close one is a guess the dialogue confirms ("Do you mean 'likes'?").
"""

from __future__ import annotations

from dataclasses import dataclass

from leolani_cli.language import morphology as morph
from leolani_cli.language.grammar import Grammar

# Similarity (0..100) from which a correction is certain, and below which there is none.
CERTAIN = 92.0
POSSIBLE = 75.0
MIN_LENGTH = 3  # shorter words are too often something else ("u", "ok")

_FORMS: dict[int, tuple[str, ...]] = {}


@dataclass(frozen=True)
class Correction:
    """A typed word and the word it was taken for; ``certain`` when no confirmation is needed."""

    typed: str
    corrected: str
    certain: bool


def verb_forms(grammar: Grammar) -> tuple[str, ...]:
    """Every form (base, third person, past) of the verbs the lexicon names."""
    key = id(grammar)
    if key not in _FORMS:
        lemmas = set(grammar.words.get("common_verbs", ())) | set(grammar.cognition) | set(grammar.saying)
        lemmas |= {w for w in grammar.sentiment if morph.can_be_verb(w)}
        for members in grammar.verb_classes.values():
            lemmas |= {w for w in members if morph.can_be_verb(w)}
        lemmas |= {p.split("-")[0] for p in grammar.predicate_classes if morph.can_be_verb(p.split("-")[0])}
        forms = set()
        for lemma in lemmas:
            forms.add(lemma)
            forms.add(morph.third_person(lemma))
            forms.update(morph.inflections(lemma, "VBD"))
        _FORMS[key] = tuple(sorted(forms))
    return _FORMS[key]


def correct(tokens: list[str], capitalised: set[str], grammar: Grammar) -> tuple[list[str], list[Correction]]:
    """The tokens with misspelt verbs corrected, and the corrections made.

    Only words the English lexicon does not know, written in lower case and not first (a name
    starts a sentence), are candidates: names and known words are never "corrected".
    """
    out, corrections = list(tokens), []
    forms = verb_forms(grammar)
    for i, word in enumerate(tokens):
        if i == 0 or len(word) < MIN_LENGTH or not word.isalpha() or word in capitalised or morph.is_known(word):
            continue
        from rapidfuzz import fuzz, process  # on first use: most utterances have no unknown word to correct

        match = process.extractOne(word, forms, scorer=fuzz.ratio, score_cutoff=POSSIBLE)
        if match is None:
            continue
        out[i] = match[0]
        corrections.append(Correction(word, match[0], match[1] >= CERTAIN))
    return out, corrections
