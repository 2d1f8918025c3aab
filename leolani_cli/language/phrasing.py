"""Phrasing: the brain's answers and thoughts as English, from the templates in replies.toml.

Pronouns are relative to the person spoken to: the speaker is "you", the robot is "I".
Alternatives are chosen with the `random.Random` given, so a seeded generator replays exactly.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from leolani_cli.language import morphology as morph
from leolani_cli.language.grammar import Grammar, load_grammar
from leolani_cli.language.surface import Surface


class PhrasingError(KeyError):
    """A template name is unknown or a parameter is missing."""


class Phraser:
    """Turns answers and thoughts into English.

    Args:
        rng: chooses among alternative phrasings; seed it for deterministic replays.
        robot: the robot's own name ("I", "me").
        grammar_dir: a language folder other than `grammars/en`.
    """

    def __init__(self, rng: random.Random | None = None, robot: str = "leolani", grammar_dir: Path | None = None,
                 genders: dict[str, str] | None = None) -> None:
        self.rng = rng or random.Random(0)
        self.genders = dict(genders or {})
        self.robot = robot.lower()
        self._grammar_dir = grammar_dir
        self._grammar: Grammar | None = None

    @property
    def grammar(self) -> Grammar:
        if self._grammar is None:
            self._grammar = load_grammar(self._grammar_dir)
        return self._grammar

    def surface(self, speaker: str) -> Surface:
        """The sentence builder for one speaker."""
        return Surface(self.grammar, speaker=speaker, robot=self.robot, genders=self.genders)

    # -- templates ----------------------------------------------------------------------------
    def template_names(self) -> list[str]:
        """The names of every template."""
        return sorted(self.grammar.templates)

    def say(self, name: str, /, **params: Any) -> str:
        """Renders the template `name` with its parameters (one alternative, chosen by the rng).

        Raises:
            PhrasingError: the template does not exist or a parameter is missing.
        """
        template = self.grammar.templates.get(name)
        if template is None:
            raise PhrasingError(f"no reply template {name!r}")
        missing = [p for p in template.params if p not in params]
        if missing:
            raise PhrasingError(f"template {name!r} needs {missing}")
        text = self.rng.choice(template.alternatives).format(**{k: str(v) for k, v in params.items()})
        return text[:1].upper() + text[1:]

    # -- pieces ------------------------------------------------------------------------------
    def count(self, number: int, noun: str) -> str:
        """"1 person", "2 people"."""
        return f"{number} {morph.plural(noun, number)}"

    def claim(self, subject: str, predicate: str, obj: str, speaker: str, polarity: int = 1,
              certainty: float = 1.0, tense: str = "present") -> str:
        """One claim as an English clause ("Bram likes romantic movies", "you are from Serbia")."""
        return self.surface(speaker).clause(subject, predicate, obj, polarity=polarity, certainty=certainty, tense=tense)

    def gap_question(self, gap, speaker: str) -> str | None:
        """A `Gap` as a question ("Where are you from?"), or None when no template fits."""
        return self.surface(speaker).gap_question(gap.entity, gap.predicate, gap.role)

    def not_understood(self) -> str:
        """The graceful reply to what the grammar could not analyse."""
        return self.say("not_understood")

    # -- answers ------------------------------------------------------------------------------
    def _source_clause(self, claim_text: str, source: str, speaker: str) -> str:
        if source.lower() == speaker.lower():
            return self.say("said_by_speaker", claim=claim_text)
        if source.lower() == self.robot:
            return claim_text[:1].upper() + claim_text[1:] + "."
        return self.say("said_by", claim=claim_text, source=Surface.name(source))

    def answer(self, question, answers: Sequence, speaker: str) -> str:
        """The reply to a question, from the brain's `ClaimAnswer`s.

        Args:
            question: the question's `Analysis`.
            answers: matching claims with their mentions (empty when the brain knows nothing).
            speaker: the person asking.
        """
        surface = self.surface(speaker)
        triple = question.triple
        if triple is None:
            return self.not_understood()
        s, p, o = triple.subject.label, triple.predicate, triple.object.label
        if not answers:
            if triple.subject.asked or triple.object.asked:
                return self.say("dont_know", question=surface.embedded_question(s, p, o, question.wh))
            if p == "see" and s == self.robot:
                return self.say("never_seen", thing=surface.noun_phrase(o, article=True))
            return self.say("dont_know_whether", claim=surface.clause(s, p, o))
        sentences = []
        for answer in answers:
            mention = max(answer.mentions, key=lambda m: (m.time is not None, m.time or 0)) if answer.mentions else None
            polarity = answer.polarity.sign if hasattr(answer, "polarity") else 1
            certainty = mention.perspective.certainty.score if mention else 1.0
            text = surface.clause(answer.subject, answer.predicate, answer.object, polarity=polarity, certainty=certainty)
            sentences.append(self._source_clause(text, mention.source, speaker) if mention else text + ".")
        reply = " ".join(sentences)
        if question.act.value == "verb-question" and len(answers) == 1:
            first = answers[0]
            yes = first.polarity.sign > 0
            return ("Yes, " if yes else "No, ") + reply[:1].lower() + reply[1:] if not reply.startswith(("I ", "You")) \
                else ("Yes. " if yes else "No. ") + reply
        return reply

    # -- thoughts -----------------------------------------------------------------------------
    def thought_options(self, thoughts, speaker: str, about: tuple[str, str, str]) -> list[str]:
        """Every thing worth saying about a captured claim, most important first.

        Args:
            thoughts: the brain's `Thoughts` after capturing the claim.
            speaker: the person who said it.
            about: the claim as (subject, predicate, object) labels.
        """
        surface = self.surface(speaker)
        s, p, o = about
        options: list[str] = []
        if thoughts.cardinality_conflicts:
            parts = []
            for value in thoughts.cardinality_conflicts:
                for source in value.sources:
                    text = surface.clause(s, p, value.value, speaker_relative=False)
                    parts.append(self.say("said_by", claim=text, source=Surface.name(source))
                                 if source.lower() != speaker.lower() else self.say("said_by_speaker", claim=text))
            options.append(self.say("surprised_conflict", claims=" ".join(parts)))
        if thoughts.negation_conflicts:
            positive = [m for m in thoughts.negation_conflicts if m.perspective.polarity.sign > 0]
            negative = [m for m in thoughts.negation_conflicts if m.perspective.polarity.sign < 0]
            if positive and negative:
                believer, denier = positive[-1].source, negative[-1].source
                options.append(self.say(
                    "negation_conflict", believer=surface.person(believer, "subject", capital=True),
                    thinks=surface.conjugate("think", believer), claim=surface.clause(s, p, o),
                    denier=surface.person(denier, "subject"), says=surface.conjugate("say", denier),
                    denial=surface.denial(s, p, o)))
        if thoughts.statement_novelty:
            earlier = thoughts.statement_novelty[-1]
            if earlier.source.lower() == speaker.lower():
                options.append(self.say("told_me", claim=surface.clause(s, p, o)))
            else:
                options.append(self.say("already_knew", claim=surface.clause(s, p, o),
                                        source=surface.person(earlier.source, "subject")))
        if p == "be-from" and thoughts.entity_novelty.object_is_new:
            options.append(self.say("novel_origin", place=surface.noun_phrase(o)))
        elif thoughts.overlap_count and p in ("be-from", "live-in"):
            count = thoughts.overlap_count + 1  # the others and the subject
            options.append(self.say("count_from", count=self.count(count, "person"), place=surface.noun_phrase(o)))
        if not options and not thoughts.statement_novelty:
            options.append(self.say("new_claim"))
        gaps = list(thoughts.subject_gaps) + list(thoughts.object_gaps)
        questions = [q for q in (self.gap_question(g, speaker) for g in gaps) if q]
        if questions:
            options.append(self.rng.choice(questions))
        return options

    def thoughts(self, thoughts, speaker: str, about: tuple[str, str, str]) -> str:
        """What to say about a captured claim: the most important thought, and a question for a gap."""
        options = self.thought_options(thoughts, speaker, about)
        if len(options) > 2:
            options = [options[0], options[-1]]
        return " ".join(options)

    # -- other replies ------------------------------------------------------------------------
    def saw(self, labels: Sequence[str], just_now: bool = False) -> str:
        """"Guess what? I just saw a cat!" / "I saw a rabbit and a panda."."""
        surface = self.surface("")
        things = [surface.noun_phrase(label, article=True) for label in labels]
        if just_now and len(things) == 1:
            return self.say("saw_object", thing=things[0])
        return self.say("saw_objects", things=Surface.join(things))

    def know_person(self, person: str, gender: str | None = None) -> str:
        """"Yes I know her, she is a very good friend of mine."."""
        obj, subj = {"female": ("her", "she"), "male": ("him", "he")}.get(gender or "", (Surface.name(person), "they"))
        if subj == "they":
            return self.say("know_person", object_pronoun=obj, subject_pronoun=Surface.name(person))
        return self.say("know_person", object_pronoun=obj, subject_pronoun=subj)

    def trust(self, person: str, value: float, gender: str | None = None) -> str:
        """"I believe her." when the trust value is above one half, else a doubt."""
        pronoun = {"female": "her", "male": "him"}.get(gender or "", Surface.name(person))
        return self.say("believe" if value > 0.5 else "doubt", object_pronoun=pronoun)
