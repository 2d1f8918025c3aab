"""What kind of thing a label names, as the brain's instances record it: "espresso" is food.

A sensor's label that is not itself an ontology class (the classifier's "espresso", "coffee mug")
is typed with the class it falls under, so ``brain.seen("food")`` finds it. Only ``brain.backend``
and the GRaSP quads are used.
"""

from __future__ import annotations

from brain_store.errors import BrainError
from brain_store.grasp import entity_iri, instance_quads
from brain_store.labels import add_keeping_first_labels


def record_kind(brain, label: str, cls: str) -> None:
    """Records that the entity ``label`` is a ``cls`` (a class of the brain's ontology).

    Raises:
        BrainError: ``cls`` is not a class of the ontology, or the brain could not be written.
    """
    if not brain.ontology.is_class(cls):
        raise BrainError(f"{cls!r} is not a class of the brain's ontology")
    iri = entity_iri(label)
    # Written whole whether or not the entity is known (no read first): its label only if it has none.
    add_keeping_first_labels(brain.backend, instance_quads(iri, label, [cls]))
