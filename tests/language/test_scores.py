"""The grammar against the lab's gold set and against our own unseen sentences."""

from __future__ import annotations

from leolani_cli.language.nlu_eval import evaluate, read_gold

from .conftest import DATA


def test_gold_set_meets_the_targets_per_file(gold_files):
    scores = {s.file: s for s in evaluate(gold_files)}
    assert scores["statements.txt"].triple_accuracy >= 90
    assert scores["verb-questions.txt"].triple_accuracy >= 90
    assert scores["wh-questions.txt"].triple_accuracy >= 90
    assert scores["perspective.txt"].triple_accuracy >= 85
    assert scores["perspective.txt"].perspective_accuracy >= 85


def test_grammar_generalises_to_sentences_written_elsewhere():
    (score,) = evaluate([DATA / "generalisation.txt"])
    assert score.utterances >= 40
    assert score.triple_accuracy >= 90, [m for m in score.misses]


def test_gold_reader_takes_numbers_from_the_triple_field_when_the_second_colon_is_missing(tmp_path):
    path = tmp_path / "gold.txt"
    path.write_text("john might like reading books: john like reading-books 0.5 1. 0.75\n"
                    "who can sing: ? sing ? : can\n")
    first, second = read_gold(path)
    assert first.triple == ("john", "like", "reading-books") and first.numbers == (0.5, 1.0, 0.75)
    assert second.triple == ("?", "sing", "?") and second.cues == frozenset({"can"})
