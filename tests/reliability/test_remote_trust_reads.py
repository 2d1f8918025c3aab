"""A source's trust tally read from a remote brain (`thoughts.trust_tally_of`, issue 16 point 5):
the groups of its one-valued claims are asked together, not one request each, against a real
`oxigraph serve`, and the tally is the embedded brain's."""

from __future__ import annotations


from brain_store import open_brain, thoughts
from tests.reliability import requests_made
from tests.reliability.test_remote_read_ahead import _controller, _met

# Bram says one-valued things of three people (and, in `_met`, where he is from), two of which
# Lenka contradicts.
TOLD = {"Bram": ["Selene lives in Paris.", "Piek lives in Rome.", "Lenka is from Mexico.", "Selene likes tea."],
        "Lenka": ["Selene lives in Oslo.", "I am from Peru."]}


def test_a_sources_one_valued_groups_are_read_together_and_its_tally_is_the_embedded_one(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        for brain in (remote, embedded):
            for name, texts in TOLD.items():
                _met(brain, name)
                for text in texts:
                    _controller(brain).told_before(name, text)
        made = requests_made.record(monkeypatch)
        tally = thoughts.trust_tally_of(remote.backend, remote.ontology, "Bram")
        # The claims he told; the four groups (his, Selene's, Piek's and Lenka's homes) at once;
        # their mentions (digests, checked) at once. One request a group was six.
        assert [r.field for r in made] == ["query", "query", "query"]
        monkeypatch.undo()
        assert tally == thoughts.trust_tally_of(embedded.backend, embedded.ontology, "Bram")
        # His five claims; two in conflict: Lenka gave Selene another home, and herself another origin.
        assert (tally.claims, tally.conflicting) == (5, 2)
