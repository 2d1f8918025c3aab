"""Questions that name neither subject nor object ("Who works?", "Who knows someone?", "Does
anyone like jazz?"): any claim the predicate reaches answers, read in a bounded part (issue 16,
point 3: a popular predicate has hundreds of thousands of claims)."""

from __future__ import annotations

from brain_store import open_brain
from leolani_cli.dialogue.answers import OPEN_READ
from leolani_cli.dialogue.ask import ask
from leolani_cli.dialogue.clock import WallClock
from tests.brain.helpers import rows_read, say


def _brain():
    brain = open_brain("memory:")
    say(brain, "Ines", "Ines", "work-as", "pilot", second=1)
    say(brain, "Rui", "Rui", "work-in", "Porto", second=2)
    say(brain, "Tiago", "Tiago", "know", "Rui", second=3)
    say(brain, "Marta", "Marta", "like", "fado", second=4)
    return brain


def _lines(brain, question: str, speaker: str = "Lenka") -> list[str]:
    return ask(brain, question, speaker, WallClock()).lines


def test_a_who_question_with_no_object_reaches_every_predicate_of_its_verb():
    assert _lines(_brain(), "Who works?") == ["Rui works in Porto, Rui said.", "Ines works as pilot, Ines said."]


def test_an_indefinite_pronoun_leaves_the_element_it_fills_open():
    brain = _brain()
    assert _lines(brain, "Who knows someone?") == ["Tiago knows Rui, Tiago said."]
    assert _lines(brain, "Who likes anything?") == ["Marta likes fado, Marta said."]
    assert _lines(brain, "Does anyone know Rui?") == ["Yes, Tiago knows Rui, Tiago said."]
    assert _lines(brain, "Does Tiago know anybody?") == ["Yes, Tiago knows Rui, Tiago said."]


def test_an_open_question_on_a_popular_predicate_reads_a_bounded_part_and_says_there_is_more():
    brain = _brain()
    for i in range(5 * OPEN_READ):
        say(brain, f"Teller{i}", f"Teller{i}", "like", f"dish number {i}", second=10 + i)
    read = rows_read(brain)
    lines = _lines(brain, "Who likes something?")
    assert len(lines) == 11 and lines[-1].startswith("I know at least ") and lines[-1].endswith(" more things.")
    assert all(" likes " in line for line in lines[:10])
    assert max(read) <= 2 * OPEN_READ  # rows of one read: a part, not the 500 claims of "like"


def test_what_she_does_not_know_of_anyone_she_says_so_of_anyone():
    brain = _brain()
    assert _lines(brain, "Does anyone like tea?") == ["I don't know whether anyone likes tea."]
    assert _lines(brain, "Is anybody from Quito?") == ["I don't know whether anybody is from Quito."]


def test_a_wh_word_that_asks_for_no_element_is_not_answered_yes():
    brain = _brain()
    say(brain, "Marta", "Marta", "love", "swimming in the sea", second=9, text="I love swimming in the sea.")
    assert _lines(brain, "Where does Marta love swimming?", "Marta") == ["You love swimming in the sea, you said."]
    assert _lines(brain, "Why does Marta like fado?") == ["Sorry, I don't know the answer to 'Why does Marta like fado' yet."]
    assert _lines(brain, "Does Marta like fado?") == ["Yes, Marta likes fado, Marta said."]


def _without_kind_index(brain):
    """The same brain as one of an earlier version, which has no kind index."""
    from pyoxigraph import RdfFormat, parse

    from brain_store.kind_index import KINDS_GRAPH

    held = list(parse(brain.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS))
    brain.backend.clear()
    brain.backend.add([q for q in held if q.graph_name != KINDS_GRAPH])
    brain._kinds_indexed = None
    return brain


def _members(brain):
    told = ["herons", "an old parrot", "teddy bears", "tabby cats", "mangoes", "a red bicycle", "violins",
            "the grand piano", "bird feeders", "Rose", "apple pie", "jazz", "a golden retriever"]
    for i, thing in enumerate(told):
        say(brain, f"Teller{i}", f"Teller{i}", "like", thing, second=20 + i, s_types=("person",),
            o_types=("person",) if thing == "Rose" else ())
    return brain


def test_a_question_naming_a_kind_finds_the_same_members_with_the_kind_index_as_without():
    questions = ["Who likes birds?", "Who likes animals?", "Who likes fruit?", "Who likes musical instruments?",
                 "Who likes vehicles?", "Who likes toys?", "Who likes dogs?"]
    indexed = _members(_brain())
    assert indexed.kinds_indexed()
    with_index = [_lines(indexed, q) for q in questions]
    plain = _without_kind_index(_members(_brain()))
    assert not plain.kinds_indexed()
    assert with_index == [_lines(plain, q) for q in questions]
    assert with_index[0] == ["Teller8 likes bird feeders, Teller8 said.", "Teller1 likes an old parrot, Teller1 said.",
                             "Teller0 likes herons, Teller0 said."]
    # A name is no noun: Rose is no flower, no wine (without the index, WordNet's "rose" was).
    assert not any("Rose" in line for q in ("Who likes flowers?", "Who likes food?") for line in _lines(indexed, q))


def test_a_question_naming_a_broad_kind_reads_a_bounded_part_of_its_members_claims():
    brain = _brain()
    birds = ["parrot", "robin", "owl", "sparrow", "heron", "eagle", "finch", "crow", "gull", "wren"]
    for i in range(3 * OPEN_READ):
        say(brain, f"Teller{i}", f"Teller{i}", "like", birds[i % 10], second=10 + i, s_types=("person",))
    read = rows_read(brain)
    lines = _lines(brain, "Who likes birds?")
    assert len(lines) == 11 and lines[-1].startswith("I know at least ") and lines[-1].endswith(" more things.")
    assert all(" likes " in line and line.split(" likes ")[1].split(",")[0] in birds for line in lines[:10])
    assert max(read) <= 2 * OPEN_READ  # rows of one read: a part, not the 150 claims of birds
