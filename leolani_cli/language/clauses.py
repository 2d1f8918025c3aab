"""The clause grammar: subject, verb group and complement, in declarative order.

Questions are brought into declarative order by `understanding` and parsed here with the asked
slot as the placeholder ``?``. The rules read their word classes from `grammars/en/lexicon.toml`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from leolani_cli.language import morphology as morph
from leolani_cli.language.analysis import ASKED, Context
from leolani_cli.language.grammar import Grammar
from leolani_cli.language.numbers import spoken_number
from leolani_cli.language.perspective import Stance
from leolani_cli.language.phrases import NounPhrase, noun_phrase, counted_group
from leolani_cli.language.questions import embedded_wh
from leolani_cli.language.syntax import Mode, RawTriple
from leolani_cli.language.tokens import POSSESSIVE


def _owner(owner: str) -> NounPhrase:
    """The owner of an attribute as a phrase: "koa-sister" (of "my sister's name") stays an owner
    chain, so its label is "koa's sister" as when the sister is named herself."""
    return NounPhrase([], owner=owner) if "-" in owner else NounPhrase([owner])


@dataclass
class _VerbGroup:
    lemma: str
    copular: bool
    passive: bool
    end: int  # index after the verb group
    past: bool


class ClauseParser:
    """Parses one clause into raw triples, collecting perspective cues into a `Stance`."""

    def __init__(self, grammar: Grammar, context: Context, stance: Stance, written_names: frozenset[str] = frozenset()) -> None:
        self.g = grammar
        self.w = grammar.words
        self.context = context
        self.stance = stance
        # words written with a capital where no sentence starts ("My best friend is Leo")
        self.written_names = written_names

    # -- word classes -------------------------------------------------------------------------
    def is_aux(self, word: str) -> bool:
        return word in self.w["auxiliaries"] or word in self.g.modals

    def is_pronoun(self, word: str) -> bool:
        kind = self.g.pronoun_kind(word)
        return kind is not None and kind not in ("demonstrative", "place")

    def is_determiner(self, word: str) -> bool:
        return word in self.w["determiners"] or word in self.w["possessive_determiners"]

    def _noun_like(self, word: str) -> bool:
        return (word == ASKED or self.is_pronoun(word) or morph.can_be_noun(word)
                or morph.is_gerund(word) or word in self.w["relational_nouns"])

    def _plural_subject(self, tokens: list[str]) -> bool:
        if any(t in self.w["conjunctions"] for t in tokens):
            return True
        head = tokens[-1]
        if head in self.w["plural_agreement"]:
            return True
        return morph.is_plural_noun(head)

    # -- subject ------------------------------------------------------------------------------
    def find_verb(self, tokens: list[str]) -> int | None:
        """The index where the verb group starts (the subject is everything before it)."""
        n = len(tokens)
        if n < 2:
            return None
        first, second = tokens[0], tokens[1]
        demonstrative = first in self.g.pronouns.get("demonstrative", ())
        # "her name is Kavya": "her" is a determiner here, not the subject
        determiner = first in self.w["possessive_determiners"] and n > 2 and morph.can_be_noun(second) \
            and not self.is_aux(second) and (self.is_aux(tokens[2]) or tokens[2] == POSSESSIVE)
        if not determiner and (first == ASKED or self.is_pronoun(first)) or (
                demonstrative and (self.is_aux(second) or second in self.w["negations"]
                                   or morph.verb_form(second) in ("third", "past") and morph.can_be_verb(second)
                                   and not morph.can_be_noun(second))):
            return 1
        candidates: list[int] = []
        for k in range(1, n):
            word, previous = tokens[k], tokens[k - 1]
            if self.is_aux(word):
                agreeing = [c for c in candidates if self._agrees(tokens, c)]
                return agreeing[0] if agreeing else k
            if word in self.w["negations"] or word in self.w["fillers"] or word in self.w["either"] \
                    or word in self.g.certainty_adverbs:
                continue
            if (word in self.w["prepositions"] or word in self.w["conjunctions"] or self.is_determiner(word)
                    or word == POSSESSIVE or self.is_pronoun(word) or word in self.w["wh_words"]):
                continue
            if (previous in self.w["conjunctions"] or self.is_determiner(previous) or previous == POSSESSIVE
                    or previous in self.w["attribute_adjectives"] or previous in self.w["prepositions"]
                    or previous in self.w["cardinals"] or previous.isdigit()):
                continue  # ("two kids": a noun after a number)
            if not morph.can_be_verb(word) or not morph.is_known(word):
                continue
            subject = [t for t in tokens[:k] if t not in self.w["fillers"] and t not in self.w["negations"]
                       and t not in self.w["either"] and t not in self.g.certainty_adverbs]
            if not subject or not (self._noun_like(subject[-1]) or self._named_before_verb(tokens, k)):
                continue
            candidates.append(k)
        if not candidates:
            return None
        for k in candidates:
            if self._agrees(tokens, k):
                return k
        return candidates[0]

    def _named_before_verb(self, tokens: list[str], k: int) -> bool:
        """ "Peter works as a baker": a first word that is no noun to the lexicon (a verb, "peter")
        before a verb agreeing with one person ("works", "lived") is a name, for no verb is
        followed by a finite verb of its own."""
        first = tokens[0]
        return k == 1 and first.isalpha() and morph.verb_form(tokens[1]) in ("third", "past") \
            and not (self.is_aux(first) or self.is_determiner(first) or first in self.w["prepositions"]
                     or first in self.w["conjunctions"] or first in self.w["wh_words"] or first in self.w["negations"]
                     or first in self.w["fillers"] or self.g.pronoun_kind(first) is not None)

    def _agrees(self, tokens: list[str], k: int) -> bool:
        subject = [t for t in tokens[:k] if t not in self.w["fillers"] and t not in self.w["negations"]]
        form = morph.verb_form(tokens[k])
        plural = self._plural_subject(subject)
        return form == "past" or (form == "third" and not plural) or (form == "base" and plural)

    def copular_subject_end(self, tokens: list[str]) -> int | None:
        """After a fronted copula: where the subject ends, or None when the rest is all subject."""
        for k in range(1, len(tokens)):
            word = tokens[k]
            if tokens[k - 1] == POSSESSIVE:
                continue
            if word in self.w["of_prepositions"] and tokens[k - 1] in self.w["relational_nouns"]:
                continue  # "the name of Anjali's sister": one noun phrase
            if (word in self.w["prepositions"] or morph.is_gerund(word) or word in self.w["keep_forms"]
                    or (morph.is_participle(word) and not morph.is_adjective(word))):
                return k
        return None

    # -- verb group ---------------------------------------------------------------------------
    def _next_content(self, tokens: list[str], i: int) -> int:
        while i < len(tokens) and (tokens[i] in self.w["negations"] or tokens[i] in self.w["fillers"]
                                   or tokens[i] in self.g.certainty_adverbs):
            i += 1
        return i

    def verb_group(self, tokens: list[str]) -> _VerbGroup | None:
        i, past, copula = 0, False, False
        n = len(tokens)
        while i < n:
            word = tokens[i]
            if word in self.g.modals:
                cue, certainty = self.g.modals[word]
                self.stance.doubt(certainty, cue)
                i += 1
            elif tokens[i:i + len(self.g.phrases["negation"])] == self.g.phrases["negation"]:  # "no longer"
                self.stance.negate()
                i += len(self.g.phrases["negation"])
            elif word in self.w["negations"]:
                self.stance.negate()
                i += 1
            elif word in self.g.certainty_adverbs:
                self.stance.doubt(self.g.certainty_adverbs[word], word)
                i += 1
            elif word in self.w["fillers"]:
                i += 1
            elif word in self.w["either"]:
                self.stance.doubt(0.5, "either")
                i += 1
            elif word in self.w["do_support"]:
                j = self._next_content(tokens, i + 1)
                if j < n and morph.can_be_verb(tokens[j]) and morph.verb_lemma(tokens[j]) == tokens[j]:
                    past = past or word in self.w["past_auxiliaries"]
                    i += 1
                else:
                    return _VerbGroup("do", False, False, i + 1, word in self.w["past_auxiliaries"])
            elif word in self.w["perfect"]:
                j = self._next_content(tokens, i + 1)
                if j < n and tokens[j] in self.w["infinitive_markers"] and j + 1 < n and morph.can_be_verb(tokens[j + 1]):
                    self._semi_modal(word)
                    i = j + 1
                elif j < n and morph.is_participle(tokens[j]):
                    past = True
                    i += 1
                elif j < n and tokens[j:j + len(self.g.phrases["obligation"])] == self.g.phrases["obligation"]:
                    self._semi_modal(tokens[j])  # "have got to": a must
                    i = j + len(self.g.phrases["obligation"])
                elif j < n and tokens[j] in self.w["possession_participles"]:
                    return _VerbGroup("have", False, False, j + 1, False)  # "I've got two sisters": have
                else:
                    return _VerbGroup("have", False, False, i + 1, word in self.w["past_auxiliaries"])
            elif word in self.w["copulas"]:
                copula = True
                past = past or word in self.w["past_auxiliaries"]
                i += 1
            elif copula:
                if tokens[i:i + 2] == self.g.phrases["future"] and i + 2 < n and morph.can_be_verb(tokens[i + 2]) \
                        and morph.verb_form(tokens[i + 2]) == "base" and not self.is_determiner(tokens[i + 2]) \
                        and tokens[i + 2] not in self.g.verb_classes["bare_place_nouns"] and morph.is_known(tokens[i + 2]) \
                        and "NOUN" not in morph.lemmas(tokens[i + 2]):
                    self.stance.doubt(1.0)
                    i += 2
                    copula = False
                    continue
                if morph.is_gerund(word):
                    return self._main(tokens, i, past)
                if word in self.w["keep_forms"]:
                    return _VerbGroup(word, False, True, i + 1, past)
                feeling = i + 1 < n and f"{word}-{tokens[i + 1]}" in self.g.sentiment  # "interested in": a feeling
                if morph.is_participle(word) and word not in self.g.emotions and word not in self.g.certainty_adjectives \
                        and not feeling:
                    return _VerbGroup(morph.verb_lemma(word), False, True, i + 1, past)
                return _VerbGroup("be", True, False, i, past)
            else:
                return self._main(tokens, i, past)
        if copula:
            return _VerbGroup("be", True, False, n, past)
        return None

    def _binding_subject(self, subjects: list[NounPhrase]) -> str | None:
        """The one person a clause is about, whom a "his" or "her" after its verb stands for first:
        a name (a bare singular word: "Tom feeds his cat"), a pronoun resolved to one, or a
        relative ("my brother washes his car"); None for anything else ("the company pays her")."""
        if len(subjects) != 1:
            return None
        subject = subjects[0]
        if subject.owner and subject.words and self.g.pronoun_kind(subject.owner) is None and self._a_person(subject):
            return f"{subject.owner.replace('-', POSSESSIVE + ' ')}{POSSESSIVE} {' '.join(subject.words)}"
        if subject.owner or len(subject.words) != 1:
            return None
        word = subject.words[0]
        if subject.person or word in self.written_names or word in self.context.recent_people:
            return word
        bare = word.isalpha() and not self.is_pronoun(word) and not self.is_determiner(word) \
            and word not in self.w["indefinite_pronouns"] and not morph.is_plural_noun(word)
        return word if bare else None

    def _semi_modal(self, word: str) -> None:
        cue = self.g.modal_verbs.get(word)
        if cue:
            certainty = self.g.modals.get(cue, (cue, 1.0))[1]
            self.stance.doubt(certainty, cue)

    def _main(self, tokens: list[str], i: int, past: bool) -> _VerbGroup:
        word = tokens[i]
        if word in self.w["keep_forms"]:
            return _VerbGroup(word, False, False, i + 1, past)
        lemma = morph.verb_lemma(word)
        past = past or morph.verb_form(word) == "past" and word != lemma
        # "I want to go home": the wanting is a cue, going is the content
        if lemma in self.g.modal_verbs and i + 2 < len(tokens) and tokens[i + 1] in self.w["infinitive_markers"] \
                and morph.can_be_verb(tokens[i + 2]) and not self.is_determiner(tokens[i + 2]):
            self._semi_modal(lemma)
            inner = self.verb_group(tokens[i + 2:])
            if inner is not None:
                inner.end += i + 2
                inner.past = inner.past or past
                return inner
        return _VerbGroup(lemma, False, False, i + 1, past)

    # -- clauses ------------------------------------------------------------------------------
    def parse(self, tokens: list[str], mode: Mode = Mode.STATEMENT, place_wh: bool = False) -> list[RawTriple] | None:
        """Parses a declarative-order clause; None when it has no verb."""
        tokens = self._without_fronted_time(tokens)
        k = self.find_verb(tokens)
        if k is None:
            if tokens and tokens[-1] in self.w["copulas"]:
                k = len(tokens) - 1
            else:
                return None
        while k > 1 and (tokens[k - 1] in self.w["negations"] or tokens[k - 1] in self.w["fillers"]
                         or tokens[k - 1] in self.w["either"] or tokens[k - 1] in self.g.certainty_adverbs):
            k -= 1  # "bram never eats": the adverbs belong to the verb group
        subject_tokens, rest = tokens[:k], tokens[k:]
        group = self.verb_group(rest)
        if group is None:
            return None
        complement = rest[group.end:]
        subjects = self._coordinated(subject_tokens)
        if group.copular:
            return self._copular(subjects, complement, mode)
        named = self._binding_subject(subjects)
        if named is None or named in (self.context.speaker, self.context.robot):
            return self._verbal(subjects, group, complement, mode, place_wh)
        # "Brannock walks his dog": a "his" or "her" after the verb stands first for its subject
        saved = self.context
        self.context = replace(saved, recent_people=tuple(p for p in saved.recent_people if p != named) + (named,))
        try:
            return self._verbal(subjects, group, complement, mode, place_wh)
        finally:
            self.context = saved

    def _group(self, word: str) -> list[NounPhrase] | None:
        """ "they", "them": the last group of people mentioned together; "we", "us": the last group
        the speaker was part of, else the speaker (what one says of "us" holds of oneself: "We
        have two cats")."""
        if self.g.pronoun_kind(word) != "plural":
            return None
        first_person = word in self.w["first_person_plural"]
        for group in reversed(self.context.recent_groups):
            if (self.context.speaker in group) == first_person:
                return [NounPhrase([m], person=True, resolved=m) for m in group]
        if first_person and self.context.speaker:
            return [NounPhrase([self.context.speaker], person=True, resolved=self.context.speaker)]
        counted = counted_group(self.context) if not first_person else None
        if counted:  # "We have two daughters. They live in Rome.": the counted relatives
            return [NounPhrase([counted], person=True, resolved=counted)]
        return None

    def _coordinated(self, tokens: list[str]) -> list[NounPhrase]:
        tokens = [t for t in tokens if t not in self.w["fillers"] and t not in self.w["either"]]
        if len(tokens) == 1 and (group := self._group(tokens[0])):
            return group
        parts: list[list[str]] = [[]]
        for token in tokens:
            if token in self.w["conjunctions"] and parts[-1]:
                parts.append([])
            else:
                parts[-1].append(token)
        parts = [p for p in parts if p]
        if len(parts) > 1 and all(len(p) <= 3 for p in parts):
            phrases = [noun_phrase(p, self.context, self.g) for p in parts]
            if all(len(p) == 1 and (ph.person or not morph.is_known(p[0])) for p, ph in zip(parts, phrases)):
                self.stance.groups.append(tuple(ph.text() for ph in phrases))  # "Pavel and Radek"
            return phrases
        return [noun_phrase(tokens, self.context, self.g)]

    def _objects(self, tokens: list[str]) -> list[NounPhrase]:
        if len(tokens) == 1 and (group := self._group(tokens[0])):
            return group
        if any(t in self.w["either"] for t in tokens) and any(t in self.w["disjunctions"] for t in tokens):
            self.stance.doubt(0.5, "either")
        if tokens and (morph.is_gerund(tokens[0]) or tokens[0] in self.w["infinitive_markers"]):
            # "gardening and baking cakes": activities joined, each one thing; within one, all of
            # its words ("swimming in the sea")
            cuts = [i for i in range(1, len(tokens) - 1)
                    if tokens[i] in self.w["conjunctions"] and morph.is_gerund(tokens[i + 1])]
            parts = [tokens[a + (a > 0):b] for a, b in zip([0] + cuts, cuts + [len(tokens)])]
            return [noun_phrase(p, self.context, self.g) for p in parts if p]
        return self._coordinated(tokens)

    def _named(self, subjects: list[NounPhrase], complement: list[str]) -> list[RawTriple]:
        """ "X is called Y": Y is X's name; for "my sister is called Pua" also the relation (the
        speaker's sister is Pua, as "Pua is my sister" has it)."""
        name = next(iter(self.w["name_predicate"]))
        triples = []
        for subject in subjects:
            member = self._member(subject)
            for obj in self._objects(complement):
                if member is not None:
                    # "One of them is called Lucia": one of the daughters is Lucia (her name is no
                    # name of all of them, that a second one would contradict)
                    triples.append(RawTriple(_owner(member.owner or ""), self._relation(member.words), obj))
                    continue
                if subject.owner and self._is_attribute(subject):
                    triples.append(RawTriple(_owner(subject.owner), self._relation(subject.words), obj))
                named = _owner(subject.text()) if subject.owner and self._is_attribute(subject) else subject
                triples.append(RawTriple(named, name, obj))
        return triples

    def _member(self, subject: NounPhrase) -> NounPhrase | None:
        """ "one of them" (a counted group of relatives), "one of my daughters": one relative of
        the group, as "my daughter" says it; None for any other phrase."""
        words = subject.words
        if len(words) < 3 or words[0] != "one" or words[1] not in self.w["of_prepositions"]:
            return None
        rest = words[2:]
        if len(rest) == 1 and self.g.pronoun_kind(rest[0]) == "plural" and rest[0] not in self.w["first_person_plural"]:
            group = counted_group(self.context)
            if not group or f"{POSSESSIVE} " not in group:
                return None
            owner, _, noun = group.rpartition(f"{POSSESSIVE} ")
            phrase = NounPhrase(noun.split(), owner=owner)
        else:
            phrase = noun_phrase(rest, self.context, self.g)
        if not phrase.owner or not phrase.words or not morph.is_plural_noun(phrase.words[-1]):
            return None
        member = NounPhrase(phrase.words[:-1] + [morph.singular(phrase.words[-1])], owner=phrase.owner)
        return member if self._is_attribute(member) and self._a_person(member) else None

    def _relative_named(self, subjects: list[NounPhrase], complement: list[str],
                        verb: str) -> list[RawTriple] | None:
        """ "I have a brother called Ren": Ren is my brother, and is called Ren. "I have a cat named
        Luna": I have a cat, and my cat is called Luna (as "My cat is called Luna" says); "a son
        named Kenji and a daughter named Yumi": each of them so."""
        def naming(word: str) -> bool:
            return morph.verb_lemma(word) in self.w["naming_verbs"] and morph.is_participle(word)

        for j, word in enumerate(complement):
            if word in self.w["conjunctions"] and any(map(naming, complement[:j])) and any(map(naming, complement[j + 1:])):
                left = self._relative_named(subjects, complement[:j], verb)
                right = self._relative_named(subjects, complement[j + 1:], verb)
                if left and right:
                    return left + right
                break
        for i, word in enumerate(complement):
            if i and morph.verb_lemma(word) in self.w["naming_verbs"] and morph.is_participle(word) and i + 1 < len(complement):
                noun = [t for t in complement[:i] if t not in self.w["determiners"]]
                if not noun or len(subjects) != 1:
                    return None
                owner = subjects[0].text()
                names = self._objects(complement[i + 1:])
                name = next(iter(self.w["name_predicate"]))
                if len(noun) == 1 and noun[0] in self.w["relational_nouns"]:
                    relative = _owner(f"{owner}-{noun[0]}")
                    return [RawTriple(NounPhrase([owner]), noun[0], obj) for obj in names] + \
                        [RawTriple(relative, name, obj) for obj in names]
                # One thing of a kind, named (a number, a relative or a plural is none of this rule's).
                head = noun[-1]
                if len(noun) > 3 or any(self._is_attribute(NounPhrase([t])) or t.isdigit() for t in noun) \
                        or morph.singular(head) != head or len(names) != 1:
                    return None
                return [RawTriple(subjects[0], verb, NounPhrase(list(noun))),
                        RawTriple(NounPhrase(list(noun), owner=owner), name, names[0])]
        return None

    def _without_time(self, tokens: list[str], mode: Mode, object_asked: bool = False) -> list[str]:
        """ "I visit her every Sunday", "I met Yara and Omar yesterday": a time phrase after the
        object is not part of it (a question keeps a lone time adverb, as the lab's convention has it)."""
        if mode is Mode.STATEMENT and len(tokens) > 1 and tokens[-1] in self.w["time_adverbs"] \
                and tokens[-2] not in self.w["prepositions"]:
            tokens = tokens[:-1]
        # from 0 only when the object is asked: "which city did you visit last summer" has
        # nothing else after its verb, but "I was born in 1987" says the time as the object
        # said so: a duration ("I have been married for ten years") is never the object
        for i in range(0, len(tokens)):
            if i == 0 and not object_asked and not self._duration(tokens, 0):
                continue
            if tokens[i] not in self.w["time_adverbs"] and self.time_phrase(tokens, i) == len(tokens) - i:
                return tokens[:i]
        return tokens

    def _duration(self, tokens: list[str], i: int) -> bool:
        """ "for ten years", "for a week": how long, from ``i``."""
        return i + 2 < len(tokens) and tokens[i] in self.w.get("duration_prepositions", ()) \
            and (tokens[i + 1] in self.w["time_counts"] or tokens[i + 1] in self.w["cardinals"] or tokens[i + 1].isdigit()) \
            and self._time_noun(tokens[i + 2])

    def _time_noun(self, word: str) -> bool:
        # "on Mondays": a plural the morphology does not know (names of days) is still one
        return word in self.w["time_nouns"] or morph.singular(word) in self.w["time_nouns"] \
            or (word.endswith("s") and word[:-1] in self.w["time_nouns"])

    def time_phrase(self, tokens: list[str], i: int) -> int:
        """How many tokens from ``i`` make a time phrase, or 0: a time adverb ("yesterday"), a time
        determiner and noun ("last summer", "every Sunday"), a time preposition and noun ("on
        Monday", "in the morning", "in 2019"), a count, noun and postposition ("two years ago"), a duration ("for ten years")."""
        w, n = self.w, len(tokens)
        word = tokens[i] if i < n else ""
        if word in w["time_adverbs"]:
            return 1
        if word in w["time_determiners"] and i + 1 < n and self._time_noun(tokens[i + 1]):
            return 2
        if word in w["time_prepositions"] and i + 1 < n:
            j = i + 2 if tokens[i + 1] in w["kept_articles"] and i + 2 < n else i + 1
            if self._time_noun(tokens[j]) or (len(tokens[j]) == 4 and tokens[j].isdigit()):
                return j + 1 - i
        if (word in w["time_counts"] or word.isdigit()) and i + 2 < n and self._time_noun(tokens[i + 1]) \
                and tokens[i + 2] in w["time_postpositions"]:
            return 3
        if self._duration(tokens, i):
            return 3  # "for ten years": how long
        return 0

    def _without_fronted_time(self, tokens: list[str]) -> list[str]:
        """ "Last summer I visited Kyoto", "Yesterday Ama met Kofi": a time phrase before the
        subject says when; the clause is what follows it (when that still has a verb)."""
        size = self.time_phrase(tokens, 0)
        while size and len(tokens) - size >= 2 and self.find_verb(tokens[size:]) is not None:
            tokens = tokens[size:]
            size = self.time_phrase(tokens, 0)
        return tokens

    def _asked_holder(self, subjects: list[NounPhrase], mode: Mode) -> None:
        """ "Is Sven sure that P?", "Does Sven think that P?": a yes/no question about one
        person's perspective on P asks for that person's mention of it (her own, "are you sure",
        is her belief, not a mention)."""
        if mode is Mode.YES_NO and len(subjects) == 1 and subjects[0].text() \
                and subjects[0].text() != self.context.robot:
            self.stance.holder = subjects[0].text()

    def _feel(self, lemma: str) -> None:
        if lemma in self.g.sentiment:
            self.stance.feel(self.g.sentiment[lemma])

    def _is_attribute(self, phrase: NounPhrase) -> bool:
        words = phrase.words
        if not words:
            return False
        return words[0] in self.w["attribute_adjectives"] or words[-1] in self.w["relational_nouns"] \
            or "-".join(words) in self.w["relational_nouns"] or morph.singular(words[-1]) in self.w["relational_nouns"]

    def _relation(self, words: list[str]) -> str:
        """The relation a relational noun names, singular ("my children's names": name)."""
        return "-".join(words[:-1] + [morph.singular(words[-1]) if words[-1] not in self.w["relational_nouns"] else words[-1]])

    def _emotion(self, subjects: list[NounPhrase], word: str) -> list[RawTriple]:
        """ "I am happy", "Piek is angry": an emotion of a person, not a claim about a thing."""
        self.stance.emotion = self.g.emotions[word]
        predicate = next(iter(self.w["emotion_predicate"]))
        return [RawTriple(s, predicate, NounPhrase([self.g.emotions[word].lower()])) for s in subjects]

    def _feeling(self, subjects: list[NounPhrase], complement: list[str], mode: Mode) -> list[RawTriple] | None:
        """ "Yusuf is afraid of wasps", "Who is fond of jazz?": an adjective and its preposition
        whose joined form has a sentiment in the lexicon are one predicate (be-afraid-of), a
        feeling towards the object; an emotion adjective ("afraid") also gives the emotion."""
        if len(complement) < 2 or complement[1] not in self.w["prepositions"]:
            return None
        feeling = f"{complement[0]}-{complement[1]}"
        if feeling not in self.g.sentiment:
            return None
        self.stance.feel(self.g.sentiment[feeling])
        if complement[0] in self.g.emotions and mode is Mode.STATEMENT:
            self.stance.emotion = self.g.emotions[complement[0]]
        rest = complement[2:]
        objects = self._objects(rest) if rest else [NounPhrase([ASKED] if mode is not Mode.STATEMENT else [])]
        return [RawTriple(s, f"be-{feeling}", o) for s in subjects for o in objects]

    def _copular(self, subjects: list[NounPhrase], complement: list[str], mode: Mode) -> list[RawTriple] | None:
        complement = [t for t in complement if t not in self.w["fillers"]]
        if len(complement) > 3 and self._duration(complement, len(complement) - 3):
            complement = complement[:-3]  # "a nurse for two years": how long she has been one
        feeling = self._feeling(subjects, complement, mode)
        if feeling is not None:
            return feeling
        group = subjects[0].owner or "" if len(subjects) == 1 and subjects[0].words else ""
        if mode is Mode.STATEMENT and complement and f"{POSSESSIVE} " in group and morph.is_plural_noun(group.split()[-1]) \
                and morph.singular(subjects[0].words[-1]) in self.w["name_predicate"]:
            # "Their names are Lucia and Sofia" of "Noa's daughters": they are called so, as
            # "My daughters are called Lucia and Sofia" says
            owner, _, noun = group.rpartition(f"{POSSESSIVE} ")
            return self._named([NounPhrase(noun.split(), owner=owner)], complement)
        rest = [t for t in complement[1:] if t not in self.w["time_adverbs"]]
        if mode is Mode.STATEMENT and complement and complement[0] in self.g.emotions and not rest:
            return self._emotion(subjects, complement[0])
        if complement and (complement[0] in self.g.emotions or complement[0] in self.g.certainty_adjectives) \
                and len(complement) > 1 and complement[1] not in self.w["prepositions"]:
            word = complement[0]
            if word in self.g.emotions:
                self.stance.emotion = self.g.emotions[word]
            elif self.stance.polarity < 0 and self.g.certainty_adjectives[word] >= 1.0:
                self.stance.undo_negation()  # "I am not sure that P": a hedge, P is not denied
                self.stance.doubt(0.5, "not-sure")
            else:
                self.stance.doubt(self.g.certainty_adjectives[word], word)
            complementisers = self.w["complementisers"] | self.w["embedding_complementisers"]
            inner = complement[2:] if complement[1] in complementisers else complement[1:]
            while len(inner) > 1 and inner[0] in self.g.certainty_adverbs:  # "not sure, maybe Yuki …"
                self.stance.doubt(self.g.certainty_adverbs[inner[0]], inner[0])
                inner = inner[1:]
            embedded = self.parse(inner, mode)
            if embedded:
                self._asked_holder(subjects, mode)
                return embedded
        number = spoken_number(complement, self.g.number_words)
        years, said = (str(number[0]), number[1]) if number else (None, 0)
        pointed = any(s.words and self.g.pronoun_kind(s.words[0]) in ("demonstrative", "thing") for s in subjects)
        if mode in (Mode.STATEMENT, Mode.YES_NO) and years is not None and (
                len(complement) == said and (complement[0].isdigit() or not pointed)  # ("Ivan is ten", not "this is one")
                or " ".join(complement[said:]) in self.w["age_units"]):
            age = next(iter(self.w["age_predicate"]))  # "My grandmother is 90", "she is five years old"
            return [RawTriple(s, age, NounPhrase([years])) for s in subjects]
        predicate = "be"
        if complement and complement[0] in self.w["prepositions"]:
            predicate, complement = f"be-{complement[0]}", complement[1:]
        for word in complement:
            self._feel(word)
        # "My sister is a nurse": an indefinite article says what the relative is, not who.
        described = bool(complement) and (complement[0] in self.w.get("indefinite_articles", ())
                                          or mode is Mode.STATEMENT and len(complement) == 1 and complement[0].isalpha()
                                          and self._describes(complement[0]))
        objects = self._objects(complement) if complement else [NounPhrase([ASKED] if mode is not Mode.STATEMENT else [])]
        triples = []
        for subject in subjects:
            for obj in objects:
                triples.append(self._copular_triple(subject, predicate, obj, mode, described))
        return triples

    def _describes(self, word: str) -> bool:
        """ "My boyfriend is German", "my sister is tall": an adjective, or a noun first meaning a
        kind of person, says what the relative is, not who (as "my sister is Pua" says)."""
        from leolani_cli.lexicon.kinds import noun_is_a

        if word in self.written_names and not morph.is_adjective(word) \
                and not any(noun_is_a(word, kind, first_sense=True) for kind in self.w.get("described_by_name", ())):
            return False  # "my best friend is Leo": a name ("leo" is a kind of person, too), not "German"
        return morph.is_adjective(word) or noun_is_a(word, "person", first_sense=True)

    def _a_person(self, phrase: NounPhrase) -> bool:
        """Whether a relational noun names a person ("sister", "boss"; not "hobby", "name"):
        WordNet files its head under person."""
        from leolani_cli.lexicon.kinds import noun_is_a

        return bool(phrase.words) and noun_is_a(morph.singular(phrase.words[-1]), "person")

    def _copular_triple(self, subject: NounPhrase, predicate: str, obj: NounPhrase, mode: Mode,
                        described: bool = False) -> RawTriple:
        if predicate != "be":
            return RawTriple(subject, predicate, obj)
        if mode is Mode.YES_NO:
            if obj.owner and not subject.owner and not obj.possessed_pronoun:
                return RawTriple(obj, "be", subject)
            return RawTriple(subject, "be", obj)
        if mode is Mode.WH_PLACE:
            return RawTriple(subject, "be", obj)
        # "my best friend is john": lenka best-friend john; "my sister is a nurse": the sister is
        if subject.owner and self._is_attribute(subject) and described and self._a_person(subject) \
                and self._relation(subject.words) not in self.w["name_predicate"]:
            return RawTriple(subject, "be", obj)  # (a name, "Its name is Snowy", is no description)
        if subject.owner and self._is_attribute(subject):
            for word in subject.words:
                self._feel(word)
            return RawTriple(_owner(subject.owner), self._relation(subject.words), obj)
        if obj.possessed_pronoun:
            return RawTriple(NounPhrase([obj.owner or ""]), "own", subject)
        if obj.owner and not subject.owner:
            if self._is_attribute(obj):
                return RawTriple(NounPhrase([obj.owner]), "-".join(obj.words), subject)
            demonstrative = subject.words and subject.words[0] in self.g.pronouns.get("demonstrative", ())
            owned = NounPhrase(list(obj.words)) if demonstrative and len(subject.words) == 1 else subject
            return RawTriple(NounPhrase([obj.owner]), "own", owned)
        # "that is a lovely shirt": the shirt is lovely
        if (len(subject.words) == 1 and subject.words[0] in self.g.pronouns.get("demonstrative", ())
                and len(obj.words) == 2 and self.g.sentiment.get(obj.words[0], 0) != 0):
            return RawTriple(NounPhrase([obj.words[1]]), "be", NounPhrase([obj.words[0]]))
        return RawTriple(subject, "be", obj)

    def _verbal(self, subjects: list[NounPhrase], group: _VerbGroup, complement: list[str], mode: Mode,
                place_wh: bool) -> list[RawTriple] | None:
        lemma = group.lemma
        self._feel(lemma)
        complement = [t for t in complement if t not in self.w["fillers"]]
        if lemma in self.w["emotion_predicate"] and len(complement) == 1 and complement[0] in self.g.emotions:
            return self._emotion(subjects, complement[0])  # "I feel disgusted"
        # "I'd love to tell you that P", "I have to say that P": the telling is the speaker's own
        if (len(complement) > 2 and complement[0] in self.w["infinitive_markers"]
                and morph.verb_lemma(complement[1]) in self.g.saying):
            inner = complement[3:] if self.g.pronoun_kind(complement[2]) else complement[2:]
            embedded = self._embedded(inner, mode)
            if embedded:  # a polite frame ("I would love to"): neither its liking nor its modal is the claim's
                self.stance.sentiment, self.stance.certainty, self.stance.cues = 0.0, 1.0, []
                return embedded
        # "Carla told me that P", "Carla says P", "I heard from Carla that P": hearsay, P is Carla's
        if lemma in self.g.saying and mode is Mode.STATEMENT:
            reported = self._reported(subjects, complement, mode)
            if reported:
                return reported
        if lemma in self.g.saying and len(subjects) == 1 and subjects[0].asked:
            # "Who told you that P?", "Who says that P?", "Who told you that?": the source of P (or
            # of the last claim) is asked. "Who writes poems?" has no clause: an ordinary question.
            inner = complement[1:] if complement and self.is_pronoun(complement[0]) else complement
            reported = self._embedded(inner, Mode.STATEMENT) if len(inner) > 1 else None
            if reported or not inner or (len(inner) == 1 and inner[0] in self.w["complementisers"]):
                self.stance.source = ASKED
                return reported or []
        # "I think (that) selene likes cheese": the embedded clause is the content; "Sven thinks
        # that P": Sven's belief, which the speaker reports (hearsay with Sven's doubt)
        if lemma in self.g.cognition or lemma in self.g.saying:
            believer = subjects[0].text() if len(subjects) == 1 else ""
            if lemma in self.g.cognition and mode is Mode.STATEMENT and believer \
                    and believer not in (self.context.speaker, self.context.robot):
                embedded = self.reported_clause(believer, complement, mode)
            else:
                embedded = self._embedded(complement, mode)
            if embedded:
                self._asked_holder(subjects, mode)
                if lemma in self.g.cognition:
                    self.stance.doubt(self.g.cognition[lemma], lemma)
                    if lemma in self.g.verb_classes["negative_cognition"]:
                        self.stance.negate()  # "I doubt that P": probably not P
                return embedded
        if group.passive and lemma in self.w["naming_verbs"] and complement and (
                mode is Mode.STATEMENT or mode is Mode.WH and any(s.asked for s in subjects) and ASKED not in complement):
            return self._named(subjects, complement)  # "My sister is called Pua", "Who is called Kiwi?"
        if group.passive and lemma in self.w["naming_verbs"] and mode is Mode.WH and complement in ([], [ASKED]):
            name = next(iter(self.w["name_predicate"]))  # "What is my parrot called?": its name
            return [RawTriple(s, name, NounPhrase([ASKED])) for s in subjects]
        if lemma in self.w["possession_verbs"] and mode is Mode.STATEMENT:
            named = self._relative_named(subjects, complement, lemma)  # "I have a brother called Ren"
            if named:
                return named
        if place_wh:
            complement = [t for t in complement if t not in self.w["time_adverbs"]]
        object_asked = mode in (Mode.WH, Mode.WH_PLACE) and not any(s.asked for s in subjects) \
            and ASKED not in complement
        complement = self._without_time(complement, mode, object_asked)
        predicate = lemma
        if len(complement) == 1 and complement[0] in self.w["anaphoric_places"] and lemma not in self.g.verb_classes["implicit_place"]:
            predicate = f"{lemma}-{next(iter(self.w['place_preposition']))}"  # "I work there": in that place
        if complement and complement[0] in self.w["origin_prepositions"] and lemma in self.g.verb_classes["origin"] \
                and not group.past:
            predicate, complement = "be-from", complement[1:]
        elif (complement and complement[0] in self.w["infinitive_markers"] and len(complement) > 1 and lemma not in self.g.verb_classes["to_noun_phrase"]
              and morph.can_be_verb(complement[1]) and not self.is_determiner(complement[1])
              and not self.is_pronoun(complement[1])):
            pass  # "like to talk": the infinitive is the object
        elif complement and complement[0] in self.w["prepositions"] and not (len(complement) > 1 and morph.is_gerund(complement[0])):
            predicate, complement = f"{lemma}-{complement[0]}", complement[1:]
        company: list[NounPhrase] = []
        place: tuple[str, list[NounPhrase]] | None = None
        if mode is Mode.STATEMENT:
            complement, company = self._company(complement)
            complement, place = self._role_place(predicate, lemma, complement)
        elif len(complement) > 2 and complement[-1] == ASKED and complement[-2] in self.w["company_prepositions"]:
            predicate, complement = f"{lemma}-{complement[-2]}", [ASKED]  # "Who do I play tennis with?"
        if not complement:
            if mode is not Mode.STATEMENT:
                filler = [ASKED]
            elif lemma in self.g.verb_classes["implicit_thing"] and "-" not in predicate:
                filler = [self.g.implicit_objects["thing"]]
            elif lemma in self.g.verb_classes["implicit_place"] and "-" not in predicate:
                filler = [self.g.implicit_objects["place"]]
            else:
                filler = []
            objects = [NounPhrase(filler)]
        else:
            objects = self._objects(complement)
        for obj in objects:
            for word in obj.words:
                if word in self.w["attribute_adjectives"]:  # "my favorite food": the speaker likes it
                    self._feel(word)
        together = f"{lemma}-{next(iter(self.w['company_prepositions']))}"
        where, places = place or ("", [])
        return [RawTriple(s, predicate, o) for s in subjects for o in objects] + \
            [RawTriple(s, together, o) for s in subjects for o in company] + \
            [RawTriple(s, where, o) for s in subjects for o in places]

    def _role_place(self, predicate: str, lemma: str, complement: list[str]) -> tuple[list[str], tuple[str, list[NounPhrase]] | None]:
        """ "I work as an engineer at a company called Orbit", "I study law at Leiden University":
        the role or subject, and where (work-at, study-at) as a claim of its own, which "Where do I
        work?" asks for. The complement without the place,
        and the place's predicate with its objects."""
        prepositions = self.w["role_place_prepositions"]
        if predicate.rpartition("-")[2] not in self.w["role_particles"]:
            if not (predicate == lemma and lemma in self.w.get("place_of_activity_verbs", ())):
                return complement, None
            prepositions = self.w.get("activity_place_prepositions", prepositions)
        for j in range(1, len(complement) - 1):
            if complement[j] in prepositions:
                return complement[:j], (f"{lemma}-{complement[j]}", self._objects(complement[j + 1:]))
        return complement, None

    def _company(self, complement: list[str]) -> tuple[list[str], list[NounPhrase]]:
        """ "I live in Utrecht with my wife and two kids": the people someone does it with are a
        claim of their own (live-with), not part of the place; what a thing comes with stays ("a
        house with a garden"). The complement without them, and the people."""
        from leolani_cli.lexicon.kinds import noun_is_a

        for j in range(1, len(complement) - 1):
            if complement[j] not in self.w["company_prepositions"]:
                continue
            people = self._objects(complement[j + 1:])
            if people and all(p.words and (p.owner or p.words[0] in self.w["cardinals"] or len(p.words) == 1)
                              and noun_is_a(morph.singular(p.words[-1]), "person", first_sense=True) for p in people):
                return complement[:j], people
        return complement, []

    def _reported(self, subjects: list[NounPhrase], complement: list[str], mode: Mode) -> list[RawTriple] | None:
        """Hearsay: the embedded clause with the person who said it as its source; "she" in it is
        that person. None when the speaker reports their own words or nothing is embedded."""
        if len(subjects) != 1:
            return None
        reporter = subjects[0]
        source = reporter
        if reporter.text() == self.context.speaker and complement[:1] and complement[0] in self.w["origin_prepositions"]:
            ends = [i for i, t in enumerate(complement) if t in self.w["complementisers"]]
            if not ends or ends[0] < 2:
                return None
            source = noun_phrase(complement[1:ends[0]], self.context, self.g)  # "I heard from Carla that P"
            complement = complement[ends[0]:]
        elif reporter.text() in (self.context.speaker, self.context.robot) or not reporter.text():
            return None
        return self.reported_clause(source.text(), complement, mode)

    def reported_clause(self, source: str, complement: list[str], mode: Mode) -> list[RawTriple] | None:
        """``complement`` as the words of ``source``: pronouns he/she in it stand for the source."""
        saved = self.context
        people = tuple(p for p in saved.recent_people if p != source) + (source,)
        self.context = replace(saved, recent_people=people, genders={k: v for k, v in saved.genders.items() if k != source})
        try:
            embedded = self._embedded(complement, mode)
        finally:
            self.context = saved
        if embedded:
            self.stance.source = source
        return embedded

    def _embedded(self, complement: list[str], mode: Mode) -> list[RawTriple] | None:
        if not complement:
            return None
        inner = complement
        if inner[0] in self.w["object_pronouns"] and len(inner) > 1:
            inner = inner[1:]
        if (inner[0] in self.w["complementisers"] or inner[0] in self.w["embedding_complementisers"]) and len(inner) > 1:
            return self.parse(inner[1:], mode)
        if inner[0] in self.w["wh_words"]:
            return embedded_wh(self, inner)
        if self.find_verb(inner) is not None and not (len(inner) <= 2 and not morph.can_be_verb(inner[-1])):
            return self.parse(inner, mode)
        return None
