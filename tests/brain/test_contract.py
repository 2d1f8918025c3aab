"""Promises every brain backend keeps (embedded, in memory, remote SPARQL, rdflib Memory)."""

from __future__ import annotations


from pyoxigraph import Dataset, RdfFormat, parse

from brain_store import (
    Certainty,
    Emotion,
    Observation,
    Perspective,
    Polarity,
    Relabelling,
    Sentiment,
)
from brain_store import grasp
from tests.brain.helpers import at, say


def test_answer_returns_the_claim_with_its_source_time_and_perspective(brain):
    say(brain, "Lenka", "Lenka", "be-from", "Serbia", text="I am from Serbia", second=5)
    [answer] = brain.answer("lenka", "be-from", None)
    assert (answer.subject, answer.predicate, answer.object) == ("Lenka", "be-from", "Serbia")
    [mention] = answer.mentions
    assert mention.source == "Lenka"
    assert mention.source_kind == "person"
    assert mention.time == at(5)
    assert mention.utterance == "I am from Serbia"
    assert mention.perspective == Perspective()


def test_answer_matches_any_unknown_slot(brain):
    say(brain, "Bram", "Bram", "like", "rabbit", turn=1)
    say(brain, "Lenka", "Lenka", "like", "rabbit", turn=2)
    say(brain, "Lenka", "Lenka", "like", "cat", turn=3)
    assert {a.subject for a in brain.answer(None, "like", "rabbit")} == {"Bram", "Lenka"}
    assert {a.object for a in brain.answer("lenka", None, None)} == {"rabbit", "cat"}
    assert {a.object for a in brain.answer("Lenka", "like", None)} == {"rabbit", "cat"}
    assert len(brain.answer(None, None, None)) == 3
    assert brain.answer("selene", None, None) == []


def test_entities_meet_whatever_their_case(brain):
    say(brain, "Bram", "Bram", "like", "Rabbit")
    assert [a.object for a in brain.answer("BRAM", "like", "rabbit")] == ["Rabbit"]


def test_an_entity_keeps_the_label_it_was_first_given(brain):
    say(brain, "lenka", "bram", "like", "rabbits", turn=1)
    say(brain, "Lenka", "Bram", "like", "Rabbits", turn=2)
    say(brain, "LENKA", "BRAM", "be-from", "Utrecht", turn=3)
    for answers in (brain.answer("Bram", None, None), brain.answer(None, "like", "RABBITS")):
        assert {(a.subject, a.object) for a in answers} <= {("bram", "rabbits"), ("bram", "Utrecht")}
        assert {m.source for a in answers for m in a.mentions} == {"lenka"}
    labels = brain.backend.select("SELECT ?l WHERE { GRAPH ?g { ?e ?p ?l } }", {
        "e": [grasp.entity_iri("bram"), grasp.friend_iri("lenka")], "p": grasp.LABEL})
    assert sorted(r["l"].value for r in labels) == ["bram", "lenka"]


def test_every_mention_of_a_claim_is_kept_with_its_own_perspective(brain):
    say(brain, "Lenka", "Bram", "like", "romantic movies", turn=1, second=1,
        perspective=Perspective(certainty=Certainty.PROBABLE, emotion=Emotion.SURPRISE, sentiment=Sentiment.POSITIVE))
    say(brain, "Selene", "Bram", "like", "romantic movies", turn=2, second=2,
        perspective=Perspective(polarity=Polarity.NEGATIVE))
    [answer] = brain.answer("bram", "like", "romantic movies")
    assert [m.source for m in answer.mentions] == ["Lenka", "Selene"]
    lenka, selene = answer.mentions
    assert lenka.perspective == Perspective(Certainty.PROBABLE, Polarity.POSITIVE, Sentiment.POSITIVE, Emotion.SURPRISE)
    assert selene.perspective.polarity is Polarity.NEGATIVE


def test_statement_novelty_lists_who_said_it_before_and_when(brain):
    first = say(brain, "Lenka", "Bram", "like", "cats", turn=1, second=1)
    assert first.statement_novelty == ()
    again = say(brain, "Selene", "Bram", "like", "cats", turn=2, second=9)
    assert [(m.source, m.time) for m in again.statement_novelty] == [("Lenka", at(1))]


