"""How the brain shows entities and sources: by their label, with one rule when there are several.

An entity keeps the label it was first given: every write of the brain's goes through
`add_keeping_first_labels`, which hands the labels to the backend as first values (written in the
same atomic write, each only if the entity has no label yet; see `Backend.add`), so no writer
reads the store to decide, and concurrent writers cannot give one entity two labels. Old or
imported data may still hold several for one entity. Then the least in code-point order is shown,
so every store, and every reading (digests or GRaSP graphs), shows the same one. `shown_labels`
is that rule; every reading of labels goes through it.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence

from pyoxigraph import Literal, NamedNode, Quad

from brain_store.backends.base import Backend
from brain_store.kind_index import kind_quads
from brain_store.namespaces import INSTANCES_GRAPH, RDFS, local_name, unslug

LABEL = NamedNode(RDFS + "label")


def is_entity_label(quad: Quad) -> bool:
    """Whether the quad gives an entity or a source its label (in the instances graph)."""
    return quad.predicate == LABEL and quad.graph_name == INSTANCES_GRAPH


def add_keeping_first_labels(backend: Backend, quads: Sequence[Quad], labelled: Collection[str] = ()) -> None:
    """Writes the quads in one atomic write, each entity label only if the entity has none yet.

    Args:
        labelled: the IRIs of entities the brain holds with a label already (a capture read them
            before its write): their kinds were written with it.

    Raises:
        BrainError: the brain could not be written.
    """
    labels = [q for q in quads if is_entity_label(q)]
    # the entities' kinds (`kind_index`), with the labels they are read from
    backend.add([q for q in quads if not is_entity_label(q)] + kind_quads(quads, labelled), first_values=labels)


def shown_labels(pairs: Iterable[tuple[str, Literal]]) -> dict[str, Literal]:
    """The label shown for each entity among ``(entity IRI, label)`` pairs.

    Args:
        pairs: every label found for each entity, in any order (the store's order differs).

    Returns:
        The least label of each entity in code-point order, by the entity's IRI.
    """
    shown: dict[str, Literal] = {}
    for key, label in pairs:
        if key not in shown or label.value < shown[key].value:
            shown[key] = label
    return shown


def label_text(term: object, label: Literal | None) -> str:
    """How an entity, a source or a literal object reads: its label, else its IRI's local name
    unslugged (a literal reads as its text)."""
    if label is not None:
        return label.value
    return unslug(local_name(term.value)) if isinstance(term, NamedNode) else term.value

