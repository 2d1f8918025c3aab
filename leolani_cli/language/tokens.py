"""Normalises an utterance into the tokens the grammar reads."""

from __future__ import annotations

import re

from leolani_cli.language.grammar import Grammar

# Abbreviations with inner dots ("u.k."), words with inner hyphens or apostrophes, numbers.
_TOKEN = re.compile(r"[^\W\d_]+(?:\.[^\W\d_])+\.?|[^\W_]+(?:[-'][^\W_]+)*'?")
POSSESSIVE = "'s"
MAX_TOKENS = 60  # longer input is not a dialogue turn; only its beginning is analysed


def tokenize(text: str, grammar: Grammar) -> tuple[list[str], set[str]]:
    """Splits text into lower-case tokens, expanding contractions and splitting off possessives.

    Returns:
        The tokens, and the set of (lower-cased) words written with a capital letter other than
        at the start (evidence for names).
    """
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    raw = _TOKEN.findall(text[:2000])
    capitalised = {w.lower() for i, w in enumerate(raw) if i > 0 and w[:1].isupper()}
    tokens: list[str] = []
    for word in raw:
        word = word.lower()
        if word in grammar.contractions:
            tokens.extend(grammar.contractions[word].split())
        elif word.endswith("n't") and len(word) > 3:
            tokens.extend((word[:-3], *grammar.phrases["negation_word"]))
        elif word.endswith("'s") and len(word) > 2:
            tokens.extend((word[:-2], POSSESSIVE))
        elif word.endswith("s'") and len(word) > 2:
            tokens.extend((word[:-1], POSSESSIVE))
        elif "'" in word:
            tokens.append(word.replace("'", ""))
        else:
            tokens.append(word)
        if len(tokens) >= MAX_TOKENS:
            break
    return [t for t in tokens if t], capitalised
