"""Normalises an utterance into the tokens the grammar reads."""

from __future__ import annotations

import re

from leolani_cli.language.grammar import Grammar

# Abbreviations with inner dots ("u.k."), words with inner hyphens or apostrophes, numbers.
_TOKEN = re.compile(r"[^\W\d_]+(?:\.[^\W\d_])+\.?|[^\W_]+(?:[-'][^\W_]+)*'?")
POSSESSIVE = "'s"
MAX_TOKENS = 60  # longer input is not a dialogue turn; only its beginning is analysed


_SEGMENT_END = re.compile(r"[.;:!?()\"]")
_WORD = re.compile(r"[\w'-]+")
MAX_ITEM_WORDS = 3  # an item of a list is a short noun phrase ("Hindi", "the old piano")


def list_commas(text: str, grammar: Grammar) -> str:
    """ "Hindi, Tamil and English": the commas of an enumeration join its items as its final
    conjunction does, so that the grammar sees every item ("hindi and tamil and english").

    A comma is a list separator when the words after it, up to the next comma, are a short item,
    and the list goes on through short items to an item joined by "and"/"or" ("A, B, C and D";
    "A, B, and C"). A comma after an opener ("Well, Ana and Ivo came", "Yesterday, ...") is not.
    """
    if "," not in text:
        return text
    conjunctions = grammar.words["conjunctions"]
    openers = grammar.words["interjections"] | grammar.words["time_adverbs"] | grammar.words["fillers"] \
        | set(grammar.certainty_adverbs) | {p for p in grammar.words["discourse_phrases"] if " " not in p}
    out: list[str] = []
    for sentence in re.split(r"(?<=[.;:!?])", text):
        pieces = sentence.split(",")
        if len(pieces) < 2:
            out.append(sentence)
            continue
        joined = pieces[0]
        for k in range(1, len(pieces)):
            before = _WORD.findall(pieces[k - 1].lower())
            conjunction = _list_end(pieces[k:], conjunctions)
            if conjunction and before and before[-1] not in openers:
                joined += f" {conjunction} " + pieces[k]
            else:
                joined += "," + pieces[k]
        out.append(joined)
    return "".join(out)


def _list_end(pieces: list[str], conjunctions) -> str | None:
    """The conjunction that ends the list the pieces go on, or None when they are no list's rest."""
    for piece_index, piece in enumerate(pieces):
        piece = piece.rstrip().rstrip(".;:!?")  # the sentence's own end is no break in the list
        if _SEGMENT_END.search(piece):
            return None
        words = _WORD.findall(piece.lower())
        joins = [i for i, w in enumerate(words) if w in conjunctions]
        if not joins:
            if not 0 < len(words) <= MAX_ITEM_WORDS:
                return None
            continue
        first = joins[0]
        # "A, B and C" (an item, then the conjunction and one more item) or "A, B, and C"
        if first > MAX_ITEM_WORDS or (first == 0 and piece_index == 0) or first == len(words) - 1:
            return None
        return words[first]
    return None


def tokenize(text: str, grammar: Grammar) -> tuple[list[str], set[str]]:
    """Splits text into lower-case tokens, expanding contractions and splitting off possessives.

    Returns:
        The tokens, and the set of (lower-cased) words written with a capital letter other than
        at the start (evidence for names).
    """
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    text = list_commas(text, grammar)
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