def test_entity_novelty_tells_new_subjects_and_objects(brain):
    first = say(brain, "Lenka", "Bram", "like", "cats", turn=1)
    assert first.entity_novelty.subject_is_new and first.entity_novelty.object_is_new
    second = say(brain, "Lenka", "Bram", "like", "dogs", turn=2)
    assert not second.entity_novelty.subject_is_new and second.entity_novelty.object_is_new


def test_negation_conflict_names_the_source_of_the_other_polarity(brain):
    say(brain, "Lenka", "Bram", "be", "laughing", turn=1)
    thoughts = say(brain, "Selene", "Bram", "be", "laughing", turn=2, perspective=Perspective(polarity=Polarity.NEGATIVE))
    assert [m.source for m in thoughts.negation_conflicts] == ["Lenka"]


def test_brain_reports_cardinality_conflict_with_both_sources(brain):
    say(brain, "Lenka", "Bram", "be-from", "the Netherlands", turn=1, s_types=["person"])
    thoughts = say(brain, "Selene", "Bram", "be-from", "Belgium", turn=2)
    values = {v.value: v.sources for v in thoughts.cardinality_conflicts}
    assert values == {"the Netherlands": ("Lenka",), "Belgium": ("Selene",)}


def test_many_valued_predicates_have_no_cardinality_conflict(brain):
    say(brain, "Lenka", "Bram", "like", "romantic movies", turn=1)
    thoughts = say(brain, "Bram", "Bram", "like", "science fiction movies", turn=2)
    assert thoughts.cardinality_conflicts == ()


def test_gaps_come_from_the_ontology_domain_and_shrink_as_the_brain_learns(brain):
    thoughts = say(brain, "Selene", "Selene", "be-from", "Mexico", s_types=["person"])
    gaps = [g.predicate for g in thoughts.subject_gaps]
    assert "be-from" not in gaps
    assert gaps[0] == "work-as"  # ordered by the ontology's n2mu:gapRank
    assert {"live-in", "work-at", "like"} <= set(gaps)
    assert [g.predicate for g in brain.gaps("Selene")] == gaps
    assert brain.gaps("an unknown thing") == []


def test_overlaps_name_others_with_the_same_predicate_and_object(brain):
    say(brain, "Bram", "Bram", "like", "rabbits", turn=1)
    thoughts = say(brain, "Lenka", "Lenka", "like", "rabbits", turn=2)
    assert [(o.entity, o.sources) for o in thoughts.overlaps] == [("Bram", ("Bram",))]
    assert thoughts.overlap_count == 1


def test_overlaps_count_everyone_but_name_only_a_few(brain):
    people = [f"Person {i}" for i in range(12)]
    for turn, name in enumerate(people, start=1):
        thoughts = say(brain, name, name, "be-from", "Amsterdam", turn=turn)
    assert thoughts.overlap_count == 11
    named = {o.entity for o in thoughts.overlaps}
    assert 0 < len(named) < 11 and named <= set(people[:-1])


def test_trust_falls_with_denials_conflicts_and_uncertainty_and_rises_with_corroboration(brain):
    say(brain, "Lenka", "Lenka", "be-from", "Serbia", turn=1)
    baseline = brain.trust("Lenka")
    assert baseline.claims == 1 and baseline.value > 0.5
    say(brain, "Selene", "Lenka", "be-from", "Serbia", turn=2)
    assert brain.trust("Lenka").corroborated == 1
    assert brain.trust("Lenka").value > baseline.value
    say(brain, "Piek", "Bram", "be", "laughing", turn=3, perspective=Perspective(certainty=Certainty.POSSIBLE))
    say(brain, "Selene", "Bram", "be", "laughing", turn=4, perspective=Perspective(polarity=Polarity.NEGATIVE))
    say(brain, "Selene", "Bram", "be-from", "Belgium", turn=5)
    say(brain, "Piek", "Bram", "be-from", "the Netherlands", turn=6)
    piek = brain.trust("Piek")
    assert (piek.denied_by_others, piek.conflicts, piek.uncertain) == (1, 1, 1)
    assert piek.value < baseline.value
    assert brain.trust("nobody").value == 0.5


