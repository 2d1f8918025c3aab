"""What every start parses is kept (issue 16, point 6): the grammar's TOML from a cache checked
against the file's text, and act patterns compiled only when an utterance can match them."""

from __future__ import annotations

import re

from leolani_cli.language import grammar
from leolani_cli.language.grammar import load_grammar, parse_toml, pattern_expression


def test_parsed_toml_is_kept_and_parsed_again_when_the_file_changes(tmp_path, monkeypatch):
    monkeypatch.setenv("LEOLANI_CACHE", str(tmp_path / "cache"))
    path = tmp_path / "acts.toml"
    path.write_text('greeting = ["hi"]\n', encoding="utf-8")
    assert parse_toml(path, path.read_text(), kept=True) == {"greeting": ["hi"]}
    kept = list((tmp_path / "cache").iterdir())
    assert len(kept) == 1
    calls = []
    real = grammar.tomllib.loads
    monkeypatch.setattr(grammar.tomllib, "loads", lambda text: calls.append(text) or real(text))
    assert parse_toml(path, path.read_text(), kept=True) == {"greeting": ["hi"]}
    assert calls == []  # from the cache
    path.write_text('greeting = ["ho"]\n', encoding="utf-8")  # same length, other text
    assert parse_toml(path, path.read_text(), kept=True) == {"greeting": ["ho"]}
    assert len(calls) == 1
    kept[0].write_bytes(b"not marshal")  # a damaged cache is parsed past
    assert parse_toml(path, path.read_text(), kept=True) == {"greeting": ["ho"]}


def test_only_the_shipped_grammar_is_kept(tmp_path, monkeypatch):
    monkeypatch.setenv("LEOLANI_CACHE", str(tmp_path / "cache"))
    path = tmp_path / "lexicon.toml"  # a grammar elsewhere (a test's): parsed, nothing left behind
    path.write_text('a = 1\n', encoding="utf-8")
    assert parse_toml(path, path.read_text()) == {"a": 1}
    assert not (tmp_path / "cache").exists()
    load_grammar.cache_clear()
    try:
        load_grammar()
        assert {p.name.split("-", 1)[1] for p in (tmp_path / "cache").iterdir()} >= {"acts.toml.marshal", "lexicon.toml.marshal"}
    finally:
        load_grammar.cache_clear()


def test_lemma_tables_read_from_the_cache_are_the_tables(tmp_path, monkeypatch):
    import gzip

    from leolani_cli.language import lemma_tables

    monkeypatch.setenv("LEOLANI_CACHE", str(tmp_path / "cache"))
    path = lemma_tables._resources() / "lemma_lu.csv.gz"
    first = lemma_tables._decompressed(path)  # decompressed and kept
    assert any((tmp_path / "cache").iterdir())
    assert lemma_tables._decompressed(path) == first == gzip.decompress(path.read_bytes()).decode()


def test_a_pattern_is_tried_only_on_utterances_starting_with_a_word_it_can_start_with():
    cases = {
        "[and] (who|what) else [is there]": {"and", "who", "what"},
        "(hi|hello) [there|{person}]": {"hi", "hello"},
        "[hi] [hey] my name is {name}": {"hi", "hey", "my"},
        "[please] {name} is my name": None,  # a slot can come first
        "(bye|goodbye) *": {"bye", "goodbye"},
        "* thanks": None,
    }
    for pattern, first in cases.items():
        expression, _, found = pattern_expression(pattern)
        assert found == (frozenset(first) if first is not None else None), pattern
        if first is not None:  # what the regular expression itself lets start a match
            for word in ("and", "who", "hi", "my", "bye", "zebra"):
                starts = any(re.fullmatch(expression, f"{word} {rest}") for rest in
                             ["", "else ", "there ", "my name is bram ", "name is bram ", "else is there ", "bram "])
                assert not starts or word in first, (pattern, word)


def test_every_shipped_act_pattern_compiles_to_its_expression_and_starts_with_words():
    for act in load_grammar().acts:
        assert act.regex.pattern == act.expression
        if act.first is not None:
            assert all(re.fullmatch(r"[a-z0-9'\-]+", w) for w in act.first)
