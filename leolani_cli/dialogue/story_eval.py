"""Scoring her theory of mind on story benchmarks (ToMi, bAbI): each story is told to a fresh brain
through the dialogue's own port, line by line, as a chat would; each question is asked, and her
answer is compared with the gold.

The file format is bAbI's, which ToMi shares: ``N sentence`` lines, numbered from 1 again for each
story, and ``N question<TAB>answer<TAB>supporting lines`` for a question. A ToMi file may come with
a ``.trace`` file beside it, one line a story, whose last two fields are the question's type and
whether the belief is true or false.
"""

from __future__ import annotations

import re
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from brain_store import open_brain

from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import Utterance, said
from leolani_cli.language.events import event_grammar

NARRATOR = "Narrator"
_LINE = re.compile(r"^(\d+) (.*)$")


class StoryFormatError(ValueError):
    """A benchmark file is missing or a line is not in the bAbI format."""


@dataclass(frozen=True)
class Question:
    text: str
    answer: str
    line: int


@dataclass
class Story:
    """One story: its lines in order (a `Question` where one is asked), and its ToMi type."""

    lines: list[str | Question] = field(default_factory=list)
    kind: str | None = None


@dataclass
class Miss:
    file: str
    line: int
    question: str
    gold: str
    said: str
    kind: str


@dataclass
class Score:
    """Right answers per question type, the misses, and the time per story."""

    file: str
    right: dict[str, int] = field(default_factory=dict)
    asked: dict[str, int] = field(default_factory=dict)
    misses: list[Miss] = field(default_factory=list)
    stories: int = 0
    seconds: float = 0.0

    def accuracy(self, kind: str) -> float:
        return 100.0 * self.right.get(kind, 0) / self.asked[kind] if self.asked.get(kind) else 0.0

    @property
    def ms_per_story(self) -> float:
        return 1000.0 * self.seconds / self.stories if self.stories else 0.0


def read_stories(path: Path, limit: int | None = None) -> Iterator[Story]:
    """The stories of a bAbI-format file (with their ToMi types when a ``.trace`` file is beside it).

    Raises:
        StoryFormatError: the file cannot be read, or a line is malformed.
    """
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise StoryFormatError(f"{path}: cannot read: {exc.strerror if isinstance(exc, OSError) else exc}") from None
    trace_path = path.with_suffix(".trace")
    traces = trace_path.read_text(encoding="utf-8").splitlines() if trace_path.is_file() else []
    story: Story | None = None
    count = 0
    for number, raw in enumerate(text.splitlines(), 1):
        if not raw.strip():
            continue
        m = _LINE.match(raw.strip("\r"))
        if m is None:
            raise StoryFormatError(f"{path}:{number}: not 'N sentence' or 'N question<TAB>answer<TAB>support'")
        if m.group(1) == "1" and story is not None and story.lines:
            yield story
            count += 1
            if limit is not None and count >= limit:
                return
            story = None
        if story is None:
            story = Story(kind=_trace_kind(traces[count]) if count < len(traces) else None)
        body = m.group(2)
        if "\t" in body:
            parts = body.split("\t")
            if len(parts) < 2 or not parts[1].strip():
                raise StoryFormatError(f"{path}:{number}: a question needs an answer after a tab")
            story.lines.append(Question(parts[0].strip(), parts[1].strip(), number))
        else:
            story.lines.append(body.strip())
    if story is not None and story.lines and (limit is None or count < limit):
        yield story


def _trace_kind(trace: str) -> str:
    """The ToMi question type with its story's type: ``first_order · false_belief``, ...,
    ``second_order · second_order_false_belief`` (the mover left too), ``reality``, ``memory``."""
    fields = trace.strip().split(",")
    if len(fields) < 2:
        return "all"
    question, belief = fields[-2], fields[-1]
    for order in ("first_order", "second_order"):
        if question.startswith(order):
            return f"{order} · {belief}"
    return question


def tell(story: Story, file: str, task: str, score: Score) -> None:
    """Tells one story to a fresh brain and scores her answers into ``score``."""
    started = time.perf_counter()
    with open_brain("memory:") as brain:
        controller = Controller(brain, TranscriptClock())
        controller.befriend(NARRATOR)
        loop = Loop(controller)
        for line in story.lines:
            controller.clock.tick()
            if isinstance(line, str):
                loop.step(Utterance(line, speaker=NARRATOR))
                continue
            answer = " ".join(said(loop.step(Utterance(line.text, speaker=NARRATOR))))
            kind = story.kind or task
            score.asked[kind] = score.asked.get(kind, 0) + 1
            if _core(answer) == line.answer.casefold():
                score.right[kind] = score.right.get(kind, 0) + 1
            else:
                score.misses.append(Miss(file, line.line, line.text, line.answer, answer, kind))
    score.stories += 1
    score.seconds += time.perf_counter() - started


def _core(answer: str) -> str:
    """Her answer without its frame: "In the box." -> "box", "With Mary." -> "mary", "Yes." -> "yes"."""
    g = event_grammar()
    frame = {w for p in g.prepositions["location"] | g.prepositions["destination"] for w in p}
    frame |= g.determiners
    words = answer.strip().rstrip(".!?").casefold().split()
    while len(words) > 1 and words[0] in frame:
        words.pop(0)
    return " ".join(words)


def evaluate(path: Path, limit: int | None = None) -> Score:
    """Scores every story of one file (the first ``limit``); the task is the file's ``qaN`` prefix."""
    task = path.name.split("_", 1)[0] if path.name.startswith("qa") else "all"
    score = Score(str(path))
    for story in read_stories(path, limit):
        tell(story, str(path), task, score)
    return score
