"""The one place the dialogue layer meets the language layer (understanding and phrasing).

`understand` hands an utterance to the grammar (`leolani_cli.language`); `Speech` phrases the
controller's replies from the templates in ``grammars/en/dialogue.toml`` (loaded and validated with
the rest of the grammar) and realises claims from the brain as English ("Bram likes romantic
movies", "Rabbits bite", "You are from the Netherlands").
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence

# The object of a claim without one ("rabbits bite"): the brain needs an object entity.
NO_OBJECT = "unspecified"
_SMALL_WORDS = {"the", "of", "and", "de", "van", "der", "den", "la", "le", "von"}


def understand(text: str, context):
    """The grammar's analysis of one utterance (`leolani_cli.language.understand`)."""
    from leolani_cli.language import understand as grammar_understand

    return grammar_understand(text, context)


def make_context(**fields):
    """The grammar's `Context` for the next utterance."""
    from leolani_cli.language.analysis import Context

    return Context(**fields)


def _morph():
    from leolani_cli.language import morphology

    return morphology


def plural(noun: str) -> str:
    """The plural of a noun phrase's head ("science fiction movies", "people").

    lemminflect, not inflect: importing inflect costs seconds, too slow for ``leolani query``.
    """
    words = noun.split()
    if not words:
        return noun
    from leolani_cli.language import lemma_tables

    if words[-1].lower() == "person":  # lemminflect says "persons"
        return " ".join(words[:-1] + ["people"])
    forms = lemma_tables.inflection(words[-1], "NNS")
    head = forms[0] if forms else words[-1] + "s"
    return " ".join(words[:-1] + [head])


def display_label(label: str, proper: bool) -> str:
    """A label as it is written in English: names and places capitalised ("the Netherlands")."""
    label = label.replace("-", " ").strip()
    if not proper:
        return label
    words = label.split()
    return " ".join(w if (w in _SMALL_WORDS and i < len(words) - 1) else w[:1].upper() + w[1:] for i, w in enumerate(words))


def join_names(names: Sequence[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    names = list(names)
    if len(names) <= 1:
        return "".join(names)
    return ", ".join(names[:-1]) + " and " + names[-1]


class Speech:
    """Phrases the controller's replies: named templates and claims as English.

    Args:
        seed: the seed for choosing among alternative phrasings.
        templates: the reply templates (the grammar's ``dialogue.toml`` by default).
    """

    def __init__(self, seed: int = 0, templates: dict | None = None) -> None:
        from leolani_cli.language.grammar import load_grammar

        self.rng = random.Random(seed)
        self.templates = templates if templates is not None else load_grammar().dialogue_templates

    def reseed(self, seed: int) -> None:
        self.rng = random.Random(seed)

    def say(self, template_name: str, /, **slots: object) -> str:
        """The template ``name`` with its slots filled.

        Raises:
            KeyError: no such template, or a slot is missing.
        """
        name = template_name
        template = self.templates[name]
        missing = set(template.params) - set(slots)
        if missing:
            raise KeyError(f"template {name!r} needs {sorted(missing)}")
        choice = template.alternatives[0] if len(template.alternatives) == 1 else self.rng.choice(template.alternatives)
        return choice.format(**slots)

    def has(self, name: str) -> bool:
        return name in self.templates

    # --- claims as English ---------------------------------------------------------------------

    def count(self, n: int, noun: str) -> str:
        """``1 person``, ``2 people``, ``3 things``."""
        return f"{n} {noun if n == 1 else plural(noun)}"

    def claim(
        self,
        subject: str,
        predicate: str,
        obj: str,
        *,
        negative: bool = False,
        listener: str | None = None,
        robot: str = "leolani",
        kind: Callable[[str], bool] = lambda label: False,
        proper: Callable[[str], bool] = lambda label: False,
    ) -> str:
        """A claim as an English clause, relative to who listens ("you") and the robot ("I").

        Args:
            subject: the subject's label.
            predicate: the predicate in the lab's convention (``be-from``, ``like``).
            obj: the object's label (`NO_OBJECT` for none).
            negative: the claim is denied.
            listener: the person spoken to.
            robot: the robot's label.
            kind: tells whether a label names a kind of thing ("rabbit"), said in the plural.
            proper: tells whether a label is a name or a place, capitalised.
        """
        person, is_plural = 3, False
        s = subject.casefold()
        if listener and s == listener.casefold():
            subject_text, person = "you", 2
        elif s == robot.casefold():
            subject_text, person = "I", 1
        elif kind(subject):
            subject_text, is_plural = plural(display_label(subject, False)), True
        else:
            subject_text = display_label(subject, proper(subject))
        verb, *particles = predicate.split("-") if predicate else ["be"]
        verb_text = self._verb(verb, person, is_plural, negative)
        if obj == NO_OBJECT or not obj:
            object_text = ""
        elif listener and obj.casefold() == listener.casefold():
            object_text = "you"
        elif obj.casefold() == robot.casefold():
            object_text = "me"
        elif kind(obj) and verb != "be":
            object_text = plural(display_label(obj, False))
        else:
            object_text = display_label(obj, proper(obj))
        words = [subject_text, verb_text, *particles, object_text]
        clause = " ".join(w for w in words if w)
        return clause[:1].upper() + clause[1:]

    def _verb(self, verb: str, person: int, is_plural: bool, negative: bool) -> str:
        if verb == "be":
            form = "am" if person == 1 else "are" if person == 2 or is_plural else "is"
            return f"{form} not" if negative else form
        third = person == 3 and not is_plural
        if negative:
            return f"{'does' if third else 'do'} not {verb}"
        if not third:
            return verb
        from leolani_cli.language import lemma_tables

        forms = lemma_tables.inflection(verb, "VBZ")
        return forms[0] if forms else verb + "s"


def with_article(noun: str) -> str:
    """``a rabbit``, ``an elephant``."""
    noun = noun.replace("-", " ")
    return ("an " if noun[:1].lower() in "aeiou" else "a ") + noun


def asked_kind(utterance: str, ontology) -> str | None:
    """The kind a which/what question asks about ("what animals did you see": animal), or None.

    The grammar does not report the noun of a ``what NOUN`` question yet; until it does, the
    noun right after the question word is looked up in the ontology.
    """
    words = [w.strip("?!.,").lower() for w in utterance.split()]
    if len(words) >= 2 and words[0] in ("what", "which"):
        singular = _morph().singular(words[1])
        cls = ontology.class_for_label(singular)
        if cls:
            return cls
    return None
