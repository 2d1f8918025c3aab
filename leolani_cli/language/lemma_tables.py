"""lemminflect's lookup tables, read without importing lemminflect.

Importing lemminflect imports numpy (for its out-of-vocabulary model), and its first lookups parse
its tables, 120,000 lines, into dicts: together over half a second, most of a cold ``leolani query``. The tables are sorted CSV files, so this module decompresses only the table a
lookup needs and binary-searches its text. Lemmas and dictionary inflections are exactly
lemminflect's: the same files, with its overrides, its hard-coded auxiliaries and modals and its
capitalisation rules (``tests/language/test_lemma_tables.py`` checks them against lemminflect).
Only an inflection the tables lack, which lemminflect builds with its model, needs lemminflect.
"""

from __future__ import annotations

import gzip
from functools import cache
from importlib.util import find_spec
from pathlib import Path

from leolani_cli.language.cache import cache_dir, write_atomically

# The tags lemminflect's tables can answer for a lemma's own capitalisation; the proper-noun tags
# (NNP, NNPS) take a different path in lemminflect and are left to it.
TABLE_TAGS = frozenset({"VB", "VBD", "VBG", "VBN", "VBP", "VBZ", "NN", "NNS", "JJ", "JJR", "JJS", "RB", "RBR", "RBS"})

# Column order of infl_lu.csv per category, in Penn tags (lemminflect's InflectionLUCodec.penn_dict).
_INFLECTION_COLUMNS = {"noun": ("NNS",), "adj": ("JJR", "JJS"), "adv": ("RBR", "RBS"), "verb": ("VBD", "VBN", "VBG", "VBZ")}
_BASE_TAGS = {"noun": ("NN",), "adj": ("JJ",), "adv": ("RB",), "verb": ("VB", "VBP")}

# lemminflect replaces whatever its table says for these (InflectionLUCodec.updateForAuxMod).
_AUXILIARIES_AND_MODALS = {
    "can": {"VB": ("can",), "VBD": ("could",)},
    "may": {"VB": ("may",), "VBD": ("might",)},
    "will": {"VB": ("will",), "VBD": ("would",)},
    "shall": {"VB": ("shall",), "VBD": ("should",)},
    "must": {"VB": ("must",), "VBD": ("must",)},
    "ought": {"VB": ("ought",), "VBD": ("ought",)},
    "dare": {"VB": ("dare",)},
    "be": {"VB": ("be",), "VBD": ("was", "were"), "VBG": ("being",), "VBN": ("been",),
           "VBP": ("am", "are"), "VBZ": ("is",)},
}

# When a tag has no form, lemminflect tries these (LexicalUtils.pennTagAlts).
_ALTERNATIVE_TAGS = {"VBD": ("VBN",), "VBN": ("VBD",), "JJ": ("RB",), "JJR": ("RBR",), "JJS": ("RBS",),
                     "RB": ("JJ",), "RBR": ("JJR",), "RBS": ("JJS",)}


def lemmas(word: str) -> dict[str, tuple[str, ...]]:
    """lemminflect's ``getAllLemmas(word)``: the lemmas of a word by universal POS tag."""
    found = {}
    for line in _lines_of(_lemma_table(), word.lower()):
        category, spellings = line.split(",")
        found[_upos(category)] = tuple(spellings.split("/"))
    found.update(_lemma_overrides().get(word.lower(), {}))
    return _with_capitals(found, word)


def inflection(lemma: str, tag: str) -> tuple[str, ...]:
    """lemminflect's ``getInflection(lemma, tag)``: from the tables, or from lemminflect when they lack it."""
    forms = table_inflection(lemma, tag)
    if forms is not None:
        return forms
    import lemminflect  # builds the form with its model (and imports numpy)

    return lemminflect.getInflection(lemma, tag)


def table_inflection(lemma: str, tag: str) -> tuple[str, ...] | None:
    """lemminflect's ``getInflection(lemma, tag)`` when its tables have the form, else None.

    None means lemminflect would build the form with its model; the caller asks lemminflect.
    """
    if tag not in TABLE_TAGS:
        return None
    key = lemma.lower()
    if key in _AUXILIARIES_AND_MODALS:
        forms = dict(_AUXILIARIES_AND_MODALS[key])
    else:
        forms = {}
        for line in _lines_of(_inflection_table(), key):
            category, *columns = line.split(",")
            forms.update(_inflection_forms(key, category, columns))
    forms.update(_inflection_overrides().get(key, {}))
    forms = _with_capitals(forms, lemma)
    form = forms.get(tag)
    if form is None:
        for alternative in _ALTERNATIVE_TAGS.get(tag, ()):
            form = forms.get(alternative)
            if form:
                break
    return form


