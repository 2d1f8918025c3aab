"""The brain as rows and as a graph, for `leolani dump`: people, claims, perspectives, observations.

Plain data out; the command renders it as Rich tables or a picture.
"""

from __future__ import annotations

from dataclasses import dataclass


def people_rows(brain) -> list[dict]:

    chats = brain.chats_per_partner()
    return [{"person": f, "chats": chats.get(f, 0), "claims told": len(brain.told_by(f)),
             "trust": brain.trust(f).value} for f in brain.friends()]


def claim_rows(brain) -> list[dict]:
    rows = []
    for a in brain.answer():
        sources = sorted({m.source for m in a.mentions})
        rows.append({"subject": a.subject, "predicate": a.predicate, "object": a.object,
                     "polarity": a.polarity.value, "sources": ", ".join(sources)})
    return rows


def perspective_rows(brain) -> list[dict]:
    rows = []
    for a in brain.answer():
        for m in a.mentions:
            p = m.perspective
            rows.append({"claim": f"{a.subject} {a.predicate} {a.object}", "source": m.source,
                         "time": m.time.isoformat(sep=" ") if m.time else "",
                         "polarity": p.polarity.value, "certainty": p.certainty.value,
                         "sentiment": p.sentiment.value, "emotion": p.emotion.value if p.emotion else "",
                         "utterance": m.utterance or ""})
    return rows


def observation_rows(brain) -> list[dict]:
    return [{"object": f"#{o.object_id}", "label": o.label, "label from": o.label_source,
             "confidence": "" if o.confidence is None else o.confidence,
             "first seen": o.first_seen.isoformat(sep=" ") if o.first_seen else "",
             "last seen": o.last_seen.isoformat(sep=" ") if o.last_seen else ""} for o in brain.seen()]


@dataclass(frozen=True)
class Edge:
    source: str
    target: str
    label: str
    kind: str  # "claim" (entity to entity) or "said" (source to claim)


def graph_edges(brain) -> tuple[dict[str, str], list[Edge]]:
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
