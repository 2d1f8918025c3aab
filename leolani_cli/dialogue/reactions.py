"""What Leolani says after she is told something: her thoughts (conflicts, novelty, overlaps) voiced.

The brain computes the thoughts (`brain_store.Thoughts`); this module decides which are worth
saying, in the order the paper's dialogues show: a conflict first ("I am surprised."), then what
she already knew, then what the claim tells her about the people she knows.
"""

from __future__ import annotations

from datetime import datetime

from brain_store.model import Certainty, Polarity, Statement, Thoughts

from leolani_cli.dialogue import matching
from leolani_cli.dialogue.beliefs import Beliefs
from leolani_cli.dialogue.claims import ROBOT, ClaimVoice
from leolani_cli.dialogue.language import NO_OBJECT, join_names
from leolani_cli.dialogue.mentions import latest_by_source
from leolani_cli.language import morphology as morph
from leolani_cli.language.tokens import POSSESSIVE


class Reactions:
    """Decides what to say about a captured claim.

    Args:
        brain: where other values and the people from a place are read.
        voice: entities and claims as English.
        beliefs: the dialogue's beliefs (whom she met in this session).
    """

    def __init__(self, brain, voice: ClaimVoice, beliefs: Beliefs) -> None:
        self.brain = brain
        self.voice = voice
        self.speech = voice.speech
        self.beliefs = beliefs

    def other_values(self, subject: str, predicate: str, obj: str, speaker: str,
                     past: bool = False) -> list[tuple[str, list[str], datetime]]:
        """Other values of the subject's predicate that another source asserts, each with its sources.

        For one-valued predicates these are the brain's cardinality conflicts; for others (the paper's
        "Bram likes romantic movies, says Lenka") what another person said the subject has. Only
        values said in the same tense (``past``): what was so once is no conflict with what is now.
        """
        values = []
        others = False
        for answer in self.brain.answer(subject, predicate, None):
            latest = {k: m for k, m in latest_by_source(answer.mentions).items() if _in_tense(m, predicate, past)}
            sources = [m.source for m in latest.values() if m.perspective.polarity is Polarity.POSITIVE]
            if not sources or answer.object == NO_OBJECT:
                continue
            first = min((m.time or datetime.min) for m in latest.values())
            values.append((answer.object, sources, first))
            if answer.object.casefold() != obj.casefold() and any(s.casefold() != speaker.casefold() for s in sources):
                others = True
        if not others:
            return []
        values.sort(key=lambda v: v[2])
        return values

    def _feeling_reply(self, statement: Statement, speaker: str) -> list[str]:
        """ "I am sad today": sorry that they are; "I am so happy": glad (the grammar's
        ``[feeling_replies]``), in the word they said it with. Only of the speaker's own feeling,
        said as theirs and not denied."""
        grammar = self.speech.grammar
        t, emotion = statement.triple, statement.perspective.emotion
        if emotion is None or t.predicate not in grammar.words["emotion_predicate"] \
                or t.subject.label.casefold() != speaker.casefold() or statement.attributed_to is not None \
                or statement.perspective.polarity is Polarity.NEGATIVE:
            return []
        template = grammar.dialogue_words.get("feeling_replies", {}).get(emotion.value)
        words = [w.strip(".,!?").casefold() for w in (statement.utterance or "").split()]
        said = next((w for w in words if grammar.emotions.get(w) == emotion.value), None)
        if not template or said is None:
            return []
        return [self.speech.say(template, feeling=said)]

    def _feeling_towards(self, statement: Statement, speaker: str, clause) -> list[str]:
        """ "I love my cat": glad; "I am scared of spiders", "I hate the rain": sorry (the grammar's
        ``[feeling_towards]``). A predicate that is itself a strong feeling in the lexicon
        (``love``, ``be-scared-of``), of the speaker's own, said as theirs, sure and not denied."""
        table = self.speech.grammar.dialogue_words.get("feeling_towards", {})
        t = statement.triple
        if not table or not t.object.label or statement.attributed_to is not None \
                or statement.perspective.polarity is Polarity.NEGATIVE \
                or statement.perspective.certainty is not Certainty.CERTAIN \
                or t.subject.label.casefold() != speaker.casefold():
            return []
        strength = matching.feeling_strength(t.predicate)
        if strength is None or abs(strength) < float(table.get("strength", "1")):
            return []
        template = table["positive"] if strength > 0 else table["negative"]
        return [self.speech.say(template, claim=clause(t.subject.label, t.predicate, t.object.label, listener=speaker))]

    def own_earlier_values(self, subject: str, predicate: str, obj: str, holder: str,
                           said: str | None = None, past: bool = False) -> list[str]:
        """Other values of a one-valued predicate that ``holder`` still holds (a change of mind),
        said in the same tense ("I lived in Rome" changes nothing of "I live in Berlin"); not those
        said in the same words (``said``: "my children are called Lotte and Finn")."""
        if not self.brain.ontology.is_functional(predicate):
            return []
        values = []
        for answer in self.brain.answer(subject, predicate, None):
            if answer.object.casefold() == obj.casefold() or answer.object == NO_OBJECT:
                continue
            m = latest_by_source(answer.mentions).get(holder.casefold())
            if m is not None and m.perspective.polarity is Polarity.POSITIVE and not (said and m.utterance == said) \
                    and _in_tense(m, predicate, past):
                values.append(answer.object)
        return values

    def _relative_without_name(self, s: str, p: str, o: str, listener: str, negative: bool) -> str | None:
        """ "I have a sister.": she asks the relative's name (a gap of the family relation)."""
        words = self.speech.grammar.words
        if negative or p not in words["possession_verbs"] or o.casefold() not in words["relational_nouns"] \
                or self.brain.ontology.predicate(o.casefold()) is None:
            return None
        if self.brain.answer(s, o.casefold(), None) or self.brain.answer(f"{s}'s {o}", "name", None):
            return None
        own = s.casefold() == listener.casefold()
        return self.speech.say("gap_relative_name" if own else "gap_relative_name_of", relative=o.casefold(), owner=s)  # a common noun

    def _opposite_feelings(self, s: str, p: str, o: str, speaker: str) -> list[tuple[str, str]]:
        """Who else holds that the subject feels the opposite towards the object (the grammar's
        opposite feelings: hate against like), as (predicate, source) pairs, oldest first."""
        _, opposite = matching.feeling_predicates(p)
        if not opposite or not o:
            return []
        held = []
        for answer in self.brain.answer(s, None, o):
            if answer.predicate not in opposite:
                continue
            for m in sorted(latest_by_source(answer.mentions).values(), key=lambda m: m.time or datetime.min):
                if m.source_kind == "person" and m.source.casefold() != speaker.casefold() \
                        and m.perspective.polarity is Polarity.POSITIVE:
                    held.append((answer.predicate, m.source))
        return held

    def to_statement(self, statement: Statement, thoughts: Thoughts, speaker: str) -> list[str]:
        """The lines Leolani says about one captured claim (often none: she listens)."""
        say = self.speech.say
        triple = statement.triple
        s, p, o = triple.subject.label, triple.predicate, triple.object.label
        just_said = [statement.utterance] if statement.utterance else []
        as_said = matching.object_as_said(o, just_said) if o else None

        def clause(subject: str, predicate: str, obj: str, **kw) -> str:
            # What was just said is said back as it was: its names as written ("your wife's name
            # is Sara"), its object with its article ("works at a bank").
            if obj == o and as_said:
                kw.setdefault("said", as_said)
            return self.voice.clause(subject, predicate, obj, written=just_said, **kw)

        negative = statement.perspective.polarity is Polarity.NEGATIVE
        feeling = self._feeling_reply(statement, speaker)
        if feeling:
            return feeling
        reporter, speaker = speaker, statement.holder  # hearsay: the claim is its source's
        # what was so once ("I lived in Rome", "I used to live in Paris") neither changes nor
        # contradicts what is so now
        past = matching.past_as_said(p, just_said)
        verb = p.partition("-")[0]
        # What was so once may have been so several times ("I lived in Rome", "I lived in
        # Paris"): no change of mind, no conflict (unlike "born", only ever of the past).
        once = past and morph.verb_lemma(verb) == verb
        if not negative and not once and statement.attributed_to is None:
            earlier = self.own_earlier_values(s, p, o, speaker, statement.utterance, past)
            if earlier:  # the same person, a second value: a change of mind, asked about
                self.beliefs.pending_change = (speaker, earlier[-1], statement)
                return [say("change_of_mind", old=clause(s, p, earlier[-1], listener=speaker),
                            new=clause(s, p, o, listener=speaker))]
        if not negative and not once:
            conflict = self.other_values(s, p, o, speaker, past)
            if conflict:
                said = [(value, source) for value, sources, _ in conflict for source in sources]
                # her own fact is what she knows, not what someone "says"
                lines = [say("answer_fact", claim=clause(s, p, value)) if source.casefold() == ROBOT
                         else say("value_says", claim=clause(s, p, value), source=source) for value, source in said]
                return [say("surprised"), *_at_most_a_few(lines, say)]
        felt = self._opposite_feelings(s, p, o, speaker) if not negative else []
        if felt:
            # "I hate skiing" after Lena said that Paul likes it: an opposite feeling, a conflict
            lines = [say("value_says", claim=clause(s, predicate, o), source=source) for predicate, source in felt]
            return [say("surprised"), *_at_most_a_few(lines, say),
                    say("value_says", claim=clause(s, p, o), source=speaker)]
        denials = [m for m in thoughts.negation_conflicts if m.source_kind == "person"
                   and m.source.casefold() != speaker.casefold()]
        if denials:
            lines = []
            latest = latest_by_source(list(thoughts.negation_conflicts) + list(thoughts.statement_novelty))
            for m in sorted(latest.values(), key=lambda m: m.time or datetime.min):
                if m.source.casefold() == speaker.casefold():
                    continue
                neg = m.perspective.polarity is Polarity.NEGATIVE
                lines.append(say("value_says", claim=clause(s, p, o, negative=neg), source=m.source))
            lines.append(say("value_says", claim=clause(s, p, o, negative=negative), source=speaker))
            return [say("surprised"), *_at_most_a_few(lines, say)]
        same = [m for m in thoughts.statement_novelty if m.source_kind == "person"
                and m.perspective.polarity is statement.perspective.polarity]
        if same:
            others = sorted({m.source for m in same if m.source.casefold() != speaker.casefold()}, key=str.casefold)
            if others and len(others) == len({m.source.casefold() for m in same}):
                return [say("heard_before_from", sources=join_names(others))]
            return [say("heard_before_self")]
        towards = self._feeling_towards(statement, reporter, clause) if speaker == reporter else []
        if towards:
            return towards
        relative = self._relative_without_name(s, p, o, reporter, negative)
        if relative:
            return [relative]
        if p == "be-from" and not negative and s.casefold() == speaker.casefold():
            count = self.brain.count_people_from(o)  # kept as the brain changes: not a read of them all
            place = self.brain.entity_label(o)
            if count == 1 and speaker not in self.beliefs.met:
                return [say("first_from_place", place=place)]
            return [say("know_from_place", count=count, place=place)]
        if self.voice.is_person(triple.subject) and s.casefold() not in (speaker.casefold(), ROBOT):
            progressive = matching.progressive_as_said(p, just_said)  # "your mother is visiting you", as said
            head = s.rsplit(" ", 1)[-1]
            if p in self.speech.grammar.words["name_predicate"] and POSSESSIVE in s and morph.is_plural_noun(head.casefold()):
                # "My sons are called Tim and Bo": each is one son's name ("your son's name is
                # Tim"), not the sons' ("your sons' name is Tim")
                s = f"{s[:len(s) - len(head)]}{morph.singular(head)}"
            template = "told_about_other" if statement.perspective.certainty is Certainty.CERTAIN else "thinks_about_other"
            if statement.attributed_to is not None:
                reported = "told_by_other" if statement.perspective.certainty is Certainty.CERTAIN else "thought_by_other"
                return [say(reported, claim=clause(s, p, o, negative=negative, listener=reporter, progressive=progressive),
                            source=self.voice.source_as_heard(speaker, reporter))]  # "So your brother says"
            return [say(template, claim=clause(s, p, o, negative=negative, listener=speaker, progressive=progressive))]
        return []


# How many of the sources that disagree a surprise names; the rest it counts (issue 16: a claim
# a thousand people made is not a thousand lines, nor the cost of phrasing them).
CONFLICT_NAMED = 4


def _at_most_a_few(lines: list[str], say) -> list[str]:
    """The first few of a conflict's lines and the last (the speaker's, who said it last), with
    how many more between them."""
    if len(lines) <= CONFLICT_NAMED:
        return lines
    return [*lines[:CONFLICT_NAMED - 1], say("conflict_more", count=len(lines) - CONFLICT_NAMED), lines[-1]]


def _in_tense(mention, predicate: str, past: bool) -> bool:
    """Whether the mention said the claim in that tense ("I lived in Rome": the past); a mention
    without its words (a sensor's, her own) is of the present."""
    said_past = bool(mention.utterance) and matching.past_as_said(predicate, [mention.utterance])
    return said_past == past
