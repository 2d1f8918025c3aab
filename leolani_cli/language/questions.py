"""Questions: bringing wh- and yes/no questions into declarative order for the clause grammar."""

from __future__ import annotations

from leolani_cli.language import morphology as morph
from leolani_cli.language.analysis import ASKED
from leolani_cli.language.phrases import NounPhrase, noun_phrase
from leolani_cli.language.syntax import ClauseGrammar, Mode, RawTriple
from leolani_cli.language.tokens import POSSESSIVE

def _without_adverbs(parser: ClauseGrammar, tokens: list[str]) -> list[str]:
    """The tokens without the adverbs a question puts before its verb ("did you last see")."""
    adverbs = parser.w.get("question_adverbs", ())
    # "did you visit last summer": "last" starts a time phrase there, it is no adverb of the verb
    return [t for i, t in enumerate(tokens)
            if not (t in adverbs and 0 < i < len(tokens) - 1 and morph.can_be_verb(tokens[i + 1])
                    and not parser.time_phrase(tokens, i))]


def _held_question(parser: ClauseGrammar, wh: str, rest: list[str]) -> list[RawTriple] | None:
    """ "Where does Anna think Bram lives?", "Who does Anna believe likes cats?", "Where did Anna
    say Bram works?": the question in the clause after a verb of thinking or saying, asked of the
    thinker (``stance.holder``, as "Does Anna
    think that Bram lives in Paris?" has it): the clause made a question of its own ("where does
    Bram live"). None when the question is not of that shape."""
    w = parser.w
    if len(rest) < 4 or not parser.is_aux(rest[0]) or rest[0] in w["copulas"]:
        return None
    k = next((i for i in range(2, min(len(rest) - 1, 4))
              if (morph.verb_lemma(rest[i]) in parser.g.cognition or morph.verb_lemma(rest[i]) in parser.g.saying)
              and morph.verb_lemma(rest[i]) not in parser.g.verb_classes["negative_cognition"]), None)
    if k is None:
        return None
    holder = noun_phrase(rest[1:k], parser.context, parser.g)
    clause = rest[k + 1:]
    if clause and clause[0] in w["complementisers"]:
        clause = clause[1:]
    if not clause or not holder.text() or holder.text() == parser.context.robot:
        return None
    v = parser.find_verb([ASKED] + clause) if morph.can_be_verb(clause[0]) else parser.find_verb(clause)
    if v is None:
        return None
    if morph.can_be_verb(clause[0]) and v == 1:
        inner = [wh] + clause  # "who does Anna think likes cats": who likes cats
    elif clause[v] in w["copulas"]:
        inner = [wh, clause[v]] + clause[:v] + clause[v + 1:]  # "where does Anna think Bram is"
    else:
        form = morph.verb_form(clause[v])
        aux = w["do_past"] if form == "past" else w["do_third"] if form == "third" else w["do_plain"]
        inner = [wh, next(iter(aux))] + clause[:v] + [morph.verb_lemma(clause[v])] + clause[v + 1:]
    found = wh_question(parser, inner)
    if found:
        parser.stance.holder = holder.text()
    return found


