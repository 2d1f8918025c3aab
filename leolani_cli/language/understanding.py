"""Understanding: utterance + context -> dialogue act, triples and perspective."""

from __future__ import annotations

import re

from leolani_cli.language import morphology as morph
from leolani_cli.language.analysis import ASKED, Act, Analysis, Context, Element, TripleAnalysis
from leolani_cli.language.clauses import ClauseParser
from leolani_cli.language.grammar import Grammar, load_grammar
from leolani_cli.language.perspective import Stance
from leolani_cli.language.phrases import element
from leolani_cli.language.questions import wh_question, yes_no_question
from leolani_cli.language.syntax import Mode, RawTriple
from leolani_cli.language.tokens import tokenize

_TRAILING_VOCATIVE = re.compile(r",\s*(\w+)\W*$")


def understand(text: str, context: Context | None = None) -> Analysis:
    """Analyses one utterance.

    Never raises: text the grammar cannot analyse (empty, noise, other scripts, code) gives the
    act ``other``.

    Args:
        text: the utterance as heard or typed.
        context: the speaker, the robot and what was mentioned or is in view.

    Returns:
        The dialogue act, its triples in the lab's convention and the speaker's perspective.
    """
    context = context or Context()
    try:
        return analyse(text, context)
    except (RecursionError, ValueError, IndexError, KeyError, TypeError) as exc:  # pragma: no cover
        return Analysis(text if isinstance(text, str) else "", Act.OTHER, rule=f"unparsed: {type(exc).__name__}")


def _looks_like_name(word: str, capitalised: set[str], context: Context) -> bool:
    if word in (context.speaker.lower(), context.robot.lower()) or word in {p.lower() for p in context.recent_people}:
        return True
    if not word.isalpha():
        return False
    return word in capitalised or not morph.is_known(word)


def _display_name(word: str) -> str:
    return "-".join(part.capitalize() for part in word.split("-"))


def _match_act(tokens: list[str], capitalised: set[str], grammar: Grammar, context: Context):
    joined = " ".join(tokens) + " "
    for pattern in grammar.acts:
        match = pattern.regex.fullmatch(joined)
        if not match:
            continue
        slots = {k: v.strip() for k, v in match.groupdict().items() if v}
        if any(not _looks_like_name(slots[s], capitalised, context) for s in pattern.name_slots
               if s in slots and " " not in slots[s]):
            continue
        return pattern, slots
    return None, {}


def _strip_openers(tokens: list[str], grammar: Grammar, context: Context, stance: Stance, text: str) -> list[str]:
    words = grammar.words
    while len(tokens) > 1 and (tokens[0] in words["interjections"] or tokens[0] in grammar.emotions
                               and tokens[0] not in grammar.pronouns.get("speaker", ())):
        if tokens[0] in grammar.emotions:
            stance.emotion = grammar.emotions[tokens[0]]
        if tokens[:len(grammar.phrases["negation"])] == grammar.phrases["negation"]:
            break
        tokens = tokens[1:]
    while len(tokens) > 1 and tokens[0] in grammar.certainty_adverbs:
        stance.doubt(grammar.certainty_adverbs[tokens[0]], tokens[0])
        tokens = tokens[1:]
    robot = context.robot.lower()
    if len(tokens) > 2 and tokens[0] == robot and (
            grammar.pronoun_kind(tokens[1]) or tokens[1] in words["wh_words"]
            or re.match(rf"\s*{re.escape(robot)}\s*,", text, re.IGNORECASE)):
        tokens = tokens[1:]
    trailing = _TRAILING_VOCATIVE.search(text)
    if trailing and len(tokens) > 2 and tokens[-1] == trailing.group(1).lower() == robot:
        tokens = tokens[:-1]
    return tokens


def _repair(tokens: list[str], grammar: Grammar) -> list[str]:
    # "are your from ...": a typed "your" that cannot be a determiner is "you"
    robot_possessives = grammar.possessives.get("robot", frozenset())
    out: list[str] = []
    for token in tokens:
        if out[-1:] + [token] == grammar.phrases["negation"]:
            out[-1] = grammar.phrases["negation_word"][0]  # "no longer": a negation
        else:
            out.append(token)
    for i, token in enumerate(out):
        if token == "your" and (i + 1 == len(out) or out[i + 1] in grammar.words["prepositions"]
                                or out[i + 1] in grammar.words["auxiliaries"]) and "you" not in robot_possessives:
            out[i] = "you"
    return out


