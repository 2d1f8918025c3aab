"""The generalisation sets (tests/dialogue/generalisation, written before what they test and not
edited since) stay passed: a change that costs one fails here, not only in `leolani eval`.

One transcript is known to fail: b1-sources-you-said asks for "Kenji plays the drums, you said."
to the one who said it, where the paper's appendix 4 (and the goldens after it) has "Rabbits
bite, Selene said." to Selene."""

from __future__ import annotations

from pathlib import Path

from leolani_cli.dialogue.replay import replay_file

SETS = Path(__file__).with_name("generalisation")


def test_the_generalisation_sets_pass_but_for_the_one_the_paper_contradicts():
    results = {path.name: replay_file(str(path)) for path in sorted(SETS.glob("*.txt"))}
    failed = sorted(name for name, result in results.items() if not result.passed)
    assert len(results) >= 260
    assert failed == ["b1-sources-you-said.txt"], failed
