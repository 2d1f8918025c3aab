"""Loads and validates the grammar's data files (`grammars/<language>/*.toml`).

Nothing is read at import time: `load_grammar` reads the files on first use and caches them.
"""

from __future__ import annotations

import marshal
import re
import string
import tomllib
import zlib
from collections.abc import Collection
from dataclasses import dataclass
from dataclasses import field as default_field
from functools import cached_property, lru_cache
from pathlib import Path

from grammars import language_dir
from leolani_cli.language.cache import cache_dir, write_atomically

ACTS = {
    "greeting", "farewell", "introduction", "confirmation", "denial", "correction", "retraction",
    "knowledge-question", "statement", "wh-question", "verb-question", "other",
}
# The forms a template placeholder may ask for (see dialogue.toml): article, count, agreeing verb.
TEMPLATE_FORM = re.compile(r"|a|plural|sentence|(?:count|verb) [a-z][a-z \-]*")
EMOTIONS = {"ANGER", "DISGUST", "FEAR", "HAPPINESS", "SADNESS", "SURPRISE"}


class GrammarError(ValueError):
    """A grammar data file is malformed; the message names the file, line and rule."""

    def __init__(self, path: Path, line: int | None, rule: str, problem: str) -> None:
        where = f"{path.name}:{line}" if line else path.name
        super().__init__(f"{where}: rule {rule!r}: {problem}")
        self.path, self.line, self.rule, self.problem = path, line, rule, problem


@dataclass(frozen=True)
class ActPattern:
    """One compiled whole-utterance pattern of a dialogue-act rule."""

    rule: str
    act: str
    topic: str | None
    parse: bool
    source: str
    expression: str  # the regular expression, compiled when first tried (`regex`)
    name_slots: tuple[str, ...]
    path: Path
    line: int | None
    first: frozenset[str] | None = None  # the words it can start with (None: any word)

    @cached_property
    def regex(self) -> re.Pattern[str]:
        # Compiled on first use: an utterance tries only the patterns its first word can start
        # (`first`), and compiling all of them was a sixth of a `leolani query`'s start.
        return re.compile(self.expression)

    def may_match(self, first_word: str) -> bool:
        """Whether an utterance starting with this word can match (a cheap test before `regex`)."""
        return self.first is None or first_word in self.first


@dataclass(frozen=True)
class Topic:
    """A knowledge-question topic the dialogue answers, with the templates its answers use."""

    name: str
    templates: tuple[str, ...]
    path: Path
    line: int | None


@dataclass(frozen=True)
class ArticleRules:
    """The lexicon's ``[articles]``: the two articles and the spelling rules for their sound."""

    consonant: str
    vowel: str
    vowel_letters: str
    consonant_sound_prefixes: tuple[str, ...]
    vowel_sound_prefixes: tuple[str, ...]
    vowel_sound_letters: str
    word_onsets: tuple[str, ...]
    vowel_sound_digits: tuple[str, ...]
    vowel_sound_teens: tuple[str, ...]


@dataclass(frozen=True)
class Template:
    """A reply template: alternatives with ``{slot}`` placeholders."""

    name: str
    params: tuple[str, ...]
    alternatives: tuple[str, ...]


