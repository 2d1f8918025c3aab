"""Noun phrases: from tokens to triple elements in the lab's convention, resolving pronouns."""

from __future__ import annotations

from dataclasses import dataclass, field

from leolani_cli.language import morphology as morph
from leolani_cli.language.analysis import ASKED, Context, Element
from leolani_cli.language.grammar import Grammar
from leolani_cli.language.tokens import POSSESSIVE


@dataclass
class NounPhrase:
    """A noun phrase: an optional owner chain ("lenka-father") and its own words."""

    words: list[str] = field(default_factory=list)
    owner: str | None = None
    person: bool = False
    resolved: str | None = None  # the antecedent a pronoun or "this rabbit" stands for
    possessed_pronoun: bool = False  # "mine", "yours"

    @property
    def empty(self) -> bool:
        return not self.words and not self.owner

    @property
    def asked(self) -> bool:
        return self.words == [ASKED]

    def text(self) -> str:
        """The lab-convention string: owner and words joined with '-'."""
        if self.possessed_pronoun:
            return self.owner or ""
        parts = ([self.owner] if self.owner else []) + self.words
        return "-".join(parts)

    def head(self) -> str:
        """The last word ("cats" in "three white cats")."""
        return self.words[-1] if self.words else ""


def counted_group(context: Context) -> str | None:
    """The group last spoken of by a plural noun ("Noa's daughters", of "We have two daughters"),
    that a third-person "they" or "their" stands for; None when none was."""
    for group in reversed(context.recent_groups):
        if context.speaker in group:
            continue
        if len(group) == 1 and group[0].split() and morph.is_plural_noun(group[0].split()[-1]):
            return group[0]
        return None  # the last group was of people named together ("Pavel and Radek")
    return None


def resolve_pronoun(kind: str, word: str, context: Context, grammar: Grammar) -> str | None:
    """The antecedent of a pronoun from the context, or None."""
    if kind == "speaker":
        return context.speaker
    if kind == "robot":
        return context.robot
    if kind == "plural" and word in grammar.words["first_person_plural"]:
        return context.speaker or None  # "our cat": the speaker's (a group she is part of)
    if kind == "plural" and word in grammar.possessives.get("plural", ()):
        return counted_group(context)  # "We have two daughters. Their names are …"
    if kind in ("male", "female"):
        people = [p for p in context.recent_people if p not in (context.speaker, context.robot)]
        matching = [p for p in people if context.genders.get(p) in (None, kind)]
        return (matching or people or [None])[-1]
    if kind == "thing":
        things = list(context.in_view) + list(context.recent_entities)  # the last mentioned thing first
        return things[-1] if things else None
    if kind == "demonstrative":
        things = list(context.recent_entities) + list(context.in_view)
        return things[-1] if things else None
    if kind == "place":
        return context.recent_entities[-1] if context.recent_entities and word in grammar.words["anaphoric_places"] else None
    return None


