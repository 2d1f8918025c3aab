"""Reads a turn makes one after the other, asked together by a remote brain (issue 16 point 5),
against a real `oxigraph serve`: the counts of her own facts; with the replies (and values) of
the embedded brain."""

from __future__ import annotations

import pytest

from brain_store import open_brain, selfknowledge
from leolani_cli.dialogue.port import FaceAppears, Utterance, said
from tests.reliability import requests_made, servers
from tests.reliability.test_remote_read_ahead import _controller, _met

@pytest.fixture()
def server(tmp_path):
    started = servers.start_oxigraph(tmp_path / "oxigraph")
    yield started
    started.stop()


def _only_hers(brain) -> tuple[int, int]:
    """The definition: her claims no one else mentions, and her mentions, from every mention."""
    hers = {r["c"].value for r in brain.backend.select(selfknowledge.SELF_CLAIMS)}
    only = [c for c in hers if all(m.source_kind == "self" for m in brain.mentions_of(c))]
    mentions = sum(1 for c in hers for m in brain.mentions_of(c) if m.source_kind == "self")
    return len(only), mentions


def test_her_own_facts_are_counted_in_one_request_as_embedded(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        replies = {}
        for name, brain in (("remote", remote), ("embedded", embedded)):
            _met(brain, "Bram")
            _controller(brain).told_before("Bram", "Leolani is a robot.")  # one of her facts, told by him
            c = _controller(brain)  # she learns her own facts
            c.handle(FaceAppears("b", identity="Bram"))
            if name == "remote":
                made = requests_made.record(monkeypatch)
                counts = selfknowledge.self_counts(remote.backend)
                assert [r.field for r in made] == ["query"]  # it was three
                monkeypatch.undo()
            replies[name] = said(c.handle(Utterance("How many things do you know?", track="b")))
        assert replies["remote"] == replies["embedded"]
        assert counts == selfknowledge.self_counts(embedded.backend) == _only_hers(remote) == _only_hers(embedded)
        assert counts[1] > counts[0] > 0  # one of her facts is Bram's too