@dataclass(frozen=True)
class Grammar:
    """Everything the understanding and the phrasing read from the data files."""

    contractions: dict[str, str]
    pronouns: dict[str, frozenset[str]]
    possessives: dict[str, frozenset[str]]
    words: dict[str, frozenset[str]]
    cognition: dict[str, float]
    saying: frozenset[str]
    modal_verbs: dict[str, str]
    verb_classes: dict[str, frozenset[str]]
    modals: dict[str, tuple[str, float]]
    certainty_adverbs: dict[str, float]
    certainty_adjectives: dict[str, float]
    sentiment: dict[str, float]
    emotions: dict[str, str]
    noun_classes: dict[str, str]
    predicate_classes: dict[str, dict[str, str]]
    acts: tuple[ActPattern, ...]
    dialogue_templates: dict[str, Template]  # what the robot says (dialogue.toml)
    dialogue_words: dict[str, dict[str, str]]  # dialogue.toml's word tables ([embedded], ...)
    topics: dict[str, Topic]
    articles: ArticleRules
    plurals: dict[str, str]
    gender_pronouns: dict[str, tuple[str, str]]  # gender: (subject, object)
    phrases: dict[str, list[str]]  # word sequences with a grammatical job ("no longer")
    implicit_objects: dict[str, str]  # the understood object of eat, go... ("something")
    noise_symbols: frozenset[str] = frozenset()
    number_words: dict[str, int] = default_field(default_factory=dict)  # "sixty": 60 ([number_words])
    directory: Path | None = None  # the language folder the files were read from

    def pronoun_kind(self, word: str) -> str | None:
        """The kind (``speaker``, ``robot``, ``male``...) of a personal pronoun, or None."""
        for kind, members in self.pronouns.items():
            if word in members:
                return kind
        return None

    def possessive_kind(self, word: str) -> str | None:
        """The kind of a possessive determiner or pronoun, or None."""
        for kind, members in self.possessives.items():
            if word in members:
                return kind
        return None


def _line_of(text: str, needle: str) -> int | None:
    # A find and a count of newlines, not a split per call: every rule and template asks (the
    # load grows with the grammar, and a split of the whole file each time made it quadratic).
    at = text.find(needle)
    return None if at < 0 else text.count("\n", 0, at) + 1


def _read(path: Path) -> tuple[dict, str]:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise GrammarError(path, None, "-", f"cannot read: {exc.strerror}") from exc
    try:
        return parse_toml(path, text), text
    except tomllib.TOMLDecodeError as exc:
        match = re.search(r"line (\d+)", str(exc))
        raise GrammarError(path, int(match.group(1)) if match else None, "-", str(exc)) from exc


def parse_toml(path: Path, text: str, kept: bool | None = None) -> dict:
    """``tomllib.loads(text)``, from a cache of the parsed file when its text is unchanged.

    Parsing the grammar's TOML is a tenth of every `leolani query`'s start; the parsed data is
    kept (marshal: plain dicts, lists, strings and numbers) in `cache.cache_dir`, keyed by the
    file's path and checked against its text's length and CRC-32, so an edited grammar is parsed
    again. Only the shipped grammar is kept (``kept`` None), or any file when ``kept`` is true: a
    grammar a test writes to a temporary folder would leave an entry behind for each run.
    """
    if kept is None:
        kept = path.resolve().is_relative_to(language_dir("en").parent.resolve())
    if not kept:
        return tomllib.loads(text)
    data = text.encode("utf-8")
    stamp = (len(data), zlib.crc32(data))
    cached = cache_dir() / f"{zlib.crc32(str(path.resolve()).encode()):08x}-{path.name}.marshal"
    try:
        kept_stamp, parsed = marshal.loads(cached.read_bytes())
        if tuple(kept_stamp) == stamp:
            return parsed
    except (OSError, ValueError, EOFError, TypeError):
        pass
    parsed = tomllib.loads(text)
    try:
        write_atomically(cached, marshal.dumps((stamp, parsed)))
    except ValueError:
        pass  # a datetime in the data (marshal cannot keep it): parsed each time
    return parsed


def _strings(path: Path, text: str, table: dict, key: str, where: str) -> frozenset[str]:
    value = table.get(key)
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise GrammarError(path, _line_of(text, key), f"{where}.{key}", "must be a list of strings")
    return frozenset(value)


def _number_words(path: Path, text: str, table: dict) -> dict[str, int]:
    if not isinstance(table, dict) or not all(isinstance(v, int) and v >= 0 for v in table.values()):
        raise GrammarError(path, _line_of(text, "[number_words]"), "number_words", "must be a table of whole numbers")
    return {str(k): int(v) for k, v in table.items()}


