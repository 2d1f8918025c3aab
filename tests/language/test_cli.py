"""`leolani parse` and `leolani eval nlu`, in process and as real subprocesses."""

from __future__ import annotations

import json
import subprocess
import sys

from leolani_cli.app import run


def test_parse_json_has_the_lab_fields_and_null_for_the_asked_slot(capsys):
    assert run(["parse", "--json", "who likes me"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert (record["type"], record["subject"], record["predicate"], record["object"]) == ("wh-question", None, "like", "lenka")
    assert record["triples"][0]["predicate"] == "like"
    assert set(record["perspective"]) == {"certainty", "polarity", "sentiment", "emotion"}
    assert record["cues"] == []


def test_parse_reads_one_utterance_a_line_from_stdin_with_the_speaker_given():
    done = subprocess.run([sys.executable, "-m", "leolani_cli", "parse", "--json", "--speaker", "bram", "-"],
                          input="I like cats\nhello\n", capture_output=True, text=True)
    if done.returncode != 0 and "No module named leolani_cli.__main__" in done.stderr:
        done = subprocess.run([sys.executable, "-c", "import sys; from leolani_cli.app import main; sys.argv[0]='leolani'; main()",
                               "parse", "--json", "--speaker", "bram", "-"], input="I like cats\nhello\n",
                              capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lines = [json.loads(line) for line in done.stdout.splitlines()]
    assert [line["type"] for line in lines] == ["statement", "greeting"]
    assert lines[0]["subject"] == "bram"


def test_parse_without_json_renders_the_analysis(capsys):
    assert run(["parse", "I think Bram likes cats"]) == 0
    out = capsys.readouterr().out
    assert "statement" in out and "bram" in out and "think" in out


def test_eval_nlu_json_reports_accuracies_and_errors(tmp_path, capsys):
    gold = tmp_path / "gold.txt"
    gold.write_text("I am from serbia: lenka be-from serbia\nI like cats: lenka like dogs\n")
    assert run(["eval", "nlu", "--json", "--errors", str(gold)]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["utterances"] == 2 and record["triple_accuracy"] == 50.0
    assert record["element_accuracy"] == {"subject": 100.0, "predicate": 100.0, "object": 50.0}
    assert record["errors"][0]["gold"] == ["lenka", "like", "dogs"]


def test_eval_nlu_on_a_missing_or_malformed_file_is_an_input_error(tmp_path, capsys):
    assert run(["eval", "nlu", str(tmp_path / "missing.txt")]) == 4
    bad = tmp_path / "bad.txt"
    bad.write_text("no colon here\n")
    assert run(["eval", "nlu", str(bad)]) == 4
    assert "bad.txt:1" in capsys.readouterr().err
