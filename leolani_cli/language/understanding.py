"""Understanding: utterance + context -> dialogue act, triples and perspective."""

from __future__ import annotations

import re
from dataclasses import replace

from leolani_cli.language import morphology as morph
from leolani_cli.language.analysis import ASKED, Act, Analysis, Context, Element, TripleAnalysis
from leolani_cli.language.clauses import ClauseParser
from leolani_cli.language.grammar import Grammar, load_grammar
from leolani_cli.language.perspective import Stance
from leolani_cli.language.phrases import NounPhrase, element, noun_phrase, resolve_pronoun
from leolani_cli.language.spelling import correct
from leolani_cli.language.questions import wh_question, yes_no_question
from leolani_cli.language.syntax import Mode, RawTriple
from leolani_cli.language.tokens import POSSESSIVE, list_commas, tokenize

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
    return " ".join("-".join(part.capitalize() for part in w.split("-")) for w in word.split())


def _person_pronoun(word: str, grammar: Grammar, context: Context) -> str | None:
    """The person "him" or "her" stands for in a name slot ("What do you know about her?")."""
    kind = grammar.pronoun_kind(word)
    return resolve_pronoun(kind, word, context, grammar) if kind in ("male", "female") else None


_CLOSED_CLASSES = ("name_particles", "prepositions", "determiners", "negations", "conjunctions", "auxiliaries",
                   "wh_words", "fillers", "interjections", "time_adverbs", "possessive_determiners")


def _closed_class(word: str, grammar: Grammar) -> bool:
    """A function word, never part of a name ("from" in "I am from Italy")."""
    return any(word in grammar.words[key] for key in _CLOSED_CLASSES) or grammar.pronoun_kind(word) is not None


def _match_act(tokens: list[str], capitalised: set[str], grammar: Grammar, context: Context):
    joined = " ".join(tokens) + " "
    first = tokens[0] if tokens else ""
    for pattern in grammar.acts:
        if not pattern.may_match(first):
            continue
        match = pattern.regex.fullmatch(joined)
        if not match:
            continue
        slots = {k: v.strip() for k, v in match.groupdict().items() if v}
        if any(not _looks_like_name(slots[s], capitalised, context) and _person_pronoun(slots[s], grammar, context) is None
               for s in pattern.name_slots if s in slots and " " not in slots[s]):
            continue
        # a name of several words ("Mei Ling") must be all name-like words
        if "name" in slots and " " in slots["name"] and not all(
                _looks_like_name(w, capitalised, context) and not _closed_class(w, grammar)
                for w in slots["name"].split()):
            continue
        return pattern, slots
    return None, {}


def bare_name(text: str, context: Context) -> str | None:
    """A reply that is only a name ("Jonas.", "Um, Mei Ling."), as people answer "What is your
    name?": each word name-like (unknown to the lexicon, or written with a capital inside the
    reply) and none a function word; None otherwise. A name that is also an English word
    ("Grace") is not told from one here: "My name is Grace" is."""
    grammar = load_grammar()
    tokens, capitalised = tokenize(text, grammar)
    while tokens and tokens[0] in grammar.words["interjections"]:
        tokens = tokens[1:]
    if not 1 <= len(tokens) <= 3 or any(_closed_class(w, grammar) or not _looks_like_name(w, capitalised, context)
                                        for w in tokens):
        return None
    return _display_name(" ".join(tokens))


def introduction_within(text: str, context: Context) -> tuple[str, str] | None:
    """ "Hello, my name is Tariq and I am from Amman": the name someone gives in a turn that says
    more, and the rest of the turn ("I am from Amman"); None when no part of it is an
    introduction, or the whole of it is one. The parts are its sentences, and their clauses at a
    comma or a clause conjunction ("and", "but")."""
    grammar = load_grammar()
    joins = "|".join(re.escape(c) for c in sorted(grammar.words["clause_conjunctions"], key=len, reverse=True))
    parts = [p.strip() for p in re.split(rf"(?<=[.!?;,])\s+|\s+(?:{joins})\s+", text.strip()) if p and p.strip()]
    if len(parts) < 2:
        return None
    read = [_analyse_sentence(part.rstrip(",;"), context) for part in parts]
    for i, analysis in enumerate(read):
        if analysis.act is Act.INTRODUCTION and analysis.name:
            rest = [p.rstrip(",;") for j, p in enumerate(parts)
                    if j != i and read[j].act not in (Act.GREETING, Act.OTHER)]
            return analysis.name, ". ".join(r.rstrip(".") for r in rest) + ("." if rest else "")
    return None


