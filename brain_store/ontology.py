"""The n2mu ontology as the brain reasons with it: classes, their hierarchy, and predicates.

The Turtle file beside this module is the one source; every new brain stores it in the graph
leolaniWorld:Ontology, and the brain answers domain, range, cardinality and subclass questions
from this in-memory view of it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path

from pyoxigraph import NamedNode, Quad, RdfFormat, parse

from brain_store.namespaces import N2MU, ONTOLOGY_GRAPH, OWL, RDF, RDFS, slug
from brain_store.errors import FormatError

ONTOLOGY_FILE = Path(__file__).with_name("ontology.ttl")


@dataclass(frozen=True)
class PredicateInfo:
    name: str
    domain: str | None
    range: str | None
    functional: bool
    gap_rank: int | None
    parent: str | None


class Ontology:
    """Classes and predicates of n2mu, by local name (``person``, ``be-from``)."""

    def __init__(self, quads: list[Quad]):
        self.quads = quads
        parents: dict[str, set[str]] = {}
        self.labels: dict[str, str] = {}
        preds: dict[str, dict] = {}
        for q in quads:
            s, p, o = q.subject, q.predicate.value, q.object
            if not isinstance(s, NamedNode) or not s.value.startswith(N2MU):
                continue
            local = s.value[len(N2MU):]
            ovalue = o.value
            olocal = ovalue[len(N2MU):] if ovalue.startswith(N2MU) else None
            if p == RDF + "type" and ovalue == OWL + "Class":
                parents.setdefault(local, set())
            elif p == RDFS + "subClassOf" and olocal:
                parents.setdefault(local, set()).add(olocal)
            elif p == RDFS + "label":
                self.labels[local] = ovalue
            if p == RDF + "type" and ovalue in (OWL + "ObjectProperty", OWL + "DatatypeProperty"):
                preds.setdefault(local, {})
            elif p == RDF + "type" and ovalue == OWL + "FunctionalProperty":
                preds.setdefault(local, {})["functional"] = True
            elif p == RDFS + "domain" and olocal:
                preds.setdefault(local, {})["domain"] = olocal
            elif p == RDFS + "range" and olocal:
                preds.setdefault(local, {})["range"] = olocal
            elif p == N2MU + "gapRank":
                preds.setdefault(local, {})["gap_rank"] = int(ovalue)
            elif p == RDFS + "subPropertyOf" and olocal:
                preds.setdefault(local, {})["parent"] = olocal
        self._parents = parents
        self.predicates: dict[str, PredicateInfo] = {
            name: PredicateInfo(
                name,
                info.get("domain"),
                info.get("range"),
                info.get("functional", False),
                info.get("gap_rank"),
                info.get("parent"),
            )
            for name, info in preds.items()
        }
        # Predicates are also declared as owl:Class when their name is a class (n2mu:name).
        self.classes = set(parents)
        self._ancestors = {c: self._closure(c) for c in self.classes}

    def _closure(self, cls: str) -> frozenset[str]:
        seen: set[str] = set()
        todo = [cls]
        while todo:
            c = todo.pop()
            if c in seen:
                continue
            seen.add(c)
            todo.extend(self._parents.get(c, ()))
        return frozenset(seen)

    def is_class(self, name: str) -> bool:
        return name in self.classes

    def class_for_label(self, label: str) -> str | None:
        """The class a label names ("cat", "Teddy bear"), or None."""
        local = slug(label)
        return local if local in self.classes else None

    def ancestors(self, cls: str) -> frozenset[str]:
        """The class and every class above it."""
        return self._ancestors.get(cls, frozenset({cls}))

    def is_a(self, cls: str, ancestor: str) -> bool:
        return ancestor in self.ancestors(cls)

    def subclasses(self, cls: str) -> frozenset[str]:
        """The class and every class below it."""
        return frozenset(c for c in self.classes if cls in self._ancestors[c])

    @cached_property
    def graph_quads(self) -> list[Quad]:
        """The ontology's quads in the brain's ontology graph, built once (every new brain writes
        them; a story benchmark opens thousands of brains)."""
        return [Quad(q.subject, q.predicate, q.object, ONTOLOGY_GRAPH) for q in self.quads]

    def predicate(self, name: str) -> PredicateInfo | None:
        return self.predicates.get(name)

    def subproperties(self, name: str) -> frozenset[str]:
        """The predicate and every predicate below it (``child``: son, daughter), by
        rdfs:subPropertyOf; empty when the ontology has no such predicate."""
        if name not in self.predicates:
            return frozenset()
        return frozenset(p for p in self.predicates if name in self._super_properties(p))

    def _super_properties(self, name: str) -> list[str]:
        chain, seen = [], set()
        while name and name not in seen:
            seen.add(name)
            chain.append(name)
            info = self.predicates.get(name)
            name = info.parent if info else None
        return chain

    def slot_class(self, name: str, role: str = "subject") -> str | None:
        """The class of a predicate's subject (rdfs:domain) or object (rdfs:range), its own or
        the nearest broader predicate's (a wife is a family relation: of a person, a person)."""
        for predicate in self._super_properties(name):
            info = self.predicates.get(predicate)
            found = info and (info.domain if role == "subject" else info.range)
            if found:
                return found
        return None

    def is_functional(self, name: str) -> bool:
        info = self.predicates.get(name)
        return bool(info and info.functional)

    def predicates_for(self, classes: frozenset[str] | set[str], role: str = "subject") -> list[PredicateInfo]:
        """Predicates worth asking about for an entity of these classes, in gap order.

        Args:
            classes: the entity's classes with their ancestors.
            role: "subject" uses rdfs:domain, "object" rdfs:range.
        """
        found = []
        for info in self.predicates.values():
            if info.gap_rank is None:
                continue
            target = info.domain if role == "subject" else info.range
            if target in classes:
                found.append(info)
        return sorted(found, key=lambda i: (i.gap_rank, i.name))


@lru_cache(maxsize=None)
def load_ontology(path: str | None = None) -> Ontology:
    """Reads and caches the ontology (the packaged one by default)."""
    file = Path(path) if path else ONTOLOGY_FILE
    try:
        quads = list(parse(path=str(file), format=RdfFormat.TURTLE))
    except (OSError, SyntaxError, ValueError) as exc:
        raise FormatError(f"cannot read ontology {file}: {exc}") from exc
    return Ontology(quads)