def wh_question(parser: ClauseGrammar, tokens: list[str]) -> list[RawTriple] | None:
    """Parses "what do I like", "who likes me", "where is selene from"... (``?`` for the asked slot)."""
    w = parser.w
    wh = tokens[0]
    rest = _without_adverbs(parser, tokens[1:])
    # "Who is Aiko married to?": a stranded preposition's object is the asked one
    if len(rest) > 2 and rest[-1] in w["prepositions"]:
        rest = rest + [ASKED]
    if wh == "whose":
        return _whose(parser, rest)
    held = _held_question(parser, wh, rest)
    if held is not None:
        return held
    # "how many birds did you see": "many" determines the noun phrase, as "which" does
    if wh in w["manner_wh"] and rest and rest[0] in w["quantity_words"]:
        wh, rest = rest[0], rest[1:]
        end = _noun_phrase_end(parser, rest)
        if end is None:
            return parser.parse([ASKED] + rest[1:], Mode.WH)  # "how many people live in bergen"
        rest = rest[end:]
        if rest and rest[0] in w["copulas"] and len(rest) > 1:
            return parser.parse([ASKED] + rest, Mode.WH)  # "how many people are from jordan"
        return _inverted(parser, rest, Mode.WH)
    # "what day is ...", "which colour do you like", "which language does she speak": the wh
    # phrase takes its noun phrase, up to the verb group that follows it
    if wh in w["wh_determiners"] and rest and not parser.is_aux(rest[0]):
        end = _noun_phrase_end(parser, rest)
        if end is not None:
            rest = rest[end:]
        elif not morph.can_be_verb(rest[0]):
            rest = rest[1:]
    if not rest:
        return None
    mode = Mode.WH_PLACE if wh in w["wh_location"] else Mode.WH
    place = wh in w["wh_place"]
    first = rest[0]
    if not parser.is_aux(first):
        return parser.parse([ASKED] + rest, mode)  # "who likes me": the wh word is the subject
    inverted = rest[1:]
    if inverted and inverted[0] == "not":
        parser.stance.negate()
        inverted = inverted[1:]
    if first in w["copulas"]:
        if not inverted or inverted[0] in w["prepositions"] or morph.is_gerund(inverted[0]):
            return parser.parse([ASKED] + rest, mode)  # "who is from mexico", "who is reading"
        if len(inverted) > 1 and morph.verb_lemma(inverted[0]) in w["naming_verbs"] and morph.is_participle(inverted[0]):
            return parser.parse([ASKED] + rest, mode)  # "who is called kiwi": the asked one bears the name
        if _predicative(parser, inverted):
            return parser.parse([ASKED] + rest, mode)  # "who was born in enugu", "who is afraid of wasps"
        if wh in w["wh_person"] and inverted[0] in w["indefinite_articles"]:
            return parser.parse([ASKED] + rest, mode)  # "who is a pharmacist": the asked one is the subject
        end = 1 if parser.is_pronoun(inverted[0]) and len(inverted) > 1 else _predicate_start(parser, inverted)
        if end is None:
            # "what is a cat", "what is my favorite food": identity or attribute
            return parser.parse(inverted + [first, ASKED], mode)
        return parser.parse(inverted[:end] + [first] + inverted[end:], mode, place_wh=place)
    if inverted and morph.can_be_verb(inverted[0]) and not parser.is_pronoun(inverted[0]) \
            and not parser.is_determiner(inverted[0]) and morph.is_known(inverted[0]) \
            and morph.verb_form(inverted[0]) in ("base", "past") and first in parser.g.modals:
        return parser.parse([ASKED] + rest, mode)  # "who can sing"
    # after "do"/"does"/"did" the verb is in its base form ("when does Ana | fix nets", not "does
    # Ana fix | nets", a noun and a verb), as in a yes/no question
    end = _base_verb(parser, inverted) if first in w["do_support"] else None
    end = end if end is not None else parser.find_verb(inverted)
    if end is None:
        if first in w["perfect"] or first in w["do_support"]:
            return parser.parse([ASKED] + rest, mode)  # "who has a cat": have is the main verb
        return None
    return parser.parse(inverted[:end] + [first] + inverted[end:], mode, place_wh=place)


def _inverted(parser: ClauseGrammar, rest: list[str], mode: Mode) -> list[RawTriple] | None:
    """An auxiliary, the subject and the rest: "did you see ?", "does yusuf have ?"."""
    first, inverted = rest[0], rest[1:]
    end = parser.find_verb(inverted)
    if end is None:
        return parser.parse([ASKED] + rest, mode)
    return parser.parse(inverted[:end] + [first] + inverted[end:], mode)


def _noun_phrase_end(parser: ClauseGrammar, tokens: list[str]) -> int | None:
    """Where the noun phrase after a wh-determiner ends: at the first auxiliary or modal
    ("language | does she speak", "kinds of fruit | do I eat"), None when none follows."""
    for i, token in enumerate(tokens[:5]):
        if i > 0 and parser.is_aux(token):
            return i
    return None


def _predicative(parser: ClauseGrammar, tokens: list[str]) -> bool:
    """A fronted copula followed by a participle or adjective and its preposition ("born in",
    "married to", "afraid of"): nothing there is a subject, so the wh-word is."""
    if len(tokens) < 2 or tokens[1] not in parser.w["prepositions"]:
        return False
    word = tokens[0]
    if parser.is_pronoun(word) or parser.is_determiner(word) or morph.can_be_noun(word) and not (
            morph.is_participle(word) or morph.is_adjective(word)):
        return False
    return morph.is_participle(word) or morph.is_adjective(word)


def _base_verb(parser: ClauseGrammar, tokens: list[str]) -> int | None:
    """After "do"/"does"/"did" the verb is in its base form: the first word that can be one,
    after a subject ("does Miquidi | love clocks", not "does Miquidi love | clocks")."""
    for k in range(1, len(tokens)):
        word, previous = tokens[k], tokens[k - 1]
        if previous in parser.w["prepositions"] or parser.is_determiner(previous) or previous == POSSESSIVE:
            continue
        if parser.is_determiner(word) or parser.is_pronoun(word) or word in parser.w["prepositions"]:
            continue
        if morph.is_known(word) and morph.can_be_verb(word) and morph.verb_lemma(word) == word:
            return k
    return None


