"""Issue 9's rules, each on its own: matching a question to stored claims, WordNet kinds, her own
facts, times as said, and `leolani eval dialogue`. Real grammar, real WordNet table, real brain."""

import json
from datetime import datetime
from pathlib import Path

import pytest

from leolani_cli.app import run
from leolani_cli.commands.eval_cmd import dialogue_group, point_group
from leolani_cli.dialogue import matching
from leolani_cli.dialogue.identity import load_self
from leolani_cli.dialogue.language import Speech
from leolani_cli.dialogue.when import date_said, when_said
from leolani_cli.lexicon.kinds import noun_is_a


@pytest.mark.parametrize("word, kind, expected", [
    ("heron", "bird", True), ("teddy bear", "animal", False), ("teddy bear", "toy", True),
    ("lisbon", "city", True), ("lisbon", "country", False), ("chile", "country", True),
    ("violinist", "musician", True), ("cello", "instrument", True), ("saucepan", "animal", False),
    ("leek", "vegetable", True), ("wardrobe", "furniture", True), ("tractor", "vehicle", True),
])
def test_kinds_come_from_wordnet(word, kind, expected):
    assert noun_is_a(word, kind) is expected


def test_a_whole_phrase_wordnet_knows_is_not_read_by_its_head():
    assert not matching.is_a("teddy bear", "animal")  # a bear, but the phrase is a toy
    assert matching.is_a("grey heron", "bird")  # not in WordNet: its head is


@pytest.mark.parametrize("asked, wh, stored, obj, object_asked, expected", [
    ("live", "where", "live-in", "pune", True, True),
    ("work", "where", "work-as", "nurse", True, False),  # where asks for a place
    ("born", "when", "born-in", "1987", True, True),
    ("born", "where", "born-in", "1987", True, False),  # a year is not a place
    ("sing", None, "sing-in", "choir", False, True),  # does priya sing
    ("job", "what", "be", "nurse", True, True),
    ("job", "what", "be", "tall", True, False),  # not a job: WordNet has no person "tall"
    ("job", "what", "work-as", "translator", True, True),
    ("be", "who", "work-as", "translator", False, True),
    ("like", "what", "hate", "snow", True, False),
])
def test_a_question_reaches_the_stored_predicates_by_the_grammars_rules(asked, wh, stored, obj, object_asked,
                                                                        expected):
    assert matching.predicate_matches(asked, wh, stored, obj, object_asked) is expected


@pytest.mark.parametrize("asked, stored, expected", [
    ("stamps", "old stamp", True), ("paella", "paella on sundays", True), ("bird", "parrot", True),
    ("animal", "laptop", False), ("green tea", "tea", False),
])
def test_an_object_said_in_fewer_words_or_as_a_kind_reaches_the_stored_one(asked, stored, expected):
    assert matching.object_matches(asked, stored) is expected


@pytest.mark.parametrize("label, utterance, said", [
    ("taxi", "I drive a taxi.", "a taxi"), ("cello", "Kofi plays the cello.", "the cello"),
    ("old stamp", "I collect old stamps.", "old stamps"), ("glass", "Aiko wears glasses.", "glasses"),
    ("meat", "I do not eat meat.", "meat"), ("bus", "I have a car.", None),
    ("swimming in the lake", "Ines loves swimming in the lakes.", "swimming in the lakes"),
    ("walk on the beach", "I like a walk on the beaches.", "a walk on the beaches"),
])
def test_the_object_is_said_with_the_article_and_number_its_source_used(label, utterance, said):
    assert matching.object_as_said(label, [utterance]) == said


def test_the_past_is_kept_as_said():
    assert matching.past_as_said("grow-up", ["I grew up in Porto."])
    assert matching.past_as_said("born-in", ["I was born in 1987."])
    assert not matching.past_as_said("live-in", ["I live in Pune."])


def test_her_own_facts_are_parsed_from_the_data_file():
    own = load_self()
    assert own.name == "Leolani"
    assert own.about("leolani", "be", None)[0].object == "robot"
    assert own.about(None, "make", "leolani")


def test_times_are_said_as_people_say_them():
    speech, now = Speech(), datetime(2024, 11, 10, 10, 0)
    assert when_said(speech, datetime(2024, 11, 10, 9, 59, 30), now) == "just now"
    assert when_said(speech, datetime(2024, 11, 10, 8, 0), now) == "today at 8:00, two hours ago"
    assert when_said(speech, datetime(2024, 11, 9, 17, 0), now) == "yesterday at 17:00"
    assert when_said(speech, datetime(2024, 11, 8, 17, 0), now) == "two days ago, on Friday 8 November"
    assert when_said(speech, datetime(2024, 5, 12, 17, 0), now) == "on Sunday 12 May"
    assert date_said(datetime(2023, 5, 12), now) == "Friday 12 May 2023"


def test_eval_dialogue_groups_files_by_point_and_by_topic(tmp_path, capsys):
    assert dialogue_group(Path("b1-any-predicate-live-town.txt")) == "b1-any-predicate-live"
    assert point_group(Path("b1-any-predicate-live-town.txt")) == "b1-any"
    good = "# ok\n@lenient\n@friend Tess\n[Tess arrives]\nTess: What is my name?\nL~ .*\\btess\\b.*\n"
    bad = "# bad\n@lenient\n@friend Tess\n[Tess arrives]\nTess: What is my name?\nL~ .*\\bnobody\\b.*\n"
    (tmp_path / "x1-names-a.txt").write_text(good, encoding="utf-8")
    (tmp_path / "x1-names-b.txt").write_text(bad, encoding="utf-8")
    (tmp_path / "x1-other-c.txt").write_text(good, encoding="utf-8")
    assert run(["eval", "dialogue", str(tmp_path), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["passed"] == 2 and report["files"] == 3
    assert report["groups"]["x1-names"] == {"passed": 1, "files": 2, "rate": 50.0, "failed": ["x1-names-b.txt"]}
    assert run(["eval", "dialogue", str(tmp_path / "missing")]) == 4