def _appositions(raw: list[RawTriple], capitalised: set[str], grammar: Grammar, context: Context) -> list[RawTriple]:
    """ "My girlfriend Eva lives in Berlin": a relative named after the relational noun is that
    person, and is the owner's relative, two claims (Eva lives in Berlin; Eva is my girlfriend)."""
    out: list[RawTriple] = []
    for r in _had_relatives(raw, capitalised, grammar, context):
        subject, subject_relation = _apposed(r.subject, capitalised, grammar, context)
        obj, object_relation = _apposed(r.object, capitalised, grammar, context)
        out.append(RawTriple(subject, r.predicate, obj))
        out.extend(t for t in (subject_relation, object_relation) if t is not None)
    return out


def _had_relatives(raw: list[RawTriple], capitalised: set[str], grammar: Grammar, context: Context) -> list[RawTriple]:
    """ "I have two brothers, Tom and Max", "I have a sister, Ana": the names after relatives
    someone has are those relatives (Tom is my brother, as "My brothers are Tom and Max" has it);
    what is had stays ("How many brothers do I have?")."""
    from leolani_cli.lexicon.kinds import noun_is_a

    words = grammar.words

    def relation(phrase: NounPhrase) -> str | None:
        head = [w for w in phrase.words if w not in words["cardinals"] and not w.isdigit()]
        if phrase.owner or len(head) != 1:
            return None
        noun = morph.singular(head[0])
        return noun if noun in words["relational_nouns"] and noun_is_a(noun, "person") else None

    def named(phrase: NounPhrase) -> bool:
        return bool(phrase.words) and not phrase.owner and all(
            _looks_like_name(w, capitalised, context) and not _closed_class(w, grammar) for w in phrase.words)

    out: list[RawTriple] = []
    kept: str | None = None  # the relation of the relatives just had, while names follow
    for r in raw:
        had = morph.verb_lemma(r.predicate) in words["possession_verbs"]
        if had and kept and named(r.object) and out and out[-1].subject.text() == r.subject.text():
            out.append(RawTriple(r.subject, kept, NounPhrase(list(r.object.words), person=True)))
            continue
        kept = relation(r.object) if had else None
        if had and len(r.object.words) >= 2 and kept is None:
            # "a sister Ana": the relative's noun, then the name, in one phrase
            noun = NounPhrase(r.object.words[:1])
            name = NounPhrase(r.object.words[1:])
            if relation(noun) and named(name):
                out += [RawTriple(r.subject, r.predicate, noun), RawTriple(r.subject, relation(noun), NounPhrase(name.words, person=True))]
                continue
        out.append(r)
    return out