def _inflection_forms(word: str, category: str, columns: list[str]) -> dict[str, tuple[str, ...]]:
    # InflectionLUCodec.fromString: an empty column is no form; the base tags are the word itself.
    forms = {}
    for tag, column in zip(_INFLECTION_COLUMNS[category], columns):
        spellings = tuple(column.split("/"))
        if len(spellings) > 1 or spellings[0]:
            forms[tag] = spellings
    for tag in _BASE_TAGS[category]:
        forms[tag] = (word,)
    return forms


def _upos(category: str) -> str:
    return "AUX" if category == "modal" else category.upper()


def _with_capitals(forms: dict[str, tuple[str, ...]], word: str) -> dict[str, tuple[str, ...]]:
    """Gives every form the capitalisation of the word asked about (lemminflect's caps style)."""
    if word.isupper():
        change = str.upper
    elif word and word[0].isupper():
        change = str.capitalize
    else:
        change = str.lower
    return {tag: tuple(change(s) for s in spellings) for tag, spellings in forms.items()}


def _lines_of(table: str, key: str) -> list[str]:
    """The rest of every line of a sorted table whose first field is the key."""
    found = []
    start = _first_line_not_before(table, key)
    while start < len(table):
        end = table.find("\n", start)
        end = len(table) if end < 0 else end
        first, _, rest = table[start:end].partition(",")
        if first != key:
            break
        found.append(rest)
        start = end + 1
    return found


def _first_line_not_before(table: str, key: str) -> int:
    """Where the first line whose first field sorts at or after the key starts (binary search)."""
    low, high = 0, len(table)
    while low < high:
        middle = (low + high) // 2
        start = table.rfind("\n", 0, middle) + 1
        if table[start:table.find(",", start)] < key:
            following = table.find("\n", middle)
            low = len(table) if following < 0 else following + 1
        else:
            high = start
    return low


def _resources() -> Path:
    # find_spec locates the package without running its __init__ (which imports numpy).
    spec = find_spec("lemminflect")
    if spec is None or not spec.submodule_search_locations:
        raise ImportError("lemminflect is not installed")
    return Path(next(iter(spec.submodule_search_locations))) / "resources"


# Each table is decompressed whole (a few milliseconds) but never parsed: the search reads the text.
# Its order is lemminflect's; the tests check that the tables are still sorted.
@cache
def _lemma_table() -> str:
    return _decompressed(_resources() / "lemma_lu.csv.gz")


@cache
def _inflection_table() -> str:
    return _decompressed(_resources() / "infl_lu.csv.gz")


def _decompressed(path: Path) -> str:
    # Decompressing both tables was a tenth of every `leolani query`'s start: the text is kept
    # in the cache (`cache.cache_dir`), named by the file's size and modification time, so
    # another lemminflect's tables are decompressed again.
    kept = None
    try:
        stat = path.stat()
        kept = cache_dir() / f"lemminflect-{path.stem}-{stat.st_size}-{stat.st_mtime_ns}"
        return kept.read_text(encoding="utf-8")
    except OSError:
        pass
    text = gzip.decompress(path.read_bytes()).decode()
    if kept is not None:
        write_atomically(kept, text.encode("utf-8"))
    return text


@cache
def _lemma_overrides() -> dict[str, dict[str, tuple[str, ...]]]:
    # Keyed by universal POS tags (NOUN, VERB, ...), like the lemma table once lemminflect loads it.
    return _overrides(_resources() / "lemma_overrides.csv")


@cache
def _inflection_overrides() -> dict[str, dict[str, tuple[str, ...]]]:
    return _overrides(_resources() / "infl_overrides.csv")


def _overrides(path: Path) -> dict[str, dict[str, tuple[str, ...]]]:
    # OverridesCodec.load: "word,tag,form" lines; blank lines and # comments skipped.
    overrides: dict[str, dict[str, tuple[str, ...]]] = {}
    with path.open() as lines:
        for line in lines:
            line = line.strip()
            if not line or line[0] == "#":
                continue
            word, tag, form = line.split(",")
            overrides.setdefault(word, {})[tag] = (form,)
    return overrides
