"""Which stored claims answer a question: one rule for every predicate (issue 9, point 1).

A statement and a question about it are parsed by the same clause grammar, but a question often
says less than the statement did: "Where does Priya live?" asks ``live`` where "Priya lives in
Pune" stored ``live-in``; "Who cooks paella?" asks for ``paella`` where "Lucía cooks paella on
Sundays" stored ``paella on sundays``; "What is my job?" asks for a relation that "I am a nurse"
and "I work as a nurse" both state. The rules here are the grammar's, read from
``grammars/en/dialogue.toml``:

- ``[asked_relations]``: a noun or verb a question asks with, and the stored predicates that
  answer it (``be:person`` is "be" with an object WordNet files under person: a job, not "tall").
- ``[wh_particles]``: the particles of a stored predicate that a wh-word asks for ("where" asks
  for in/at/from…, so "Where does Kofi work?" reaches ``work-in`` and not ``work-as``).

No predicate or word of a test is named in code.
"""

from __future__ import annotations

from functools import lru_cache

from leolani_cli.language.grammar import load_grammar
from leolani_cli.language import morphology as morph

# In [asked_relations]: when no relation answers, any predicate does ("What does a rabbit do?").
ANY = "*"

# Words of a label that say nothing of what it names ("the market" is the market).
_ARTICLES = frozenset({"a", "an", "the", "some", "any"})


def _table(section: str) -> dict[str, list[str]]:
    return {k: v.split() for k, v in load_grammar().dialogue_words.get(section, {}).items()}


@lru_cache(maxsize=1)
def asked_relations() -> dict[str, list[str]]:
    """``[asked_relations]``: question word -> the stored predicates (``pred`` or ``pred:kind``)."""
    return _table("asked_relations")


@lru_cache(maxsize=1)
def wh_particles() -> dict[str, list[str]]:
    """``[wh_particles]``: wh-word -> the particles of the stored predicates it asks for."""
    return _table("wh_particles")


def content_words(label: str | None) -> list[str]:
    """A label's words, case-folded and singular, without articles: "the old Stamps" -> old stamp."""
    if not label:
        return []
    words = label.replace("-", " ").casefold().split()
    return [morph.singular(w) for w in words if w not in _ARTICLES]


def object_matches(asked: str | None, stored: str) -> bool:
    """The stored object names what the question says: every word the question has is in it
    ("stamps" reaches "old stamps", "paella" reaches "paella on sundays")."""
    if asked is None:
        return True
    want, have = content_words(asked), content_words(stored)
    if bool(want) and all(w in have for w in want):
        return True
    # A kind reaches its members: "Who has a bird?" finds a parrot, "Who is a musician?" a violinist.
    return len(want) <= 2 and knows_kind_of(stored) and is_a(stored, " ".join(want))


@lru_cache(maxsize=65536)
def label_kinds(label: str) -> frozenset[str]:
    """The kinds an entity so labelled is of, as the brain's kind index keeps them
    (`brain_store.kind_index`): WordNet noun synsets ("n" and the offset) by `is_a`'s rule, the
    whole phrase when WordNet has it, else its head. An entity is indexed under a kind exactly
    when `object_matches` reaches it by that kind; a label WordNet does not know has none."""
    from leolani_cli.lexicon.kinds import hypernym_offsets, known_noun

    words = content_words(label)
    if not words:
        return frozenset()
    phrase = " ".join(words)
    return frozenset("n" + o for o in hypernym_offsets(phrase if known_noun(phrase) else words[-1]))


def kind_keys(asked: str) -> frozenset[str]:
    """The kind-index keys of the kind a question's object names ("Who likes birds?": bird's
    synset), as `object_matches` takes it (one or two words); empty when it names no kind."""
    from leolani_cli.lexicon.kinds import kind_offsets

    want = content_words(asked)
    return frozenset("n" + o for o in kind_offsets(" ".join(want))) if 0 < len(want) <= 2 else frozenset()