def _apposed(phrase: NounPhrase, capitalised: set[str], grammar: Grammar,
             context: Context) -> tuple[NounPhrase, RawTriple | None]:
    """The person a phrase "OWNER'S RELATIVE NAME" names, with the relation; the thing a phrase
    "OWNER'S NOUN NAME" names ("my dog Max"), with its name (as "My dog is called Max" has it);
    else the phrase."""
    from leolani_cli.lexicon.kinds import known_noun, noun_is_a

    words = phrase.words
    if not phrase.owner or len(words) < 2:
        return phrase, None
    for i in range(1, len(words)):
        relation, name = words[:i], words[i:]
        if not all(_looks_like_name(w, capitalised, context) and not _closed_class(w, grammar) for w in name):
            continue
        if "-".join(relation) in grammar.words["relational_nouns"] and noun_is_a(relation[-1], "person"):
            person = NounPhrase(list(name), person=True)
            return person, RawTriple(NounPhrase([phrase.owner]), "-".join(relation), person)
        if i <= 2 and known_noun(relation[-1]) and not any(w in grammar.words["relational_nouns"] for w in relation) \
                and grammar.possessive_kind(phrase.owner) is None \
                and morph.singular(relation[-1]) == relation[-1]:
            # ("my granddaughter Mia": a person, whom "she" then stands for)
            named = NounPhrase(list(name), person=noun_is_a(relation[-1], "person", first_sense=True))
            return named, RawTriple(NounPhrase(list(relation), owner=phrase.owner),
                                    next(iter(grammar.words["name_predicate"])), named)
    return phrase, None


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


def _phrase_at(tokens: list[str], i: int, phrases) -> int:
    """The length of the longest of ``phrases`` (space-separated words) at ``tokens[i:]``, or 0."""
    best = 0
    for phrase in phrases:
        words = phrase.split()
        if tokens[i:i + len(words)] == words:
            best = max(best, len(words))
    return best


def _drop_discourse(tokens: list[str], grammar: Grammar) -> list[str]:
    """ "well, um, I work at the aquarium, you know": the discourse words go. One-word ones go
    anywhere; phrases only at the end, or at the start when they cannot be a clause's own subject
    and verb ("you know Elif" is a claim, "I'm not gonna lie, ..." is not)."""
    phrases = grammar.words["discourse_phrases"]
    single = {p for p in phrases if " " not in p}
    tokens = [t for t in tokens if t not in single] or tokens
    changed = True
    while changed and len(tokens) > 2:
        changed = False
        for phrase in phrases:
            words = phrase.split()
            n = len(words)
            if len(tokens) - n < 2 or n < 2:
                continue
            if tokens[-n:] == words and tokens[-n - 1] not in grammar.words["auxiliaries"]:
                tokens, changed = tokens[:-n], True
            elif tokens[:n] == words and (n > 2 or grammar.pronoun_kind(words[0]) is None):
                tokens, changed = tokens[n:], True
    return tokens


def _hearsay_source(tokens: list[str], grammar: Grammar, context: Context) -> tuple[str | None, int]:
    """The source named after "according to" at the start of ``tokens`` and how many tokens it
    takes: one name, or a possessive and a noun ("according to my mother")."""
    if len(tokens) < 2:
        return None, 0
    size = 2 if grammar.possessive_kind(tokens[0]) and tokens[0] in grammar.words["possessive_determiners"] else 1
    return element(noun_phrase(tokens[:size], context, grammar), grammar, context).text, size


