"""The rules of thinking (brain_store/thinking.py) over rows and values built by hand: no store."""

from __future__ import annotations

from pyoxigraph import Literal, NamedNode

from brain_store import grasp, thinking
from brain_store.model import Certainty, EntityNovelty, MentionInfo, Perspective, Polarity, ValueSources
from brain_store.namespaces import GRASPF, LW
from brain_store.ontology import PredicateInfo
from tests.brain.helpers import at


def iri(local: str) -> NamedNode:
    return NamedNode(LW + local)


def mention(name: str, source: str, polarity: Polarity = Polarity.POSITIVE, second: int = 0) -> MentionInfo:
    return MentionInfo(name, source, "person", at(second), Perspective(polarity=polarity))


def own_rows(claim: str, name: str, perspective: Perspective = Perspective()) -> list[dict]:
    """SOURCE_MENTIONS rows of one mention: one per attribution value, as the writer gives them."""
    return [{"m": iri(name), "claim": iri(claim), "val": value} for value in grasp.perspective_values(perspective)]


def stance(claim: str, polarity: Polarity) -> dict:
    """An OTHERS_ON_SOURCE_CLAIMS row: another source's polarity on a claim."""
    return {"claim": iri(claim), "src2": iri("other"), "val2": NamedNode(GRASPF + polarity.value)}


def test_a_one_valued_predicate_with_two_values_from_two_sources_is_a_conflict_naming_both():
    claims = [{"claim": iri("lenka_be-from_serbia"), "o": iri("serbia")}, {"claim": iri("lenka_be-from_mexico"), "o": iri("mexico")}]
    mentions = {iri("lenka_be-from_serbia").value: [mention("m1", "Lenka")],
                iri("lenka_be-from_mexico").value: [mention("m2", "Selene"), mention("m3", "Bram")]}
    labels = {iri("serbia").value: Literal("Serbia")}
    values = thinking.claimed_values(claims, mentions, labels)
    assert thinking.cardinality_conflicts(values, functional=True) == (
        ValueSources("mexico", ("Bram", "Selene"), iri("lenka_be-from_mexico").value),
        ValueSources("Serbia", ("Lenka",), iri("lenka_be-from_serbia").value),
    )


def test_many_values_conflict_only_for_a_one_valued_predicate():
    values = [ValueSources("cats", ("Lenka",), "c1"), ValueSources("dogs", ("Bram",), "c2")]
    assert thinking.cardinality_conflicts(values, functional=False) == ()
    assert thinking.cardinality_conflicts(values[:1], functional=True) == ()


def test_a_value_its_sources_only_deny_is_not_claimed():
    claims = [{"claim": iri("c1"), "o": iri("serbia")}, {"claim": iri("c2"), "o": iri("mexico")}]
    mentions = {iri("c1").value: [mention("m1", "Lenka")], iri("c2").value: [mention("m2", "Selene", Polarity.NEGATIVE)]}
    values = thinking.claimed_values(claims, mentions, {})
    assert values == [ValueSources("serbia", ("Lenka",), iri("c1").value)]
    assert thinking.cardinality_conflicts(values, functional=True) == ()


def test_a_denial_by_another_source_is_a_negation_conflict_naming_the_source():
    said = [mention("m1", "Lenka", second=1), mention("m2", "Selene", second=2), mention("m3", "Bram", Polarity.NEGATIVE, 3)]
    earlier = thinking.earlier_mentions(said, "m3")
    assert [m.source for m in earlier] == ["Lenka", "Selene"]
    assert [m.source for m in thinking.negation_conflicts(earlier, Polarity.NEGATIVE)] == ["Lenka", "Selene"]
    assert thinking.negation_conflicts(earlier, Polarity.POSITIVE) == ()


def test_statement_novelty_is_every_mention_but_the_new_one():
    assert thinking.earlier_mentions([mention("m1", "Lenka")], "m1") == ()


def test_an_entity_is_new_until_it_is_an_instance():
    types = {iri("lenka"): {grasp.INSTANCE.value, grasp.PERSON.value}, iri("serbia"): set()}
    assert thinking.entity_novelty(types, iri("lenka"), iri("serbia")) == EntityNovelty(False, True)
    assert thinking.entity_novelty(types, iri("bram"), iri("lenka")) == EntityNovelty(True, False)


def test_a_gap_is_not_reported_when_the_value_is_known():
    candidates = [PredicateInfo("be-from", "person", "country", True, 1, None),
                  PredicateInfo("like", "person", None, False, 2, None)]
    assert [(g.predicate, g.expected) for g in thinking.gaps("Lenka", candidates, set())] == [("be-from", "country"), ("like", "thing")]
    [gap] = thinking.gaps("Lenka", candidates, {"be-from"})
    assert (gap.entity, gap.predicate, gap.role, gap.expected) == ("Lenka", "like", "subject", "thing")
    assert thinking.gaps("Lenka", candidates, {"be-from", "like"}) == []


def test_overlaps_name_at_most_three_others_with_their_sources():
    claims = [{"claim": iri(f"p{i}_be-from_serbia"), "x": iri(f"p{i}")} for i in range(5)]
    mentions = {iri(f"p{i}_be-from_serbia").value: [mention(f"m{i}", f"Source{i}"), mention(f"n{i}", "Lenka")] for i in range(1, 5)}
    found = thinking.overlaps(claims, mentions, {iri("p1").value: Literal("Ana")})
    assert [(o.entity, o.role, o.sources) for o in found] == [
        ("Ana", "subject", ("Lenka", "Source1")), ("p2", "subject", ("Lenka", "Source2")), ("p3", "subject", ("Lenka", "Source3")),
    ]


def test_a_source_nobody_knows_is_trusted_half():
    trust = thinking.trust("Nobody", [], [], [])
    assert (trust.value, trust.claims, trust.conflicts, trust.denied_by_others) == (0.5, 0, 0, 0)


def test_trust_falls_with_conflicts_and_denials_and_rises_with_corroboration():
    alone = thinking.trust("Lenka", own_rows("c1", "m1"), [], [])
    denied = thinking.trust("Lenka", own_rows("c1", "m1"), [stance("c1", Polarity.NEGATIVE)], [])
    conflicting = thinking.trust("Lenka", own_rows("c1", "m1"), [], [{"claim": iri("c1"), "claim2": iri("c2")}])
    corroborated = thinking.trust("Lenka", own_rows("c1", "m1"), [stance("c1", Polarity.POSITIVE)], [])
    assert (alone.value, alone.claims) == (0.6667, 1)
    assert (denied.denied_by_others, conflicting.conflicts, corroborated.corroborated) == (1, 1, 1)
    assert denied.value < 0.5 and conflicting.value < 0.5
    assert corroborated.value > alone.value > 0.5


def test_trust_falls_with_the_sources_own_hedging():
    hedged = thinking.trust("Lenka", own_rows("c1", "m1", Perspective(certainty=Certainty.PROBABLE)), [], [])
    assert (hedged.uncertain, hedged.value) == (1, 0.5)


def test_another_value_is_no_conflict_for_a_claim_the_source_denied():
    own = own_rows("c1", "m1", Perspective(polarity=Polarity.NEGATIVE))
    assert thinking.trust("Lenka", own, [], [{"claim": iri("c1"), "claim2": iri("c2")}]).conflicts == 0
