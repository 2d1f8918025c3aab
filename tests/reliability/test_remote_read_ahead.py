"""A remote brain's capture asks what its write's tallies read with its own first read
(`reading.entity_facts`, `tallies.reads_ahead`; issue 16 point 5): a greeting, and a statement of
a one-valued predicate, make no request between that read and the write, against a real
`oxigraph serve`; and with a second writer between the turns, the replies are the embedded
brain's and the trust tallies what a recount finds."""

from __future__ import annotations

from datetime import datetime


from brain_store import open_brain, queries, thoughts
from brain_store.model import Entity, Perspective, Triple
from brain_store.selfknowledge import SelfFact
from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, FaceLeaves, Utterance, said
from tests.reliability import requests_made

# What tells each query apart in a request's text (bound values go inside their groups).
ENTITY_FACTS = "{ ?e a ?t } UNION { ?e rdfs:label ?l }"
DIGESTS = "GRAPH leolaniTalk:MentionDigests { ?s ?claim ?d }"
CLAIM_GROUP = "SELECT ?claim ?s ?p ?o WHERE {"
assert all(" ".join(q.split()).find(m) >= 0 for q, m in (
    (queries.ENTITY_FACTS, ENTITY_FACTS), (queries.DIGESTS_OF_CLAIM, DIGESTS), (queries.MATCHING_CLAIMS, CLAIM_GROUP)))


def _controller(brain) -> Controller:
    return Controller(brain, TranscriptClock(datetime(2018, 5, 12, 10)))


def _met(brain, name: str) -> None:
    """``name`` is a friend, who said where they are from and was seen, in an earlier session."""
    earlier = _controller(brain)
    earlier.told_before(name, "I am from the Netherlands.")
    earlier.handle(FaceAppears("first", identity=name))
    earlier.handle(FaceLeaves("first"))


def test_a_greeting_asks_its_observations_tallies_reads_with_its_first_read(server, monkeypatch):
    with open_brain(server.location) as remote, open_brain("memory:") as embedded:
        remote.reset()
        for brain in (remote, embedded):
            _met(brain, "Bram")
        controllers = {"remote": _controller(remote), "embedded": _controller(embedded)}
        made = requests_made.record(monkeypatch)
        replies = {name: said(c.handle(FaceAppears("again", identity="Bram"))) for name, c in controllers.items()}
        assert replies["remote"] == replies["embedded"]
        # The chat started; the observation's facts read with the mentions its tallies need, its
        # write; the chats counted with what she knows of Bram (`brain_store.ahead`); the turn's
        # tidy-up, unwaited.
        assert requests_made.kinds(made) == [("update", True), ("query", True), ("update", True),
                                               ("query", True), ("update", False)]
        observation_read = requests_made.reads_before_writes(made)[1]
        assert len(observation_read) == 1
        assert ENTITY_FACTS in observation_read[0] and DIGESTS in observation_read[0]


def test_a_one_valued_statement_reads_its_claim_group_ahead_and_tallies_stay_right_with_a_second_writer(
        server, monkeypatch):
    with open_brain(server.location) as remote, open_brain(server.location) as other, open_brain("memory:") as embedded:
        remote.reset()
        for brain in (remote, embedded):
            _met(brain, "Bram")
            _met(brain, "Lenka")
        pairs = {"remote": (_controller(remote), _controller(other)), "embedded": (_controller(embedded), _controller(embedded))}
        replies = {}
        made = []
        for name, (bram, lenka) in pairs.items():
            turns = [bram.handle(FaceAppears("b", identity="Bram")), bram.handle(Utterance("I live in Paris.", track="b"))]
            # The second writer, between Bram's turns: another value of the same one-valued predicate.
            turns.append(lenka.handle(FaceAppears("l", identity="Lenka")))
            turns.append(lenka.handle(Utterance("Bram lives in Rome.", track="l")))
            if name == "remote":
                made = requests_made.record(monkeypatch)
            turns.append(bram.handle(Utterance("I live in Amsterdam.", track="b")))
            if name == "remote":
                monkeypatch.undo()
            replies[name] = [said(t) for t in turns]
        assert replies["remote"] == replies["embedded"]
        assert "Amsterdam" in " ".join(replies["remote"][-1])  # she answers what she was told
        # The statement's facts and its claim group (Bram's homes: Paris, and Lenka's Rome) in
        # one request; after it, before the write, only the group's mentions (known once the
        # group is read).
        statement_read = requests_made.reads_before_writes(made)[0]
        facts = [i for i, t in enumerate(statement_read) if ENTITY_FACTS in t]
        assert len(facts) == 1 and CLAIM_GROUP in statement_read[facts[0]]
        after = statement_read[facts[0] + 1:]
        assert len(after) == 1 and DIGESTS in after[0] and "bram_live-in_rome" in after[0]
        for source in ("Bram", "Lenka"):
            recount = thoughts.trust_tally_of(remote.backend, remote.ontology, source)
            assert remote.tallies.trust_tally(source, lambda: None) == recount, source
            assert recount == thoughts.trust_tally_of(embedded.backend, embedded.ontology, source), source
        assert any(recount)  # the homes conflict: the tallies count something to get right


def _said_of(brain, subject: str) -> bool:
    """Whether a person said anything of ``subject``, as every answer shows it (the definition)."""
    return any(m.source_kind == "person" for a in brain.answer(subject, None, None) for m in a.mentions)


def test_whether_a_person_said_anything_of_someone_is_as_the_answers_show_and_as_embedded(server):
    mine = SelfFact(Triple(Entity("Leolani"), "like", Entity("robots")), Perspective(), "I like robots.")
    with open_brain(server.location) as remote, open_brain(server.location) as other, open_brain("memory:") as embedded:
        remote.reset()
        for brain, second in ((remote, other), (embedded, embedded)):
            _met(brain, "Bram")  # from the Netherlands, he said; and his face seen
            _controller(second).told_before("Lenka", "Selene likes tea.")  # the second writer's
            assert brain.know_self([mine])  # her own fact: of herself, not told
        # Bram and Selene: a person said something of them. Lenka said, but nothing of her; of
        # Leolani, only her own fact and the face recogniser's sighting ("Leolani see Bram").
        for subject, told in (("Bram", True), ("Selene", True), ("Lenka", False), ("Leolani", False), ("Nobody", False)):
            assert remote.told_by_a_person(subject) is told, subject
            assert _said_of(remote, subject) is told and embedded.told_by_a_person(subject) is told, subject
