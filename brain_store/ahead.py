"""Reads a turn will make next, asked ahead in one request by a brain that keeps a turn's reads
(a remote one, `SparqlBackend.read_ahead`): each would be a round trip of its own, and nothing is
written between them, so asked together or one by one they read the same state. The turn then
makes its reads as before, and they are answered from what was read ahead. A brain that does not
keep its reads (an embedded one, where a read costs no round trip) asks nothing here.
"""

from __future__ import annotations

from collections.abc import Iterable

from brain_store import grasp, people, queries, thoughts
from brain_store.backends import Backend
from brain_store.ontology import Ontology


def _read_ahead(backend: Backend, reads: list[tuple[str, dict]]) -> None:
    read = getattr(backend, "read_ahead", None)
    if read is not None and reads:
        read(reads)


def greeting(backend: Backend, ontology: Ontology, name: str, asks_what_she_knows: bool) -> None:
    """What greeting ``name`` reads once its chat is started and the face is recorded: how many
    chats she had with them (`people.chat_count`) and, when she will ask what she knows of them
    (``asks_what_she_knows``), whether a person told her anything of them
    (`reading.told_by_a_person`), their types and, for a person, which of a person's predicates
    she knows of them (`thoughts.gaps_of`: the gap question). The last is read for a person's
    classes: one whose types say more reads its own gaps when asked."""
    reads = [(queries.CHATS_WITH, {"f": grasp.friend_iri(name)})]
    if asks_what_she_knows:
        iri = grasp.entity_iri(name)
        reads += [(queries.TOLD_BY_A_PERSON, {"s": iri}), (queries.ENTITY_CLASSES, {"e": iri})]
        candidates = thoughts.gap_candidates(ontology, ontology.ancestors("person"))
        if candidates:
            reads.append(thoughts.gap_read(iri, candidates))
    _read_ahead(backend, reads)


def friends(backend: Backend, labels: Iterable[str], persons: Iterable[str] = ()) -> None:
    """Whether each of these labels names a friend, and the friend's labels (`people.friend_name`):
    the lookups of one utterance's entities, together; with them, whether each of ``persons``
    is a friend (`people.is_friend`: whether an entity is a person). A label that names no
    friend is known for the turn only: she may make them a friend later in the chat."""
    looked_up = {grasp.friend_iri(label).value: label for label in labels if label.strip()}
    if looked_up:
        asked = {grasp.friend_iri(label).value: label for label in persons if label.strip()}
        _read_ahead(backend, [people.friend_read(label) for label in looked_up.values()]
                    + [people.is_friend_read(label) for label in asked.values()])
