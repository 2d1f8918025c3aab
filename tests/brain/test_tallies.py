"""Counts kept as the brain changes (brain_store/tallies.py) agree with counting the GRaSP graphs."""

from __future__ import annotations

from brain_store import Observation, open_brain, queries
from brain_store.people import partner_count
from brain_store.tallies import FILE
from tests.brain.helpers import at, say


def counted_claims(brain) -> int:
    return int(brain.backend.select(queries.CLAIM_COUNT)[0]["n"].value)


def test_claim_and_partner_counts_follow_every_kind_of_write(brain):
    assert (brain.claim_count(), brain.partner_count()) == (0, 0)
    brain.start_chat("Lenka", at(0))
    say(brain, "Lenka", "Lenka", "like", "cat")
    say(brain, "Bram", "Lenka", "like", "cat", turn=2)  # the same claim again: not a new one
    say(brain, "Bram", "Lenka", "be-from", "Serbia", turn=3)
    brain.start_chat("Bram", at(10))
    brain.start_chat("lenka", at(20))  # the same person, whatever the case
    brain.capture_observation(Observation("front-camera", "cup", 0.9, at(30)))
    assert brain.claim_count() == counted_claims(brain) == 3
    assert brain.partner_count() == partner_count(brain.backend) == 2
    brain.import_data(brain.export("nquads"), "nquads")  # nothing new
    assert brain.claim_count() == counted_claims(brain)
    brain.reset()
    assert (brain.claim_count(), brain.partner_count()) == (0, 0)


def test_an_embedded_brain_keeps_its_counts_across_processes_and_counts_again_after_a_crash(tmp_path):
    location = str(tmp_path / "brain")
    with open_brain(location) as brain:
        brain.start_chat("Lenka", at(0))
        say(brain, "Lenka", "Lenka", "like", "cat")
    assert (tmp_path / "brain" / FILE).exists()
    with open_brain(location) as brain:
        assert brain.tallies.counts == {"claims": 1, "partners": 1}
        say(brain, "Lenka", "Lenka", "like", "dog", turn=2)
        # While it is open and changed, no file vouches for counts that a crash would leave stale.
        assert not (tmp_path / "brain" / FILE).exists()
        assert brain.claim_count() == 2
    # A brain whose counts were lost (as after a crash) counts them from the graphs when asked.
    (tmp_path / "brain" / FILE).unlink()
    with open_brain(location) as brain:
        assert brain.tallies.counts == {}
        assert (brain.claim_count(), brain.partner_count()) == (2, 1)


def test_talked_to_gives_how_many_and_the_last_few_most_recent_first(brain):
    for i, name in enumerate(["Ann", "Bob", "Cas", "Ann", "Dee", "Eve", "Fay", "Bob"]):
        brain.start_chat(name, at(i))
    count, recent = brain.talked_to(3)
    assert count == 6
    assert recent == ["Bob", "Fay", "Eve"]
    assert brain.talked_to(10) == (6, ["Bob", "Fay", "Eve", "Dee", "Ann", "Cas"])


def test_trust_kept_per_source_is_trust_read_from_the_graphs(brain):
    from brain_store import Certainty, Perspective, Polarity
    from brain_store.thoughts import trust_tally_of

    no = Perspective(polarity=Polarity.NEGATIVE)
    maybe = Perspective(certainty=Certainty.PROBABLE)
    say(brain, "Lenka", "Piek", "be-from", "Amsterdam", turn=1, second=1)
    say(brain, "Bram", "Piek", "be-from", "Rotterdam", turn=2, second=2)  # a one-valued predicate: conflict
    say(brain, "Lenka", "Bram", "like", "cat", turn=3, second=3)
    say(brain, "Selene", "Bram", "like", "cat", turn=4, second=4, perspective=no)  # denies Lenka
    say(brain, "Bram", "Bram", "like", "cat", turn=5, second=5)  # confirms Lenka
    say(brain, "Lenka", "Bram", "like", "dog", turn=6, second=6, perspective=maybe)
    say(brain, "Lenka", "Bram", "like", "cat", turn=7, second=7, perspective=no)  # Lenka changes her mind
    brain.capture_statements([])
    for source in ("Lenka", "Bram", "Selene", "Nobody"):
        assert brain.trust(source).value == brain.trust(source.lower()).value
        if brain.tallies is not None:
            assert brain.tallies.trust_tally(source, lambda: None) == trust_tally_of(brain.backend, brain.ontology, source)
    lenka = brain.trust("Lenka")
    assert (lenka.claims, lenka.conflicts, lenka.uncertain) == (3, 1, 1)
    # Her latest stance on cats is negative: Selene shares it, Bram contradicts it.
    assert (lenka.denied_by_others, lenka.corroborated) == (1, 1)
    assert brain.trust("Nobody").claims == 0


def test_the_last_partners_kept_across_processes_are_those_the_chat_times_give(tmp_path):
    location = str(tmp_path / "brain")
    with open_brain(location) as brain:
        for i, name in enumerate(["Ann", "Bob", "Cas"]):
            brain.start_chat(name, at(i))
        assert brain.talked_to(2) == (3, ["Cas", "Bob"])
    with open_brain(location) as brain:
        brain.start_chat("Ann", at(10))  # kept as it starts, not read again
        assert brain.talked_to(3) == (3, ["Ann", "Cas", "Bob"])
    (tmp_path / "brain" / FILE).unlink()  # lost (as after a crash): read from the chats' times
    with open_brain(location) as brain:
        assert brain.talked_to(3) == (3, ["Ann", "Cas", "Bob"])
