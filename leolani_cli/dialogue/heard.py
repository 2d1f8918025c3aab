"""How sure the dialogue can be of a name it heard: the confidence of the name's own words.

A speech recogniser gives each word its own confidence. A name is the word it is least sure of
("I hope I am correct and your name is: Selene."), but a sentence may also hold an unsure word
that is not the name; so a heard name is as certain as the words that make it up, and only
where those words cannot be found (typed text, a recogniser without per-word confidences) as
certain as the whole utterance.
"""

from __future__ import annotations

from leolani_cli.dialogue.port import HeardWord, Utterance


def _plain(word: str) -> str:
    """A word as compared: case and the punctuation a recogniser writes around it folded."""
    return "".join(c for c in word.casefold() if c.isalnum())


def name_words(words: tuple[HeardWord, ...], name: str) -> tuple[HeardWord, ...]:
    """The heard words that spell the name, in order (the last place they occur); () when none do."""
    wanted = [p for p in (_plain(part) for part in name.split()) if p]
    plain = [_plain(w.text) for w in words]
    if not wanted:
        return ()
    for start in range(len(words) - len(wanted), -1, -1):
        # A name may also be heard as one word with its parts run together ("Anna-Maria").
        if plain[start:start + len(wanted)] == wanted:
            return words[start:start + len(wanted)]
    joined = "".join(wanted)
    for index in range(len(words) - 1, -1, -1):
        if plain[index] == joined:
            return words[index:index + 1]
    return ()


def name_confidence(utterance: Utterance, name: str) -> float:
    """The recogniser's confidence in a name said in an utterance: that of its least certain word.

    Without the name's words (typed text, or no per-word confidences), the utterance's own.
    """
    found = name_words(utterance.words, name)
    return min(w.confidence for w in found) if found else utterance.confidence
