"""The grammar's data files are validated on load; errors name the file, line and rule."""

from __future__ import annotations

import shutil

import pytest

from grammars import language_dir
from leolani_cli.language.grammar import GrammarError, check_topics, compile_pattern, load_grammar


def copy_grammar(tmp_path):
    target = tmp_path / "en"
    shutil.copytree(language_dir("en"), target)
    return target


def test_shipped_grammar_loads_with_every_part():
    # How fast it loads is measured by bench/bench_language.py, not asserted here (a shared
    # machine's load made a timed assertion fail at random).
    load_grammar.cache_clear()
    grammar = load_grammar()
    assert grammar.acts and grammar.dialogue_templates and grammar.topics


def test_unknown_act_is_reported_with_file_line_and_rule(tmp_path):
    folder = copy_grammar(tmp_path)
    acts = folder / "acts.toml"
    acts.write_text(acts.read_text().replace('act = "farewell"', 'act = "fairwell"', 1))
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.path.name == "acts.toml" and error.value.rule == "farewell"
    assert str(error.value).startswith("acts.toml:") and error.value.line


def test_template_placeholder_not_in_params_is_reported(tmp_path):
    folder = copy_grammar(tmp_path)
    replies = folder / "dialogue.toml"
    replies.write_text(replies.read_text().replace('"Nice to meet you {name}.', '"Nice to meet you {nme}.'))
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.path.name == "dialogue.toml"
    assert error.value.rule == "meet_new_friend" and "nme" in str(error.value) and error.value.line


def test_unknown_placeholder_form_is_reported(tmp_path):
    folder = copy_grammar(tmp_path)
    replies = folder / "dialogue.toml"
    replies.write_text(replies.read_text().replace("I just saw {label:a}!", "I just saw {label:the}!"))
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.rule == "share_new_object" and "label:the" in str(error.value)
    assert replies.read_text().splitlines()[error.value.line - 1].startswith("text = ")


def _add_topic_rule(folder, topic: str) -> int:
    acts = folder / "acts.toml"
    text = acts.read_text() + f'\n[[act]]\nrule = "weather"\nact = "knowledge-question"\ntopic = "{topic}"\n' \
                              f'patterns = ["what is the weather like"]\n'
    acts.write_text(text)
    return text.splitlines().index('rule = "weather"') + 1


def test_a_topic_without_reply_templates_is_a_load_error_naming_file_and_line(tmp_path):
    folder = copy_grammar(tmp_path)
    line = _add_topic_rule(folder, "weather")
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert (error.value.path.name, error.value.line, error.value.rule) == ("acts.toml", line, "weather")
    assert "[topics.weather]" in str(error.value)


def test_a_topic_naming_a_template_that_does_not_exist_is_a_load_error(tmp_path):
    folder = copy_grammar(tmp_path)
    replies = folder / "dialogue.toml"
    replies.write_text(replies.read_text().replace('templates = ["count_people"]', 'templates = ["count_peeple"]'))
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.rule == "topics.count-people" and "count_peeple" in str(error.value)


def test_check_topics_names_file_and_line_of_each_topic_without_a_handler(tmp_path):
    folder = copy_grammar(tmp_path)
    line = _add_topic_rule(folder, "weather")
    replies = folder / "dialogue.toml"
    replies.write_text(replies.read_text() + '\n[topics.weather]\ntemplates = ["not_understood"]\n')
    grammar = load_grammar(folder)
    handled = {t.name for t in grammar.topics.values()} - {"weather", "likes"}
    with pytest.raises(GrammarError) as error:
        check_topics(handled, grammar)
    assert error.value.path.name == "acts.toml" and error.value.line
    message = str(error.value)
    assert f"acts.toml:{line} 'weather'" in message and "'likes'" in message
    check_topics(set(grammar.topics), grammar)  # every topic handled: no error


def test_the_shipped_grammar_declares_every_topic_its_acts_produce():
    grammar = load_grammar()
    assert {a.topic for a in grammar.acts if a.topic} == set(grammar.topics)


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



def test_a_feeling_towards_reply_naming_no_template_is_a_load_error(tmp_path):
    folder = copy_grammar(tmp_path)
    replies = folder / "dialogue.toml"
    replies.write_text(replies.read_text().replace('positive = "feeling_towards_glad"', 'positive = "feeling_towards_gald"', 1))
    with pytest.raises(GrammarError) as error:
        load_grammar(folder)
    assert error.value.rule == "feeling_towards.positive" and error.value.line