def noun_phrase(tokens: list[str], context: Context, grammar: Grammar) -> NounPhrase:
    """Builds a noun phrase from its tokens (articles "a"/"an" dropped, "the" kept)."""
    words = grammar.words
    tokens = [t for t in tokens if t not in words["fillers"]]
    if not tokens:
        return NounPhrase()
    if tokens == [ASKED]:
        return NounPhrase([ASKED])
    if len(tokens) == 1:
        word = tokens[0]
        kind = grammar.pronoun_kind(word)
        if kind:
            antecedent = resolve_pronoun(kind, word, context, grammar)
            if antecedent:
                return NounPhrase([antecedent], person=kind in ("speaker", "robot", "male", "female"),
                                  resolved=antecedent)
            return NounPhrase([word])
        kind = grammar.possessive_kind(word)
        if kind and word in words["possessive_pronouns"]:
            owner = resolve_pronoun(kind, word, context, grammar) or word
            return NounPhrase([], owner=owner, possessed_pronoun=True)
    # "the name of Anjali's sister" is "Anjali's sister's name"
    for i in (1, 2):
        if len(tokens) > i + 1 and tokens[i] in words["of_prepositions"] and tokens[i - 1] in words["relational_nouns"] \
                and (i == 1 or tokens[0] in words["determiners"]):
            return noun_phrase(tokens[i + 1:] + [POSSESSIVE, tokens[i - 1]], context, grammar)
    phrase = NounPhrase()
    start = 0
    first = tokens[0]
    kind = grammar.possessive_kind(first)
    if kind and len(tokens) > 1:
        phrase.owner = resolve_pronoun(kind, first, context, grammar) or first
        start = 1
    elif first in words["drop_articles"] and len(tokens) > 1:
        start = 1
    for token in tokens[start:]:
        if token == POSSESSIVE:
            chain = ([phrase.owner] if phrase.owner else []) + phrase.words
            phrase.owner, phrase.words = "-".join(chain), []
        elif token in words["drop_articles"] and not phrase.words and not phrase.owner:
            continue
        else:
            phrase.words.append(token)
    if phrase.owner and not phrase.words:
        # "selene's" alone
        phrase.words, phrase.owner = [phrase.owner], None
    # "this rabbit" with a rabbit in view: the rabbit in view
    if len(phrase.words) >= 2 and phrase.words[0] in words["determiners"] and not phrase.owner:
        head = morph.singular(phrase.words[-1])
        for seen in reversed(context.in_view):
            if morph.singular(seen.lower()) == head:
                phrase.resolved = seen
                break
    return phrase


def entity_label(phrase: NounPhrase, grammar: Grammar) -> str:
    """The normalised label the brain identifies the entity by: no article, singular head."""
    if phrase.asked:
        return ASKED
    if phrase.resolved:
        return phrase.resolved.lower()
    words = [w for w in phrase.words if w != POSSESSIVE]
    while len(words) > 1 and (words[0] in grammar.words["determiners"] or words[0].isdigit()):
        words = words[1:]
    # (someone's relatives keep their number: "my parents" are two, not "my parent")
    relatives = phrase.owner and len(words) == 1 and morph.singular(words[0]) in grammar.words["relational_nouns"] \
        and morph.singular(words[0]) != words[0]
    if words and not phrase.person and not relatives:
        words = words[:-1] + [morph.singular(words[-1])]
    label = " ".join(w.replace("-", " ") for w in words)
    if phrase.owner:
        owner = _owner_label(phrase.owner, grammar)
        return f"{owner}'s {label}".strip() if label else owner
    return label


def _owner_label(chain: str, grammar: Grammar) -> str:
    """An owner chain ("lucas-best-friend") as a label ("lucas's best friend"): each link an
    owner's, a relational noun of two words ("best-friend") one link."""
    parts = chain.split("-")
    compounds = sorted((tuple(n.split("-")) for n in grammar.words["relational_nouns"] if "-" in n), key=len, reverse=True)
    links, i = [], 0
    while i < len(parts):
        found = next((c for c in compounds if tuple(parts[i:i + len(c)]) == c), None)
        links.append(" ".join(found) if found else parts[i])
        i += len(found) if found else 1
    return "'s ".join(links)


def element(phrase: NounPhrase, grammar: Grammar, context: Context, role_class: str | None = None) -> Element:
    """The triple element for a noun phrase, with ontology class hints."""
    text = phrase.text()
    if phrase.asked:
        return Element(ASKED, ASKED)
    label = entity_label(phrase, grammar)
    types: list[str] = []
    known_people = {context.speaker, context.robot, *context.recent_people}
    if phrase.person or (not phrase.owner and label in known_people):
        types.append("person")
    elif label:
        head = label.split(" ")[-1]
        cls = grammar.noun_classes.get(head)
        if cls:
            types.append(cls)
        elif phrase.owner and head in grammar.words["relational_nouns"] and head in grammar.noun_classes:
            types.append(grammar.noun_classes[head])
    if role_class and role_class not in types and not (types and role_class == "person"):
        types.append(role_class)
    return Element(text, label, tuple(types))
