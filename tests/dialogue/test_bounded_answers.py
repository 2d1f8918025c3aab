"""Answers whose length does not grow with the brain: a conflict among many sources names a few
and counts the rest; "Who have you talked to?" counts and names the last few (issue 16)."""

from __future__ import annotations

from leolani_cli.dialogue.replay import replay_file

TOLD = ["Ann", "Cas", "Dee", "Eve", "Fay", "Gus"]


def test_a_conflict_among_many_sources_names_a_few_and_counts_the_rest(tmp_path):
    places = ["Amsterdam", "Utrecht", "Delft", "Leiden", "Breda", "Assen"]
    lines = ["@date 2018-06-04T09:00"] + [f"@told {who}: Piek is from {place}." for who, place in zip(TOLD, places)]
    lines += ["@friend Bram", "[Bram arrives]", "L: Hi Bram, nice to see you.", "L: Bram, where are you from?", "Bram: Piek is from Rotterdam.",
              "L: I am surprised.", "L: Piek is from Amsterdam, says Ann.", "L: Piek is from Utrecht, says Cas.",
              "L: Piek is from Delft, says Dee.", "L: I heard it from 3 other sources too.",
              "L: Piek is from Rotterdam, says Bram."]
    path = tmp_path / "many.txt"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    result = replay_file(str(path), fold_case=False)
    assert result.passed, "\n".join(result.diff())


def test_who_have_you_talked_to_counts_and_names_the_last_five():
    from datetime import datetime, timedelta

    from brain_store import open_brain
    from leolani_cli.dialogue.ask import ask
    from leolani_cli.dialogue.clock import WallClock

    brain = open_brain("memory:")
    start = datetime(2018, 6, 4, 9)
    for i, who in enumerate(TOLD + ["Bram", "Lenka", "Ann"]):
        brain.start_chat(who, start + timedelta(minutes=i))
    asked = ask(brain, "Who have you talked to?", "Lenka", WallClock())
    assert asked.lines == ["I have talked to 8 people, most recently Ann, you, Bram, Gus and Fay."]
    few = open_brain("memory:")
    for i, who in enumerate(["Bram", "Lenka", "Bram"]):
        few.start_chat(who, start + timedelta(minutes=i))
    assert ask(few, "Who have you talked to?", "Lenka", WallClock()).lines == ["I have talked to Bram and you."]


def test_a_question_naming_an_object_in_fewer_words_reads_the_objects_it_names_not_every_claim():
    from brain_store import open_brain
    from leolani_cli.dialogue.ask import ask
    from leolani_cli.dialogue.clock import WallClock
    from tests.brain.helpers import rows_read, say

    brain = open_brain("memory:")
    for i in range(400):
        say(brain, f"Person{i}", f"Person{i}", "like", f"thing number {i}", second=i)
    say(brain, "Bram", "Bram", "like", "old stamps", second=500)
    say(brain, "Ann", "Ann", "like", "parrots", second=501)
    read = rows_read(brain)
    assert ask(brain, "Who likes stamps?", "Lenka", WallClock()).lines == ["Bram likes old stamps, Bram said."]
    assert sum(read) < 40, read  # 400 other claims of "like"
    read.clear()
    assert ask(brain, "Who likes birds?", "Lenka", WallClock()).lines == ["Ann likes parrots, Ann said."]
    assert sum(read) < 40, read
