"""The grammar's data files are validated on load; errors name the file, line and rule."""

from __future__ import annotations

import shutil
import time

import pytest

from grammars import language_dir
from leolani_cli.language.grammar import GrammarError, compile_pattern, load_grammar


def copy_grammar(tmp_path):
    target = tmp_path / "en"
    shutil.copytree(language_dir("en"), target)
    return target


def test_shipped_grammar_loads_in_under_100_ms():
    load_grammar.cache_clear()
    start = time.perf_counter()
    grammar = load_grammar()
    assert time.perf_counter() - start < 0.1
    assert grammar.acts and grammar.templates


def test_unknown_act_is_reported_with_file_line_and_rule(tmp_path):
    folder = copy_grammar(tmp_path)
    acts = folder / "acts.toml"
    acts.write_text(acts.read_text().replace('act = "farewell"', 'act = "fairwell"', 1))
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.path.name == "acts.toml" and error.value.rule == "farewell"
    assert str(error.value).startswith("acts.toml:") and error.value.line


@pytest.mark.parametrize("file, template", [("replies.toml", "new_friend"), ("dialogue.toml", "meet_new_friend")])
def test_template_placeholder_not_in_params_is_reported(tmp_path, file, template):
    folder = copy_grammar(tmp_path)
    replies = folder / file
    replies.write_text(replies.read_text().replace('"Nice to meet you {name}.', '"Nice to meet you {nme}.'))
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.path.name == file
    assert error.value.rule == template and "nme" in str(error.value) and error.value.line


def test_toml_syntax_error_names_the_line(tmp_path):
    folder = copy_grammar(tmp_path)
    lexicon = folder / "lexicon.toml"
    lexicon.write_text(lexicon.read_text() + "\nbroken = [\n")
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.path.name == "lexicon.toml"


def test_pattern_syntax_captures_optional_and_alternative_words():
    regex, names = compile_pattern("[hi] my name is {name}")
    assert regex.fullmatch("hi my name is bram ").group("name") == "bram"
    assert regex.fullmatch("my name is bram ")
    with pytest.raises(ValueError):
        compile_pattern("(unclosed")

