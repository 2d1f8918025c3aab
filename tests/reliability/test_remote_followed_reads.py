"""Reads a remote turn keeps through its own writes (`brain_store.followed`, issue 16 point 5),
against a real `oxigraph serve`: after a statement's write, the phrasing's questions of whether
its object is a friend and of the types of what it names are answered from what the turn read
before, brought up to date by the write, not asked again; a write that makes a friend or gives a
type is followed, one that gives a label is asked again. Each answer equals the server's own
(read after the turn) and the embedded brain's."""

from __future__ import annotations

from brain_store import open_brain, queries
from leolani_cli.dialogue.port import FaceAppears, Utterance, said
from tests.reliability import requests_made
from tests.reliability.test_remote_read_ahead import _controller, _met

IS_FRIEND = "leolaniWorld:Instances { ?f a n2mu:friend } }"
TYPES = "SELECT ?t WHERE { GRAPH leolaniWorld:Instances { ?e a ?t } }"
assert IS_FRIEND in " ".join(queries.IS_FRIEND.split()) and TYPES in queries.ENTITY_CLASSES


def test_a_statements_phrasing_asks_nothing_again_after_its_write(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        replies: dict[str, list[list[str]]] = {}
        made: list[requests_made.Request] = []
        for name, brain in (("remote", remote), ("embedded", embedded)):
            for friend in ("Bram", "Selene"):
                _met(brain, friend)
            c = _controller(brain)
            replies[name] = [said(c.handle(FaceAppears("s", identity="Selene")))]
            if name == "remote":
                made = requests_made.record(monkeypatch)
            # Horror movies are new to her: the write gives them their types.
            replies[name].append(said(c.handle(Utterance("Bram does not like horror movies.", track="s"))))
            if name == "remote":
                monkeypatch.undo()
            replies[name].append(said(c.handle(Utterance("Does Bram like horror movies?", track="s"))))
        assert replies["remote"] == replies["embedded"]
        kinds = requests_made.kinds(made)
        after = made[kinds.index(("update", True)) + 1:]
        # Before: the types of Bram and of horror movies, and whether horror movies are a friend,
        # each asked again after the write (7 requests waited for; now 4, and the new label's
        # tidy-up, unwaited).
        assert not [r.text for r in after if TYPES in r.text or (IS_FRIEND in r.text and "ASK" in r.text)]
        assert kinds == [("query", True), ("query", True), ("update", True), ("query", True), ("update", False)]


def test_what_a_turns_write_gives_is_followed_and_a_label_is_asked_again(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        made = requests_made.record(monkeypatch)
        with remote.turn():
            before = (remote.is_friend("Kofi"), remote.entity_classes("kofi"), remote.friend_name("kofi"))
            asked = len(made)
            remote.add_friend("Kofi")  # a friend, a person, and a first label
            wrote = len(made)
            assert remote.is_friend("Kofi") and "person" in remote.entity_classes("kofi")
            assert len(made) == wrote  # followed from the write: no request
            assert remote.friend_name("kofi") == "Kofi"  # the label lands only if none was there:
            assert len(made) == wrote + 1  # asked again
            during = (remote.is_friend("Kofi"), remote.entity_classes("kofi"), remote.friend_name("kofi"))
        monkeypatch.undo()
        assert before == (False, frozenset(), None) and asked == 3 and wrote == asked + 1
        after = (remote.is_friend("Kofi"), remote.entity_classes("kofi"), remote.friend_name("kofi"))
        embedded.add_friend("Kofi")
        assert during == after == (embedded.is_friend("Kofi"), embedded.entity_classes("kofi"), embedded.friend_name("kofi"))


# The digests of claims bound by IRI (`reading.mentions`), as asked once the claims are known.
DIGESTS = "SELECT ?claim ?d WHERE { VALUES (?claim)"
OVERLAPPING = "GRAPH ?claim { ?x ?p ?o } FILTER(?x != ?s && ?x != leolaniWorld:leolani) } LIMIT 3"


def test_a_statements_thoughts_read_the_others_who_share_it_with_their_mentions_in_one_request(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        replies: dict[str, list[list[str]]] = {}
        made: list[requests_made.Request] = []
        for name, brain in (("remote", remote), ("embedded", embedded)):
            for friend in ("Bram", "Lenka", "Selene"):
                _met(brain, friend)
            c = _controller(brain)
            replies[name] = [said(c.handle(FaceAppears("l", identity="Lenka"))),
                             said(c.handle(Utterance("I like cats.", track="l")))]
            c = _controller(brain)
            replies[name].append(said(c.handle(FaceAppears("s", identity="Selene"))))
            if name == "remote":
                made = requests_made.record(monkeypatch)
            # Lenka likes cats too: the thoughts name her, her claim's mentions read to say who said it.
            replies[name].append(said(c.handle(Utterance("Bram likes cats.", track="s"))))
            if name == "remote":
                monkeypatch.undo()
        assert replies["remote"] == replies["embedded"]
        after = made[requests_made.kinds(made).index(("update", True)) + 1:]
        thoughts = [r for r in after if OVERLAPPING in r.text]
        assert len(thoughts) == 1 and "leolaniTalk:Perspectives { ?m gaf:denotes ?claim }" in thoughts[0].text
        # Before: the others' digests, their mentions' IRIs and Lenka's labels, a request after it.
        assert not [r for r in after[after.index(thoughts[0]) + 1:] if DIGESTS in r.text]