def _elements(raw: RawTriple, grammar: Grammar, context: Context) -> TripleAnalysis:
    classes = grammar.predicate_classes.get(raw.predicate, {})
    subject = element(raw.subject, grammar, context, classes.get("subject"))
    obj = element(raw.object, grammar, context, classes.get("object") if not raw.object.empty else None)
    return TripleAnalysis(subject, raw.predicate, obj)


def analyse(text: str, context: Context) -> Analysis:
    """`understand` without the safety net (tests call it to see real errors)."""
    grammar = load_grammar()
    if not isinstance(text, str):
        return Analysis("", Act.OTHER, rule="not-text")
    if any(symbol in text for symbol in grammar.noise_symbols):
        return Analysis(text, Act.OTHER, rule="noise")
    tokens, capitalised = tokenize(text, grammar)
    if not tokens:
        return Analysis(text, Act.OTHER, rule="empty")
    stance = Stance()
    pattern, slots = _match_act(tokens, capitalised, grammar, context)
    extra: dict[str, str | None] = {}
    act: Act | None = None
    if pattern is not None:
        act = Act(pattern.act)
        extra["topic"] = pattern.topic
        if "name" in slots:
            extra["name"] = _display_name(slots["name"])
        if "person" in slots:
            extra["person"] = _display_name(slots["person"]) if " " not in slots["person"] else slots["person"]
        if "place" in slots:
            extra["place"] = slots["place"]
        if "old" in slots:
            extra["old_label"] = " ".join(morph.singular(w) if i == len(slots["old"].split()) - 1 else w
                                          for i, w in enumerate(slots["old"].split()))
        if "new" in slots:
            extra["new_label"] = " ".join(morph.singular(w) if i == len(slots["new"].split()) - 1 else w
                                          for i, w in enumerate(slots["new"].split()))
        if not pattern.parse:
            return Analysis(text, act, rule=pattern.rule, **extra)
    tokens = _strip_openers(tokens, grammar, context, stance, text)
    tokens = _repair(tokens, grammar)
    parser = ClauseParser(grammar, context, stance)
    first = tokens[0]
    wh = None
    if first in grammar.words["manner_wh"] and not (len(tokens) > 2 and tokens[1] in grammar.words["quantity_words"]):
        raw = None  # "how old are you", "how are you": no triple in the lab's convention
        parsed_act = Act.WH_QUESTION
    elif first in grammar.words["wh_words"]:
        wh = first
        raw = wh_question(parser, tokens)
        parsed_act = Act.WH_QUESTION
    elif parser.is_aux(first):
        raw = yes_no_question(parser, tokens)
        parsed_act = Act.VERB_QUESTION
    else:
        raw = parser.parse(tokens, Mode.STATEMENT)
        parsed_act = Act.VERB_QUESTION if text.rstrip().endswith("?") else Act.STATEMENT
        if raw and parsed_act is Act.VERB_QUESTION:
            raw = [RawTriple(r.subject, r.predicate, r.object) for r in raw]
    if not raw:
        if act is not None:
            return Analysis(text, act, rule=pattern.rule, **extra)
        return Analysis(text, Act.OTHER, cues=tuple(stance.cues), perspective=stance.result(), rule="no-clause")
    triples = tuple(_elements(r, grammar, context) for r in raw if r.subject.text() or r.subject.asked)
    if not triples:
        return Analysis(text, act or Act.OTHER, rule=pattern.rule if pattern else "no-subject", **extra)
    return Analysis(
        text, act or parsed_act, triples=triples, perspective=stance.result(), cues=tuple(stance.cues),
        rule=pattern.rule if pattern else parsed_act.value, wh=wh, **extra,
    )


__all__ = ["understand", "analyse", "Context", "Analysis", "Act", "Element", "ASKED"]
