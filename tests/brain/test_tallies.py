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