def _strip_stance(tokens: list[str], grammar: Grammar, context: Context, stance: Stance) -> tuple[list[str], str | None]:
    """Hedges, intensifiers, hearsay openers and retraction cues at either end of a clause.

    Returns the clause without them, and "retract" or "replace" when it takes back the speaker's
    own earlier claim ("I was wrong, ...", "Actually, ...")."""
    words = grammar.words
    retraction = None
    question = tokens[0] in words["wh_words"] or tokens[0] in words["auxiliaries"] or tokens[0] in grammar.modals
    changed = True
    while changed and len(tokens) > 1:
        changed = False
        for key, kind in (("denial_phrases", "deny"), ("retraction_phrases", "retract")):
            n = _phrase_at(tokens, 0, words[key])
            if n and len(tokens) > n + 1:
                tokens, retraction, changed = tokens[n:], kind, True
                break
        if changed:
            continue
        n = _phrase_at(tokens, 0, words["replacement_phrases"])
        if n and len(tokens) > n + 1:
            tokens, retraction, changed = tokens[n:], retraction or "replace", True
            continue
        n = _phrase_at(tokens, 0, words["hearsay_openers"])
        if n:
            source, size = _hearsay_source(tokens[n:], grammar, context)
            if source and len(tokens) > n + size + 1:
                stance.source, tokens, changed = source, tokens[n + size:], True
                continue
        for i in range(1, len(tokens) - 1):  # "P, according to Faisal"
            n = _phrase_at(tokens, i, words["hearsay_openers"])
            if n:
                source, size = _hearsay_source(tokens[i + n:], grammar, context)
                if source and i + n + size == len(tokens):
                    stance.source, tokens, changed = source, tokens[:i], True
                break
        last = tokens[-1]
        if last in grammar.certainty_adverbs:  # "Ingrid speaks Sami, probably"
            stance.doubt(grammar.certainty_adverbs[last], last)
            tokens, changed = tokens[:-1], True
        elif not question and len(tokens) > 3 and tokens[-2] in grammar.pronouns.get("speaker", ()) and morph.verb_lemma(last) in grammar.cognition:
            stance.doubt(grammar.cognition[morph.verb_lemma(last)], morph.verb_lemma(last))  # "..., I guess"
            tokens, changed = tokens[:-2], True
        else:
            for key in ("intensifiers", "moderators", "clause_end_fillers"):
                for phrase in words[key]:
                    size = len(phrase.split())
                    if len(tokens) > size + 1 and tokens[-size:] == phrase.split():
                        stance.intensified = stance.intensified or key == "intensifiers"
                        stance.moderated = stance.moderated or key == "moderators"
                        tokens, changed = tokens[:-size], True
                        break
                if changed:
                    break
    if any(_phrase_at(tokens, i, words["intensifiers"]) for i in range(len(tokens))):
        stance.intensified = True  # "I really enjoy gardening"
    return tokens, retraction


def _spelling(tokens: list[str], capitalised: set[str], grammar: Grammar, parser: ClauseParser):
    """The tokens with their one misspelt verb corrected, when that gives the clause its verb."""
    fixed, corrections = correct(tokens, capitalised, grammar)
    if len(corrections) != 1 or parser.find_verb(fixed) is None:
        return None
    c = corrections[0]
    return fixed, ((c.typed, c.corrected, c.certain),)


def _feeling_question(tokens: list[str], grammar: Grammar) -> RawTriple | None:
    """ "Who is angry?", "Who is scared now?": the person who feels the emotion is asked."""
    words = grammar.words
    rest = [t for t in tokens[2:] if t not in words["fillers"] and t not in words["time_adverbs"]]
    if (len(tokens) >= 3 and tokens[0] in words["wh_words"] and tokens[1] in words["copulas"] and len(rest) == 1
            and rest[0] in grammar.emotions and tokens[0] not in words["manner_wh"]):
        predicate = next(iter(words["emotion_predicate"]))
        return RawTriple(NounPhrase([ASKED]), predicate, NounPhrase([grammar.emotions[rest[0]].lower()]))
    return None


def _split_clauses(tokens: list[str], parser: ClauseParser, grammar: Grammar) -> list[list[str]]:
    """Coordinated and subordinate clauses, each with its own subject and verb ("I am from Peru and
    I like tea, but I do not like snakes"); one clause when no conjunction starts a new one."""
    for i in range(1, len(tokens) - 2):
        if tokens[i] not in grammar.words["clause_conjunctions"]:
            continue
        left, right = tokens[:i], tokens[i + 1:]
        k = parser.find_verb(right)
        if k is None or k > 3 or any(t in grammar.words["conjunctions"] for t in right[:k]):
            continue
        verb = parser.find_verb(left)
        if verb is None:
            continue
        if morph.is_gerund(right[0]) and any(morph.is_gerund(t) for t in left[verb + 1:]):
            continue  # "I love gardening and baking cakes": two things loved, not a clause "baking cakes"
        if right[0] in grammar.words.get("indefinite_articles", ()) and _naming_participle(right[k], grammar) \
                and any(_naming_participle(t, grammar) for t in left[verb + 1:]):
            continue  # "a son named Kenji and a daughter named Yumi": two relatives had, each named
        return [left] + _split_clauses(right, parser, grammar)
    return [tokens]