def _numbers(path: Path, text: str, table: dict, where: str, low: float, high: float) -> dict[str, float]:
    out = {}
    for key, value in table.items():
        if not isinstance(value, (int, float)) or not low <= value <= high:
            raise GrammarError(path, _line_of(text, key), f"{where}.{key}", f"must be a number in {low}..{high}")
        out[key] = float(value)
    return out


_PATTERN_TOKEN = re.compile(r"\(|\)|\[|\]|\||\{[a-z_]+(?:\.\.\.)?\}|\*|[^\s()\[\]|{}*]+")


def compile_pattern(pattern: str) -> tuple[re.Pattern[str], tuple[str, ...]]:
    """Turns an act pattern (see acts.toml) into a regular expression over normalised text.

    Raises:
        ValueError: the pattern is malformed.
    """
    source, names = _pattern_source(pattern)
    return re.compile(source), names


def _pattern_source(pattern: str) -> tuple[str, tuple[str, ...]]:
    parts: list[str] = []
    names: list[str] = []
    depth: list[str] = []
    for token in _PATTERN_TOKEN.findall(pattern):
        if token == "(":
            depth.append(")")
            parts.append("(?:")
        elif token == "[":
            depth.append("]")
            parts.append("(?:")
        elif token in (")", "]"):
            if not depth or depth.pop() != token:
                raise ValueError(f"unbalanced {token!r} in {pattern!r}")
            parts.append(")" if token == ")" else ")?")
        elif token == "|":
            if not depth:
                raise ValueError(f"'|' outside brackets in {pattern!r}")
            parts.append("|")
        elif token == "*":
            parts.append(r"(?:\S+ )*")
        elif token.startswith("{"):
            name = token.strip("{}.")
            if name in names:
                raise ValueError(f"slot {name!r} twice in {pattern!r}")
            names.append(name)
            body = r"\S+(?: \S+)*?" if token.endswith("...}") else r"\S+"
            parts.append(f"(?P<{name}>{body}) ")
        else:
            if not re.fullmatch(r"[a-z0-9'\-]+", token):
                raise ValueError(f"bad word {token!r} in {pattern!r}")
            parts.append(re.escape(token) + " ")
    if depth:
        raise ValueError(f"unclosed bracket in {pattern!r}")
    # Every literal ends with a space; the matched text gets one appended too.
    return "".join(parts), tuple(names)


def pattern_expression(pattern: str) -> tuple[str, tuple[str, ...], frozenset[str] | None]:
    """An act pattern's regular expression (not compiled), its slots, and the words it can start
    with (None: any, for a pattern that can start with a slot or ``*`` or match nothing).

    Raises:
        ValueError: the pattern is malformed.
    """
    source, names = _pattern_source(pattern)
    return source, names, _first_words(_PATTERN_TOKEN.findall(pattern))


def _first_words(tokens: list[str]) -> frozenset[str] | None:
    """The words a sequence of pattern tokens can start with; None when it can start with any
    word (a slot, ``*``) or match nothing at all (then what follows it decides)."""
    words: set[str] = set()
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token in ("(", "["):
            end, alternatives = _group(tokens, i)
            nullable = token == "["
            for alternative in alternatives:
                first = _first_words(alternative)
                if first is None:
                    if alternative and _nullable(alternative):
                        nullable = True
                        continue
                    return None
                words |= first
            if not nullable:
                return frozenset(words)
            i = end + 1
            continue
        if token == "*" or token.startswith("{"):
            return None
        words.add(token)
        return frozenset(words)
    return None  # every part optional: it can match with any following word first


def _nullable(tokens: list[str]) -> bool:
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token == "[" or token == "*":
            i = _group(tokens, i)[0] + 1 if token == "[" else i + 1
            continue
        if token == "(":
            end, alternatives = _group(tokens, i)
            if not any(_nullable(a) for a in alternatives):
                return False
            i = end + 1
            continue
        return False
    return True


