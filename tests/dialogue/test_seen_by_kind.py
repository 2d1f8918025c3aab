"""What she saw, read by kind and said a page at a time (issue 16 point 3): "Have you seen a
bird?" reads only the objects said to be a kind of bird; "What have you seen?" among many says how
many and the few seen last, the rest on request; the counts and labels kept as she sees are what a
recount of the graphs gives, after corrections too."""

from __future__ import annotations

from datetime import datetime, timedelta

from brain_store import open_brain, perception, tallies
from brain_store.model import Observation, Relabelling
from leolani_cli.dialogue.replay import replay_file

KINDS = ["cup", "heron", "chair", "dog", "book", "sparrow"]


def _replay(tmp_path, body: list[str], objects: int = 24) -> None:
    lines = ["@date 2018-06-16T09:00"]
    lines += [f"@seen {KINDS[i % len(KINDS)]} 0.8 #{i + 1}" for i in range(objects)]
    lines += ["@friend Bram", "@told Bram: I am from the Netherlands.", "[Bram arrives]", "L: Greetings Bram. Nice to see you again."] + body
    path = tmp_path / "seen.txt"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    result = replay_file(str(path), fold_case=False)
    assert result.passed, "\n".join(result.diff())


def test_everything_she_saw_is_said_a_page_at_a_time_the_last_seen_first(tmp_path):
    _replay(tmp_path, [
        "Bram: What have you seen?",
        "L: I have seen 24 things, most recently a sparrow, a book, a dog, a chair, a heron, a cup, a sparrow, a book,"
        " a dog and a chair.",
        "Bram: And the rest?",
        "L: Then a heron, a cup, a sparrow, a book, a dog, a chair, a heron, a cup, a sparrow and a book. That leaves"
        " four things.",
        "Bram: Keep going.",
        "L: Then a dog, a chair, a heron and a cup. That is all of them.",
        "Bram: How many objects have you seen?",
        "L: I saw 24 objects.",
    ])


def test_a_kind_reads_the_objects_of_that_kind(tmp_path):
    _replay(tmp_path, [
        "Bram: What birds did you see?",
        "L: I saw four sparrows and four herons.",
        "Bram: How many cups have you seen?",
        "L: I saw four cups.",
        "Bram: Have you ever seen a horse?",
        "L: No I have never seen a horse.",
    ])


def test_kept_object_counts_equal_a_recount_after_a_correction(tmp_path):
    location = str(tmp_path / "brain")
    start = datetime(2018, 6, 16, 9)
    with open_brain(location) as brain:
        brain.reset()
        for i in range(12):
            brain.capture_observation(Observation("front-camera", KINDS[i % len(KINDS)], 0.8, start + timedelta(seconds=i),
                                                  object_id=f"o{i}"))
        assert brain.seen_count() == 12
        labels = brain.object_labels()
        assert sorted(labels.values()) == sorted(KINDS)
        brain.capture_observation(Observation("front-camera", "cup", 0.9, start + timedelta(minutes=1), object_id="o1"))
        brain.relabel(Relabelling("o0", "rabbit", "Bram", "c1", 1, start + timedelta(minutes=2), "That is a rabbit",
                                  old_label="cup"))
        # Only the objects said to be a cup are read; the one corrected to a rabbit is no cup now.
        cups = brain.seen_as([iri for iri, text in brain.object_labels().items() if text == "cup"])
        assert sorted(o.object_id for o in cups) == ["o1", "o6"]  # o1 seen again, now as a cup with a higher score
        assert "rabbit" in brain.object_labels().values()
        assert brain.seen_page(0, 2)[0].object_id == "o1"  # seen last
    with open_brain(location, create=False) as brain:  # as kept across processes
        kept = brain.tallies.object_labels(lambda: {})
        assert kept == perception.object_labels(brain.backend)
        assert brain.tallies.counts[tallies.SEEN] == perception.object_count(brain.backend) == 12
        assert brain.repair_tallies(fix=False) == []


def test_nouns_that_name_no_kind_ask_for_everything_she_saw(tmp_path):
    # "things", "anything", "stuff": the grammar's general nouns (lexicon.toml), not WordNet kinds
    # (the first sense of "thing" is a situation, under which nothing she sees is filed).
    _replay(tmp_path, [
        "Bram: How many things have you seen?",
        "L: I saw three things.",
        "Bram: What stuff did you see?",
        "L: I saw a chair, a heron and a cup.",  # the newest first
        "Bram: Have you seen anything?",
        "L: Yes, I saw a chair, a heron and a cup.",
    ], objects=3)


def test_having_seen_nothing_at_all_is_said_as_such(tmp_path):
    _replay(tmp_path, [
        "Bram: Have you seen anything?",
        "L: No, I have not seen anything yet.",
        "Bram: Have you seen a heron?",
        "L: No I have never seen a heron.",
    ], objects=0)
