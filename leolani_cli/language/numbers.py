"""Numbers said in words, of any size: "sixty", "seventy-five", "a hundred and two"."""

from __future__ import annotations

from collections.abc import Mapping, Sequence


def spoken_number(words: Sequence[str], values: Mapping[str, int], joiners: frozenset[str] = frozenset({"and", "a"})
                  ) -> tuple[int, int] | None:
    """The number the first words say, and how many words say it; None when they say none.

    Digits are a number of one word. Number words add up ("seventy five", "seventy-five"), and one
    of 100 or more multiplies what came before it ("two hundred", "a thousand"); "and" or "a" may
    join them ("a hundred and two") but neither starts nor ends one on its own.

    Args:
        words: the words, in lower case.
        values: each number word's value (the lexicon's [number_words]).
        joiners: words that may stand inside a number, or "a" before a multiplier.
    """
    if words and words[0].isdigit():
        return int(words[0]), 1
    total = current = used = 0
    seen = False
    i = 0
    while i < len(words):
        parts = words[i].split("-")
        if all(p in values for p in parts):
            for part in parts:
                value = values[part]
                if value >= 100:
                    current = max(current, 1) * value
                    if value >= 1000:
                        total, current = total + current, 0
                else:
                    current += value
            seen, i = True, i + 1
            used = i
        elif words[i] in joiners and i + 1 < len(words) and words[i + 1].split("-")[0] in values:
            i += 1
        else:
            break
    if not seen:
        return None
    if words[0] in joiners and (used < 2 or values.get(words[1].split("-")[0], 0) < 100):
        return None  # "a two": no number; "a hundred": one
    return total + current, used
