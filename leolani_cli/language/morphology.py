"""English morphology: lemmas, inflections, plurals, counts and indefinite articles, cached.

Lemmas and inflections are lemminflect's, read by ``lemma_tables`` without importing lemminflect
(and numpy); lemminflect itself is imported only for a form its tables lack. The article before a
word goes by its first sound, from the CMU Pronouncing Dictionary: ``data/article_exceptions.txt``
lists the dictionary's words whose sound the spelling rules of ``grammars/en/lexicon.toml``
(``[articles]``) get wrong, so every word the dictionary knows gets its article, and a word it does
not know (a name, a new acronym) gets the rules' guess. Everything that says "a"/"an", a plural or a
count goes through this module.
"""

from __future__ import annotations

from functools import cache, lru_cache
from pathlib import Path

from leolani_cli.language import lemma_tables
from leolani_cli.language.grammar import ArticleRules, Grammar, load_grammar

ARTICLE_EXCEPTIONS = Path(__file__).resolve().parent / "data" / "article_exceptions.txt"


@lru_cache(maxsize=65536)
def lemmas(word: str) -> dict[str, tuple[str, ...]]:
    """The dictionary lemmas of a word by part of speech (empty for unknown words)."""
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
    """The third person singular present ("like" -> "likes", "be" -> "is", "have" -> "has")."""
    forms = inflections(lemma, "VBZ")
    return forms[0] if forms else lemma + "s"


@lru_cache(maxsize=65536)
def singular(word: str) -> str:
    """The noun lemma ("rabbits" -> "rabbit"); unknown words stay as they are.

    lemminflect's lemma, so "people" stays "people": the brain's labels are the lab's lemmas.
    """
    found = lemmas(word)
    return found["NOUN"][0] if "NOUN" in found else word


def is_plural_noun(word: str) -> bool:
    """True for a plural noun form ("cats", "people", "children")."""
    if word in load_grammar().plurals.values():
        return word not in load_grammar().plurals  # "fish" is its own plural, and singular too
    lemma = singular(word)
    return lemma != word and word in inflections(lemma, "NNS")


@lru_cache(maxsize=65536)
def plural(noun: str, count: int = 2) -> str:
    """A noun phrase in the number a count asks for: its head in the plural ("science fiction movies").

    The head's plural is the lexicon's ``[plurals]`` entry where English usage differs from
    lemminflect's first form ("people", not "persons"), else lemminflect's.
    """
    if count == 1:
        return _one(noun)
    words = noun.split(" ")
    head = words[-1]
    if not head:
        return noun
    irregular = load_grammar().plurals
    if is_plural_noun(head.lower()):
        return noun  # already plural ("two children", not "childrens")
    if head.lower() in irregular:
        form = irregular[head.lower()]
        words[-1] = form.capitalize() if head[:1].isupper() else form
    else:
        forms = inflections(head, "NNS")
        words[-1] = forms[0] if forms else head
    return " ".join(words)


def _one(noun: str) -> str:
    """A noun phrase for one of it: a plural head in the singular ("one person", not "one people")."""
    words = noun.split(" ")
    head = words[-1].lower()
    singulars = {form: lemma for lemma, form in load_grammar().plurals.items() if form != lemma}
    if head in singulars:
        one = singulars[head]
    elif head and is_plural_noun(head):
        one = singular(head)
    else:
        return noun
    words[-1] = one.capitalize() if words[-1][:1].isupper() else one
    return " ".join(words)


def count(number: int, noun: str) -> str:
    """A number and the noun agreeing with it ("1 person", "2 people", "0 things")."""
    return f"{number} {plural(noun, number)}"


def indefinite_article(phrase: str) -> str:
    """The indefinite article for a noun phrase by the first sound of its first word.

    "a uniform", "an hour", "a one-eyed cat", "an MRI", "a UFO", "an x-ray", "a European".
    """
    grammar = load_grammar()
    rules = grammar.articles
    return rules.vowel if starts_with_vowel_sound(phrase, grammar) else rules.consonant


def with_article(phrase: str) -> str:
    """The noun phrase after its indefinite article ("a rabbit", "an owl", "an hour")."""
    return f"{indefinite_article(phrase)} {phrase}"


def starts_with_vowel_sound(phrase: str, grammar: Grammar | None = None) -> bool:
    """True when the phrase's first word is said with a vowel sound first ("hour", "MRI", not "one")."""
    rules = (grammar or load_grammar()).articles
    words = phrase.split()
    if not words:
        return False
    token = words[0].lower()
    stripped = token.strip("\"'()[],;:!?")
    for key in (token, stripped):
        if key in _exceptions():
            return not spelled_vowel_sound(key, rules)
    # A hyphenated word the dictionary lacks is said as its parts ("one-eyed"): the first decides.
    part = stripped.split("-")[0] or stripped
    if part != stripped and part in _exceptions():
        return not spelled_vowel_sound(part, rules)
    original = words[0].strip("\"'()[],;:!?").split("-")[0]
    if _is_acronym(original, rules):
        return part[0] in rules.vowel_sound_letters
    return spelled_vowel_sound(part, rules)


def spelled_vowel_sound(word: str, rules: ArticleRules) -> bool:
    """The first sound as the lexicon's spelling rules guess it, for a lower-case word.

    ``data/article_exceptions.txt`` holds exactly the dictionary words where this guess is wrong.
    """
    if not word:
        return False
    if word[0].isdigit():
        # Numbers are said by their groups of three digits: "an 8", "an 11", "an 18,000", "a 110".
        digits = "".join(c for c in word if c.isdigit())
        return digits.startswith(rules.vowel_sound_digits) or (
            len(digits) % 3 == 2 and digits.startswith(rules.vowel_sound_teens))
    if word.startswith(rules.consonant_sound_prefixes):
        return False
    if word.startswith(rules.vowel_sound_prefixes):
        return True
    return word[0] in rules.vowel_letters


def _is_acronym(word: str, rules: ArticleRules) -> bool:
    # Capitals said letter by letter ("MRI", "FBI", "UFO", "SPQR"), unless they read as a word: a vowel
    # after a first consonant or an onset ("NASA", "SCUBA").
    if len(word) < 2 or not word.isalpha() or not word.isupper():
        return False
    lower = word.lower()
    if not any(letter in rules.vowel_letters for letter in lower):
        return True
    return lower[1] not in rules.vowel_letters and not lower.startswith(rules.word_onsets)


@cache
def _exceptions() -> frozenset[str]:
    lines = ARTICLE_EXCEPTIONS.read_text(encoding="utf-8").splitlines()
    return frozenset(line for line in lines if line and not line.startswith("#"))
