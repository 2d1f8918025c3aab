"""Who she is and who is speaking (issue 9, point 2).

Her own facts are read from ``grammars/en/self.toml`` and parsed by the grammar with her as the
speaker, so "I am a robot" is ``leolani be robot`` like any claim. They are stored in the brain as
claims whose source is herself (`self_facts`, `brain_store.selfknowledge`) and answered from it like
any other claim. A person's name is the label the brain knows them by: "What is my name?" is
answered from whom she takes the speaker for.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path

from collections.abc import Callable

from brain_store.model import Entity, Triple
from brain_store.selfknowledge import SelfFact

from leolani_cli.language import understand
from leolani_cli.language.analysis import Context
from leolani_cli.language.grammar import language_dir


@dataclass(frozen=True)
class OwnFact:
    """One of her facts: ``subject predicate object``, denied when ``negative``."""

    subject: str
    predicate: str
    object: str
    negative: bool = False
    text: str = ""  # the fact as written, for its object as said ("a robot")
    parsed: object = None  # the grammar's `TripleAnalysis`, turned into the brain's entities by `self_facts`
    perspective: object = None  # its `PerspectiveAnalysis`


@dataclass(frozen=True)
class SelfModel:
    """Her name and her facts."""

    name: str
    facts: tuple[OwnFact, ...]

    def about(self, subject: str | None, predicate: str | None, obj: str | None) -> list[OwnFact]:
        """Her facts matching a pattern (None: any)."""
        return [f for f in self.facts
                if (subject is None or f.subject == subject.casefold())
                and (predicate is None or f.predicate == predicate)
                and (obj is None or f.object == obj.casefold())]


@lru_cache(maxsize=4)
def load_self(robot: str = "leolani", path: Path | None = None) -> SelfModel:
    """Reads and parses ``self.toml`` (or the file at ``path``) once. A fact the grammar cannot
    parse is left out."""
    path = path or language_dir("en") / "self.toml"
    with path.open("rb") as file:
        data = tomllib.load(file)
    context = Context(speaker=robot, robot="")
    facts = []
    for text in data.get("facts", []):
        analysis = understand(text, context)
        for t in analysis.triples:
            if t.subject.label and t.object.label:
                facts.append(OwnFact(t.subject.label.casefold(), t.predicate, t.object.label.casefold(),
                                     analysis.perspective.polarity < 0, text, t, t.perspective or analysis.perspective))
    return SelfModel(data.get("name", robot.capitalize()), tuple(facts))


def self_facts(own: SelfModel, entity: Callable[[object], Entity]) -> list[SelfFact]:
    """Her facts as the brain stores them: ``entity`` makes a triple element the brain's entity
    (as for what people say, so "Amsterdam" she is from is the Amsterdam they are from)."""
    def of(element) -> Entity:
        # The parser takes the X of "I am X" for a person (people say who they are); hers is a kind.
        return entity(replace(element, types=tuple(t for t in element.types if t != "person")))

    return [SelfFact(Triple(of(f.parsed.subject), f.predicate, of(f.parsed.object)),
                     f.perspective.to_model(), f.text)
            for f in own.facts]
