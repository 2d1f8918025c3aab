"""English morphology from lemminflect's tables and inflect, cached.

Lemmas and inflections come from lemminflect's tables, read by ``lemma_tables`` without importing
lemminflect (and numpy); lemminflect itself is imported only for a form its tables lack. inflect
costs seconds to import and is imported only for ``plural`` and ``with_article``.
"""

from __future__ import annotations

from functools import lru_cache


@lru_cache(maxsize=65536)
def lemmas(word: str) -> dict[str, tuple[str, ...]]:
    """The dictionary lemmas of a word by part of speech (empty for unknown words)."""
    from leolani_cli.language import lemma_tables

    return lemma_tables.lemmas(word)


def is_known(word: str) -> bool:
    """True when the English lexicon knows the word (unknown words are taken for names)."""
    return bool(lemmas(word))


def can_be_verb(word: str) -> bool:
    """True when the word has a verb reading."""
    found = lemmas(word)
    return "VERB" in found or "AUX" in found


def can_be_noun(word: str) -> bool:
    """True when the word can be a noun, or is unknown (a name)."""
    found = lemmas(word)
    return not found or "NOUN" in found or "PROPN" in found or "PRON" in found


def is_adjective(word: str) -> bool:
    """True when the word has an adjective reading."""
    return "ADJ" in lemmas(word)


@lru_cache(maxsize=65536)
def verb_lemma(word: str) -> str:
    """The verb lemma ("likes" -> "like", "been" -> "be"); the word itself when unknown."""
    found = lemmas(word)
    for pos in ("VERB", "AUX"):
        if pos in found:
            return found[pos][0]
    return word


@lru_cache(maxsize=65536)
def inflections(lemma: str, tag: str) -> tuple[str, ...]:
    """The inflected forms of a lemma for a Penn tag (VBZ, VBD, VBN, VBG, NNS)."""
    from leolani_cli.language import lemma_tables

    try:
        return tuple(lemma_tables.inflection(lemma, tag)) or ()
    except Exception:  # lemminflect raises on odd input (digits, symbols): no form
        return ()


def is_gerund(word: str) -> bool:
    """True for an -ing form of a verb ("washing")."""
    return word.endswith("ing") and can_be_verb(word) and verb_lemma(word) != word


def is_participle(word: str) -> bool:
    """True for a past participle distinct from the lemma ("heard", "seen", "called")."""
    if not can_be_verb(word):
        return False
    lemma = verb_lemma(word)
    return lemma != word and word in inflections(lemma, "VBN")


def verb_form(word: str) -> str:
    """"base", "third", "past" or "other" for a verb form."""
    lemma = verb_lemma(word)
    if word in inflections(lemma, "VBD"):
        return "past"
    if word == lemma:
        return "base"
    if word in inflections(lemma, "VBZ"):
        return "third"
    return "other"


def third_person(lemma: str) -> str:
    """The third person singular present ("like" -> "likes", "be" -> "is")."""
    if lemma == "be":
        return "is"
    if lemma == "have":
        return "has"
    forms = inflections(lemma, "VBZ")
    return forms[0] if forms else lemma + "s"


def past_participle(lemma: str) -> str:
    """The past participle ("see" -> "seen")."""
    forms = inflections(lemma, "VBN")
    return forms[0] if forms else lemma + "ed"


def gerund(lemma: str) -> str:
    """The -ing form ("laugh" -> "laughing")."""
    forms = inflections(lemma, "VBG")
    return forms[0] if forms else lemma + "ing"


@lru_cache(maxsize=65536)
def singular(word: str) -> str:
    """The singular of a noun ("rabbits" -> "rabbit"); unknown words stay as they are."""
    found = lemmas(word)
    if "NOUN" in found:
        lemma = found["NOUN"][0]
        # lemminflect lemmatises some plural-only nouns oddly; keep words that are their own lemma
        return lemma
    return word


def is_plural_noun(word: str) -> bool:
    """True for a plural noun form ("cats", "people")."""
    if word in ("people", "children", "men", "women"):
        return True
    found = lemmas(word)
    return "NOUN" in found and found["NOUN"][0] != word and word.endswith("s")


@lru_cache(maxsize=1)
def _inflect():
    import inflect

    return inflect.engine()


def plural(noun: str, count: int = 2) -> str:
    """The noun in the number the count asks for ("person", 2 -> "people")."""
    if count == 1:
        return noun
    words = noun.split(" ")
    if not words[-1]:  # inflect rejects an empty word (a label "-" reaches here as " ")
        return noun
    words[-1] = _inflect().plural_noun(words[-1]) or words[-1]
    return " ".join(words)


def with_article(noun: str) -> str:
    """The noun with its indefinite article ("rabbit" -> "a rabbit", "owl" -> "an owl")."""
    return _inflect().a(noun)