def _group(tokens: list[str], start: int) -> tuple[int, list[list[str]]]:
    """The index of the bracket closing the one at ``start``, and the group's alternatives."""
    depth, alternatives, current = 0, [], []
    for i in range(start, len(tokens)):
        token = tokens[i]
        if token in ("(", "["):
            depth += 1
            if depth == 1:
                continue
        elif token in (")", "]"):
            depth -= 1
            if depth == 0:
                alternatives.append(current)
                return i, alternatives
        elif token == "|" and depth == 1:
            alternatives.append(current)
            current = []
            continue
        current.append(token)
    raise ValueError("unclosed bracket")


def _load_acts(path: Path) -> tuple[ActPattern, ...]:
    data, text = _read(path)
    rules = data.get("act")
    if not isinstance(rules, list):
        raise GrammarError(path, None, "act", "expected [[act]] tables")
    out = []
    for number, rule in enumerate(rules, start=1):
        name = rule.get("rule") if isinstance(rule.get("rule"), str) else f"#{number}"
        line = _line_of(text, f'rule = "{name}"')
        act = rule.get("act")
        if act not in ACTS:
            raise GrammarError(path, line, name, f"unknown act {act!r}")
        patterns = rule.get("patterns")
        if not isinstance(patterns, list) or not patterns or not all(isinstance(p, str) for p in patterns):
            raise GrammarError(path, line, name, "patterns must be a non-empty list of strings")
        for pattern in patterns:
            try:
                expression, names, first = pattern_expression(pattern)
            except (ValueError, re.error) as exc:
                raise GrammarError(path, _line_of(text, pattern) or line, name, str(exc)) from exc
            out.append(ActPattern(
                rule=name, act=act, topic=rule.get("topic"), parse=bool(rule.get("parse", False)),
                source=pattern, expression=expression,
                name_slots=tuple(n for n in names if n.startswith(("person", "name"))),
                path=path, line=line, first=first,
            ))
    return tuple(out)


def _load_templates(path: Path, data: dict, text: str) -> dict[str, Template]:
    """The ``[templates.NAME]`` tables of one file, each checked: placeholders must be in params."""
    templates = {}
    formatter = string.Formatter()
    for name, body in data.get("templates", {}).items():
        line = _line_of(text, f"[templates.{name}]")
        if not isinstance(body, dict):
            raise GrammarError(path, line, name, "must be a table")
        params = body.get("params", [])
        alternatives = body.get("text")
        if isinstance(alternatives, str):
            alternatives = [alternatives]
        if not isinstance(alternatives, list) or not alternatives or not all(isinstance(a, str) for a in alternatives):
            raise GrammarError(path, line, name, "text must be a string or a non-empty list of strings")
        if not isinstance(params, list) or not all(isinstance(p, str) for p in params):
            raise GrammarError(path, line, name, "params must be a list of strings")
        for alternative in alternatives:
            try:
                fields = [(field, spec, conversion) for _, field, spec, conversion in formatter.parse(alternative)
                          if field is not None]
            except ValueError as exc:
                raise GrammarError(path, _line_of(text, alternative) or line, name, str(exc)) from exc
            slots = {field for field, _, _ in fields}
            for field, spec, conversion in fields:
                if conversion or not TEMPLATE_FORM.fullmatch(spec or ""):
                    raise GrammarError(path, _line_of(text, alternative) or line, name,
                                       f"{{{field}:{spec}}}: a placeholder's form is none, 'a', 'plural', 'sentence', 'count NOUN' or 'verb VERB'")
            unknown = slots - set(params)
            if unknown:
                raise GrammarError(path, _line_of(text, alternative) or line, name,
                                   f"placeholder(s) {sorted(unknown)} not in params {params}")
        templates[name] = Template(name, tuple(params), tuple(alternatives))
    return templates