def object_word_specs(asked: str, kinds: bool = True) -> list[list[list[str]]]:
    """What the store's label-word index is asked for the objects `object_matches` accepts (each
    spec a list of groups; a label with a word of every group of one spec is found): every word
    of the question, in each form whose singular it is ("stamp", "stamps"); and, when the
    question names a kind, the head of every noun of that kind ("bird": parrot, heron…). A
    superset: `object_matches` still decides. Without ``kinds``, the question's words only (the
    brain's kind index finds the members: `label_kinds`)."""
    want = content_words(asked)
    if not want:
        return []
    specs = [[_noun_forms(w) for w in want]]
    kind = " ".join(want)
    if kinds and len(want) <= 2:
        from leolani_cli.lexicon.kinds import known_noun

        if known_noun(kind):
            specs.append([list(_kind_forms(kind))])
    return specs


@lru_cache(maxsize=64)
def _kind_forms(kind: str) -> tuple[str, ...]:
    """The head word of every noun of a kind, in each of its forms (WordNet's: the same each time)."""
    from leolani_cli.lexicon.kinds import member_lemmas

    heads = {words[-1] for lemma in member_lemmas(kind) if (words := content_words(lemma))}
    return tuple(sorted({f for h in heads for f in _noun_forms(h)}))


@lru_cache(maxsize=65536)
def _noun_forms(word: str) -> list[str]:
    """A singular noun and its plurals, as labels may have it."""
    return list(dict.fromkeys([word, morph.plural(word), *morph.inflections(word, "NNS")]))


def is_a(label: str, kind: str) -> bool:
    """Whether WordNet files some noun sense of the label's head word under ``kind``."""
    from leolani_cli.lexicon.kinds import noun_is_a

    from leolani_cli.lexicon.kinds import known_noun

    words = content_words(label)
    if not words:
        return False
    # The whole phrase when WordNet has it ("teddy bear" is a toy, not a bear), else its head.
    phrase = " ".join(words)
    head = phrase if known_noun(phrase) else words[-1]
    return noun_is_a(head, kind) or any(noun_is_a(head, k) for k in _table("kinds_as_said").get(kind, []))


def _verb(predicate: str) -> tuple[str, str]:
    verb, _, particle = predicate.partition("-")
    return verb, particle


def predicate_matches(asked: str | None, wh: str | None, stored: str, stored_object: str,
                      object_asked: bool) -> bool:
    """Whether a stored predicate (with its object) answers the question's predicate.

    Args:
        asked: the question's predicate (None or ``do`` for any).
        wh: the question word (None for a yes/no question).
        stored: the stored claim's predicate.
        stored_object: the stored claim's object label (a relation may restrict its kind).
        object_asked: the question asks for the object (what/which/where…), not the subject.
    """
    relations = asked_relations()
    if asked in relations:
        for entry in relations[asked]:
            predicate, _, kind = entry.partition(":")
            if predicate == stored and (not kind or is_a(stored_object, kind)):
                return True
        return False
    if asked is None or asked == stored or stored in _table("equivalent_predicates").get(asked, []) \
            or stored in _table("stronger_predicates").get(asked, []) or stored in same_feelings(asked):
        return True  # "who likes jazz" reaches "Noor loves jazz"
    verb, particle = _verb(asked)
    stored_verb, stored_particle = _verb(stored)
    if verb != stored_verb or particle:
        return False
    # The question leaves the particle out: "where" asks for a place particle, "when" for a
    # time (a date has digits); a yes/no or who question reaches any ("Does Priya sing?").
    if wh in wh_particles():
        if stored_particle not in wh_particles()[wh]:
            return False
        if wh in load_grammar().words["wh_place"] and wh not in load_grammar().words["wh_location"]:
            return _a_time(stored_object)
        return not _a_time(stored_object)
    return not object_asked


def _a_time(label: str) -> bool:
    """A time an object says: a date (it has digits: "1987") or a time noun ("Mondays", "the morning")."""
    words = load_grammar().words
    return any(c.isdigit() for c in label) or any(
        w in words["time_nouns"] or morph.singular(w) in words["time_nouns"] or w.endswith("s") and w[:-1] in words["time_nouns"]
        for w in label.casefold().split())


def candidate_predicates(asked: str | None) -> list[str] | None:
    """The stored predicates a question with this predicate can reach (None: any)."""
    if asked is None:
        return None
    if asked in asked_relations():
        if ANY in asked_relations()[asked]:
            return None
        return sorted({entry.partition(":")[0] for entry in asked_relations()[asked]})
    verb, particle = _verb(asked)
    same = _table("equivalent_predicates").get(asked, []) + _table("stronger_predicates").get(asked, []) \
        + same_feelings(asked)
    if particle:
        return [asked, *same]
    return [asked, *same] + [f"{verb}-{p}" for p in load_grammar().words["prepositions"]]