def _naming_participle(word: str, grammar: Grammar) -> bool:
    return morph.verb_lemma(word) in grammar.words["naming_verbs"] and morph.is_participle(word)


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
        # "Liesel's from Austria", "Tariq's a cook": the 's of a name before no noun is "is"
        if token == POSSESSIVE and 0 < i < len(out) - 1 and (
                out[i + 1] in grammar.words["prepositions"] or out[i + 1] in grammar.words["determiners"]
                or out[i + 1] in grammar.words["negations"] or out[i + 1] in grammar.emotions
                or morph.is_gerund(out[i + 1])):
            out[i] = grammar.phrases["copula_third"][0]
        if token == "your" and (i + 1 == len(out) or out[i + 1] in grammar.words["prepositions"]
                                or out[i + 1] in grammar.words["auxiliaries"]) and "you" not in robot_possessives:
            out[i] = "you"
    return out


def _elements(raw: RawTriple, grammar: Grammar, context: Context) -> TripleAnalysis:
    classes = grammar.predicate_classes.get(raw.predicate, {})
    subject = element(raw.subject, grammar, context, classes.get("subject"))
    obj = element(raw.object, grammar, context, classes.get("object") if not raw.object.empty else None)
    return TripleAnalysis(subject, raw.predicate, obj)


_SENTENCE_END = re.compile(r"(?<=[.!;])\s+(?=\S)")


def analyse(text: str, context: Context) -> Analysis:
    """`understand` without the safety net (tests call it to see real errors).

    Several sentences in one turn ("Sorry, I was wrong. Emeka is not from Kenya.") are analysed
    one by one: their claims are one statement, a question among them is the act."""
    if not isinstance(text, str):
        return Analysis("", Act.OTHER, rule="not-text")
    read: dict[str, Analysis] = {}  # sentences the clause pieces read whole already
    sentences = [p for s in _SENTENCE_END.split(text.strip()) if s.strip() for p in _clause_pieces(s, context, read)]
    if len(sentences) < 2:
        whole = read.get(text.strip())
        return replace(whole, utterance=text) if whole is not None else _analyse_sentence(text, context)
    parts = []
    for sentence in sentences:
        parts.append(_analyse_sentence(sentence, context))
        # the people of one sentence are the antecedents of the next ("Pavel lives in Brno. No
        # wait, he lives in Ostrava.")
        people = [e.text for t in parts[-1].triples for e in (t.subject, t.object) if "person" in e.types
                  and e.text not in (context.speaker, context.robot)]
        if people:
            context = replace(context, recent_people=tuple(p for p in context.recent_people if p not in people)
                              + tuple(people))
        if parts[-1].groups:  # "Bisi and I are friends. We study law.": the group is "we"
            context = replace(context, recent_groups=context.recent_groups + tuple(parts[-1].groups))
    questions = [a for a in parts if a.act.is_question]
    if questions:
        return replace(questions[-1], utterance=text)
    statements = [a for a in parts if a.act is Act.STATEMENT and a.triples]
    retraction = next((a.retraction for a in parts if a.retraction), None)
    for a in parts:
        if a.act is Act.RETRACTION:
            retraction = "deny" if a.rule == "own-denial" else "retract"
    if not statements:
        meaningful = [a for a in parts if a.act is not Act.OTHER]
        return replace(meaningful[-1] if meaningful else parts[-1], utterance=text)
    triples = tuple(t if t.perspective else replace(t, perspective=a.perspective, source=a.source)
                    for a in statements for t in a.triples)
    return replace(statements[0], utterance=text, triples=triples, retraction=retraction,
                   groups=tuple(g for a in parts for g in a.groups))


