"""What the clause grammar and the question grammar share: reading modes, raw triples, the parser's face.

`clauses` parses declarative clauses and hands embedded questions ("do you know what a dog is") to
`questions`; `questions` brings questions into declarative order and hands them back to a clause
parser. Both import this module, and neither imports the other's module for its types.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Protocol

from leolani_cli.language.grammar import Grammar
from leolani_cli.language.perspective import Stance
from leolani_cli.language.phrases import NounPhrase


class Mode(enum.Enum):
    """How a clause is read: as a statement, or as a question of some kind."""

    STATEMENT = "statement"
    YES_NO = "yes-no"  # copular yes/no questions put the possessed attribute first
    WH = "wh"
    WH_PLACE = "wh-place"  # "where": the attribute stays with its owner ("lenka-friend be ?")


@dataclass
class RawTriple:
    """A triple of noun phrases, before they become the brain's elements."""

    subject: NounPhrase
    predicate: str
    object: NounPhrase


class ClauseGrammar(Protocol):
    """The clause parser as the question grammar uses it (`clauses.ClauseParser`)."""

    g: Grammar
    w: dict[str, frozenset[str]]
    stance: Stance

    def parse(self, tokens: list[str], mode: Mode = Mode.STATEMENT,
              place_wh: bool = False) -> list[RawTriple] | None: ...

    def is_aux(self, word: str) -> bool: ...

    def is_pronoun(self, word: str) -> bool: ...

    def is_determiner(self, word: str) -> bool: ...

    def find_verb(self, tokens: list[str]) -> int | None: ...

    def copular_subject_end(self, tokens: list[str]) -> int | None: ...

    def time_phrase(self, tokens: list[str], i: int) -> int: ...