def test_object_relabelled_by_a_person_keeps_the_new_label_over_a_higher_scored_sighting(brain):
    brain.capture_observation(Observation("front-camera", "cat", 0.6, at(1), object_id="1"))
    assert brain.observed_object("1").label == "cat"
    brain.relabel(Relabelling("1", "rabbit", "Bram", chat=1, turn=1, time=at(2), utterance="That is not a cat but a rabbit"))
    later = brain.capture_observation(Observation("front-camera", "cat", 0.9, at(3), object_id="1"))
    assert (later.label, later.label_source) == ("rabbit", "Bram")
    assert later.first_seen == at(1) and later.last_seen == at(3)


def test_seen_follows_subclasses_and_ignores_corrected_labels(brain):
    brain.capture_observation(Observation("front-camera", "cat", 0.7, at(1), object_id="1"))
    brain.relabel(Relabelling("1", "rabbit", "Bram", chat=1, turn=1, time=at(2)))
    brain.capture_observation(Observation("front-camera", "panda", 0.8, at(3), object_id="2"))
    brain.capture_observation(Observation("front-camera", "cup", 0.9, at(4), object_id="3"))
    assert [o.label for o in brain.seen("animal")] == ["rabbit", "panda"]
    assert brain.seen("cat") == []
    assert [o.label for o in brain.seen()] == ["rabbit", "panda", "cup"]


def test_observation_is_attributed_to_the_sensor_with_its_confidence(brain):
    brain.capture_observation(Observation("front-camera", "cup", 0.42, at(1), object_id="7"))
    [answer] = brain.answer("object-7", "be", None)
    [mention] = answer.mentions
    assert (mention.source, mention.source_kind, mention.confidence) == ("front-camera", "sensor", 0.42)
    assert mention.perspective.certainty is Certainty.POSSIBLE


def test_recognised_face_is_linked_to_the_friend(brain):
    brain.add_friend("Bram")
    brain.capture_observation(Observation("face-recognizer", "Bram", 0.93, at(1), face=True))
    [answer] = brain.answer("leolani", "see", "bram")
    assert answer.mentions[0].source == "face-recognizer"
    rows = brain.backend.select(
        "PREFIX owl: <http://www.w3.org/2002/07/owl#> SELECT ?w WHERE { GRAPH ?g { ?f owl:sameAs ?w } }",
        {"f": __import__("pyoxigraph").NamedNode("http://cltl.nl/leolani/friends/bram")},
    )
    assert [r["w"].value for r in rows] == ["http://cltl.nl/leolani/world/bram"]


def test_listings_friends_people_from_and_told_by(brain):
    brain.add_friend("Selene")
    brain.add_friend("Lenka")
    say(brain, "Selene", "Selene", "be-from", "Mexico", turn=1)
    say(brain, "Lenka", "Lenka", "be-from", "Serbia", turn=2)
    say(brain, "Lenka", "Bram", "like", "romantic movies", turn=3)
    assert brain.friends() == ["Lenka", "Selene"]
    assert brain.people_from("mexico") == ["Selene"]
    assert sorted((a.object for a in brain.told_by("Lenka")), key=str.casefold) == ["romantic movies", "Serbia"]
    assert brain.is_friend("lenka") and not brain.is_friend("Bram")


def test_chat_ids_are_unique_minted_ids_in_the_order_of_their_times(brain):
    from brain_store import ids
    from brain_store.brain import Brain

    first = [brain.start_chat("Lenka", at(0)), brain.start_chat("Bram", at(10)), brain.start_chat("Selene", at(20))]
    # A second brain on the same store (another client) mints its own ids without reading the store.
    later = [Brain(brain.backend, brain.ontology).start_chat(f"Person {i}", at(20 + i)) for i in range(4, 40)]
    chats = first + later
    assert all(ids.is_minted(c) for c in chats)
    assert len(set(chats)) == len(chats) == brain.stats().chats
    assert chats == sorted(chats)  # ids sort as the chats' times
    # Two chats started at the same instant still differ.
    assert brain.start_chat("Lenka", at(0)) != brain.start_chat("Lenka", at(0))


