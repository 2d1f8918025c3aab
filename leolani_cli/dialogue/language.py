"""The one place the dialogue layer meets the language layer (understanding and phrasing).

`understand` hands an utterance to the grammar (`leolani_cli.language`); `Speech` phrases the
controller's replies from the templates in ``grammars/en/dialogue.toml`` (loaded and validated with
the rest of the grammar) and realises claims from the brain as English ("Bram likes romantic
movies", "Rabbits bite", "You are from the Netherlands"). Articles, plurals and counts come from
`leolani_cli.language.morphology`; every English word used here comes from ``grammars/en/``.
"""

from __future__ import annotations

import random
import string
from collections.abc import Callable, Sequence
from typing import Any

from leolani_cli.language import morphology
from leolani_cli.language import understand as grammar_understand
from leolani_cli.language.analysis import ASKED, Analysis, Context
from leolani_cli.language.grammar import Grammar, Template, load_grammar
from leolani_cli.language.tokens import POSSESSIVE

# The object of a claim without one ("rabbits bite"): the brain needs an object entity.
NO_OBJECT = "unspecified"

Test = Callable[[str], bool]


def _never(label: str) -> bool:
    return False


def understand(text: str, context: Context | None) -> Analysis:
    """The grammar's analysis of one utterance (`leolani_cli.language.understand`)."""
    return grammar_understand(text, context)


def make_context(**fields: Any) -> Context:
    """The grammar's `Context` for the next utterance."""
    return Context(**fields)


def plural(noun: str) -> str:
    """The plural of a noun phrase's head ("science fiction movies", "people")."""
    return morphology.plural(noun)


def display_label(label: str, proper: bool) -> str:
    """A label as it is written in English: names and places capitalised ("the Netherlands").

    A name's particles ("the", "van") stay lower case except at its end; common nouns are left as
    the brain spells them.
    """
    label = label.replace("-", " ").strip()
    if not proper:
        return label
    words_table = load_grammar().words
    particles = words_table["name_particles"]
    words = label.split()
    # "the hospital in Utrecht": a place said as a common noun and where it is (a preposition no
    # name takes inside it): only the name after the preposition is capitalised
    at = next((i for i, w in enumerate(words) if 0 < i < len(words) - 1 and w in words_table["prepositions"]
               and w not in particles), None)
    if at is not None and all(w in particles or morphology.is_known(w) and morphology.can_be_noun(w) or morphology.is_adjective(w)
                              for w in words[:at]) and any(w not in particles for w in words[:at]):
        return " ".join(words[:at + 1]) + " " + display_label(" ".join(words[at + 1:]), True)
    return " ".join(w if (w in particles and i < len(words) - 1) else w[:1].upper() + w[1:]
                    for i, w in enumerate(words))


def _possessive(phrase: str) -> str:
    """ "your sister's", "your daughters'": a plural in -s takes the apostrophe alone."""
    head = phrase.split()[-1] if phrase.split() else ""
    if head.endswith("s") and morphology.is_plural_noun(head.casefold()):
        return f"{phrase}'"
    return f"{phrase}{POSSESSIVE}"


