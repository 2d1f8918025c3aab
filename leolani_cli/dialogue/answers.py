"""Answering questions from the brain, with sources (paper §4.IV: a question is a query)."""

from __future__ import annotations

from datetime import datetime

from brain_store.model import Polarity

from leolani_cli.dialogue.beliefs import Beliefs
from leolani_cli.dialogue.claims import ROBOT, ClaimVoice
from leolani_cli.dialogue.language import NO_OBJECT, asked_kind, display_label, join_names, with_article
from leolani_cli.dialogue.mentions import latest_by_source
from leolani_cli.language.grammar import check_topics



# How many of the people she talked to she names, the most recent first, when there are more.
TALKED_TO_NAMED = 5


def _newest(answer) -> datetime:
    return max((m.time or datetime.min) for m in answer.mentions) if answer.mentions else datetime.min


class Answerer:
    """Turns questions into brain queries and the results into lines.

    Args:
        brain: where the answers come from.
        voice: entities and claims as English.
        beliefs: the dialogue's beliefs (what was mentioned; the claims behind the last answer).
    """

    def __init__(self, brain, voice: ClaimVoice, beliefs: Beliefs) -> None:
        self.brain = brain
        self.voice = voice
        self.speech = voice.speech
        self.people = voice.people
        self.beliefs = beliefs
        # The knowledge questions the grammar can ask (its topics), each with its answer.
        self.topics = {
            "person": self._topic_person, "trust": self._topic_trust, "count-people": self._topic_count_people,
            "count-from": self._topic_count_from, "friends": self._topic_friends, "about": self._topic_about,
            "told-me": self._topic_told_me, "count-things": self._topic_count_things,
            "talked-to": self._topic_talked_to, "likes": self._topic_likes,
        }
        check_topics(self.topics, self.speech.grammar)  # a topic the grammar asks with no answer here

    def say(self, template: str, /, **slots) -> str:
        return self.speech.say(template, **slots)

    def reply(self, analysis, speaker: str) -> list[str]:
        """The lines answering a question; empty when it cannot be answered at all."""
        self.beliefs.last_answer = []
        act = analysis.act.value
        if act == "knowledge-question" and analysis.topic in self.topics:
            return self.topics[analysis.topic](analysis, speaker)
        triple = analysis.triple
        if triple is None:
            return []
        s, p, o = triple.subject, triple.predicate, triple.object
        if not s.asked and s.label == ROBOT and p == "see":
            return self._seen(analysis, o)
        if not s.asked and s.label == ROBOT and p == "know" and not o.asked:
            return self._know_person(self.voice.entity(o).label)
        if s.asked or o.asked:
            return self._wh(analysis, speaker)
        return self._yes_no(analysis, speaker)

    # --- claims ------------------------------------------------------------------------------

    def _person_claims(self, subject, predicate, obj):
        found = []
        for answer in self.brain.answer(subject, predicate, obj):
            if answer.object == NO_OBJECT and obj is not None:
                continue
            if any(m.source_kind == "person" for m in answer.mentions):
                found.append(answer)
        found.sort(key=_newest, reverse=True)
        self.beliefs.last_answer = found
        return found

    def claim_lines(self, answer, speaker: str, yes: bool | None = None) -> list[str]:
        """One claim with its sources: a fact when several agree, else who said it.

        Args:
            yes: answer a yes/no question first ("Yes, …" when True, "No, …" when False).
        """
        latest = latest_by_source(answer.mentions)
        by_polarity: dict[Polarity, list[str]] = {}
        for m in latest.values():
            by_polarity.setdefault(m.perspective.polarity, []).append(m.source)

        def claim(negative: bool) -> str:
            return self.voice.clause(answer.subject, answer.predicate, answer.object, negative=negative,
                                     listener=speaker)

        if len(by_polarity) > 1:
            lines = []
            for m in sorted(latest.values(), key=lambda m: m.time or datetime.min):
                neg = m.perspective.polarity is Polarity.NEGATIVE
                lines.append(self.say("value_says", claim=claim(neg), source=self._who(m.source, speaker, answer.subject)))
            return lines
        polarity, sources = next(iter(by_polarity.items()))
        text = claim(polarity is Polarity.NEGATIVE)
        if yes is not None:
            text = self.speech.yes_no(yes, text)
        if len(sources) > 1:
            return [self.say("answer_fact", claim=text)]
        return [self.say("answer_said", claim=text, source=self._who(sources[0], speaker, answer.subject))]

    def _all_claim_lines(self, answers, speaker: str) -> list[str]:
        return [line for answer in answers for line in self.claim_lines(answer, speaker)]

    def _who(self, source: str, speaker: str, subject: str | None = None) -> str:
        """The source as the listener hears it: "you" only when they spoke about themselves."""
        own = source.casefold() == speaker.casefold()
        return self.speech.listener if own and (subject is None or subject.casefold() == speaker.casefold()) else source

    def _wh(self, analysis, speaker: str) -> list[str]:
        t = analysis.triple
        predicate = None if t.predicate in ("do", "") else t.predicate
        subject, obj = self.voice.label(t.subject), self.voice.label(t.object)
        found = self._person_claims(subject, predicate, obj)
        if not found:
            return [self.say("answer_unknown", question=self._embedded(analysis, speaker))]
        return self._all_claim_lines(found, speaker)

    def _embedded(self, analysis, speaker: str) -> str:
        """The question as a clause for "I don't know …": the asked element left out."""
        t = analysis.triple
        return self.voice.embedded_question(analysis.wh, self.voice.label(t.subject), t.predicate,
                                            self.voice.label(t.object), listener=speaker)

    def _yes_no(self, analysis, speaker: str) -> list[str]:
        t = analysis.triple
        found = self._person_claims(self.voice.label(t.subject), t.predicate, self.voice.label(t.object))
        if not found:
            return [self.say("answer_unknown", question=self._embedded(analysis, speaker))]
        answer = found[0]
        return self.claim_lines(answer, speaker, yes=answer.polarity is Polarity.POSITIVE)

    # --- perception --------------------------------------------------------------------------

    def _seen(self, analysis, obj) -> list[str]:
        if not obj.asked:
            label = obj.label
            found = self.brain.seen(label)
            return [self.say("have_seen" if found else "never_seen", label=label)]
        kind = asked_kind(analysis.utterance, self.brain.ontology)
        objects = self.brain.seen(kind) if kind else self.brain.seen()
        objects.sort(key=lambda o: o.last_seen or datetime.min, reverse=True)
        labels: list[str] = []
        for o in objects:
            if o.label.casefold() not in {l.casefold() for l in labels}:
                labels.append(o.label)
        if not labels:
            return [self.say("saw_nothing", kind=kind or "thing")]
        return [self.say("saw_list", things=join_names([with_article(l) for l in labels]))]

    # --- knowledge questions -----------------------------------------------------------------

    def _pronouns(self, name: str) -> tuple[str, str]:
        return self.speech.pronouns(self.people.gender(name), name)

    def _know_person(self, name: str) -> list[str]:
        subject, obj = self._pronouns(name)
        self.beliefs.mention(name, person=True)
        if self.brain.is_friend(name):
            return [self.say("know_friend", object=obj, subject=subject)]
        if self.brain.knows(name):
            return [self.say("know_heard_of", name=name, object=obj)]
        return [self.say("know_not", name=name)]

    def _topic_person(self, analysis, speaker: str) -> list[str]:
        return self._know_person(self._person(analysis))

    def _person(self, analysis) -> str:
        name = analysis.person or (analysis.triple.object.label if analysis.triple else "")
        return self.people.known_name(name) or display_label(name, True)

    def _topic_trust(self, analysis, speaker: str) -> list[str]:
        name = self._person(analysis)
        self.beliefs.mention(name, person=True)
        trust = self.brain.trust(name)
        subject, obj = self._pronouns(name)
        if trust.claims == 0:
            return [self.say("no_word_from", name=name)]
        if trust.value > 0.5 and not (trust.conflicts or trust.denied_by_others):
            return [self.say("believe", object=obj)]
        reasons = self.speech.trust_reasons(subject, trust.denied_by_others, trust.conflicts, trust.uncertain)
        return [self.say("doubt", object=obj, reason=reasons)]

    def _topic_count_people(self, analysis, speaker: str) -> list[str]:
        return [self.say("count_people", count=len(self.brain.friends()))]

    def _topic_count_from(self, analysis, speaker: str) -> list[str]:
        place = analysis.place or ""
        people = set(self.brain.people_from(place))
        for article in self.speech.grammar.words["kept_articles"]:
            people |= set(self.brain.people_from(f"{article} {place}"))
        label = self.brain.entity_label(place) if self.brain.knows(place) else display_label(place, True)
        if not people:
            return [self.say("count_from_none", place=label)]
        return [self.say("count_from", count=len(people), place=label)]

    def _topic_friends(self, analysis, speaker: str) -> list[str]:
        you = self.speech.listener
        friends = [(you if f.casefold() == speaker.casefold() else f) for f in self.brain.friends()]
        friends.sort(key=lambda f: (f == you, f.casefold()))
        if not friends:
            return [self.say("friends_none")]
        return [self.say("friends_list", names=join_names(friends))]

    def _topic_about(self, analysis, speaker: str) -> list[str]:
        name = self._person(analysis)
        found = self._person_claims(name, None, None)
        if not found:
            return [self.say("about_nothing", name=name)]
        return self._all_claim_lines(found, speaker)

    def _topic_told_me(self, analysis, speaker: str) -> list[str]:
        lines = []
        told = self.brain.told_by(speaker)
        self.beliefs.last_answer = told
        for answer in told:
            if answer.subject.startswith("#") or answer.subject.startswith("object-"):
                continue
            own = [m for m in answer.mentions if m.source.casefold() == speaker.casefold()]
            if not own:
                continue
            latest = max(own, key=lambda m: m.time or datetime.min)
            negative = latest.perspective.polarity is Polarity.NEGATIVE
            text = self.voice.clause(answer.subject, answer.predicate, answer.object, negative=negative, listener=speaker)
            lines.append(self.say("told_about_other", claim=text))
        return lines or [self.say("told_me_nothing")]

    def _topic_count_things(self, analysis, speaker: str) -> list[str]:
        return [self.say("count_things", count=self.brain.claim_count())]

    def _topic_talked_to(self, analysis, speaker: str) -> list[str]:
        # How many, and the last few by name: a robot that met twenty thousand people names a few,
        # and the answer costs a few lookups, not a reading of every chat.
        you = self.speech.listener
        count, recent = self.brain.talked_to(TALKED_TO_NAMED)
        if count == 0:
            return [self.say("talked_to_nobody")]
        names = [(you if n.casefold() == speaker.casefold() else n) for n in recent]
        if count > len(names) or count > TALKED_TO_NAMED:
            return [self.say("talked_to_many", count=count, names=join_names(names))]
        names.sort(key=lambda n: (n == you, n.casefold()))
        return [self.say("talked_to", names=join_names(names))]

    def _topic_likes(self, analysis, speaker: str) -> list[str]:
        found = self._person_claims(ROBOT, "like", None)
        if not found:
            return [self.say("likes_nothing")]
        return self._all_claim_lines(found, speaker)
