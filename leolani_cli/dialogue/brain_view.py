"""The brain as rows and as a graph, for `leolani dump`: people, claims, perspectives, observations.

Plain data out; the command renders it as tables (`leolani_cli.render`) or a picture.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from brain_store import Brain
    from brain_store.model import MentionInfo


@dataclass(frozen=True)
class BrainTable:
    """One view of the brain as a table: its title, column headers and rows of cells."""

    title: str
    columns: tuple[str, ...]
    rows: list[tuple[object, ...]]


def people_table(brain: Brain) -> BrainTable:
    """The friends with how often she chatted with them, how much they told her and her trust in them."""
    chats = brain.chats_per_partner()
    # Two decimals: the trust formula (docs/BRAIN.md) is a ratio of small counts, not a measurement.
    rows = [(f, chats.get(f, 0), len(brain.told_by(f)), f"{brain.trust(f).value:.2f}") for f in brain.friends()]
    return BrainTable("people", ("person", "chats", "claims told", "trust"), rows)


def claim_table(brain: Brain) -> BrainTable:
    """Every claim with its polarity and who said or saw it."""
    rows = []
    for a in brain.answer():
        sources = sorted({m.source for m in a.mentions})
        rows.append((a.subject, a.predicate, a.object, a.polarity.value, ", ".join(sources)))
    return BrainTable("claims", ("subject", "predicate", "object", "polarity", "sources"), rows)


def perspective_table(brain: Brain) -> BrainTable:
    """Every mention of every claim with its source, time, perspective and the words said."""
    rows = []
    for a in brain.answer():
        for m in a.mentions:
            p = m.perspective
            rows.append((f"{a.subject} {a.predicate} {a.object}", m.source, _time(m.time), p.polarity.value,
                         p.certainty.value, p.sentiment.value, p.emotion.value if p.emotion else "",
                         m.utterance or ""))
    return BrainTable("perspectives", ("claim", "source", "time", "polarity", "certainty", "sentiment", "emotion",
                                       "utterance"), rows)


def observation_table(brain: Brain) -> BrainTable:
    """What her sensors perceived: each face and each physical object, with how often it was seen.

    The brain stores a face as the claim ``Leolani see NAME`` from the face recogniser and an
    object as ``#ID be LABEL`` from the camera, one sensor mention per signal; `Brain.seen` gives
    the objects only, so the faces come from the ``see`` claims. The sightings add up to the
    observations `brain stats` counts.
    """
    claims = brain.answer()
    rows = []
    for a in claims:
        faces = [m for m in a.mentions if m.source_kind == "sensor"] if a.predicate == "see" else []
        if faces:
            best = max((m.confidence for m in faces if m.confidence is not None), default=None)
            rows.append(_observation_row("face", a.object, faces[0].source, best, faces))
    by_object: dict[str, list[MentionInfo]] = {}
    for a in claims:
        if a.predicate == "be":
            by_object.setdefault(a.subject, []).extend(m for m in a.mentions if m.source_kind == "sensor")
    for o in brain.seen():
        # The label that won (a person's correction outranks the camera) with the brain's confidence in it.
        rows.append(_observation_row(f"#{o.object_id}", o.label, o.label_source, o.confidence,
                                     by_object.get(f"#{o.object_id}", [])))
    rows.sort(key=lambda r: (r[5], r[0]))
    return BrainTable("observations", ("seen", "label", "label from", "confidence", "sightings", "first seen",
                                       "last seen"), rows)


def _observation_row(what: str, label: str, source: str, confidence: float | None,
                     sightings: Sequence[MentionInfo]) -> tuple[object, ...]:
    times = sorted(m.time for m in sightings if m.time)
    return (what, label, source, "" if confidence is None else confidence, len(sightings),
            _time(times[0]) if times else "", _time(times[-1]) if times else "")


def _time(when: datetime | None) -> str:
    return when.isoformat(sep=" ") if when else ""


TABLES = {"people": people_table, "claims": claim_table, "perspectives": perspective_table,
          "observations": observation_table}


@dataclass(frozen=True)
class Edge:
    source: str
    target: str
    label: str
    kind: str  # "claim" (entity to entity) or "said" (source to claim)


def graph_edges(brain: Brain) -> tuple[dict[str, str], list[Edge]]:
    """Nodes (id to kind: entity, claim, source) and edges: claims between entities, and who said them."""
    nodes: dict[str, str] = {}
    edges: list[Edge] = []
    for a in brain.answer():
        claim = f"{a.subject} {a.predicate} {a.object}"
        nodes.setdefault(a.subject, "entity")
        nodes.setdefault(a.object, "entity")
        nodes[claim] = "claim"
        edges.append(Edge(a.subject, claim, "subject", "claim"))
        edges.append(Edge(claim, a.object, a.predicate, "claim"))
        for source in sorted({m.source for m in a.mentions}):
            key = f"source: {source}"
            nodes[key] = "source"
            edges.append(Edge(key, claim, "said" if any(m.source == source and m.source_kind == "person" for m in a.mentions) else "saw", "said"))
    return nodes, edges


def dot_text(nodes: dict[str, str], edges: list[Edge]) -> str:
    """The graph in Graphviz's DOT language (every identifier quoted and escaped)."""
    def q(text: str) -> str:
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'

    shapes = {"entity": "ellipse", "claim": "box", "source": "house"}
    lines = ["digraph brain {", "  rankdir=LR;"]
    for node, kind in nodes.items():
        lines.append(f"  {q(node)} [shape={shapes[kind]}];")
    for e in edges:
        style = "dashed" if e.kind == "said" else "solid"
        lines.append(f"  {q(e.source)} -> {q(e.target)} [label={q(e.label)}, style={style}];")
    lines.append("}")
    return "\n".join(lines) + "\n"
