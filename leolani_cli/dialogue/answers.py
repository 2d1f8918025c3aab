"""Answering questions from the brain, with sources (paper §4.IV: a question is a query)."""

from __future__ import annotations

from datetime import datetime

from brain_store.model import Certainty, Polarity
from brain_store import seen_labels
from brain_store.seen_labels import LabelSummary

from leolani_cli.dialogue import matching
from leolani_cli.dialogue.beliefs import Beliefs
from leolani_cli.dialogue import when
from leolani_cli.dialogue import pages
from leolani_cli.dialogue.claims import ROBOT, ClaimVoice, written_as_name
from leolani_cli.dialogue.clock import Clock, WallClock
from leolani_cli.dialogue.identity import load_self, self_facts
from leolani_cli.language.tokens import POSSESSIVE
from leolani_cli.dialogue.language import NO_OBJECT, asked_kind, display_label, join_names, make_context, understand, with_article
from leolani_cli.dialogue.mentions import latest_by_source
from leolani_cli.language.analysis import ASKED
from leolani_cli.language import morphology as morph
from leolani_cli.language.grammar import check_topics



def _how_many(label: str) -> int:
    """The number a counted object says ("two sisters": 2, "fifteen cousins": 15); 0 when it says none."""
    return matching.how_many(label)[0]


def _robot(label: str | None) -> bool:
    """Whether a label is hers (the grammar's "you" for the robot; a name keeps its capital)."""
    return (label or "").casefold() == ROBOT
# How many of the people she talked to she names, the most recent first, when there are more.
TALKED_TO_NAMED = 5


def _own(answer) -> bool:
    """Whether a claim is one of her own facts (a mention whose source is herself)."""
    return any(m.source_kind == "self" for m in answer.mentions)


def _holds(answer) -> bool:
    """Someone holds the claim, positively (not taken back, not denied)."""
    return answer.polarity is Polarity.POSITIVE and bool(latest_by_source(answer.mentions))


def _owner_and_relation(label: str) -> tuple[str, str]:
    """ "Ilse's younger sister": the owner ("Ilse") and the relation as a predicate ("younger-sister")."""
    owner, _, relation = label.rpartition(POSSESSIVE)
    return owner.strip(), "-".join(relation.split())


def _newest(answer) -> datetime:
    return max((m.time or datetime.min) for m in answer.mentions) if answer.mentions else datetime.min


# Claims read for a question that names neither subject nor object: five pages of them (at 1M
# claims, 100 cost 20–26 ms; a person rarely asks for five pages more).
OPEN_READ = 5 * pages.PAGE
# Claims read of a kind's members ("Who likes animals?"): three pages. Each has its own object,
# with its label and its digests to read (0.15 ms a claim at 1M claims, against 0.1 for the
# claims of one predicate an open question reads), so fewer are read to stay within 20 ms.
KIND_READ = 3 * pages.PAGE


