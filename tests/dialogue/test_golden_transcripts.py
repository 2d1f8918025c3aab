"""Every transcript in transcripts/ replays on a fresh brain exactly as written (compared whole)."""

from pathlib import Path

import pytest

from leolani_cli.dialogue.replay import matches, normalise, replay_file, updated_text
from leolani_cli.dialogue.transcript import read_transcript

TRANSCRIPTS = sorted((Path(__file__).resolve().parents[2] / "transcripts").glob("*.txt"))


def test_there_are_the_appendix_dialogues_and_at_least_twenty_more():
    names = [p.name for p in TRANSCRIPTS]
    assert sum(n.startswith("appendix-") for n in names) == 4
    assert len(names) >= 25


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=lambda p: p.stem)
def test_transcript_replays_as_written_capitals_included(path):
    result = replay_file(str(path), fold_case=False)
    assert result.passed, "\n".join(result.diff())


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=lambda p: p.stem)
def test_update_of_a_passing_transcript_changes_nothing(path):
    transcript = read_transcript(path)
    result = replay_file(str(path))
    assert updated_text(transcript, result) == path.read_text(encoding="utf-8")


def test_normalisation_folds_case_space_quotes_and_final_punctuation():
    assert normalise("  Lenka  is from \u2018Serbia\u2019, Lenka said. ") == "lenka is from 'serbia', lenka said"
    assert normalise("Guess what? I just saw a cat!") == "guess what? i just saw a cat"


def test_case_sensitive_comparison_tells_capitals_apart():
    from leolani_cli.dialogue.transcript_lines import Expect

    assert matches(Expect("Bram is from Italy."), "bram is from italy")
    assert not matches(Expect("Bram is from Italy."), "bram is from italy", fold_case=False)
    assert matches(Expect("Bram is from Italy."), "Bram is from Italy", fold_case=False)
    # L~ patterns are case-insensitive by the format's own definition.
    assert matches(Expect(r"Bram is from \w+", pattern=True), "bram is from Italy", fold_case=False)


def test_a_missing_or_extra_robot_line_fails_with_file_line_numbers(tmp_path):
    path = tmp_path / "meet.txt"
    path.write_text("# t\n[Selene arrives]\nL: Hi there, I would like to know you.\nL: Something else.\n", encoding="utf-8")
    result = replay_file(str(path))
    assert not result.passed
    diff = "\n".join(result.diff())
    assert f"{path}:2: after '[Selene arrives]'" in diff
    assert "- 4: L: Something else." in diff
    assert "+ L: My name is Leolani, what is your name?" in diff


def test_update_rewrites_the_robot_lines(tmp_path):
    path = tmp_path / "meet.txt"
    path.write_text("# t\n[Selene arrives]\nL: Wrong.\n", encoding="utf-8")
    transcript = read_transcript(path)
    text = updated_text(transcript, replay_file(str(path)))
    assert text == ("# t\n[Selene arrives]\nL: Hi there, I would like to know you.\n"
                    "L: My name is Leolani, what is your name?\n")


def test_a_pattern_that_backtracks_without_end_is_stopped_with_its_line(tmp_path):
    import time

    from leolani_cli.dialogue.replay import run_transcript
    from leolani_cli.dialogue.transcript import TranscriptError

    path = tmp_path / "slow.txt"
    # Said: "Nice to meet you aaaa…a." — the pattern's alternation doubles its work per "a".
    name = "A" + "a" * 40
    path.write_text(f"# t\n@lenient\n[{name} arrives]\n{name}: My name is {name}.\nL~ nice to meet you (a|aa)+b\n",
                    encoding="utf-8")
    started = time.monotonic()
    with pytest.raises(TranscriptError, match=r"slow\.txt:5: the pattern took longer than 1 s"):
        run_transcript(read_transcript(path))
    assert time.monotonic() - started < 60
