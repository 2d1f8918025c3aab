"""Which ToMi second-order labels do ToMi's own first-order labels contradict?

ToMi asks each story every question type, so a story comes with the label of "Where will B look
for O?" (B's belief, which ToMi labels right: her first-order answers match all 1,998) beside the
label of "Where does A think that B searches for O?". Under ToMi's own rules (people in a room see
everything done there and who is there; containers are open), two cases need no belief tracker:

- A was in O's room at every event about O that B was there for: A saw all B saw, and saw B absent
  from the rest, so A's picture of B's belief is B's belief; the label must equal B's own label.
- Otherwise, B was there at every event A was there for: as far as A knows, B saw what A saw and
  nothing more, so the label must equal A's own label ("Where will A look for O?").

Someone coming into O's room sees where O is, so an entry counts as an event about O.
Only people's comings and goings and O's events are read; nothing of the product is used, so this
is an independent check of the labels her answers are scored against (docs/THEORY_OF_MIND.md).

    python bench/tomi_label_audit.py ../shared/benchmarks/tomi/fb_all_test.txt [--show K]
"""

from __future__ import annotations

import argparse
import re
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from leolani_cli.dialogue.story_eval import Question, read_stories  # noqa: E402

ENTERED = re.compile(r"(\w+) entered the (\w+)\.")
EXITED = re.compile(r"(\w+) exited the (\w+)\.")
IS_IN = re.compile(r"The (\w+) is in the (\w+)\.")
MOVED = re.compile(r"(\w+) moved the (\w+) to the (\w+)\.")
SECOND_ORDER = re.compile(r"Where does (\w+) think that (\w+) searches for the (\w+)\?")


def present_at_events(lines: list[str], thing: str) -> list[set[str]]:
    """For each event about `thing` in order, who was in its room; someone entering its room is
    such an event too, since they see where it is."""
    room_of: dict[str, str] = {}
    last_room = None
    thing_room = None
    present = []
    for line in lines:
        if m := ENTERED.fullmatch(line):
            room_of[m[1]] = last_room = m[2]
            if m[2] == thing_room:  # whoever comes in sees where it is now (containers are open)
                present.append({p for p, r in room_of.items() if r == thing_room})
        elif m := EXITED.fullmatch(line):
            room_of.pop(m[1], None)
        elif (m := IS_IN.fullmatch(line)) and m[1] == thing:
            thing_room = thing_room or last_room
            present.append({p for p, r in room_of.items() if r == thing_room})
        elif (m := MOVED.fullmatch(line)) and m[2] == thing:
            thing_room = room_of.get(m[1], thing_room)
            present.append({p for p, r in room_of.items() if r == thing_room})
    return present


def implied_labels(path: Path) -> dict[int, tuple[str, str, str | None]]:
    """Each second-order question by its line: (question, its label, what ToMi's own first-order
    labels imply, or None where they cannot decide it)."""
    labels: dict[tuple[str, ...], dict[str, tuple[str, int]]] = defaultdict(dict)
    for story in read_stories(path):
        told: list[str] = []
        for line in story.lines:
            if isinstance(line, Question):
                labels[tuple(told)][line.text] = (line.answer, line.line)
            else:
                told.append(line)
    out: dict[int, tuple[str, str, str | None]] = {}
    for told, questions in labels.items():
        for question, (label, line) in questions.items():
            if not (m := SECOND_ORDER.fullmatch(question)):
                continue
            a, b, thing = m.groups()
            seen = present_at_events(list(told), thing)
            implied = None
            if all(a in people for people in seen if b in people):
                implied = questions.get(f"Where will {b} look for the {thing}?")
            elif all(b in people for people in seen if a in people):
                implied = questions.get(f"Where will {a} look for the {thing}?")
            out[line] = (question, label, implied[0] if implied else None)
    return out


def audit(path: Path) -> tuple[int, int, list[tuple[int, str, str, str]]]:
    """(second-order questions, those decidable without a tracker, contradicted ones as
    (line, question, label, what ToMi's own first-order labels imply))."""
    implied = implied_labels(path)
    decided = {line: v for line, v in implied.items() if v[2] is not None}
    contradicted = [(line, q, label, should) for line, (q, label, should) in sorted(decided.items())
                    if label != should]
    return len(implied), len(decided), contradicted


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file", type=Path)
    parser.add_argument("--show", type=int, default=3, help="list the first K contradicted labels")
    args = parser.parse_args()
    total, decidable, contradicted = audit(args.file)
    print(f"{args.file.name}: {total:,} second-order questions; {decidable:,} decidable from ToMi's own "
          f"first-order labels; {len(contradicted):,} of those labels contradict them")
    for line, question, label, implied in sorted(contradicted)[: args.show]:
        print(f"  {args.file}:{line} {question!r} label {label}, its own first-order labels imply {implied}")


if __name__ == "__main__":
    main()
