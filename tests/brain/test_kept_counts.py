"""Counts kept as the brain changes for answers that once read every one of a kind (issue 16,
point 3): her friends, and the people said to be from a place. Each agrees with counting the
graphs after every kind of write, on every backend (those that do not report their writes count)."""

from __future__ import annotations

from brain_store import Certainty, Perspective, Polarity, open_brain
from brain_store.people import friend_count
from tests.brain.helpers import at, say


def _agree(brain, place: str) -> int:
    assert brain.count_people_from(place) == len(brain.people_from(place))
    assert brain.friend_count() == friend_count(brain.backend) == len(brain.friends())
    return brain.count_people_from(place)


def test_people_from_a_place_and_friends_are_kept_through_every_kind_of_write(brain):
    assert _agree(brain, "Ghana") == 0
    brain.add_friend("Kofi")
    say(brain, "Kofi", "Kofi", "be-from", "Ghana")
    assert _agree(brain, "Ghana") == 1
    say(brain, "Ama", "Ama", "be-from", "Ghana", turn=2, second=1)
    say(brain, "Kofi", "Ama", "be-from", "Ghana", turn=3, second=2)  # the same claim again: no new person
    assert _agree(brain, "Ghana") == 2
    # Denied by its only source, later: no longer counted; hedged, still counted.
    say(brain, "Ama", "Ama", "be-from", "Ghana", turn=4, second=3, perspective=Perspective(polarity=Polarity.NEGATIVE))
    say(brain, "Kofi", "Ama", "be-from", "Ghana", turn=5, second=4, perspective=Perspective(polarity=Polarity.NEGATIVE))
    assert _agree(brain, "Ghana") == 1
    say(brain, "Esi", "Esi", "be-from", "Ghana", turn=6, second=5, perspective=Perspective(certainty=Certainty.PROBABLE))
    brain.add_friend("Esi")
    brain.add_friend("kofi")  # a friend already, whatever the case
    say(brain, "Esi", "Esi", "be-from", "Peru", turn=7, second=6)  # another place: this count unchanged
    assert _agree(brain, "Ghana") == 2
    assert _agree(brain, "Peru") == 1
    brain.start_chat("Yaw", at(10))  # a partner, not a friend
    assert _agree(brain, "Ghana") == 2
    brain.import_data(brain.export("nquads"), "nquads")  # nothing new
    assert _agree(brain, "Ghana") == 2
    brain.reset()
    assert _agree(brain, "Ghana") == 0


def test_a_kept_count_is_counted_once_then_follows_the_writes(tmp_path):
    location = str(tmp_path / "brain")
    with open_brain(location) as brain:
        for i, who in enumerate(["Kofi", "Ama", "Esi"]):
            brain.add_friend(who)
            say(brain, who, who, "be-from", "Ghana", turn=i + 1, second=i)
        assert (brain.count_people_from("Ghana"), brain.friend_count()) == (3, 3)
    with open_brain(location) as brain:
        kept = {k: v for k, v in brain.tallies.counts.items() if k.startswith("subjects ")}
        assert list(kept.values()) == [3]  # read from the file: not counted again
        assert brain.tallies.counts["friends"] == 3
        brain.add_friend("Yaw")
        say(brain, "Yaw", "Yaw", "be-from", "Ghana", turn=9, second=9)
        assert brain.count_people_from("Ghana") == len(brain.people_from("Ghana")) == 4
        assert brain.friend_count() == 4