def _load_dialogue(path: Path, acts: tuple[ActPattern, ...]) -> tuple[dict[str, Template], dict[str, dict[str, str]],
                                                                    dict[str, Topic]]:
    """dialogue.toml: the templates, the word tables, and the topics with the templates they use.

    Every topic an act rule can produce must be declared here with templates that exist, so a
    topic without replies is an error on load (`check_topics` then checks the dialogue's handlers).
    """
    data, text = _read(path)
    templates = _load_templates(path, data, text)
    words: dict[str, dict[str, str]] = {}
    for section in ("speech", "embedded", "wh_by_predicate", "dropped_particles", "intentions", "desires",
                    "asked_relations", "wh_particles", "identity", "calendar", "counting",
                    "equivalent_predicates", "stronger_predicates", "opposite_predicates", "feeling_replies",
                    "feeling_towards", "kinds_as_said"):
        table = data.get(section, {} if section in ("asked_relations", "wh_particles", "identity", "counting", "kinds_as_said",
                                                    "equivalent_predicates", "stronger_predicates",
                                                    "opposite_predicates", "feeling_replies", "feeling_towards") else None)
        if not isinstance(table, dict) or not all(isinstance(v, str) for v in table.values()):
            raise GrammarError(path, _line_of(text, f"[{section}]"), section, "must be a table of strings")
        words[section] = dict(table)
    for section, keys in (("embedded", ("whether", "asked_subject", "asked_object")),
                          ("speech", ("robot_subject", "robot_object", "listener_subject", "listener_object",
                                      "robot_possessive", "listener_possessive", "be", "be_first", "be_plural",
                                      "be_third", "do", "negation", "and"))):
        for key in keys:
            if key not in words[section]:
                raise GrammarError(path, _line_of(text, f"[{section}]"), f"{section}.{key}", "missing")
    for emotion, template in words["feeling_replies"].items():
        if template not in templates:
            raise GrammarError(path, _line_of(text, "[feeling_replies]"), f"feeling_replies.{emotion}",
                               f"no such template {template!r}")
    towards = words.get("feeling_towards", {})
    for key in ("positive", "negative"):
        if towards and towards.get(key) not in templates:
            raise GrammarError(path, _line_of(text, "[feeling_towards]"), f"feeling_towards.{key}",
                               f"no such template {towards.get(key)!r}")
    try:
        float(towards.get("strength", "1"))
    except ValueError:
        raise GrammarError(path, _line_of(text, "[feeling_towards]"), "feeling_towards.strength",
                           "must be a number") from None
    topics = {}
    for name, body in data.get("topics", {}).items():
        line = _line_of(text, f"[topics.{name}]")
        used = body.get("templates") if isinstance(body, dict) else None
        if not isinstance(used, list) or not used or not all(isinstance(t, str) for t in used):
            raise GrammarError(path, line, f"topics.{name}", "templates must be a non-empty list of template names")
        unknown = [t for t in used if t not in templates]
        if unknown:
            raise GrammarError(path, line, f"topics.{name}", f"no such template(s) {unknown}")
        topics[name] = Topic(name, tuple(used), path, line)
    for act in acts:
        if act.topic is not None and act.topic not in topics:
            raise GrammarError(act.path, act.line, act.rule,
                               f"topic {act.topic!r} is not declared in {path.name} ([topics.{act.topic}])")
    return templates, words, topics


def _load_articles(path: Path, text: str, table: object) -> ArticleRules:
    if not isinstance(table, dict):
        raise GrammarError(path, _line_of(text, "[articles]"), "articles", "section missing")
    def word(key: str) -> str:
        if not isinstance(table.get(key), str) or not table[key]:
            raise GrammarError(path, _line_of(text, key) or _line_of(text, "[articles]"), f"articles.{key}",
                               "must be a non-empty string")
        return table[key]
    def words(key: str) -> tuple[str, ...]:
        return tuple(sorted(_strings(path, text, table, key, "articles")))
    return ArticleRules(
        consonant=word("consonant"), vowel=word("vowel"), vowel_letters=word("vowel_letters"),
        consonant_sound_prefixes=words("consonant_sound_prefixes"), vowel_sound_prefixes=words("vowel_sound_prefixes"),
        vowel_sound_letters=word("vowel_sound_letters"), word_onsets=words("word_onsets"),
        vowel_sound_digits=words("vowel_sound_digits"), vowel_sound_teens=words("vowel_sound_teens"),
    )


