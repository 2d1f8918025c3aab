"""How the brain shows entities and sources: by their label, with one rule when there are several.

An entity keeps the label it was first given (the writers add no second one, see
`brain_store.mentions`), but old or imported data may hold several for one entity. Then the least
in code-point order is shown, so every store, and every reading (digests or GRaSP graphs), shows
the same one. `shown_labels` is that rule; every reading of labels goes through it.
"""

from __future__ import annotations

from collections.abc import Iterable

from pyoxigraph import Literal, NamedNode

from brain_store.namespaces import local_name, unslug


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

