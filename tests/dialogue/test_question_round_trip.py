"""Statement -> question round trip (issue 9): whatever she is told, she can be asked about.

For random (subject, predicate, object) drawn from the grammar's vocabulary, the statement is
phrased by her own realiser (`Speech.claim`, the grammar's phrasing) and told by a friend; then
each question form about it is asked (what/where … for the object, who for the subject, a yes/no
question) and the answer must name what was asked for. Real grammar, real brain, real dialogue:
a transcript per batch, replayed on a fresh memory brain. The rate must be at least 95 % of
2,000 samples.
"""

from __future__ import annotations

import random
import re
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from leolani_cli.dialogue.language import Speech
from leolani_cli.dialogue.replay import run_transcript
from leolani_cli.dialogue.transcript import read_transcript
from leolani_cli.language import morphology as morph
from leolani_cli.language.grammar import load_grammar

SAMPLES = 2000
BATCH = 50
TARGET = 0.95

# Made-up names and places: not words of the lexicon, so the grammar must take them as names.
_SYLLABLES = ["ka", "lo", "mi", "ren", "tu", "sa", "vo", "di", "ne", "ra", "bel", "qui", "zo", "fa", "ti"]


def _name(rng: random.Random) -> str:
    while True:
        word = "".join(rng.choice(_SYLLABLES) for _ in range(rng.randint(2, 3)))
        if not morph.is_known(word):
            return word.capitalize()


def _vocabulary() -> tuple[list[str], list[str], list[str]]:
    """Verbs with a thing as object, verbs with a place, and things: from the grammar's data."""
    grammar = load_grammar()
    feelings = [w for w, v in grammar.sentiment.items() if morph.can_be_verb(w) and v != 0
                and w not in grammar.cognition]
    doing = list(grammar.verb_classes["implicit_thing"])
    thing_verbs = sorted({v for v in feelings + doing if v not in grammar.saying and morph.verb_form(v) == "base"})
    place_predicates = ["live-in", "work-in", "be-from", "study-in"]
    from brain_store.ontology import load_ontology

    ontology = load_ontology()
    things = sorted({label for cls, label in ontology.labels.items() if " " not in label and label.isalpha()
                     and morph.can_be_noun(label) and label not in ("person", "thing", "agent")})
    return thing_verbs, place_predicates, things


def _sample(rng: random.Random, vocabulary) -> tuple[str, str, str, bool]:
    thing_verbs, place_predicates, things = vocabulary
    subject = _name(rng)
    if rng.random() < 0.3:
        return subject, rng.choice(place_predicates), _name(rng), True
    return subject, rng.choice(thing_verbs), rng.choice(things), False


def _questions(subject: str, predicate: str, obj: str, place: bool) -> list[tuple[str, str]]:
    """Each question form about the claim, with the word its answer must contain."""
    verb, _, particle = predicate.partition("-")
    if verb == "be":
        return [(f"Where is {subject} {particle}?", obj), (f"Who is {particle} {obj}?", subject),
                (f"Is {subject} {particle} {obj}?", "yes")]
    third = morph.third_person(verb)
    if place:
        return [(f"Where does {subject} {verb}?", obj), (f"Who {third} {particle} {obj}?", subject),
                (f"Does {subject} {verb} {particle} {obj}?", "yes")]
    plural = morph.plural(obj)
    return [(f"What does {subject} {verb}?", obj), (f"Who {third} {plural}?", subject),
            (f"Does {subject} {verb} {plural}?", "yes")]


def _names(answer: str, word: str) -> bool:
    """The answer has the word (in the plural, or with an article, is fine)."""
    words = re.findall(r"\w+", answer.casefold())
    return word.casefold() in words or word.casefold() in {morph.singular(w) for w in words}


def round_trip_rate(samples: int, seed: int, tmp: Path) -> tuple[float, list[str]]:
    rng = random.Random(seed)
    vocabulary = _vocabulary()
    speech = Speech()
    passed, failures, total = 0, [], 0
    for start in range(0, samples, BATCH):
        lines = ["# round trip", "@date 2024-01-01T09:00"]
        asked: list[tuple[int, str, str]] = []
        teller = _name(rng)
        lines += [f"@friend {teller}", f"[{teller} arrives]"]
        for _ in range(min(BATCH, samples - start)):
            subject, predicate, obj, place = _sample(rng, vocabulary)
            while subject == teller:  # the teller's own claims are "you", not a third person
                subject, predicate, obj, place = _sample(rng, vocabulary)
            lines.append(f"@friend {subject}")
            statement = speech.claim(subject, predicate, obj, kind=lambda label: label == obj and not place,
                                     proper=lambda label: label in (subject, obj) and (label == subject or place))
            lines.append(f"{teller}: {statement}.")
            for question, word in _questions(subject, predicate, obj, place):
                lines.append(f"{teller}: {question}")
                asked.append((len(lines), word, f"{statement} / {question}"))
        path = tmp / f"batch{start}.txt"
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        result = run_transcript(read_transcript(path))
        said = {b.line: " ".join(b.said) for b in result.blocks}
        by_sample: dict[int, bool] = {}
        for index, (line, word, what) in enumerate(asked):
            ok = _names(said.get(line, ""), word)
            sample = index // 3
            by_sample[sample] = by_sample.get(sample, True) and ok
            if not ok and len(failures) < 20:
                failures.append(f"{what} -> {said.get(line, '')!r}")
        passed += sum(by_sample.values())
        total += len(by_sample)
    return passed / total, failures


def test_statement_to_question_round_trip(tmp_path):
    rate, failures = round_trip_rate(SAMPLES, seed=9, tmp=tmp_path)
    assert rate >= TARGET, f"round trip {rate:.1%} < {TARGET:.0%}; e.g.\n" + "\n".join(failures)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(min_value=0, max_value=10_000))
def test_round_trip_holds_for_any_draw(seed, tmp_path_factory):
    """Hypothesis draws the seed: no lucky one carries the rate (a small batch per draw)."""
    rate, failures = round_trip_rate(BATCH, seed=seed, tmp=tmp_path_factory.mktemp("draw"))
    assert rate >= 0.9, "\n".join(failures)
