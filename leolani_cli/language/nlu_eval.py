"""Scores the understanding against gold files in the Leolani lab's format.

Format, one utterance a line: ``utterance: subject predicate object[: perspective]``, where the
perspective is either cue words (``think not``) or three numbers (``certainty polarity sentiment``),
optionally followed by ``emotion=E`` (a graspe value, lower case) and ``source=S`` (the original
source of hearsay as a triple element; absent: the speaker).
A triple is right when subject, predicate and object all equal the gold, lower-cased (the lab's rule).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from leolani_cli.language.analysis import Analysis, Context
from leolani_cli.language.understanding import understand


class GoldFormatError(ValueError):
    """A gold file is missing or a line is malformed."""


@dataclass(frozen=True)
class GoldItem:
    """One gold line."""

    line: int
    utterance: str
    triple: tuple[str, str, str]
    cues: frozenset[str] | None = None
    numbers: tuple[float, float, float] | None = None
    emotion: str | None = None
    source: str | None = None


@dataclass(frozen=True)
class Miss:
    """An utterance whose triple or perspective the analysis got wrong."""

    line: int
    utterance: str
    gold: tuple[str, str, str]
    produced: tuple[str, str, str]
    gold_perspective: str
    produced_perspective: str
    triple_ok: bool
    perspective_ok: bool


@dataclass
class FileScore:
    """The scores for one gold file."""

    file: str
    utterances: int = 0
    triples_right: int = 0
    elements_right: list[int] = field(default_factory=lambda: [0, 0, 0])
    perspectives_right: int = 0
    misses: list[Miss] = field(default_factory=list)

    def _pct(self, count: int) -> float:
        return round(100.0 * count / self.utterances, 1) if self.utterances else 0.0

    @property
    def triple_accuracy(self) -> float:
        return self._pct(self.triples_right)

    @property
    def perspective_accuracy(self) -> float:
        return self._pct(self.perspectives_right)

    def element_accuracy(self) -> dict[str, float]:
        """Accuracy of subject, predicate and object separately, in %."""
        return {name: self._pct(n) for name, n in zip(("subject", "predicate", "object"), self.elements_right)}

    def as_dict(self, errors: bool = False) -> dict:
        """The scores as plain data (for --json)."""
        out = {
            "file": self.file, "utterances": self.utterances, "triple_accuracy": self.triple_accuracy,
            "element_accuracy": self.element_accuracy(), "perspective_accuracy": self.perspective_accuracy,
        }
        if errors:
            out["errors"] = [m.__dict__ for m in self.misses]
        return out


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def read_gold(path: Path) -> list[GoldItem]:
    """Reads one gold file.

    Raises:
        GoldFormatError: the file cannot be read or a line has no triple.
    """
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise GoldFormatError(f"{path}: cannot read gold file ({exc.__class__.__name__})") from exc
    items = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        parts = line.split(":")
        if len(parts) < 2 or not parts[1].split():
            raise GoldFormatError(f"{path}:{number}: expected 'utterance: subject predicate object'")
        words = parts[1].split()
        extra = words[3:] + " ".join(parts[2:]).split()
        words = (words[:3] + ["", "", ""])[:3]
        keys = dict(w.lower().split("=", 1) for w in extra if "=" in w)
        extra = [w for w in extra if "=" not in w]
        numbers = None
        cues: frozenset[str] | None = frozenset(w.lower() for w in extra)
        if len(extra) == 3 and all(_is_number(w) for w in extra):
            numbers = tuple(float(w) for w in extra)  # type: ignore[assignment]
            cues = None
        items.append(GoldItem(number, parts[0].strip(), tuple(w.lower() for w in words), cues, numbers,  # type: ignore[arg-type]
                              keys.get("emotion"), keys.get("source")))
    return items


def _keys(emotion: str | None, source: str | None) -> str:
    return "".join(f" {k}={v}" for k, v in (("emotion", emotion), ("source", source)) if v)


def _perspective_text(analysis: Analysis, numeric: bool) -> str:
    p = analysis.perspective
    keys = _keys(p.emotion.lower() if p.emotion else None, analysis.source)
    if numeric:
        return f"{p.certainty:g} {p.polarity} {p.sentiment:g}{keys}"
    return " ".join(analysis.cues) + keys


def _perspective_ok(item: GoldItem, analysis: Analysis) -> bool:
    emotion = analysis.perspective.emotion.lower() if analysis.perspective.emotion else None
    if emotion != item.emotion or (analysis.source or None) != item.source:
        return False
    if item.numbers is not None:
        p = analysis.perspective
        return (abs(p.certainty - item.numbers[0]) < 0.01 and p.polarity == int(item.numbers[1])
                and abs(p.sentiment - item.numbers[2]) < 0.01)
    return frozenset(analysis.cues) == (item.cues or frozenset())


def score_file(path: Path, context: Context) -> FileScore:
    """Scores the understanding on one gold file."""
    score = FileScore(path.name)
    for item in read_gold(path):
        analysis = understand(item.utterance, context)
        produced = tuple(x.lower() for x in analysis.triple.lab()) if analysis.triple else ("", "", "")
        score.utterances += 1
        hits = [g == p for g, p in zip(item.triple, produced)]
        for i, hit in enumerate(hits):
            score.elements_right[i] += hit
        triple_ok = all(hits)
        perspective_ok = _perspective_ok(item, analysis)
        score.triples_right += triple_ok
        score.perspectives_right += perspective_ok
        if not (triple_ok and perspective_ok):
            numeric = item.numbers is not None
            gold_p = (" ".join(f"{n:g}" for n in item.numbers) if numeric else " ".join(sorted(item.cues or ()))) \
                + _keys(item.emotion, item.source)
            score.misses.append(Miss(item.line, item.utterance, item.triple, produced,  # type: ignore[arg-type]
                                     gold_p, _perspective_text(analysis, numeric), triple_ok, perspective_ok))
    return score


def evaluate(paths: list[Path], speaker: str = "lenka", robot: str = "leolani") -> list[FileScore]:
    """Scores the understanding on gold files; the speaker and robot are the gold's.

    Raises:
        GoldFormatError: a file is missing or malformed.
    """
    context = Context(speaker=speaker.lower(), robot=robot.lower())
    return [score_file(Path(p), context) for p in paths]
