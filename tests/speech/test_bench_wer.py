"""The speech benchmark's word error rate: edits counted once, names apart, spelling folded."""

from bench.bench_speech import align, errors, normalise, person_lines


def test_a_misheard_name_is_a_name_error_and_not_a_word_error():
    assert errors(normalise("My name is Selene."), normalise("my name is Salina"), {"selene"}) == {
        "words": 3, "word_errors": 0, "names": 1, "name_errors": 1}


def test_insertions_deletions_and_substitutions_are_one_error_each():
    ref, hyp = normalise("I like a cat more"), normalise("I like our cat tomorrow please")
    pairs = align(ref, hyp)
    assert [r for r, _ in pairs if r] == ref and [h for _, h in pairs if h] == hyp
    assert pairs[:4] == [("i", "i"), ("like", "like"), ("a", "our"), ("cat", "cat")]
    assert errors(ref, hyp, set())["word_errors"] == 3


def test_numbers_case_and_punctuation_are_folded():
    assert normalise("Now I know one person, from Mexico!") == normalise("now i know 1 person from mexico")


def test_the_golden_transcripts_give_at_least_thirty_distinct_person_lines_and_their_names():
    lines, names = person_lines(1000)
    assert len(lines) >= 30 and len(set(lines)) == len(lines)
    assert {"selene", "bram", "lenka", "leolani"} <= names
    assert not any(line.startswith(("L:", "@", "[")) for line in lines)


def test_the_grammars_contractions_are_folded_on_both_sides():
    # She reads "I'm" as "I am" (grammars/en/lexicon.toml), so the recogniser writing either is right.
    assert normalise("Do you know where I am from?") == normalise("Do you know where I'm from?")
    assert normalise("It's a cat.") == ["it", "is", "a", "cat"]
    assert errors(normalise("I am from Mexico."), normalise("I'm from Texas."), set())["word_errors"] == 1