def test_stats_count_what_was_captured(brain):
    brain.add_friend("Lenka")
    brain.start_chat("Lenka", at(0))
    say(brain, "Lenka", "Lenka", "be-from", "Serbia")
    brain.capture_observation(Observation("front-camera", "cup", 0.9, at(1), object_id="1"))
    say(brain, "Lenka", "Lenka", "be-from", "Serbia", turn=2)  # said again: one claim, two mentions
    stats = brain.stats()
    assert (stats.claims, stats.mentions, stats.friends, stats.chats, stats.observations) == (2, 3, 1, 1, 1)
    assert brain.claim_count() == 2


def _dataset(data: bytes, fmt: RdfFormat) -> Dataset:
    return Dataset(parse(data, format=fmt))


def test_export_import_round_trip_in_every_dataset_format(brain):
    say(brain, "Lenka", "Bram", "like", 'romantic "movies"', perspective=Perspective(emotion=Emotion.SURPRISE))
    brain.capture_observation(Observation("front-camera", "cat", 0.7, at(1), object_id="1"))
    original = brain.export("nquads")
    for fmt in ("trig", "nquads", "jsonld"):
        from brain_store import open_brain

        other = open_brain("memory:")
        other.backend.clear()
        other.import_data(brain.export(fmt), fmt)
        assert _dataset(other.export("nquads"), RdfFormat.N_QUADS) == _dataset(original, RdfFormat.N_QUADS), fmt


def test_turtle_export_merges_the_graphs(brain):
    say(brain, "Lenka", "Bram", "like", "cats")
    triples = list(parse(brain.export("turtle"), format=RdfFormat.TURTLE))
    assert any(t.object.value == "http://cltl.nl/leolani/world/cats" for t in triples)


def test_reset_forgets_everything_but_the_ontology(brain):
    say(brain, "Lenka", "Bram", "like", "cats")
    brain.reset()
    assert brain.answer(None, None, None) == []
    assert brain.stats().claims == 0
    assert brain.ontology.is_functional("be-from")
    assert brain.stats().triples > 100  # the ontology is back


def test_thoughts_carry_the_trust_in_the_speaker(brain):
    say(brain, "Lenka", "Lenka", "be-from", "Serbia", turn=1)
    thoughts = say(brain, "Selene", "Lenka", "be-from", "Mexico", turn=2)
    assert thoughts.trust == brain.trust("Selene")
    assert thoughts.trust.conflicts == 1


def test_chats_are_counted_per_partner(brain):
    brain.start_chat("Lenka", at(0))
    brain.start_chat("Bram", at(10))
    brain.start_chat("Lenka", at(20))
    assert brain.chats_per_partner() == {"Lenka": 2, "Bram": 1}
    assert (brain.chat_count("lenka"), brain.chat_count("Bram"), brain.chat_count("Selene")) == (2, 1, 0)


def test_answer_any_reaches_several_predicates_and_keeps_only_the_wanted_claims(brain):
    say(brain, "Lenka", "Priya", "live-in", "Pune", turn=1)
    say(brain, "Lenka", "Kofi", "work-in", "Kumasi", turn=2)
    say(brain, "Lenka", "Kofi", "like", "tea", turn=3)
    found = brain.answer_any(["live-in", "work-in", "work-at"])
    assert {(a.subject, a.predicate, a.object) for a in found} == {("Priya", "live-in", "Pune"),
                                                                   ("Kofi", "work-in", "Kumasi")}
    kept = brain.answer_any(["live-in", "work-in"], keep=lambda s, p, o: o == "Kumasi")
    assert [(a.subject, a.object) for a in kept] == [("Kofi", "Kumasi")]
    assert kept[0].mentions[0].source == "Lenka"
    assert brain.answer_any([]) == []


def test_chat_times_are_when_each_chat_with_a_person_began(brain):
    brain.add_friend("Femke")
    brain.start_chat("Femke", at(30))
    brain.start_chat("Bram", at(10))
    brain.start_chat("Femke", at(20))
    assert brain.chat_times("femke") == [at(20), at(30)]
    assert brain.chat_times("Nobody") == []