def _gender_pronouns(path: Path, text: str, table: object) -> dict[str, tuple[str, str]]:
    out = {}
    for gender, forms in (table or {}).items() if isinstance(table, dict) else ():
        if not isinstance(forms, dict) or not all(isinstance(forms.get(k), str) for k in ("subject", "object")):
            raise GrammarError(path, _line_of(text, f"{gender} = {{"), f"pronouns_by_gender.{gender}",
                               "needs subject and object (strings)")
        out[gender] = (forms["subject"], forms["object"])
    if not out:
        raise GrammarError(path, _line_of(text, "[pronouns_by_gender]"), "pronouns_by_gender", "section missing")
    return out


def _string_table(path: Path, text: str, data: dict, section: str, needed: tuple[str, ...]) -> dict[str, str]:
    table = data.get(section)
    if not isinstance(table, dict) or not all(isinstance(v, str) and v.strip() for v in table.values()):
        raise GrammarError(path, _line_of(text, f"[{section}]"), section, "must be a table of non-empty strings")
    for key in needed:
        if key not in table:
            raise GrammarError(path, _line_of(text, f"[{section}]"), f"{section}.{key}", "missing")
    return dict(table)


def check_topics(handled: Collection[str], grammar: Grammar | None = None) -> None:
    """Checks that the dialogue answers every topic the grammar can produce.

    Args:
        handled: the topics the dialogue has a handler for.
        grammar: the grammar to check (the shipped English one by default).

    Raises:
        GrammarError: naming the file and line of each act rule whose topic has no handler.
    """
    grammar = grammar or load_grammar()
    missing = [act for act in grammar.acts if act.topic is not None and act.topic not in handled]
    if missing:
        first = missing[0]
        where = ", ".join(dict.fromkeys(f"{a.path.name}:{a.line} {a.topic!r}" for a in missing))
        raise GrammarError(first.path, first.line, first.rule, f"no handler for topic(s): {where}")


def check_words(section: str, names: Collection[str], grammar: Grammar | None = None) -> None:
    """Checks that a word table of dialogue.toml (``[intentions]``, ``[desires]``) says every name.

    Raises:
        GrammarError: naming the file and line of the table and the names it lacks.
    """
    grammar = grammar or load_grammar()
    missing = sorted(set(names) - set(grammar.dialogue_words.get(section, {})))
    if missing:
        path = (grammar.directory or language_dir("en")) / "dialogue.toml"
        text = path.read_text(encoding="utf-8")
        raise GrammarError(path, _line_of(text, f"[{section}]"), section, f"no English for {missing}")


