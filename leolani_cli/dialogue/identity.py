"""Who she is and who is speaking (issue 9, point 2).

Her own facts are read from ``grammars/en/self.toml`` and parsed by the grammar with her as the
speaker, so "I am a robot" is ``leolani be robot`` like any claim; they answer when the brain has
nothing on the question (what people told her about herself comes first). A person's name is the
label the brain knows them by: "What is my name?" is answered from whom she takes the speaker for.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import lru_cache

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


@lru_cache(maxsize=1)
def load_self(robot: str = "leolani") -> SelfModel:
    """Reads and parses ``self.toml`` once. A fact the grammar cannot parse is left out."""
    path = language_dir("en") / "self.toml"
    with path.open("rb") as file:
        data = tomllib.load(file)
    context = Context(speaker=robot, robot="")
    facts = []
    for text in data.get("facts", []):
        analysis = understand(text, context)
        for t in analysis.triples:
            if t.subject.label and t.object.label:
                facts.append(OwnFact(t.subject.label.casefold(), t.predicate, t.object.label.casefold(),
                                     analysis.perspective.polarity < 0, text))
    return SelfModel(data.get("name", robot.capitalize()), tuple(facts))