def join_names(names: Sequence[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    names = list(names)
    if len(names) <= 1:
        return "".join(names)
    conjunction = load_grammar().dialogue_words["speech"]["and"]
    return ", ".join(names[:-1]) + f" {conjunction} " + names[-1]


def with_article(noun: str) -> str:
    """``a rabbit``, ``an elephant``, ``a uniform``, ``an hour``: the article goes by sound."""
    return morphology.with_article(noun.replace("-", " "))


def asked_kind(utterance: str, ontology) -> str | None:
    """The kind a which/what question asks about ("what animals did you see": animal), or None.

    The grammar does not report the noun of a ``what NOUN`` question yet; until it does, the
    noun right after the question word is looked up in the ontology.
    """
    words = [w.strip("?!.,").lower() for w in utterance.split()]
    if len(words) >= 2 and words[0] in load_grammar().words["wh_determiners"]:
        cls = ontology.class_for_label(morphology.singular(words[1]))
        if cls:
            return cls
    return None


def _sentence_start(text: str) -> str:
    """A clause that starts a sentence: its first letter capital ("Rabbits bite")."""
    return text[:1].upper() + text[1:]


class _Forms(string.Formatter):
    """Fills a template, realising the forms its placeholders ask for (see dialogue.toml)."""

    def format_field(self, value: Any, format_spec: str) -> str:
        if format_spec == "a":
            return with_article(str(value))
        if format_spec == "plural":
            return plural(str(value).replace("-", " "))
        if format_spec == "sentence":
            return _sentence_start(str(value))
        kind, _, word = format_spec.partition(" ")
        if kind == "count":
            return morphology.count(int(value), word)
        if kind == "verb":
            return morphology.third_person(word) if int(value) == 1 else word
        return super().format_field(value, format_spec)


_FORMS = _Forms()


class Speech:
    """Phrases the controller's replies: named templates and claims as English.

    Args:
        seed: the seed for choosing among alternative phrasings.
        templates: the reply templates (the grammar's ``dialogue.toml`` by default).
        grammar: the grammar whose words the claims are built from (the shipped English one by default).
    """

    def __init__(self, seed: int = 0, templates: dict[str, Template] | None = None,
                 grammar: Grammar | None = None) -> None:
        self.grammar = grammar or load_grammar()
        self.rng = random.Random(seed)
        self.templates = templates if templates is not None else self.grammar.dialogue_templates
        self._words = self.grammar.dialogue_words["speech"]

    def reseed(self, seed: int) -> None:
        """Restarts the choice among alternative phrasings from a seed (``@seed`` in a transcript)."""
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
        return _FORMS.format(choice, **slots)

    def has(self, name: str) -> bool:
        """True when there is a template of that name."""
        return name in self.templates

    # --- small pieces --------------------------------------------------------------------------

    def count(self, n: int, noun: str) -> str:
        """``1 person``, ``2 people``, ``3 things``."""
        return morphology.count(n, noun)

    def plan(self, kind: str, name: str) -> str:
        """A plan of the plan library or a desire as English (``kind``: ``intentions``, ``desires``)."""
        return self.grammar.dialogue_words[kind][name]

    @property
    def listener(self) -> str:
        """The word for the person spoken to ("you"), as a source or in a list of names."""
        return self._words["listener_subject"]

    def pronouns(self, gender: str | None, name: str = "") -> tuple[str, str]:
        """The subject and object pronoun for a gender (``("she", "her")``); the name twice when unknown."""
        return self.grammar.gender_pronouns.get(gender or "", (name, name))

    def lower_first(self, text: str, proper: Test = _never) -> str:
        """The text with its first word in lower case, to go inside a sentence.

        "You like cats" -> "you like cats", "Rabbits bite" -> "rabbits bite"; the robot's "I" and
        names (``proper`` of the first word, or of the first two to four words: "New York") keep
        their capitals.
        """
        first = text.split(" ", 1)[0]
        if not first or first == self._words["robot_subject"] or proper(first):
            return text
        if any(proper(" ".join(text.split()[:n])) for n in range(2, min(len(text.split()), 4) + 1)):
            return text  # "New York is big", "The Netherlands is flat"
        return first.lower() + text[len(first):]

    def yes_no(self, yes: bool, clause: str) -> str:
        """"Yes, Bram likes cats" / "No, you are not from Paris": the answer before its claim.

        Args:
            yes: the claim as the brain holds it is the one asked about.
            clause: the claim as `clause` realises it (first word in lower case unless a name).
        """
        return self.say("answer_yes" if yes else "answer_no", claim=clause)

    def trust_reasons(self, subject: str, denied: int, conflicts: int, uncertain: int) -> str:
        """Why she doubts someone: "others denied 1 thing she said and 2 claims conflict with ...".

        Args:
            subject: the person as the subject of "said" ("she", "Piek").
            denied: claims of theirs that others denied.
            conflicts: claims of theirs that conflict with what others said.
            uncertain: times they were not sure.
        """
        reasons = []
        if denied:
            reasons.append(self.say("reason_denied", things=denied, subject=subject))
        if conflicts:
            reasons.append(self.say("reason_conflicts", claims=conflicts))
        if uncertain:
            reasons.append(self.say("reason_uncertain", subject=subject, times=uncertain))
        return join_names(reasons) if reasons else self.say("reason_unknown")

    def brain_summary(self, claims: int, mentions: int, people: int, friends: int, chats: int,
                      observations: int) -> str:
        """``/brain``'s line: "3 claims, 4 mentions, 1 person, 1 friend, 2 chats, 0 observations"."""
        return self.say("brain_summary", claims=claims, mentions=mentions, people=people, friends=friends,
                        chats=chats, observations=observations)

    # --- claims as English ---------------------------------------------------------------------

    def claim(
        self,
        subject: str,
        predicate: str,
        obj: str,
        *,
        negative: bool = False,
        listener: str | None = None,
        robot: str = "leolani",
        kind: Test = _never,
        proper: Test = _never,
    ) -> str:
        """A claim as an English sentence start, relative to who listens ("you") and the robot ("I").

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
        return _sentence_start(self.clause(subject, predicate, obj, negative=negative, listener=listener,
                                           robot=robot, kind=kind, proper=proper))

    def clause(
        self,
        subject: str,
        predicate: str,
        obj: str,
        *,
        negative: bool = False,
        listener: str | None = None,
        robot: str = "leolani",
        kind: Test = _never,
        proper: Test = _never,
        said: str | None = None,
        past: bool = False,
        mass: Test = _never,
        perfect: bool = False,
        said_subject: str | None = None,
        progressive: bool = False,
    ) -> str:
        """`claim` as a clause inside a sentence: only names are capitalised ("rabbits bite").

        Arguments as for `claim`; ``said`` is the object as its source said it ("a taxi", "the
        cello"), used for a common noun instead of the label's default form; ``past`` says the
        verb in the past, as its source did ("Mateus grew up in Porto"); ``mass`` tells a noun
        said bare in the singular that stays so ("eats meat", not "meats"); ``said_subject`` the
        subject as written, for one that is neither a kind nor the listener nor the robot ("the
        CLTL lab"); ``progressive`` says the verb with "be" and its "-ing" ("is visiting").
        """
        subject_text, verb, particles, object_text = self._parts(
            subject, predicate, obj, negative=negative, listener=listener, robot=robot, kind=kind, proper=proper,
            said=said, past=past, mass=mass, perfect=perfect, said_subject=said_subject, progressive=progressive)
        return " ".join(w for w in (subject_text, verb, *particles, object_text) if w)

    def attribute_values(self, subject: str, predicate: str, values: Sequence[str], *, listener: str | None = None,
                         robot: str = "leolani", proper: Test = _never) -> str:
        """An attribute with several values, as one clause: "your children's names are Lotte and
        Finn" (the attribute noun in the plural)."""
        owner = self._attribute_owner(subject, listener, robot, proper)
        words = predicate.split("-")
        attribute = " ".join(words[:-1] + [morphology.plural(words[-1])])
        return f"{owner} {attribute} {self._words['be_plural']} {join_names([self._noun(v, listener, robot, proper) for v in values])}"

    def modal_clause(self, subject: str, modal: str, predicate: str, obj: str, *, listener: str | None = None,
                     robot: str = "leolani", kind: Test = _never, proper: Test = _never,
                     said: str | None = None, negative: bool = False) -> str:
        """A clause with a modal, its verb bare: "I can juggle", "Bram can sing songs", "Kiwi can
        not fly"."""
        subject_text, _, particles, object_text = self._parts(subject, predicate, obj, listener=listener, robot=robot,
                                                              kind=kind, proper=proper, said=said, negative=negative)
        verb = predicate.split("-")[0] if predicate else self._words["be"]
        negation = self._words["negation"] if negative else ""
        return " ".join(w for w in (subject_text, modal, negation, verb, *particles, object_text) if w)

    def embedded_question(
        self,
        wh: str | None,
        subject: str | None,
        predicate: str,
        obj: str | None,
        *,
        listener: str | None = None,
        robot: str = "leolani",
        kind: Test = _never,
        proper: Test = _never,
        past: bool = False,
        said: str | None = None,
    ) -> str:
        """A question as a clause ("I don't know {it}"): in declarative order, its wh-word first.

        "where Bram is from", "what Bram likes", "where you work", "who likes cats", "whether
        Bram likes cats", "whether cats bite".

        Args:
            wh: the question word asked with (None for a yes/no question, or to choose by predicate).
            subject: the subject's label; None when the question asks for the subject.
            predicate: the predicate in the lab's convention.
            obj: the object's label; None when the question asks for the object, `NO_OBJECT` for none.
            listener, robot, kind, proper: as for `claim`.
            past: the question was asked in the past ("who made you": "who made me").
            said: the object as the question said it ("a teacher").
        """
        words = self.grammar.dialogue_words
        relative = dict(listener=listener, robot=robot, kind=kind, proper=proper)
        tense = dict(past=past, said=said)
        if obj and ASKED in obj.split():
            # "What do I cook dinner for?": the asked element inside the object is the wh-word's
            obj = " ".join(w for w in obj.split() if w != ASKED)
        if subject is not None and obj is None and self.is_attribute(predicate):
            # "what my favourite colour is", "who your sister is": an attribute is said as a noun
            wh = wh or words["embedded"]["asked_object"]
            noun = predicate.replace('-', ' ')
            # "who your children are", "who your sister is": the verb agrees with the noun
            be = self._words["be_plural"] if morphology.is_plural_noun(noun.split()[-1]) else self._words["be_third"]
            return f"{wh} {self._attribute_owner(subject, listener, robot, proper)} {noun} {be}"  # "your brother's name"
        if subject is None:
            # The asked subject agrees as a third person singular ("who likes cats").
            _, verb, particles, object_text = self._parts("", predicate, obj or NO_OBJECT, **relative, **tense)
            if predicate in self.grammar.words["name_predicate"] and obj and words["embedded"].get("asked_named"):
                return f"{words['embedded']['asked_named']} {object_text}"  # "who is called Bob", not "who is Bob"
            return " ".join(w for w in (wh or words["embedded"]["asked_subject"], verb, *particles, object_text) if w)
        if obj is None:
            wh = wh or words["wh_by_predicate"].get(predicate) or words["embedded"]["asked_object"]
            subject_text, verb, particles, _ = self._parts(subject, predicate, NO_OBJECT, **relative, past=past)
            dropped = set(words["dropped_particles"].get(wh, "").split())
            particles = [p for p in particles if p not in dropped]
            return " ".join(w for w in (wh, subject_text, verb, *particles) if w)
        return f"{wh or words['embedded']['whether']} {self.clause(subject, predicate, obj, **relative, **tense)}"

    def age_question(self, subject: str, *, listener: str | None = None, robot: str = "leolani",
                     proper: Test = _never) -> str:
        """An age asked as a clause: "how old Lucia is", "how old you are"."""
        g = self.grammar.words
        subject_text, verb, _, _ = self._parts(subject, "", NO_OBJECT, listener=listener, robot=robot, proper=proper)
        return f"{next(iter(g['manner_wh']))} {next(iter(g['age_adjectives']))} {subject_text} {verb}"

    def is_attribute(self, predicate: str) -> bool:
        """A predicate that is a noun of its subject ("name", "favourite-colour", "sister")."""
        w = self.grammar.words
        first = predicate.split("-")[0]
        return predicate in w["relational_nouns"] or first in w["attribute_adjectives"] \
            or (first in w["relational_nouns"] and not morphology.can_be_verb(first))

    def _attribute_owner(self, subject: str, listener: str | None, robot: str, proper: Test) -> str:
        """The owner of an attribute: "your", "Leo's", and an owned one's ("your wife's")."""
        if POSSESSIVE in subject:
            return _possessive(self._noun(subject, listener, robot, proper))
        return self._owner(subject, listener, robot, proper)

    def _owner(self, subject: str, listener: str | None, robot: str, proper: Test) -> str:
        """The subject as an owner: "my", "your", "Bram's"."""
        if listener and subject.casefold() == listener.casefold():
            return self._words["listener_possessive"]
        if subject.casefold() == robot.casefold():
            return self._words["robot_possessive"]
        return f"{display_label(subject, proper(subject))}{POSSESSIVE}"

    def _parts(self, subject: str, predicate: str, obj: str, *, negative: bool = False,
               listener: str | None = None, robot: str = "leolani", kind: Test = _never,
               proper: Test = _never, said: str | None = None, past: bool = False,
               mass: Test = _never, perfect: bool = False,
               said_subject: str | None = None, progressive: bool = False) -> tuple[str, str, list[str], str]:
        """The subject, verb group, particles and object of a clause, each as English."""
        w = self._words
        g = self.grammar.words
        if obj and obj.isdigit() and predicate in g["age_predicate"] and "age_units" in w:
            # "you are 12 years old" (not "your age is 12"), as people say an age
            units = w["age_unit_one"] if obj == "1" else w["age_units"]
            subject_text, verb, _, _ = self._parts(subject, "", NO_OBJECT, negative=negative, listener=listener,
                                                   robot=robot, proper=proper, past=past)
            return subject_text, verb, [], f"{obj} {units}"
        if obj and obj != NO_OBJECT and predicate and self.is_attribute(predicate):
            # An attribute noun of its subject: "your favourite colour is green" (not "you
            # favourite colour green"), "your wife's name is Sara", its value as said ("pizza",
            # not "pizzas").
            attribute = f"{self._attribute_owner(subject, listener, robot, proper)} {predicate.replace('-', ' ')}"
            value = said if said and POSSESSIVE not in obj else self._noun(obj, listener, robot, proper)
            return attribute, self._verb(w["be"], 3, False, negative), [], value
        person, is_plural = 3, False
        s = subject.casefold()
        if listener and s == listener.casefold():
            subject_text, person = w["listener_subject"], 2
        elif s == robot.casefold():
            subject_text, person = w["robot_subject"], 1
        elif subject and kind(subject):
            subject_text, is_plural = morphology.plural(display_label(subject, False)), True
        elif said_subject and POSSESSIVE not in subject:
            subject_text = said_subject  # "the CLTL lab", as written
        else:
            subject_text = self._noun(subject, listener, robot, proper)
            # someone's relatives ("your parents live"): the verb agrees with them
            is_plural = POSSESSIVE in subject and morphology.is_plural_noun(subject.split()[-1].casefold())
        verb, *particles = predicate.split("-") if predicate else [w["be"]]
        if perfect and progressive and verb != w["be"] and morphology.inflections(verb, "VBG"):
            # "you have been living in Bergen": the perfect of the progressive its source said
            verb_text = f"{self._perfect(w['be'], person, is_plural, negative)} {morphology.inflections(verb, 'VBG')[0]}"
        elif perfect:
            verb_text = self._perfect(verb, person, is_plural, negative)
        elif progressive and verb != w["be"] and not self._passive(verb) and morphology.inflections(verb, "VBG"):
            verb_text = f"{self._verb(w['be'], person, is_plural, negative)} {morphology.inflections(verb, 'VBG')[0]}"
        elif past:
            verb_text = self._past(verb, person, is_plural, negative)
        else:
            verb_text = self._verb(verb, person, is_plural, negative)
        if obj == NO_OBJECT or not obj or negative and obj in self.grammar.implicit_objects.values():
            object_text = ""  # (what a verb does without an object is denied without one: "does not fly")
        elif listener and obj.casefold() == listener.casefold():
            object_text = w["listener_object"]
        elif obj.casefold() == robot.casefold():
            object_text = w["robot_object"]
        elif said and verb == w["be"] and not particles and not is_plural and said.split()[0] in self._indefinite:
            object_text = said  # "Omar is a teacher", as said
        elif verb == w["be"] and not particles and self._predicate_noun(obj, kind, proper):
            # "cats are pets", "I am a robot"; an adjective stays bare ("the shirt is lovely")
            noun = display_label(obj, False)
            object_text = morphology.plural(noun) if is_plural else morphology.with_article(noun)
        elif said and (said.split()[0] in self._indefinite or said.split()[0].isdigit()
                       or said.split()[0] in self._number_words) and POSSESSIVE not in obj:
            object_text = said  # "a university", "three sisters": an article or a number says it is no name
        elif said and said.split()[0] in self._determiners and not proper(obj) and POSSESSIVE not in obj:
            object_text = said  # as the source said it: "a taxi", "the cello"
        elif said and not proper(obj) and POSSESSIVE not in obj and (not kind(obj) or said != obj.casefold()
                                                                     or mass(obj)):
            object_text = said  # "old stamps", "green tea", "does not eat meat"
        elif kind(obj) and verb != w["be"]:
            object_text = morphology.plural(display_label(obj, False))
        else:
            object_text = self._noun(obj, listener, robot, proper)
        return subject_text, verb_text, particles, object_text

    def _predicate_noun(self, label: str, kind: Test, proper: Test) -> bool:
        """True for a common noun after "be", which takes an article or the plural; not for an
        adjective with its preposition's object ("good at chess", "proud of her son")."""
        if proper(label) or POSSESSIVE in label:
            return False
        words = label.replace("-", " ").lower().split()
        if len(words) > 2 and morphology.is_adjective(words[0]) and words[1] in self.grammar.words["prepositions"]:
            return False
        head = words[-1] if words else ""
        return kind(label) or (morphology.is_known(head) and morphology.can_be_noun(head)
                               and not morphology.is_adjective(head))

    def _noun(self, label: str, listener: str | None, robot: str, proper: Test) -> str:
        """A label as a noun phrase: "Bram", "the Netherlands", and owners relative to the listener."""
        owner, mark, owned = label.rpartition(POSSESSIVE + " ")
        words = label.split()
        if not mark and len(words) > 1 and (words[0] in self._number_words or words[0].isdigit()) \
                and words[0] not in ("1", self._number_words_first):
            # a number of them ("two kid" as the brain keeps it): the head in the plural
            return " ".join(words[:-1] + [morphology.plural(words[-1])])
        if not mark:
            return display_label(label, proper(label))
        if listener and owner.casefold() == listener.casefold():
            return f"{self._words['listener_possessive']} {owned.lower()}"
        if owner.casefold() == robot.casefold():
            return f"{self._words['robot_possessive']} {owned.lower()}"
        return f"{display_label(owner, True)}{POSSESSIVE} {owned.lower()}"

    @property
    def _indefinite(self) -> frozenset[str]:
        return frozenset(self.grammar.words.get("indefinite_articles", ()))

    @property
    def _determiners(self) -> frozenset[str]:
        return frozenset(self.grammar.words["determiners"])

    @property
    def _number_words(self) -> frozenset[str]:
        return frozenset(self.grammar.dialogue_words.get("calendar", {}).get("numbers", "").split())

    @property
    def _number_words_first(self) -> str:
        """The number word for one ("one kid" stays singular)."""
        numbers = self.grammar.dialogue_words.get("calendar", {}).get("numbers", "").split()
        return numbers[0] if numbers else ""

    def _perfect(self, verb: str, person: int, is_plural: bool, negative: bool) -> str:
        """The present perfect: "have been", "has not visited"."""
        w = self._words
        have = w["have_third"] if person == 3 and not is_plural else w["have"]
        forms = morphology.inflections(verb, "VBN")
        participle = forms[0] if forms else verb
        return f"{have} {w['negation']} {participle}" if negative else f"{have} {participle}"

    def _passive(self, verb: str) -> bool:
        """A participle kept as the predicate's verb ("born"): said with "be" ("was born")."""
        return verb != self._words["be"] and morphology.is_participle(verb) and morphology.verb_lemma(verb) != verb

    def _past(self, verb: str, person: int, is_plural: bool, negative: bool) -> str:
        """The verb in the past: "grew", "did not eat", "was", "were not", "was born"."""
        w = self._words
        negation = f" {w['negation']}" if negative else ""
        if self._passive(verb):
            return f"{self._past(w['be'], person, is_plural, negative)} {verb}"
        if verb == w["be"]:
            return (w["be_past_singular"] if person in (1, 3) and not is_plural else w["be_past_plural"]) + negation
        if negative:
            return f"{w['did']}{negation} {verb}"
        forms = morphology.inflections(verb, "VBD")
        return forms[0] if forms else verb

    def _verb(self, verb: str, person: int, is_plural: bool, negative: bool) -> str:
        w = self._words
        negation = f" {w['negation']}" if negative else ""
        if self._passive(verb):
            return f"{self._verb(w['be'], person, is_plural, negative)} {verb}"  # "is born"
        if verb == w["be"]:
            form = w["be_first"] if person == 1 else w["be_plural"] if person == 2 or is_plural else w["be_third"]
            return form + negation
        third = person == 3 and not is_plural
        if negative:
            return f"{morphology.third_person(w['do']) if third else w['do']}{negation} {verb}"
        return morphology.third_person(verb) if third else verb
