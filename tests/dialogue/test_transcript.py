"""The transcript language: every line kind, and malformed lines named by file and line."""

from datetime import datetime

import pytest

from leolani_cli.dialogue.transcript_lines import Arrives, Expect, Friend, Leaves, Lenient, Says, Seed, Seen, Sees, SetDate, Told
from leolani_cli.dialogue.transcript import TranscriptError, parse_line, read_transcript


@pytest.mark.parametrize("text, expected", [
    ("[Selene arrives]", Arrives("Selene", 1)),
    ("[Mary_Ann leaves]", Leaves("Mary Ann", 1)),
    ("[sees cat]", Sees("cat", 1.0, None, 1)),
    ("[sees cat 0.7]", Sees("cat", 0.7, None, 1)),
    ("[sees teddy bear 0.6 #3]", Sees("teddy bear", 0.6, "3", 1)),
    ("Selene: My name is Selene.", Says("Selene", "My name is Selene.", 1.0, 1)),
    ("Selene (0.4): My name is Selene.", Says("Selene", "My name is Selene.", 0.4, 1)),
    ("L: Hi there.", Expect("Hi there.", False, 1)),
    ("L~ hi .*", Expect("hi .*", True, 1)),
    ("@date 2018-05-12", SetDate(datetime(2018, 5, 12), 1)),
    ("@date 2018-05-12T10:30", SetDate(datetime(2018, 5, 12, 10, 30), 1)),
    ("@friend Bram", Friend("Bram", 1)),
    ("@told Bram: I am from the Netherlands.", Told("Bram", "I am from the Netherlands.", 1)),
    ("@seen panda 0.9 #7", Seen("panda", 0.9, "7", 1)),
    ("@seed 4", Seed(4, 1)),
    ("@lenient", Lenient(1)),
])
def test_each_line_kind_parses_to_its_event(text, expected):
    assert parse_line(text, "t.txt", 1) == expected


def test_blank_lines_are_ignored():
    assert parse_line("   ", "t.txt", 1) is None


@pytest.mark.parametrize("text, problem", [
    ("[Bram dances]", "unknown event"),
    ("[sees]", "needs a label"),
    ("[sees cat 1.7]", "not between 0 and 1"),
    ("Bram (high): hi", "not a number"),
    ("@date yesterday", "@date needs a date"),
    ("@frobnicate", "unknown directive"),
    ("@told Bram", "@told needs NAME: utterance"),
    ("L~ (unclosed", "bad regular expression"),
    ("just some words", "cannot read"),
    ("Robert'); DROP TABLE friends;--: hi", "cannot read"),
])
def test_malformed_line_error_names_file_and_line(text, problem):
    with pytest.raises(TranscriptError) as caught:
        parse_line(text, "bad.txt", 7)
    assert str(caught.value).startswith("bad.txt:7: ")
    assert problem in str(caught.value)


def test_read_transcript_reports_the_line_number_of_a_malformed_line(tmp_path):
    path = tmp_path / "broken.txt"
    path.write_text("# Title\n[Bram arrives]\n\nwhat is this\n", encoding="utf-8")
    with pytest.raises(TranscriptError, match=r"broken\.txt:4: cannot read"):
        read_transcript(path)


def test_first_comment_is_the_title(tmp_path):
    path = tmp_path / "t.txt"
    path.write_text("# Meeting\n# second\n[Bram arrives]\n", encoding="utf-8")
    assert read_transcript(path).title == "Meeting"


def test_a_date_that_leaves_the_clock_no_room_to_advance_is_a_line_error():
    with pytest.raises(TranscriptError, match=r"^t\.txt:3: @date 9999-12-31T23:59:59 leaves the clock no room"):
        parse_line("@date 9999-12-31T23:59:59", "t.txt", 3)


def test_a_date_with_a_time_zone_is_kept_as_local_time():
    from datetime import timezone

    line = parse_line("@date 2018-05-12T10:00+00:00", "t.txt", 1)
    expected = datetime(2018, 5, 12, 10, tzinfo=timezone.utc).astimezone().replace(tzinfo=None)
    assert line == SetDate(expected, 1) and line.time.tzinfo is None