@lru_cache(maxsize=4)
def load_grammar(directory: Path | None = None) -> Grammar:
    """Reads and validates the grammar files of one language folder (English by default).

    Raises:
        GrammarError: a file is missing or malformed; the message names file, line and rule.
    """
    if directory is None:
        directory = language_dir("en")
    path = directory / "lexicon.toml"
    lex, text = _read(path)
    for section in ("contractions", "pronouns", "possessives", "words", "verbs", "modals", "sentiment", "emotions"):
        if not isinstance(lex.get(section), dict):
            raise GrammarError(path, _line_of(text, f"[{section}]"), section, "section missing")
    words = {key: _strings(path, text, lex["words"], key, "words") for key in lex["words"]}
    for needed in ("drop_articles", "kept_articles", "determiners", "auxiliaries", "copulas", "do_support", "perfect",
                   "negations", "conjunctions", "fillers", "interjections", "time_adverbs",
                   "prepositions", "wh_words", "keep_forms", "relational_nouns", "attribute_adjectives",
                   "complementisers", "either", "possessive_pronouns", "possessive_determiners",
                   "object_pronouns", "plural_agreement", "wh_determiners", "wh_place", "wh_location", "past_auxiliaries",
                   "name_particles", "infinitive_markers", "origin_prepositions", "disjunctions", "manner_wh",
                   "quantity_words", "anaphoric_places"):
        if needed not in words:
            raise GrammarError(path, _line_of(text, "[words]"), f"words.{needed}", "missing")
    verbs = lex["verbs"]
    modals = {}
    for word, spec in lex["modals"].items():
        if not isinstance(spec, dict) or not isinstance(spec.get("cue"), str) or not isinstance(spec.get("certainty"), (int, float)):
            raise GrammarError(path, _line_of(text, word), f"modals.{word}", "needs cue (string) and certainty (number)")
        modals[word] = (spec["cue"], float(spec["certainty"]))
    emotions = {}
    for word, emotion in lex["emotions"].items():
        if emotion not in EMOTIONS:
            raise GrammarError(path, _line_of(text, word), f"emotions.{word}", f"unknown emotion {emotion!r}")
        emotions[word] = emotion
    noun_classes = {}
    for cls, nouns in lex.get("classes", {}).items():
        for noun in _strings(path, text, lex["classes"], cls, "classes"):
            noun_classes.setdefault(noun, cls)
    acts = _load_acts(directory / "acts.toml")
    dialogue_templates, dialogue_words, topics = _load_dialogue(directory / "dialogue.toml", acts)
    plurals = lex.get("plurals", {})
    if not isinstance(plurals, dict) or not all(isinstance(v, str) for v in plurals.values()):
        raise GrammarError(path, _line_of(text, "[plurals]"), "plurals", "must be a table of strings")
    return Grammar(
        contractions={str(k): str(v) for k, v in lex["contractions"].items()},
        pronouns={k: _strings(path, text, lex["pronouns"], k, "pronouns") for k in lex["pronouns"]},
        possessives={k: _strings(path, text, lex["possessives"], k, "possessives") for k in lex["possessives"]},
        words=words,
        cognition=_numbers(path, text, verbs.get("cognition", {}), "verbs.cognition", 0.0, 1.0),
        saying=_strings(path, text, verbs, "saying", "verbs"),
        modal_verbs={str(k): str(v) for k, v in verbs.get("modal_verbs", {}).items()},
        verb_classes={k: _strings(path, text, verbs, k, "verbs")
                      for k in ("implicit_thing", "implicit_place", "origin", "to_noun_phrase", "bare_place_nouns",
                                "negative_cognition")},
        modals=modals,
        certainty_adverbs=_numbers(path, text, lex.get("certainty_adverbs", {}), "certainty_adverbs", 0.0, 1.0),
        certainty_adjectives=_numbers(path, text, lex.get("certainty_adjectives", {}), "certainty_adjectives", 0.0, 1.0),
        sentiment=_numbers(path, text, lex["sentiment"], "sentiment", -1.0, 1.0),
        emotions=emotions,
        noun_classes=noun_classes,
        predicate_classes={k: dict(v) for k, v in lex.get("predicate_classes", {}).items()},
        acts=acts,
        dialogue_templates=dialogue_templates,
        dialogue_words=dialogue_words,
        topics=topics,
        articles=_load_articles(path, text, lex.get("articles")),
        plurals=dict(plurals),
        gender_pronouns=_gender_pronouns(path, text, lex.get("pronouns_by_gender")),
        phrases={k: v.split() for k, v in _string_table(path, text, lex, "phrases",
                                                         ("negation", "negation_word", "future", "obligation")).items()},
        implicit_objects=_string_table(path, text, lex, "implicit_objects", ("thing", "place")),
        noise_symbols=_strings(path, text, lex.get("noise", {"symbols": []}), "symbols", "noise"),
        number_words=_number_words(path, text, lex.get("number_words", {})),
        directory=directory,
    )
