"""lemma_tables reads lemminflect's tables itself; its answers must be lemminflect's, word for word."""

import gzip
import subprocess
import sys
from pathlib import Path

import lemminflect
import pytest
from lemminflect import config

from leolani_cli.language import lemma_tables

LEOLANI = str(Path(sys.executable).with_name("leolani"))
ODD_WORDS = ["", "x", "I", "thing5", "person3", "a,b", "a\nb", "123", "!!", "'s", "ÿ", "İstanbul", "zzzzz",
             "be", "can", "dare", "will", "BE", "Can", "WILL", "people", "persons", "Aaron", "aaron"]


def _first_fields(path: str) -> list[str]:
    return [line.split(",", 1)[0] for line in gzip.decompress(Path(path).read_bytes()).decode().splitlines()]


def _overridden(path: str) -> list[str]:
    lines = Path(path).read_text().splitlines()
    return [line.split(",")[0] for line in lines if line.strip() and not line.startswith("#")]


@pytest.fixture(scope="module")
def sample() -> list[str]:
    """Every 5th word of either table, in all three capitalisations, and the overridden and odd words."""
    words = sorted(set(_first_fields(config.lemma_lu_fn)) | set(_first_fields(config.inflection_lu_fn)))
    chosen = set(words[::5]) | set(_overridden(config.lemma_overrides_fn)) | set(_overridden(config.infl_overrides_fn))
    chosen |= {w.upper() for w in words[::97]} | {w.capitalize() for w in words[::89]} | set(ODD_WORDS)
    return sorted(chosen)


@pytest.mark.parametrize("path", [config.lemma_lu_fn, config.inflection_lu_fn])
def test_lemminflect_tables_are_sorted_as_the_binary_search_needs(path):
    fields = _first_fields(path)
    assert fields == sorted(fields)


def test_lemmas_are_lemminflects_in_the_same_order(sample):
    differ = [w for w in sample if list(lemma_tables.lemmas(w).items()) != list(lemminflect.getAllLemmas(w).items())]
    assert differ == []


@pytest.mark.parametrize("tag", ["VBZ", "VBD", "VBN", "VBG", "NNS"])
def test_inflections_the_grammar_asks_for_are_lemminflects(sample, tag):
    # inflect_oov=False is lemminflect's table answer alone: () exactly where the tables have no form
    differ = [w for w in sample
              if (lemma_tables.table_inflection(w, tag) or ()) != lemminflect.getInflection(w, tag, inflect_oov=False)]
    assert differ == []


@pytest.mark.parametrize("tag", sorted(lemma_tables.TABLE_TAGS - {"VBZ", "VBD", "VBN", "VBG", "NNS"}))
def test_other_table_inflections_are_lemminflects(sample, tag):
    words = sample[::7]
    differ = [w for w in words
              if (lemma_tables.table_inflection(w, tag) or ()) != lemminflect.getInflection(w, tag, inflect_oov=False)]
    assert differ == []


@pytest.mark.parametrize("lemma, tag", [("blorple", "VBZ"), ("frobnicate", "VBD"), ("wug", "NNS"), ("Aaron", "NNP"),
                                        ("like", "MD"), ("quick", "RP")])
def test_forms_the_tables_lack_come_from_lemminflect(lemma, tag):
    assert lemma_tables.inflection(lemma, tag) == lemminflect.getInflection(lemma, tag)


def test_a_query_loads_neither_lemminflect_numpy_nor_inflect(tmp_path):
    brain = str(tmp_path / "brain")
    told = subprocess.run([LEOLANI, "chat", "--brain", brain], input="@friend Lenka\n[Lenka arrives]\nLenka: Bram likes rabbits.\n",
                          capture_output=True, text=True, timeout=120)
    assert told.returncode == 0, told.stderr
    script = ("import sys\nfrom leolani_cli.app import run\n"
              f"assert run(['query', 'who likes rabbits', '--brain', {brain!r}]) == 0\n"
              "print(sorted(m for m in ('lemminflect', 'numpy', 'inflect') if m in sys.modules))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "Bram likes rabbits, Lenka said.\n[]\n"