def feeling_predicates(asked: str) -> tuple[list[str], list[str]]:
    """The stored predicates that answer a yes/no question on a feeling yes, and those that answer
    it no (``[stronger_predicates]``, ``[opposite_predicates]``)."""
    stronger, opposite = _table("stronger_predicates").get(asked, []), _table("opposite_predicates").get(asked, [])
    # Opposition goes both ways: "detest" is the opposite of "like" as "like" is of "detest".
    opposite = list(dict.fromkeys(opposite + [k for k, v in _table("opposite_predicates").items() if asked in v]))
    return stronger, opposite + _opposite_feelings(asked)


@lru_cache(maxsize=1)
def _feelings() -> dict[str, tuple[str, str]]:
    """The feeling predicates of the lexicon (``be-afraid-of``): their emotion and preposition."""
    g = load_grammar()
    out = {}
    for word in g.sentiment:
        adjective, _, preposition = word.partition("-")
        if preposition and adjective in g.emotions:
            out[f"be-{word}"] = (g.emotions[adjective], preposition)
    return out


def feeling_strength(predicate: str) -> float | None:
    """How strong a feeling a predicate is, by the lexicon's ``[sentiment]``: a verb of feeling
    (``love`` 1, ``hate`` -1) or a feeling adjective with its preposition (``be-afraid-of`` -1);
    None for any other predicate ("work-at", "be")."""
    sentiment = load_grammar().sentiment
    if predicate in sentiment:
        return sentiment[predicate]
    feeling = predicate.removeprefix("be-")
    if feeling != predicate and "-" in feeling and feeling in sentiment:
        return sentiment[feeling]
    return None


def same_feelings(asked: str) -> list[str]:
    """ "Is Lina afraid of dogs?" after "Lina is scared of dogs": feeling predicates of one
    emotion (lexicon ``[emotions]``) and one preposition answer each other."""
    feeling = _feelings().get(asked)
    return [p for p, f in _feelings().items() if feeling and f == feeling and p != asked]


def _opposite_feelings(asked: str) -> list[str]:
    """ "Does Yusuf like wasps?" after "Yusuf is afraid of wasps": the feeling predicates of an
    adjective and its preposition (``be-afraid-of``, lexicon ``[sentiment]``) whose sentiment has
    the other sign than the asked verb's answer it no."""
    sentiment = load_grammar().sentiment
    felt = sentiment.get(asked, 0.0)
    return [f"be-{word}" for word, value in sentiment.items()
            if "-" in word and felt and value and (value > 0) != (felt > 0)]


def perfect_as_said(predicate: str, utterances: list[str]) -> bool:
    """Whether the source said the claim in the present perfect ("I have never been to Cairo")."""
    from leolani_cli.language.tokens import tokenize

    verb = predicate.partition("-")[0]
    grammar = load_grammar()
    for text in utterances:
        tokens, _ = tokenize(text, grammar)
        for i, token in enumerate(tokens):
            if token in grammar.words["perfect"] and any(
                    morph.verb_lemma(t) == verb and (morph.is_participle(t) or morph.is_gerund(t)) for t in tokens[i + 1:i + 4]):
                return True  # ("I have been living in Bergen": the perfect, of a progressive)
    return False


def progressive_as_said(predicate: str, utterances: list[str]) -> bool:
    """Whether the source said the claim's verb in the progressive, a form of "be" and its "-ing"
    ("My mother is visiting us": she is visiting, not she visits)."""
    return any(_said_progressive(predicate, text) for text in utterances)


@lru_cache(maxsize=65536)
def _said_progressive(predicate: str, text: str) -> bool:
    from leolani_cli.language.tokens import tokenize

    verb = predicate.partition("-")[0]
    grammar = load_grammar()
    if not verb or verb in grammar.words["copulas"]:
        return False
    tokens, _ = tokenize(text, grammar)
    skip = set(grammar.words["negations"]) | set(grammar.words["fillers"])
    for i, token in enumerate(tokens):
        if token not in grammar.words["copulas"] or token in grammar.words["past_auxiliaries"]:
            continue
        rest = [t for t in tokens[i + 1:i + 4] if t not in skip]
        if rest and morph.is_gerund(rest[0]) and morph.verb_lemma(rest[0]) == verb:
            return True
    return False


