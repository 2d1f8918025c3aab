"""§3 of the paper as a test: the TriG the brain holds matches the expected file by isomorphism."""

from tests.brain import paper_example
from tests.rdf_compare import assert_isomorphic_datasets


def test_laughing_example_leaves_the_expected_grasp_graphs(brain):
    paper_example.build(brain)
    assert_isomorphic_datasets(brain.export("trig"), paper_example.EXPECTED.read_bytes())


def test_lenka_changing_her_mind_leaves_two_perspectives_of_hers_on_one_claim(brain):
    paper_example.build(brain)
    [answer] = brain.answer("laugh", "sem:hasActor", "bram")
    assert [(m.source, m.perspective.polarity.value) for m in answer.mentions] == [
        ("Lenka", "POSITIVE"), ("Selene", "NEGATIVE"), ("Lenka", "NEGATIVE"),
    ]
    assert answer.polarity.value == "NEGATIVE"


def test_comparison_reports_a_missing_triple_readably(brain):
    paper_example.build(brain)
    expected = paper_example.EXPECTED.read_bytes().replace(b"graspe:SURPRISE , ", b"")
    try:
        assert_isomorphic_datasets(brain.export("trig"), expected)
    except AssertionError as exc:
        assert "+ <http://cltl.nl/leolani/talk/chatID1_utterance1_char0-16_ATTR>" in str(exc)
        assert "SURPRISE" in str(exc)
    else:
        raise AssertionError("a differing dataset was accepted")
