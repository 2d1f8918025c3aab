"""Reads a turn makes one after the other, asked together by a remote brain (`brain_store.ahead`,
`SparqlBackend.read_ahead`, issue 16 point 5), against a real `oxigraph serve`: a greeting's
chat count with what it asks after its writes, a statement's friend lookups, the counts of her
own facts, and the objects she saw with their labels; each with the replies (and values) of the
embedded brain."""

from __future__ import annotations


from brain_store import grasp, open_brain, people, queries, selfknowledge
from leolani_cli.dialogue.port import FaceAppears, FaceLeaves, Utterance, said
from tests.reliability import requests_made
from tests.reliability.test_remote_read_ahead import _controller, _met

# What tells each read apart in a request's text (bound values go inside their groups).
CHAT_COUNT = "sem:hasActor ?f } }"
TOLD = "grasp:wasAttributedTo ?src ; grasp:hasAttribution ?a"
GAPS = "SELECT DISTINCT ?p WHERE {"
FRIEND_LOOKUP = "{ ?f a n2mu:friend BIND(1 AS ?k) } UNION { ?f rdfs:label ?l }"
IS_FRIEND = "leolaniWorld:Instances { ?f a n2mu:friend } }"
ENTITY_FACTS = "{ ?e a ?t } UNION { ?e rdfs:label ?l }"
assert all(m in " ".join(q.split()) for q, m in (
    (queries.CHATS_WITH, CHAT_COUNT), (queries.TOLD_BY_A_PERSON, TOLD), (queries.SUBJECT_PREDICATES, GAPS),
    (people.FRIEND_AND_LABELS, FRIEND_LOOKUP), (queries.IS_FRIEND, IS_FRIEND), (queries.ENTITY_FACTS, ENTITY_FACTS)))
# A greeting: the chat started; the face's observation read and written; then one read; the
# turn's tidy-up, unwaited.
GREETING = [("update", True), ("query", True), ("update", True), ("query", True), ("update", False)]


def test_a_greeting_reads_its_chat_count_with_what_she_knows_of_them_after_its_writes(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        for brain in (remote, embedded):
            _met(brain, "Bram")  # told where he is from, a chat before: "again", nothing to ask
            _controller(brain).befriend("Ann")  # a friend she never talked to, of whom she knows nothing
        controllers = {"remote": _controller(remote), "embedded": _controller(embedded)}
        made = requests_made.record(monkeypatch)
        replies: dict[str, list[list[str]]] = {}
        for name, c in controllers.items():
            replies[name] = [said(c.handle(FaceAppears("a", identity="Ann")))]  # the first of the session
            if name == "remote":
                ann, made[:] = list(made), []
            replies[name].append(said(c.handle(FaceAppears("b", identity="Bram"))))  # the next
            if name == "remote":
                bram, made[:] = list(made), []
            c.handle(FaceLeaves("a"))
            replies[name].append(said(c.handle(FaceAppears("a2", identity="Ann"))))  # again in this session
            if name == "remote":
                monkeypatch.undo()
        assert replies["remote"] == replies["embedded"]
        assert "?" in replies["remote"][0][-1]  # she asks Ann what she does not know (a gap)
        assert replies["remote"][0] != replies["remote"][2]  # a chat of this session is not "before"
        # Ann's greeting reads, after its writes, her chats, whether a person told anything of her,
        # her types and what a person's gaps are, in one request (it was five, one before the writes).
        assert requests_made.kinds(ann) == GREETING
        read = ann[3].text
        assert CHAT_COUNT in read and TOLD in read and GAPS in read
        # Bram, not first in the session: his chats alone.
        assert requests_made.kinds(bram) == GREETING
        assert CHAT_COUNT in bram[3].text and TOLD not in bram[3].text


def test_a_statements_friend_lookups_are_one_request_with_whether_its_entities_are_people(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        for brain in (remote, embedded):
            for name in ("Bram", "Lenka", "Selene"):
                _met(brain, name)
        controllers = {"remote": _controller(remote), "embedded": _controller(embedded)}
        replies: dict[str, list[list[str]]] = {}
        made: list[requests_made.Request] = []
        for name, c in controllers.items():
            replies[name] = [said(c.handle(FaceAppears("s", identity="Selene")))]
            if name == "remote":
                made = requests_made.record(monkeypatch)
            # Bram and Lenka are friends of the brain this chat has not named yet; cats are no one.
            replies[name].append(said(c.handle(Utterance("Bram and Lenka like cats.", track="s"))))
            if name == "remote":
                monkeypatch.undo()
            replies[name].append(said(c.handle(Utterance("Do they like cats?", track="s"))))
        assert replies["remote"] == replies["embedded"]
        # Before the capture's write: the lookups of Bram, Lenka and cats with whether cats are a
        # friend (a person), then the capture's own read. (It was three lookups, and an ASK after.)
        before = requests_made.reads_before_writes(made)[0]
        assert len(before) == 2 and ENTITY_FACTS in before[1]
        assert before[0].count(FRIEND_LOOKUP) == 3 and IS_FRIEND in before[0]
        for label in ("bram", "lenka", "cat"):
            assert f"friends/{label}>" in before[0], label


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


def test_the_objects_she_saw_are_read_with_their_labels_labels_in_one_request_as_embedded(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        replies = {}
        for name, brain in (("remote", remote), ("embedded", embedded)):
            _met(brain, "Bram")
            c = _controller(brain)
            for label, confidence, object_id in (("cat", 0.9, "1"), ("dog", 0.8, "2"), ("cat", 0.7, "3"),
                                                 ("rabbit", 0.6, "4")):
                c.seen_before(label, confidence, object_id)
            c.handle(FaceAppears("b", identity="Bram"))
            replies[name] = [said(c.handle(Utterance(q, track="b"))) for q in
                             ("Have you ever seen a cat?", "Have you ever seen a rabbit?", "What animals did you see?")]
        assert replies["remote"] == replies["embedded"]
        wanted = [grasp.entity_iri(label).value for label in ("cat", "rabbit")]
        made = requests_made.record(monkeypatch)
        seen = remote.seen_as(wanted)
        # The objects said to be one of them; their label claims; those claims' mentions with the
        # labels' labels (they were two requests).
        assert [r.field for r in made] == ["query"] * 3
        monkeypatch.undo()
        assert seen == embedded.seen_as(wanted)
        assert sorted(o.label for o in seen) == ["cat", "cat", "rabbit"]  # the dog is not asked for


def test_the_labels_said_of_objects_are_read_with_their_own_labels_in_one_request_within_a_turn(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        for brain in (remote, embedded):
            c = _controller(brain)
            for label, confidence, object_id in (("cat", 0.9, "1"), ("dog", 0.8, "2"), ("cat", 0.7, "3")):
                c.seen_before(label, confidence, object_id)
        made = requests_made.record(monkeypatch)
        with remote.turn():
            labels = remote.object_labels()
            asked = len(made)
            assert remote.object_labels() == labels and len(made) == asked  # kept for the turn
        monkeypatch.undo()
        # The labels with how many objects, and their own labels (they were two requests).
        assert asked == 1
        assert labels == embedded.object_labels() == remote.object_labels()  # outside a turn: as before
        assert sorted(labels.values()) == ["cat", "dog"]