def modal_as_said(predicate: str, utterances: list[str]) -> str | None:
    """The modal its source said the claim's verb with, when it is sure ("Kiwi can talk": can;
    not "might", which is a doubt the perspective keeps); None when said without one."""
    from leolani_cli.language.tokens import tokenize

    verb = predicate.partition("-")[0]
    grammar = load_grammar()
    skip = set(grammar.words["negations"]) | set(grammar.words["fillers"])
    for text in utterances:
        tokens, _ = tokenize(text, grammar)
        for i, token in enumerate(tokens):
            modal = grammar.modals.get(token)
            if modal is None or modal[1] < 1.0 or token in grammar.words["auxiliaries"]:
                continue
            rest = [t for t in tokens[i + 1:i + 4] if t not in skip]
            if rest and rest[0] == verb:
                return token
    return None


def past_as_said(predicate: str, utterances: list[str]) -> bool:
    """Whether the source said the claim's verb in the past ("I grew up in Porto")."""
    return any(_said_past(predicate, text) for text in utterances)


@lru_cache(maxsize=65536)
def _said_past(predicate: str, text: str) -> bool:
    # (asked of every mention an answer or a reaction weighs: the same words each time)
    from leolani_cli.language.tokens import tokenize

    verb, _, particle = predicate.partition("-")
    grammar = load_grammar()
    tokens, _ = tokenize(text, grammar)
    for i, token in enumerate(tokens):
        # (the claim's own verb: with its particle after it, "was from", not "was wrong")
        if morph.verb_lemma(token) == verb and token != verb and morph.verb_form(token) == "past" \
                and (not particle or particle.split("-")[0] in tokens[i + 1:i + 4]):
            return True
        # "did not eat", "was born": a past auxiliary before the verb
        if token in grammar.words["past_auxiliaries"] and verb in tokens[i + 1:i + 4] and verb != "be":
            return True
        # "used to live": what was so once
        if any(tokens[i:i + len(h.split())] == h.split() and verb in tokens[i + len(h.split()):i + len(h.split()) + 2]
               for h in grammar.words["past_habituals"]):
            return True
    return False


def knows_kind_of(label: str) -> bool:
    """Whether WordNet has the label (or its head) as a noun: only then can a kind rule it out."""
    from leolani_cli.lexicon.kinds import known_noun

    words = content_words(label)
    return bool(words) and (known_noun(" ".join(words)) or known_noun(words[-1]))


def asked_noun(utterance: str) -> str | None:
    """The kind a which/what question names ("Which animal does Sven have?": animal), or None.

    The noun right after a wh-determiner, when the word after it is not a verb group (what does):
    the question asks for a thing of that kind.
    """
    grammar = load_grammar()
    words = [w.strip("?!.,").casefold() for w in utterance.split()]
    if len(words) > 3 and words[0] in grammar.words["manner_wh"] and words[1] in grammar.words["quantity_words"]:
        words = words[1:]  # "how many birds": many is the determiner
    if len(words) < 3 or words[0] not in grammar.words["wh_determiners"] | grammar.words["quantity_words"] \
            or words[0] == "whose":
        return None
    noun = words[1]
    # "kinds of fruit", "pieces of furniture": the kind is after "of"
    if noun in part_words() or morph.singular(noun) in part_words():
        if len(words) > 3 and words[2] in grammar.words["prepositions"]:
            noun = words[3]
    if noun in grammar.words["auxiliaries"] or noun in grammar.modals or noun in grammar.words["copulas"]:
        return None
    return morph.singular(noun)


def object_as_said(label: str, utterances: list[str]) -> str | None:
    """The object as its source said it: its article and number ("a taxi", "the cello", "old
    stamps"), found by the label's words in what was said (newest first); None when not found.

    The brain keeps an object's lemma ("stamp"); English says it with the determiner and number
    the speaker used, which only the utterance still has.
    """
    from leolani_cli.language.tokens import tokenize

    grammar = load_grammar()
    want = content_words(label)
    if not want:
        return None
    for text in utterances:
        tokens, _ = tokenize(text, grammar)
        # Names keep the capitals they were written with ("to Cairo"): the word as written.
        written = {w.strip(".,!?;:\"'").casefold(): w.strip(".,!?;:\"'") for w in text.split()[1:]
                   if w[:1].isupper()}
        tokens = [written.get(t, t) for t in tokens]
        # The label's words, as `content_words` has them, without articles: an article inside
        # the phrase is said as it was ("hiking in the mountains").
        kept = [(j, t) for j, t in enumerate(tokens) if t.casefold() not in _ARTICLES]
        n = len(want)
        for k in range(len(kept) - n + 1):
            found = kept[k:k + n]
            if [morph.singular(t.casefold()) for _, t in found] != want:
                continue
            i, last = found[0][0], found[-1][0]
            span = tokens[i:last + 1]
            before = tokens[i - 1] if i > 0 else ""
            if before in grammar.words["determiners"] and before not in grammar.pronouns.get("demonstrative", ()):
                return " ".join([before, *span])
            return " ".join(span)
    return None


