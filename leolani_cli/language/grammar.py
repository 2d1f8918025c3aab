"""Loads and validates the grammar's data files (`grammars/<language>/*.toml`).

Nothing is read at import time: `load_grammar` reads the files on first use and caches them.
"""

from __future__ import annotations

import re
import string
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

ACTS = {
    "greeting", "farewell", "introduction", "confirmation", "denial", "correction",
    "knowledge-question", "statement", "wh-question", "verb-question", "other",
}
GAP_SLOTS = {"subject", "be", "be_past", "do", "possessive", "object"}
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
    regex: re.Pattern[str]
    name_slots: tuple[str, ...]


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
    templates: dict[str, Template]
    dialogue_templates: dict[str, Template]  # the controller's own phrasings (dialogue.toml)
    gap_questions: dict[str, dict[str, str]]
    predicates_out: dict[str, str]
    noise_symbols: frozenset[str] = frozenset()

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
    for number, line in enumerate(text.splitlines(), start=1):
        if needle in line:
            return number
    return None


def _read(path: Path) -> tuple[dict, str]:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise GrammarError(path, None, "-", f"cannot read: {exc.strerror}") from exc
    try:
        return tomllib.loads(text), text
    except tomllib.TOMLDecodeError as exc:
        match = re.search(r"line (\d+)", str(exc))
        raise GrammarError(path, int(match.group(1)) if match else None, "-", str(exc)) from exc


def _strings(path: Path, text: str, table: dict, key: str, where: str) -> frozenset[str]:
    value = table.get(key)
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise GrammarError(path, _line_of(text, key), f"{where}.{key}", "must be a list of strings")
    return frozenset(value)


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
    return re.compile("".join(parts)), tuple(names)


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
                regex, names = compile_pattern(pattern)
            except (ValueError, re.error) as exc:
                raise GrammarError(path, _line_of(text, pattern) or line, name, str(exc)) from exc
            out.append(ActPattern(
                rule=name, act=act, topic=rule.get("topic"), parse=bool(rule.get("parse", False)),
                source=pattern, regex=regex,
                name_slots=tuple(n for n in names if n.startswith(("person", "name"))),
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
                slots = {field for _, field, _, _ in formatter.parse(alternative) if field is not None}
            except ValueError as exc:
                raise GrammarError(path, _line_of(text, alternative) or line, name, str(exc)) from exc
            unknown = slots - set(params)
            if unknown:
                raise GrammarError(path, _line_of(text, alternative) or line, name,
                                   f"placeholder(s) {sorted(unknown)} not in params {params}")
        templates[name] = Template(name, tuple(params), tuple(alternatives))
    return templates


def _load_replies(path: Path) -> tuple[dict[str, Template], dict[str, dict[str, str]], dict[str, str]]:
    data, text = _read(path)
    templates = _load_templates(path, data, text)
    formatter = string.Formatter()
    gaps = {}
    for predicate, roles in data.get("gaps", {}).items():
        line = _line_of(text, predicate)
        if not isinstance(roles, dict) or not set(roles) <= {"subject", "object"}:
            raise GrammarError(path, line, f"gaps.{predicate}", "expected subject and/or object questions")
        for question in roles.values():
            slots = {f for _, f, _, _ in formatter.parse(str(question)) if f is not None}
            if not slots <= GAP_SLOTS:
                raise GrammarError(path, _line_of(text, str(question)) or line, f"gaps.{predicate}",
                                   f"placeholder(s) {sorted(slots - GAP_SLOTS)} not in {sorted(GAP_SLOTS)}")
        gaps[predicate] = {k: str(v) for k, v in roles.items()}
    predicates = {str(k): str(v) for k, v in data.get("predicates", {}).items()}
    return templates, gaps, predicates


@lru_cache(maxsize=4)
def load_grammar(directory: Path | None = None) -> Grammar:
    """Reads and validates the grammar files of one language folder (English by default).

    Raises:
        GrammarError: a file is missing or malformed; the message names file, line and rule.
    """
    if directory is None:
        from grammars import language_dir

        directory = language_dir("en")
    path = directory / "lexicon.toml"
    lex, text = _read(path)
    for section in ("contractions", "pronouns", "possessives", "words", "verbs", "modals", "sentiment", "emotions"):
        if not isinstance(lex.get(section), dict):
            raise GrammarError(path, _line_of(text, f"[{section}]"), section, "section missing")
    words = {key: _strings(path, text, lex["words"], key, "words") for key in lex["words"]}
    for needed in ("drop_articles", "determiners", "auxiliaries", "copulas", "do_support", "perfect",
                   "negations", "conjunctions", "fillers", "interjections", "time_adverbs",
                   "prepositions", "wh_words", "keep_forms", "relational_nouns", "attribute_adjectives",
                   "complementisers", "either"):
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
    templates, gaps, predicates_out = _load_replies(directory / "replies.toml")
    dialogue_path = directory / "dialogue.toml"
    dialogue_templates = _load_templates(dialogue_path, *_read(dialogue_path))
    return Grammar(
        contractions={str(k): str(v) for k, v in lex["contractions"].items()},
        pronouns={k: _strings(path, text, lex["pronouns"], k, "pronouns") for k in lex["pronouns"]},
        possessives={k: _strings(path, text, lex["possessives"], k, "possessives") for k in lex["possessives"]},
        words=words,
        cognition=_numbers(path, text, verbs.get("cognition", {}), "verbs.cognition", 0.0, 1.0),
        saying=_strings(path, text, verbs, "saying", "verbs"),
        modal_verbs={str(k): str(v) for k, v in verbs.get("modal_verbs", {}).items()},
        verb_classes={k: _strings(path, text, verbs, k, "verbs")
                      for k in ("implicit_thing", "implicit_place", "origin", "to_noun_phrase", "bare_place_nouns")},
        modals=modals,
        certainty_adverbs=_numbers(path, text, lex.get("certainty_adverbs", {}), "certainty_adverbs", 0.0, 1.0),
        certainty_adjectives=_numbers(path, text, lex.get("certainty_adjectives", {}), "certainty_adjectives", 0.0, 1.0),
        sentiment=_numbers(path, text, lex["sentiment"], "sentiment", -1.0, 1.0),
        emotions=emotions,
        noun_classes=noun_classes,
        predicate_classes={k: dict(v) for k, v in lex.get("predicate_classes", {}).items()},
        acts=_load_acts(directory / "acts.toml"),
        templates=templates,
        dialogue_templates=dialogue_templates,
        gap_questions=gaps,
        predicates_out=predicates_out,
        noise_symbols=_strings(path, text, lex.get("noise", {"symbols": []}), "symbols", "noise"),
    )
