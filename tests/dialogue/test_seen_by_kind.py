"""What she saw, read by kind and said a page at a time (issue 16 point 3): "Have you seen a
bird?" reads only the objects said to be a kind of bird; "What have you seen?" among many says how
many and the few seen last, the rest on request; the counts and labels kept as she sees are what a
recount of the graphs gives, after corrections too."""

from __future__ import annotations

from datetime import datetime, timedelta

from brain_store import grasp, open_brain, perception, tallies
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


def _asked(brain, questions: list[str]) -> list[tuple[str, int]]:
    """Each question's reply and the rows the brain read for it (its third asking: first asks
    count what is not kept yet)."""
    from leolani_cli.dialogue.clock import TranscriptClock
    from leolani_cli.dialogue.controller import Controller
    from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
    from tests.brain.helpers import rows_read

    brain.backend.add(grasp.person_source_quads("Bram", friend=True))
    controller = Controller(brain, TranscriptClock(datetime(2018, 6, 17, 9)))
    controller.handle(FaceAppears("bram", "Bram", time=datetime(2018, 6, 17, 9)))
    read = rows_read(brain)
    found = []
    for _ in range(3):
        found = []
        for question in questions:
            read.clear()
            said = " ".join(a.text for a in controller.handle(Utterance(question, "bram")) if isinstance(a, Say))
            found.append((said, sum(read)))
    return found


def test_what_animals_she_saw_costs_its_labels_not_their_objects_and_stays_right_after_corrections(tmp_path):
    questions = ["What animals did you see?", "How many cats have you seen?", "Have you seen a cup?",
                 "Where did you see a dog?"]
    replies, rows = {}, {}
    for n in (4, 40):  # objects of each of four kinds
        with open_brain(str(tmp_path / f"brain{n}")) as brain:
            brain.reset()
            start = datetime(2018, 6, 16, 9)
            for i in range(4 * n):
                brain.capture_observation(Observation("front-camera", ["cat", "dog", "horse", "cup"][i % 4], 0.7,
                                                      start + timedelta(seconds=i), object_id=f"o{i}"))
            # "That is not a cat, it is a dog"; the camera takes a dog for a cat, surer; a cup denied.
            brain.relabel(Relabelling("o0", "dog", "Bram", "c1", 1, start + timedelta(hours=1), "That is a dog",
                                      old_label="cat"))
            brain.capture_observation(Observation("front-camera", "cat", 0.9, start + timedelta(hours=2), object_id="o1"))
            brain.relabel(Relabelling("o3", "bowl", "Bram", "c1", 2, start + timedelta(hours=3), "That is a bowl",
                                      old_label="cup"))
            answered = _asked(brain, questions)
            replies[n] = [said for said, _ in answered]
            rows[n] = [r for _, r in answered]
    # o1 is a cat now, seen last; o0 a dog since Bram said so at 10:00; o3 no cup.
    assert replies[4] == ["I saw four cats, four dogs and four horses.", "I saw four cats.", "Yes I have seen a cup.",
                          "I last saw a dog yesterday at 10:00."]
    assert replies[40] == ["I saw 40 cats, 40 dogs and 40 horses.", "I saw 40 cats.", "Yes I have seen a cup.",
                           "I last saw a dog yesterday at 10:00."]
    assert rows[40] == rows[4], rows  # the same rows whatever the number of objects behind the answer