def _words(key: str) -> list[str]:
    return load_grammar().dialogue_words.get("identity", {}).get(key, "").split()


def name_predicates() -> list[str]:
    """``[identity] name``: the predicates that ask a name ("what is my name", "are you called")."""
    return _words("name")


def knowing_predicates() -> list[str]:
    """``[identity] know``: "do you know my name"."""
    return _words("know")


def remembering_predicates() -> list[str]:
    """``[identity] remember``: "do you remember me"."""
    return _words("remember")


def part_words() -> list[str]:
    """``[counting] parts``: nouns that count pieces or kinds of something ("pieces of furniture")."""
    return load_grammar().dialogue_words.get("counting", {}).get("parts", "").split()


def counted(label: str) -> bool:
    """Whether an object says how many it is ("three sister", "2 cats", "fifteen cousins")."""
    return how_many(label)[0] > 0


def how_many(label: str) -> tuple[int, str]:
    """The number a counted object says and what it counts ("two sisters": 2, "sister"); 0 and
    the label when it says none."""
    from leolani_cli.language.numbers import spoken_number

    words = content_words(label)
    number = spoken_number(words, load_grammar().number_words)
    if not number or number[1] >= len(words):
        return 0, label
    return number[0], " ".join(words[number[1]:])


def indefinite(label: str | None) -> bool:
    """Whether a label is an indefinite pronoun (``[words] indefinite_pronouns``: "someone",
    "anything"), which names no entity: a question it fills leaves that element open."""
    words = content_words(label)
    return len(words) == 1 and words[0] in load_grammar().words.get("indefinite_pronouns", [])


def anyone_words() -> list[str]:
    """``[identity] anyone``: "do you know anyone from Togo"."""
    return _words("anyone")


def unanswerable_wh() -> list[str]:
    """``[identity] cannot``: wh-words whose answers are not claims ("why is the sky blue")."""
    return _words("cannot")


def last_words() -> list[str]:
    """``[identity] last``: "when did you last see Kwame" asks for the latest time, not the first."""
    return _words("last")


def time_as_said(utterances: list[str], claimed: str = "") -> str | None:
    """When the source said a thing is done, in words that hold whenever they are said again
    ("every Sunday", "on Mondays", "in the morning"; not "yesterday" or "last week", which were
    true of the day they were said): the first such time phrase ending or opening an utterance,
    its names capitalised as written. None when none, or when it is the claim's own object
    ("born in 1987": ``claimed`` "1987").
    """
    for text in utterances:
        phrase = _said_time(text)
        if phrase and not (claimed and set(claimed.casefold().split()) <= set(phrase.casefold().split())):
            return phrase
    return None


@lru_cache(maxsize=4096)
def _said_time(text: str) -> str | None:
    from leolani_cli.language.analysis import Context
    from leolani_cli.language.clauses import ClauseParser
    from leolani_cli.language.perspective import Stance
    from leolani_cli.language.tokens import tokenize

    grammar = load_grammar()
    w = grammar.words
    tokens, capitalised = tokenize(text, grammar)
    tokens = [t for t in tokens if t.isalnum() or "-" in t]
    parser = ClauseParser(grammar, Context(), Stance())
    lasting = w["time_quantifiers"] | w["time_prepositions"]
    for i in range(len(tokens)):
        size = parser.time_phrase(tokens, i)
        if size and tokens[i] in lasting and (i + size == len(tokens) or i == 0 and size < len(tokens)) \
                and tokens[i + size - 1] not in w["time_postpositions"]:
            return " ".join(t.capitalize() if t in capitalised else t for t in tokens[i:i + size])
    return None
