"""Surface realisation: English clauses, noun phrases and questions from brain labels."""

from __future__ import annotations

from leolani_cli.language import morphology as morph
from leolani_cli.language.grammar import Grammar

_LOWER = {"the", "of", "and", "a", "an", "in", "on", "de", "van", "der"}
_SENTIMENT_VERBS = ("like", "love", "hate", "enjoy", "prefer", "dislike", "adore")
_PLACE_PREDICATES = ("be-from", "live-in", "work-at", "work-in", "born-in", "be-in", "be-at", "come-from", "go-to")


def _clean(label: str) -> str:
    return " ".join(str(label).split())


class Surface:
    """Builds English relative to one speaker (the speaker is "you", the robot "I")."""

    def __init__(self, grammar: Grammar, speaker: str, robot: str = "leolani",
                 genders: dict[str, str] | None = None) -> None:
        self.g = grammar
        self.speaker = speaker.lower()
        self.robot = robot.lower()
        self.genders = {k.lower(): v for k, v in (genders or {}).items()}

    # -- names and noun phrases ---------------------------------------------------------------
    @staticmethod
    def name(label: str) -> str:
        """A name as written: "the-netherlands" -> "the Netherlands", "new york" -> "New York"."""
        words = label.replace("-", " ").split()
        out = []
        for i, word in enumerate(words):
            out.append(word if (word in _LOWER and i > 0) or word == "the" else word[:1].upper() + word[1:])
        return " ".join(out)

    @staticmethod
    def join(items: list[str]) -> str:
        """"a", "a and b", "a, b and c"."""
        if len(items) <= 1:
            return "".join(items)
        return ", ".join(items[:-1]) + " and " + items[-1]

    def _is_name(self, label: str) -> bool:
        words = label.replace("-", " ").split()
        return bool(words) and any(not morph.is_known(w) for w in words if w not in _LOWER)

    def _mass(self, label: str) -> bool:
        words = label.replace("-", " ").split()
        mass = self.g.words.get("mass_nouns", frozenset())
        return label in mass or (bool(words) and (words[-1] in mass or words[-1].endswith("ing")))

    def _split_owner(self, label: str) -> tuple[str | None, str]:
        if "'s " in label:
            owner, _, rest = label.rpartition("'s ")
            return owner, rest
        return None, label

    def possessive(self, entity: str) -> str:
        """"your", "my", "Bram's"."""
        entity = entity.lower()
        if entity == self.speaker:
            return "your"
        if entity == self.robot:
            return "my"
        owner, rest = self._split_owner(entity)
        return f"{self.noun_phrase(entity)}'s"

    def person(self, entity: str, role: str = "subject", capital: bool = False) -> str:
        """The speaker as "you", the robot as "I"/"me", anyone else by name."""
        entity = entity.lower()
        if entity == self.speaker:
            text = "you"
        elif entity == self.robot:
            text = "I" if role == "subject" else "me"
        else:
            text = self.noun_phrase(entity)
        return text[:1].upper() + text[1:] if capital else text

    def noun_phrase(self, label: str, article: bool = False, plural: bool = False) -> str:
        """A label as a noun phrase: names capitalised, owners relative to the speaker."""
        label = _clean(label).lower()
        if not label:
            return "something"
        owner, rest = self._split_owner(label)
        if owner is not None:
            return f"{self.possessive(owner)} {rest.replace('-', ' ')}".strip()
        if label in (self.speaker, self.robot):
            return self.person(label, "object")
        if self._is_name(label):
            return self.name(label)
        text = label.replace("-", " ")
        if plural and not self._mass(label):
            return morph.plural(text)
        if article and not text.startswith(("the ", "a ", "an ", "this ", "that ", "my ", "your ")) and not self._mass(label):
            return morph.with_article(text)
        return text

    # -- clauses ------------------------------------------------------------------------------
    def _grammatical_person(self, subject: str, plural: bool) -> str:
        if subject == self.robot:
            return "1sg"
        if subject == self.speaker:
            return "2"
        return "pl" if plural else "3sg"

    def _verb(self, lemma: str, person: str, polarity: int, certainty: float, tense: str) -> str:
        negative = polarity < 0
        hedge = "probably " if 0.5 < certainty < 0.9 else ""
        if certainty <= 0.5:
            return f"may {'not ' if negative else ''}{lemma}"
        if lemma == "be":
            if tense == "past":
                form = "was" if person in ("1sg", "3sg") else "were"
            else:
                form = {"1sg": "am", "2": "are", "3sg": "is", "pl": "are"}[person]
            return f"{form} {hedge}{'not ' if negative else ''}".rstrip()
        if negative:
            aux = "did" if tense == "past" else ("does" if person == "3sg" else "do")
            return f"{hedge}{aux} not {lemma}"
        if tense == "past":
            forms = morph.inflections(lemma, "VBD")
            return hedge + (forms[0] if forms else lemma + "ed")
        return hedge + (morph.third_person(lemma) if person == "3sg" else lemma)

    def conjugate(self, lemma: str, subject: str) -> str:
        """The present-tense verb agreeing with a subject relative to the speaker ("you think", "Lenka thinks")."""
        person = self._grammatical_person(subject.lower(), False)
        return self._verb(lemma, person, 1, 1.0, "present")

    def _attribute(self, predicate: str) -> bool:
        words = predicate.split("-")
        w = self.g.words
        return (words[0] in w["attribute_adjectives"] or predicate in w["relational_nouns"]
                or not morph.can_be_verb(words[0]))

    def _verb_and_particle(self, predicate: str) -> tuple[str, str]:
        spelled = self.g.predicates_out.get(predicate)
        if spelled:
            verb, _, particle = spelled.partition(" ")
            return verb, particle
        verb, _, particle = predicate.partition("-")
        return verb, particle.replace("-", " ")

    def subject_phrase(self, subject: str) -> tuple[str, bool]:
        """The subject and whether it is plural; a bare common noun is generic ("Rabbits bite")."""
        subject = _clean(subject).lower() or "someone"
        if subject in (self.speaker, self.robot):
            return self.person(subject, "subject"), subject == self.speaker
        if " and " in subject:
            parts = [self.person(p.strip()) for p in subject.split(" and ")]
            return self.join(parts), True
        owner, rest = self._split_owner(subject)
        if owner is None and not self._is_name(subject) and not self._mass(subject) and \
                not subject.startswith(("the ", "the-", "this", "that")) and not morph.is_plural_noun(subject.split()[-1]):
            return self.noun_phrase(subject, plural=True), True
        plural = morph.is_plural_noun(subject.replace("-", " ").split()[-1]) if subject else False
        return self.noun_phrase(subject), plural

    def clause(self, subject: str, predicate: str, obj: str, polarity: int = 1, certainty: float = 1.0,
               tense: str = "present", speaker_relative: bool = True) -> str:
        """A claim as a clause: "Bram likes rabbits", "you are from Serbia", "I saw a cat"."""
        subject, obj, predicate = _clean(subject) or "someone", _clean(obj), _clean(predicate) or "be"
        if self._attribute(predicate) and predicate not in self.g.predicates_out:
            owner = self.possessive(subject)
            attribute = predicate.replace("-", " ")
            verb = self._verb("be", "3sg", polarity, certainty, tense)
            return f"{owner} {attribute} {verb} {self.noun_phrase(obj) if obj != '?' else ''}".strip()
        subject_text, plural = self.subject_phrase(subject)
        person = self._grammatical_person(subject.lower(), plural)
        verb, particle = self._verb_and_particle(predicate)
        if verb == "born":
            verb, particle = "be", ("born " + particle).strip()
        if particle.startswith("born"):
            tense = "past"
        if tense == "present" and not obj and verb != "be" and self._is_name(subject) or (
                tense == "present" and not obj and subject.lower() in (self.speaker, self.robot) and verb != "be"):
            tense = "progressive"  # "Bram is laughing": an activity now, not a habit
        if tense == "progressive":
            be = self._verb("be", person, polarity, certainty, "present")
            words = [subject_text, be, morph.gerund(morph.verb_lemma(verb)), particle]
            return " ".join(w for w in words if w)
        verb_text = self._verb(morph.verb_lemma(verb) if verb != "be" else "be", person, polarity, certainty, tense)
        words = [subject_text, verb_text, particle, self.object_phrase(predicate, obj, plural)]
        return " ".join(w for w in words if w)

    def object_phrase(self, predicate: str, obj: str, subject_plural: bool) -> str:
        """The object with the article or number English wants for the verb."""
        if not obj or obj == "?":
            return ""
        obj = obj.lower()
        if obj in (self.speaker, self.robot):
            return self.person(obj, "object")
        if predicate in _SENTIMENT_VERBS:
            return self.noun_phrase(obj, plural=True)
        if predicate == "be":
            if morph.is_adjective(obj) and not morph.can_be_noun(obj):
                return obj
            return self.noun_phrase(obj, plural=True) if subject_plural else self.noun_phrase(obj, article=True)
        if predicate in ("see", "have", "own", "meet", "find"):
            return self.noun_phrase(obj, article=True)
        return self.noun_phrase(obj)

    def denial(self, subject: str, predicate: str, obj: str) -> str:
        """The short denial "he is not" / "Bram does not"."""
        gender = self.genders.get(subject.lower())
        pronoun = None if subject.lower() in (self.speaker, self.robot) else {"male": "he", "female": "she"}.get(gender or "")
        subject_text, plural = self.subject_phrase(subject)
        person = self._grammatical_person(subject.lower(), plural)
        verb, _ = self._verb_and_particle(predicate)
        progressive = not obj and verb != "be" and (self._is_name(subject) or subject.lower() in (self.speaker, self.robot))
        if verb == "be" or self._attribute(predicate) or progressive:
            aux = {"1sg": "am", "2": "are", "3sg": "is", "pl": "are"}[person]
        else:
            aux = "does" if person == "3sg" else "do"
        return f"{pronoun or subject_text} {aux} not"

    def embedded_question(self, subject: str, predicate: str, obj: str, wh: str | None = None) -> str:
        """"where Bram is from", "what you like", "who lives in Paris"."""
        subject, predicate, obj = _clean(subject) or "someone", _clean(predicate) or "be", _clean(obj)
        if subject == "?":
            wh = wh or "who"
            verb, particle = self._verb_and_particle(predicate)
            verb_text = self._verb(morph.verb_lemma(verb) if verb != "be" else "be", "3sg", 1, 1.0, "present")
            return " ".join(w for w in (wh, verb_text, particle, self.object_phrase(predicate, obj, False)) if w)
        if not wh:
            wh = "where" if predicate in _PLACE_PREDICATES else ("who" if predicate in ("know", "meet") else "what")
        if self._attribute(predicate) and predicate not in self.g.predicates_out:
            return f"{wh} {self.possessive(subject)} {predicate.replace('-', ' ')} is"
        subject_text, plural = self.subject_phrase(subject)
        person = self._grammatical_person(subject.lower(), plural)
        verb, particle = self._verb_and_particle(predicate)
        if wh == "where" and particle in ("in", "at", "to"):
            particle = ""
        verb_text = self._verb(morph.verb_lemma(verb) if verb != "be" else "be", person, 1, 1.0, "present")
        return " ".join(w for w in (wh, subject_text, verb_text, particle) if w)

    def gap_question(self, entity: str, predicate: str, role: str) -> str | None:
        """A question for what the brain does not know ("Where are you from?")."""
        questions = self.g.gap_questions.get(predicate)
        if not questions or role not in questions:
            return None
        subject_text, plural = self.subject_phrase(entity)
        person = self._grammatical_person(entity.lower(), plural)
        be = {"1sg": "am", "2": "are", "3sg": "is", "pl": "are"}[person]
        be_past = "was" if person in ("1sg", "3sg") else "were"
        do = "does" if person == "3sg" else "do"
        text = questions[role].format(subject=subject_text, be=be, be_past=be_past, do=do,
                                      possessive=self.possessive(entity), object=self.noun_phrase(entity))
        return text[:1].upper() + text[1:]
