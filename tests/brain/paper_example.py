"""The paper's §3 example: Lenka says Bram is laughing, Selene denies it, Lenka then agrees.

Run ``python -m tests.brain.paper_example`` to rewrite the expected TriG (review the diff before
committing it); the test compares the brain against that file by graph isomorphism.
"""

from __future__ import annotations

import sys
from datetime import datetime
from pathlib import Path

from brain_store import Brain, Certainty, Emotion, Entity, Perspective, Polarity, Statement, Triple, open_brain

EXPECTED = Path(__file__).with_name("data") / "paper-laughing.trig"
DAY = datetime(2018, 5, 12, 10, 0, 0)
LAUGH = Triple(Entity("laugh", ("event",)), "sem:hasActor", Entity("Bram", ("person",)))


def build(brain: Brain) -> Brain:
    chat1 = brain.start_chat("Lenka", DAY)
    chat2 = brain.start_chat("Selene", DAY.replace(minute=1))
    brain.capture_statement(Statement(
        LAUGH, "Lenka", chat1, 1, DAY.replace(second=5), "Bram is laughing",
        perspective=Perspective(certainty=Certainty.POSSIBLE, emotion=Emotion.SURPRISE),
    ))
    brain.capture_statement(Statement(
        LAUGH, "Selene", chat2, 1, DAY.replace(minute=1, second=5), "No, Bram is not laughing",
        perspective=Perspective(polarity=Polarity.NEGATIVE),
    ))
    brain.capture_statement(Statement(
        LAUGH, "Lenka", chat1, 2, DAY.replace(minute=2), "Yes, you are right",
        perspective=Perspective(polarity=Polarity.NEGATIVE),
    ))
    return brain


def main() -> None:
    brain = build(open_brain("memory:"))
    EXPECTED.write_bytes(brain.export("trig"))
    print(f"wrote {EXPECTED}", file=sys.stderr)


if __name__ == "__main__":
    main()
