"""Importing one brain's export into another keeps both histories apart: the same entity merges,
a different utterance never does, whether the brains minted their ids (this version) or
numbered them "last + 1" (earlier ones)."""

from __future__ import annotations

import re
from datetime import datetime

from brain_store import Entity, Observation, Statement, Triple, open_brain
from brain_store.ids import ID_PATTERN

DAY = datetime(2018, 5, 12, 10, 0, 0)


def _brain_saying(obj: str, predicate: str) -> bytes:
    brain = open_brain("memory:")
    chat = brain.start_chat("Lenka", DAY)  # the same clock in both brains
    brain.capture_statement(Statement(Triple(Entity("Bram"), predicate, Entity(obj)), "Lenka", chat, 1, DAY, f"Bram {predicate}s {obj}"))
    brain.capture_observation(Observation("front-camera", obj, 0.8, DAY, object_id="1"))
    return brain.export("trig")


def _as_legacy(data: bytes) -> bytes:
    """The export as an earlier version would have named it: chat 1, signals by the clock."""
    text = data.decode()
    text = re.sub(r"(chat|context)" + ID_PATTERN.pattern, r"\g<1>1", text)
    text = re.sub(r"_signal" + ID_PATTERN.pattern, "_signal20180512T100000000000", text)
    text = re.sub(r'\\"ch\\":\\"1\\"', r'\\"ch\\":1', text)
    return text.encode()


def _merged(first: bytes, second: bytes):
    brain = open_brain("memory:")
    brain.import_data(first)
    brain.import_data(second)
    return brain


def _assert_apart(brain) -> None:
    assert brain.check() == []
    assert brain.stats().chats == 2
    claims = {(a.predicate, a.object): [m.utterance for m in a.mentions] for a in brain.answer("Bram")}
    assert claims == {("like", "cat"): ["Bram likes cat"], ("hate", "dog"): ["Bram hates dog"]}
    assert len(brain.observed_object("1").label) and brain.stats().observations == 2


def test_two_brains_minted_ids_keep_their_histories_apart():
    _assert_apart(_merged(_brain_saying("cat", "like"), _brain_saying("dog", "hate")))


def test_two_legacy_brains_numbered_alike_get_fresh_ids_and_keep_histories_apart():
    first, second = _as_legacy(_brain_saying("cat", "like")), _as_legacy(_brain_saying("dog", "hate"))
    assert b"chat1_utterance1" in first and b"chat1_utterance1" in second
    _assert_apart(_merged(first, second))


def test_importing_the_same_minted_export_twice_merges_it_with_itself():
    data = _brain_saying("cat", "like")
    brain = _merged(data, data)
    assert brain.check() == [] and brain.stats().chats == 1
