"""`leolani eval tomi` and `eval babi` on slices of the real benchmark files, with thresholds."""

import subprocess
import sys
from pathlib import Path

import pytest

from leolani_cli.dialogue.story_eval import StoryFormatError, evaluate, read_stories
from tests.conftest import shared_dir

BENCH = shared_dir() / "benchmarks"
BABI = sorted((BENCH / "babi").glob("qa*_test.txt"))
LEOLANI = str(Path(sys.executable).parent / "leolani")


def test_the_benchmarks_are_there():
    assert (BENCH / "tomi" / "fb_all_test.txt").is_file()
    assert [p.name.split("_")[0] for p in BABI] == ["qa10", "qa11", "qa12", "qa13", "qa1", "qa6", "qa9"]


def test_tomi_first_order_reality_and_memory_on_the_first_300_stories():
    score = evaluate(BENCH / "tomi" / "fb_all_test.txt", limit=300)
    assert score.stories == 300
    for kind in score.asked:
        if not kind.startswith("second_order"):
            assert score.accuracy(kind) >= 99.0, (kind, score.misses[:3])
    # Second order: the true second-order answer; ToMi labels some of these with the object's last
    # place instead (see docs/PERFORMANCE.md), so the bar here is lower.
    assert all(score.accuracy(k) >= 60.0 for k in score.asked if k.startswith("second_order"))


def test_her_second_order_answers_are_what_tomis_own_first_order_labels_imply():
    # bench/tomi_label_audit.py decides second-order questions from ToMi's first-order labels alone
    # (no tracker); where it decides one, her answer is what it implies, whatever the label says.
    from bench.tomi_label_audit import implied_labels

    path = BENCH / "tomi" / "fb_all_test.txt"
    implied = implied_labels(path)
    score = evaluate(path, limit=300)
    missed = {m.line: m for m in score.misses if m.kind.startswith("second_order")}
    asked = {q.line for story in read_stories(path, limit=300) for q in story.lines if hasattr(q, "answer")}
    decided = [line for line in asked if line in implied and implied[line][2] is not None]
    assert len(decided) > 60
    for line in decided:
        question, label, should = implied[line]
        if line in missed:
            assert label != should, (question, label, missed[line].said)  # a contradicted label
        else:
            assert label == should, question  # she matched a label the audit calls contradicted
    assert implied[369][1:] == ("green_basket", "blue_container")  # the label contradicts the story


@pytest.mark.parametrize("path", BABI, ids=lambda p: p.name.split("_")[0])
def test_babi_task_on_its_first_40_stories(path):
    score = evaluate(path, limit=40)
    (kind,) = score.asked
    assert score.asked[kind] >= 40 and score.accuracy(kind) >= 99.0, score.misses[:3]


def test_a_malformed_line_or_missing_file_is_one_line_error(tmp_path):
    bad = tmp_path / "qa1_bad.txt"
    bad.write_text("1 Mary went to the garden.\nno number here\n", encoding="utf-8")
    with pytest.raises(StoryFormatError, match=r"qa1_bad.txt:2:"):
        list(read_stories(bad))
    done = subprocess.run([LEOLANI, "eval", "babi", str(bad)], capture_output=True, text=True)
    assert done.returncode != 0 and done.stderr.count("\n") == 1 and "qa1_bad.txt:2" in done.stderr
    done = subprocess.run([LEOLANI, "eval", "tomi", str(tmp_path / "none.txt")], capture_output=True, text=True)
    assert done.returncode != 0 and done.stderr.startswith("leolani: error:") and "Traceback" not in done.stderr


def test_the_command_prints_accuracy_per_type_and_time_per_story():
    done = subprocess.run([LEOLANI, "eval", "tomi", str(BENCH / "tomi" / "fb_all_test.txt"), "--limit", "12",
                           "--errors", "1"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "reality" in done.stdout and "memory" in done.stdout and "ms/story" in done.stdout
    assert "12 stories in" in done.stdout