def _clause_pieces(sentence: str, context: Context, read: dict[str, Analysis] | None = None) -> list[str]:
    """The clauses of a sentence that joins them by commas alone ("I work as a nurse, my husband
    is a teacher"; "I don't live in Tokyo anymore, I live in Osaka"), each to be read as a sentence
    of its own; else the sentence.

    A comma may end a clause when the words before it (since the last such comma) have a verb and
    open no dependent clause ("When I was young, ..."), and the words after it, up to the next
    comma, have a subject and then a verb within three words (not a list item, nor a relative
    "who lives in Rome"). The clause grammar decides: the pieces are taken only when, read whole,
    the sentence is a statement one of whose elements holds the verb of a clause after such a
    comma ("a nurse my husband is a teacher"), and each piece is a statement with a claim of its
    own. A comma after
    a hedge ("I am not sure, maybe ..."), inside an act ("Sorry, I was wrong") or before "you
    know" is read as the grammar reads it whole.
    """
    if "," not in sentence or sentence.rstrip().endswith("?"):
        return [sentence]
    grammar = load_grammar()
    parser = ClauseParser(grammar, context, Stance())
    words = grammar.words
    openers = words["subordinators"] | words["wh_words"] | words["conjunctions"] | words["clause_conjunctions"]

    def clause(tokens: list[str], subject_first: bool) -> bool:
        if not tokens or tokens[0] in openers:
            return False
        k = parser.find_verb(tokens)
        return k is not None and (not subject_first or 0 < k <= 3)

    # (the commas of a list join its items, as the tokens have them: "hiking, cycling and reading")
    texts = list_commas(sentence, grammar).split(",")
    parts = [tokenize(p, grammar)[0] for p in texts]
    pieces, seams = [texts[0]], []
    left = parts[0]
    for tokens, text in zip(parts[1:], texts[1:]):
        if clause(left, False) and clause(tokens, True):
            pieces.append(text)
            seams.append(tokens[parser.find_verb(tokens)])  # the verb of the clause after it
            left = tokens
        else:
            pieces[-1] += "," + text
            left = left + tokens
    if len(pieces) < 2:
        return [sentence]
    whole = _analyse_sentence(sentence, context)
    if read is not None:
        read[sentence] = whole  # (kept: a sentence left whole is not read twice)
    words = {w for t in whole.triples for e in (t.subject, t.object) for w in e.text.replace("-", " ").lower().split()}
    if whole.act is not Act.STATEMENT or not any(verb in words for verb in seams):
        return [sentence]
    if all(a.act is Act.STATEMENT and a.triples for a in (_analyse_sentence(p, context) for p in pieces)):
        return [p.strip() for p in pieces]
    return [sentence]