def _owned(parser: ClauseGrammar, triples: list[RawTriple] | None) -> list[RawTriple] | None:
    """"Is that Aiko's bike?": asks whether Aiko owns it, as "That is Aiko's bike" states."""
    if not triples:
        return triples
    demonstratives = parser.g.pronouns.get("demonstrative", ())
    out = []
    for t in triples:
        if t.predicate == "be" and t.subject.owner and t.object.words and t.object.words[0] in demonstratives \
                and not parser._is_attribute(t.subject):
            t = RawTriple(NounPhrase([t.subject.owner]), "own", NounPhrase(list(t.subject.words)))
        out.append(t)
    return out


def _predicate_start(parser: ClauseGrammar, tokens: list[str]) -> int | None:
    """After a fronted copula: where the subject ends. "is Aiko | married to", "is Yusuf |
    afraid of": a participle or adjective with its preposition starts the predicate."""
    complementisers = parser.w["complementisers"] | parser.w["embedding_complementisers"]
    for k in range(1, len(tokens) - 1):
        if _predicative(parser, tokens[k:]):
            return k
        if tokens[k] in parser.g.certainty_adjectives and tokens[k + 1] in complementisers:
            return k  # "is Sven | sure that ...": the certainty adjective starts the predicate
    return parser.copular_subject_end(tokens)


def _whose(parser: ClauseGrammar, rest: list[str]) -> list[RawTriple] | None:
    """"Whose bike is it?", "whose favourite colour is orange?", "whose sister is Priya?": the
    owner is asked; in declarative order "it is ?'s bike", which the copula's rules read."""
    w = parser.w
    for i, token in enumerate(rest):
        if i > 0 and token in w["copulas"] and i + 1 < len(rest):
            owned, subject = rest[:i], rest[i + 1:]
            if len(subject) == 1 and parser.is_pronoun(subject[0]):
                subject = [min(parser.g.pronouns["demonstrative"])]  # "whose bike is it": this is ?'s bike
            return parser.parse(subject + [token, ASKED, POSSESSIVE] + owned, Mode.WH)
    return None


def embedded_wh(parser: ClauseGrammar, tokens: list[str]) -> list[RawTriple] | None:
    """An embedded question: "(do you know) what a dog is", "(tell me) what is a dog"."""
    if len(tokens) > 1 and parser.is_aux(tokens[1]):
        return wh_question(parser, tokens)
    rest = tokens[1:]
    if not rest:
        return None
    if rest[-1] in parser.w["copulas"]:
        mode = Mode.WH_PLACE if tokens[0] in parser.w["wh_location"] else Mode.WH
        return parser.parse(rest + [ASKED], mode)
    return parser.parse(rest, Mode.WH)


def _possessed_end(parser: ClauseGrammar, tokens: list[str]) -> int:
    """The end of a possessed noun phrase: "your best friend | selene"."""
    i = 1
    while i < len(tokens) and (tokens[i] in parser.w["attribute_adjectives"]
                               or (morph.is_adjective(tokens[i]) and not morph.can_be_noun(tokens[i]))):
        i += 1
    i += 1
    while i + 1 < len(tokens) and tokens[i] == POSSESSIVE:
        i += 2
    return min(i, len(tokens))


def yes_no_question(parser: ClauseGrammar, tokens: list[str]) -> list[RawTriple] | None:
    """Parses "do you like cats", "is your best friend Selene", "can a bird sing a song"."""
    w = parser.w
    first, inverted = tokens[0], _without_adverbs(parser, tokens[1:])
    if inverted and inverted[0] == "not":
        parser.stance.negate()
        inverted = inverted[1:]
    if not inverted:
        return None
    if first in w["copulas"]:
        if parser.is_pronoun(inverted[0]):
            end = 1
        else:
            end = _predicate_start(parser, inverted)
            if end is None:
                if inverted[0] in w["possessive_determiners"]:
                    end = _possessed_end(parser, inverted)
                else:
                    later = [i for i, t in enumerate(inverted) if i > 0 and (
                        parser.g.possessive_kind(t) or t in w["determiners"])]
                    end = later[0] if later else 1
        return _owned(parser, parser.parse(inverted[:end] + [first] + inverted[end:], Mode.YES_NO))
    end = _base_verb(parser, inverted) if first in w["do_support"] else None
    end = end if end is not None else parser.find_verb(inverted)
    if end is None:
        return None
    return parser.parse(inverted[:end] + [first] + inverted[end:], Mode.YES_NO)