class Answerer:
    """Turns questions into brain queries and the results into lines.

    Args:
        brain: where the answers come from.
        voice: entities and claims as English.
        beliefs: the dialogue's beliefs (what was mentioned; the claims behind the last answer).
    """

    def __init__(self, brain, voice: ClaimVoice, beliefs: Beliefs, clock: Clock | None = None) -> None:
        self.brain = brain
        self.voice = voice
        self.speech = voice.speech
        self.people = voice.people
        self.beliefs = beliefs
        if not brain.knows_self():
            # A new brain, or one made before she knew herself: her facts become claims of hers.
            # (Parsed only then: a brain that knows them answers from its claims, and parsing
            # self.toml with the grammar is a fifth of a `leolani query`'s start.)
            brain.know_self(self_facts(load_self(ROBOT), voice.entity))
        self.clock = clock or WallClock()
        self.previous_answer: list = []
        self._about_cache: dict[str, list] = {}
        self._read_cut = False
        # The knowledge questions the grammar can ask (its topics), each with its answer.
        self.topics = {
            "person": self._topic_person, "trust": self._topic_trust, "count-people": self._topic_count_people,
            "count-from": self._topic_count_from, "friends": self._topic_friends, "about": self._topic_about,
            "told-me": self._topic_told_me, "count-things": self._topic_count_things,
            "talked-to": self._topic_talked_to, "likes": self._topic_likes,
            "thanks": self._topic_thanks, "wellbeing": self._topic_wellbeing, "time": self._topic_time, "date": self._topic_date,
            "who-told": self._topic_who_told, "when-told": self._topic_when_told,
            "why-believe": self._topic_why_believe, "when-met": self._topic_when_met,
            "last-claim": self._topic_last_claim, "more": self._topic_more,
        }
        check_topics(self.topics, self.speech.grammar)  # a topic the grammar asks with no answer here

    def say(self, template: str, /, **slots) -> str:
        return self.speech.say(template, **slots)

    def reply(self, analysis, speaker: str) -> list[str]:
        """The lines answering a question; empty when it cannot be answered at all."""
        self.previous_answer = self.beliefs.last_answer  # what "that" refers to in "who told you that"
        self._about_cache: dict[str, list] = {}  # a subject's claims, read once a reply
        self._read_cut = False  # the claims of an open question were read in part
        self.beliefs.last_answer = []
        act = analysis.act.value
        if not (act == "knowledge-question" and analysis.topic == "more"):
            self.beliefs.paged = None  # "who else?" follows the list said last, if this is one
        if act == "knowledge-question" and analysis.topic in self.topics:
            return self.topics[analysis.topic](analysis, speaker)
        if analysis.source == ASKED:
            return self._who_said(analysis, speaker)
        if analysis.holder and act == "verb-question" and analysis.triple is not None:
            return self._holder_yes_no(analysis, speaker)
        if analysis.holder and act == "wh-question" and analysis.triple is not None:
            return self._holder_wh(analysis, speaker)
        triple = analysis.triple
        if triple is None:
            return []
        s, p, o = triple.subject, triple.predicate, triple.object
        identity = self._identity(analysis, speaker) or self._count(analysis, speaker) \
            or self._knows_kind(analysis, speaker)
        if identity:
            return identity
        if not s.asked and s.label == ROBOT and p == "see":
            return self._seen(analysis, o)
        if not s.asked and s.label == ROBOT and p == "know" and not o.asked:
            return self._know_person(self.voice.entity(o).label)
        if o.asked and analysis.act.value == "verb-question" and not s.asked and self._do_question(analysis):
            return self._yes_no(analysis, speaker)  # "does priya sing": anything she sings
        if s.asked or o.asked:
            return self._wh(analysis, speaker)
        if analysis.wh in matching.unanswerable_wh():
            return self._unknown(analysis, speaker)  # "Why does Bo like jazz?": no claim says why
        return self._yes_no(analysis, speaker)

    # --- claims ------------------------------------------------------------------------------

    def _person_claims(self, subject, predicate, obj, wh: str | None = None, object_asked: bool = False,
                       kind: str | None = None):
        """The claims people made (and her own facts) that answer a question (newest first).

        The exact pattern first; when it finds nothing, the claims the question reaches by the
        grammar's rules (`matching`): a predicate without its particle, an object said in fewer
        words, a relation such as job.
        """
        if subject is None and obj is None:
            found = self._open_claims(predicate, wh, object_asked)
        else:
            found = [a for a in self.brain.answer(subject, predicate, obj)
                     if not (a.object == NO_OBJECT and obj is not None)] \
                if predicate not in matching.asked_relations() else []
        if found and subject is not None and predicate and "-" not in predicate and wh in matching.wh_particles():
            # "Where do I study?" after "I study law at Leiden University": where, not what
            placed = [a for a in self._about(subject) if a.predicate != predicate
                      and matching.predicate_matches(predicate, wh, a.predicate, a.object, object_asked)]
            found = placed or found
        if found and (subject is not None or obj is not None) and predicate:
            # "What am I afraid of?" after "I am scared of spiders" and "I am afraid of dogs": a
            # feeling is one whichever of its words said it
            for same in matching.same_feelings(predicate):
                found += [a for a in self.brain.answer(subject, same, obj) if a not in found]
        if not found and (subject is not None or obj is not None):
            candidates = matching.candidate_predicates(predicate)
            if subject is not None:
                pool = self._about(subject)
            elif candidates is None:
                pool = []
            else:
                wanted = obj

                def keep(_s: str, p: str, o: str) -> bool:
                    return (wanted is None or matching.object_matches(wanted, o)) \
                        and matching.predicate_matches(predicate, wh, p, o, object_asked)

                # The objects the question names, by the words of their labels, when it names
                # one: reading every claim of a popular predicate is reading the brain.
                pool = self.brain.answer_any(candidates, keep=keep) if wanted is None \
                    else self._naming(candidates, wanted, keep)
            if predicate in matching.asked_relations() and predicate not in self.speech.grammar.words["relational_nouns"]:
                # "what do I do for a living": the object is part of the relation's words (not
                # "Is Ana my wife?": whom a relation holds is asked about)
                obj = None
            pool = [a for a in pool if obj is None or matching.object_matches(obj, a.object)]
            found = [a for a in pool if matching.predicate_matches(predicate, wh, a.predicate, a.object, object_asked)]
            if not found and matching.ANY in matching.asked_relations().get(predicate or "", []):
                found = pool
        kin = self._kin(predicate, obj or kind) if subject is not None else frozenset()
        named = self._kin(predicate, predicate) if subject is not None and not kin else frozenset()
        if kin or named:
            # "Do I have a son?", "How many children do I have?", "Who are my children?" after "We
            # have a son named Sami": having a relative is holding the relation, or one of the
            # relations below it (a son is a child: the ontology's sub-properties), of whoever it is.
            held = [a for a in self._about(subject) if (a.predicate in (kin or named) or morph.singular(a.predicate) in (kin or named))
                    and (kin or obj is None or matching.object_matches(obj, a.object))]
            found = found + [a for a in held if a not in found]
        else:
            held = []
        if kind and predicate not in matching.asked_relations():
            # The kind narrows the asked element ("which animal does Sven have", "which people are
            # from Jordan"); when nothing known is of that kind, what is known is the answer.
            # ("two daughters" are of a kind as "daughter" is: a child, when the ontology's
            # relations below child hold daughter)
            def side(a) -> str:
                label = a.subject if subject is None and obj is not None else a.object
                return matching.how_many(label)[1] if matching.counted(label) else label

            # A relative held by the relation is of the kind whatever their name says ("Sami").
            narrowed = [a for a in found if a in held or side(a) in kin or not matching.knows_kind_of(side(a))
                        or matching.is_a(side(a), kind)]
            found = narrowed or found
        found = [a for a in found if latest_by_source(a.mentions)]  # a person holds it (not taken back)
        told = [a for a in found if not all(m.source_kind == "self" for m in a.mentions)]
        if told and len(told) < len(found) and not all(self._functional(a.predicate) for a in found):
            found = told  # what people told her about herself comes first; a one-valued conflict shows both
        found.sort(key=_newest, reverse=True)
        self.beliefs.last_answer = found
        if found:
            self.beliefs.last_claim = (found[0].subject, found[0].predicate, found[0].object)
        return found

    def _kin(self, predicate: str | None, relative: str | None) -> frozenset[str]:
        """The relations that answer "have a RELATIVE" (or the relation itself: "who are my
        children"): the relation a relational noun names and those below it in the ontology
        (child: son, daughter); none for other verbs or nouns."""
        if not relative or predicate not in self.speech.grammar.words["possession_verbs"] and predicate != relative:
            return frozenset()
        noun = morph.singular(relative.casefold())
        if noun not in self.speech.grammar.words["relational_nouns"]:
            return frozenset()
        return self.brain.ontology.subproperties(noun)

    def _naming(self, candidates: list[str], wanted: str, keep) -> list:
        """The claims whose object the question names: by the words of its label ("stamps":
        old stamps) and, when it names a kind ("birds"), of the members of that kind the brain's
        kind index files, from a bounded read (an animal has thousands; whether there may be
        more is kept for the reply); without an index, by the words of every member of the kind."""
        keys = matching.kind_keys(wanted)
        of_kind = self.brain.answer_of_kinds(candidates, keys, KIND_READ, keep) if keys else None
        if of_kind is None:
            return self.brain.answer_naming(candidates, matching.object_word_specs(wanted), keep=keep)
        members, self._read_cut = of_kind
        named = self.brain.answer_naming(candidates, matching.object_word_specs(wanted, kinds=False), keep=keep)
        return list({a.claim: a for a in named + members}.values())

    def _open_claims(self, predicate: str | None, wh: str | None, object_asked: bool) -> list:
        """The claims answering a question that names neither subject nor object ("Who works?",
        "Who likes anything?"): any claim the predicate reaches, from a bounded read (a popular
        predicate has hundreds of thousands); whether there may be more is kept for the reply."""
        candidates = matching.candidate_predicates(predicate)
        if candidates is None:
            return []
        found, self._read_cut = self.brain.answer_some(
            candidates, OPEN_READ, keep=lambda _s, p, o: matching.predicate_matches(predicate, wh, p, o, object_asked))
        return found

    def _functional(self, predicate: str) -> bool:
        info = self.brain.ontology.predicate(predicate)
        return bool(info and info.functional)

    def _about(self, subject: str) -> list:
        """Everything said about a subject, read from the brain once per reply (the rules of
        `matching` then choose among them, for each predicate a question may reach)."""
        key = subject.casefold()
        if key not in self._about_cache:
            self._about_cache[key] = self.brain.answer(subject, None, None)
        return self._about_cache[key]

    def claim_lines(self, answer, speaker: str, yes: bool | None = None, when: bool = False) -> list[str]:
        """One claim with all its sources: who said it, together when they agree; a hedged claim
        reported hedged ("Tunde thinks that Amara works at a bank, but he is not sure").

        Args:
            yes: answer a yes/no question first ("Yes, …" when True, "No, …" when False).
            when: a "when" question: the claim with the time its source said it is done at
                ("Greta bakes bread every Sunday").
        """
        latest = latest_by_source(answer.mentions)
        groups: dict[tuple[Polarity, bool], list] = {}
        for m in sorted(latest.values(), key=lambda m: m.time or datetime.min):
            hedged = m.perspective.certainty is not Certainty.CERTAIN
            groups.setdefault((m.perspective.polarity, hedged), []).append(m)
        utterances = [m.utterance for m in sorted(answer.mentions, key=lambda m: m.time or datetime.min, reverse=True)
                      if m.utterance]
        said = matching.object_as_said(answer.object, utterances)
        perfect = matching.perfect_as_said(answer.predicate, utterances[:1])
        past = not perfect and matching.past_as_said(answer.predicate, utterances[:1])
        # going on as its sources agree it was said ("is visiting"); a claim they disagree on is
        # said as the claim itself ("Bram laughs, says Lenka")
        progressive = not past and len({m.perspective.polarity for m in answer.mentions}) == 1 \
            and matching.progressive_as_said(answer.predicate, utterances[:1])

        modal = None if perfect or past or self.voice.is_relation(answer.predicate) \
            or self.speech.is_attribute(answer.predicate) else matching.modal_as_said(answer.predicate, utterances[:1])

        time = matching.time_as_said(utterances, answer.object) if when else None

        def claim(negative: bool) -> str:
            if modal:  # "Kiwi can talk", as said (not "Kiwi talks")
                text = self.voice.modal_clause(answer.subject, modal, answer.predicate, answer.object, negative=negative,
                                               listener=speaker, said=said, written=utterances)
            else:
                text = self.voice.clause(answer.subject, answer.predicate, answer.object, negative=negative,
                                         listener=speaker, said=said, past=past, perfect=perfect, written=utterances,
                                         progressive=progressive)
            return f"{text} {time}" if time else text

        lines = []
        for polarity in {p for p, _ in groups}:
            if (polarity, True) in groups and (polarity, False) in groups:
                # one who was sure and one who was not: one answer naming both
                sure, unsure = groups.pop((polarity, False)), groups.pop((polarity, True))
                lines.append(self._said_and_hedged(claim(polarity is Polarity.NEGATIVE),
                                                   [self._who(m.source, speaker) for m in sure],
                                                   [self._who(m.source, speaker) for m in unsure], speaker))
        for (polarity, hedged), mentions in groups.items():
            # The listener is "you" among several sources and in a doubt of their own ("you think
            # that …"); alone, as before ("Bram likes cats, Selene said" to Selene).
            mine = len(mentions) > 1 or hedged
            sources = [self._who(m.source, speaker, speaker if mine else answer.subject) for m in mentions]
            text = claim(polarity is Polarity.NEGATIVE)
            if hedged:
                lines.append(self._hedged(text, sources, speaker))
                continue
            if len(groups) > 1:
                lines.append(self.say("answer_fact", claim=text) if any(m.source_kind == "self" for m in mentions)
                             else self.say("value_says", claim=text, source=join_names(sources)))
                continue
            if yes is not None:
                text = self.speech.yes_no(yes, text)
            if any(m.source_kind == "self" for m in mentions):
                lines.append(self.say("answer_fact", claim=text))  # her own fact: no one "said" it
                continue
            # Several who agree, the one it is about among them, or all of them heard here in this
            # session: a fact, known first-hand; else every source is named ("…, Ama and Sven said").
            here = {c for chats in self.beliefs.session_chats.values() for c in chats}
            if len(mentions) > 1 and (any(m.source.casefold() == answer.subject.casefold() for m in mentions)
                                      or all(m.chat in here for m in mentions)):
                lines.append(self.say("answer_fact", claim=text))
            elif len(mentions) == 1 and mentions[0].reporter \
                    and mentions[0].reporter.casefold() != mentions[0].source.casefold():
                # hearsay: the source, then who reported it ("…, Carla said, Lenka told me")
                lines.append(self.say("answer_reported", claim=text, source=sources[0],
                                      reporter=self._who(mentions[0].reporter, speaker)))
            else:
                lines.append(self.say("answer_said", claim=text, source=join_names(sources)))
        return lines

    def _hedged(self, claim: str, sources: list[str], speaker: str) -> str:
        """ "Tunde thinks that …, but he is not sure", "you think that …, but you are not sure"."""
        w = self.speech.grammar.dialogue_words["speech"]
        listener = self.speech.listener
        if len(sources) > 1 or sources[0] == listener:
            pronoun = listener if sources == [listener] else w["plural_subject"]
            think, be = w["think"], w["be_plural"]
        else:
            pronoun = self._pronouns(sources[0])[0]
            think, be = morph.third_person(w["think"]), w["be_third"]
        return self.say("answer_hedged", source=join_names(sources), think=think, claim=claim,
                        pronoun=pronoun, be=be)

    def _said_and_hedged(self, claim: str, sure: list[str], unsure: list[str], speaker: str) -> str:
        """ "Kofi plays the cello, Ama said; Sven thinks so too, but he is not sure." """
        w = self.speech.grammar.dialogue_words["speech"]
        listener = self.speech.listener
        if len(unsure) > 1 or unsure[0] == listener:
            pronoun = listener if unsure == [listener] else w["plural_subject"]
            think, be = w["think"], w["be_plural"]
        else:
            pronoun = self._pronouns(unsure[0])[0]
            think, be = morph.third_person(w["think"]), w["be_third"]
        return self.say("answer_said_and_hedged", claim=claim, source=join_names(sure),
                        hedged=join_names(unsure), think=think, pronoun=pronoun, be=be)

    def _all_claim_lines(self, answers, speaker: str, when: bool = False) -> list[str]:
        if len(answers) <= pages.PAGE:
            self.voice.read_classes(label for a in answers for label in (a.subject, a.object))
            return [line for group in self._attribute_groups(answers) for line in
                    (self.claim_lines(group[0], speaker, when=when) if len(group) == 1
                     else [self._values_line(group, speaker)])]
        # Many claims: a page of them, one a line, and the rest on request ("What else?").
        kept = list(answers)
        self.beliefs.paged = pages.Paged(
            "thing", len(kept), lambda start, count: self._all_claim_lines(kept[start:start + count], speaker), lines=True,
            at_least=self._read_cut)
        return self.beliefs.paged.next_page() + [self._lines_more(self.beliefs.paged)]

    def _attribute_groups(self, answers) -> list[list]:
        """The answers in order, those that give one attribute of one subject several values, all
        from the same sources and held as certain, together ("my children are called Lotte and
        Finn": one line for both names)."""
        groups: list[list] = []
        keys: dict[tuple, list] = {}
        for answer in answers:
            latest = latest_by_source(answer.mentions)
            plain = answer.polarity is Polarity.POSITIVE and all(
                m.perspective.certainty is Certainty.CERTAIN and m.source_kind == "person" for m in latest.values())
            key = (answer.subject.casefold(), answer.predicate, frozenset(s.casefold() for s in latest))
            if plain and self.speech.is_attribute(answer.predicate) and key in keys:
                keys[key].append(answer)
                continue
            groups.append([answer])
            if plain and self.speech.is_attribute(answer.predicate):
                keys[key] = groups[-1]
        return groups

    def _values_line(self, group: list, speaker: str) -> str:
        first = group[0]
        sources = [self._who(m.source, speaker, first.subject) for m in latest_by_source(first.mentions).values()]
        utterances = [m.utterance for a in group for m in a.mentions if m.utterance]
        values = [a.object for a in reversed(group)]
        if len(set(utterances)) == 1:
            # told together: in the order they were said ("Ana and Eva"), not the store's
            said = utterances[0].casefold()
            values.sort(key=lambda v: said.find(v.casefold()) % (len(said) + 1))
        text = self.voice.attribute_values(first.subject, first.predicate, values,
                                           listener=speaker, written=utterances)
        return self.say("answer_said", claim=text, source=join_names(sources))

    def _lines_more(self, paged: pages.Paged) -> str:
        n = paged.remaining
        if not n:
            return ""
        rest = f"{when.number_word(n)} more {morph.plural(paged.noun, n)}"
        return self.say("page_lines_at_least" if paged.at_least else "page_lines_more", rest=rest)

    def _who(self, source: str, speaker: str, subject: str | None = None) -> str:
        """The source as the listener hears it: "you" only when they spoke about themselves."""
        heard = self.voice.source_as_heard(source, speaker)
        if heard != source:
            return heard  # "your brother said"
        own = source.casefold() == speaker.casefold()
        # ... and about themselves or what is theirs ("Your sister is a nurse, you said.")
        about_them = subject is None or subject.casefold() == speaker.casefold() \
            or subject.casefold().startswith(speaker.casefold() + POSSESSIVE)
        return self.speech.listener if own and about_them else source

    def _wh(self, analysis, speaker: str) -> list[str]:
        t = analysis.triple
        predicate = None if t.predicate == "" or (t.predicate == "do" and "do" not in matching.asked_relations()) \
            else t.predicate
        subject, obj = self._named(self.voice.label(t.subject)), self._named(self.voice.label(t.object))
        relatives = self._relatives(subject, predicate) if t.object.asked else []
        described = subject
        subject, obj = self._relative(subject, predicate), self._relative(obj, predicate)
        # "Who works?": the question word asks for the subject; the object the parse leaves open
        # is not asked for.
        object_asked = t.object.asked and not t.subject.asked
        kind = matching.asked_noun(analysis.utterance)
        found = [a for r in relatives for a in self._person_claims(r, predicate, obj, wh=analysis.wh, object_asked=object_asked,
                                                                   kind=kind)] if len(relatives) > 1 else []
        found = found or self._person_claims(subject, predicate, obj, wh=analysis.wh, object_asked=object_asked, kind=kind)
        for alias in (self._aliases(subject) if not found and obj is None else []):
            # "How old is Amara?" when she was told "my daughter is five": the same person
            found = self._person_claims(alias, predicate, obj, wh=analysis.wh, object_asked=object_asked, kind=kind)
            if found:
                break
        for alias in (self._aliases(obj) if not found and obj and predicate
                      and predicate not in self.speech.grammar.words["name_predicate"] else []):
            # "Who loves Rex?" after "I love my dog" and "My dog is called Rex": the same one
            found = self._person_claims(subject, predicate, alias, wh=analysis.wh, object_asked=object_asked, kind=kind)
            if found:
                break
        if subject is not None:  # (what someone does now or did once: "Where did I live?")
            found = self._in_tense(found, predicate, analysis.utterance)
        if not found and described and POSSESSIVE in described and obj is None \
                and predicate in self.speech.grammar.words["name_predicate"]:
            # "What is my sister's name?" after "My sister Anna is a pilot": whom the relation holds
            owner, relation = _owner_and_relation(described)
            if self.voice.is_relation(relation.casefold()):
                found = self._held(owner, relation.casefold())
        if not found and predicate == "be" and subject and obj is None:
            relations = self._relations_of(subject, speaker)  # "Who is Takumi?": Kenji's brother
            if relations:
                return relations
        if not found:
            return self._own_lines(analysis, speaker, yes_no=False) or self._unknown(analysis, speaker)
        if analysis.wh == "whose" and t.predicate == "own":
            return [self._whose_line(a, speaker) for a in found if a.polarity is Polarity.POSITIVE] \
                or self._all_claim_lines(found, speaker)
        if predicate == "be" and subject and obj is None and analysis.wh in self._person_wh():
            # "Who is Lina?": who she is to someone she knows, then what she is
            return self._relations_of(subject, speaker) + self._all_claim_lines(found, speaker)
        # "What do I like?" asks for what one likes, "What do I not like?" for what not: what was
        # denied answers it only when nothing was said the way it asks
        wanted = Polarity.NEGATIVE if analysis.perspective.polarity < 0 else Polarity.POSITIVE
        return self._all_claim_lines([a for a in found if a.polarity is wanted] or found, speaker,
                                     when=self._when_asked(analysis))

    def _when_asked(self, analysis) -> bool:
        """A question asking for a time ("when", a place word that is no location's: not "where")."""
        words = self.speech.grammar.words
        return analysis.wh in words["wh_place"] and analysis.wh not in words["wh_location"]

    def _relative(self, label: str | None, predicate: str | None = None) -> str | None:
        """ "my girlfriend" as the person named so ("My girlfriend Eva …": Eva), "my dog" as the
        one called so ("My dog is called Max", "my dog Max"), when nothing but a name is known of
        the description itself (and the question does not ask for the name); else the label."""
        if not label or POSSESSIVE not in label:
            return label
        name = next(iter(self.speech.grammar.words["name_predicate"]))
        about = self._about(label)
        if any(a.predicate != name for a in about) or (about and predicate == name):
            return label
        owner, relation = _owner_and_relation(label)
        named = self._held(owner, relation)
        if not named and predicate != name:
            named = sorted((a for a in about if _holds(a)), key=_newest, reverse=True)
        return named[0].object if named else label

    def _held(self, subject: str | None, predicate: str | None, obj: str | None = None) -> list:
        """The claims someone holds (not taken back) that match, newest first."""
        return sorted((a for a in self.brain.answer(subject, predicate, obj) if _holds(a)), key=_newest, reverse=True)

    def _aliases(self, label: str | None) -> list[str]:
        """The other ways she knows someone by, through their name: for "my daughter", the one so
        called ("Amara"), for "Amara", whose she is ("Chidi's daughter"); each once, newest first."""
        if not label:
            return []
        name = next(iter(self.speech.grammar.words["name_predicate"]))
        if POSSESSIVE in label:
            found = [a.object for a in self._held(label, name) + self._held(*_owner_and_relation(label))]
        else:
            found = [a.subject for a in self._held(None, name, label) if POSSESSIVE in a.subject]
        return [a for a in dict.fromkeys(found) if a.casefold() != label.casefold()]

    @staticmethod
    def _in_tense(found: list, predicate: str | None, question: str) -> list:
        """ "Where do I live?": what is so now, when she was told of that too (not "You lived in
        Rome"); "Where did I live?": what was so once, when she was told of that."""
        if not predicate or len(found) < 2:
            return found
        past = matching.past_as_said(predicate, [question])

        def said_past(answer) -> bool:
            latest = max(answer.mentions, key=lambda m: m.time or datetime.min, default=None)
            return bool(latest and latest.utterance) and matching.past_as_said(answer.predicate, [latest.utterance])

        kept = [a for a in found if said_past(a) == past]
        return kept or found

    def _relatives(self, label: str | None, predicate: str | None) -> list[str]:
        """ "my brothers" as the people who are so ("Your brothers are Tom and Max"), each one, when
        nothing but their names is known of the description itself; else none."""
        if not label or POSSESSIVE not in label or predicate in self.speech.grammar.words["name_predicate"] \
                or self._about(label):
            return []
        owner, relation = _owner_and_relation(label)
        named = self._held(owner, "-".join(morph.singular(w) for w in relation.split("-")))
        return list(dict.fromkeys(a.object for a in sorted(named, key=_newest)))

    @staticmethod
    def _named(label: str | None) -> str | None:
        """The label a question names, None for an indefinite pronoun ("someone", "anything"):
        any entity answers there."""
        return None if matching.indefinite(label) else label

    def _relations_of(self, person: str, speaker: str) -> list[str]:
        """Who someone is to the people the brain knows: the family and work relations (ontology
        sub-properties) that have them as their object."""
        ontology = self.brain.ontology
        name = next(iter(self.speech.grammar.words["name_predicate"]))
        lines = []
        for answer in self.brain.answer(None, None, person):
            holder, relation = answer.subject, answer.predicate
            described = relation == name and POSSESSIVE in holder
            if described:
                # "My wife's name is Anna": Anna is my wife; "Its name is Kiko" of Marta's parrot:
                # Kiko is Marta's parrot (a pet or thing described is whom its name names, too)
                holder, _, relation = (part.strip() for part in holder.rpartition(POSSESSIVE))
                relation = "-".join(relation.casefold().split())
            info = ontology.predicate(relation)
            if not described and (info is None or info.parent is None) and not self._person_relation(relation):
                continue
            latest = latest_by_source(answer.mentions)
            if not latest:
                continue
            source = next(iter(latest.values())).source
            owner = (self.speech.grammar.dialogue_words["speech"]["listener_possessive"]
                     if holder.casefold() == speaker.casefold() else f"{holder}'s")
            line = self.say("relation_of", person=person, owner=owner, relation=relation.replace("-", " "),
                            source=self._who(source, speaker))
            if line not in lines:
                lines.append(line)
        return lines

    def _person_relation(self, relation: str) -> bool:
        """A relational noun that names a person, the ontology's or not ("girlfriend", "boss")."""
        from leolani_cli.lexicon.kinds import noun_is_a

        return relation in self.speech.grammar.words["relational_nouns"] \
            and noun_is_a(relation.split("-")[-1], "person", first_sense=True)

    def _topic_last_claim(self, analysis, speaker: str) -> list[str]:
        """ "Is that true?", "Do you believe that?": the last claim talked about, with its sources."""
        last = self.beliefs.last_claim
        found = self._person_claims(*last) if last else []
        if not found:
            return [self.say("who_said_nobody")]
        return self.claim_lines(found[0], speaker, yes=found[0].polarity is Polarity.POSITIVE)

    def _who_said(self, analysis, speaker: str) -> list[str]:
        """ "Who told you that (P)?": who holds P, or the last claim talked about."""
        t = analysis.triple
        if t is not None:
            found = self._person_claims(self.voice.label(t.subject), t.predicate, self.voice.label(t.object))
        else:
            last = self.beliefs.last_statement
            found = list(self.previous_answer[:1]) or (
                self._person_claims(last[0].triple.subject.label, last[0].triple.predicate, last[0].triple.object.label)
                if last else [])
        sources: list[str] = []
        for answer in found[:1]:
            sources = [self._who(m.source, speaker) for m in latest_by_source(answer.mentions).values()]
        if not sources:
            return [self.say("who_said_nobody")]
        return [self.say("who_said", sources=join_names(sources))]

    def _whose_line(self, answer, speaker: str) -> str:
        """ "It is your bike, you said.", "It is Aiko's bike, Aiko said."."""
        latest = latest_by_source(answer.mentions)
        sources = join_names([self._who(m.source, speaker, answer.subject) for m in latest.values()])
        return self.say("whose", owner=self._owner(answer.subject, speaker), thing=display_label(answer.object, False),
                        source=sources)

    def _unknown(self, analysis, speaker: str) -> list[str]:
        """Nothing to answer with: "I don't know where Priya lives" when the question is about
        what she knows of, else an honest "I cannot answer 'why is the sky blue' yet" (never a
        template filled with a parse she is not sure of)."""
        t = analysis.triple
        g = self.speech.grammar.words
        first = analysis.utterance.split()[0].strip("?!.,").casefold() if analysis.utterance.split() else ""
        modal = first in self.speech.grammar.modals
        subject = self.voice.label(t.subject)
        if modal and analysis.wh is None and subject:
            # "Can you juggle?": I don't know whether I can juggle (the modal kept, its verb bare)
            obj = self.voice.label(t.object) or NO_OBJECT
            clause = self.voice.modal_clause(subject, first, t.predicate, obj, listener=speaker,
                                             said=matching.object_as_said(obj, [analysis.utterance]),
                                             written=[analysis.utterance])  # "whether Kiwi can swim"
            return [self.say("answer_unknown",
                             question=f"{self.speech.grammar.dialogue_words['embedded']['whether']} {clause}")]
        labels = [self.voice.label(e) for e in (t.subject, t.object) if not e.asked]
        labels = [l for l in labels if l and l != NO_OBJECT]
        named = {w.strip("?!.,'").casefold() for w in analysis.utterance.split()[1:] if w[:1].isupper()}
        # ("anyone" names no one she must know of: "I don't know whether anyone likes tea.")
        def known(l: str) -> bool:
            # ("your dog", "Lenka's dog": what someone she knows of has is known of too)
            return bool(_robot(l) or matching.indefinite(l) or self.people.known_name(l) or self.brain.is_friend(l)
                        or self.brain.knows(l) or l.casefold() == speaker.casefold() or l.split()[0].casefold() in named
                        or POSSESSIVE in l and known(l.rpartition(POSSESSIVE)[0].strip()))

        about_known = all(known(l) for l in labels[:1])
        if about_known and subject and t.predicate in g["age_predicate"] and t.object.asked:
            # "How old is Lucia?": I don't know how old Lucia is
            return [self.say("answer_unknown", question=self.speech.age_question(
                subject, listener=speaker, robot=ROBOT, proper=self.voice._proper([analysis.utterance])))]
        if modal or analysis.wh in g["manner_wh"] or analysis.wh in matching.unanswerable_wh() or not about_known:
            return [self.say("cannot_answer", question=analysis.utterance.strip().rstrip("?!.").strip())]
        return [self.say("answer_unknown", question=self._embedded(analysis, speaker))]

    def _embedded(self, analysis, speaker: str) -> str:
        """The question as a clause for "I don't know …": the asked element left out."""
        t = analysis.triple
        obj = self.voice.label(t.object)
        subject = self.voice.label(t.subject)
        if subject and not t.subject.asked and not matching.indefinite(subject):
            # a name keeps the capitals the question wrote it with
            subject = matching.object_as_said(subject, [analysis.utterance]) or subject
            subject = subject if subject[:1].isupper() else self.voice.label(t.subject)
        elif subject and matching.indefinite(subject):
            subject = subject.casefold()  # "whether anyone likes tea": a pronoun, no name
        return self.voice.embedded_question(
            analysis.wh, subject, t.predicate, obj, listener=speaker,
            past=matching.past_as_said(t.predicate, [analysis.utterance]),
            said=matching.object_as_said(obj, [analysis.utterance]) if obj and obj != NO_OBJECT else None,
            written=[analysis.utterance])

    def _do_question(self, analysis) -> bool:
        """A yes/no question with "do" or a modal and no wh-word in it ("does Priya sing", "can
        Kiwi talk", not "do you know where I am from")."""
        words = [w.strip("?!.,").casefold() for w in analysis.utterance.split()]
        g = self.speech.grammar.words
        return bool(words) and (words[0] in g["do_support"] or words[0] in self.speech.grammar.modals) \
            and not any(w in g["wh_words"] for w in words)

    def _yes_no(self, analysis, speaker: str) -> list[str]:
        t = analysis.triple
        subject, obj = self._named(self.voice.label(t.subject)), self._named(self.voice.label(t.object))
        if t.predicate != "be":  # ("Is my sister Ana?" asks the relation itself)
            subject, obj = self._relative(subject, t.predicate), self._relative(obj, t.predicate)
        found = self._person_claims(subject, t.predicate, obj)
        if not found and t.predicate not in self.speech.grammar.words["name_predicate"]:
            # "Do I love Rex?" after "I have a dog named Rex. I love my dog.": a relative or pet
            # described and its name are one ("my dog" is Rex), whichever the claim was told of
            found = next((f for f in (
                *(self._person_claims(subject, t.predicate, alias) for alias in self._aliases(obj)),
                *(self._person_claims(alias, t.predicate, obj) for alias in self._aliases(subject))) if f), [])
        if not found and t.predicate == "be" and subject and POSSESSIVE in subject and obj:
            # "is your best friend Selene", "is Priya Ravi's sister": the owner's attribute, as
            # "Priya is Ravi's sister" stored it (ravi sister priya)
            owner, _, attribute = subject.rpartition(POSSESSIVE)
            found = self._person_claims(owner.strip(), attribute.strip().replace(" ", "-"), obj)
        stronger, opposite = matching.feeling_predicates(t.predicate)
        if found:
            answer = found[0]
            # A wh-word asking for no element ("Where do I like hiking?") is answered with what
            # she knows, not with "yes".
            yes = answer.polarity is Polarity.POSITIVE if analysis.wh is None else None
            against = self._felt(subject, opposite, obj) if answer.polarity is Polarity.POSITIVE else []
            if against:
                # "Do I like skiing?", told so by one and "I hate skiing" by another: both, surprised
                return [self.say("surprised"), *self.claim_lines(answer, speaker), *self.claim_lines(against[0], speaker)]
            return self.claim_lines(answer, speaker, yes=yes, when=self._when_asked(analysis))
        for predicates, yes in ((stronger, True), (opposite, False)):
            felt = self._felt(subject, predicates, obj)
            if felt:
                answer = felt[0]
                return self.claim_lines(answer, speaker, yes=(answer.polarity is Polarity.POSITIVE) == yes)
        return self._own_lines(analysis, speaker, yes_no=True) or self._kind_answer(analysis, speaker) or \
            self._other_value(analysis, speaker) or self._unknown(analysis, speaker)

    def _felt(self, subject: str | None, predicates: list[str], obj: str | None) -> list:
        """What people said the subject feels, with one of these predicates, towards the object."""
        return [a for a in (self._about(subject) if subject and predicates else [])
                if a.predicate in predicates and matching.object_matches(obj, a.object)
                and latest_by_source(a.mentions) and any(m.source_kind == "person" for m in a.mentions)]

    def _holder_yes_no(self, analysis, speaker: str) -> list[str]:
        """ "Is Sven sure that Kofi plays the cello?", "Does Sven think that ...?": answered from
        Sven's own mention of the claim, with its perspective ("No, Sven thinks that …, but he is
        not sure."); a question of certainty ("sure", "certain") is a yes only when he was."""
        t = analysis.triple
        subject, obj = self.voice.label(t.subject), self.voice.label(t.object)
        holder = analysis.holder.casefold()
        certainty_asked = any(c in self.speech.grammar.certainty_adjectives for c in analysis.cues)
        for answer in self._person_claims(subject, t.predicate, obj):
            mine = [m for m in latest_by_source(answer.mentions).values() if m.source.casefold() == holder]
            if not mine:
                continue
            m = mine[0]
            negative = m.perspective.polarity is Polarity.NEGATIVE
            said = matching.object_as_said(answer.object, [m.utterance] if m.utterance else [])
            text = self.voice.clause(answer.subject, answer.predicate, answer.object, negative=negative,
                                     listener=speaker, said=said)
            source = self._who(m.source, speaker)
            hedged = m.perspective.certainty is not Certainty.CERTAIN
            yes = (negative == (analysis.perspective.polarity < 0)) and not (certainty_asked and hedged)
            if not hedged:
                return [self.say("answer_said", claim=self.speech.yes_no(yes, text), source=source)]
            line = self._hedged(text, [source], speaker)  # starts with the source: a name keeps its capital
            return [self.speech.yes_no(yes, line if line.startswith(source) else line[:1].lower() + line[1:])]
        claim = self.voice.clause(subject or "", t.predicate, obj or "", listener=speaker,
                                  said=matching.object_as_said(obj or "", [analysis.utterance]))
        return [self.say("holder_not_said", holder=self._who(analysis.holder, speaker), claim=claim)]

    def _holder_wh(self, analysis, speaker: str) -> list[str]:
        """ "Where does Anna think Bram lives?": what Anna said of it, as she holds it now, with her
        perspective ("Anna thinks that Bram lives in Paris, but she is not sure"), whatever others
        said; when she said nothing of it, that she did not tell her."""
        t = analysis.triple
        holder = analysis.holder.casefold()
        subject, obj = self._named(self.voice.label(t.subject)), self._named(self.voice.label(t.object))
        object_asked = t.object.asked and not t.subject.asked
        lines = []
        for answer in self._person_claims(subject, t.predicate or None, obj, wh=analysis.wh, object_asked=object_asked):
            mine = [m for m in latest_by_source(answer.mentions).values() if m.source.casefold() == holder]
            if not mine:
                continue
            m = mine[0]
            said = matching.object_as_said(answer.object, [m.utterance] if m.utterance else [])
            text = self.voice.clause(answer.subject, answer.predicate, answer.object, listener=speaker, said=said,
                                     negative=m.perspective.polarity is Polarity.NEGATIVE)
            source = self._who(m.source, speaker)
            lines.append(self._hedged(text, [source], speaker) if m.perspective.certainty is not Certainty.CERTAIN
                         else self.say("answer_said", claim=text, source=source))
        if lines:
            return lines
        return [self.say("holder_not_told", holder=self._who(analysis.holder, speaker),
                         question=self._embedded(analysis, speaker))]

    def _other_value(self, analysis, speaker: str) -> list[str]:
        """ "Does Omar live in Haarlem?" when he lives in Leiden: a one-valued predicate (the
        ontology's functional ones) with another value is a no, with that value and its source."""
        t = analysis.triple
        subject, obj = self.voice.label(t.subject), self.voice.label(t.object)
        if not subject or not obj or t.object.asked:
            return []
        others = [a for a in self._about(subject) if self.brain.ontology.is_functional(a.predicate)
                  and matching.predicate_matches(t.predicate, None, a.predicate, a.object, False)
                  and a.polarity is Polarity.POSITIVE and not matching.object_matches(obj, a.object)
                  and any(m.source_kind == "person" for m in a.mentions)]
        return [line for a in others[:1] for line in self.claim_lines(a, speaker, yes=False)]

    def _known_of_kind(self, noun: str) -> list[str]:
        """The things of a kind (WordNet's) that people told her of: subjects and objects of claims."""
        labels: dict[str, str] = {}
        for answer in self.brain.answer(None, None, None):
            if not any(m.source_kind == "person" for m in answer.mentions):
                continue
            for label in (answer.subject, answer.object):
                if label and label != NO_OBJECT and matching.knows_kind_of(label) and matching.is_a(label, noun):
                    labels.setdefault(label.casefold(), label)
        return sorted(labels.values(), key=str.casefold)

    def _knows_kind(self, analysis, speaker: str) -> list[str] | None:
        """ "Do you know any cities?", "Which animals do you know about?", "Do you know anyone
        from Togo?": what she heard of, of that kind or from that place."""
        t = analysis.triple
        if not _robot(self.voice.label(t.subject)) or t.predicate.partition("-")[0] not in matching.knowing_predicates():
            return None
        words = matching.content_words(self.voice.label(t.object)) if not t.object.asked else []
        g = self.speech.grammar.words
        if words and words[0] in matching.anyone_words():
            if len(words) > 2 and words[1] in g["prepositions"]:
                names = self.brain.subjects_with(f"be-{words[1]}", " ".join(words[2:]))
                if names:
                    return [self.say("know_people", names=join_names(names))]
                place = " ".join(words[2:])
                return [self.say("know_nobody_from", preposition=words[1],
                                 place=matching.object_as_said(place, [analysis.utterance]) or self._label_text(place))]
            return None
        noun = (matching.asked_noun(analysis.utterance) if t.object.asked else " ".join(words)) or ""
        if not noun or self.people.known_name(noun) or self.brain.is_friend(noun) \
                or not matching.knows_kind_of(noun):
            return None
        known = self._known_of_kind(noun)
        if not known:
            return [self.say("count_known_none", kind=noun)]
        return [self.say("know_things", things=join_names([self._label_text(k) for k in known]))]

    def _label_text(self, label: str) -> str:
        return display_label(label, self.voice.is_proper(label))

    def _kind_answer(self, analysis, speaker: str) -> list[str]:
        """ "Is a wombat an animal?", "Is Lisbon a country?": what WordNet says kinds are."""
        t = analysis.triple
        subject, obj = self.voice.label(t.subject), self.voice.label(t.object)
        if t.predicate != "be" or not subject or not obj or not matching.knows_kind_of(subject) \
                or not matching.knows_kind_of(obj) or self.people.known_name(subject) or self.brain.is_friend(subject) \
                or written_as_name(obj, [analysis.utterance]):
            return []  # ("Is Bob my child?": Bob is a name, no kind of thing)
        yes = matching.is_a(subject, obj)
        said = matching.object_as_said(obj, [analysis.utterance])
        clause = self.voice.clause(subject, "be", obj.casefold(), negative=not yes, listener=speaker, said=said)
        return [self.say("kind_yes" if yes else "kind_no", claim=clause)]

    # --- who she is and who is speaking ----------------------------------------------------------

    def _owner(self, label: str, speaker: str) -> str:
        """Whose name it is, as the listener hears it: "your", "my", "Mei's"."""
        w = self.speech.grammar.dialogue_words["speech"]
        if label.casefold() == speaker.casefold():
            return w["listener_possessive"]
        if label.casefold() == ROBOT:
            return w["robot_possessive"]
        return f"{self.people.known_name(label) or display_label(label, True)}{POSSESSIVE}"

    def _name_of(self, label: str, speaker: str) -> str | None:
        """The name of the one a label stands for: hers, the speaker's, a person she knows."""
        if label.casefold() == ROBOT:
            return self.brain.entity_label(ROBOT)  # her instance's label, in the brain
        if label.casefold() == speaker.casefold():
            return speaker
        return self.people.known_name(label) or (label if self.brain.is_friend(label) else None)

    def _identity(self, analysis, speaker: str) -> list[str] | None:
        """Names and who someone is: "What is my name?", "Is your name Leolani?", "Are you called
        Sophia?", "Do you know my name?", "Who am I?", "Who are you?", "Do you remember me?"."""
        t = analysis.triple
        names = matching.name_predicates()
        subject, obj = self.voice.label(t.subject), self.voice.label(t.object)
        owner, asked_name = None, None
        if t.predicate in names and subject:
            owner, asked_name = subject, obj  # "what is my name", "are you called sophia"
        elif t.predicate == "be" and subject and subject.casefold().endswith(f"{POSSESSIVE} {names[0]}"):
            owner, asked_name = subject.rsplit(POSSESSIVE, 1)[0], obj  # "is my name priya"
        elif _robot(subject) and (t.predicate in matching.knowing_predicates()
                                  or t.predicate in matching.remembering_predicates()) and obj \
                and obj.casefold().endswith(f"{POSSESSIVE} {names[0]}"):
            owner = obj.rsplit(POSSESSIVE, 1)[0]  # "do you know my name", "do you remember my name"
        if owner is not None:
            name = self._name_of(owner, speaker)
            if name is None:
                return None
            line = self.say("name_is", owner=self._owner(owner, speaker), name=name)
            if asked_name is None:
                return [line]
            return [self.speech.yes_no(asked_name.casefold() == name.casefold(), line[:1].lower() + line[1:])]
        if t.predicate == "be" and t.object.asked and subject and analysis.wh in (None, *self._person_wh()):
            if subject.casefold() == speaker.casefold():
                return [self.say("you_are", name=speaker)]  # "who am I", "do you know who I am"
            claims = self._person_claims(ROBOT, "be", None) if _robot(subject) else []
            if _robot(subject) and all(_own(a) for a in claims):
                # "Who are you?": her name and what she is, from her own facts in the brain
                kinds = [a.object for a in claims if a.polarity is Polarity.POSITIVE]
                return [self.say("i_am", name=self.brain.entity_label(ROBOT), kind=kinds[0] if kinds else "robot")]
            known = self.people.known_name(subject) or (display_label(subject, True) if self.brain.knows(subject)
                                                         and not _robot(subject) and analysis.wh in self._person_wh()
                                                         else None)
            if known and analysis.wh and not self._person_claims(known, "be", None):
                # "who is Mei": who she is to the people she knows ("Kenji's brother"), else whom
                # she knows her as
                return self._relations_of(known, speaker) or self._know_person(known)
        if _robot(subject) and t.predicate in matching.remembering_predicates() and obj \
                and obj.casefold() == speaker.casefold():
            if self.brain.chat_count(speaker) > 1 or self.brain.is_friend(speaker):
                line = self.say("you_are", name=speaker)
                return [self.speech.yes_no(True, line[:1].lower() + line[1:])]
            return [self.say("not_met", name=speaker)]
        return None

    def _person_wh(self) -> list[str]:
        return list(self.speech.grammar.words.get("wh_person", []))

    def _own_lines(self, analysis, speaker: str, yes_no: bool) -> list[str]:
        """ "Are you a penguin?": what she is (her own facts, in the brain) is all she is, so a
        kind she is not is a no, with what she is."""
        t = analysis.triple
        subject, obj = self.voice.label(t.subject), self.voice.label(t.object)
        if not (yes_no and _robot(subject) and t.predicate == "be"):
            return []
        kinds = [a for a in self.brain.answer(ROBOT, "be", None) if _own(a) and a.polarity is Polarity.POSITIVE]
        if not kinds:
            return []
        utterances = [m.utterance for m in kinds[0].mentions if m.utterance]
        denied = self.voice.clause(subject, "be", (obj or "").casefold(), negative=True, listener=speaker,
                                   said=matching.object_as_said(obj or "", [analysis.utterance]))
        what = self.voice.clause(kinds[0].subject, "be", kinds[0].object, listener=speaker,
                                 said=matching.object_as_said(kinds[0].object, utterances))
        return [self.speech.yes_no(False, f"{denied}, {what}") + "."]

    # --- perception --------------------------------------------------------------------------

    def _seen_of_kind(self, noun: str | None) -> list[LabelSummary]:
        """The objects she saw that are ``noun``s, by winning label: by label, or by WordNet's
        kinds (a heron is a bird), the label seen last first; every object she saw for None. The
        labels said of objects and how many objects each wins are kept as she sees them, so
        this costs the labels, not their objects (`Brain.seen_by_label`)."""
        if noun and self._no_kind(noun):
            noun = None  # "things", "anything"
        if noun:
            want = matching.content_words(noun)
            matches = lambda label: matching.content_words(label) == want or matching.is_a(label, noun)  # noqa: E731
            labels = [iri for iri, text in self.brain.object_labels().items() if matches(text)]
            return [s for s in self.brain.seen_by_label(labels) if matches(s.label)]
        return seen_labels.by_label(self.brain.seen(), lambda o: o.label)

    def _no_kind(self, noun: str) -> bool:
        """Whether the noun names no kind of thing ("things", "anything": the grammar's general nouns)."""
        words = matching.content_words(noun)
        return bool(words) and set(words) <= set(self.speech.grammar.words["general_nouns"])

    def _every_kind(self, noun: str | None) -> bool:
        """Whether every label said of an object is a ``noun`` ("thing", "object"): then what
        she saw of that kind is everything she saw."""
        labels = self.brain.object_labels().values()
        return noun is None or bool(labels) and all(matching.is_a(label, noun) for label in labels)

    def _things(self, seen: list[LabelSummary]) -> str:
        """Objects by label as a list, each label once with how many there were: "two goats and a hen"."""
        counts: dict[str, int] = {}
        for s in seen:
            key = s.label.casefold()
            counts[key] = counts.get(key, 0) + s.count
        labels: list[str] = []
        for s in seen:
            if s.label.casefold() in {l.casefold() for l in labels}:
                continue
            labels.append(s.label)
        return join_names([with_article(l) if counts[l.casefold()] == 1
                           else f"{when.number_word(counts[l.casefold()])} {morph.plural(display_label(l, False))}"
                           for l in labels])

    def _seen(self, analysis, obj) -> list[str]:
        if not obj.asked:
            label = obj.label
            found = self._seen_of_kind(label)
            if analysis.wh in self.speech.grammar.words["wh_place"] and found and found[0].last_seen:
                return [self.say("last_saw", label=label,
                                 when=when.when_said(self.speech, found[0].last_seen, self.clock.now()))]
            if found and any(matching.content_words(s.label) != matching.content_words(label) for s in found):
                return [self.say("have_seen_things", things=self._things(found))]  # "any fruit": a banana
            if not found and self._no_kind(label):
                return [self.say("never_seen_anything")]  # "have you seen anything?"
            return [self.say("have_seen" if found else "never_seen", label=label)]
        noun = matching.asked_noun(analysis.utterance) or asked_kind(analysis.utterance, self.brain.ontology)
        if self._every_kind(noun) and (count := self.brain.seen_count()) > pages.PAGE:
            # Everything she saw, and it is long: how many, the few seen last, the rest on request.
            kind = noun or "thing"
            read = lambda start, n: [with_article(o.label) for o in self.brain.seen_page(start, n)]  # noqa: E731
            self.beliefs.paged = pages.Paged(kind, count, read)
            return [self.say("saw_many", things=self._counted(count, kind),
                             names=join_names(self.beliefs.paged.next_page()))]
        objects = self._seen_of_kind(noun)
        if not objects:
            if not noun or self._no_kind(noun):
                return [self.say("saw_nothing_at_all")]  # "What can you see?": not "any things"
            return [self.say("saw_nothing", kind=noun)]
        return [self.say("saw_list", things=self._things(objects))]

    # --- counting ------------------------------------------------------------------------------

    def _count(self, analysis, speaker: str) -> list[str] | None:
        """ "How many X …?": things seen (each object once), people who …, things someone …."""
        words = [w.strip("?!.,").casefold() for w in analysis.utterance.split()]
        g = self.speech.grammar.words
        if len(words) < 3 or words[0] not in g["manner_wh"] or words[1] not in g["quantity_words"]:
            return None
        t = analysis.triple
        noun = morph.singular(words[2])
        phrase = words[2:]
        end = next((i for i, w in enumerate(phrase) if i > 0 and (w in g["auxiliaries"] or w in self.speech.grammar.modals)),
                   len(phrase))
        extra = phrase[1:end]  # "people | from ghana"
        subject, obj = self.voice.label(t.subject), self.voice.label(t.object)
        noun = matching.asked_noun(analysis.utterance) or noun
        if _robot(subject) and t.predicate == "see":
            if self._every_kind(noun) and (count := self.brain.seen_count()) > pages.PAGE:
                return [self.say("saw_count", things=self._counted(count, noun))]  # kept: nothing read
            objects = self._seen_of_kind(noun)
            if not objects:
                return [self.say("saw_nothing", kind=noun)]
            return [self.say("saw_count", things=self._counted(sum(s.count for s in objects), noun))]
        noun = matching.asked_noun(analysis.utterance) or noun
        people = matching.is_a(noun, "person") or matching.is_a(noun, "people")
        if extra and extra[0] in g["prepositions"] and people:
            predicate, place = f"be-{extra[0]}", " ".join(extra[1:])
            count = self.brain.count_subjects_with(predicate, place)
            if count > pages.PAGE:  # how many (kept), a page of them, the rest on request: each page read when said
                read = self.brain.subjects_reader(predicate, place)
                self.beliefs.paged = pages.Paged(morph.singular(noun), count, read, pages.PAGE)
                return [self.say("count_known_many", things=self._counted(count, noun), names=join_names(read(0, pages.PAGE)))]
            return [self._count_line(self.brain.subjects_with(predicate, place), noun)]
        rest = phrase[end:]
        if "who" in rest and people:  # "how many people do you know who live in tromsø"
            inner = understand(" ".join(rest[rest.index("who"):]), make_context(speaker=speaker, robot=ROBOT))
            if inner.triple is not None:
                it = inner.triple
                found = self._person_claims(None, it.predicate, self.voice.label(it.object))
                return [self._count_line(sorted({a.subject for a in found if a.polarity is Polarity.POSITIVE}), noun)]
        if _robot(subject) and people and t.predicate not in ("know", "have"):
            return [self._count_line(list(self.brain.chats_per_partner()), noun)]  # "have you talked to"
        if t.subject.asked:
            found = self._person_claims(None, t.predicate, obj)
            names = sorted({a.subject for a in found if a.polarity is Polarity.POSITIVE}, key=str.casefold)
            return [self._count_line(names, noun)]
        if subject and t.object.asked:
            found = [a for a in self._person_claims(subject, t.predicate, None, object_asked=True,
                                                    kind=None if matching.content_words(noun)[0] in matching.part_words() else noun)
                     if a.polarity is Polarity.POSITIVE]
            counted = [a for a in found if matching.counted(a.object)]
            groups = {matching.how_many(a.object)[1]: a for a in counted}

            def group_of(a) -> str | None:  # the counted group a named relative is one of
                return next((g for g in groups if morph.singular(a.predicate) == g or matching.object_matches(g, a.object)),
                            None)

            named = [a for a in found if a not in counted]
            if len(counted) == 1 and morph.singular(noun) in groups and all(group_of(a) for a in named) \
                    and _how_many(counted[0].object) >= len(named):
                # "I have three sisters" (and those of them named: "..., Ana and Eva")
                return self.claim_lines(counted[0], speaker)
            if counted:
                # counted and named together: "three children: Tim and two daughters", or the
                # names when they are all of a group ("two children: Isla and Wren")
                items, total = [self._said_object(a) for a in named if group_of(a) is None], 0
                total = len(items)
                for g, claim_of in groups.items():
                    inside = [a for a in named if group_of(a) == g]
                    n = _how_many(claim_of.object)
                    items += [self._said_object(a) for a in inside] if len(inside) >= n else [self._said_object(claim_of)]
                    total += max(n, len(inside))
                claim = self.voice.clause(subject, t.predicate, self._counted(total, noun), listener=speaker)
                return [self.say("count_claims", claim=claim, items=join_names(items))]
            if not found:
                return [self.say("count_none", claim=self.voice.clause(subject, t.predicate, morph.plural(noun),
                                                                         negative=True, listener=speaker))]
            objects = join_names([self._said_object(a) for a in found])
            claim = self.voice.clause(subject, t.predicate, self._counted(len(found), noun), listener=speaker)
            return [self.say("count_claims", claim=claim, items=objects)]
        if _robot(subject) and people:
            count = self.brain.friend_count()
            if count > pages.PAGE:  # how many, a page of them, the rest on request: each page read when said
                self.beliefs.paged = pages.Paged(morph.singular(noun), count, self.brain.friends_page, pages.PAGE)
                return [self.say("count_known_many", things=self._counted(count, noun),
                                 names=join_names(self.brain.friends_page(0, pages.PAGE)))]
            return [self._count_line(self.brain.friends(), noun)]
        return None

    @staticmethod
    def _said_object(answer) -> str:
        """A claim's object as its sources said it ("two daughters"), else its label."""
        return matching.object_as_said(answer.object, [m.utterance for m in answer.mentions if m.utterance]) or answer.object

    def _counted(self, n: int, noun: str) -> str:
        """ "two goats", "one language", "15 people": small numbers in words, the noun agreeing."""
        return f"{when.number_word(n)} {morph.plural(noun, n)}"

    def _count_line(self, names: list[str], noun: str) -> str:
        if not names:
            return self.say("count_known_none", kind=noun)
        if len(names) > pages.PAGE:  # how many, the first few, and the rest on request
            self.beliefs.paged = pages.of_items(names, morph.singular(noun), pages.PAGE)
            return self.say("count_known_many", things=self._counted(len(names), noun),
                            names=join_names(names[:pages.PAGE]))
        return self.say("count_known", things=self._counted(len(names), noun), names=join_names(names))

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
        return [self.say("count_people", count=self.brain.friend_count())]  # kept: not a read of every friend

    def _topic_count_from(self, analysis, speaker: str) -> list[str]:
        place = analysis.place or ""
        # Kept counts, one a place as written ("Netherlands", "the Netherlands"); only someone
        # said to be from two of them needs their names read, to count them once.
        named = [place] + [f"{article} {place}" for article in self.speech.grammar.words["kept_articles"]]
        counted = {p: self.brain.count_people_from(p) for p in named}
        found = [p for p, n in counted.items() if n]
        count = counted[found[0]] if len(found) == 1 else len({who for p in found for who in self.brain.people_from(p)})
        label = self.brain.entity_label(place) if self.brain.knows(place) else display_label(place, True)
        if not count:
            return [self.say("count_from_none", place=label)]
        return [self.say("count_from", count=count, place=label)]

    def _topic_friends(self, analysis, speaker: str) -> list[str]:
        you = self.speech.listener

        def as_heard(found: list[str]) -> list[str]:
            return [(you if f.casefold() == speaker.casefold() else f) for f in found]

        count = self.brain.friend_count()
        if count > pages.PAGE:
            # How many, a page of them (in the store's order: sorting would read every friend),
            # and the rest on request, each page read when it is said.
            self.beliefs.paged = pages.Paged("friend", count, lambda start, n: as_heard(self.brain.friends_page(start, n)),
                                             pages.PAGE)
            return [self.say("friends_many", count=count, names=join_names(as_heard(self.brain.friends_page(0, pages.PAGE))))]
        friends = as_heard(self.brain.friends())
        friends.sort(key=lambda f: (f == you, f.casefold()))
        if not friends:
            return [self.say("friends_none")]
        if len(friends) == 1:
            return [self.say("friends_only_you" if friends == [you] else "friends_one", name=friends[0])]
        return [self.say("friends_list", names=join_names(friends))]

    def _topic_about(self, analysis, speaker: str) -> list[str]:
        name = self._person(analysis)
        found = self._person_claims(name, None, None)
        if not found:
            # who they are to someone she knows ("Anna is your wife") is still something of them
            return self._relations_of(name, speaker) or [self.say("about_nothing", name=name)]
        # who they are to someone she knows ("Greta is Karl's wife"), then what they are and do
        return self._relations_of(name, speaker) + self._all_claim_lines(found, speaker)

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
            # as they said it: its object's article and number ("a cat"), its tense ("moved")
            said = [latest.utterance] if latest.utterance else []
            perfect = matching.perfect_as_said(answer.predicate, said)
            text = self.voice.clause(answer.subject, answer.predicate, answer.object, negative=negative, listener=speaker,
                                     said=matching.object_as_said(answer.object, said), perfect=perfect,
                                     progressive=matching.progressive_as_said(answer.predicate, said),
                                     past=not perfect and matching.past_as_said(answer.predicate, said),
                                     written=[m.utterance for m in own if m.utterance])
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
        def as_heard(found: list[str]) -> list[str]:
            return [(you if n.casefold() == speaker.casefold() else n) for n in found]

        names = as_heard(recent)
        if count > len(names) or count > TALKED_TO_NAMED:
            # The rest a page at a time, on request, each page read when it is said.
            self.beliefs.paged = pages.Paged("person", count, lambda start, n: as_heard(self.brain.talked_to_page(start, n)),
                                             shown=len(names))
            return [self.say("talked_to_many", count=count, names=join_names(names))]
        names.sort(key=lambda n: (n == you, n.casefold()))
        return [self.say("talked_to", names=join_names(names))]

    def _topic_more(self, analysis, speaker: str) -> list[str]:
        """The next page of the long list she said last ("Who else?"), and how many remain."""
        paged = self.beliefs.paged
        items = paged.next_page() if isinstance(paged, pages.Paged) else []
        if not items:
            self.beliefs.paged = None
            return [self.say("more_none")]
        if paged.lines:
            return items + ([self._lines_more(paged)] if paged.remaining else [])
        if paged.remaining:
            return [self.say("page_more", names=join_names(items), rest=self._counted(paged.remaining, paged.noun))]
        self.beliefs.paged = None
        return [self.say("page_last", names=join_names(items))]

    def _topic_likes(self, analysis, speaker: str) -> list[str]:
        found = self._person_claims(ROBOT, "like", None)
        if not found:
            return [self.say("likes_nothing")]
        return self._all_claim_lines(found, speaker)

    # --- small talk, her clock, her sources, her memory of people ----------------------------

    def _topic_thanks(self, analysis, speaker: str) -> list[str]:
        return [self.say("thanks_reply")]

    def _topic_wellbeing(self, analysis, speaker: str) -> list[str]:
        return [self.say("wellbeing_reply")]  # "How are you?"

    def _topic_time(self, analysis, speaker: str) -> list[str]:
        return [self.say("time_now", time=when.clock_time(self.clock.now()))]

    def _topic_date(self, analysis, speaker: str) -> list[str]:
        return [self.say("date_today", date=when.date_said(self.clock.now()))]

    def _spelled_claims(self, analysis, speaker: str) -> tuple[list, bool]:
        """The claims a "that" stands for: the clause spelled out after it ("who told you that
        Mei plays the harp"), else the claims behind her last answer. Also whether it was spelled."""
        words = analysis.utterance.rstrip("?!. ").split()
        lowered = [w.casefold() for w in words]
        complementisers = self.speech.grammar.words["complementisers"]
        starts = [i for i, w in enumerate(lowered) if w in complementisers and i + 2 < len(words)]
        if starts:
            inner = understand(" ".join(words[starts[0] + 1:]), make_context(speaker=speaker, robot=ROBOT))
            found = []
            for t in inner.triples:
                found += self._person_claims(self.voice.label(t.subject), t.predicate, self.voice.label(t.object))
            return found, True
        return list(self.previous_answer), False

    def _claim_text(self, answer, speaker: str, negative: bool = False) -> str:
        utterances = [m.utterance for m in answer.mentions if m.utterance]
        said = matching.object_as_said(answer.object, utterances)
        return self.voice.clause(answer.subject, answer.predicate, answer.object, negative=negative,
                                 listener=speaker, said=said, written=utterances)

    def _topic_who_told(self, analysis, speaker: str) -> list[str]:
        found, spelled = self._spelled_claims(analysis, speaker)
        if not spelled and (found or self.beliefs.last_statement):
            # A bare "that": the sources of her last answer, or of the last claim told her, the
            # claim not repeated.
            return self._who_said(analysis, speaker)
        if not found:
            return [self.say("answer_unknown", question=self.speech.grammar.dialogue_words["embedded"]["asked_subject"]
                             + " " + analysis.utterance.rstrip("?!. ").split(None, 1)[-1].casefold())]
        lines = []
        for answer in found[:3]:
            latest = latest_by_source(answer.mentions)
            for negative in (False, True):
                sources = [self._who(m.source, speaker) for m in latest.values()
                           if (m.perspective.polarity is Polarity.NEGATIVE) == negative]
                if sources:
                    lines.append(self.say("told_by", sources=join_names(sources),
                                          claim=self._claim_text(answer, speaker, negative)))
        return lines

    def _topic_when_told(self, analysis, speaker: str) -> list[str]:
        source = self.people.known_name(analysis.person) if analysis.person else None
        source = source or (analysis.person if analysis.person else speaker)
        found, _ = self._spelled_claims(analysis, speaker)
        lines = []
        for answer in found[:3]:
            own = [m for m in answer.mentions if m.source.casefold() == source.casefold() and m.time]
            text = self._claim_text(answer, speaker)
            who = self._who(source, speaker)
            if not own:
                lines.append(self.say("told_when_never", source=who, claim=text))
                continue
            first = min(own, key=lambda m: m.time)
            lines.append(self.say("told_when", source=who, when=when.when_said(self.speech, first.time, self.clock.now()),
                                  claim=text))
        return lines or [self.say("no_word_from", name=source)]

    def _topic_why_believe(self, analysis, speaker: str) -> list[str]:
        name = self._person(analysis) if analysis.person else (self.beliefs.recent_people[-1]
                                                                if self.beliefs.recent_people else "")
        if not name:
            return []
        trust = self.brain.trust(name)
        subject, obj = self._pronouns(name)
        if trust.claims == 0:
            return [self.say("no_word_from", name=name)]
        if trust.value > 0.5 and not (trust.conflicts or trust.denied_by_others):
            return [self.say("believe_because", object=obj)]
        reasons = self.speech.trust_reasons(subject, trust.denied_by_others, trust.conflicts, trust.uncertain)
        return [self.say("doubt", object=obj, reason=reasons)]

    def _topic_when_met(self, analysis, speaker: str) -> list[str]:
        name = self._person(analysis) if analysis.person else speaker
        obj = self.speech.listener if name.casefold() == speaker.casefold() else name
        times = self.brain.chat_times(name)
        last = any(w.strip("?!.,").casefold() in matching.last_words() for w in analysis.utterance.split())
        if last and times:
            return [self.say("saw_last", object=obj, when=when.when_said(self.speech, times[-1], self.clock.now()))]
        here = set(self.beliefs.session_chats.get(name.casefold(), []))
        met_here = name.casefold() in {m.casefold() for m in self.beliefs.met}
        if times and len(times) <= len(here) and not met_here and self.brain.is_friend(name):
            return [self.say("met_when_unknown", object=obj)]  # a friend from before any chat she recorded
        if times:
            return [self.say("met_when", object=obj, when=when.when_said(self.speech, times[0], self.clock.now()))]
        if self.brain.is_friend(name):
            return [self.say("met_when_unknown", object=obj)]
        return [self.say("know_not", name=name)]