def _analyse_sentence(text: str, context: Context) -> Analysis:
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
            person = _person_pronoun(slots["person"], grammar, context) or slots["person"]  # "about her"
            extra["person"] = _display_name(person) if " " not in person else person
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
    tokens = _drop_discourse(tokens, grammar)
    tokens = _strip_openers(tokens, grammar, context, stance, text)
    tokens, retraction = _strip_stance(tokens, grammar, context, stance)
    tokens = _repair(tokens, grammar)
    parser = ClauseParser(grammar, context, stance, frozenset(capitalised))
    first = tokens[0]
    wh = None
    feeling = _feeling_question(tokens, grammar)
    if feeling is not None:
        wh, raw, parsed_act = first, [feeling] if feeling.subject.words or feeling.object.words else None, Act.WH_QUESTION
    elif first in grammar.words["manner_wh"] and len(tokens) > 3 and tokens[1] in grammar.words["age_adjectives"] \
            and tokens[2] in grammar.words["copulas"]:
        wh = first  # "how old is Mele": the age is asked
        raw = [RawTriple(noun_phrase(tokens[3:], context, grammar), next(iter(grammar.words["age_predicate"])),
                         NounPhrase([ASKED]))]
        parsed_act = Act.WH_QUESTION
    elif first in grammar.words["manner_wh"] and len(tokens) > 2 and morph.verb_lemma(tokens[-1]) in grammar.words["emotion_predicate"]:
        wh = first  # "how do I feel": the emotion is asked
        raw = wh_question(parser, ["what"] + tokens[1:])
        parsed_act = Act.WH_QUESTION
    elif first in grammar.words["manner_wh"] and not (len(tokens) > 2 and tokens[1] in grammar.words["quantity_words"]):
        raw = None  # "how old are you", "how are you": no triple in the lab's convention
        parsed_act = Act.WH_QUESTION
    elif first in grammar.words["wh_words"]:
        wh = first
        raw = wh_question(parser, tokens)
        parsed_act = Act.WH_QUESTION
    elif parser.is_aux(first):
        raw = yes_no_question(parser, tokens)
        parsed_act = Act.VERB_QUESTION
    elif parser.find_verb(tokens) is None and (fixed := _spelling(tokens, capitalised, grammar, parser)):
        analysis = _analyse_sentence(" ".join(fixed[0]), context)  # "Pavel liks reggae": likes
        if analysis.act is Act.STATEMENT and analysis.triples:
            return replace(analysis, utterance=text, corrections=fixed[1])
        raw, parsed_act = None, Act.STATEMENT
    elif not text.rstrip().endswith("?") and len(clauses := _split_clauses(tokens, parser, grammar)) > 1:
        return _clauses(text, clauses, grammar, context, stance, retraction, frozenset(capitalised))
    else:
        raw = parser.parse(tokens, Mode.STATEMENT)
        parsed_act = Act.VERB_QUESTION if text.rstrip().endswith("?") else Act.STATEMENT
        if raw and parsed_act is Act.VERB_QUESTION:
            raw = [RawTriple(r.subject, r.predicate, r.object) for r in raw]
    if not raw and stance.source == ASKED:  # "Who told you that?": the last claim's sources
        return Analysis(text, Act.WH_QUESTION, rule="who-said", wh=wh, source=ASKED)
    if not raw:
        if act is not None:
            return Analysis(text, act, rule=pattern.rule, **extra)
        return Analysis(text, Act.OTHER, cues=tuple(stance.cues), perspective=stance.result(), rule="no-clause")
    if parsed_act is Act.STATEMENT:
        raw = _appositions(raw, capitalised, grammar, context)
    triples = tuple(_elements(r, grammar, context) for r in raw if r.subject.text() or r.subject.asked)
    if not triples:
        return Analysis(text, act or Act.OTHER, rule=pattern.rule if pattern else "no-subject", **extra)
    return Analysis(
        text, act or parsed_act, triples=triples, perspective=stance.result(), cues=tuple(stance.cues),
        rule=pattern.rule if pattern else parsed_act.value, wh=wh, source=stance.source, retraction=retraction,
        groups=tuple(stance.groups), holder=stance.holder, **extra,
    )


def _clauses(text: str, clauses: list[list[str]], grammar: Grammar, context: Context, first: Stance,
             retraction: str | None, written_names: frozenset[str] = frozenset()) -> Analysis:
    """A statement of several clauses: each clause's triples with that clause's own stance."""
    triples: list[TripleAnalysis] = []
    stances: list[Stance] = []
    for i, clause in enumerate(clauses):
        stance = first if i == 0 else Stance()
        clause = _strip_openers(clause, grammar, context, stance, " ".join(clause))
        clause, _ = _strip_stance(clause, grammar, context, stance)
        raw = ClauseParser(grammar, context, stance, written_names).parse(_repair(clause, grammar), Mode.STATEMENT)
        for r in raw or ():
            if r.subject.text():
                t = _elements(r, grammar, context)
                triples.append(replace(t, perspective=stance.result(), source=stance.source))
        stances.append(stance)
    if not triples:
        return Analysis(text, Act.OTHER, rule="no-clause")
    return Analysis(text, Act.STATEMENT, triples=tuple(triples), perspective=triples[0].perspective,
                    cues=tuple(c for s in stances for c in s.cues), rule="clauses", source=triples[0].source,
                    retraction=retraction, groups=tuple(g for s in stances for g in s.groups))


__all__ = ["understand", "analyse", "Context", "Analysis", "Act", "Element", "ASKED"]
