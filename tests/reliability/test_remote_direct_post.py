"""A remote brain on an Oxigraph server sends its SPARQL text as the request's body (the SPARQL
protocol's direct POST), not form-encoded: encoding a capture's update costs the client a third
of the write on loopback. Against a real `oxigraph serve`: what is sent, and that what lands and
what is read back are the same (non-ASCII text too) as on the embedded brain."""

from __future__ import annotations

import pytest

from brain_store import open_brain
from brain_store.backends import sparql
from brain_store.errors import EndpointError
from leolani_cli.dialogue.port import FaceAppears, Utterance, said
from tests.reliability.servers import free_port
from tests.reliability.test_remote_read_ahead import _controller, _met

FORM = "application/x-www-form-urlencoded; charset=utf-8"


def _sent(monkeypatch) -> list[tuple[str, bytes]]:
    """(Content-Type, body) of every request from now on; each still goes to the real server."""
    sent: list[tuple[str, bytes]] = []
    original = sparql.Connections.post

    def recorded(self, url, body, headers, deadline, wait=True):
        sent.append((headers["Content-Type"], body))
        return original(self, url, body, headers, deadline, wait)

    monkeypatch.setattr(sparql.Connections, "post", recorded)
    return sent


def test_an_oxigraph_server_gets_the_sparql_text_as_the_body_once_it_has_said_what_it_is(server, monkeypatch):
    sent = _sent(monkeypatch)
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        # The first request goes to a server not known yet: as a form, which every server takes.
        assert sent[0][0] == FORM
        remote.reset()
        replies = {}
        for name, brain in (("remote", remote), ("embedded", embedded)):
            _met(brain, "Zoë")
            c = _controller(brain)
            replies[name] = [said(c.handle(FaceAppears("z", identity="Zoë"))),
                             said(c.handle(Utterance("I like crème brûlée.", track="z"))),
                             said(c.handle(Utterance("What do I like?", track="z")))]
        monkeypatch.undo()
        assert replies["remote"] == replies["embedded"]
        assert "crème brûlée" in " ".join(replies["remote"][2])
        later = sent[1:]
        assert {kind for kind, _ in later} == {"application/sparql-query; charset=utf-8",
                                              "application/sparql-update; charset=utf-8"}
        # The body is the text itself, in UTF-8: the capture's update names what was said.
        assert any("crème brûlée".encode() in body and body.lstrip().startswith(b"PREFIX") for _, body in later)


def test_a_server_not_known_to_be_oxigraph_gets_a_form_and_an_unreachable_one_a_one_line_error(monkeypatch):
    sent = _sent(monkeypatch)
    port = free_port()  # nothing listens there
    with pytest.raises(EndpointError) as refused:
        open_brain(f"http://127.0.0.1:{port}/query")
    assert [kind for kind, _ in sent] == [FORM]
    assert "cannot reach SPARQL endpoint" in str(refused.value) and "\n" not in str(refused.value)
